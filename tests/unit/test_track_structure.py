"""Track and structure as one modal subsystem (railvib.track.structure, railvib.track.tracks,
railvib.assembly.track).

References: equilibrium and the definitions of docs/theory/track.md (mass-normalised modes of
K Φ = M Φ Ω², pad force k(z_below − z_rail), the static response u = K⁻¹f). Tolerances: matrix
identities to 1e-8 relative (eigen-solver round-off); statics with every mode retained to 1e-6;
the modal static deflection must converge to the physical one as the cut-off rises.
"""

from __future__ import annotations

import numpy as np
import pytest

from railvib.assembly import physical_track_model, track_structure
from railvib.bridges import SimplySupportedBeam
from railvib.errors import ModelError
from railvib.track import (
    RailPads,
    RailsOnPads,
    RailsOnWinklerFoundation,
    Sleepers,
    Support,
    WinklerFoundation,
)

PADS = RailPads(stiffness=120e6, damping=20e3)
SLEEPERS = Sleepers(mass=150.0, ballast_stiffness=80e6, ballast_damping=40e3)


def track(**changes) -> RailsOnPads:
    data = dict(support=Support(pads=PADS, sleepers=SLEEPERS), cutoff_frequency=2000.0)
    return RailsOnPads(**(data | changes))


@pytest.fixture(scope="module")
def ground():
    return track_structure(track(), None, -6.0, 6.0)


def test_modes_are_mass_normalised_eigenvectors(ground):
    p = ground.physical
    phi = ground.modes[p.free]
    assert np.allclose(phi.T @ (p.mass @ phi), np.eye(ground.n_modes), atol=1e-8)
    residual = p.stiffness @ phi - (p.mass @ phi) * ground.circular_frequencies**2
    assert np.max(np.abs(residual)) < 1e-8 * np.max(np.abs(p.stiffness @ phi))
    assert np.all(np.diff(ground.circular_frequencies) >= 0)
    assert np.all(ground.damping_ratios > 0)


def test_rail_shapes_read_the_rail_on_the_wheels_side(ground):
    x = np.array([-2.0, 0.13, 3.7])
    left = ground.rail_shapes(x, np.full(3, 0.75))
    right = ground.rail_shapes(x, np.full(3, -0.75))
    axis = ground.rail_shapes(x, None)
    for a, b, c in zip(left, right, axis, strict=True):
        assert np.allclose(c, 0.5 * (a + b))
    eps = 1e-5
    plus, minus = (ground.rail_shapes(x + s, np.full(3, 0.75))[0] for s in (eps, -eps))
    assert np.allclose((plus - minus) / (2 * eps), left[1], atol=1e-6 * np.abs(left[1]).max())
    outside = ground.rail_shapes(np.array([-50.0, 50.0]))
    assert all(np.all(a == 0) for a in outside)
    assert np.allclose(ground.bridge.displacement_shapes(x, np.full(3, 0.75)), left[0])


def test_one_lumped_line_equals_two_rails_under_symmetric_load():
    two = physical_track_model(track(cutoff_frequency=300.0), None, -6.0, 6.0)
    one = physical_track_model(track(rails=1, cutoff_frequency=300.0), None, -6.0, 6.0)
    x = np.linspace(-3, 3, 13)
    w_one = one.static_rail_displacement(x, 0.1, 100e3)  # both rails lumped: the axle load
    for y in (0.75, -0.75):  # half of it on each rail (the rails are uncoupled on the ground)
        assert np.allclose(two.static_rail_displacement(x, 0.1, 50e3, y=y), w_one, rtol=1e-9)
    assert np.allclose(two.static_rail_displacement(x, 0.1, 100e3, y=None), w_one, rtol=1e-9)


def test_modal_static_deflection_converges_to_the_physical_one():
    x = np.array([0.0, 0.3, 1.0])
    errors = []
    for cutoff in (1000.0, 2000.0, 4000.0):
        s = track_structure(track(cutoff_frequency=cutoff), None, -6.0, 6.0)
        exact = s.static_rail_displacement(x, 0.0, 100e3, y=0.75)
        modal = s.static_rail_displacement(x, 0.0, 100e3, y=0.75, modal=True)
        errors.append(abs(modal[0] / exact[0] - 1))
    assert errors[0] > errors[1] > errors[2]
    assert errors[-1] < 0.02


