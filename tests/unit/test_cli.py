"""The command line (DESIGN.md §5): ``railvib run``, ``railvib schema``, ``railvib --version``.

In process with typer's CliRunner, and once as a real subprocess (exit codes, streams)."""

from __future__ import annotations

import csv
import importlib
import json
import os
import re
import subprocess
import sys

import pytest
from typer.testing import CliRunner

import railvib as rv
from railvib.cli import app

PLOTS = ("midspan_deflection.png", "midspan_acceleration.png", "vehicle_acceleration.png")
CHANNELS = {  # DESIGN.md §5: name -> dims
    "bridge_displacement": ("time", "station"),
    "bridge_acceleration": ("time", "station"),
    "vehicle_displacement": ("time", "vehicle_dof"),
    "vehicle_acceleration": ("time", "vehicle_dof"),
    "contact_force": ("time", "wheel"),
}
BAD_SCENARIO = """\
bridge:
  type: simply_supported_beam
  spam: 25 m
  bending_stiffness: 8.3e9
  mass_per_length: 2303 kg/m
  modes: 2
train:
  - {type: sprung_mass, mass: -5750 kg, stiffness: 1595 kN/m}
speed: 100 kg
"""
ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")


def plain(text: str) -> str:
    """Output without colour codes and with rich's line wrapping undone."""
    return " ".join(ANSI.sub("", text).split())


def invoke(*args: str):
    return CliRunner().invoke(app, list(args), env={"COLUMNS": "120"})


