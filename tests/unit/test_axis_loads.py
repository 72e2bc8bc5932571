"""Loads on the track axis leave the antisymmetric track modes out (``axis_loads``).

Reference (an exact property, Parlett 1998 §1.3): with two identical rails the pencil is block
diagonal in the mirror's symmetric / antisymmetric basis, so its modes are those of the two
blocks. An antisymmetric mode has φ_left = −φ_right exactly (its entries are ±y/√2 of one
piece's eigenvector), so a wheel on the track axis, which reads the mean of the rails, sees
zero of it (exactly in the step loop, which sums each rail's four nodal terms before adding
the rails; to round-off in the NumPy evaluation, which adds term by term: 1e-12 of the mode's
rail shape, ~1e-13 measured): it is never excited, and a run without it is the same run.
Checked:

* the symmetric half alone gives, bit for bit, the symmetric modes of the whole solution, and
  ``mode_count`` counts them; every mode left out reads 0 on the axis;
* the step loop reads such a structure's left rail with weight 1, the same bits as the mean of
  the two equal rails: its shapes at the wheels equal the NumPy mean of the rails to 1e-13 of
  each mode's peak (the order of the sums differs), and a wheel off the axis is refused on it;
* a centred vehicle on a two-rail track gets the half by default; on the full set of modes
  the step loop's shapes of the modes left out are exactly 0 at the wheel, and the run equals
  the default one to 1e-9 of each channel's peak: the Hertz law's iterations stop at a 1e-9
  relative residual, and the order of the sums over modes differs (1e-11 measured); a
  vehicle off the axis keeps every mode.
"""

from __future__ import annotations

import numpy as np
import pytest

import railvib as rv
from railvib.assembly import physical_track_model, track_modes, track_structure
from railvib.assembly import track as track_assembly
from railvib.bridges import SimplySupportedBeam
from railvib.track import RailPads, RailsOnPads, Sleepers, Support

SUPPORT = Support(pads=RailPads(stiffness=120e6, damping=50e3),
                  sleepers=Sleepers(mass=150.0, ballast_stiffness=100e6, ballast_damping=80e3,
                                    ballast_mass=300.0, subgrade_stiffness=80e6))  # fmt: skip
TRACK = RailsOnPads(support=SUPPORT, cutoff_frequency=400.0)
DECK = SimplySupportedBeam(span=12.0, modes=4, bending_stiffness=8e9, mass_per_length=8e3)


def test_the_symmetric_half_is_the_whole_solution_less_its_antisymmetric_modes():
    model = physical_track_model(TRACK, DECK, -6.0, 18.0)
    k, m, limit = model.stiffness, model.mass, (2 * np.pi * TRACK.cutoff_frequency) ** 2
    mirror = track_assembly.track_mirror(model)
    values, vectors = track_modes.modes_below(k, m, limit, mirror=mirror)
    half, half_vectors = track_modes.modes_below(k, m, limit, mirror=mirror, antisymmetric=False)
    symmetric = np.all(mirror.matrix() @ vectors == vectors, axis=0)
    assert 0 < half.size == np.count_nonzero(symmetric) < values.size
    np.testing.assert_array_equal(half, values[symmetric])
    np.testing.assert_array_equal(half_vectors, vectors[:, symmetric])
    assert track_modes.mode_count(k, m, limit, mirror=mirror, antisymmetric=False) == half.size
    full = track_structure(TRACK, DECK, -6.0, 18.0)
    x = np.linspace(-6.0, 18.0, 2001)
    axis = full.rail_shapes(x)  # φ, φ', φ'' on the track axis
    left_out = ~np.all(mirror.matrix() @ full.modes[full.physical.free] == full.modes[
        full.physical.free], axis=0)  # fmt: skip
    assert np.count_nonzero(left_out) == values.size - half.size
    left = full.rail_shapes(x, 1.0)
    for shape, on_left in zip(axis, left, strict=True):  # zero to the round-off of the sum
        scale = np.abs(on_left).max(axis=0)
        assert np.all(np.abs(shape[:, left_out]).max(axis=0) <= 1e-12 * scale[left_out])
        assert np.all(np.abs(shape[:, ~left_out]).max(axis=0) > 1e-3 * scale[~left_out])


