"""Track (and deck) assembly: a :class:`~railvib.track.structure.TrackLayout` → the sparse
:class:`~railvib.track.structure.PhysicalModel` → its modes, the
:class:`~railvib.track.TrackStructure` (docs/theory/track.md).

Physical DOFs: the rails (Hermite beam elements, :mod:`railvib.track.rail`), the sleepers and
ballast masses (one per rail seat) and the deck's own modal coordinates q_d. Every pad, ballast,
subgrade or Winkler-foundation spring–dashpot is a fixed link (:mod:`railvib.assembly.links`)
between two points a, b with displacements ``aᵀu`` and ``bᵀu`` (a rail point: Hermite weights;
a sleeper: a unit vector; ground: nothing; a deck point at (x, y): the deck's shapes φ_d(x, y)
over q_d), adding

    K += k (a − b)(a − b)ᵀ,    C += c (a − b)(a − b)ᵀ,

assembled once. The deck enters with M = I, K = diag(ω_d²), C = diag(2ζ_d ω_d). The modes of
the whole, ``K Φ = M Φ Ω²`` with ``ΦᵀMΦ = I`` (split by the track's mirror symmetry,
:func:`track_mirror`, and solved by spectrum slicing, :mod:`railvib.assembly.track_modes`), up
to a cut-off frequency, make it a :class:`~railvib.bridges.ModalBridge` whose shapes are the
*rail* displacement at a wheel: the coupled solver runs unchanged. Damping: the physical
dashpots are not proportional; the modal damping is the diagonal of ΦᵀCΦ,
``ζ_j = φ_jᵀCφ_j / (2ω_j)`` (the off-diagonal terms are dropped; exact for proportional
damping, checked against the full model in the tests).

Entry points: :func:`track_structure` and :func:`physical_track_model` take a track model
(``RailsOnPads``, ``RailsOnWinklerFoundation``) and the bridge; :func:`assemble_track_layout`
and :func:`modal_track_structure` are the two steps on a layout. The structure is cached on
disk by the layout's description (:mod:`railvib.assembly.mode_cache`, keyed before assembly
with :func:`deck_samples`), so :func:`track_structure` and :func:`modal_track_structure`
neither assemble nor solve on a hit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ..errors import ModelError
from ..track.structure import PhysicalModel, TrackLayout, TrackStructure
from . import mode_cache
from .links import GROUND, SparseRow, Triplets, unit_point
from .track_mirror import SYMMETRY_TOLERANCE, Mirror
from .track_modes import mode_count, modes_below


def seat_numbering(layout: TrackLayout) -> tuple[np.ndarray, np.ndarray, int]:
    """Sleeper and ballast DOF of every seat (−1 where none) after the rail DOFs, and the
    deck's first DOF (its modal coordinates come last)."""
    n = layout.mesh.n_dofs * layout.lines
    sleeper_dof = np.full(len(layout.seats), -1)
    ballast_dof = np.full(len(layout.seats), -1)
    for i, seat in enumerate(layout.seats):
        extra = 0 if seat.support.sleepers is None else seat.support.sleepers.layers - 1
        if extra >= 1:
            sleeper_dof[i], n = n, n + 1
        if extra >= 2:
            ballast_dof[i], n = n, n + 1
    return sleeper_dof, ballast_dof, n


@dataclass(frozen=True)
class DeckSamples:
    """Everything the assembly reads of the deck: its shapes φ_d(x, y_line) at the seats on
    the deck (``seat_shapes[i]``, zero rows elsewhere) and, per rail line, at the foundation's
    Gauss points on it (``gauss_shapes[line]``, rows for ``gauss_on_deck[line]``)."""

    seat_shapes: np.ndarray
    gauss_on_deck: tuple[np.ndarray, ...]
    gauss_shapes: tuple[np.ndarray, ...]


