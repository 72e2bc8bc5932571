"""Cable-stayed bridge: a Levy plate deck over several spans, tower legs and stay cables, by
component mode synthesis (docs/theory/bridges.md, "Cable-stayed bridges"; after the seed paper
``000_2c240da8608ccf4d`` §2.2 and §3.1–3.2, generalised to any layout).

Components, each by its mass-normalised modes:

* the deck: one Levy plate (:mod:`railvib.bridges.levy`) over the whole length a = Σ spans,
  simply supported at its two ends and free along its edges, its ``deck_modes`` lowest modes;
* a tower leg per tower and cable plane (:mod:`railvib.bridges.towers`): a cantilever fixed at
  its base, bending in the plane of its cables (longitudinal u(z)), and a fixed–free bar
  axially (vertical v(z)).

Links (springs k g gᵀ, :mod:`railvib.bridges.synthesis`):

* each cable, from its deck anchor (x_a, y_p) at deck level to its tower anchor at height z_t
  on the leg of its plane, is an axial spring k = E A / L (Ernst's modulus optionally) on its
  elongation e = n_x u(z_t) + n_z [v(z_t) − w(x_a, y_p)], n the unit chord from the deck
  anchor to the tower anchor (the deck's in-plane motion is not modelled: the plate has no
  membrane DOFs, as in the paper);
* each pier (an intermediate support of the deck, by default every inner span end) holds the
  deck at its bearings (lateral positions ``bearings``) by a vertical spring, ``pier_stiffness``
  or, by default, a stiff spring standing for a rigid bearing (``RIGID_FACTOR`` times the deck's
  mass times the square of the highest deck frequency in the basis).

The coupled modes are reduced to ``modes`` or those up to ``cutoff_frequency``; the bridge is a
:class:`ModalBridge` whose shapes are the deck's (the wheels and rails load only the deck).
Linear about the dead-load state: the cables' pretension and the towers' axial force add no
geometric stiffness, the cables have no mass or modes of their own.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from .._model import Model
from ..errors import FieldProblems, ModelError
from ..units import PLAUSIBLE, quantity
from ._common import CutoffFrequency, Modes, SpanLength, check_truncation, retained_or_refused
from .levy import LevyModes, lowest_levy_modes
from .modal import ModalBridge
from .plate import MAX_PLATE_MODES, PlateDeck, plate_fields
from .stations import bounds_from_lengths
from .synthesis import Springs, coupled_modes
from .towers import (
    bar_frequencies,
    bar_shapes,
    cantilever_frequencies,
    cantilever_shapes,
    cantilever_wave_numbers,
    ernst_modulus,
)

RIGID_FACTOR = 1.0e3
"""A rigid bearing's spring: this factor × deck mass × (highest deck frequency in the basis)²,
so its modal stiffness exceeds every basis mode's by ~4 × 10³."""
STRAND_AREA = 1.5e-4
"""Cross-section of one 0.6-inch seven-wire strand (m², EN 10138-3 Y1860S7 15.7 mm: 150 mm²)."""


class Tower(Model):
    """A tower leg (one per tower and cable plane): a cantilever fixed at its base, bending in
    the plane of its cables (along the bridge), and a bar axially. Heights are from the base."""

    height: quantity("m", gt=0, le=1000, why=PLAUSIBLE) = Field(description="H: base to top")
    deck_level: quantity("m", ge=0) = Field(0.0, description="height of the deck above the base")
    bending_stiffness: quantity("N*m**2", gt=0) = Field(
        description="EI of a leg, bending in the plane of its cables"
    )
    axial_stiffness: quantity("N", gt=0) = Field(description="EA of a leg")
    mass_per_length: quantity("kg/m", gt=0) = Field(description="μ of a leg")
    bending_modes: int = Field(3, ge=1, le=50, description="cantilever modes per leg")
    axial_modes: int = Field(1, ge=1, le=50, description="bar modes per leg")


