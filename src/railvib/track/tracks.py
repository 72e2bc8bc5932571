"""Track models of a scenario: rails on discrete pads, or on a Winkler foundation.

``track.layout(bridge, x_start, x_end)`` lays the rails from ``x_start`` to ``x_end`` (m along
the track; extended to whole sleeper bays), supported on the ground outside the deck and on the
deck (at the rails' lateral positions) over ``0 ≤ x ≤ L``: a
:class:`~railvib.track.structure.TrackLayout`. The assembly turns it into the modal
:class:`~railvib.track.structure.TrackStructure`:
``railvib.assembly.track_structure(track, bridge, x_start, x_end)`` (docs/theory/track.md).
"""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from pydantic import Field

from .._model import Model
from ..bridges import ModalBridge
from ..errors import ModelError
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
        :class:`TrackLayout` fields the track type sets (seats, foundation, axis_loads)."""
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
        return self._laid_out(deck, float(x_start), float(x_end), axis_loads)

    def _laid_out(self, deck: ModalBridge | None, x_start: float, x_end: float,
                  axis_loads: bool) -> TrackLayout:  # fmt: skip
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
                  axis_loads: bool) -> TrackLayout:  # fmt: skip
        sleepers = self.sleeper_positions(x_start, x_end)
        nodes = np.linspace(sleepers[0], sleepers[-1],
                            (sleepers.size - 1) * self.elements_per_bay + 1)  # fmt: skip
        length = deck.length if deck is not None else -np.inf
        seats = []
        for line in range(self.rails):
            for x in sleepers:
                on_bridge = bool(0.0 <= x <= length)
                support = self.bridge_support if on_bridge and self.bridge_support else self.support
                seats.append(Seat(line, float(x), on_bridge, support))
        return self._layout(nodes, deck, sleepers, seats=tuple(seats), axis_loads=axis_loads)


class RailsOnWinklerFoundation(_RailTrack):
    """Rails on a continuous Winkler foundation (to the ground, and to the deck on a bridge)."""

    type: Literal["rails_on_winkler_foundation"] = "rails_on_winkler_foundation"
    foundation: WinklerFoundation = Field(description="Winkler foundation under each rail")
    element_length: quantity("m", gt=0) = Field(0.25, description="rail element length")

    def _laid_out(self, deck: ModalBridge | None, x_start: float, x_end: float,
                  axis_loads: bool) -> TrackLayout:  # fmt: skip
        nodes = uniform_nodes(x_start, x_end, self.element_length)
        return self._layout(nodes, deck, foundation=self.foundation, axis_loads=axis_loads)


Track = Annotated[RailsOnPads | RailsOnWinklerFoundation, Field(discriminator="type")]

__all__ = ["RailsOnPads", "RailsOnWinklerFoundation", "Track", "TrackStructure"]
