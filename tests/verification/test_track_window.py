"""The flexible-track window (``track.flexible_length`` ℓ, docs/theory/track.md §"Flexible
track window"): the track modelled over [−ℓ, L + ℓ] around the deck, the rails pinned at its
ends and the supports stiffened on a ramp over its outer half, wheels outside on rigid ground
lowered by their static sinking.

Case: one pitch-plane car (Manchester benchmark vehicle, 4 wheels, the last 21.56 m behind the
first) at 60 m/s with Hertz contact over a 15 m simply supported deck (EI = 3e10 N m², 10 t/m,
1 % damping, 4 modes) on a lumped (``rails: 1``) three-layer ballasted track (120 MN/m pads,
150 kg sleepers on 100 MN/m ballast, 300 kg ballast on 80 MN/m subgrade), track modes to
150 Hz, rails pinned; 0.1 s after the exit. The reference is the default run, whose track
covers every wheel position with a 10 m margin: [−33.9 m, 53.1 m] with a 2 m approach,
[−92.1 m, 53.1 m] with 60 m.

* Limit case: a window wider than the full coverage is clipped to it (no ramp), so the
  structure and the run are the default run's, bitwise (``np.array_equal``).
* Convergence (60 m approach: every wheel starts on rigid ground and enters the window): with
  ℓ = 10.5, 20, 40, 60 m, the midspan displacement and acceleration peaks (|max_ℓ/max_ref − 1|)
  and the contact forces while a wheel is on the deck (largest difference over the largest
  static wheel load) against the reference. Measured:

  ======  ============  ============  ===========
  ℓ       displacement  acceleration  force, deck
  ======  ============  ============  ===========
  10.5 m  6.1e-6        3.6e-2        8.0e-3
  20 m    1.9e-4        2.8e-2        2.7e-3
  40 m    2.6e-5        4.3e-3        7.4e-4
  60 m    9.2e-6        2.8e-3        2.5e-4
  ======  ============  ============  ===========

  (With the ground beyond the window at r instead of lowered by each wheel's sinking: 7.9e-5,
  4.5e-2, 6.5e-3; 8.6e-4, 2.9e-2, 3.3e-3; 1.2e-4, 4.7e-3, 9.5e-4; 6.4e-5, 2.8e-3, 6.2e-4.)

  Tolerances at 60 m: acceleration 1e-2, force 2e-3 (~3.5× measured), and each below a fifth
  of its value at 10.5 m; the force error decreasing with ℓ; the displacement peak, within
  1e-3 at every ℓ (the static deflection is local: it does not converge monotonically), below
  2e-3 at every ℓ and 3e-4 at 60 m.
* The entry transient: a wheel entering over the ramp changes its contact force by at most
  1.8 % of its static load (measured), less than the track's own dynamic variation at the same
  places in the reference (2.5 %: sleeper passing, the start); bound: 4 % and 3× the
  reference's. (Pinned ends without the ramp: −27 % within 0.3 m of the end and ~10 % for
  10 m after; free ends: +110 %: measured while designing, docs/theory/track.md.)
* The level: the ground beyond the window lies at each wheel's static sinking w_s (the
  structure's own modal statics), so a car enters level and its body crosses the deck as on
  the full track (tests below, with what they measured).
* The energy balance closes (Hertz: Newton iterations, 1e-8 of the energy scale; measured
  3.6e-12 with the window, 3.9e-12 without).
* The static sinking on the ramp follows the smoothstep s(ξ) (Winkler: 3e-3; sleepers: 3e-2).
* The shortest window 4π/β by hand; bad values are refused with the field, the value with its
  unit and what is valid; rail stations off the window are refused.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import railvib as rv
from railvib.assembly import physical_track_model
from railvib.errors import ModelError
from railvib.track import RailsOnPads, RailsOnWinklerFoundation

SPAN, APPROACH = 15.0, 60.0
SUPPORT = {"pads": {"stiffness": 120e6, "damping": 50e3},
           "sleepers": {"mass": 150.0, "ballast_stiffness": 100e6, "ballast_damping": 80e3,
                        "ballast_mass": 300.0, "subgrade_stiffness": 80e6}}  # fmt: skip


def track(**changes) -> dict:
    return {"type": "rails_on_pads", "rails": 1, "support": SUPPORT, "ends": "pinned",
            "cutoff_frequency": "150 Hz"} | changes  # fmt: skip


def scenario(approach: float = 2.0, output: dict | None = None,
             **track_changes) -> rv.Scenario:  # fmt: skip
    return rv.Scenario(
        bridge={"type": "simply_supported_beam", "span": SPAN, "bending_stiffness": 3.0e10,
                "mass_per_length": 1.0e4, "damping_ratio": 0.01, "modes": 4},
        train=[{"type": "pitch_plane_car"}], speed=60.0,
        contact={"type": "hertz", "wheel_radius": 0.46}, track=track(**track_changes),
        solver={"approach": approach, "after_exit": 0.1}, output=output or {},
    )  # fmt: skip


@pytest.fixture(scope="module")
def reference():
    return rv.simulate(scenario())


@pytest.fixture(scope="module")
def long_approach():
    """The full-coverage run from 60 m before the deck (track over [−92.1 m, 53.1 m])."""
    return rv.simulate(scenario(APPROACH))


def _midspan(ds, name: str) -> np.ndarray:
    return ds[name].values[:, list(ds.station_name.values).index("span 1 midspan")]


def _differences(ds, ref) -> dict[str, float]:
    on_deck = (ref.wheel_position.values >= 0.0) & (ref.wheel_position.values <= SPAN)
    static = np.abs(ref.contact_force.values[0]).max()
    out = {name: abs(np.abs(_midspan(ds, name)).max() / np.abs(_midspan(ref, name)).max() - 1)
           for name in ("bridge_displacement", "bridge_acceleration")}  # fmt: skip
    force = np.abs(ds.contact_force.values - ref.contact_force.values)[on_deck].max()
    return out | {"contact_force": force / static}


def test_a_window_over_every_wheel_position_is_the_default_run(reference):
    wide = rv.simulate(scenario(flexible_length="1 km"))
    assert wide.attrs["n_modes"] == reference.attrs["n_modes"]
    for name in ("bridge_displacement", "bridge_acceleration", "contact_force",
                 "rail_displacement", "vehicle_displacement"):  # fmt: skip
        assert np.array_equal(wide[name].values, reference[name].values), name


def test_the_modelled_track_is_the_window():
    system = rv.assemble(scenario(flexible_length="12 m"))
    first, last = system.structure.extent
    # sleepers at (i + ½) 0.6 m: the first at or before −12 m, the last at or after 27 m
    assert first == pytest.approx(-12.3) and last == pytest.approx(27.3)
    shapes = system.bridge.displacement_shapes(np.array([first - 0.5, first, last, last + 0.5]))
    assert not shapes[[0, 3]].any()  # rigid ground beyond the window
    assert np.abs(shapes[[1, 2]]).max() < 1e-12 * np.abs(system.bridge.displacement_shapes(
        np.array([0.5 * SPAN]))).max()  # the pinned rail ends  # fmt: skip


def test_deck_response_converges_as_the_window_grows(long_approach):
    errors = {ell: _differences(rv.simulate(scenario(APPROACH, flexible_length=ell)),
                                long_approach)
              for ell in (10.5, 20.0, 40.0, 60.0)}  # fmt: skip
    for name, tol in {"bridge_acceleration": 1e-2, "contact_force": 2e-3}.items():
        assert errors[60.0][name] < tol, (name, errors)
        assert errors[60.0][name] < 0.2 * errors[10.5][name], (name, errors)
    assert errors[60.0]["bridge_displacement"] < 3e-4, errors
    assert max(e["bridge_displacement"] for e in errors.values()) < 2e-3, errors
    force = [errors[ell]["contact_force"] for ell in sorted(errors)]
    assert force == sorted(force, reverse=True), errors  # monotone


def test_a_wheel_entering_the_window_sees_no_more_than_the_track_itself(long_approach):
    ell = 20.0
    ds = rv.simulate(scenario(APPROACH, flexible_length=ell))
    x = ds.wheel_position.values
    assert x[0].max() < -ell  # every wheel starts on rigid ground
    ramp = (x >= -ell - 1.0) & (x < -0.5 * ell)
    change = np.abs(ds.contact_force.values / ds.contact_force.values[0] - 1)[ramp].max()
    own = np.abs(long_approach.contact_force.values / long_approach.contact_force.values[0]
                 - 1)[ramp].max()  # fmt: skip
    assert change < 0.04 and change < 3 * own, (change, own)


@pytest.mark.parametrize(
    ("model", "tolerance"),
    [(RailsOnWinklerFoundation(foundation={"stiffness": 5e7}, ends="pinned", rails=1,
                               flexible_length=50.0), 3e-3),
     (RailsOnPads(support={"pads": {"stiffness": 120e6},
                           "sleepers": {"mass": 150.0, "ballast_stiffness": 100e6}},
                  ends="pinned", rails=1, flexible_length=50.0), 3e-2)],
    ids=["winkler", "pads"],
)  # fmt: skip
def test_static_sinking_on_the_ramp_follows_the_smoothstep(model, tolerance):
    """On a slowly varying foundation w = Pβ/2k ∝ k^(−3/4) locally, so with the supports
    stiffened by g = s^(−4/3) the static rail deflection under a load at x on the ramp is
    s(ξ) = 3ξ² − 2ξ³ times the nominal one (at x = 0). The 25 m ramp is ~30/β long, so the
    local (WKB) approximation holds: measured within 2e-3 of the nominal deflection on the
    Winkler track, 2.3e-2 on discrete sleepers (the load at and between sleepers)."""
    ell = 50.0
    physical = physical_track_model(model, None, -ell, ell)
    assert physical.layout.ramps == ((-ell, -0.5 * ell), (ell, 0.5 * ell))
    xi = np.array([0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 1.0])
    x = -ell + 0.5 * ell * xi
    sinking = np.array([physical.static_rail_displacement(p, p, 1.0)[0] for p in x])
    nominal = physical.static_rail_displacement(0.0, 0.0, 1.0)[0]
    np.testing.assert_allclose(sinking / nominal, xi**2 * (3 - 2 * xi), atol=tolerance)


def test_the_ground_beyond_the_window_lies_at_each_wheels_sinking():
    """w_s of each wheel is the retained modes' static rail deflection under it on the nominal
    track, the train's other wheels at their distances: against the structure's own modal
    statics (``static_rail_displacement(modal=True)``, load by load) with wheel w at ℓ/4
    before the deck, averaged over one sleeper bay, to 1e-12. The wheels read r − w_s (1 − S):
    −w_s beyond the window ends, 0 on the nominal track, −w_s (1 − s(ξ)) on a ramp; the slope
    and curvature they read are the profile's own (central differences, 1e-6 of w_s/m, /m²)."""
    ell = 20.0
    system = rv.assemble(scenario(APPROACH, flexible_length=ell))
    structure, sinking = system.track, system.wheel_window_sinking
    loads, distance = system.wheel_static_load, system.wheel_distance
    expected = np.zeros(distance.size)
    for offset in np.arange(8) * 0.6 / 8:
        for w in range(distance.size):
            x = -0.25 * ell + offset - (distance - distance[w])
            expected[w] -= sum(structure.static_rail_displacement(x[w], xv, p, modal=True)[0]
                               for xv, p in zip(x, loads, strict=True))  # fmt: skip
    np.testing.assert_allclose(sinking, expected / 8, rtol=1e-12)
    assert 3e-4 < sinking.min()  # 0.33 mm with the modes to 150 Hz (0.58 mm physical)
    xi = np.array([0.0, 0.25, 0.5, 0.75, 1.0])
    x = np.concatenate([[-ell - 5.0], -ell + 0.5 * ell * xi, [-0.25 * ell, SPAN + ell + 5.0]])
    r, slope, curvature = system.rail_profile_values(np.repeat(x[:, None], 4, axis=1))
    s = xi**2 * (3 - 2 * xi)
    expected = -sinking * np.concatenate([[1.0], 1 - s, [0.0, 1.0]])[:, None]
    np.testing.assert_allclose(r, expected, atol=1e-15)
    h = 1e-3
    ramp = np.repeat((-ell + 0.5 * ell * np.array([0.1, 0.4, 0.8]))[:, None], 4, axis=1)
    up, down, mid = (system.rail_profile_values(ramp + d) for d in (h, -h, 0.0))
    np.testing.assert_allclose(mid[1], (up[0] - down[0]) / (2 * h), atol=1e-6 * sinking[0])
    np.testing.assert_allclose(mid[2], (up[0] - 2 * mid[0] + down[0]) / h**2,
                               atol=1e-6 * sinking[0])  # fmt: skip