class Cables(Model):
    """Stay cables: up to ``per_side`` cables on each side of each tower in every cable plane.
    Deck anchors at ``first_anchor``, ``first_anchor + anchor_spacing``, … from the tower, those
    short of the deck's end and of the middle between two towers (so a side span may carry
    fewer cables than the main span); tower
    anchors all at the top (``fan``) or parallel cables (``harp``: anchor height above the deck
    proportional to the deck anchor's distance, the farthest cable at the top)."""

    per_side: int = Field(ge=1, le=200, description="most cables per side of a tower, per plane")
    layout: Literal["fan", "harp"] = Field("fan", description="fan (all at the top) or harp")
    first_anchor: quantity("m", gt=0) = Field(description="deck anchor nearest the tower: distance")
    anchor_spacing: quantity("m", gt=0) = Field(description="distance between deck anchors")
    planes: list[quantity("m")] | None = Field(
        None, description="lateral positions of the cable planes on the deck (deck coordinates, "
        "+left of the centre line); default: both edges",
    )  # fmt: skip
    youngs_modulus: quantity("Pa", gt=0) = Field(195e9, description="E of the cable steel")
    area: quantity("m**2", gt=0) | None = Field(None, description="steel area of one cable")
    strands: int | None = Field(None, ge=1, le=500, description="strands per cable (no area)")
    strand_area: quantity("m**2", gt=0) = Field(STRAND_AREA, description="area of one strand")
    density: quantity("kg/m**3", gt=0) = Field(7850.0, description="for Ernst's modulus")
    stress: quantity("Pa", gt=0) | None = Field(
        None, description="stress under permanent load: applies Ernst's modulus for the sag"
    )

    @model_validator(mode="after")
    def _one_area(self) -> Cables:
        if (self.area is None) == (self.strands is None):
            raise ValueError("give exactly one of area (m²) or strands (count, with strand_area)")
        return self

    @property
    def cable_area(self) -> float:
        return self.area if self.area is not None else self.strands * self.strand_area


@dataclass(frozen=True)
class Cable:
    """One stay: tower index, plane index, deck anchor (x, y), tower anchor height above the
    base, unit chord (n_x, n_z) from deck to tower, length (m) and axial stiffness (N/m)."""

    tower: int
    plane: int
    x: float
    y: float
    height: float
    n_x: float
    n_z: float
    length: float
    stiffness: float


@lru_cache(maxsize=16)
def _coupled_cached(text: str):
    """The coupled modes of the model whose JSON is ``text`` (one solve per distinct model:
    ``modal_basis`` and ``mode_labels`` share it, and so do the speeds of a sweep)."""
    return CableStayedBridge.model_validate_json(text)._coupled()


def _coupled(model: CableStayedBridge):
    """:meth:`CableStayedBridge.coupled`, cached by the model's JSON."""
    return _coupled_cached(model.model_dump_json())


