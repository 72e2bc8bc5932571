"""Modal bridge subsystem: mass-normalised modes with diagonal damping and stiffness.

A bridge in modal coordinates q has unit modal masses, so its equations are
``q̈_j + 2 ζ_j ω_j q̇_j + ω_j² q_j = φ_j(x)·F`` for a vertical force F at x (z up).
:class:`ModalBridge` holds ω_j, ζ_j and a function returning φ_j(x), φ_j'(x), φ_j''(x)
(shapes are zero outside the deck, so wheels on the approach or beyond the exit load nothing).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

ShapeFunction = Callable[..., tuple[np.ndarray, np.ndarray, np.ndarray]]
TwistFunction = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class SineShapes:
    """Closed form of vertical shapes that are sines: φ_j(x, y) = (amplitude_j + y
    per_lateral_j) sin(k_j x) on 0 ≤ x ≤ length, zero off it, in the same arithmetic as the
    bridge's ``values`` (so compiled kernels can evaluate them in their step loop)."""

    length: float
    wave_numbers: np.ndarray
    amplitudes: np.ndarray
    per_lateral: np.ndarray


@dataclass(frozen=True)
class NodalShapes:
    """Shapes interpolated from nodal mode values by cubic Hermite elements (rails, FE beams):
    φ_j(x, y) = Σ_l c_l(y) Σ_a N_a(ξ) values[l, element_dofs[l, e, a], j] on the element e
    holding x, zero off ``extent`` (``railvib.track.rail.hermite``; kernels evaluate the same
    sum in their step loop). ``line_weights(y)`` gives c_l, shape ``(len(y), lines)``."""

    extent: tuple[float, float]
    nodes: np.ndarray  # (N,) ascending
    element_dofs: np.ndarray  # (lines, N − 1, 4)
    values: np.ndarray  # (lines, n_dofs, n_modes)
    line_weights: Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class ModalBridge:
    """Modal basis of a bridge deck (vertical displacement of the track axis).

    ``shapes(x, y)`` returns three arrays of shape ``(len(x), n_modes)``: the mass-normalised
    vertical mode displacements, their slopes d/dx and curvatures d²/dx² of points at positions
    ``x`` (m) along the deck and ``y`` (m, left of the track axis; ``None`` = on it). A deck
    that twists gives w(x) + y·θ(x) there; one that does not ignores ``y``.
    ``radial_shapes(x, y)``, for decks with horizontal (radial, outward positive) modes such as
    curved beams, returns the same three arrays for the radial displacement; radial wheel forces
    (centrifugal) load the modes through them. ``values(x, y)``, when given, returns φ alone
    (faster where slopes and curvatures are not needed). ``twist_shapes(x)``, for decks that
    twist, returns the deck rotation θ_j(x) about x (rad, right-handed; the deck's roll),
    shape ``(len(x), n_modes)``. ``lateral_shapes(x, y)``, for decks with lateral modes, returns
    the three arrays for the lateral displacement (+y, to the left of the direction of travel)
    of the rail point at (x, y): the deck's lateral forces from wheelsets that steer load the
    modes through them. ``sine``, for decks whose vertical shapes are sines, is their closed
    form (:class:`SineShapes`); ``nodal``, for shapes interpolated from nodal values, their
    element data (:class:`NodalShapes`): compiled kernels evaluate either in their step loop.

    The structure interface :func:`railvib.record` and the batched sweeps read (shared with
    :class:`railvib.track.TrackStructure`): :attr:`bridge` (the modal basis the wheels load),
    :attr:`extent` (where its shapes can be non-zero), :meth:`station_shapes` (deck
    displacement at output stations), :meth:`channels` and :meth:`coords` (the extra outputs).
    """

    length: float
    circular_frequencies: np.ndarray
    damping_ratios: np.ndarray
    shapes: ShapeFunction
    radial_shapes: ShapeFunction | None = None
    twist_shapes: TwistFunction | None = None
    values: Callable[..., np.ndarray] | None = None
    lateral_shapes: ShapeFunction | None = None
    sine: SineShapes | None = None
    nodal: NodalShapes | None = None

    @property
    def n_modes(self) -> int:
        return int(self.circular_frequencies.size)

    @property
    def frequencies(self) -> np.ndarray:
        """Natural frequencies f_j = ω_j / 2π (Hz)."""
        return self.circular_frequencies / (2 * np.pi)

    @property
    def dof_names(self) -> list[str]:
        return [f"bridge.mode[{j + 1}]" for j in range(self.n_modes)]

    @classmethod
    def rigid_ground(cls) -> ModalBridge:
        """No bridge: zero modes (vehicle-only runs on rigid track)."""

        def shapes(x: np.ndarray, y: np.ndarray | None = None):
            empty = np.zeros((np.size(x), 0))
            return empty, empty, empty

        return cls(0.0, np.zeros(0), np.zeros(0), shapes)

    def displacement_shapes(self, x: np.ndarray, y: np.ndarray | None = None) -> np.ndarray:
        """φ_j(x, y) only, shape ``(len(x), n_modes)``."""
        x = np.asarray(x, dtype=float)
        return self.values(x, y) if self.values is not None else self.shapes(x, y)[0]

    # -- structure interface (shared with railvib.track.TrackStructure) --------------------
    @property
    def bridge(self) -> ModalBridge:
        """The modal basis the wheels load: the deck itself."""
        return self

    @property
    def extent(self) -> tuple[float, float]:
        """(first, last) x (m) where the shapes may be non-zero: the deck."""
        return 0.0, self.length

    def station_shapes(self, x) -> np.ndarray:
        """Deck displacement per unit modal coordinate at stations ``x`` (track axis)."""
        return self.displacement_shapes(np.asarray(x, dtype=float))

    def channels(self, q: np.ndarray, qd: np.ndarray, stations, rail_stations,
                 lead: tuple[str, ...] = ("time",)) -> dict[str, tuple]:  # fmt: skip
        """``bridge_twist`` (rad, deck rotation about x, right-handed) and
        ``bridge_radial_displacement`` (m, outward, at the load height) at the stations, for
        decks with twist or radial shapes; modal histories ``q`` (lead…, mode)."""
        at_stations, data = (*lead, "station"), {}
        stations = np.asarray(stations, dtype=float)
        if self.twist_shapes is not None:
            twist = q @ self.twist_shapes(stations).T
            data["bridge_twist"] = (at_stations, twist, {"units": "rad"})
        if self.radial_shapes is not None:
            radial = q @ self.radial_shapes(stations, None)[0].T
            data["bridge_radial_displacement"] = (at_stations, radial, {"units": "m"})
        return data

    def coords(self, rail_stations) -> dict[str, tuple]:
        """No coordinates beyond the stations'."""
        return {}
