"""Track modes by spectrum slicing against the dense solver, the mirror (symmetric /
antisymmetric) decomposition against the undecomposed pencil, and the disk cache keyed by the
track + deck description (railvib.assembly.track_modes, track_mirror, mode_cache).

Reference: the dense generalized eigen-solver ``scipy.linalg.eigh`` (LAPACK dsygvx) on the same
K, M of small tracks (ground: two uncoupled rails, so every eigenvalue is double; on a deck:
one coupled problem). Tolerances: the same number of modes below the cut-off; frequencies to
1e-10 relative against the Rayleigh quotients φᵀKφ/φᵀMφ of the dense eigenvectors (dsygvx's own
eigenvalues sit up to ~3e-10 from those, its round-off, while the sliced ones agree with them
to ~1e-12); shapes to 1e-8 in the M-norm, up to sign, or, within a cluster of close eigenvalues
(relative gap < 1e-3), the distance to the dense cluster's span: a shape is determined only to
residual/gap, and dsygvx's relative residuals are ~1e-11 (the sliced ones ~1e-13), so a pair
1e-5 apart differs by ~3e-8 mode by mode while the pair's span agrees.
The mirror decomposition is exact (the pencil is block diagonal in the symmetric /
antisymmetric basis, Parlett 1998 §1.3): against dense ``eigh`` of the whole pencil the same
tolerances hold, the two blocks are uncoupled to round-off (1e-12 of √(K_ii K_jj)), and a deck
mode of mixed parity or an asymmetric pencil falls back to the whole problem.
The cache key must change with every describing field and be equal for equal descriptions;
a hit must return the computed structure bitwise without assembling; a corrupt or mismatched
file is recomputed.
"""

from __future__ import annotations

import numpy as np
import pytest

from railvib.assembly import physical_track_model, track_modes
from railvib.assembly import track as track_assembly
from railvib.bridges import ModalBridge, SimplySupportedBeam
from railvib.track import RailPads, RailsOnPads, Sleepers, Support

PADS = RailPads(stiffness=120e6, damping=50e3)
BALLAST = Sleepers(mass=150.0, ballast_stiffness=100e6, ballast_damping=80e3, ballast_mass=300.0,
                   subgrade_stiffness=80e6)  # fmt: skip
CUTOFF = 1000.0


def ballasted(**changes) -> RailsOnPads:
    data = dict(support=Support(pads=PADS, sleepers=BALLAST), cutoff_frequency=CUTOFF)
    return RailsOnPads(**(data | changes))


def pencil(deck: bool):
    if deck:
        bridge = SimplySupportedBeam(span=12.0, modes=6, bending_stiffness=8e10,
                                     mass_per_length=10e3)  # fmt: skip
        model = physical_track_model(ballasted(), bridge, -6.0, 18.0)
    else:
        model = physical_track_model(ballasted(), None, 0.0, 24.0)
    return model.stiffness, model.mass, (2 * np.pi * CUTOFF) ** 2


def clusters(values: np.ndarray, gap: float = 1e-3) -> list[np.ndarray]:
    """Index groups of eigenvalues closer than ``gap`` (relative) to their neighbour."""
    breaks = np.flatnonzero(np.diff(values) > gap * values[1:]) + 1
    return np.split(np.arange(values.size), breaks)


def assert_equal_to_dense(values, vectors, k, m, limit, double: bool = False) -> None:
    """The module docstring's tolerances against dense ``eigh`` of the whole pencil
    (``double``: every eigenvalue is double, the two rails on the ground)."""
    dense_values, dense_vectors = track_modes.dense_modes_below(k, m, limit)
    assert values.size == dense_values.size == track_modes.mode_count(k, m, limit) > 100
    quotient = np.einsum("ij,ij->j", dense_vectors, k @ dense_vectors) / np.einsum(
        "ij,ij->j", dense_vectors, m @ dense_vectors
    )
    assert np.max(np.abs(np.sqrt(values / quotient) - 1)) < 1e-10
    assert np.allclose(vectors.T @ (m @ vectors), np.eye(values.size), atol=1e-10)
    groups = clusters(quotient)
    assert not double or all(g.size % 2 == 0 for g in groups)
    for group in groups:
        dense, sliced = dense_vectors[:, group], vectors[:, group]
        projected = dense @ (dense.T @ (m @ sliced))  # onto the dense cluster's span
        error = sliced - projected
        distance = np.sqrt(np.max(np.einsum("ij,ij->j", error, m @ error)))
        assert distance < 1e-8, (group, distance)
        if group.size == 1:  # a simple eigenvalue: the same shape up to sign
            sign = np.sign(dense[:, 0] @ (m @ sliced[:, 0]))
            difference = sliced[:, 0] - sign * dense[:, 0]
            assert np.sqrt(difference @ (m @ difference)) < 1e-8


@pytest.mark.parametrize("deck", [False, True], ids=["ground", "deck"])
def test_sliced_modes_equal_the_dense_ones(deck, monkeypatch):
    k, m, limit = pencil(deck)
    monkeypatch.setattr(track_modes, "SLICE_MODES", 25)  # many slices, some split twice
    values, vectors = track_modes.modes_below(k, m, limit, dense_dofs=0)
    assert_equal_to_dense(values, vectors, k, m, limit, double=not deck)


