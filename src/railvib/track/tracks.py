"""Track models of a scenario: rails on discrete pads, or on a Winkler foundation.

``track.layout(bridge, x_start, x_end)`` lays the rails from ``x_start`` to ``x_end`` (m along
the track; extended to whole sleeper bays), supported on the ground outside the deck and on the
deck (at the rails' lateral positions) over ``0 ≤ x ≤ L``: a
:class:`~railvib.track.structure.TrackLayout`. The assembly turns it into the modal
:class:`~railvib.track.structure.TrackStructure`:
``railvib.assembly.track_structure(track, bridge, x_start, x_end)`` (docs/theory/track.md).
A run models the track under every wheel position (:meth:`_RailTrack.modelled_extent`), or
with ``flexible_length`` ℓ only over the window [−ℓ, L + ℓ] around the deck, with the rails
pinned at its ends: wheels outside ride on rigid ground (docs/theory/track.md, "Flexible
track window").
"""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from pydantic import Field, model_validator

from .._model import Model
from ..bridges import ModalBridge
from ..errors import FieldProblems, ModelError
from ..units import format_value, quantity
from .layers import Rail, Support, WinklerFoundation
from .rail import RailMesh, uniform_nodes, with_nodes_at
from .structure import Seat, TrackLayout, TrackStructure


def _deck(bridge) -> ModalBridge | None:
    if bridge is None or isinstance(bridge, ModalBridge):
        return bridge
    return bridge.modal_basis()


