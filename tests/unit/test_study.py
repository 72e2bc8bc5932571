"""Studies (issue 15): designs from one root seed, the content-keyed store with resume and
shards, failures recorded, and the same results on every executor.

The cases are a sprung mass on a 20 m beam with three modes over a short FRA-5 profile
(~15 ms each). Identity is exact (``xarray.testing.assert_identical``): a case is computed
from its resolved scenario alone, so neither the executor nor the order can change a bit.
"""

from __future__ import annotations

import os
import signal
from functools import partial
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import railvib as rv
from railvib.studies import FactorDesign, MemoryStore, Study, StudyStore, run_study, runner
from railvib.studies.runner import evaluate_cases, parse_shard, unique_cases
from railvib.studies.study import stream

BRIDGE = {"type": "simply_supported_beam", "span": 20.0, "bending_stiffness": 8e9,
          "mass_per_length": 15e3, "damping_ratio": 0.01, "modes": 3}  # fmt: skip
BASE = rv.Scenario(bridge=BRIDGE, train=[{"type": "sprung_mass", "mass": 5750.0,
                                          "stiffness": 1595e3}],
                   speed=30.0, irregularity={"psd": "FRA-5", "seed": 1},
                   solver={"after_exit": 0.1, "time_step": 1e-3})  # fmt: skip


def monte_carlo(samples: int = 8, **changes) -> Study:
    return Study(scenario=BASE, design="monte_carlo", samples=samples, seed=7,
                 factors={"irregularity.seed": "realisation",
                          "bridge.damping_ratio": {"type": "uniform", "low": 0.01,
                                                   "high": 0.03}}, **changes)  # fmt: skip


# -- designs ----------------------------------------------------------------------------------
def test_streams_are_the_nodes_of_one_spawn_tree():
    """stream(s, 1, 4) is SeedSequence(s).spawn(2)[1].spawn(5)[4] (numpy's spawn keys)."""
    tree = np.random.SeedSequence(7).spawn(2)[1].spawn(5)[4]
    assert np.array_equal(stream(7, 1, 4).generate_state(4), tree.generate_state(4))


def test_a_monte_carlo_sample_does_not_depend_on_the_number_of_samples():
    few, many = monte_carlo(5).sample_values(), monte_carlo(12).sample_values()
    assert few == many[:5]
    seeds = [v["irregularity.seed"] for v in many]
    assert len(set(seeds)) == len(seeds) and all(0 <= s < 2**63 for s in seeds)
    damping = np.array([v["bridge.damping_ratio"] for v in many])
    assert np.all((damping >= 0.01) & (damping <= 0.03))


def test_grid_latin_hypercube_sobol_and_morris_sizes():
    grid = Study(scenario=BASE, design="grid", seed=3,
                 factors={"bridge.span": ["18 m", 20.0, "22 m"],
                          "irregularity.seed": {"type": "realisation", "count": 2}})  # fmt: skip
    values = grid.sample_values()
    assert len(values) == 6 and values[0]["bridge.span"] == 18.0 and values[-1]["bridge.span"] == 22
    assert grid.grid_shape() == {"bridge.span": 3, "irregularity.seed": 2}
    uniform = {"type": "uniform", "low": 0.0, "high": 1.0}
    factors = {"a": uniform, "b": uniform, "c": {"type": "normal", "mean": 0, "std": 1}}
    lhs = FactorDesign(design="latin_hypercube", samples=10, seed=1, factors=factors)
    unit = lhs.unit_samples()
    # a Latin hypercube has exactly one point in each of the n strata of every factor
    assert all(sorted(np.floor(unit[:, j] * 10).astype(int)) == list(range(10)) for j in range(3))
    sobol = FactorDesign(design="sobol", samples=16, seed=1, factors=factors)
    assert sobol.unit_samples().shape == (16 * (3 + 2), 3)  # Saltelli: N (k + 2)
    morris = FactorDesign(design="morris", samples=5, seed=1, factors={"a": uniform, "b": uniform})
    assert morris.unit_samples().shape == (5 * 3, 2)  # r (k + 1)


def test_bad_studies_name_every_problem():
    with pytest.raises(rv.ModelError) as error:
        Study(scenario=BASE, design="sobol", samples=10,
              factors={"bridge.spam": {"type": "uniform", "low": 1, "high": 2},
                       "bridge.span": [18, 20], "irregularity.seed": "realisation"})  # fmt: skip
    text = str(error.value)
    for part in ("power of 2", "seed: required", "levels are for the grid",
                 "not a scalar factor", "no field 'bridge.spam'"):  # fmt: skip
        assert part in text, part
    with pytest.raises(rv.ModelError, match="high: 1 must exceed low = 2"):
        FactorDesign(design="monte_carlo", samples=2, seed=1,
                     factors={"a": {"type": "uniform", "low": 2, "high": 1}})  # fmt: skip
    for bad in ("1/1/1", "2/2", "a/3", "-1/2"):
        with pytest.raises(rv.ModelError, match="--shard"):
            parse_shard(bad)
    assert parse_shard("1/4") == (1, 4)


