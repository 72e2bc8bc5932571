"""The track (and deck) as data: its layout, the assembled physical model and the modal
subsystem with its shape and output maps (docs/theory/track.md).

Physical DOFs: the rails (Hermite beam elements, :mod:`railvib.track.rail`), the sleepers and
ballast masses (one per rail seat) and the deck's own modal coordinates q_d. A
:class:`TrackLayout` (from ``track.layout(bridge, x_start, x_end)``) says what is where; the
assembly (:mod:`railvib.assembly.track`: every pad, ballast, subgrade or foundation
spring–dashpot is a fixed link, ``K += k (a − b)(a − b)ᵀ``) turns it into the sparse
:class:`PhysicalModel` and reduces that to its modes, the :class:`TrackStructure`, a
:class:`~railvib.bridges.ModalBridge` whose shapes are the *rail* displacement at a wheel.
Nothing here assembles: the objects evaluate what they hold (the physical model's statics
and receptance by sparse solves, the modal maps to output channels).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from ..bridges import ModalBridge, NodalShapes
from ..errors import ModelError
from .layers import Rail, Support, WinklerFoundation
from .rail import RailMesh

if TYPE_CHECKING:
    import scipy.sparse as sp

RAIL_NAMES = ("left", "right")
RAMP_STIFFENING = 1e3
"""Largest support stiffening on a window's ramp (:meth:`TrackLayout.support_factor`): the
rail's static deflection there is 1e3^(−3/4) ≈ 0.6 % of its nominal value."""


@dataclass(frozen=True)
class Seat:
    """One rail seat: where a rail meets a sleeper position."""

    rail: int
    position: float
    on_bridge: bool
    support: Support


@dataclass(frozen=True)
class TrackLayout:
    """Everything the assembly needs, in SI: rails, mesh, supports, foundation, deck."""

    rail: Rail
    lines: int  # 1: both rails lumped on the track axis; 2: left and right rail
    rail_spacing: float
    mesh: RailMesh
    seats: tuple[Seat, ...] = ()
    foundation: WinklerFoundation | None = None
    deck: ModalBridge | None = None
    pinned_ends: bool = False
    cutoff_frequency: float = 1000.0
    axis_loads: bool = False  # every load on the track axis: no antisymmetric modes (below)
    ramps: tuple[tuple[float, float], ...] = ()  # (window end, start of the nominal support)

    def support_factor(self, x) -> np.ndarray:
        """g(x) ≥ 1 multiplying every support spring and dashpot at ``x`` (m): 1 but on the
        :attr:`ramps` at the window ends, where ``g = min(s^(−4/3), RAMP_STIFFENING)`` with
        s = 3ξ² − 2ξ³ and ξ the fraction of the ramp from the window end, so the static rail
        deflection ∝ g^(−3/4) (Winkler, locally) rises as s: smoothly (C¹) from ~0 at the
        window end to its nominal value over the ramp (docs/theory/track.md)."""
        return self.support_factor_on(self.ramps, x)

    @staticmethod
    def support_factor_on(ramps: tuple[tuple[float, float], ...], x) -> np.ndarray:
        """:meth:`support_factor` of a layout with these ``ramps``."""
        factor = np.ones(np.shape(x))
        for s, _, _ in _smoothsteps(ramps, x):
            with np.errstate(divide="ignore"):
                factor *= np.minimum(s ** (-4.0 / 3.0), RAMP_STIFFENING)
        return factor

    def nominal_fraction(self, x) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """S(x) = Π s over the :attr:`ramps` and its first two x-derivatives: the fraction of
        its nominal static sinking a wheel at ``x`` (m) has, 1 on the nominal track, 0 at and
        beyond the window ends, the smoothstep s = 3ξ² − 2ξ³ on a ramp (the wheel sinking
        :meth:`support_factor` gives). The window's rigid ground and ramps are lowered by
        (1 − S) times each wheel's sinking (docs/theory/track.md, "Flexible track window")."""
        fraction, slope, curvature = np.ones(np.shape(x)), np.zeros(np.shape(x)), np.zeros(
            np.shape(x))  # fmt: skip
        for s, ds, dds in _smoothsteps(self.ramps, x):  # the product rule, factor by factor
            fraction, slope, curvature = (fraction * s, slope * s + fraction * ds,
                                          curvature * s + 2 * slope * ds + fraction * dds)
        return fraction, slope, curvature

    @property
    def factor(self) -> float:
        """1 per rail; 2 when one beam carries both rails (EI, μ and the supports doubled)."""
        return 2.0 if self.lines == 1 else 1.0

    def lateral(self, line: int) -> float:
        """y of rail ``line`` (m, +left): ±spacing/2, or 0 for the lumped single line."""
        return 0.0 if self.lines == 1 else (0.5 if line == 0 else -0.5) * self.rail_spacing


