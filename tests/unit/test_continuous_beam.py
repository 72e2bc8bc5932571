"""Continuous beam by Hermite finite elements (railvib.bridges.continuous).

Closed forms (Blevins 1979, *Formulas for Natural Frequency and Mode Shape*, Table 8-1):
ω = (λ/L)² √(EI/μ) with λ₁..₃ = 4.730041, 7.853205, 10.995608 (clamped–clamped) and
1.875104, 4.694091, 7.854757 (cantilever); two equal pinned spans: λ = π (antisymmetric mode,
each span simply supported) and 3.926602 (symmetric mode, each span clamped–pinned). Cubic
elements with consistent mass converge as O(h⁴) in frequency; the tolerance 0.1 % is met at
20 elements per span with a margin of more than 10.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

import railvib as rv
from railvib.bridges import ContinuousBeam, ElasticBearing
from railvib.bridges.continuous import hermite
from railvib.errors import ModelError

L, EI, MU = 25.0, 8.323e9, 2303.0
GJ, IP, ECW = 4.0e9, 5.0e3, 2.0e10


def circular(lam: float, span: float = L) -> float:
    return (lam / span) ** 2 * np.sqrt(EI / MU)


def beam(**changes) -> ContinuousBeam:
    data = dict(spans=[L], bending_stiffness=EI, mass_per_length=MU, modes=3) | changes
    return ContinuousBeam(**data)


CASES = {
    "two equal spans": ({"spans": [L, L]}, [np.pi, 3.92660231, 2 * np.pi]),
    "clamped-clamped": ({"supports": ["fixed", "fixed"]}, [4.73004074, 7.85320462, 10.99560784]),
    "cantilever": ({"supports": ["fixed", "free"]}, [1.87510407, 4.69409113, 7.85475744]),
}


@pytest.mark.parametrize("case", CASES)
def test_frequencies_match_closed_forms_within_0_1_percent(case):
    changes, lams = CASES[case]
    omega = beam(**changes).modal_basis().circular_frequencies
    expected = np.array([circular(lam) for lam in lams])
    assert np.all(np.abs(omega / expected - 1) < 1e-3)


@pytest.mark.parametrize("case", CASES)
def test_mesh_convergence_order_is_four(case):
    changes, lams = CASES[case]
    errors = [abs(beam(**changes, elements_per_span=n).modal_basis().circular_frequencies[1]
                  / circular(lams[1]) - 1) for n in (4, 8, 16)]  # fmt: skip
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all((orders > 3.7) & (orders < 4.3)), orders


def test_simply_supported_fe_equals_closed_form():
    """Frequencies, shapes, slopes and curvatures of a one-span pinned FE beam against
    φ_j = √(2/(μL)) sin(jπx/L)."""
    basis = beam(modes=3, elements_per_span=40).modal_basis()
    j = np.arange(1, 4)
    k = j * np.pi / L
    assert np.allclose(basis.circular_frequencies, k**2 * np.sqrt(EI / MU), rtol=5e-6)
    x = np.linspace(0, L, 101)
    amplitude = np.sqrt(2 / (MU * L))
    expected = (amplitude * np.sin(np.outer(x, k)), amplitude * k * np.cos(np.outer(x, k)),
                -amplitude * k**2 * np.sin(np.outer(x, k)))  # fmt: skip
    got = basis.shapes(x)
    sign = np.sign(np.sum(got[0] * expected[0], axis=0))  # modes are defined up to sign
    # w'' is piecewise linear: its error is (k h)²/12 = 4.6e-3 for mode 3 at h = L/40
    for value, ref, tol in zip(got, expected, (1e-5, 2e-4, 6e-3), strict=True):
        assert np.max(np.abs(value * sign - ref) / np.abs(ref).max(axis=0)) < tol


def quadrature(model: ContinuousBeam, n_per_element: int = 4):
    """Gauss points and weights over the mesh (exact for products of cubics)."""
    xg, wg = np.polynomial.legendre.leggauss(n_per_element)
    nodes = model.node_positions
    a, h = nodes[:-1, None], np.diff(nodes)[:, None]
    return (a + h * (xg + 1) / 2).ravel(), (h * wg / 2).ravel()


def test_modes_are_mass_normalised_and_orthogonal():
    model = beam(spans=[20.0, 30.0, 20.0], modes=8, torsional_stiffness=GJ,
                 polar_mass_moment=IP, warping_stiffness=ECW, elements_per_span=10)  # fmt: skip
    basis = model.modal_basis()
    x, weight = quadrature(model)
    w = basis.displacement_shapes(x)  # y = None: the axis, bending only
    theta = basis.twist_shapes(x)
    gram = (MU * w.T * weight) @ w + (IP * theta.T * weight) @ theta
    assert np.allclose(gram, np.eye(basis.n_modes), atol=1e-10)


def test_interpolated_slope_and_curvature_are_the_derivatives():
    basis = beam(spans=[15.0, 25.0], supports=["pinned", "pinned", "fixed"]).modal_basis()
    x = np.linspace(0.5, 39.5, 4001)
    phi, slope, curvature = basis.shapes(x)
    dx = x[1] - x[0]
    assert np.allclose(np.gradient(phi, dx, axis=0)[1:-1], slope[1:-1],
                       atol=2e-3 * abs(slope).max())  # fmt: skip
    assert np.allclose(np.gradient(slope, dx, axis=0)[1:-1], curvature[1:-1],
                       atol=2e-2 * abs(curvature).max())  # fmt: skip


def test_hermite_functions_interpolate_nodal_values_and_slopes():
    n, d1, _ = hermite(np.array([0.0, 1.0]), 2.5)
    assert np.allclose(n, [[1, 0, 0, 0], [0, 0, 1, 0]])
    assert np.allclose(d1, [[0, 1, 0, 0], [0, 0, 0, 1]])


def test_torsion_modes_and_eccentric_points():
    """Fork supports: ω = k √((GJ + E C_w k²)/I_p); a point at y moves w + y θ."""
    model = beam(modes=4, torsional_stiffness=GJ, polar_mass_moment=IP, warping_stiffness=ECW,
                 elements_per_span=40)  # fmt: skip
    basis = model.modal_basis()
    k = np.arange(1, 10) * np.pi / L
    torsion = k * np.sqrt((GJ + ECW * k**2) / IP)
    bending = k**2 * np.sqrt(EI / MU)
    expected = np.sort(np.concatenate([torsion, bending]))[:4]
    assert np.allclose(basis.circular_frequencies, expected, rtol=1e-6)
    x = np.linspace(0, L, 9)
    y = np.full(x.size, 0.75)
    assert np.allclose(basis.shapes(x, y)[0], basis.shapes(x)[0] + 0.75 * basis.twist_shapes(x))
    is_torsion = np.abs(basis.twist_shapes(x)).max(axis=0) > 0
    matches_torsion = np.isclose(basis.circular_frequencies[:, None], torsion, rtol=1e-6)
    assert np.array_equal(is_torsion, matches_torsion.any(axis=1))
    assert np.all(basis.shapes(x)[0][:, is_torsion] == 0)


def test_saint_venant_torsion_may_kink_at_an_inner_support():
    """Without warping θ is C⁰: two equal spans with twist held at the middle have the single
    span's torsion frequency twice (symmetric and antisymmetric)."""
    model = beam(spans=[L, L], modes=2, bending_stiffness=EI * 1e4, torsional_stiffness=GJ,
                 polar_mass_moment=IP)  # fmt: skip
    expected = np.pi / L * np.sqrt(GJ / IP)
    assert np.allclose(model.modal_basis().circular_frequencies, expected, rtol=1e-6)


