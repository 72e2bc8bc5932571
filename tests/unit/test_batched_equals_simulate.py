"""Batched speed sweeps equal one-by-one ``simulate`` runs (issue 10), for every bridge type.

Property (hypothesis): for random trains of moving forces (eccentric: any lateral position),
random speeds and every bridge type — simply supported, continuous (with torsion), thin-walled
(coupled lateral–torsional), curved (centrifugal radial loads, which depend on the speed), Levy
plate (off-centre track) and cable-stayed (component mode synthesis) — the
batched summary (max deflection, dynamic amplification, max deck acceleration per station)
equals ``case_summary(simulate(...))`` of each speed to 1e-9 relative. Both paths assemble
every speed through the same ``system_at_speed`` (``assemble``; ``assemble_speeds``) and read
stations through ``structure.station_shapes``; the update is the same Newmark/HHT recursion,
so only round-off may differ (observed ~1e-14).
With a track or vehicles with DOFs the sweep must fall back to one-by-one runs and say so.

The cases that failed before this change are kept as explicit regressions: a curved deck
(R = 150 m) swept from 10 to 60 m/s (batched deflection −5.1 %, acceleration −10.5 % before),
and a moving force on a track on the deck (the batched path read the rail: 4.76 against
4.40 mm).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import railvib as rv
from railvib.errors import RailvibWarning
from railvib.studies import batch_obstacle, batched_speed_summary
from railvib.studies.fields import with_field
from railvib.studies.sweep import case_summary

SOLVER = {"after_exit": 0.3}
BRIDGES = {
    "simply_supported_beam": {"type": "simply_supported_beam", "span": 20.0,
                              "bending_stiffness": 8.3e9, "mass_per_length": 2303.0,
                              "damping_ratio": 0.02, "modes": 4},
    "continuous_beam": {"type": "continuous_beam", "spans": [12.0, 15.0],
                        "bending_stiffness": 8.3e9, "mass_per_length": 2303.0,
                        "torsional_stiffness": 2e9, "polar_mass_moment": 8e3,
                        "damping_ratio": 0.01, "elements_per_span": 8, "modes": 5},
    "thin_walled_beam": {"type": "thin_walled_beam", "span": 18.0, "bending_stiffness": 8e9,
                         "lateral_bending_stiffness": 3e10, "torsional_stiffness": 1e9,
                         "warping_stiffness": 5e9, "shear_centre_offset": 0.4,
                         "mass_per_length": 3000.0, "polar_mass_moment": 4000.0,
                         "damping_ratio": 0.01, "modes": 4},
    "curved_beam": {"type": "curved_beam", "span": 25.0, "radius": 150.0,
                    "bending_stiffness": 3.0e10, "lateral_bending_stiffness": 2.0e11,
                    "torsional_stiffness": 2.5e10, "axial_stiffness": 2.0e11,
                    "mass_per_length": 1.2e4, "polar_mass_moment": 6.0e4,
                    "damping_ratio": 0.02, "modes": 4},
    "levy_plate": {"type": "levy_plate", "span": 20.0, "width": 6.0, "thickness": 0.7,
                   "youngs_modulus": 3.4e10, "density": 2500.0, "track_offset": 0.8,
                   "damping_ratio": 0.02, "modes": 5},
    "cable_stayed": {"type": "cable_stayed", "spans": [12.0, 30.0, 12.0], "width": 6.0,
                     "thickness": 0.5, "youngs_modulus": 3.4e10, "density": 2500.0,
                     "tower": {"height": 20.0, "deck_level": 5.0, "bending_stiffness": 5e11,
                               "axial_stiffness": 1e11, "mass_per_length": 1e4},
                     "cables": {"per_side": 3, "first_anchor": 3.0, "anchor_spacing": 4.0,
                                "strands": 7},
                     "deck_modes": 30, "damping_ratio": 0.02, "modes": 6},
}  # fmt: skip


def assert_batched_equals_one_by_one(scenario: rv.Scenario, speeds) -> None:
    batched = batched_speed_summary(scenario, np.array(speeds))
    for i, speed in enumerate(speeds):
        single = case_summary(rv.simulate(with_field(scenario, "speed", speed)))
        for name in ("max_deflection", "dynamic_amplification", "max_deck_acceleration"):
            np.testing.assert_allclose(batched[name].isel(speed=i).values, single[name].values,
                                       rtol=1e-9, atol=0, err_msg=name)  # fmt: skip
        np.testing.assert_array_equal(batched.station_name.values, single.station_name.values)


forces = st.lists(
    st.tuples(st.floats(50e3, 200e3), st.floats(0.0, 12.0), st.floats(-1.0, 1.0)),
    min_size=1, max_size=3,
)  # fmt: skip


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(kind=st.sampled_from(sorted(BRIDGES)), train=forces,
       speeds=st.lists(st.floats(10.0, 70.0), min_size=1, max_size=3),
       rough=st.booleans())  # fmt: skip
def test_batched_summary_equals_simulate_for_every_bridge_type(kind, train, speeds, rough):
    vehicles = [{"type": "moving_force", "load": p, "position": d, "lateral": y}
                for p, d, y in train]  # fmt: skip
    fields = {"irregularity": {"psd": "FRA-5", "seed": 3}} if rough else {}
    scenario = rv.Scenario(bridge=BRIDGES[kind], train=vehicles, speed=speeds[0],
                           solver=SOLVER, **fields)  # fmt: skip
    assert batch_obstacle(scenario) is None
    assert_batched_equals_one_by_one(scenario, speeds)


def test_curved_deck_sweep_equals_one_by_one_runs():
    """Regression: the batched path once kept the centrifugal loads of the scenario's speed."""
    scenario = rv.Scenario(bridge=BRIDGES["curved_beam"] | {"modes": 6}, speed=10.0,
                           train=[{"type": "moving_force", "load": 150e3}], solver=SOLVER)
    assert_batched_equals_one_by_one(scenario, [10.0, 35.0, 60.0])


