"""Plate deck: a Kirchhoff plate simply supported at its ends x = 0, a and free along its long
edges, modes by the Levy method (:mod:`railvib.bridges.levy`; docs/theory/bridges.md, "Plate
deck"), after the deck of the seed paper ``000_2c240da8608ccf4d`` (§3.1).

:class:`PlateDeck` holds the plate's section and material (isotropic: thickness and Young's
modulus, or the flexural rigidity D = E h³/(12(1 − ν²)); or orthotropic rigidities D_x, D_y,
D_1, D_xy for a stiffened deck) and its mass per area; :class:`LevyPlate` is the bridge type
``levy_plate``: one such plate as a single-span deck, the track axis at ``track_offset`` from
the deck's centre line (positive left), so a wheel or rail at y (m, left of the track axis) loads
the deck at deck coordinate ``track_offset + y``. The deck's rotation about x at the track axis,
∂w/∂y, is its twist (``bridge_twist``).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from .._model import Model
from ..errors import FieldProblems
from ..units import PLAUSIBLE, quantity
from ._common import CutoffFrequency, Modes, SpanLength, check_truncation, retained_or_refused
from .levy import LevyModes, PlateRigidities, levy_modes, lowest_levy_modes, select
from .modal import ModalBridge

MAX_WIDTH = 100.0
"""Widest deck accepted (m): the widest bridge decks are ~60 m."""
MAX_PLATE_MODES = 500
"""Most Levy modes a plate deck may ask for: the root search for 480 modes of a 90 m × 8 m deck
takes about two minutes (benchmarks/bench_plate_deck.py measures the usual sizes)."""
MAX_THICKNESS = 10.0
"""Thickest plate accepted (m): a solid slab deck is below 2 m; an equivalent plate of a box
girder (same D and ρh) can be a few metres."""


class OrthotropicRigidities(Model):
    """Flexural rigidities of an orthotropic plate with principal axes along and across the deck
    (N m): D_x along, D_y across, D_1 = ν_y D_x the Poisson coupling, D_xy = G h³/12 the
    twisting rigidity (Huber; Timoshenko & Woinowsky-Krieger 1959, §86). H = D_1 + 2 D_xy."""

    d_x: quantity("N*m", gt=0) = Field(description="D_x, bending along the deck")
    d_y: quantity("N*m", gt=0) = Field(description="D_y, bending across the deck")
    d_1: quantity("N*m", ge=0) = Field(description="D_1 = ν_y D_x (Poisson coupling)")
    d_xy: quantity("N*m", gt=0) = Field(description="D_xy = G h³/12 (twisting)")

    @model_validator(mode="after")
    def _positive_definite(self) -> OrthotropicRigidities:
        if self.d_1**2 >= self.d_x * self.d_y:
            raise FieldProblems([("d_1", f"{self.d_1:.6g} N*m must satisfy d_1² < d_x d_y "
                                  f"= {self.d_x * self.d_y:.6g} (N m)² for a stable "
                                  "plate")])  # fmt: skip
        return self


class PlateDeck(Model):
    """Section and material of a plate deck of constant thickness and mass.

    Stiffness: ``thickness`` with ``youngs_modulus`` (D = E h³ / (12 (1 − ν²))), or
    ``flexural_rigidity`` D, or ``orthotropic`` rigidities (then ``poissons_ratio`` is unused).
    Mass: ``density`` with ``thickness`` (ρh), or ``mass_per_area`` (including the track and
    surfacing, which carry no stiffness).
    """

    width: quantity("m", gt=0, le=MAX_WIDTH, why=PLAUSIBLE) = Field(
        description="b: deck width between the free edges"
    )
    thickness: quantity("m", gt=0, le=MAX_THICKNESS, why=PLAUSIBLE) | None = Field(
        None, description="h: plate thickness"
    )
    youngs_modulus: quantity("Pa", gt=0) | None = Field(None, description="E (with thickness)")
    flexural_rigidity: quantity("N*m", gt=0) | None = Field(None, description="D (isotropic)")
    orthotropic: OrthotropicRigidities | None = Field(
        None, description="D_x, D_y, D_1, D_xy instead of an isotropic plate"
    )
    poissons_ratio: quantity("", ge=0, le=0.49) = Field(0.2, description="ν (concrete ≈ 0.2)")
    density: quantity("kg/m**3", gt=0) | None = Field(None, description="ρ (with thickness)")
    mass_per_area: quantity("kg/m**2", gt=0) | None = Field(
        None, description="ρh including non-structural mass (instead of density)"
    )

    @model_validator(mode="after")
    def _one_stiffness_one_mass(self) -> PlateDeck:
        problems = []
        stiffness = [self.youngs_modulus is not None, self.flexural_rigidity is not None,
                     self.orthotropic is not None]  # fmt: skip
        if sum(stiffness) != 1:
            problems.append(("", "give exactly one of youngs_modulus (with thickness), "
                             "flexural_rigidity or orthotropic"))  # fmt: skip
        if self.youngs_modulus is not None and self.thickness is None:
            problems.append(("youngs_modulus", "needs thickness (m)"))
        if (self.density is None) == (self.mass_per_area is None):
            problems.append(("", "give exactly one of density (with thickness) or "
                             "mass_per_area"))  # fmt: skip
        if self.density is not None and self.thickness is None:
            problems.append(("density", "needs thickness (m)"))
        if problems:
            raise FieldProblems(problems)
        return self

    def rigidities(self) -> PlateRigidities:
        """D_x, D_y, D_1, D_xy (N m) and ρh (kg/m²)."""
        mass = self.mass_per_area if self.mass_per_area is not None else (
            self.density * self.thickness)  # fmt: skip
        if self.orthotropic is not None:
            o = self.orthotropic
            return PlateRigidities(o.d_x, o.d_y, o.d_1, o.d_xy, mass)
        rigidity = self.flexural_rigidity
        if rigidity is None:
            rigidity = self.youngs_modulus * self.thickness**3 / (12 * (1 - self.poissons_ratio**2))
        return PlateRigidities.isotropic(rigidity, self.poissons_ratio, mass)


def plate_fields(levy: LevyModes, weights: np.ndarray | None, track_offset: float):
    """``shapes``, ``values`` and ``twist_shapes`` of a :class:`ModalBridge` whose modes are
    combinations ``levy modes @ weights`` (None: the Levy modes themselves), read at deck
    coordinate ``track_offset + y`` (y left of the track axis)."""

    def combine(field: np.ndarray) -> np.ndarray:
        return field if weights is None else field @ weights

    def lateral(x, y):
        return np.broadcast_to(track_offset + (0.0 if y is None else np.asarray(y, float)),
                               x.shape)  # fmt: skip

    def along(x):
        """sin kx, k cos kx on the deck, zero off it: (len(x), J)."""
        k = levy.wave_numbers
        on = (x[:, None] >= 0.0) & (x[:, None] <= levy.length)
        return np.where(on, np.sin(k * x[:, None]), 0.0), np.where(on, k * np.cos(k * x[:, None]),
                                                                     0.0)  # fmt: skip

    def shapes(x, y=None):
        x = np.asarray(x, dtype=float)
        sine, cosine = along(x)
        across = levy.lateral(lateral(x, y), 0)
        w = sine * across
        return combine(w), combine(cosine * across), combine(-(levy.wave_numbers**2) * w)

    def values(x, y=None):
        x = np.asarray(x, dtype=float)
        return combine(along(x)[0] * levy.lateral(lateral(x, y), 0))

    def twist(x):
        x = np.asarray(x, dtype=float)
        return combine(along(x)[0] * levy.lateral(lateral(x, None), 1))

    return shapes, values, twist


class LevyPlate(PlateDeck):
    """Single-span plate deck (bridge type ``levy_plate``): a Kirchhoff plate simply supported
    at x = 0 and x = ``span``, free along the edges y = ±``width``/2, by its Levy modes
    (docs/theory/bridges.md, "Plate deck"). The track axis lies ``track_offset`` left of the
    deck's centre line; wheels and rails load the deck where they are. Give ``modes`` or
    ``cutoff_frequency``."""

    type: Literal["levy_plate"] = "levy_plate"
    span: SpanLength = Field(description="a: length between the supported ends")
    track_offset: quantity("m") = Field(
        0.0, description="lateral position of the track axis from the deck centre line (+left)"
    )
    damping_ratio: quantity("", ge=0, le=1) = Field(0.0, description="modal damping ζ, all modes")
    modes: Modes = None
    cutoff_frequency: CutoffFrequency = None

    @model_validator(mode="after")
    def _valid(self) -> LevyPlate:
        check_truncation(self.modes, self.cutoff_frequency)
        if self.modes is not None and self.modes > MAX_PLATE_MODES:
            raise FieldProblems([("modes", f"{self.modes} is more than a plate deck solves "
                                  f"in reasonable time; give at most "
                                  f"{MAX_PLATE_MODES}")])  # fmt: skip
        if abs(self.track_offset) >= self.width / 2:
            half = self.width / 2
            raise FieldProblems([("track_offset", f"{self.track_offset:.6g} m puts the track "
                                  f"axis off the deck; it must lie in (-{half:.6g} m, "
                                  f"{half:.6g} m)")])  # fmt: skip
        if self.cutoff_frequency is not None:
            first = float(self.rigidities().lower_bound(np.pi / self.span)) / (2 * np.pi)
            if self.cutoff_frequency < first:
                raise FieldProblems([("cutoff_frequency", f"{self.cutoff_frequency:.6g} Hz is "
                                      f"below the first natural frequency (>= {first:.6g} "
                                      "Hz)")])  # fmt: skip
        return self

    @property
    def span_bounds(self) -> list[tuple[float, float]]:
        """One span, (0, span) in m."""
        return [(0.0, float(self.span))]

    def levy_modes(self) -> LevyModes:
        """The retained Levy modes, ascending frequency."""
        p = self.rigidities()
        if self.modes is not None:
            return lowest_levy_modes(p, self.span, self.width, self.modes)
        modes = levy_modes(p, self.span, self.width, 2 * np.pi * self.cutoff_frequency)
        return select(modes, retained_or_refused(modes.circular_frequencies / (2 * np.pi), None,
                                                 self.cutoff_frequency, self.type))  # fmt: skip

    def mode_labels(self) -> list[str]:
        """``vertical`` (symmetric across the deck) or ``torsional`` (antisymmetric)."""
        return ["torsional" if odd else "vertical" for odd in self.levy_modes().odd]

    def modal_basis(self) -> ModalBridge:
        levy = self.levy_modes()
        shapes, values, twist = plate_fields(levy, None, self.track_offset)
        return ModalBridge(
            length=float(self.span),
            circular_frequencies=levy.circular_frequencies,
            damping_ratios=np.full(levy.m.size, self.damping_ratio),
            shapes=shapes,
            twist_shapes=twist,
            values=values,
        )
