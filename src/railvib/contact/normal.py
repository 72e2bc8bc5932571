"""Wheel–rail normal contact laws (vertical).

* rigid: the wheel follows the rail, ``z_w = z_rail(x_w) + r(x_w)`` -- a constraint; the contact
  force is whatever the wheel's equation of motion needs (a negative value means the wheel would
  have to be pulled down: it is reported, not clipped).
* linear: a spring–dashpot, ``N = −k δ − c δ̇`` with ``δ = z_w − z_rail(x_w) − r(x_w)``.
* hertz: ``N = C_H (−δ)^{3/2} − c δ̇`` while the wheel presses on the rail (−δ > 0, N > 0),
  ``N = 0`` once it has left it (loss of contact, recorded in ``contact_loss``). C_H given, or
  from Hertz's theory for the wheel's rolling radius and the rail head's transverse radius
  (Johnson 1985, :mod:`railvib.contact.hertz`), or from the empirical wheel–rail formula
  G = 4.57e-8 R^{-0.149} m/N^{2/3}, C_H = G^{-3/2} (conical wheel of radius R on a rail; Zhai,
  *Vehicle–Track Coupled Dynamics*, 2020, §2.4) when only the wheel radius is given.

``r(x)`` is the rail-level profile (irregularity), z up. Linear and Hertz contacts are force
laws (:mod:`railvib.laws.linear`, :mod:`railvib.laws.hertz`); rigid contact is a constraint.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from .._model import Model
from ..errors import FieldProblems, ModelError
from ..laws import LawInstance, law
from ..units import PLAUSIBLE, format_value, quantity
from .hertz import hertz_coefficient

HERTZ_COEFFICIENT_RANGE = (1e8, 1e14)
"""Accepted C_H (N/m^1.5): a 100 kN wheel load compresses the contact by 10 mm to 1 µm
(steel wheel on steel rail: ~1e11, about 0.1 mm)."""
WHEEL_RADIUS_RANGE = (0.1, 1.5)
"""Accepted rolling radius (m): from small freight/Talgo wheels to the largest drive wheels."""
RAIL_PROFILE_RADIUS_RANGE = (0.005, 100.0)
"""Accepted transverse rail-head radius (m): a gauge corner (13 mm) to a nearly flat head."""


_HERTZ_WHY = (
    "the static compression (N/C_H)^(2/3) under a 100 kN wheel must lie between 1 µm and "
    f"10 mm; {PLAUSIBLE}"
)


class RigidContact(Model):
    type: Literal["rigid"] = "rigid"


class LinearContact(Model):
    type: Literal["linear"] = "linear"
    stiffness: quantity("N/m", gt=0) = Field(description="contact spring k (e.g. linearised Hertz)")
    damping: quantity("N*s/m", ge=0) = Field(0.0, description="contact dashpot c")

    def law(self) -> LawInstance:
        return law("linear", stiffness=self.stiffness, damping=self.damping)


class HertzContact(Model):
    type: Literal["hertz"] = "hertz"
    coefficient: quantity("N/m**1.5", ge=HERTZ_COEFFICIENT_RANGE[0],
                          le=HERTZ_COEFFICIENT_RANGE[1], why=_HERTZ_WHY) | None = Field(
        None, description="C_H in N = C_H δ^1.5; or give wheel_radius"
    )
    wheel_radius: quantity("m", ge=WHEEL_RADIUS_RANGE[0], le=WHEEL_RADIUS_RANGE[1],
                           why=PLAUSIBLE) | None = Field(
        None,
        description="rolling radius R: with rail_profile_radius, C_H from Hertz's theory "
        "(Johnson); alone, C_H = (4.57e-8 R^-0.149)^-1.5 (Zhai's empirical formula)",
    )
    rail_profile_radius: quantity("m", ge=RAIL_PROFILE_RADIUS_RANGE[0],
                                  le=RAIL_PROFILE_RADIUS_RANGE[1], why=PLAUSIBLE) | None = Field(
        None, description="transverse radius of the rail head (e.g. 0.3 m for 60E1)"
    )
    wheel_profile_radius: quantity("m") | None = Field(
        None,
        description="transverse radius of the wheel tread (default: a conical tread, "
        "infinite; negative for a concave, worn tread)",
    )
    damping: quantity("N*s/m", ge=0) = Field(0.0, description="contact dashpot c (in contact)")

    @model_validator(mode="after")
    def _one_source(self) -> HertzContact:
        problems = []
        if (self.coefficient is None) == (self.wheel_radius is None):
            problems.append(("", "give exactly one of 'coefficient' (N/m^1.5, e.g. 9e10) or "
                             "'wheel_radius' (e.g. '0.43 m')"))  # fmt: skip
        if self.rail_profile_radius is not None and self.wheel_radius is None:
            problems.append(("rail_profile_radius", "needs wheel_radius (Hertz's theory uses "
                             "both)"))  # fmt: skip
        if self.wheel_profile_radius is not None and self.rail_profile_radius is None:
            problems.append(("wheel_profile_radius", "needs rail_profile_radius"))
        if not problems and self.rail_profile_radius is not None:
            try:
                self.hertz_coefficient  # noqa: B018 (checks the geometry)
            except ModelError as error:
                problems += [("", problem) for problem in error.problems]
        if not problems and self.coefficient is None:
            low, high = HERTZ_COEFFICIENT_RANGE
            value = self.hertz_coefficient
            if not low <= value <= high:
                problems.append(("", (
                    f"the Hertz coefficient {format_value(value, 'N/m^1.5')} from the wheel and "
                    f"rail radii is outside [{low:.0e}, {high:.0e}] N/m^1.5 ({PLAUSIBLE}); "
                    "check wheel_profile_radius and rail_profile_radius"
                )))  # fmt: skip
        if problems:
            raise FieldProblems(problems)
        return self

    @property
    def hertz_coefficient(self) -> float:
        """C_H (N/m^1.5)."""
        if self.coefficient is not None:
            return self.coefficient
        if self.rail_profile_radius is not None:
            wheel_profile = self.wheel_profile_radius
            return hertz_coefficient(
                wheel_radius=self.wheel_radius, rail_profile_radius=self.rail_profile_radius,
                wheel_profile_radius=float("inf") if wheel_profile is None else wheel_profile,
            )  # fmt: skip
        return (4.57e-8 * self.wheel_radius**-0.149) ** -1.5

    def law(self) -> LawInstance:
        return law("hertz", coefficient=self.hertz_coefficient, damping=self.damping)



Contact = Annotated[RigidContact | LinearContact | HertzContact, Field(discriminator="type")]