def test_elastic_bearings():
    stiff = ElasticBearing(vertical_stiffness=1e14)
    pinned = beam().modal_basis().circular_frequencies
    assert np.allclose(beam(supports=[stiff, stiff]).modal_basis().circular_frequencies, pinned,
                       rtol=1e-4)  # fmt: skip
    k = 1e2  # soft (k L³/EI ≪ 1): the deck bounces rigidly on two springs, ω² = 2k/(μL)
    soft = ElasticBearing(vertical_stiffness=k)
    omega = beam(supports=[soft, soft]).modal_basis().circular_frequencies[0]
    assert omega == pytest.approx(np.sqrt(2 * k / (MU * L)), rel=1e-4)


def test_off_deck_is_zero_and_span_is_the_total_length():
    model = beam(spans=[10.0, 12.0, 10.0], torsional_stiffness=GJ, polar_mass_moment=IP)
    basis = model.modal_basis()
    assert model.span == basis.length == 32.0
    x = np.array([-1.0, 33.0])
    assert np.all(basis.shapes(x, np.ones(2))[0] == 0) and np.all(basis.twist_shapes(x) == 0)


def test_cutoff_frequency_keeps_modes_below_it():
    model = beam(modes=None, cutoff_frequency=20.0, spans=[L, L])
    frequencies = model.modal_basis().frequencies
    assert frequencies.max() <= 20.0 and np.all(np.diff(frequencies) >= 0)
    assert beam(modes=frequencies.size + 1, spans=[L, L]).modal_basis().frequencies[-1] > 20.0


@pytest.mark.parametrize(
    "changes, message",
    [
        ({"supports": ["pinned"]}, "len(spans) + 1"),
        ({"supports": ["pinned", "hinged"]}, "'pinned', 'fixed' or 'free' (got 'hinged')"),
        ({"supports": ["pinned", "free"]}, "rigid body"),
        ({"supports": ["free", "free"]}, "rigid body"),
        ({"torsional_stiffness": GJ}, "polar_mass_moment"),
        ({"warping_stiffness": ECW}, "warping_stiffness: needs torsional_stiffness"),
        ({"modes": 100, "elements_per_span": 4}, "more modes"),
        ({"modes": None, "cutoff_frequency": 0.1}, "below the first natural frequency"),
        ({"modes": None}, "exactly one"),
    ],
)
def test_invalid_models_are_refused(changes, message):
    with pytest.raises(ModelError, match=re.escape(message)):
        beam(**changes)


def test_torsion_needs_a_twist_restraint():
    with pytest.raises(ModelError, match="restrains the twist"):
        beam(supports=["free", "free"], torsional_stiffness=GJ, polar_mass_moment=IP)


def test_scenario_stations_lie_on_the_whole_deck():
    """Given stations may lie anywhere on the deck (0 … 65 m); the midspan of every span
    (10, 32.5, 55 m) is added, not the middle of the whole deck."""
    bridge = dict(type="continuous_beam", spans=[20.0, 25.0, 20.0], bending_stiffness=EI,
                  mass_per_length=MU, modes=3)  # fmt: skip
    train = [{"type": "moving_force", "load": 1e5, "lateral": 0.75}]
    scenario = rv.Scenario(bridge=bridge, train=train, speed=30.0, output={"stations": [60.0]})
    assert scenario.stations() == [10.0, 32.5, 55.0, 60.0]
    with pytest.raises(ModelError, match="outside the span"):
        rv.Scenario(bridge=bridge, train=train, speed=30.0, output={"stations": [66.0]})