def _smoothsteps(ramps: tuple[tuple[float, float], ...], x):
    """Per ramp (end, nominal): s(ξ) = 3ξ² − 2ξ³ with ξ = (x − end)/(nominal − end) clipped to
    [0, 1], and its first two x-derivatives (zero off the ramp)."""
    x = np.asarray(x, dtype=float)
    for end, nominal in ramps:
        rate = 1.0 / (nominal - end)
        xi = np.clip((x - end) * rate, 0.0, 1.0)
        on = (xi > 0.0) & (xi < 1.0)
        yield (xi * xi * (3.0 - 2.0 * xi), np.where(on, 6.0 * xi * (1.0 - xi) * rate, 0.0),
               np.where(on, (6.0 - 12.0 * xi) * rate**2, 0.0))  # fmt: skip


@dataclass(frozen=True)
class PhysicalModel:
    """Assembled sparse M, C, K over the free DOFs (pinned rail ends removed) and the maps
    the outputs need."""

    layout: TrackLayout
    mass: sp.csr_matrix
    damping: sp.csr_matrix
    stiffness: sp.csr_matrix
    free: np.ndarray
    n_dofs: int
    deck_offset: int
    sleeper_dof: np.ndarray  # per seat, −1 where the seat has no sleeper
    pad_difference: sp.csr_matrix  # rows e_support − e_rail per seat (full DOFs)
    pad_stiffness: np.ndarray
    pad_damping: np.ndarray

    def rail_vector(self, x: float, y=None) -> np.ndarray:
        """Rail displacement at (x, y) as a row over the free DOFs (y as in
        :func:`_line_weights`)."""
        mesh = self.layout.mesh
        dofs, n, _, _ = mesh.interpolation(np.array([float(x)]))
        full = np.zeros(self.n_dofs)
        for line, w in enumerate(_line_weights(self.layout, y, 1)[0]):
            np.add.at(full, dofs[0] + line * mesh.n_dofs, w * n[0])
        return full[self.free]

    def static_rail_displacement(self, x, load_position: float, load: float, y=None):
        """Rail displacement (m, z up) at ``x`` under a downward ``load`` (N) on the rail at
        ``load_position``: ``u = K⁻¹ f``."""
        import scipy.sparse.linalg as spla

        force = -load * self.rail_vector(load_position, y)
        u = spla.spsolve(self.stiffness.tocsc(), force)
        return np.array([self.rail_vector(xi, y) @ u for xi in np.atleast_1d(x)])

    def receptance(self, frequencies, x: float, y=None, x_response: float | None = None):
        """Rail receptance α(f) = w/F (m/N, complex, e^{iωt}) with the physical dashpots:
        ``a_rᵀ (K − ω²M + iωC)⁻¹ a_f`` for a vertical force on the rail at ``x`` and the
        response at ``x_response`` (default: the same point)."""
        import scipy.sparse.linalg as spla

        a_f = self.rail_vector(x, y)
        a_r = a_f if x_response is None else self.rail_vector(x_response, y)
        k, m, c = (a.tocsc().astype(complex) for a in (self.stiffness, self.mass, self.damping))
        out = []
        for f in np.atleast_1d(np.asarray(frequencies, dtype=float)):
            w = 2 * np.pi * f
            out.append(a_r @ spla.spsolve((k - w**2 * m + 1j * w * c).tocsc(), a_f))
        return np.array(out)


def _line_weights(layout: TrackLayout, y, n_points: int) -> np.ndarray:
    """Weights ``(n_points, lines)`` of the rails a point at lateral y reads: the rail on its
    side (y > 0 left, y < 0 right), the mean of both on the track axis (y = 0 or None)."""
    if layout.lines == 1:
        return np.ones((n_points, 1))
    y = np.zeros(n_points) if y is None else np.broadcast_to(np.asarray(y, float), (n_points,))
    left = np.where(y > 0, 1.0, np.where(y < 0, 0.0, 0.5))
    return np.column_stack([left, 1.0 - left])