def test_a_car_enters_the_window_level(long_approach):
    """Lowering the ground keeps each wheelset's static level: on rigid ground at the start
    and on the nominal track before the deck they agree within 3 % of w_s (measured 1.3–1.6 %:
    the track's own deflection at 60 m/s; 101–102 % with the ground at r). The car body, no
    longer dropped by w_s on entry, then crosses the deck as on the full track: its bounce
    acceleration peak with the first wheel on the deck within 3e-2 of the reference at
    ℓ = 40 m (measured 1.4e-2; 1.4e-1 with the ground at r), and before the deck at most 0.6×
    what it is with the ground at r (measured 2.0e-3 against 5.9e-3 m/s²; on the full track
    3.3e-4: what is left is the ramp's dynamics and the 1.5 % level difference).
    The counterfactual system (ground at r) is the assembled one with no sinking."""
    ell = 40.0
    system = rv.assemble(scenario(APPROACH, flexible_length=ell))
    level = rv.record(rv.integrate(system))
    at_r = rv.record(rv.integrate(dataclasses.replace(system,
                                                      wheel_window_sinking=np.zeros(0))))
    x = level.wheel_position.values
    wheelsets = [f"vehicle[0].wheelset[{i}].bounce" for i in range(4)]
    z = level.vehicle_displacement.sel(vehicle_dof=wheelsets).values
    inner = (x > -0.5 * ell + 1.0) & (x < -1.0)
    for i, w_s in enumerate(system.wheel_window_sinking):
        assert abs(z[inner[:, i], i].mean() - z[0, i]) < 3e-2 * w_s, i

    def body(ds, where):
        return np.abs(ds.vehicle_acceleration.sel(vehicle_dof="vehicle[0].body.bounce")
                      .values[where]).max()  # fmt: skip

    on_deck, before = x[:, 0] >= 0.0, x[:, 0] < 0.0
    reference = body(long_approach, long_approach.wheel_position.values[:, 0] >= 0.0)
    assert abs(body(level, on_deck) / reference - 1) < 3e-2
    assert body(level, before) < 0.6 * body(at_r, before)