def twisting_deck(parities: tuple[str, ...], span: float = 12.0) -> ModalBridge:
    """A deck with bending (φ = a sin(jπx/L), symmetric in y), torsion (φ = y a sin(jπx/L),
    antisymmetric) or mixed ((1 + y) a sin(jπx/L)) modes, 4.5 Hz apart from 3 Hz, ζ = 2 %."""
    j = np.arange(1, len(parities) + 1)
    k, amplitude = j * np.pi / span, np.sqrt(2 / (10e3 * span))
    lateral = {"bending": (1.0, 0.0), "torsion": (0.0, 1.0), "mixed": (1.0, 1.0)}
    a, b = np.array([lateral[p] for p in parities]).T

    def shapes(x, y=None):
        x = np.asarray(x, dtype=float)[:, None]
        y = np.zeros_like(x) if y is None else np.asarray(y, dtype=float).reshape(-1, 1)
        on = (x >= 0) & (x <= span)
        phi = on * amplitude * (a + b * y) * np.sin(k * x)
        return phi, on * amplitude * (a + b * y) * k * np.cos(k * x), -(k**2) * phi

    omega = 2 * np.pi * (3.0 + 4.5 * (j - 1))
    return ModalBridge(span, omega, np.full(j.size, 0.02), shapes)


@pytest.mark.parametrize("parities", [("bending",) * 6, ("bending", "torsion") * 3],
                         ids=["beam", "beam-and-torsion"])  # fmt: skip
def test_mirror_halves_equal_the_whole_pencil(parities, monkeypatch):
    """Symmetric + antisymmetric pieces against dense eigh of the undecomposed pencil (module
    docstring's tolerances); the two blocks QₐᵀKQ₋, QₐᵀMQ₋ vanish to round-off."""
    model = physical_track_model(ballasted(), twisting_deck(parities), -6.0, 18.0)
    k, m, limit = model.stiffness, model.mass, (2 * np.pi * CUTOFF) ** 2
    mirror = track_assembly.track_mirror(model)
    assert mirror is not None and mirror.leaves_unchanged(k) and mirror.leaves_unchanged(m)
    deck = model.deck_offset - model.n_dofs  # the deck coordinates are the last DOFs
    assert list(mirror.sign[deck:]) == [1.0 if p == "bending" else -1.0 for p in parities]
    plus, minus = mirror.bases()
    assert plus.shape[1] + minus.shape[1] == k.shape[0]
    for a in (k, m):
        assert abs(plus.T @ a @ minus).max() <= 1e-12 * abs(a).max()
    monkeypatch.setattr(track_modes, "SLICE_MODES", 25)
    values, vectors = track_modes.modes_below(k, m, limit, dense_dofs=0, mirror=mirror)
    assert_equal_to_dense(values, vectors, k, m, limit)


def test_no_mirror_where_the_layout_is_not_symmetric():
    """A mixed-parity deck mode and a single rail line give no mirror; a mirror that does not
    hold for the pencil is not used (the modes are the whole pencil's)."""
    mixed = physical_track_model(ballasted(), twisting_deck(("bending", "mixed")), -6.0, 18.0)
    assert track_assembly.track_mirror(mixed) is None
    lumped = physical_track_model(ballasted(rails=1), None, 0.0, 12.0)
    assert track_assembly.track_mirror(lumped) is None
    model = physical_track_model(ballasted(cutoff_frequency=300.0), None, 0.0, 12.0)
    k, m, limit = model.stiffness.tolil(), model.mass, (2 * np.pi * 300.0) ** 2
    k[0, 0] *= 1 + 1e-9  # the left rail's first node only
    k = k.tocsr()
    mirror = track_assembly.track_mirror(model)
    assert not mirror.leaves_unchanged(k)
    values, _ = track_modes.modes_below(k, m, limit, mirror=mirror)
    assert np.allclose(values, track_modes.dense_modes_below(k, m, limit)[0], rtol=1e-9)


def test_identical_pieces_are_solved_once(monkeypatch):
    """On the ground the two rails are bitwise equal pieces: one solve, every λ exactly
    double."""
    k, m, limit = pencil(deck=False)
    calls = []
    solve = track_modes._component_modes
    monkeypatch.setattr(track_modes, "_component_modes",
                        lambda *args: calls.append(args[0].shape[0]) or solve(*args))  # fmt: skip
    values, _ = track_modes.modes_below(k, m, limit)
    assert len(calls) == 1 and 2 * calls[0] == k.shape[0]
    assert np.array_equal(values[0::2], values[1::2])


def test_modes_are_sign_fixed_and_repeatable():
    k, m, limit = pencil(deck=True)
    first = track_modes.modes_below(k, m, limit, dense_dofs=0)
    second = track_modes.modes_below(k, m, limit, dense_dofs=0)
    assert np.array_equal(first[0], second[0]) and np.array_equal(first[1], second[1])
    peak = first[1][np.argmax(np.abs(first[1]), axis=0), np.arange(first[0].size)]
    assert np.all(peak > 0)


def test_a_track_whose_modes_exceed_the_memory_limit_is_refused(monkeypatch):
    """The guard counts the modes first (inertia) and bounds 4 n N doubles; the message names
    the extent, the DOFs, the mode count, the cut-off and the fields that shrink the run."""
    from railvib.assembly import track
    from railvib.errors import ModelError

    monkeypatch.setenv("RAILVIB_TRACK_MODE_CACHE", "off")  # a stored structure skips the guard
    model = physical_track_model(ballasted(cutoff_frequency=300.0), None, 0.0, 12.0)
    n = model.stiffness.shape[0]
    count = track_modes.mode_count(model.stiffness, model.mass, (2 * np.pi * 300.0) ** 2)
    monkeypatch.setattr(track, "MAX_TRACK_EIGEN_MEMORY", 4 * n * count * 8.0 - 1)
    with pytest.raises(ModelError, match=rf"{n} DOFs and {count} modes below 300 Hz(.|\n)*"
                                         r"cutoff_frequency"):  # fmt: skip
        track.modal_track_structure(model, 12.0)
    monkeypatch.setattr(track, "MAX_TRACK_EIGEN_MEMORY", 4 * n * count * 8.0)
    assert track.modal_track_structure(model, 12.0).n_modes == count
