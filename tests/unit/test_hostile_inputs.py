"""Hostile inputs (issue 11): no input produces a traceback, a hang or an exhausted machine.

Every case runs in a forked child process (:func:`isolated`) with its address space limited
to ``MEMORY`` above what the test process already maps, and a wall-clock ``TIMEOUT``: a
regression that hangs or allocates fails the test instead of hanging or exhausting the
machine. The child reports the exception type, its message and the time it took; refusals
must come within ``REFUSAL_TIME`` (the point of those cases is "does not hang"). The limits
are those of docs/conventions.md, "Limits on inputs". The fuzz test mutates the default and
the README scenario (numbers scaled by 10^±15, signs, types, dropped and duplicated fields);
its long version is in the slow set (``python -m pytest -q -m slow``).
"""

from __future__ import annotations

import copy
import math
import multiprocessing
import os
import re
import resource
import time
import traceback
from importlib.resources import files
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

import railvib as rv
import railvib.post.plotting  # noqa: F401 - imported once here, not in every forked child
from railvib.cli import app
from railvib.errors import ModelError, NumericalError

MEMORY = 1_500_000_000  # bytes the child may map beyond the parent's address space
TIMEOUT = 60.0  # s: a child still running after this has hung
REFUSAL_TIME = 5.0  # s: a refusal comes within this
ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")

DEFAULT = yaml.safe_load(files("railvib.data").joinpath("default_scenario.yaml").read_text())
README = yaml.safe_load("""
bridge: {type: simply_supported_beam, span: 25 m, bending_stiffness: 8.3e9,
         mass_per_length: 2303 kg/m, damping_ratio: 0.0, modes: 10}
train:
  - {type: moving_force, load: 56.4 kN, position: 0 m}
  - {type: sprung_mass, mass: 5750 kg, stiffness: 1595 kN/m, damping: 0, position: 30 m}
speed: 100 km/h
contact: {type: rigid}
solver: {time_step: 0.5 ms, after_exit: 1 s}
output: {stations: [6.25 m, 12.5 m]}
""")
THIN_WALLED = {
    "type": "thin_walled_beam", "span": 25, "bending_stiffness": 8.3e9,
    "lateral_bending_stiffness": 2e10, "torsional_stiffness": 1e9, "mass_per_length": 2303,
    "polar_mass_moment": 5000, "modes": 4,
}  # fmt: skip


# -- isolation ----------------------------------------------------------------------------------
def _mapped() -> int:
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmSize:"):
                return int(line.split()[1]) * 1024
    return 0


def _child(conn, function) -> None:
    limit = _mapped() + MEMORY
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    start = time.perf_counter()
    try:
        value = function()
        outcome = ("ok", value)
    except (ModelError, NumericalError) as error:
        outcome = (type(error).__name__, str(error))
    except BaseException as error:  # noqa: BLE001 - reported to the test as a failure
        outcome = ("foreign " + type(error).__name__, traceback.format_exc()[-3000:])
    conn.send((*outcome, time.perf_counter() - start))
    conn.close()


def isolated(function, timeout: float = TIMEOUT) -> tuple[str, object, float]:
    """(outcome, message or value, seconds) of ``function()`` in a forked child; outcome is
    "ok", "ModelError", "NumericalError", "foreign <type>", or "hang"."""
    receive, send = multiprocessing.Pipe(duplex=False)
    child = multiprocessing.get_context("fork").Process(target=_child, args=(send, function))
    child.start()
    send.close()
    try:
        if receive.poll(timeout):
            try:
                return receive.recv()
            except EOFError:
                child.join(5)
                return ("foreign crash", f"exit code {child.exitcode}", timeout)
        return ("hang", f"still running after {timeout} s", timeout)
    finally:
        if child.is_alive():
            child.kill()
        child.join()


def simulate_data(data) -> object:
    """Run a scenario given as data; the value is a summary, after checking the results hold
    no NaN."""
    ds = rv.simulate(rv.Scenario.validate_input(data))
    for name, variable in ds.data_vars.items():
        if variable.dtype.kind == "f" and name != "stop_engaged":
            assert np.isfinite(variable.values).all(), f"NaN in {name}"
    return dict(ds.sizes)


def with_changes(base: dict, **changes) -> dict:
    """A copy of ``base`` with dotted paths set (``solver.time_step``); None removes."""
    data = copy.deepcopy(base)
    for path, value in changes.items():
        node, parts = data, path.split(".")
        for part in parts[:-1]:
            node = node.setdefault(part, {})
        if value is None:
            node.pop(parts[-1], None)
        else:
            node[parts[-1]] = value
    return data