def deck_samples(layout: TrackLayout) -> DeckSamples | None:
    """The deck shapes where the track rests on it (:class:`DeckSamples`), or None without a
    deck."""
    deck = layout.deck
    if deck is None:
        return None
    seats = layout.seats
    seat_shapes = np.zeros((len(seats), deck.n_modes))
    on, gauss_on, gauss_shapes = [], [], []
    for line in range(layout.lines):
        on = np.array([i for i, s in enumerate(seats) if s.on_bridge and s.rail == line], int)
        if on.size:
            x = np.array([seats[i].position for i in on])
            seat_shapes[on] = deck.shapes(x, np.full(x.size, layout.lateral(line)))[0]
        xg = layout.mesh.gauss_points()[0] if layout.foundation is not None else np.zeros(0)
        inside = np.flatnonzero((xg >= 0.0) & (xg <= deck.length))
        gauss_on.append(inside)
        y = np.full(inside.size, layout.lateral(line))
        gauss_shapes.append(deck.shapes(xg[inside], y)[0] if inside.size
                            else np.zeros((0, deck.n_modes)))  # fmt: skip
    return DeckSamples(seat_shapes, tuple(gauss_on), tuple(gauss_shapes))


def assemble_track_layout(layout: TrackLayout) -> PhysicalModel:
    """Sparse M, C, K of rails, layers and deck (module docstring)."""
    mesh, f = layout.mesh, layout.factor
    seats = layout.seats
    sleeper_dof, ballast_dof, deck_offset = seat_numbering(layout)
    n_deck = layout.deck.n_modes if layout.deck is not None else 0
    n = deck_offset + n_deck
    samples = deck_samples(layout)
    deck_index = deck_offset + np.arange(n_deck)
    m, c, k = Triplets(), Triplets(), Triplets()

    dofs, ke, me = mesh.element_matrices(f * layout.rail.bending_stiffness,
                                         f * layout.rail.mass_per_length)  # fmt: skip
    for line in range(layout.lines):
        k.blocks(dofs + line * mesh.n_dofs, ke)
        m.blocks(dofs + line * mesh.n_dofs, me)
    if n_deck:
        omega, zeta = layout.deck.circular_frequencies, layout.deck.damping_ratios
        m.diagonal(deck_index, np.ones(n_deck))
        k.diagonal(deck_index, omega**2)
        c.diagonal(deck_index, 2 * zeta * omega)

    def seat_foundation(i: int) -> SparseRow:
        return (deck_index, samples.seat_shapes[i]) if seats[i].on_bridge and n_deck else GROUND

    def link(a: SparseRow, b: SparseRow, stiffness: float, damping: float) -> None:
        k.link(a, b, stiffness)
        c.link(a, b, damping)

    pad_rows, pad_cols, pad_values = [], [], []
    pad_k, pad_c = np.zeros(len(seats)), np.zeros(len(seats))
    seat_dofs, seat_weights, _, _ = mesh.interpolation(np.array([s.position for s in seats]))
    for i, seat in enumerate(seats):
        rail = (seat_dofs[i] + seat.rail * mesh.n_dofs, seat_weights[i])
        ground = seat_foundation(i)
        pads, sleepers = seat.support.pads, seat.support.sleepers
        below = ground if sleepers is None else unit_point(sleeper_dof[i])
        link(rail, below, f * pads.stiffness, f * pads.damping)
        pad_k[i], pad_c[i] = f * pads.stiffness, f * pads.damping
        pad_rows += [i] * (below[0].size + rail[0].size)
        pad_cols += [*below[0], *rail[0]]
        pad_values += [*below[1], *(-rail[1])]
        if sleepers is None:
            continue
        m.diagonal(np.array([sleeper_dof[i]]), np.array([f * sleepers.mass]))
        if sleepers.layers == 2:
            link(below, ground, f * sleepers.ballast_stiffness, f * sleepers.ballast_damping)
            continue
        ballast = unit_point(ballast_dof[i])
        m.diagonal(ballast[0], np.array([f * sleepers.ballast_mass]))
        link(below, ballast, f * sleepers.ballast_stiffness, f * sleepers.ballast_damping)
        link(ballast, ground, f * sleepers.subgrade_stiffness, f * sleepers.subgrade_damping)

    if layout.foundation is not None:
        xg, wg = mesh.gauss_points()
        wg = wg * layout.support_factor(xg)  # stiffer on a window's ramps
        gdofs, gn, _, _ = mesh.interpolation(xg)
        for line in range(layout.lines):
            deck_rows = {} if samples is None else dict(zip(
                samples.gauss_on_deck[line].tolist(), samples.gauss_shapes[line], strict=True))
            for g, (w, index, weights) in enumerate(zip(wg, gdofs, gn, strict=True)):
                rail = (index + line * mesh.n_dofs, weights)
                below = (deck_index, deck_rows[g]) if g in deck_rows else GROUND
                link(rail, below, f * layout.foundation.stiffness * w,
                     f * layout.foundation.damping * w)  # fmt: skip

    pinned = []
    if layout.pinned_ends:
        pinned = [line * mesh.n_dofs + 2 * node for line in range(layout.lines)  # w at the ends
                  for node in (0, mesh.n_nodes - 1)]  # fmt: skip
    free = np.setdiff1d(np.arange(n), pinned)
    pick = np.ix_(free, free)
    pad_difference = sp.coo_matrix((pad_values, (pad_rows, pad_cols)), shape=(len(seats), n))
    return PhysicalModel(
        layout=layout,
        mass=m.matrix(n)[pick].tocsr(),
        damping=c.matrix(n)[pick].tocsr(),
        stiffness=k.matrix(n)[pick].tocsr(),
        free=free,
        n_dofs=n,
        deck_offset=deck_offset,
        sleeper_dof=sleeper_dof,
        pad_difference=pad_difference.tocsr(),
        pad_stiffness=pad_k,
        pad_damping=pad_c,
    )