# -- running, store, resume -------------------------------------------------------------------
def test_records_are_keyed_by_content_and_assembled_over_the_design():
    study = monte_carlo(4, speeds=["90 km/h", "110 km/h"])
    run = run_study(study)
    ds = run.dataset
    assert run.ran == 4 and run.failed == 0 and ds.sizes["sample"] == 4 and ds.sizes["speed"] == 2
    case = study.cases()[2]
    speed = float(ds.speed[1])
    assert speed == pytest.approx(110 / 3.6, rel=1e-15)
    one = rv.simulate(rv.studies.with_field(case.scenario, "speed", speed))
    expected = float(rv.post.max_deflection(one, 10.0))
    got = ds.max_deflection.isel(sample=2, speed=1).sel(station_name="span 1 midspan")
    assert float(got) == pytest.approx(expected, rel=1e-12)
    assert ds.attrs["seed"] == 7 and ds.attrs["scenario_sha256"] == BASE.digest()
    keys = {c.key for c in study.cases()}
    assert len(keys) == 4  # different resolved scenarios, different keys


def test_failures_are_recorded_never_stop_the_study_and_resume_retries_them(
    tmp_path, monkeypatch
):
    study = monte_carlo(5)
    keys = [c.key for c in unique_cases(study.cases())]
    store = StudyStore(tmp_path, study, keys)

    def diverging(case):
        if case.index == 3:
            raise rv.NumericalError("diverged", time=0.5, step=500, dof="bridge.mode[0]")
        return record(case)

    record = runner.case_record
    with monkeypatch.context() as patch:
        patch.setattr(runner, "case_record", diverging)
        run = run_study(study, store)
    assert (run.ran, run.failed) == (4, 1)
    assert "NumericalError: diverged" in str(run.dataset.error.isel(sample=3).values)
    assert np.isnan(run.dataset.max_deck_acceleration.isel(sample=3)).all()
    assert (tmp_path / "failures" / f"{keys[3]}.json").is_file()
    resumed = run_study(study, StudyStore(tmp_path, study, keys, resume=True))
    assert (resumed.skipped, resumed.ran, resumed.failed) == (4, 1, 0)
    assert not list((tmp_path / "failures").iterdir())
    xr.testing.assert_identical(resumed.dataset, run_study(study).dataset)


def test_the_store_refuses_to_mix_studies(tmp_path):
    study = monte_carlo(2)
    keys = [c.key for c in study.cases()]
    run_study(study, StudyStore(tmp_path, study, keys))
    with pytest.raises(rv.ModelError, match="already holds 2 record"):
        StudyStore(tmp_path, study, keys)
    other = monte_carlo(3)
    with pytest.raises(rv.ModelError, match="different study"):
        StudyStore(tmp_path, other, [c.key for c in other.cases()], resume=True)


def test_shards_together_are_the_whole_study(tmp_path):
    study = monte_carlo(5)
    keys = [c.key for c in study.cases()]
    first = run_study(study, StudyStore(tmp_path, study, keys, shard=True), shard=(0, 2))
    assert first.dataset is None and (first.ran, first.missing) == (3, 2)
    second = run_study(study, StudyStore(tmp_path, study, keys, shard=True), shard=(1, 2))
    assert second.ran == 2 and second.missing == 0
    assert len(list((tmp_path / "records").glob("*.nc"))) == 5
    xr.testing.assert_identical(second.dataset, run_study(study).dataset)


def test_a_grid_is_unstacked_to_one_dim_per_factor():
    factors = {"bridge.span": [18.0, 20.0], "bridge.damping_ratio": [0.0, 0.02]}
    study = Study(scenario=BASE, design="grid", factors=factors)
    ds = run_study(study, MemoryStore()).dataset
    assert ds.max_deck_acceleration.dims[:2] == ("bridge.span", "bridge.damping_ratio")
    assert ds.station_position.sel({"bridge.span": 18.0, "bridge.damping_ratio": 0.0,
                                    "station_name": "span 1 midspan"}) == 9.0  # fmt: skip