def cosine_dip(length):
    return {"defects": [{"type": "cosine_dip", "position": 12, "length": length, "depth": 0.005}]}


# -- the measured cases (issue 11) -------------------------------------------------------------
CASES = {  # id: (scenario data, text every message must hold)
    "time_step 1e-9": (with_changes(DEFAULT, **{"solver.time_step": 1e-9}), "solver.time_step"),
    "after_exit x 1e10": (
        with_changes(DEFAULT, **{"solver.after_exit": 1e10}),
        "solver.after_exit",
    ),  # fmt: skip
    "after_exit x 1e10, default step": (
        with_changes(DEFAULT, **{"solver.after_exit": 1e10, "solver.time_step": None}),
        "solver.after_exit",
    ),
    "span x 1e12": (with_changes(DEFAULT, **{"bridge.span": 25e12}), "bridge.span"),
    "span 1e300": (with_changes(DEFAULT, **{"bridge.span": 1e300}), "bridge.span"),
    "span 1e-300": (with_changes(DEFAULT, **{"bridge.span": 1e-300}), "bridge.span"),
    "speed x 1e-4": (with_changes(DEFAULT, speed=100 / 3.6 * 1e-4), "speed"),
    "speed x 1e-4, default step": (
        with_changes(DEFAULT, speed=100 / 3.6 * 1e-4, **{"solver.time_step": None}),
        "speed",
    ),
    "cosine dip 1e-300 m": (
        with_changes(DEFAULT, irregularity=cosine_dip(1e-300)),
        "irregularity.defects[0].length",
    ),  # fmt: skip
    "cosine dip 1e-300 m, default step": (
        with_changes(DEFAULT, irregularity=cosine_dip(1e-300), **{"solver.time_step": None}),
        "irregularity.defects[0].length",
    ),
    "cosine dip 10 µm, default step": (
        with_changes(DEFAULT, irregularity=cosine_dip(1e-5), **{"solver.time_step": None}),
        "irregularity.defects[0].length",
    ),
    "contact stiffness x 1e10, default step": (
        with_changes(
            DEFAULT,
            train=[
                {
                    "type": "quarter_car",
                    "body_mass": 5000,
                    "wheel_mass": 1000,
                    "stiffness": 1.6e6,
                    "position": 0,
                }
            ],
            contact={"type": "linear", "stiffness": 1.5e19},
            **{"solver.time_step": None},
        ),
        "contact",
    ),  # fmt: skip
    "Hertz coefficient 1 N/m^1.5": (
        with_changes(DEFAULT, contact={"type": "hertz", "coefficient": 1.0}),
        "contact.coefficient",
    ),
    "wheel radius 4.6e-11 m": (
        with_changes(DEFAULT, contact={"type": "hertz", "wheel_radius": 4.6e-11}),
        "contact.wheel_radius",
    ),
    "shear-centre offset 5e8 m": (
        with_changes(DEFAULT, bridge=THIN_WALLED | {"shear_centre_offset": 5e8}),
        "bridge.shear_centre_offset",
    ),
    "random profile over 1e6 s": (
        with_changes(
            DEFAULT,
            irregularity={"psd": "FRA-5", "seed": 1},
            **{"solver.after_exit": 1e6, "solver.time_step": None},
        ),
        "irregularity.wavelength_min",
    ),  # fmt: skip
}
TRACK = {
    "type": "rails_on_pads",
    "support": {
        "pads": {"stiffness": 150e6, "damping": 30e3},
        "sleepers": {"mass": 150.0, "ballast_stiffness": 80e6, "ballast_damping": 60e3},
    },
}
CASES |= {
    "track over after_exit 1e10 s": (
        with_changes(DEFAULT, track=TRACK,
                     **{"solver.after_exit": 1e10, "solver.time_step": None}),
        "solver.after_exit",
    ),  # fmt: skip
    # a load off the track axis: every track mode (on the axis only the symmetric half is
    # solved, which fits the eigen-solution's memory limit; the run-size guard refuses that
    # run after the reduction, ~12 s)
    "track over 830 m": (
        {"train": [{"type": "moving_force", "load": 80e3, "lateral": 0.75}], "speed": 83.0,
         "track": TRACK, "solver": {"duration": 10.0}},
        "solver.duration",
    ),  # fmt: skip
}
BOUNDED = {  # messages that must also state the valid range
    "span 1e300": "[0.5 m, 2000 m]",
    "span 1e-300": "[0.5 m, 2000 m]",
    "Hertz coefficient 1 N/m^1.5": "[1e+08 N/m**1.5, 1e+14 N/m**1.5]",
    "wheel radius 4.6e-11 m": "[0.1 m, 1.5 m]",
    "shear-centre offset 5e8 m": "[-20 m, 20 m]",
}


