"""The Levy plate deck (railvib.bridges.levy, railvib.bridges.plate; docs/theory/bridges.md,
"Plate deck")."""

from __future__ import annotations

import numpy as np
import pytest

import railvib as rv
from railvib.bridges import LevyPlate
from railvib.bridges.levy import PlateRigidities, lowest_levy_modes
from railvib.verification.plate_ritz import ritz_plate

LEISSA_SQUARE = [9.631, 16.13, 36.72, 38.94, 46.74, 70.74]


def test_square_plate_against_leissa_table():
    """SS-F-SS-F square plate, ν = 0.3: λ² = ω a² √(ρh/D) = 9.631, 16.13, 36.72, 38.94, 46.74,
    70.74 (Leissa 1973, J. Sound Vib. 31(3), Table 6; Leissa 1969, NASA SP-160, Table 4.33).
    The table has four significant digits, neither consistently rounded nor truncated from the
    exact values (computed here 9.6314, 16.1348, 36.7256, 38.9450, 46.7381, 70.7401, which the
    independent Ritz model of railvib.verification.plate_ritz confirms within 1e-7): agreement
    within one unit of its last digit (observed differences 0.0004, 0.0048, 0.0056, 0.0050,
    0.0019, 0.0001)."""
    modes = lowest_levy_modes(PlateRigidities.isotropic(1.0, 0.3, 1.0), 1.0, 1.0, 6)
    last_digit = np.array([1e-3, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2])
    assert np.all(np.abs(modes.circular_frequencies - LEISSA_SQUARE) <= last_digit)
    ritz = ritz_plate(1.0, 1.0, 1.0, 1.0, 0.3, 0.35, 1.0, m_max=4, n_max=16)[:6]
    assert modes.circular_frequencies == pytest.approx(ritz, rel=1e-7)
    # mode kinds: (m, family) of Leissa's table: (1,S) (1,A) (1,S) (2,S) (2,A) (2,S)
    assert list(modes.m) == [1, 1, 1, 2, 2, 2]
    assert list(modes.odd) == [False, True, False, False, True, False]


@pytest.mark.parametrize("rigidities", [
    (1.0, 1.0, 0.25, 0.375),  # isotropic, ν = 0.25
    (1.0, 0.5, 0.1, 0.05),  # orthotropic with H² < D_x D_y: complex roots at low ω
    (1.0, 0.2, 0.06, 0.4),  # orthotropic with H² > D_x D_y
], ids=["isotropic", "orthotropic-complex", "orthotropic-real"])  # fmt: skip
def test_levy_against_rayleigh_ritz(rigidities):
    """The 20 lowest frequencies of a 2 × 1 plate against an independent Rayleigh–Ritz model
    (sin(mπx/a) × Legendre polynomials of degree < 16 across, railvib.verification.plate_ritz),
    isotropic and orthotropic (including the regime of complex characteristic roots): within
    1e-7 relative (observed < 1e-9; Ritz is an upper bound and converges exponentially
    with the polynomial degree)."""
    d_x, d_y, d_1, d_xy = rigidities
    p = PlateRigidities(d_x, d_y, d_1, d_xy, 1.3)
    levy = lowest_levy_modes(p, 2.0, 1.0, 20).circular_frequencies
    ritz = ritz_plate(2.0, 1.0, d_x, d_y, d_1, d_xy, 1.3, m_max=12, n_max=16)[:20]
    assert levy == pytest.approx(ritz, rel=1e-7)


def _plate(**changes):
    data = dict(span=30.0, width=8.0, thickness=0.8, youngs_modulus=34e9, poissons_ratio=0.2,
                density=2500.0, modes=12)  # fmt: skip
    return LevyPlate(**(data | changes))


def test_modes_are_mass_orthonormal():
    """∫∫ ρh w_i w_j dx dy = δ_ij (Gauss quadrature 60 × 60 points): within 1e-9."""
    plate = _plate()
    levy = plate.levy_modes()
    gx, wx = np.polynomial.legendre.leggauss(60)
    x, y = np.meshgrid((gx + 1) * plate.span / 2, gx * plate.width / 2, indexing="ij")
    weights = np.outer(wx * plate.span / 2, wx * plate.width / 2).ravel()
    w = levy.fields(x.ravel(), y.ravel())["w"]
    gram = plate.rigidities().mass_per_area * (w.T * weights) @ w
    assert gram == pytest.approx(np.eye(levy.m.size), abs=1e-9)


