"""Batched coupled sweeps equal one-by-one ``simulate`` runs (issue 17).

Reference: ``case_summary(simulate(...))`` of each speed, the one-by-one path (every channel
recorded). The batched path (``StateStream.fold_maxima``) steps each speed with the same kernel
(``railvib._kernels.advance_block``) from the same constants and folds the maxima in the kernel
instead of recording, so the summaries must agree to round-off (the maxima of the recorded
channels are computed in NumPy by other sums); the tolerance is 1e-10 relative. Property
(hypothesis): random speeds, damping and HHT-α for a multibody car (pitch-plane car: rigid
wheels, linear suspension) and for a quarter car on Hertz contact with a nonlinear bump stop
driven into its stop by a rail dip (modified Newton iterations; the test checks that the stop
engages, so the nonlinear branch is exercised), and a quarter car with stick–slip friction (a
law with a state, committed per step; the test checks that it both sticks and slips). The speeds
are independent: any number of threads gives identical results.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import xarray as xr
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

import railvib as rv
from railvib.errors import RailvibWarning
from railvib.studies.coupled_batch import coupled_batch_obstacle, coupled_speed_summary
from railvib.studies.fields import with_field
from railvib.studies.sweep import case_summary

BEAM = {"type": "simply_supported_beam", "span": 20.0, "bending_stiffness": 1.2e10,
        "mass_per_length": 8000.0, "modes": 4}  # fmt: skip
CAR = {"type": "pitch_plane_car"}
QUARTER = {"type": "quarter_car", "body_mass": 4000.0, "wheel_mass": 800.0,
           "stiffness": 1.2e6, "damping": 2e4,
           "bump_stop": {"clearance": 0.004, "stiffness": 5e6}}  # fmt: skip
FRICTION = {"type": "quarter_car", "body_mass": 4000.0, "wheel_mass": 800.0,
            "stiffness": 1.2e6, "damping": 5e3,
            "friction": {"force": 2e3, "stick_stiffness": 5e6}}  # fmt: skip
DIP = {"defects": [{"type": "cosine_dip", "position": 8.0, "length": 1.0, "depth": 0.01}]}


def scenario(vehicle: str, damping: float, alpha: float) -> rv.Scenario:
    bridge = BEAM | {"damping_ratio": damping}
    solver = {"after_exit": 0.2} | ({"method": "hht", "alpha": alpha} if alpha else {})
    if vehicle == "car":
        return rv.Scenario(bridge=bridge, train=[CAR, CAR | {"position": 25.0}], speed=30.0,
                           solver=solver)  # fmt: skip
    if vehicle == "friction":
        return rv.Scenario(bridge=bridge, train=[FRICTION], speed=30.0, irregularity=DIP,
                           solver=solver)  # fmt: skip
    return rv.Scenario(bridge=bridge, train=[QUARTER], speed=30.0, irregularity=DIP,
                       contact={"type": "hertz", "wheel_radius": 0.45},
                       solver=solver)  # fmt: skip


def one_by_one(model: rv.Scenario, speeds) -> xr.Dataset:
    runs = [case_summary(rv.simulate(with_field(model, "speed", v))) for v in speeds]
    return xr.concat(runs, dim="speed")


def assert_same(batched: xr.Dataset, reference: xr.Dataset) -> None:
    assert sorted(batched.data_vars) == sorted(reference.data_vars)
    for name in reference.data_vars:
        np.testing.assert_allclose(batched[name].values, reference[name].values, rtol=1e-10,
                                   atol=0, err_msg=name)  # fmt: skip
        for dim in reference[name].dims:
            if dim in reference.coords:
                np.testing.assert_array_equal(batched[dim].values, reference[dim].values)


@pytest.mark.parametrize("vehicle", ["car", "quarter", "friction"])
@settings(max_examples=3, deadline=None, suppress_health_check=[HealthCheck.too_slow],
          phases=[Phase.explicit, Phase.reuse, Phase.generate])  # no shrinking: runs are slow
@given(speeds=st.lists(st.floats(15.0, 60.0), min_size=1, max_size=2),
       damping=st.floats(0.0, 0.03), alpha=st.sampled_from([0.0, -0.1]))  # fmt: skip
def test_batched_coupled_sweep_equals_one_by_one_runs(vehicle, speeds, damping, alpha):
    model = scenario(vehicle, damping, alpha)
    assert coupled_batch_obstacle(model) is None
    assert_same(coupled_speed_summary(model, speeds), one_by_one(model, speeds))


def test_the_bump_stop_engages_so_the_nonlinear_iterations_run():
    model = scenario("quarter", 0.01, 0.0)
    run = rv.simulate(with_field(model, "speed", 40.0))
    assert bool(run.stop_engaged.any())
    assert_same(coupled_speed_summary(model, [40.0]), one_by_one(model, [40.0]))


def test_stick_slip_friction_sticks_and_slips_and_its_state_is_committed_as_one_by_one():
    model = scenario("friction", 0.01, 0.0)
    run = rv.simulate(with_field(model, "speed", 40.0))
    force = np.abs(run.element_force.sel(element="vehicle[0].suspension.friction").values)
    assert (force < 0.99 * 2e3).any() and (force > 0.999 * 2e3).any()  # sticks and slips
    assert_same(coupled_speed_summary(model, [40.0]), one_by_one(model, [40.0]))


def test_any_number_of_threads_gives_identical_results():
    model = scenario("car", 0.01, 0.0)
    speeds = [20.0, 31.0, 42.0, 55.0]
    serial = coupled_speed_summary(model, speeds, threads=1)
    threaded = coupled_speed_summary(model, speeds, threads=3)
    xr.testing.assert_identical(serial, threaded)


def test_sweep_takes_the_coupled_path_without_warning_and_equals_batch_false():
    model = scenario("car", 0.01, 0.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RailvibWarning)
        swept = rv.studies.sweep(model, {"speed": [25.0, 35.0]}, executor="threads", workers=2)
    assert_same(swept, rv.studies.sweep(model, {"speed": [25.0, 35.0]}, batch=False))


def test_a_continuous_beam_with_nodal_shapes_in_the_kernel_equals_one_by_one():
    """A two-span FE beam: its Hermite-element shapes are evaluated in the step loop
    (``WheelShapes`` NODAL) in both paths."""
    continuous = {"type": "continuous_beam", "spans": [10.0, 12.0], "bending_stiffness": 8e9,
                  "mass_per_length": 3000.0, "elements_per_span": 6, "modes": 3}  # fmt: skip
    model = rv.Scenario(bridge=continuous, train=[QUARTER], speed=30.0,
                        solver={"after_exit": 0.1})  # fmt: skip
    assert coupled_batch_obstacle(model) is None
    assert_same(coupled_speed_summary(model, [25.0, 30.0]), one_by_one(model, [25.0, 30.0]))


def test_what_the_folded_maxima_do_not_cover_runs_one_by_one_and_says_so():
    wheelset = {"type": "wheelset", "mass": 1300.0, "yaw_inertia": 688.0, "axle_load": 1e5,
                "rolling_radius": 0.46, "conicity": 0.15, "contact_lateral_spacing": 1.5,
                "lateral_stiffness": 5e5, "yaw_stiffness": 2e6}  # fmt: skip
    model = rv.Scenario(bridge=BEAM, train=[wheelset], speed=30.0,
                        creep={"type": "kalker_linear", "rail_profile_radius": 0.3},
                        solver={"after_exit": 0.1})  # fmt: skip
    assert "section values" in coupled_batch_obstacle(model)
    with pytest.warns(RailvibWarning, match="one at a time.*section values"):
        swept = rv.studies.sweep(model, {"speed": [25.0, 30.0]})
    assert_same(swept, rv.studies.sweep(model, {"speed": [25.0, 30.0]}, batch=False))
    with pytest.raises(rv.ModelError, match="batched coupled path"):
        coupled_speed_summary(model, [25.0])
