"""Start-up (issue 11): ``import railvib`` and ``railvib --help``/``--version`` load none of the
heavy modules; they are imported where they are used. Asserted on modules, not on times
(benchmarks/bench_startup.py reports the times)."""

from __future__ import annotations

import json
import logging
import os
import subprocess
import sys
from pathlib import Path

import pytest

SRC = str(Path(__file__).resolve().parents[2] / "src")
CLI = "import sys; from railvib.cli import app; sys.argv[0] = 'railvib'; app()"


def loaded_after(code: str, *args: str) -> set[str]:
    """Names in sys.modules after running ``code`` in a fresh interpreter (at exit)."""
    report = (
        "import atexit, json, sys\n"
        "atexit.register(lambda: sys.__stderr__.write(\n"
        "    'MODULES' + json.dumps(sorted(sys.modules))))\n"
    )
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([SRC, os.environ.get("PYTHONPATH", "")])}
    done = subprocess.run([sys.executable, "-c", report + code, *args], capture_output=True,
                          text=True, env=env, timeout=120)  # fmt: skip
    assert "MODULES" in done.stderr, done.stderr
    return set(json.loads(done.stderr.rsplit("MODULES", 1)[1]))


def heavy(modules: set[str], names: tuple[str, ...]) -> set[str]:
    return {m for m in modules for name in names if m == name or m.startswith(name + ".")}


def test_import_railvib_loads_no_heavy_module():
    modules = loaded_after("import railvib")
    assert "railvib" in modules
    assert not heavy(modules, ("numba", "xarray", "matplotlib", "scipy.signal", "pint"))


@pytest.mark.parametrize("option", ["--help", "--version"])
def test_cli_help_and_version_load_no_heavy_module(option):
    modules = loaded_after(CLI, option)
    assert "railvib.cli" in modules
    assert not heavy(modules, ("numba", "xarray", "matplotlib", "scipy", "pint"))


def test_public_names_still_resolve_and_are_listed():
    import railvib as rv

    assert set(rv.__all__) <= set(dir(rv))
    for name in rv.__all__:
        assert getattr(rv, name) is not None
    assert callable(rv.simulate) and rv.simulate.__module__ == "railvib.simulate"
    assert rv.Scenario.__name__ == "Scenario"


def test_kernels_and_laws_import_without_numba():
    modules = loaded_after("import railvib._kernels, railvib.laws.dispatch, railvib.contact")
    assert not heavy(modules, ("numba",))


def test_a_cold_kernel_cache_is_detected_and_announced(tmp_path, monkeypatch, caplog):
    from railvib import _kernels

    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path))  # an empty cache
    assert _kernels.cache_is_cold()
    with caplog.at_level(logging.INFO, logger="railvib"):
        _kernels._compiled(_kernels.advance_block)  # numba compiles on the first call only
    assert "first run only" in caplog.text
    index = tmp_path / "railvib_0" / "_kernels.advance_block-1.py311.nbi"
    index.parent.mkdir()
    index.touch()
    assert not _kernels.cache_is_cold()


def test_sweep_without_plots_loads_neither_matplotlib_nor_scipy_stats(tmp_path):
    """``railvib sweep --no-plots`` (issue 17) writes the tables and sweep.nc only, so it needs
    neither matplotlib (~1 s of start-up) nor scipy.stats (study designs)."""
    scenario = tmp_path / "bridge.yaml"
    scenario.write_text(
        "bridge: {type: simply_supported_beam, span: 20 m, bending_stiffness: 2.43e10,\n"
        "         mass_per_length: 15 t/m, damping_ratio: 0.01, modes: 3}\n"
        "train: HSLM-A1\nspeed: 200 km/h\nsolver: {after_exit: 0.2 s}\n"
    )
    out = tmp_path / "out"
    modules = loaded_after(CLI, "sweep", str(scenario), "--vary", "speed=200,210km/h",
                           "--no-plots", "--out", str(out))  # fmt: skip
    assert "railvib.studies.batched" in modules
    assert not heavy(modules, ("matplotlib", "scipy.stats"))
    assert (out / "sweep.nc").is_file() and (out / "checks.csv").is_file()
    assert not list(out.glob("*.png"))