@pytest.mark.parametrize("case", list(CASES))
def test_measured_case_is_refused_quickly(case):
    data, field = CASES[case]
    outcome, message, seconds = isolated(lambda: simulate_data(data))
    assert outcome == "ModelError", f"{case}: {outcome}: {message}"
    assert field in message, message
    assert seconds < REFUSAL_TIME, f"{case} took {seconds:.1f} s to refuse"
    if case in BOUNDED:
        assert BOUNDED[case] in message, message


def test_run_size_message_names_the_limits_and_how_to_raise_them():
    data = with_changes(DEFAULT, **{"solver.after_exit": 1e10})
    outcome, message, _ = isolated(lambda: simulate_data(data))
    assert outcome == "ModelError"
    for text in ("solver.max_steps", "solver.max_memory", "GB", "after_exit = 1e+10 s"):
        assert text in message, message


def test_max_memory_accepts_a_quantity_and_is_enforced():
    assert rv.Scenario.validate_input(
        with_changes(DEFAULT, **{"solver.max_memory": "4 GB"})
    ).solver.max_memory == 4e9  # fmt: skip
    small = with_changes(DEFAULT, **{"solver.max_memory": "1 MB"})
    outcome, message, _ = isolated(lambda: simulate_data(small))
    assert outcome == "ModelError" and "solver.max_memory = 0.001 GB" in message, message
    steps = with_changes(DEFAULT, **{"solver.max_steps": 1000})
    outcome, message, _ = isolated(lambda: simulate_data(steps))
    assert outcome == "ModelError" and "solver.max_steps = 1e+03" in message, message


def test_a_normal_run_passes_the_guards():
    outcome, value, _ = isolated(lambda: simulate_data(DEFAULT))
    assert outcome == "ok", value
    assert value["time"] == 9501


# -- files ------------------------------------------------------------------------------------
BOMB = 'a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n' + "".join(
    f"{c}: &{c} [{', '.join(['*' + p] * 9)}]\n" for p, c in zip("abcdefgh", "bcdefghi", strict=True)
)


def _write(case: str, tmp_path: Path) -> tuple[Path, str]:
    """The hostile file of ``case`` in ``tmp_path``: (path, text the message must hold)."""
    path = tmp_path / "scenario.yaml"
    if case == "alias bomb":
        path.write_text(BOMB)
        return path, "aliases"
    if case == "50 MB file":
        with path.open("w") as handle:
            handle.write(yaml.safe_dump(DEFAULT))
            handle.write(("# padding\n" * 100_000) * 50)
        return path, "MB is larger than the limit of 1 MB"
    if case == "binary garbage":
        path.write_bytes(bytes(range(256)) * 40 + b"\xff\xfe\x00")
        return path, "not UTF-8"
    if case == "deep nesting":
        path = tmp_path / "deep.json"
        path.write_text('{"name": ' + "[" * 10_000 + "]" * 10_000 + "}")
        return path, "nesting deeper than 50"
    if case == "recursive alias":
        path.write_text("a: &a [1, *a]\n")
        return path, "recursive YAML alias"
    if case == "many aliases":
        path.write_text("x: &x 1\nname: [" + ", ".join(["*x"] * 500) + "]\n")
        return path, "more than 100 YAML aliases"
    if case == "directory":
        path = tmp_path / "a_directory"
        path.mkdir()
        return path, "is a directory"
    assert case == "missing file"
    return tmp_path / "nowhere.yaml", "does not exist"


FILE_CASES = [
    "alias bomb", "50 MB file", "binary garbage", "deep nesting", "recursive alias",
    "many aliases", "directory", "missing file",
]  # fmt: skip