@pytest.mark.parametrize("kind", ["simply_supported_beam", "thin_walled_beam", "curved_beam"])
def test_forcing_in_the_kernel_equals_the_numpy_forcing(kind):
    """Sine-mode decks have their load rows Σ_w P_w φ_j(x_w(t_k)) evaluated in the compiled
    kernel (closed-form sines); the result must equal the numpy forcing (``closed_form=False``)
    to 1e-12 relative, for eccentric forces on a deck that twists (thin-walled) too. A curved
    deck's speed-dependent radial loads keep the numpy forcing (both paths the same)."""
    from railvib.studies.batched import sine_forcing_applies

    train = [{"type": "moving_force", "load": 170e3, "position": 0.0, "lateral": 0.7},
             {"type": "moving_force", "load": 90e3, "position": 3.1, "lateral": -0.2},
             {"type": "moving_force", "load": 120e3, "position": 11.5}]  # fmt: skip
    scenario = rv.Scenario(bridge=BRIDGES[kind], train=train, speed=20.0, solver=SOLVER)
    assert sine_forcing_applies(rv.assemble(scenario)) == (kind != "curved_beam")
    speeds = ["72 km/h", 33.3, 61.0]
    kernel = batched_speed_summary(scenario, speeds)
    numpy = batched_speed_summary(scenario, speeds, closed_form=False)
    python = batched_speed_summary(scenario, speeds[:1], compiled=False)
    for name in ("max_deflection", "dynamic_amplification", "max_deck_acceleration"):
        np.testing.assert_allclose(kernel[name].values, numpy[name].values, rtol=1e-12,
                                   atol=0, err_msg=name)  # fmt: skip
        np.testing.assert_allclose(python[name].values, numpy[name].values[:1], rtol=1e-12,
                                   atol=0, err_msg=name)  # fmt: skip
    np.testing.assert_array_equal(kernel.speed.values, [20.0, 33.3, 61.0])


TRACK = {"type": "rails_on_pads", "rails": 1, "cutoff_frequency": 300.0,
         "support": {"pads": {"stiffness": 1e8, "damping": 3e4}}}  # fmt: skip


def test_a_track_falls_back_to_one_by_one_runs_and_says_so():
    """Regression: with a track the batched path read the rail instead of the deck."""
    scenario = rv.Scenario(bridge=BRIDGES["simply_supported_beam"] | {"span": 8.0}, speed=20.0,
                           train=[{"type": "moving_force", "load": 100e3}], track=TRACK,
                           solver=SOLVER)  # fmt: skip
    assert "track" in batch_obstacle(scenario)
    with pytest.warns(RailvibWarning, match="one at a time.*track"):
        swept = rv.studies.sweep(scenario, {"speed": [20.0, 30.0]})
    for speed in (20.0, 30.0):
        single = case_summary(rv.simulate(with_field(scenario, "speed", speed)))
        np.testing.assert_allclose(swept.max_deflection.sel(speed=speed).values,
                                   single.max_deflection.values, rtol=1e-12)  # fmt: skip
    with pytest.raises(rv.ModelError, match="cannot be batched"):
        batched_speed_summary(scenario, np.array([20.0]))