def track_mirror(physical: PhysicalModel) -> Mirror | None:
    """The left–right swap of a two-rail track over its free DOFs
    (:mod:`~railvib.assembly.track_mirror`), or None where the layout has no such symmetry:
    one rail line, seats or supports that differ by rail, or a deck mode that is neither
    symmetric nor antisymmetric at the points the track rests on."""
    layout = physical.layout
    if layout.lines != 2:
        return None
    n_rail = layout.mesh.n_dofs
    partner, rail = np.arange(physical.n_dofs), np.arange(n_rail)
    partner[rail], partner[rail + n_rail] = rail + n_rail, rail
    sleeper_dof, ballast_dof, deck_offset = seat_numbering(layout)
    right = {s.position: i for i, s in enumerate(layout.seats) if s.rail == 1}
    left = [i for i, s in enumerate(layout.seats) if s.rail == 0]
    if len(left) != len(right):
        return None
    for i in left:
        j = right.get(layout.seats[i].position)
        if j is None or (layout.seats[j].support, layout.seats[j].on_bridge) != (
            layout.seats[i].support, layout.seats[i].on_bridge):  # fmt: skip
            return None
        for dof in (sleeper_dof, ballast_dof):
            if dof[i] >= 0:
                partner[dof[i]], partner[dof[j]] = dof[j], dof[i]
    sign = np.ones(physical.n_dofs)
    samples = deck_samples(layout)
    if samples is not None:
        mates = np.array([right[layout.seats[i].position] for i in left], dtype=int)
        here = np.concatenate([samples.seat_shapes[np.array(left, dtype=int)],
                               samples.gauss_shapes[0]])  # fmt: skip
        there = np.concatenate([samples.seat_shapes[mates], samples.gauss_shapes[1]])
        scale = SYMMETRY_TOLERANCE * np.max(np.abs(here), axis=0, initial=0.0)
        for j in range(layout.deck.n_modes):
            if np.all(np.abs(there[:, j] - here[:, j]) <= scale[j]):
                continue
            if not np.all(np.abs(there[:, j] + here[:, j]) <= scale[j]):
                return None
            sign[deck_offset + j] = -1.0
    index = np.full(physical.n_dofs, -1)
    index[physical.free] = np.arange(physical.free.size)
    mapped = index[partner[physical.free]]
    if np.any(mapped < 0):
        return None
    return Mirror(mapped, sign[physical.free])


MAX_TRACK_EIGEN_MEMORY = 2e9
"""Largest memory (bytes) of the track's eigen-solution: ``TRACK_EIGEN_ARRAYS`` arrays of
n × N doubles for n DOFs and N modes below the cut-off (the eigenvectors, the modes over the
full DOFs, the pad-force shapes and the solver's working copy)."""
TRACK_EIGEN_ARRAYS = 4