@pytest.mark.parametrize("case", FILE_CASES)
def test_hostile_file_is_refused_quickly(case, tmp_path):
    path, text = _write(case, tmp_path)
    outcome, message, seconds = isolated(lambda: rv.load_scenario(path))
    assert outcome == "ModelError", f"{case}: {outcome}: {message}"
    assert text in message, message
    assert seconds < REFUSAL_TIME, f"{case} took {seconds:.1f} s to refuse"


def test_aliases_within_the_limits_still_load(tmp_path):
    path = tmp_path / "anchors.yaml"
    car = "{type: sprung_mass, mass: 5750 kg, stiffness: 1595 kN/m, damping: 0"
    path.write_text(
        yaml.safe_dump({k: v for k, v in DEFAULT.items() if k != "train"})
        + f"car: &car {car}, position: 0 m}}\n".replace("car: ", "train:\n  - ", 1)
        + "  - *car\n"
    )
    scenario = rv.load_scenario(path)
    assert len(scenario.train) == 2


# -- the command line -----------------------------------------------------------------------
def _cli(*args: str):
    result = CliRunner().invoke(app, list(args), env={"COLUMNS": "200", "NO_COLOR": "1"})
    output = result.output + (result.stderr if result.stderr_bytes is not None else "")
    return result.exit_code, " ".join(ANSI.sub("", output).split()), repr(result.exception)


def _check_cli(path: Path, texts: list[str], tmp_path: Path) -> None:
    outcome, value, seconds = isolated(lambda: _cli("run", str(path), "--out", str(tmp_path)))
    assert outcome == "ok", f"{outcome}: {value}"
    code, output, exception = value
    assert code == 2, (code, output, exception)
    assert "Traceback" not in output, output
    assert "error:" in output, output
    for text in texts:
        assert " ".join(text.split()) in output, output
    assert seconds < REFUSAL_TIME + 5, f"the command took {seconds:.1f} s to refuse"


@pytest.mark.parametrize("case", FILE_CASES)
def test_cli_refuses_hostile_file(case, tmp_path):
    path, text = _write(case, tmp_path)
    _check_cli(path, [text], tmp_path / "out")


CLI_CASES = [
    "time_step 1e-9", "after_exit x 1e10", "span 1e300", "span 1e-300", "speed x 1e-4",
    "cosine dip 1e-300 m, default step", "Hertz coefficient 1 N/m^1.5",
    "wheel radius 4.6e-11 m", "shear-centre offset 5e8 m",
]  # fmt: skip


@pytest.mark.parametrize("case", CLI_CASES)
def test_cli_refuses_hostile_scenario(case, tmp_path):
    data, field = CASES[case]
    path = tmp_path / "scenario.yaml"
    path.write_text(yaml.safe_dump(data))
    _check_cli(path, [field] + ([BOUNDED[case]] if case in BOUNDED else []), tmp_path / "out")


def test_cli_reports_a_foreign_exception_without_traceback(tmp_path, monkeypatch):
    import importlib

    def broken(scenario, **_):
        raise MemoryError

    # the CLI imports simulate when a command runs: patch the module it comes from
    monkeypatch.setattr(importlib.import_module("railvib.simulate"), "simulate", broken)
    code, output, _ = _cli("run", "--out", str(tmp_path))
    assert code == 2
    assert "Traceback" not in output
    assert "unexpected MemoryError" in output


# -- numerical failure is named ---------------------------------------------------------------
def test_non_converged_force_law_names_the_wheel(monkeypatch):
    import railvib._kernels as kernels

    data = with_changes(DEFAULT, contact={"type": "hertz", "coefficient": 9e10},
                        **{"solver.duration": 0.01})  # fmt: skip
    stream = rv.integrate(rv.assemble(rv.Scenario.validate_input(data)), compiled=False)
    monkeypatch.setattr(kernels, "MAX_CONTACT_ITERATIONS", 0)
    with pytest.raises(NumericalError) as caught:
        for _ in stream.blocks():
            pass
    message = str(caught.value)
    assert "did not converge" in message
    assert "on wheel vehicle[0]" in message
    assert caught.value.step >= 1 and caught.value.dof is not None


def test_non_finite_result_channel_raises_with_time_step_and_station():
    import dataclasses

    data = with_changes(DEFAULT, **{"solver.duration": 0.05})
    system = rv.assemble(rv.Scenario.validate_input(data))
    bridge = system.bridge
    values = bridge.values

    def poisoned(x, y=None):
        out = np.array(values(x, y), dtype=float)
        out[np.isclose(np.asarray(x, dtype=float), 12.5)] = np.nan
        return out

    broken = dataclasses.replace(bridge, values=poisoned)
    system = dataclasses.replace(system, bridge=broken, structure=broken)
    with pytest.raises(NumericalError) as caught:
        rv.record(rv.integrate(system))
    assert "non-finite bridge_displacement" in str(caught.value)
    assert caught.value.dof == "station 12.5 m"
    assert caught.value.step == 0 and math.isfinite(caught.value.time)


