"""Sweeps: the batched moving-force path equals one run per speed; grids, labels and errors.

The batched path advances all speeds together but keeps each speed's own time grid and the same
update formula as the general integrator, so the summaries must agree to 1e-10 relative
(issue acceptance; observed ~1e-15).
"""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

import railvib as rv
from conftest import scenario
from railvib.studies import batched_speed_summary, case_summary, sweep

BRIDGE = {"type": "simply_supported_beam", "span": 20.0, "bending_stiffness": 8e9,
          "mass_per_length": 15e3, "damping_ratio": 0.01, "modes": 3}  # fmt: skip
TRAIN = [{"type": "moving_force", "load": 170e3, "position": d} for d in (0.0, 2.5, 18.0, 20.5)]
SPEEDS = [f"{v} km/h" for v in (120, 180, 240, 300, 360)]


def moving_forces(**solver):
    return scenario(TRAIN, 50.0, bridge=BRIDGE, solver={"after_exit": 0.5, **solver})


@pytest.mark.parametrize("solver", [{}, {"method": "hht", "alpha": -0.1, "time_step": 1e-3}])
def test_batched_equals_one_by_one(solver):
    model = moving_forces(**solver)
    batched = sweep(model, {"speed": SPEEDS})
    serial = sweep(model, {"speed": SPEEDS}, batch=False)
    for name in batched.data_vars:
        scale = float(abs(serial[name]).max())
        assert float(abs(batched[name] - serial[name]).max()) <= 1e-10 * scale, name


def test_batched_summary_equals_case_summary_of_simulate_and_plain_path():
    model = moving_forces()
    speeds = np.array([40.0, 75.0, 110.0])
    compiled = batched_speed_summary(model, speeds, cutoff_frequency=30.0)
    plain = batched_speed_summary(model, speeds, cutoff_frequency=30.0, compiled=False)
    for v in speeds:
        one = case_summary(rv.simulate(model.model_copy(update={"speed": v})), 30.0)
        for name in ("max_deflection", "dynamic_amplification", "max_deck_acceleration"):
            for batch in (compiled, plain):
                np.testing.assert_allclose(batch[name].sel(speed=v), one[name], rtol=1e-10)


def test_grid_over_fields_and_vehicles_fall_back_to_the_executor():
    model = scenario([{"type": "sprung_mass", "mass": 5750.0, "stiffness": 1595e3}], 30.0,
                     bridge=BRIDGE, solver={"after_exit": 0.1, "time_step": 1e-3})  # fmt: skip
    result = sweep(model, {"speed": [20.0, 30.0], "bridge.damping_ratio": [0.0, 0.02],
                           "train[0].mass": ["5 t", "6 t"]})  # fmt: skip
    for dim in ("speed", "bridge.damping_ratio", "train[0].mass"):
        assert result.sizes[dim] == 2
    assert "max_vehicle_acceleration" in result
    heavier = rv.studies.with_field(model, "train[0].mass", "6 t")
    heavier = rv.studies.with_field(heavier, "bridge.damping_ratio", 0.0)
    one = rv.simulate(rv.studies.with_field(heavier, "speed", 30.0))
    expected = float(rv.post.max_deflection(one, 10.0))
    got = result.max_deflection.sel(speed=30.0, station=10.0)
    got = got.sel({"bridge.damping_ratio": 0.0, "train[0].mass": "6 t"})
    assert float(got) == pytest.approx(expected, rel=1e-12)


def test_process_pool_gives_the_serial_result():
    model = scenario([{"type": "quarter_car", "body_mass": 5000.0, "wheel_mass": 800.0,
                       "stiffness": 1e6}], 30.0, bridge=BRIDGE,
                     solver={"after_exit": 0.0, "time_step": 1e-3})  # fmt: skip
    serial = sweep(model, {"speed": [20.0, 35.0]}, executor="serial")
    pooled = sweep(model, {"speed": [20.0, 35.0]}, executor="process", workers=2)
    xr.testing.assert_allclose(serial, pooled, rtol=1e-12)


def test_unknown_field_and_executor_are_errors():
    with pytest.raises(rv.ModelError, match="no field 'bridge.spam'"):
        sweep(moving_forces(), {"bridge.spam": [1.0]})
    with pytest.raises(rv.ModelError, match="executor"):
        sweep(scenario([{"type": "moving_mass", "mass": 1e3}], 30.0, bridge=BRIDGE),
              {"speed": [20.0]}, executor="cluster")  # fmt: skip
    with pytest.raises(rv.ModelError, match="speed"):
        sweep(moving_forces(), {"speed": ["-5 km/h"]})


def test_resume_skips_finished_cases():
    model = moving_forces()
    finished = []
    first = sweep(model, {"speed": SPEEDS[:2], "bridge.damping_ratio": [0.01, 0.02]},
                  on_case=lambda case, result: finished.append((case.index, result)))  # fmt: skip
    resumed = sweep(
        model, {"speed": SPEEDS[:2], "bridge.damping_ratio": [0.01, 0.02]},
        done=dict(finished[:1]), on_case=lambda case, _: finished.append(case.index),
    )  # fmt: skip
    assert finished[-1] == 1 and len(finished) == 3
    xr.testing.assert_identical(first, resumed)