def _reduced(physical: PhysicalModel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """ω, ζ and the modes over the full DOFs of ``physical`` up to its cut-off (module
    docstring), after the memory guard."""
    layout = physical.layout
    k, m = physical.stiffness, physical.mass
    n = k.shape[0]
    limit = (2 * np.pi * layout.cutoff_frequency) ** 2
    mirror = track_mirror(physical)
    count = mode_count(k, m, limit, mirror=mirror, antisymmetric=not layout.axis_loads)
    memory = TRACK_EIGEN_ARRAYS * n * count * 8.0
    if memory > MAX_TRACK_EIGEN_MEMORY:
        mesh = layout.mesh
        raise ModelError(
            f"track: the track model over x = [{mesh.start:.6g} m, {mesh.end:.6g} m] has {n} "
            f"DOFs and {count} modes below {layout.cutoff_frequency:.6g} Hz; its modes would "
            f"need ~{memory / 1e9:.3g} GB, more than {MAX_TRACK_EIGEN_MEMORY / 1e9:g} GB "
            "(docs/conventions.md, 'Limits on inputs'). Without track.flexible_length the "
            "track covers every wheel position of the run: set track.flexible_length (e.g. "
            "50 m, with track.ends: pinned: flexible track only that far before and after the "
            "deck, rigid ground beyond; docs/theory/track.md), shorten solver.after_exit, "
            "solver.duration, solver.approach or the train, or lower track.cutoff_frequency",
            title="run too large",
        )
    if count == 0:
        raise ModelError(
            f"no track mode below cutoff_frequency = {layout.cutoff_frequency:.6g} Hz; raise it"
        )
    values, vectors = modes_below(k, m, limit, mirror=mirror, antisymmetric=not layout.axis_loads)
    if values[0] <= 1e-9 * limit:
        raise ModelError("the track has a rigid-body motion (an unsupported rail or sleeper)")
    omega = np.sqrt(values)
    modal_damping = np.einsum("ij,ij->j", physical.damping @ vectors, vectors)
    modes = np.zeros((physical.n_dofs, values.size))
    modes[physical.free] = vectors
    return omega, modal_damping / (2 * omega), modes


def _structure(layout: TrackLayout, bridge_length: float,
               physical: PhysicalModel | None = None) -> TrackStructure:  # fmt: skip
    """The :class:`TrackStructure` of ``layout`` (assembled unless ``physical`` is given),
    read from the disk cache when it holds it (:mod:`~railvib.assembly.mode_cache`), else
    reduced and stored there."""
    cached = mode_cache.cache_folder() is not None
    key = mode_cache.structure_key(layout, deck_samples(layout)) if cached else ""
    stored = mode_cache.read(key, layout, physical) if cached else None
    if stored is not None:
        physical, omega, zeta, modes = stored
    else:
        physical = assemble_track_layout(layout) if physical is None else physical
        omega, zeta, modes = _reduced(physical)
        if cached:
            mode_cache.write(key, physical, omega, zeta, modes)
    return TrackStructure(physical, omega, zeta, modes, bridge_length)


def modal_track_structure(physical: PhysicalModel, bridge_length: float) -> TrackStructure:
    """The modes of ``physical`` up to its layout's ``cutoff_frequency``
    (:func:`~railvib.assembly.track_modes.modes_below`, cached on disk by
    :mod:`~railvib.assembly.mode_cache`)."""
    return _structure(physical.layout, bridge_length, physical)


def physical_track_model(
    track, bridge=None, x_start: float = 0.0, x_end: float | None = None
) -> PhysicalModel:
    """The assembled physical model (sparse M, C, K; statics and receptance) of ``track`` (a
    rail track model) from ``x_start`` to ``x_end`` (m) over ``bridge`` (a
    :class:`~railvib.bridges.ModalBridge`, a bridge model, or None for plain ground)."""
    return assemble_track_layout(track.layout(bridge, x_start, x_end))


def track_structure(
    track, bridge=None, x_start: float = 0.0, x_end: float | None = None, *,
    axis_loads: bool = False,
) -> TrackStructure:
    """The modal :class:`~railvib.track.TrackStructure` of :func:`physical_track_model` (modes
    up to the track's ``cutoff_frequency``); its ``bridge`` has the deck's length (the track's
    without one). ``axis_loads``: every load of the run is on the track axis, so the modes
    antisymmetric about it are left out (they are never excited: docs/theory/track.md)."""
    layout = track.layout(bridge, x_start, x_end, axis_loads=axis_loads)
    deck, mesh = layout.deck, layout.mesh
    return _structure(layout, deck.length if deck is not None else mesh.end - mesh.start)


__all__ = [
    "DeckSamples",
    "assemble_track_layout",
    "deck_samples",
    "modal_track_structure",
    "physical_track_model",
    "seat_numbering",
    "track_mirror",
    "track_structure",
]
