"""Recording a run block by block (railvib.results.record, railvib.io.result_sinks):
``output.channels``, ``output.decimate`` and streaming into a netCDF file.

References (each a second path to the same numbers, so agreement is exact or to round-off):

* the file a run streams into holds the same samples as the in-memory Dataset of the same run:
  equal bit for bit (xarray.testing.assert_equal; netCDF-4 stores float64 and int8 booleans
  losslessly), attributes equal but the creation time;
* a decimated run (decimate = k) is every k-th sample of the full run, steps 0, k, 2k …, exactly
  (the integrator is the same; only what is kept differs), across the integrator's block edges
  (blocks of 1 + 1024 steps; k = 3 does not divide 1024);
* selected channels equal the full run's, and the energy balance, contact-loss count and
  longitudinal-drift check use every step whatever is recorded (equal attributes);
* the working set: tracemalloc's peak while recording, less the result's own bytes, is the same
  for a run 3.9× as long (7601 and 29601 steps; within 5 % + 64 KiB; measured 2.94 and 2.97 MB,
  and 4.19 and 4.22 MB streamed into a file, whose peak holds no result). The former recorder,
  which held every block and their concatenation, measured 5.4 and 20.8 MB: this test fails
  for it.
"""

from __future__ import annotations

import gc
import tracemalloc
import warnings

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

import railvib as rv
from railvib.assembly import assemble
from railvib.channels import CHANNELS
from railvib.cli import app
from railvib.laws import LAWS
from railvib.post import run_table
from railvib.post.energy import CHUNK, energy_balance
from railvib.post.plotting import save_standard_plots
from railvib.post.run_checks import run_checks
from railvib.results import record
from railvib.solvers import integrate

BEAM = {"type": "simply_supported_beam", "span": 20.0, "bending_stiffness": 8.0e9,
        "mass_per_length": 2300.0, "damping_ratio": 0.02, "modes": 4}  # fmt: skip
STOP_CAR = {"type": "quarter_car", "body_mass": 4000.0, "wheel_mass": 800.0, "stiffness": 1.2e6,
            "damping": 2e4, "bump_stop": {"clearance": 0.0005, "stiffness": 5e6}}  # fmt: skip
DIP = {"defects": [{"type": "cosine_dip", "position": 5.0, "length": 1.0, "depth": 0.004}]}


def stop_car_run(**solver) -> rv.Scenario:
    """A quarter car with a bump stop (a law channel) and Hertz contact over a dip on a beam."""
    return rv.Scenario(bridge=BEAM, train=[STOP_CAR], speed=25.0, irregularity=DIP,
                       contact={"type": "hertz", "wheel_radius": 0.45},
                       solver={"time_step": 5e-4, "after_exit": 0.1} | solver)  # fmt: skip


def track_run() -> rv.Scenario:
    """examples/rails_on_pads.yaml, shortened: rail, pad and sleeper channels."""
    scenario = rv.load_scenario("examples/rails_on_pads.yaml").model_dump(exclude_none=True)
    scenario["solver"] |= {"duration": 0.12, "time_step": 1e-4}
    return rv.Scenario(**scenario)


def _same_attrs(a: xr.Dataset, b: xr.Dataset, *, skip=("created",)) -> None:
    keys = (set(a.attrs) | set(b.attrs)) - set(skip)
    for key in keys:
        np.testing.assert_array_equal(a.attrs[key], b.attrs[key], err_msg=key)


@pytest.mark.parametrize("scenario", [stop_car_run, track_run])
def test_the_streamed_file_equals_the_in_memory_dataset(scenario, tmp_path):
    system = assemble(scenario())
    memory = record(integrate(system))
    streamed = record(integrate(system), path=tmp_path / "results.nc")
    assert not isinstance(streamed.contact_force.variable._data, np.ndarray)  # lazy, on disk
    xr.testing.assert_equal(streamed.load(), memory)
    _same_attrs(streamed, memory)
    assert set(memory.data_vars) <= set(CHANNELS)
    assert memory.sizes["time"] > 1025  # more than one integrator block


def test_a_decimated_run_is_every_kth_sample_of_the_full_run():
    system = assemble(stop_car_run())
    full = record(integrate(system))
    for k in (3, 1000):
        thinned = record(integrate(system), decimate=k)
        expected = full.isel(time=slice(None, None, k))
        xr.testing.assert_identical(thinned.drop_attrs(), expected.drop_attrs())
        assert thinned.attrs["decimate"] == k
        _same_attrs(thinned, full, skip=("created", "decimate"))  # energy: every step
    with pytest.raises(rv.ModelError, match="output.decimate"):
        record(integrate(system), decimate=0)