@pytest.mark.parametrize("layers", [2, 3])
def test_static_pad_and_sleeper_forces_balance_the_load(layers):
    sleepers = SLEEPERS if layers == 2 else SLEEPERS.model_copy(
        update={"ballast_mass": 300.0, "subgrade_stiffness": 150e6})  # fmt: skip
    s = track_structure(track(support=Support(pads=PADS, sleepers=sleepers), cutoff_frequency=1e6),
                        None, -3.0, 3.0)  # fmt: skip
    assert s.n_modes == s.physical.free.size  # every mode retained: the statics are exact
    load = 100e3
    phi = s.rail_shapes(np.array([0.05]), np.array([0.75]), derivatives=False)[0]
    q = -load * phi / s.circular_frequencies**2
    s_k, _ = s.pad_force_shapes
    pads = s_k @ q
    assert pads.sum() == pytest.approx(load, rel=1e-6)
    assert np.all(pads[s.seat_rails == 1] == pytest.approx(0.0, abs=1e-6 * load))
    sleeper = s.sleeper_shapes @ q
    flexibility = 1 / sleepers.ballast_stiffness
    if layers == 3:
        flexibility += 1 / sleepers.subgrade_stiffness
    assert np.allclose(sleeper, -pads * flexibility, atol=1e-9 * abs(sleeper).max())
    rail = s.rail_shapes(s.seat_positions, np.where(s.seat_rails == 0, 1.0, -1.0),
                         derivatives=False) @ q  # fmt: skip
    assert np.allclose(rail - sleeper, -pads / PADS.stiffness, atol=1e-9 * abs(rail).max())


def test_supports_switch_at_the_deck_and_the_deck_gets_its_own_support():
    deck = SimplySupportedBeam(span=6.0, bending_stiffness=1e9, mass_per_length=3000.0, modes=3)
    direct = Support(pads=RailPads(stiffness=60e6))
    layout = track(bridge_support=direct).layout(deck.modal_basis(), -3.0, 9.0)
    for seat in layout.seats:
        assert seat.on_bridge == (0.0 <= seat.position <= 6.0)
        assert (seat.support == direct) == seat.on_bridge
    assert np.any(np.isclose(layout.mesh.nodes, 0.0)) and np.any(np.isclose(layout.mesh.nodes, 6))
    s = track_structure(track(bridge_support=direct), deck, -3.0, 9.0)
    assert np.all(np.isnan(s.sleeper_shapes[[seat.on_bridge for seat in layout.seats]]))
    assert s.deck_shapes(np.array([3.0])).shape == (1, s.n_modes)
    assert s.bridge.length == 6.0


def test_channels_and_coordinates(ground):
    q = np.random.default_rng(1).normal(size=(7, ground.n_modes))
    stations = np.array([-1.0, 0.1, 2.5])
    out = ground.channels(q, q, [], stations)
    assert out["rail_displacement"][0] == ("time", "rail_station")
    assert out["rail_displacement"][1].shape == (7, 3)
    assert out["pad_force_per_rail"][1].shape == (7, 2, 3)
    per_rail = out["rail_displacement_per_rail"][1]
    assert np.allclose(out["rail_displacement"][1], per_rail.mean(axis=1))
    assert np.allclose(out["pad_force"][1], out["pad_force_per_rail"][1].sum(axis=1))
    assert "sleeper_displacement" in out
    coords = ground.coords(stations)
    assert np.allclose(coords["pad_position"][1], [-0.9, 0.3, 2.7])
    lumped = track_structure(RailsOnWinklerFoundation(
        rails=1, foundation=WinklerFoundation(stiffness=1e8), cutoff_frequency=500.0),
        None, 0.0, 5.0)  # fmt: skip
    out = lumped.channels(q[:, : lumped.n_modes], q[:, : lumped.n_modes], [], stations[1:])
    assert set(out) == {"rail_displacement"}