def scenario(lateral: float) -> rv.Scenario:
    return rv.Scenario(
        bridge=dict(type="simply_supported_beam", span=12.0, bending_stiffness=8e9,
                    mass_per_length=8e3, modes=4, damping_ratio=0.02),
        train=[{"type": "quarter_car", "body_mass": 5000.0, "wheel_mass": 800.0,
                "stiffness": 1.5e6, "damping": 2e4, "lateral": lateral}],
        speed=30.0, track=TRACK.model_dump(), contact={"type": "hertz", "wheel_radius": 0.46},
        solver={"after_exit": 0.05, "approach": 1.0},
    )  # fmt: skip


CHANNELS = ("bridge_displacement", "bridge_acceleration", "contact_force", "rail_displacement",
            "pad_force_per_rail", "vehicle_displacement", "vehicle_acceleration")


def test_a_centred_vehicle_runs_the_same_without_the_antisymmetric_modes():
    sc = scenario(0.0)
    system = rv.assemble(sc)
    layout = system.structure.layout
    assert layout.axis_loads
    mesh = layout.mesh
    full = track_structure(sc.track, DECK.model_copy(update={"damping_ratio": 0.02}),
                           mesh.start, mesh.end)  # fmt: skip
    assert full.n_modes > system.structure.n_modes
    on_full = rv.assemble(sc, structure=full)
    physical = full.physical
    symmetric = np.all(track_assembly.track_mirror(physical).matrix() @ full.modes[physical.free]
                       == full.modes[physical.free], axis=0)  # fmt: skip
    assert np.count_nonzero(symmetric) == system.structure.n_modes
    x = np.linspace(mesh.start, mesh.end, 3001)[:, None]
    for shape in on_full.shapes_at_wheels(x):  # the step loop's evaluation
        assert np.all(shape[..., ~symmetric] == 0.0)
    default, reference = rv.simulate(sc), rv.record(rv.integrate(on_full))
    for name in CHANNELS:
        peak = float(abs(reference[name]).max())
        assert peak > 0.0, name
        np.testing.assert_allclose(default[name].values, reference[name].values, rtol=0,
                                   atol=1e-9 * peak, err_msg=name)  # fmt: skip


@pytest.mark.parametrize("lateral", [0.75, -0.75])
def test_a_vehicle_off_the_axis_keeps_every_mode(lateral):
    system = rv.assemble(scenario(lateral))
    assert not system.structure.layout.axis_loads
    model = system.structure.physical
    k, m = model.stiffness, model.mass
    limit = (2 * np.pi * TRACK.cutoff_frequency) ** 2
    assert system.structure.n_modes == track_modes.mode_count(k, m, limit)


def test_the_step_loop_reads_one_rail_of_an_axis_structure_and_refuses_wheels_off_it():
    system = rv.assemble(scenario(0.0))
    structure = system.structure
    assert system.wheel_shapes.values.shape[0] == 1  # one line, weight 1
    np.testing.assert_array_equal(system.wheel_shapes.wheel_weight, [[1.0]])
    mesh = structure.layout.mesh
    x = np.linspace(mesh.start, mesh.end, 2001)
    for kernel, numpy_mean in zip(system.shapes_at_wheels(x[:, None]), structure.rail_shapes(x),
                                  strict=True):  # fmt: skip
        scale = np.abs(numpy_mean).max(axis=0)
        assert np.all(np.abs(kernel[:, 0] - numpy_mean).max(axis=0) <= 1e-13 * scale)
    with pytest.raises(rv.ModelError, match="axis_loads=False"):
        rv.assemble(scenario(0.75), structure=structure).wheel_shapes  # noqa: B018