class _RailTrack(Model):
    """Fields shared by the rail track models."""

    rail: Rail = Field(default_factory=Rail, description="one rail (default 60E1)")
    rails: Literal[1, 2] = Field(
        2,
        description="2: left and right rail at y = ±rail_spacing/2; 1: one beam on the track "
        "axis carrying both rails (EI, μ and every support doubled: a 2-D model)",
    )
    rail_spacing: quantity("m", gt=0) = Field(1.5, description="lateral distance of the rails")
    ends: Literal["free", "pinned"] = Field("free", description="rail end conditions")
    joints: Literal["continuous", "hinged"] = Field(
        "continuous",
        description="the rails at the deck ends: continuous, or hinged (an expansion joint "
        "that carries shear but no bending moment)",
    )
    cutoff_frequency: quantity("Hz", gt=0) = Field(
        1000.0, description="retain the track (and deck) modes up to this frequency"
    )
    flexible_length: quantity("m", gt=0) | None = Field(
        None,
        description="model the flexible track only this far before the deck and after it "
        "(around x = 0 without a deck): wheels beyond ride on rigid ground at their static "
        "sinking on the track and enter over "
        "pinned rail ends (ends: pinned) and a ramp of stiffer supports over the outer half; "
        "at least 4π/β (β: the rail's decay wavenumber on the ground support). Default: the "
        "track under every wheel position of the run",
    )

    @model_validator(mode="after")
    def _window_valid(self) -> _RailTrack:
        if self.flexible_length is None:
            return self
        length = format_value(self.flexible_length, "m")
        problems = []
        if self.ends != "pinned":
            problems.append(("ends", (
                f"{self.ends} with flexible_length = {length}; the window needs ends: pinned: "
                "a wheel entering the window onto a free rail end loads it with a step and "
                "sinks ~4× the static deflection of a continuous rail (docs/theory/track.md)"
            )))  # fmt: skip
        shortest = self.shortest_window()
        if self.flexible_length < shortest:
            problems.append(("flexible_length", (
                f"{length} is shorter than 4π/β = {format_value(shortest, 'm')}: the inner "
                "half of the window, with the nominal supports, must span one wavelength 2π/β "
                "of the rail's static deflection on the ground support (β = (k/4EI)^¼) so the "
                f"ramp does not stiffen the track on the deck; use at least "
                f"{format_value(shortest, 'm')} (tens of metres keep the wheels' entry "
                "transient off the deck)"
            )))  # fmt: skip
        if problems:
            raise FieldProblems(problems)
        return self

    def foundation_modulus(self) -> float:
        """k (N/m²): the ground support under one rail per unit length (static, in series)."""
        raise NotImplementedError

    def shortest_window(self) -> float:
        """4π/β (m), β = (k/4EI)^¼ of one rail on :meth:`foundation_modulus` k: the shortest
        ``flexible_length``, whose inner half (nominal supports; the outer half is the ramp,
        :meth:`ramps`) spans 2π/β, over which the static deflection line
        e^{−βx}(cos βx + sin βx) decays to e^{−2π} ≈ 0.2 % (Hetényi 1946)."""
        beta = (self.foundation_modulus() / (4 * self.rail.bending_stiffness)) ** 0.25
        return 4 * np.pi / beta

    def modelled_extent(self, deck_length: float, x_start: float,
                        x_end: float) -> tuple[float, float]:  # fmt: skip
        """The x range (m) the track is modelled over for wheels over [``x_start``,
        ``x_end``]: all of it, or with ``flexible_length`` ℓ its part within the window
        [−ℓ, L + ℓ] around the deck of length L (0 without a deck)."""
        if self.flexible_length is None:
            return x_start, x_end
        ell = float(self.flexible_length)
        return max(x_start, -ell), min(x_end, deck_length + ell)

    def _extent(self, deck: ModalBridge | None, x_start: float, x_end: float) -> None:
        problems = []
        if not x_end > x_start:
            problems.append(f"x_end = {format_value(x_end, 'm')} must exceed x_start = "
                            f"{format_value(x_start, 'm')}")  # fmt: skip
        if deck is not None and (x_start > 0 or x_end < deck.length):
            problems.append(
                f"the track [{format_value(x_start, 'm')}, {format_value(x_end, 'm')}] must "
                f"cover the deck [0 m, {format_value(deck.length, 'm')}]"
            )
        if problems:
            raise ModelError(problems, title="invalid track extent")

    def _layout(self, nodes: np.ndarray, deck: ModalBridge | None, fixed=(), **parts):
        """The layout on ``nodes``, with nodes added at the deck ends (hinged there if
        ``joints`` says so); ``fixed`` nodes (sleepers) are not moved; ``parts``: the
        :class:`TrackLayout` fields the track type sets (seats, foundation, ramps, axis_loads)."""
        hinges: list[int] = []
        if deck is not None:
            nodes, ends = with_nodes_at(nodes, [0.0, deck.length], fixed)
            hinges = ends if self.joints == "hinged" else []
        mesh = RailMesh(nodes, tuple(hinges))
        return TrackLayout(
            rail=self.rail, lines=self.rails, rail_spacing=self.rail_spacing, mesh=mesh,
            deck=deck, pinned_ends=self.ends == "pinned", cutoff_frequency=self.cutoff_frequency,
            **parts,
        )  # fmt: skip

    def ramps(self, deck: ModalBridge | None, x_start: float,
              x_end: float) -> tuple[tuple[float, float], ...]:  # fmt: skip
        """The graded ends of a track from ``x_start`` to ``x_end`` (m): with
        ``flexible_length`` ℓ, each end at or beyond the window [−ℓ, L + ℓ] gets a ramp of
        length ℓ/2 inwards, (end, end ± ℓ/2) (:meth:`TrackLayout.support_factor`); none
        otherwise."""
        if self.flexible_length is None:
            return ()
        ell, length = float(self.flexible_length), 0.0 if deck is None else deck.length
        out = []
        if x_start <= -ell:
            out.append((x_start, x_start + 0.5 * ell))
        if x_end >= length + ell:
            out.append((x_end, x_end - 0.5 * ell))
        return tuple(out)

    def layout(self, bridge=None, x_start: float = 0.0, x_end: float | None = None, *,
               axis_loads: bool = False) -> TrackLayout:  # fmt: skip
        """What the assembly needs, in SI: the track from ``x_start`` to ``x_end`` (m) over
        ``bridge`` (a :class:`ModalBridge`, a bridge model, or None for plain ground), checked
        to cover the deck. ``axis_loads``: every load the run puts on the track acts on its
        axis (the mean of the rails), so the modes antisymmetric about it need not be solved
        (docs/theory/track.md, "Reduction to modes")."""
        deck = _deck(bridge)
        if x_end is None:
            raise ModelError("x_end (m) is required: where the track ends")
        self._extent(deck, float(x_start), float(x_end))
        ramps = self.ramps(deck, float(x_start), float(x_end))
        return self._laid_out(deck, float(x_start), float(x_end), ramps=ramps,
                              axis_loads=axis_loads)

    def _laid_out(self, deck: ModalBridge | None, x_start: float, x_end: float,
                  **parts) -> TrackLayout:
        """The layout from ``x_start`` to ``x_end``; ``parts``: the :class:`TrackLayout`
        fields the caller sets (``ramps``, ``axis_loads``), passed on."""
        raise NotImplementedError