# -- fuzz -----------------------------------------------------------------------------------------
def _leaves(node, path=()):
    """Paths of every scalar leaf of a nested dict/list."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _leaves(value, (*path, key))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            yield from _leaves(value, (*path, index))
    else:
        yield path


def _parent(data, path):
    for part in path[:-1]:
        data = data[part]
    return data


def _number(value):
    if isinstance(value, bool):
        return None
    if isinstance(value, int | float):
        return float(value)
    if isinstance(value, str):
        match = re.fullmatch(r"\s*([+-]?[0-9.]+(?:e[+-]?\d+)?)\s*(.*)", value)
        if match:
            return float(match[1]), match[2]
    return None


@st.composite
def mutated(draw):
    base = copy.deepcopy(draw(st.sampled_from([DEFAULT, README])))
    leaves = list(_leaves(base))
    for _ in range(draw(st.integers(1, 3))):
        path = draw(st.sampled_from(leaves))
        parent, key = _parent(base, path), path[-1]
        if isinstance(parent, list) and key >= len(parent):
            continue
        if isinstance(parent, dict) and key not in parent:
            continue
        value = parent[key]
        kind = draw(st.sampled_from(["scale", "scale", "scale", "sign", "type", "drop",
                                     "duplicate"]))  # fmt: skip
        number = _number(value)
        if kind == "scale" and number is not None:
            factor = 10.0 ** draw(st.integers(-15, 15)) * draw(st.sampled_from([1, 3.7]))
            if isinstance(number, tuple):
                parent[key] = f"{number[0] * factor:.6g} {number[1]}".strip()
            else:
                parent[key] = number * factor
        elif kind == "sign" and number is not None:
            parent[key] = f"-{value}" if isinstance(value, str) else -value
        elif kind == "type":
            parent[key] = draw(st.sampled_from([None, "text", [], {}, True, 1e308, "1e400 m",
                                                float("nan"), 0, -0.0]))  # fmt: skip
        elif kind == "drop":
            del parent[key]
        elif kind == "duplicate" and len(path) >= 2:
            holder = _parent(base, path[:-1])
            index = path[-2]
            if isinstance(holder, list):
                holder.insert(index, copy.deepcopy(holder[index]))
    # tight limits: the guards under test refuse long runs in a fraction of a second
    solver = base.setdefault("solver", {}) if isinstance(base.get("solver", {}), dict) else None
    if solver is not None:
        solver.setdefault("max_steps", 200_000)
        solver.setdefault("max_memory", 300e6)
    return base


ACCEPTED = {"ok", "ModelError", "NumericalError"}


def _fuzz_one(data) -> None:
    outcome, message, _ = isolated(lambda: simulate_data(data), timeout=60)
    assert outcome in ACCEPTED, f"{outcome} for {data!r}:\n{message}"


@settings(max_examples=30, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])  # fmt: skip
@given(mutated())
def test_fuzz_mutated_scenarios(data):
    _fuzz_one(data)


@pytest.mark.slow
@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mutated())
def test_fuzz_mutated_scenarios_long(data):
    _fuzz_one(data)


def test_fuzz_covers_text_mutations():
    """The scenario text itself mangled: truncated, bytes flipped -- through the file loader."""
    text = yaml.safe_dump(DEFAULT)
    rng = np.random.default_rng(11)
    for _ in range(8):
        raw = bytearray(text.encode())
        for index in rng.integers(0, len(raw), size=5):
            raw[index] = int(rng.integers(0, 256))
        cut = bytes(raw[: int(rng.integers(1, len(raw)))])

        def load(cut=cut):
            path = Path(os.environ.get("TMPDIR", "/tmp")) / f"railvib_fuzz_{os.getpid()}.yaml"
            path.write_bytes(cut)
            try:
                return simulate_data(rv.load_scenario(path).model_dump(mode="json"))
            finally:
                path.unlink()

        outcome, message, _ = isolated(load)
        assert outcome in ACCEPTED, f"{outcome}: {message}"