def test_reports_of_sobol_and_morris_studies_write_their_indices_and_plots(tmp_path):
    from railvib.studies.report import study_report

    uniform = {"type": "uniform", "low": 0.005, "high": 0.03}
    factors = {"bridge.damping_ratio": uniform,
               "bridge.mass_per_length": {"type": "uniform", "low": "12 t/m", "high": "18 t/m"}}
    for design, samples, names in (("sobol", 4, {"S1", "S1_conf", "ST", "ST_conf"}),
                                   ("morris", 3, {"mu", "mu_star", "sigma", "mu_star_conf"})):
        study = Study(scenario=BASE, design=design, samples=samples, seed=2, factors=factors,
                      response="max_deflection")  # fmt: skip
        report = study_report(study, run_study(study).dataset)
        assert names <= set(report.indices.columns) and len(report.indices) == 2
        written = {p.name for p in report.write(tmp_path)}
        assert {f"{design}.csv", f"study_{design}.png", "results.nc"} <= written
        assert not report.exceedance  # a deflection has no EN 1990 acceleration limit


# -- executors --------------------------------------------------------------------------------
@pytest.fixture(params=["spawn"])
def worker_start(request):
    """How Dask's nannies start worker processes: ``spawn`` (Dask's default): each imports
    railvib and loads the kernels itself (~15 s on 2 cores). Not ``fork``: forked from the test
    process, a worker can inherit a lock another thread holds (pytest's log capture) and hang
    for ever — seen in the full suite."""
    import dask
    import distributed  # noqa: F401 - its config defaults must exist before they are set

    with dask.config.set({"distributed.worker.multiprocessing-method": request.param}):
        yield request.param


def test_serial_process_and_dask_give_identical_results(worker_start):
    """The acceptance: serial, a 2-process pool and a 2-worker distributed.LocalCluster."""
    study = monte_carlo(6)
    serial = run_study(study).dataset
    pooled = run_study(study, executor="process", workers=2, batch_size=2).dataset
    dask = run_study(study, executor="dask", workers=2, batch_size=1).dataset
    xr.testing.assert_identical(serial, pooled)
    xr.testing.assert_identical(serial, dask)


def killing_own_worker(batch, *, marker: str, index: int):
    """evaluate_cases, but the first time case ``index`` is met, its worker process is killed
    (SIGKILL) mid-task; the marker file says it happened."""
    if any(case.index == index for case in batch) and not Path(marker).exists():
        Path(marker).write_text(str(os.getpid()))
        os.kill(os.getpid(), signal.SIGKILL)
    return evaluate_cases(batch)


@pytest.mark.slow  # a spawned cluster twice over (~40 s)
def test_a_dask_worker_killed_mid_task_loses_no_case(tmp_path, worker_start):
    study = monte_carlo(6)
    marker = tmp_path / "killed"
    keys = [c.key for c in study.cases()]
    store = StudyStore(tmp_path / "out", study, keys)
    run = run_study(study, store, executor="dask", workers=2, batch_size=1,
                    evaluate=partial(killing_own_worker, marker=str(marker), index=2))  # fmt: skip
    assert marker.exists()  # a worker did die
    assert (run.ran, run.failed, run.missing) == (6, 0, 0)
    records = sorted(p.name.removesuffix(".nc") for p in (tmp_path / "out/records").glob("*.nc"))
    assert records == sorted(keys)
    xr.testing.assert_identical(run.dataset, run_study(study).dataset)


def test_a_dead_process_pool_worker_fails_its_cases_and_resume_reruns_them(tmp_path):
    """A process pool cannot replace a dead worker: the cases it held and those still
    pending are recorded as failures (BrokenProcessPool), the study goes on to assemble, and
    --resume reruns exactly those."""
    study = monte_carlo(6)
    marker = tmp_path / "killed"
    store = StudyStore(tmp_path / "out", study)
    run = run_study(study, store, executor="process", workers=2, batch_size=1,
                    evaluate=partial(killing_own_worker, marker=str(marker), index=2))  # fmt: skip
    assert marker.exists() and run.failed >= 1 and run.ran + run.failed == 6
    assert "BrokenProcessPool" in "".join(run.dataset.error.values)
    resumed = run_study(study, StudyStore(tmp_path / "out", study, resume=True))
    assert (resumed.skipped, resumed.ran, resumed.failed) == (run.ran, run.failed, 0)
    xr.testing.assert_identical(resumed.dataset, run_study(study).dataset)


def test_joined_factor_paths_set_every_field_before_validating():
    """``a+b`` sets both fields, then validates once: a curved deck and its curve vary together
    (each alone would break the rule that the deck lies on a curve of its radius)."""
    from railvib.errors import ModelError
    from railvib.studies.fields import with_field

    base = rv.load_scenario(Path(__file__).parents[2] / "examples" / "freight_wagon_3d.yaml")
    joined = with_field(base, "alignment.segments[2].radius+bridge.radius", "800 m")
    assert joined.bridge.radius == 800.0 and joined.alignment.segments[2].radius == 800.0
    with pytest.raises(ModelError, match="must lie on a curve of its radius"):
        with_field(base, "bridge.radius", "800 m")
    with pytest.raises(ModelError, match="no field 'bridge.radios'"):
        with_field(base, "alignment.segments[2].radius+bridge.radios", "800 m")