class RailsOnPads(_RailTrack):
    """Rails on discrete pads at sleeper spacing; below the pads sleepers on ballast (two or
    three layers) or the foundation directly. ``bridge_support`` (default: ``support``) is the
    support on the deck: the stiffness transition at the abutments."""

    type: Literal["rails_on_pads"] = "rails_on_pads"
    sleeper_spacing: quantity("m", gt=0) = Field(0.6, description="distance d of the sleepers")
    sleeper_offset: quantity("m") | None = Field(
        None, description="a sleeper position (default d/2: sleepers at (i + ½) d)"
    )
    support: Support = Field(description="pads and sleepers on the ground")
    bridge_support: Support | None = Field(None, description="on the deck (default: support)")
    elements_per_bay: int = Field(2, ge=2, le=32, description="rail elements between sleepers")

    def sleeper_positions(self, x_start: float, x_end: float) -> np.ndarray:
        """Sleeper positions covering [x_start, x_end] (one beyond each end if off-grid)."""
        d = self.sleeper_spacing
        offset = 0.5 * d if self.sleeper_offset is None else self.sleeper_offset
        first = int(np.floor((x_start - offset) / d + 1e-9))
        last = int(np.ceil((x_end - offset) / d - 1e-9))
        return offset + d * np.arange(first, last + 1)

    def _laid_out(self, deck: ModalBridge | None, x_start: float, x_end: float,
                  **parts) -> TrackLayout:
        sleepers = self.sleeper_positions(x_start, x_end)
        nodes = np.linspace(sleepers[0], sleepers[-1],
                            (sleepers.size - 1) * self.elements_per_bay + 1)  # fmt: skip
        length = deck.length if deck is not None else -np.inf
        factors = TrackLayout.support_factor_on(parts["ramps"], sleepers)
        supports = [self.support.stiffened(float(g)) for g in factors]
        seats = []
        for line in range(self.rails):
            for x, ground in zip(sleepers, supports, strict=True):
                on_bridge = bool(0.0 <= x <= length)
                support = self.bridge_support if on_bridge and self.bridge_support else ground
                seats.append(Seat(line, float(x), on_bridge, support))
        return self._layout(nodes, deck, sleepers, seats=tuple(seats), **parts)

    def foundation_modulus(self) -> float:
        """k = k_s/d: the ground ``support``'s pad, ballast and subgrade springs in series
        (k_s) per sleeper spacing d."""
        springs = [self.support.pads.stiffness]
        sleepers = self.support.sleepers
        if sleepers is not None:
            springs.append(sleepers.ballast_stiffness)
            if sleepers.subgrade_stiffness is not None:
                springs.append(sleepers.subgrade_stiffness)
        return 1.0 / sum(1.0 / float(k) for k in springs) / float(self.sleeper_spacing)


class RailsOnWinklerFoundation(_RailTrack):
    """Rails on a continuous Winkler foundation (to the ground, and to the deck on a bridge)."""

    type: Literal["rails_on_winkler_foundation"] = "rails_on_winkler_foundation"
    foundation: WinklerFoundation = Field(description="Winkler foundation under each rail")
    element_length: quantity("m", gt=0) = Field(0.25, description="rail element length")

    def _laid_out(self, deck: ModalBridge | None, x_start: float, x_end: float,
                  **parts) -> TrackLayout:
        nodes = uniform_nodes(x_start, x_end, self.element_length)
        return self._layout(nodes, deck, foundation=self.foundation, **parts)

    def foundation_modulus(self) -> float:
        """k: the foundation modulus."""
        return float(self.foundation.stiffness)


Track = Annotated[RailsOnPads | RailsOnWinklerFoundation, Field(discriminator="type")]

__all__ = ["RailsOnPads", "RailsOnWinklerFoundation", "Track", "TrackStructure"]