def test_slopes_and_curvatures_are_the_derivatives():
    """w_x, w_y, w_xx, w_xy, w_yy against central differences of w (h = 1e-4 m): within 1e-6
    of each field's largest value."""
    levy = _plate().levy_modes()
    x, y, h = np.array([3.3, 12.0, 21.7]), np.array([-3.9, 0.4, 2.5]), 1e-4
    f = levy.fields(x, y)

    def w(dx=0.0, dy=0.0):
        return levy.fields(x + dx, y + dy)["w"]

    numeric = {
        "w_x": (w(h) - w(-h)) / (2 * h),
        "w_y": (w(0, h) - w(0, -h)) / (2 * h),
        "w_xx": (w(h) - 2 * w() + w(-h)) / h**2,
        "w_yy": (w(0, h) - 2 * w() + w(0, -h)) / h**2,
        "w_xy": (w(h, h) - w(h, -h) - w(-h, h) + w(-h, -h)) / (4 * h**2),
    }
    for name, value in numeric.items():
        assert f[name] == pytest.approx(value, abs=1e-6 * np.abs(f[name]).max()), name


def test_free_edge_conditions_hold():
    """M_y ∝ w_yy + ν w_xx = 0 and V_y ∝ w_yyy + (2 − ν) w_xxy = 0 at y = ±b/2 (w_yyy from
    central differences of w_yy, h = 1e-4 m): both below 1e-5 of the field's scale."""
    plate = _plate()
    levy, nu = plate.levy_modes(), plate.poissons_ratio
    for edge in (plate.width / 2, -plate.width / 2):
        x, h = np.array([7.0, 15.0]), 1e-4
        f = levy.fields(x, np.full(2, edge))
        moment = f["w_yy"] + nu * f["w_xx"]
        third = (levy.fields(x, np.full(2, edge + h))["w_yy"]
                 - levy.fields(x, np.full(2, edge - h))["w_yy"]) / (2 * h)  # fmt: skip
        w_xxy = (levy.fields(x + h, np.full(2, edge))["w_xy"]
                 - levy.fields(x - h, np.full(2, edge))["w_xy"]) / (2 * h)  # fmt: skip
        shear = third + (2 - nu) * w_xxy
        assert np.abs(moment).max() < 1e-5 * np.abs(f["w_xx"]).max()
        assert np.abs(shear).max() < 1e-5 * np.abs(w_xxy).max()


@pytest.mark.parametrize("nu", [0.0, 0.3])
def test_narrow_deck_is_a_beam(nu):
    """A narrow plate (b/a = 0.01) has the Euler-beam frequencies of EI = E h³ b / 12
    = D (1 − ν²) b (its free edges let it bend anticlastically: M_y = 0 gives
    M_x = D (1 − ν²) w,xx), mass ρ h b: the first three within 1e-4 (observed 3e-6); with
    EI = D b the plate is lower by √(1 − ν²)."""
    span, width, h, e, rho = 20.0, 0.2, 0.05, 30e9, 2400.0
    plate = LevyPlate(span=span, width=width, thickness=h, youngs_modulus=e, poissons_ratio=nu,
                      density=rho, modes=3)  # fmt: skip
    omega = plate.modal_basis().circular_frequencies
    k = np.arange(1, 4) * np.pi / span
    beam = k**2 * np.sqrt(e * h**3 * width / 12 / (rho * h * width))
    assert omega == pytest.approx(beam, rel=1e-4)
    d = e * h**3 / (12 * (1 - nu**2))
    assert omega / (k**2 * np.sqrt(d * width / (rho * h * width))) == pytest.approx(
        np.sqrt(1 - nu**2), rel=1e-4)  # fmt: skip


