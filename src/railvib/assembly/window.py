"""The level of the rigid ground beyond a flexible-track window (docs/theory/track.md,
"Flexible track window").

On a continuous track every wheel runs at r(x) − w_s: the rail's static sinking under it. A
window models the track only over [−ℓ, L + ℓ]; beyond it the wheels ride on rigid ground and
on the window's ramps their sinking rises from ~0 at the ends to w_s (the smoothstep S of
:meth:`~railvib.track.structure.TrackLayout.nominal_fraction`). Left at r(x), that ground
makes each car drop by w_s on entering the window, which excites the car body at its bounce
frequency for seconds. Lowering the ground and the ramps by w_s (1 − S(x)) keeps every wheel's
static level at r − w_s throughout, so the entry is level.
"""

from __future__ import annotations

import numpy as np

from ..track.structure import TrackStructure

BAY_SAMPLES = 8
"""Positions over one support bay over which a wheel's sinking is averaged (the sinking
varies by a few per cent from over a sleeper to mid-bay)."""
CHUNK_BYTES = 32 * 2**20
"""Largest size of the mode shapes evaluated at once (the wheels in chunks of rows)."""


def window_sinking(structure: TrackStructure, distance: np.ndarray, lateral: np.ndarray,
                   static_loads: np.ndarray) -> np.ndarray:  # fmt: skip
    """w_s (W,) m, each wheel's static sinking on the window's nominal track: the rail's
    static deflection under it by the structure's own modes, z_w = Σ_j φ_j(x_w) q_j with
    q_j = −Σ_v P_v φ_j(x_v)/ω_j² (P_v the static wheel loads, down), wheel w at a reference
    point x_ref and the train's other wheels at their distances from it, averaged over one
    support bay. x_ref is midway between the first ramp's nominal end and the deck's end on
    that side (the window's centre without a deck): ℓ/4 from both. On a continuous (Winkler)
    support the point alone. Empty without ramps (no window: nothing to lower)."""
    layout = structure.layout
    if not layout.ramps:
        return np.zeros(0)
    end, nominal = layout.ramps[0]
    length = 0.0 if layout.deck is None else layout.deck.length
    edge = 0.0 if nominal > end else length
    x_ref = 0.5 * (nominal + edge)
    seats = np.unique([seat.position for seat in layout.seats if seat.rail == 0])
    bay = float(np.median(np.diff(seats))) if seats.size > 1 else 0.0
    offsets = np.arange(BAY_SAMPLES) * bay / BAY_SAMPLES if bay > 0 else np.zeros(1)
    bridge = structure.bridge
    n_wheels, n_modes = distance.size, bridge.circular_frequencies.size
    sinking = np.zeros(n_wheels)
    rows = max(1, CHUNK_BYTES // (8 * n_wheels * max(n_modes, 1)))  # φ of a chunk of rows
    for first in range(0, n_wheels, rows):
        own = np.arange(first, min(first + rows, n_wheels))
        # row w: every wheel v at x_ref − (d_v − d_w), i.e. wheel w at x_ref
        relative = x_ref - (distance[None, :] - distance[own, None])
        ys = np.broadcast_to(lateral, relative.shape).ravel()
        for offset in offsets:
            phi = bridge.displacement_shapes((relative + offset).ravel(), ys).reshape(
                own.size, n_wheels, n_modes)  # fmt: skip
            q = -np.einsum("wvj,v->wj", phi, static_loads) / bridge.circular_frequencies**2
            sinking[own] -= np.einsum("wj,wj->w", phi[np.arange(own.size), own], q)
    return sinking / offsets.size