def test_selected_channels_equal_the_full_runs_and_downstream_skips_the_rest(tmp_path):
    system = assemble(stop_car_run())
    full = record(integrate(system))
    chosen = ["contact_force", "bridge_modal_acceleration", "stop_engaged"]
    part = record(integrate(system), channels=chosen)
    # station_shape and deck_shape share the mode dimension with the modal accelerations
    assert set(part.data_vars) == set(chosen) | {"station_shape", "deck_shape"}
    for name in part.data_vars:
        xr.testing.assert_identical(part[name], full[name])
    _same_attrs(part, full)
    assert "vehicle_dof" not in part.coords  # the coordinates of unrecorded dims are dropped
    rows = run_table(part)
    assert set(rows.quantity) == {"min contact force", "max contact force",
                                  "energy balance residual"}  # fmt: skip
    assert save_standard_plots(part, tmp_path) == []  # no plot has its channels
    assert [c.name for _, c in run_checks(part)] == [
        "wheel unloading ΔQ/Q0 (contact kept while ≤ 1)"]
    with pytest.raises(rv.ModelError, match="energy balance needs vehicle_displacement"):
        energy_balance(part, system)
    with pytest.raises(rv.ModelError, match="output.decimate = 2"):
        energy_balance(record(integrate(system), decimate=2), system)
    with pytest.raises(rv.ModelError, match="bridge_displacement.*did not record"):
        rv.post.max_deflection(part)


def test_channel_names_are_checked_against_the_catalogue_and_the_model():
    with pytest.raises(rv.ModelError) as error:
        rv.Scenario(bridge=BEAM, train=[STOP_CAR], speed=25.0,
                    output={"channels": ["contact_force", "bridge_dispacement"]})  # fmt: skip
    text = str(error.value)
    assert "output.channels" in text and "'bridge_dispacement'" in text
    assert "bridge_displacement" in text  # the valid names are listed
    with pytest.raises(rv.ModelError, match="output.decimate"):
        rv.Scenario(bridge=BEAM, train=[STOP_CAR], speed=25.0, output={"decimate": 0})
    no_track = stop_car_run().model_copy(update={"output": rv.OutputSettings(
        channels=["pad_force"])})  # fmt: skip
    with pytest.raises(rv.ModelError, match="output.channels: 'pad_force' not recorded.*it has"):
        rv.simulate(no_track)


def test_every_law_channel_is_in_the_catalogue():
    for law in LAWS:
        names = law.channels(np.zeros(1), np.zeros(1), np.zeros(16))
        assert set(names) <= set(CHANNELS), law.__name__


def _working_set(scenario: rv.Scenario, path=None) -> int:
    """tracemalloc's peak while recording, less the bytes of the result held in memory."""
    stream = integrate(assemble(scenario))
    gc.collect()
    tracemalloc.start()
    try:
        ds = record(stream, path=path)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    return peak - (0 if path is not None else ds.nbytes)


def test_the_recorders_working_set_does_not_grow_with_the_run(tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for path in (None, tmp_path / "warm.nc"):  # compiled, caches warm, modules imported
            record(integrate(assemble(stop_car_run())), path=path)
        short, long = stop_car_run(after_exit=3.0), stop_car_run(after_exit=14.0)
        steps = (len(integrate(assemble(short))), len(integrate(assemble(long))))
        assert steps[1] > 3.8 * steps[0] > 3.5 * CHUNK  # past the first windows
        memory = [_working_set(s) for s in (short, long)]
        streamed = [_working_set(s, tmp_path / f"{i}.nc") for i, s in enumerate((short, long))]
    slack = 64 * 2**10
    assert memory[1] <= 1.05 * memory[0] + slack, memory
    assert streamed[1] <= 1.05 * streamed[0] + slack, streamed


def test_railvib_run_streams_the_requested_channels(tmp_path):
    scenario = stop_car_run().model_dump(mode="json", exclude_none=True)
    scenario["output"] = {"channels": ["bridge_displacement", "contact_force"], "decimate": 4}
    path = tmp_path / "run.yaml"
    path.write_text(rv.Scenario(**scenario).model_dump_json(), encoding="utf-8")
    result = CliRunner().invoke(app, ["run", str(path), "--out", str(tmp_path / "o")])
    assert result.exit_code == 0, result.output
    ds = rv.read_results(tmp_path / "o" / "results.nc")
    assert {"bridge_displacement", "contact_force"} <= set(ds.data_vars)
    assert "vehicle_acceleration" not in ds and ds.attrs["decimate"] == 4
    assert (tmp_path / "o" / "midspan_deflection.png").exists()