def test_vehicles_with_dofs_are_not_batched():
    scenario = rv.Scenario(bridge=BRIDGES["simply_supported_beam"], speed=20.0,
                           train=[{"type": "sprung_mass", "mass": 5e3, "stiffness": 1e6}])
    assert "sprung_mass" in batch_obstacle(scenario)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RailvibWarning)
        rv.studies.sweep(scenario, {"speed": [20.0]})  # one speed: nothing to announce


def test_windowed_sine_forcing_equals_the_numpy_forcing_and_one_by_one_runs():
    """The kernel's forcing (issue 17): the wheels on the deck as one run by increasing
    distance, updated only at the steps where a wheel enters or leaves (found from the closed
    form, then by the exact test), sums rebuilt there, sines from phasors exact every 64 steps
    and rotated in between. Reference: the numpy forcing Σ_w P_w φ_j(v t_k − d_w) over every
    step (``closed_form=False``) to 1e-12 relative, and one-by-one ``simulate`` runs to 1e-9.
    Cases that a sliding window could get wrong: forces given out of order, two at the same
    position, an approach before the deck, a run cut by ``solver.duration`` with forces still
    on the deck, a long free vibration (2 s, ~40 000 steps at 5 m/s: the phasor rotation's
    round-off) and speeds whose steps land exactly on an entry."""
    train = [{"type": "moving_force", "load": 120e3, "position": 7.3, "lateral": 0.4},
             {"type": "moving_force", "load": 80e3, "position": 0.0},
             {"type": "moving_force", "load": 95e3, "position": 7.3, "lateral": -0.6},
             {"type": "moving_force", "load": 60e3, "position": 2.25}]  # fmt: skip
    bridge = BRIDGES["thin_walled_beam"]
    cases = [({"after_exit": 2.0, "approach": 3.0}, [5.0, 22.5, 64.0]),
             ({"duration": 0.6, "approach": 1.0}, [20.0, 40.0])]  # fmt: skip
    for solver, speeds in cases:
        scenario = rv.Scenario(bridge=bridge, train=train, speed=speeds[0], solver=solver)
        kernel = batched_speed_summary(scenario, speeds)
        numpy = batched_speed_summary(scenario, speeds, closed_form=False)
        for name in ("max_deflection", "dynamic_amplification", "max_deck_acceleration"):
            np.testing.assert_allclose(kernel[name].values, numpy[name].values, rtol=1e-12,
                                       atol=0, err_msg=f"{solver} {name}")  # fmt: skip
        assert_batched_equals_one_by_one(scenario, speeds[1:])


def test_speed_free_assembly_equals_assemble_at_each_speed():
    """``assemble_speeds`` builds the speed-independent parts once per case and the rest per
    speed by the same code as ``assemble``: every field of its systems equals that of
    ``assemble`` of the scenario at that speed (provenance included), for a curved deck, whose
    centrifugal loads depend on the speed, and a rough track (the rails span the run)."""
    from dataclasses import fields

    from railvib.assembly.build import assemble_speeds

    scenario = rv.Scenario(bridge=BRIDGES["curved_beam"], speed=10.0, solver=SOLVER,
                           train=[{"type": "moving_force", "load": 150e3},
                                  {"type": "moving_force", "load": 90e3, "position": 4.0}],
                           irregularity={"psd": "FRA-5", "seed": 3})  # fmt: skip
    speeds = [12.0, 47.5]
    for system, speed in zip(assemble_speeds(scenario, speeds), speeds, strict=True):
        alone = rv.assemble(with_field(scenario, "speed", speed))
        for field in fields(system):
            mine, theirs = getattr(system, field.name), getattr(alone, field.name)
            if field.name == "provenance":
                assert dict(mine) == dict(theirs)
            elif isinstance(mine, np.ndarray):
                np.testing.assert_array_equal(mine, theirs, err_msg=field.name)
            elif field.name in ("structure", "bridge", "rail_profiles", "rail_lateral_profiles",
                                "vehicle_dofs", "rail", "curve"):
                continue  # objects without equality: compared through what they produce
            else:
                assert mine == theirs, field.name
        assert system.speed == speed and system.wheel_radial_load.any()
        x = np.linspace(-5.0, 30.0, 7)
        np.testing.assert_array_equal(system.rail_profiles[0].at(x),
                                      alone.rail_profiles[0].at(x))
        np.testing.assert_array_equal(system.structure.station_shapes(system.stations),
                                      alone.structure.station_shapes(alone.stations))