def test_modal_bridge_reads_the_deck_at_the_track_offset():
    """shapes(x, y) of the bridge is the Levy field at deck y = track_offset + y (1e-13), zero
    off the deck; its twist is ∂w/∂y at the track axis; mode labels follow the families."""
    plate = _plate(track_offset=1.5)
    basis, levy = plate.modal_basis(), plate.levy_modes()
    x, y = np.array([-1.0, 4.0, 17.0, 31.0]), np.array([0.75, -0.75, 0.0, 0.5])
    phi, dphi, ddphi = basis.shapes(x, y)
    f = levy.fields(x, 1.5 + y)
    assert phi == pytest.approx(f["w"], rel=1e-13, abs=0)
    assert dphi == pytest.approx(f["w_x"], rel=1e-13, abs=0)
    assert ddphi == pytest.approx(f["w_xx"], rel=1e-13, abs=0)
    assert np.all(phi[[0, 3]] == 0)
    assert basis.displacement_shapes(x, y) == pytest.approx(phi, rel=1e-12, abs=1e-15)
    assert basis.twist_shapes(x) == pytest.approx(levy.fields(x, np.full(4, 1.5))["w_y"])
    assert plate.mode_labels() == ["torsional" if o else "vertical" for o in levy.odd]
    assert rv.bridge_modes(plate).frequencies == pytest.approx(basis.frequencies)


def test_cutoff_keeps_every_mode_below_it():
    """cutoff_frequency keeps exactly the modes at or below it (against a longer modes list)."""
    many = _plate(modes=30).modal_basis().frequencies
    cut = _plate(modes=None, cutoff_frequency=float(many[9] + many[10]) / 2).modal_basis()
    assert cut.frequencies == pytest.approx(many[:10], rel=1e-12)


def test_invalid_plates_are_refused():
    """Track axis off the deck; two stiffness or no mass inputs: one error naming them, each
    problem at its full field path."""
    with pytest.raises(rv.ModelError, match=r"bridge\.track_offset: 4 m puts the track axis "
                                            r"off the deck; it must lie in \(-4 m, 4 m\)"):
        rv.Scenario.validate_input({"bridge": {"type": "levy_plate", "span": 30, "width": 8,
                                   "thickness": 0.8, "youngs_modulus": 3e10, "density": 2500,
                                   "track_offset": 4.0, "modes": 3},
                                   "train": [{"type": "moving_force", "load": 1e5}],
                                   "speed": 20})  # fmt: skip
    with pytest.raises(ValueError, match="exactly one of youngs_modulus"):
        LevyPlate(span=30, width=8, thickness=0.8, youngs_modulus=3e10, flexural_rigidity=1e9,
                  density=2500, modes=3)  # fmt: skip
    with pytest.raises(ValueError, match="exactly one of density"):
        LevyPlate(span=30, width=8, flexural_rigidity=1e9, modes=3)
    with pytest.raises(ValueError, match="modes: 900 is more .* give at most 500"):
        _plate(modes=900)
    with pytest.raises(ValueError, match=r"orthotropic\.d_1: 4e\+08 N\*m must satisfy"):
        _plate(youngs_modulus=None, orthotropic={"d_x": 1e9, "d_y": 1e8, "d_1": 4e8, "d_xy": 1e8})


def test_orthotropic_deck_in_a_scenario():
    """A stiffened deck given by its rigidities: the bridge's frequencies are the Levy ones of
    those rigidities (exact), and a stiffer D_y raises the torsional modes more than the
    vertical ones (D_y enters the bending of Y across the deck)."""
    rigid = {"d_x": 5e9, "d_y": 2e8, "d_1": 4e7, "d_xy": 3e8}
    plate = _plate(youngs_modulus=None, orthotropic=rigid, density=None, mass_per_area=2000.0)
    expected = lowest_levy_modes(PlateRigidities(5e9, 2e8, 4e7, 3e8, 2000.0), 30.0, 8.0, 12)
    assert plate.modal_basis().circular_frequencies == pytest.approx(
        expected.circular_frequencies, rel=1e-14)  # fmt: skip
    stiffer = _plate(youngs_modulus=None, orthotropic=rigid | {"d_y": 2e9}, density=None,
                     mass_per_area=2000.0).levy_modes()  # fmt: skip
    base = plate.levy_modes()
    first = {odd: base.circular_frequencies[base.odd == odd][0] for odd in (False, True)}
    raised = {odd: stiffer.circular_frequencies[stiffer.odd == odd][0] for odd in (False, True)}
    assert raised[True] / first[True] > raised[False] / first[False] >= 1.0