def test_channels_equal_each_maps_own_product(ground):
    """The channels come from one product of q and one of q̇ with the stacked station maps;
    each equals its own map applied alone (the former formulas: rail shapes at the stations,
    S_k q + S_c q̇ of the nearest seat per rail, the sleeper row), to 1e-12 of its largest
    value, with leading (speed, time) axes."""
    rng = np.random.default_rng(2)
    q, qd = rng.normal(size=(2, 4, 5, ground.n_modes))
    stations = np.array([-1.0, 0.1, 2.5])
    out = ground.channels(q, qd, [], stations, lead=("speed", "time"))
    s_k, s_c = ground.pad_force_shapes
    seats = [ground.nearest_seats(stations, line) for line in (0, 1)]
    rails = [q @ ground.rail_station_shapes(stations, r).T for r in ("left", "right")]
    pads = [q @ s_k[s].T + qd @ s_c[s].T for s in seats]
    sleepers = [q @ ground.sleeper_shapes[s].T for s in seats]
    expected = {"rail_displacement": q @ ground.rail_station_shapes(stations).T,
                "pad_force": pads[0] + pads[1],
                "sleeper_displacement": (sleepers[0] + sleepers[1]) / 2,
                "rail_displacement_per_rail": np.stack(rails, axis=-2),
                "pad_force_per_rail": np.stack(pads, axis=-2),
                "sleeper_displacement_per_rail": np.stack(sleepers, axis=-2)}  # fmt: skip
    assert set(out) == set(expected)
    for name, values in expected.items():
        np.testing.assert_allclose(out[name][1], values, rtol=0,
                                   atol=1e-12 * np.abs(values).max(), err_msg=name)  # fmt: skip


def test_invalid_inputs_are_refused():
    deck = SimplySupportedBeam(span=6.0, bending_stiffness=1e9, mass_per_length=3000.0, modes=3)
    with pytest.raises(ModelError, match="cover the deck"):
        track_structure(track(), deck, 1.0, 9.0)
    with pytest.raises(ModelError, match="must exceed"):
        track_structure(track(), None, 2.0, 1.0)
    with pytest.raises(ModelError, match="both 'ballast_mass' and 'subgrade_stiffness'"):
        Sleepers(mass=150, ballast_stiffness=80e6, ballast_mass=300)
    with pytest.raises(ModelError, match="no track mode below"):
        track_structure(track(cutoff_frequency=1.0), None, 0.0, 3.0)
    with pytest.raises(ModelError, match="rail ="):
        track_structure(track(), None, 0.0, 3.0).rail_station_shapes([1.0], "middle")
    with pytest.raises(ModelError, match="elements_per_bay"):
        track(elements_per_bay=1)


def test_stiff_winkler_layer_on_a_deck_adds_the_rails_to_it():
    """A rail on a very stiff Winkler layer over the deck, hinged at the abutments, moves with
    the deck: the first frequency is the deck's with the rails' mass and EI added (1e-3)."""
    span, ei, mu = 20.0, 5e9, 2000.0
    deck = SimplySupportedBeam(span=span, bending_stiffness=ei, mass_per_length=mu, modes=4)
    track = RailsOnWinklerFoundation(foundation=WinklerFoundation(stiffness=1e11),
                                     joints="hinged", cutoff_frequency=100.0)  # fmt: skip
    s = track_structure(track, deck, -3.0, span + 3.0)
    rail = track.rail
    total = SimplySupportedBeam(span=span, bending_stiffness=ei + 2 * rail.bending_stiffness,
                                mass_per_length=mu + 2 * rail.mass_per_length, modes=1)  # fmt: skip
    assert s.circular_frequencies[0] / (2 * np.pi) == pytest.approx(total.frequency(1), rel=1e-3)
    assert s.layout.mesh.hinges and np.allclose(s.layout.mesh.nodes[list(s.layout.mesh.hinges)],
                                                [0.0, span])  # fmt: skip