def run_subprocess(*args: str, cwd) -> subprocess.CompletedProcess:
    env = os.environ | {"COLUMNS": "120", "NO_COLOR": "1", "MPLBACKEND": "Agg"}
    return subprocess.run(
        [sys.executable, "-m", "railvib.cli", *args],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


@pytest.fixture(scope="module")
def default_run(tmp_path_factory):
    """``railvib run --out DIR`` with no scenario (the built-in default), run once."""
    out = tmp_path_factory.mktemp("default") / "out"
    result = invoke("run", "--out", str(out))
    return result, out


def check_outputs(out) -> None:
    """results.nc, summary.csv and the standard plots in ``out`` are complete."""
    for name in ("results.nc", "summary.csv", *PLOTS):
        assert (out / name).is_file(), f"{name} not written"
    for name in PLOTS:
        assert (out / name).read_bytes().startswith(b"\x89PNG\r\n\x1a\n")
    with (out / "summary.csv").open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert set(rows[0]) == {"quantity", "location", "value", "unit"}
    midspan = [r for r in rows if r["quantity"] == "max deflection" and "midspan" in r["location"]]
    assert len(midspan) == 1 and float(midspan[0]["value"]) > 0


def test_run_default_succeeds(default_run):
    result, out = default_run
    assert result.exit_code == 0, result.output
    check_outputs(out)


def test_run_default_prints_the_summary_table(default_run):
    result, _ = default_run
    text = plain(result.output)
    assert "yang-yau-1997-sprung-mass: summary" in text
    for fragment in (
        "max deflection",
        "x = 12.5 m (midspan)",
        "dynamic amplification",
        "max deck acceleration",
        "max vehicle acceleration",
        "vehicle[0].body.bounce",
        "min contact force",
        "results.nc",
    ):
        assert fragment in text


def test_results_file_has_channels_and_provenance(default_run):
    _, out = default_run
    ds = rv.read_results(out / "results.nc")
    for name, dims in CHANNELS.items():
        assert ds[name].dims == dims
        assert "units" in ds[name].attrs
    assert 12.5 in ds.station.values  # midspan of the 25 m default bridge
    assert "vehicle[0].body.bounce" in [str(d) for d in ds.vehicle_dof.values]
    assert [str(w) for w in ds.wheel.values] == ["vehicle[0].wheel[0]"]
    assert ds.attrs["railvib_version"] == rv.__version__
    assert ds.attrs["scenario_sha256"] == rv.default_scenario().digest()
    assert re.fullmatch(r"[0-9a-f]{64}", ds.attrs["scenario_sha256"])
    for key in ("library_versions", "seed", "created", "time_step", "scenario_json"):
        assert key in ds.attrs
    summary = {(r["quantity"], r["location"]): float(r["value"]) for r in _rows(out)}
    deflection = -float(ds.bridge_displacement.sel(station=12.5).min())
    assert summary[("max deflection", "x = 12.5 m (midspan)")] == pytest.approx(deflection)


def _rows(out):
    with (out / "summary.csv").open(newline="") as handle:
        return list(csv.DictReader(handle))


def test_run_bad_scenario_names_fields_and_values(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD_SCENARIO, encoding="utf-8")
    result = invoke("run", str(path), "--out", str(tmp_path / "out"))
    assert result.exit_code != 0
    text = plain(result.output)
    assert "Traceback" not in text
    assert "bad.yaml" in text
    assert "bridge.spam: unknown field" in text
    assert "train[0].mass: -5750 kg is not valid; must be > 0 kg" in text
    assert "speed: '100 kg' has dimension [mass]" in text  # brackets survive rich markup
    assert not (tmp_path / "out").exists()  # nothing is written for a refused scenario


def test_run_missing_file(tmp_path):
    result = invoke("run", str(tmp_path / "nowhere.yaml"))
    assert result.exit_code != 0
    text = plain(result.output)
    assert "Traceback" not in text
    assert "nowhere.yaml" in text and "does not exist" in text


def test_run_a_scenario_file(tmp_path):
    """A tiny user scenario; brackets in its name are printed as text, not taken as markup."""
    path = tmp_path / "tiny.yaml"
    path.write_text(
        "name: '[red]tiny[/red]'\n"
        "bridge: {type: simply_supported_beam, span: 20 m, bending_stiffness: 5e9,"
        " mass_per_length: 2000 kg/m, modes: 2}\n"
        "train: [{type: moving_force, load: 100 kN}]\n"
        "speed: 200 km/h\n"
        "solver: {time_step: 1 ms, after_exit: 0 s}\n",
        encoding="utf-8",
    )
    out = tmp_path / "out"
    result = invoke("run", str(path), "--out", str(out))
    assert result.exit_code == 0, result.output
    assert "[red]tiny[/red]: summary" in plain(result.output)
    ds = rv.read_results(out / "results.nc")
    assert list(ds.station.values) == [5.0, 10.0, 15.0]
    assert ds.attrs["scenario_sha256"] == rv.load_scenario(path).digest()
    # a moving force has no vehicle DOFs: no vehicle plot
    assert (out / "midspan_deflection.png").is_file()
    assert not (out / "vehicle_acceleration.png").exists()


def test_schema_is_json_schema_of_scenarios():
    result = invoke("schema")
    assert result.exit_code == 0
    schema = json.loads(result.output)
    assert {"bridge", "train", "speed"} <= set(schema["properties"])
    assert {"train", "speed"} <= set(schema["required"])  # no bridge: vehicles on rigid track
    assert schema["additionalProperties"] is False  # typo'd keys are refused
    jsonschema = pytest.importorskip("jsonschema")
    validator = jsonschema.Draft202012Validator
    validator.check_schema(schema)
    data = rv.default_scenario().model_dump(mode="json")
    validator(schema).validate(data)
    data["spam"] = 1
    assert not validator(schema).is_valid(data)


def test_version():
    result = invoke("--version")
    assert result.exit_code == 0
    assert result.output.strip() == f"railvib {rv.__version__}"


# --- a real process ---------------------------------------------------------------------------


def test_subprocess_run_default(tmp_path):
    proc = run_subprocess("run", "--out", "out", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "max deflection" in proc.stdout
    check_outputs(tmp_path / "out")
    ds = rv.read_results(tmp_path / "out" / "results.nc")
    assert ds.attrs["railvib_version"] == rv.__version__
    assert set(CHANNELS) <= set(ds.data_vars)


def test_subprocess_bad_scenario(tmp_path):
    (tmp_path / "bad.yaml").write_text(BAD_SCENARIO, encoding="utf-8")
    proc = run_subprocess("run", "bad.yaml", cwd=tmp_path)
    assert proc.returncode not in (0, 1)  # a deliberate usage error, not a crash
    assert "Traceback" not in proc.stdout + proc.stderr
    errors = plain(proc.stderr)
    assert "train[0].mass: -5750 kg" in errors
    assert "bridge.spam" in errors
    missing = run_subprocess("run", "nowhere.yaml", cwd=tmp_path)
    assert missing.returncode not in (0, 1)
    assert "Traceback" not in missing.stdout + missing.stderr
    assert "does not exist" in missing.stderr


def test_subprocess_version_and_schema(tmp_path):
    proc = run_subprocess("--version", cwd=tmp_path)
    assert proc.returncode == 0
    assert proc.stdout.strip() == f"railvib {rv.__version__}"
    schema = run_subprocess("schema", cwd=tmp_path)
    assert schema.returncode == 0
    assert "speed" in json.loads(schema.stdout)["properties"]


@pytest.mark.slow  # every case: about a minute (the quick subset: tests/unit/test_report.py)
def test_verify_runs_the_built_in_cases_and_passes():
    from railvib.verification import run_cases

    outcomes = run_cases()
    assert len(outcomes) >= 4 and all(o.passed for o in outcomes), [
        (o.case.name, o.error) for o in outcomes
    ]
    result = CliRunner().invoke(app, ["verify"], env={"COLUMNS": "80"})
    assert result.exit_code == 0 and "Frýba" in result.output
    text = ANSI.sub("", result.output)
    assert "…" not in text, text  # long cells wrap at 80 columns, none is cut
    assert max(len(line) for line in text.splitlines()) <= 80
    for outcome in outcomes:  # numbers are never broken across lines
        assert f"{outcome.value:.6g}" in text


# --- issue 11: output paths, markup, widths, CSV digits, messages, --max-memory ---------------


def _no_run(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("simulate ran although --out was unusable")

    monkeypatch.setattr(importlib.import_module("railvib.simulate"), "simulate", refuse)


def test_run_out_is_checked_before_the_run(tmp_path, monkeypatch):
    _no_run(monkeypatch)
    (tmp_path / "a_file").write_text("")
    for out, message in ((tmp_path / "a_file", "is a file, not a directory"),
                         (tmp_path / "a_file" / "deeper" / "out", "which is a file")):  # fmt: skip
        result = invoke("run", "--out", str(out))
        assert result.exit_code == 2, result.output
        text = plain(result.output)
        assert "Traceback" not in text and message in text and "--out" in text


def test_run_out_in_a_folder_without_write_access(tmp_path, monkeypatch):
    _no_run(monkeypatch)
    locked = tmp_path / "locked"
    locked.mkdir()
    if os.geteuid() == 0:  # root writes anywhere: stand in for a read-only folder
        real = os.access

        def access(p, mode, **k):  # no write access to the folder, the rest as it is
            return not (p == locked and mode & os.W_OK) and real(p, mode, **k)

        monkeypatch.setattr(os, "access", access)
    else:
        locked.chmod(0o500)
    try:
        for out in (locked, locked / "new"):
            result = invoke("run", "--out", str(out))
            assert result.exit_code == 2, result.output
            assert "not writable" in plain(result.output)
    finally:
        locked.chmod(0o700)


def test_check_output_dir_accepts_new_and_existing_folders(tmp_path):
    from railvib.io import check_output_dir

    assert check_output_dir(tmp_path) == tmp_path
    assert check_output_dir(tmp_path / "a" / "b") == tmp_path / "a" / "b"
    assert not (tmp_path / "a").exists()  # checking creates nothing


def test_csv_floats_have_no_round_off_noise(tmp_path):
    import pandas as pd

    from railvib.io import write_table

    frame = pd.DataFrame({"speed_km_h": [150.00000000000003, 41.666666666666664 * 3.6],
                          "value": [1.234567890123e-7, 0.1 + 0.2]})  # fmt: skip
    text = write_table(frame, tmp_path / "t.csv").read_text()
    assert text.splitlines() == ["speed_km_h,value", "150,1.23456789012e-07", "150,0.3"]
    assert pd.read_csv(tmp_path / "t.csv").value.iloc[0] == pytest.approx(1.234567890123e-7)


def test_summary_csv_of_a_run_has_no_float_noise(default_run):
    _, out = default_run
    for row in _rows(out):
        digits = row["value"].lstrip("-").split("e")[0].replace(".", "").lstrip("0")
        assert len(digits) <= 12, row  # 12 significant digits at most: no round-off tail


def test_unknown_catalogue_train_is_reported_once(tmp_path):
    path = tmp_path / "t.yaml"
    path.write_text("bridge: {type: simply_supported_beam, span: 20 m, bending_stiffness: 5e9,"
                    " mass_per_length: 2000 kg/m, modes: 2}\ntrain: HSLM-B7\nspeed: 200 km/h\n",
                    encoding="utf-8")  # fmt: skip
    result = invoke("run", str(path), "--out", str(tmp_path / "out"))
    assert result.exit_code == 2
    text = plain(result.output)
    assert "train: unknown catalogue name 'HSLM-B7'; valid names: HSLM-A1" in text
    assert "unknown train:" not in text and text.count("train:") == 1
    from railvib.studies.fields import with_train

    with pytest.raises(rv.ModelError) as caught:
        with_train(rv.default_scenario(), "HSLM-B7")
    assert len(caught.value.problems) == 1
    assert caught.value.problems[0].startswith("train: unknown catalogue name 'HSLM-B7'")


def test_run_prints_user_text_as_given_at_80_columns(tmp_path):
    """A name with ':100:' and '[bold]' is printed as written; the summary fits 80 columns."""
    path = tmp_path / "t.yaml"
    path.write_text(
        "name: 'deck :100: [bold]x'\n"
        "bridge: {type: simply_supported_beam, span: 20 m, bending_stiffness: 5e9,"
        " mass_per_length: 2000 kg/m, modes: 2}\n"
        "train: [{type: moving_force, load: 100 kN}]\n"
        "speed: 200 km/h\n"
        "solver: {time_step: 1 ms, after_exit: 0 s}\n",
        encoding="utf-8",
    )
    result = CliRunner().invoke(app, ["run", str(path), "--out", str(tmp_path / "o")],
                                env={"COLUMNS": "80"})  # fmt: skip
    assert result.exit_code == 0, result.output
    text = ANSI.sub("", result.output)
    assert "deck :100: [bold]x" in text and "\U0001f4af" not in text
    table = text.split("\n", 1)[1]  # after "running deck … …"
    assert "…" not in table and max(len(line) for line in text.splitlines()) <= 80


def _max_memory_field():
    from railvib.scenario import SolverSettings

    if "max_memory" not in SolverSettings.model_fields:
        pytest.skip("SolverSettings has no max_memory field on this branch yet (guards work)")


def test_run_max_memory_sets_the_solver_field(tmp_path, monkeypatch):
    _max_memory_field()
    seen = []

    def capture(scenario, **_):
        seen.append(scenario)
        raise rv.ModelError("stop here")

    monkeypatch.setattr(importlib.import_module("railvib.simulate"), "simulate", capture)
    result = invoke("run", "--max-memory", "3 GB", "--out", str(tmp_path / "o"))
    assert result.exit_code == 2 and "stop here" in plain(result.output)
    assert seen[0].solver.max_memory == pytest.approx(3e9)
    bad = invoke("run", "--max-memory", "3 kg", "--out", str(tmp_path / "o"))
    assert bad.exit_code == 2 and "solver.max_memory" in plain(bad.output)
    assert "Traceback" not in bad.output


def test_sweep_max_memory_sets_the_solver_field(tmp_path, monkeypatch):
    _max_memory_field()
    import importlib

    module = importlib.import_module("railvib.studies.sweep")
    seen = []

    def capture(scenario, case, **kwargs):
        seen.append(scenario)
        raise rv.ModelError("stop here")

    monkeypatch.setattr(module, "run_case", capture)
    path = tmp_path / "t.yaml"
    path.write_text("bridge: {type: simply_supported_beam, span: 20 m, bending_stiffness: 5e9,"
                    " mass_per_length: 2000 kg/m, modes: 3}\ntrain: HSLM-A1\nspeed: 200 km/h\n",
                    encoding="utf-8")  # fmt: skip
    result = invoke("sweep", str(path), "--max-memory", "3 GB", "--out", str(tmp_path / "o"))
    assert result.exit_code == 2 and "stop here" in plain(result.output)
    assert seen[0].solver.max_memory == pytest.approx(3e9)


def test_run_summary_of_a_multibody_car_reads_at_80_columns(tmp_path):
    """Long DOF names (vehicle[0].wheelset[3].bounce) are never folded mid-name: the quantity
    column wraps at spaces instead, and a quantity repeated on consecutive rows is shown once."""
    result = CliRunner().invoke(app, ["run", "examples/pitch_plane_car.yaml", "--out",
                                      str(tmp_path / "o")], env={"COLUMNS": "80"})  # fmt: skip
    assert result.exit_code == 0, result.output
    text = ANSI.sub("", result.output)
    lines = text.splitlines()
    assert max(len(line) for line in lines) <= 80
    dofs = [f"vehicle[0].wheelset[{i}].bounce" for i in range(4)] + ["vehicle[0].body.pitch"]
    for dof in dofs:
        assert sum(dof in line for line in lines) == 1, dof
    assert text.count("max vehicle acceleration") == 1


def test_fitted_widths_narrow_the_widest_column_first_down_to_its_longest_word():
    from railvib.cli_output import _fitted_widths

    assert _fitted_widths([5, 3, 4], [20, 10, 4], 40) == [20, 10, 4]  # fits as it is
    assert _fitted_widths([5, 3, 4], [20, 10, 4], 30) == [16, 10, 4]
    assert _fitted_widths([5, 3, 4], [20, 10, 4], 20) == [8, 8, 4]  # then both in turn
    assert _fitted_widths([5, 3, 4], [20, 10, 4], 12) == [5, 3, 4]  # every longest word


def test_run_summary_stays_one_table_on_a_narrow_console(tmp_path):
    """Where the columns cannot fit whole words (50 columns), the summary folds them inside
    one table rather than printing a table per row."""
    result = CliRunner().invoke(app, ["run", "examples/pitch_plane_car.yaml", "--out",
                                      str(tmp_path / "o")], env={"COLUMNS": "50"})  # fmt: skip
    assert result.exit_code == 0, result.output
    text = ANSI.sub("", result.output)
    assert text.count(": summary") == 1  # the title once: no table per row
    assert max(len(line) for line in text.splitlines()) <= 50