def _split(values: np.ndarray, maps: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """``{name: values @ shapes.T}`` of ``maps`` (each (stations, modes)) from one product of
    ``values`` (last axis: mode) with their stacked rows."""
    if not maps:
        return {}
    product = values @ np.concatenate(list(maps.values())).T
    edges = np.cumsum([0] + [m.shape[0] for m in maps.values()])
    return {name: product[..., a:b] for name, a, b in zip(maps, edges[:-1], edges[1:],
                                                          strict=True)}  # fmt: skip


def _axis_or_rail(rail: str) -> float | None:
    """The lateral position selecting ``rail`` ('axis', 'left', 'right')."""
    where = {"axis": None, "left": 1.0, "right": -1.0}
    if rail not in where:
        raise ModelError(f"rail = {rail!r}; expected one of {sorted(where)}")
    return where[rail]


@dataclass(frozen=True)
class TrackStructure:
    """The track (and deck) as a modal subsystem plus the maps from modal coordinates q to
    outputs. Pass :attr:`bridge` as ``CoupledSystem.bridge``; its shapes give the rail
    displacement (z up) under a wheel at (x, y)."""

    physical: PhysicalModel
    circular_frequencies: np.ndarray
    damping_ratios: np.ndarray
    modes: np.ndarray  # full DOFs × modes, mass-normalised (zeros at pinned DOFs)
    bridge_length: float

    # -- layout ---------------------------------------------------------------------------
    @property
    def layout(self) -> TrackLayout:
        return self.physical.layout

    @property
    def n_modes(self) -> int:
        return int(self.circular_frequencies.size)

    @property
    def deck(self) -> ModalBridge | None:
        return self.layout.deck

    @property
    def seat_positions(self) -> np.ndarray:
        return np.array([s.position for s in self.layout.seats])

    @property
    def seat_rails(self) -> np.ndarray:
        return np.array([s.rail for s in self.layout.seats], dtype=int)

    @cached_property
    def _rail_modes(self) -> np.ndarray:
        """Mode values at the rail DOFs, ``(lines, n_rail_dofs, n_modes)``."""
        n = self.layout.mesh.n_dofs
        return self.modes[: n * self.layout.lines].reshape(self.layout.lines, n, self.n_modes)

    # -- shapes ---------------------------------------------------------------------------
    def rail_shapes(self, x, y=None, derivatives: bool = True):
        """Rail displacement, slope and curvature per unit modal coordinate at ``x`` (arrays
        ``(len(x), n_modes)``) for points at lateral ``y`` (see :func:`_line_weights`); zero off
        the rail. ``derivatives=False`` returns the displacement alone."""
        x = np.asarray(x, dtype=float).ravel()
        dofs, n, dn, ddn = self.layout.mesh.interpolation(x)
        weights = _line_weights(self.layout, y, x.size)
        bases = (n, dn, ddn) if derivatives else (n,)
        out = [np.zeros((x.size, self.n_modes)) for _ in bases]
        for line in range(self.layout.lines):
            w = weights[:, line]
            if not w.any():
                continue
            for a in range(4):
                rows = self._rail_modes[line][dofs[:, a]]
                for values, basis in zip(out, bases, strict=True):
                    values += (w * basis[:, a])[:, None] * rows
        return tuple(out) if derivatives else out[0]

    @cached_property
    def bridge(self) -> ModalBridge:
        """The modal subsystem for the coupled solver (rail under the wheel)."""
        mesh, lines = self.layout.mesh, self.layout.lines
        return ModalBridge(
            length=self.bridge_length,
            circular_frequencies=self.circular_frequencies,
            damping_ratios=self.damping_ratios,
            shapes=self.rail_shapes,
            values=lambda x, y=None: self.rail_shapes(x, y, derivatives=False),
            nodal=self._axis_nodal() if self._rails_equal else NodalShapes(
                extent=self.extent, nodes=mesh.nodes,
                element_dofs=np.broadcast_to(mesh.element_dofs, (lines,) + mesh.element_dofs.shape),
                values=self._rail_modes,
                line_weights=lambda y: _line_weights(self.layout, y, np.size(y)),
            ),
        )  # fmt: skip

    @cached_property
    def _rails_equal(self) -> bool:
        """Reduced for loads on the track axis with both rails' mode values equal bit for bit
        (the mirror's symmetric half alone; without a mirror every mode is kept)."""
        modes = self._rail_modes
        return self.layout.axis_loads and modes.shape[0] == 2 and np.array_equal(*modes)

    def _axis_nodal(self) -> NodalShapes:
        """The step loop's shapes of a structure reduced for loads on the track axis
        (``axis_loads``): its modes are symmetric, the two rails' nodal values equal bit for
        bit, so the mean of the rails is the left rail's values with weight 1 (the same bits
        as ½ left + ½ right: scaling by ½ and doubling are exact). A wheel off the axis would
        need the modes left out, so it is refused."""
        mesh = self.layout.mesh

        def line_weights(y) -> np.ndarray:
            off = np.flatnonzero(np.asarray(y, dtype=float) != 0.0)
            if off.size:
                raise ModelError(
                    f"a wheel at lateral position {float(np.ravel(y)[off[0]]):.6g} m on a track "
                    "structure reduced for loads on the track axis (axis_loads=True: without its "
                    "antisymmetric modes); build it with track_structure(..., axis_loads=False)")
            return np.ones((np.size(y), 1))

        return NodalShapes(extent=self.extent, nodes=mesh.nodes,
                           element_dofs=mesh.element_dofs[None], values=self._rail_modes[:1],
                           line_weights=line_weights)  # fmt: skip

    def deck_shapes(self, x, y=None) -> np.ndarray:
        """Deck displacement per unit modal coordinate at stations ``x`` (``(len(x), n_modes)``),
        for ``bridge_channels``; zeros without a deck."""
        x = np.asarray(x, dtype=float).ravel()
        if self.deck is None or self.deck.n_modes == 0:
            return np.zeros((x.size, self.n_modes))
        offset = self.physical.deck_offset
        rows = self.modes[offset : offset + self.deck.n_modes]
        return self.deck.shapes(x, y)[0] @ rows

    def rail_station_shapes(self, x, rail: str = "axis") -> np.ndarray:
        """Rail displacement per unit modal coordinate at ``x`` on ``rail`` ('axis': the mean of
        the rails, 'left', 'right')."""
        return self.rail_shapes(x, _axis_or_rail(rail), derivatives=False)

    @cached_property
    def pad_force_shapes(self) -> tuple[np.ndarray, np.ndarray]:
        """(S_k, S_c), each ``(n_seats, n_modes)``: pad forces (compression positive) are
        ``S_k q + S_c q̇`` = k (z_below − z_rail) + c (ż_below − ż_rail)."""
        diff = self.physical.pad_difference @ self.modes
        return self.physical.pad_stiffness[:, None] * diff, self.physical.pad_damping[
            :, None
        ] * diff

    @cached_property
    def sleeper_shapes(self) -> np.ndarray:
        """Sleeper displacement per unit modal coordinate ``(n_seats, n_modes)``; NaN rows at
        seats without sleepers."""
        dof = self.physical.sleeper_dof
        out = np.full((dof.size, self.n_modes), np.nan)
        out[dof >= 0] = self.modes[dof[dof >= 0]]
        return out

    # -- structure interface (shared with railvib.bridges.ModalBridge) ----------------------
    @property
    def extent(self) -> tuple[float, float]:
        """(first, last) x (m) of the rails: where a wheel loads the track."""
        mesh = self.layout.mesh
        return float(mesh.start), float(mesh.end)

    def station_shapes(self, x) -> np.ndarray:
        """Deck displacement per unit modal coordinate at the bridge stations ``x``."""
        return self.deck_shapes(x)

    # -- outputs --------------------------------------------------------------------------
    def nearest_seats(self, x, line: int) -> np.ndarray:
        """Index of the seat on rail ``line`` nearest each position."""
        on = np.flatnonzero(self.seat_rails == line)
        if on.size == 0:
            raise ModelError("the track has no discrete rail seats (a Winkler foundation)")
        positions = self.seat_positions[on]
        return on[np.argmin(np.abs(positions[None, :] - np.asarray(x, float)[:, None]), axis=1)]

    def channels(
        self,
        q: np.ndarray,
        qd: np.ndarray,
        bridge_stations,
        stations,
        lead: tuple[str, ...] = ("time",),
    ) -> dict[str, tuple]:
        """Track data variables from modal histories (last axis: mode) at rail ``stations``
        (``bridge_stations`` are not used: the deck outputs come from :meth:`station_shapes`):

        * ``rail_displacement`` (lead…, rail_station), m, z up: the track axis (mean of the
          rails, or the one lumped rail);
        * ``pad_force`` (…, rail_station), N, compression positive: the pads of the sleeper
          nearest each station, summed over the rails; ``sleeper_displacement`` (…,
          rail_station), m: that sleeper (mean over the rails; with sleepers only);
        * with two rails the same per rail, ``rail_displacement_per_rail`` etc. (…, rail,
          rail_station).
        """
        stations = np.asarray(stations, dtype=float)
        dims, per_rail = (*lead, "rail_station"), (*lead, "rail", "rail_station")
        lines = self.layout.lines
        s_k, s_c = self.pad_force_shapes
        seats = [self.nearest_seats(stations, line) for line in range(lines)] if s_k.size else []
        has_sleepers = bool(seats) and bool(np.any(self.physical.sleeper_dof >= 0))
        rails = [self.rail_station_shapes(stations, r) for r in RAIL_NAMES] if lines == 2 else []
        # every map of q in one product and every map of q̇ in another: q is read once
        of_q = {"axis": self.rail_station_shapes(stations)}
        of_q |= {f"rail {i}": r for i, r in enumerate(rails)}
        of_q |= {f"pad {i}": s_k[s] for i, s in enumerate(seats)}
        of_q |= {f"sleeper {i}": self.sleeper_shapes[s] for i, s in enumerate(seats)
                 if has_sleepers}  # fmt: skip
        values = _split(q, of_q) | _split(qd, {f"pad rate {i}": s_c[s]
                                               for i, s in enumerate(seats)})  # fmt: skip
        out = {"rail_displacement": (dims, values["axis"], {"units": "m"})}
        pads = [values[f"pad {i}"] + values[f"pad rate {i}"] for i in range(len(seats))]
        sleepers = [values[f"sleeper {i}"] for i in range(len(seats)) if has_sleepers]
        if seats:
            out["pad_force"] = (dims, sum(pads), {"units": "N"})
            if sleepers:
                out["sleeper_displacement"] = (dims, sum(sleepers) / lines, {"units": "m"})
        if lines == 2:
            stack = {"rail_displacement": [values["rail 0"], values["rail 1"]]}
            if seats:
                stack["pad_force"] = pads
                if sleepers:
                    stack["sleeper_displacement"] = sleepers
            for name, parts in stack.items():
                units = out[name][2]
                out[f"{name}_per_rail"] = (per_rail, np.stack(parts, axis=-2), units)
        return out

    def coords(self, stations) -> dict[str, tuple]:
        """Coordinates of :meth:`channels`: ``rail_station`` (m), ``pad_position`` (m, the
        sleeper used for pad forces) and, with two rails, ``rail``."""
        stations = np.asarray(stations, dtype=float)
        out = {"rail_station": ("rail_station", stations, {"units": "m"})}
        if self.layout.seats:
            seats = self.nearest_seats(stations, 0)
            out["pad_position"] = ("rail_station", self.seat_positions[seats], {"units": "m"})
        if self.layout.lines == 2:
            out["rail"] = ("rail", np.array(RAIL_NAMES, dtype=object))
        return out

    def static_rail_displacement(self, x, load_position: float, load: float, y=None, *,
                                 modal: bool = False) -> np.ndarray:  # fmt: skip
        """Rail displacement (m, z up) at ``x`` under a downward ``load`` (N) on the rail at
        ``load_position`` (lateral ``y``): of the physical model (``K⁻¹ f``), or with
        ``modal=True`` of the retained modes, ``Σ_j φ_j φ_jᵀ f / ω_j²``."""
        if not modal:
            return self.physical.static_rail_displacement(x, load_position, load, y)
        x = np.atleast_1d(np.asarray(x, dtype=float))
        source = self.rail_shapes(np.array([load_position]), y, derivatives=False)[0]
        shapes = self.rail_shapes(x, y, derivatives=False)
        return -load * shapes @ (source / self.circular_frequencies**2)

    def modal_receptance(self, frequencies, x: float, y=None, x_response: float | None = None):
        """Rail receptance of the retained modes with their modal damping,
        ``Σ_j φ_j(x_r) φ_j(x) / (ω_j² − ω² + 2iζ_j ω_j ω)``; against
        :meth:`PhysicalModel.receptance` the difference is the modal truncation and the dropped
        off-diagonal damping."""
        w = 2 * np.pi * np.atleast_1d(np.asarray(frequencies, dtype=float))[:, None]
        source = self.rail_shapes(np.array([x]), y, derivatives=False)[0]
        where = x if x_response is None else x_response
        response = self.rail_shapes(np.array([where]), y, derivatives=False)[0]
        omega, zeta = self.circular_frequencies, self.damping_ratios
        return np.sum(source * response / (omega**2 - w**2 + 2j * zeta * omega * w), axis=1)