class CableStayedBridge(PlateDeck):
    """Cable-stayed bridge (bridge type ``cable_stayed``): a Kirchhoff plate deck over all
    spans (Levy modes, simply supported at its two ends, free along its edges), tower legs as
    cantilevers and bars, stays as axial springs, coupled by component mode synthesis into one
    modal bridge (docs/theory/bridges.md, "Cable-stayed bridges").

    Deck: the plate fields of :class:`PlateDeck` over ``spans``; towers at ``tower_positions``
    (default: every inner support), piers at ``piers`` (default: every inner support), each
    pier with bearings at the lateral positions ``bearings`` (default: both edges). The track
    axis lies at ``track_offset`` from the deck's centre line. Give ``modes`` or
    ``cutoff_frequency`` for the coupled modes; ``deck_modes`` is the size of the deck basis.
    """

    type: Literal["cable_stayed"] = "cable_stayed"
    spans: list[SpanLength] = Field(min_length=1, max_length=20,
                                    description="span lengths from the entry end")  # fmt: skip
    tower: Tower = Field(description="every tower leg")
    cables: Cables = Field(description="the stays")
    tower_positions: list[quantity("m", gt=0)] | None = Field(
        None, description="x of the towers; default: every inner support"
    )
    piers: list[quantity("m", gt=0)] | None = Field(
        None, description="x of the intermediate supports; default: every inner support"
    )
    bearings: list[quantity("m")] | None = Field(
        None, description="lateral positions of a pier's bearings (deck coordinates); "
        "default: both edges",
    )  # fmt: skip
    pier_stiffness: quantity("N/m", gt=0) | None = Field(
        None, description="vertical stiffness of one bearing; default: rigid"
    )
    track_offset: quantity("m") = Field(
        0.0, description="lateral position of the track axis from the deck centre line (+left)"
    )
    deck_modes: int = Field(60, ge=1, le=MAX_PLATE_MODES,
                            description="Levy modes in the deck basis")  # fmt: skip
    damping_ratio: quantity("", ge=0, le=1) = Field(0.0, description="modal damping ζ, all modes")
    modes: Modes = None
    cutoff_frequency: CutoffFrequency = None

    @model_validator(mode="after")
    def _valid(self) -> CableStayedBridge:
        check_truncation(self.modes, self.cutoff_frequency)
        half, length, problems = self.width / 2, self.span, []
        if abs(self.track_offset) >= half:
            problems.append(("track_offset", f"{self.track_offset:.6g} m is off the deck; it "
                             f"must lie in (-{half:.6g} m, {half:.6g} m)"))  # fmt: skip
        for name in ("tower_positions", "piers"):
            for i, x in enumerate(getattr(self, name) or []):
                if not 0 < x < length:
                    problems.append((f"{name}[{i}]", f"{x:.6g} m must lie inside the deck "
                                     f"(0 m, {length:.6g} m)"))  # fmt: skip
        lateral = [("cables.planes", self.cables.planes), ("bearings", self.bearings)]
        for name, values in lateral:
            for i, y in enumerate(values or []):
                if abs(y) > half:
                    problems.append((f"{name}[{i}]", f"{y:.6g} m is off the deck (|y| <= "
                                     f"{half:.6g} m)"))  # fmt: skip
        if self.tower.deck_level >= self.tower.height:
            problems.append(("tower.deck_level", f"{self.tower.deck_level:.6g} m must be "
                             f"below tower.height = {self.tower.height:.6g} m"))  # fmt: skip
        if not problems:
            for i, x in enumerate(self.tower_x):
                for side, name in ((-1, "entry"), (1, "exit")):
                    if not self._anchor_distances(x, side).size:
                        problems.append(("cables.first_anchor", (
                            f"{self.cables.first_anchor:.6g} m leaves no cable of tower "
                            f"{i + 1} at x = {x:.6g} m on its {name} side: it reaches beyond "
                            "the deck end or the middle between two towers"
                        )))  # fmt: skip
        if problems:
            raise FieldProblems(problems)
        return self

    # -- geometry -------------------------------------------------------------------------
    @property
    def span(self) -> float:
        """Total deck length (m)."""
        return float(sum(self.spans))

    @property
    def span_bounds(self) -> list[tuple[float, float]]:
        return bounds_from_lengths(self.spans)

    @property
    def inner_supports(self) -> list[float]:
        return [b for _, b in self.span_bounds[:-1]]

    @property
    def tower_x(self) -> list[float]:
        return list(self.tower_positions if self.tower_positions is not None
                    else self.inner_supports)  # fmt: skip

    @property
    def plane_y(self) -> list[float]:
        half = self.width / 2
        return list(self.cables.planes if self.cables.planes is not None else [half, -half])

    def _anchor_distances(self, tower: float, side: int) -> np.ndarray:
        """Distances (m) from the tower at x = ``tower`` of its deck anchors on ``side`` (−1:
        towards the entry, +1: the exit): first_anchor + i anchor_spacing, i < per_side, short
        of the deck end and of the middle between this tower and the next on that side."""
        c = self.cables
        distances = c.first_anchor + c.anchor_spacing * np.arange(c.per_side)
        limit = tower if side < 0 else self.span - tower
        others = [abs(x - tower) / 2 for x in self.tower_x if (x - tower) * side > 0]
        limit = min([limit, *others])
        return distances[distances < limit]

    def stay_cables(self) -> list[Cable]:
        """Every cable (module docstring), tower by tower, plane by plane, entry side first."""
        c, t = self.cables, self.tower
        rise_top = t.height - t.deck_level
        out = []
        for i, xt in enumerate(self.tower_x):
            for p, y in enumerate(self.plane_y):
                for side in (-1.0, 1.0):
                    distances = self._anchor_distances(xt, side)
                    for d in distances:
                        rise = rise_top if c.layout == "fan" else rise_top * d / distances[-1]
                        chord = float(np.hypot(d, rise))
                        modulus = c.youngs_modulus if c.stress is None else ernst_modulus(
                            c.youngs_modulus, c.density, c.stress, float(d))  # fmt: skip
                        out.append(Cable(i, p, float(xt + side * d), float(y),
                                         float(t.deck_level + rise), float(-side * d / chord),
                                         float(rise / chord), chord,
                                         modulus * c.cable_area / chord))  # fmt: skip
        return out

    # -- component mode synthesis -------------------------------------------------------
    def deck_basis(self) -> LevyModes:
        """The deck's ``deck_modes`` lowest Levy modes over the whole length."""
        return lowest_levy_modes(self.rigidities(), self.span, self.width, self.deck_modes)

    def _components(self):
        """(deck basis, component frequencies, springs, group of each DOF)."""
        deck = self.deck_basis()
        t = self.tower
        beta = cantilever_wave_numbers(t.bending_modes)
        legs = len(self.tower_x) * len(self.plane_y)
        per_leg = t.bending_modes + t.axial_modes
        omega = np.concatenate([
            deck.circular_frequencies,
            np.tile(np.concatenate([
                cantilever_frequencies(beta, t.height, t.bending_stiffness, t.mass_per_length),
                bar_frequencies(t.axial_modes, t.height, t.axial_stiffness, t.mass_per_length),
            ]), legs),
        ])  # fmt: skip
        n_deck = deck.m.size
        groups = np.array(["torsional" if odd else "vertical" for odd in deck.odd]
                          + ["tower"] * (legs * per_leg))  # fmt: skip
        rows, stiffness = [], []
        cables = self.stay_cables()
        at_anchors = deck.fields(np.array([c.x for c in cables]), np.array([c.y for c in cables]))
        for cable, deck_row in zip(cables, at_anchors["w"], strict=True):
            row = np.zeros(omega.size)
            row[:n_deck] = -cable.n_z * deck_row
            start = n_deck + (cable.tower * len(self.plane_y) + cable.plane) * per_leg
            z = np.array([cable.height])
            row[start:start + t.bending_modes] = cable.n_x * cantilever_shapes(
                beta, t.height, t.mass_per_length, z)[0]  # fmt: skip
            row[start + t.bending_modes:start + per_leg] = cable.n_z * bar_shapes(
                t.axial_modes, t.height, t.mass_per_length, z)[0]  # fmt: skip
            rows.append(row)
            stiffness.append(cable.stiffness)
        bearing = self.pier_stiffness
        if bearing is None:
            deck_mass = self.rigidities().mass_per_area * self.span * self.width
            bearing = RIGID_FACTOR * deck_mass * deck.circular_frequencies.max() ** 2
        half = self.width / 2
        piers = self.piers if self.piers is not None else self.inner_supports
        for x in piers:
            for y in self.bearings if self.bearings is not None else [half, -half]:
                row = np.zeros(omega.size)
                row[:n_deck] = deck.fields(np.array([x]), y)["w"][0]
                rows.append(row)
                stiffness.append(bearing)
        springs = Springs(np.array(rows).reshape(-1, omega.size), np.array(stiffness, float))
        return deck, omega, springs, groups

    def coupled(self) -> tuple[LevyModes, np.ndarray, np.ndarray, np.ndarray]:
        """(deck basis, ω, Ψ, DOF groups) of the retained coupled modes, ascending (Ψ's columns
        over the component DOFs: deck modes first, then each leg's bending and axial modes);
        computed once per distinct model."""
        return _coupled(self)

    def _coupled(self):
        deck, omega, springs, groups = self._components()
        frequencies, vectors = coupled_modes(omega, springs)
        keep = retained_or_refused(frequencies / (2 * np.pi), self.modes, self.cutoff_frequency,
                                   self.type)  # fmt: skip
        highest = deck.circular_frequencies.max()
        if frequencies[keep].max() > highest:
            raise ModelError(
                f"the retained modes reach {frequencies[keep].max() / (2 * np.pi):.6g} Hz, above "
                f"the deck basis ({highest / (2 * np.pi):.6g} Hz, deck_modes = {self.deck_modes})"
                "; raise deck_modes or lower modes / cutoff_frequency",
                title="cable_stayed")  # fmt: skip
        return deck, frequencies[keep], vectors[:, keep], groups

    def mode_labels(self) -> list[str]:
        """``vertical``, ``torsional`` (deck, symmetric or antisymmetric across it) or
        ``tower``, by the largest share of the modal kinetic energy (Σ ψ² over each group)."""
        _, _, vectors, groups = self.coupled()
        names = ["vertical", "torsional", "tower"]
        share = np.array([(vectors[groups == g] ** 2).sum(axis=0) for g in names])
        return [names[i] for i in np.argmax(share, axis=0)]

    def modal_basis(self) -> ModalBridge:
        deck, omega, vectors, _ = self.coupled()
        shapes, values, twist = plate_fields(deck, vectors[: deck.m.size], self.track_offset)
        return ModalBridge(
            length=self.span,
            circular_frequencies=omega,
            damping_ratios=np.full(omega.size, self.damping_ratio),
            shapes=shapes,
            twist_shapes=twist,
            values=values,
        )