def test_the_energy_balance_closes_with_the_window():
    ds = rv.simulate(scenario(flexible_length="20 m"))
    assert 0.0 <= abs(ds.attrs["energy_residual"]) < 1e-8


def test_shortest_window_is_four_pi_over_beta():
    """Hetényi (1946): β = (k/4EI)^¼ with k the pad, ballast and subgrade springs in series per
    sleeper spacing, by hand: 1/(1/120 + 1/100 + 1/80) MN/m / 0.6 m = 54.05 MN/m², EI =
    6.38e6 N m² → β = 1.2064 1/m, 4π/β = 10.417 m (the inner, nominal half of the window spans
    2π/β)."""
    model = scenario().track
    k = 1 / (1 / 120e6 + 1 / 100e6 + 1 / 80e6) / 0.6
    assert model.shortest_window() == pytest.approx(4 * np.pi / (k / (4 * 6.38e6)) ** 0.25,
                                                    rel=1e-12)  # fmt: skip
    assert model.shortest_window() == pytest.approx(10.417, abs=1e-3)
    winkler = RailsOnWinklerFoundation(foundation={"stiffness": 1e8}, ends="pinned",
                                       flexible_length=20.0)  # fmt: skip
    assert winkler.shortest_window() == pytest.approx(4 * np.pi / (1e8 / 2.552e7) ** 0.25,
                                                      rel=1e-12)  # fmt: skip


@pytest.mark.parametrize(
    ("changes", "expected"),
    [
        ({"flexible_length": -5.0}, ["track.flexible_length", "must be > 0 m"]),
        ({"flexible_length": "0 m"}, ["track.flexible_length", "must be > 0 m"]),
        ({"flexible_length": "3 m"},
         ["track.flexible_length: 3 m is shorter than 4π/β = 10.4", "at least"]),
        ({"flexible_length": "20 m", "ends": "free"},
         ["track.ends: free with flexible_length = 20 m", "needs ends: pinned"]),
        ({"flexible_length": "20 kg"}, ["flexible_length"]),
    ],
)
def test_bad_windows_are_refused(changes, expected):
    """Each problem names its full field path (track.flexible_length, track.ends)."""
    with pytest.raises(ModelError) as caught:
        scenario(**changes)
    text = str(caught.value)
    for part in expected:
        assert part in text, (part, text)


def test_every_window_problem_is_listed_on_its_own_line():
    with pytest.raises(ModelError) as caught:
        scenario(flexible_length="3 m", ends="free")
    assert [p.split(":")[0] for p in caught.value.problems] == ["track.ends",
                                                                "track.flexible_length"]


def test_rail_stations_off_the_window_are_refused():
    model = scenario(flexible_length="12 m", output={"rail_stations": [-30.0, 5.0]})
    with pytest.raises(ModelError, match=r"output.rail_stations: -30 m lie off the modelled "
                                         r"track \[-12 m, 27 m\].*longer than 12 m"):
        rv.assemble(model)
