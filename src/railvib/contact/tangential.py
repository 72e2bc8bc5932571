"""Scenario field ``creep``: the tangential wheel–rail contact of wheelsets that steer.

Examples (scenario YAML)::

    creep: {type: kalker_linear, f11: 2.563e6 N, f22: 2.212e6 N, f23: 3120 N*m, f33: 16 N*m^2}
    creep: {type: saturated_kalker, rail_profile_radius: 0.3 m, friction_coefficient: 0.3}
    creep: {type: fastsim, rail_profile_radius: 0.3 m, friction_coefficient: 0.3, cells: 20}
    creep: {type: polach, rail_profile_radius: 0.3 m, friction_coefficient: 0.3}

The coefficients f11 (longitudinal), f22 (lateral), f23 (lateral/spin), f33 (spin) are Kalker's
(F = −f ξ, :mod:`railvib.contact.creep`) at the static wheel load N0 of each wheel; they are
given, or computed from the Hertz ellipse of the wheel (its rolling radius, from the vehicle;
a conical tread unless ``wheel_profile_radius``) on a rail head of ``rail_profile_radius`` at
N0 and Kalker's C11…C33 at that a/b (Kalker 1990, Table E.3). In a run they scale with the
instantaneous normal load (paper 001, Appendix; :mod:`railvib.laws.tangential`). Paper 001's
Table (Section 9) names them after Garg & Dukkipati: its "lateral" f11 = 2.212e6 N is Kalker's
f22, its "longitudinal" f33 = 2.563e6 N is f11, its f12 = 3120 is f23 (N m) and its f22 = 16 is
f33 (N m²).
"""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from pydantic import Field, model_validator

from .._model import Model
from ..errors import FieldProblems, ModelError
from ..laws import LawInstance, law
from ..units import quantity
from .creep import creep_coefficients, kalker_coefficients
from .fastsim import flexibilities
from .hertz import STEEL_POISSON_RATIO, STEEL_YOUNGS_MODULUS, hertz_patch
from .normal import RAIL_PROFILE_RADIUS_RANGE

COEFFICIENTS = ("f11", "f22", "f23", "f33")


class _Creep(Model):
    f11: quantity("N", gt=0) | None = Field(None, description="longitudinal creep coefficient")
    f22: quantity("N", gt=0) | None = Field(None, description="lateral creep coefficient")
    f23: quantity("N*m", ge=0) | None = Field(None, description="lateral/spin creep coefficient")
    f33: quantity("N*m**2", ge=0) | None = Field(None, description="spin creep coefficient")
    rail_profile_radius: quantity(
        "m", ge=RAIL_PROFILE_RADIUS_RANGE[0], le=RAIL_PROFILE_RADIUS_RANGE[1]
    ) | None = Field(None, description="transverse radius of the rail head (for the ellipse)")
    wheel_profile_radius: quantity("m") | None = Field(
        None, description="transverse radius of the tread (default: conical, infinite)"
    )
    youngs_modulus: quantity("Pa", gt=0) = Field(STEEL_YOUNGS_MODULUS, description="E of steel")
    poisson_ratio: float = Field(STEEL_POISSON_RATIO, ge=0.0, le=0.5, description="ν of steel")

    _needs_ellipse = False

    @model_validator(mode="after")
    def _coefficients_or_geometry(self):
        given = [getattr(self, f) is not None for f in COEFFICIENTS]
        problems = []
        if any(given) and not all(given):
            missing = [f for f, g in zip(COEFFICIENTS, given, strict=True) if not g]
            problems.append(("", f"give all of f11, f22, f23, f33 or none; missing {missing}"))
        if self.rail_profile_radius is None and (not all(given) or self._needs_ellipse):
            why = ("the contact ellipse" if self._needs_ellipse
                   else "the coefficients from the Hertz ellipse")  # fmt: skip
            problems.append(("rail_profile_radius", f"required (m) for {why}; e.g. 0.3 m "
                             "for 60E1/UIC60"))  # fmt: skip
        if problems:
            raise FieldProblems(problems)
        return self

    @property
    def shear_modulus(self) -> float:
        return self.youngs_modulus / (2.0 * (1.0 + self.poisson_ratio))

    def ellipse(self, rolling_radius: float, load: float) -> tuple[float, float]:
        """Hertz semi-axes (a along x, b along y) of the wheel on the rail at ``load`` (N)."""
        wheel = np.inf if self.wheel_profile_radius is None else self.wheel_profile_radius
        patch = hertz_patch(load, wheel_radius=rolling_radius,
                            rail_profile_radius=self.rail_profile_radius,
                            wheel_profile_radius=wheel, youngs_modulus=self.youngs_modulus,
                            poisson_ratio=self.poisson_ratio)  # fmt: skip
        return patch.semi_axis_x, patch.semi_axis_y

    def coefficients(self, rolling_radius: float, load: float) -> tuple[float, ...]:
        """(f11, f22, f23, f33) at the static wheel load ``load`` (N)."""
        if self.f11 is not None:
            return self.f11, self.f22, self.f23, self.f33
        a, b = self.ellipse(rolling_radius, load)
        return creep_coefficients(a, b, self.shear_modulus, self.poisson_ratio)

    def _common(self, rolling_radius: float, load: float) -> dict[str, float]:
        if not load > 0:
            raise ModelError(f"creep: the static wheel load {load:.6g} N must be > 0 for the "
                             "creep coefficients (a wheel carrying no load)")  # fmt: skip
        f11, f22, f23, f33 = self.coefficients(rolling_radius, load)
        return dict(f11=f11, f22=f22, f23=f23, f33=f33, reference_load=load)


def _friction():
    return Field(gt=0, le=1.0, description="friction coefficient μ (0 < μ <= 1)")


class KalkerLinear(_Creep):
    """Kalker's linear theory, scaled with the normal load (no saturation)."""

    type: Literal["kalker_linear"] = "kalker_linear"

    def law(self, rolling_radius: float, load: float) -> LawInstance:
        return law("kalker_linear", **self._common(rolling_radius, load))


class SaturatedKalker(_Creep):
    """Kalker's linear theory saturated at μN (Shen, Hedrick & Elkins 1983)."""

    type: Literal["saturated_kalker"] = "saturated_kalker"
    friction_coefficient: float = _friction()

    def law(self, rolling_radius: float, load: float) -> LawInstance:
        return law("saturated_kalker", **self._common(rolling_radius, load),
                   friction_coefficient=self.friction_coefficient)  # fmt: skip


class Fastsim(_Creep):
    """Kalker's FASTSIM on the Hertz ellipse (flexibilities from the linear theory)."""

    type: Literal["fastsim"] = "fastsim"
    friction_coefficient: float = _friction()
    cells: int = Field(20, ge=2, le=200, description="cells along each axis of the ellipse")
    _needs_ellipse = True

    def law(self, rolling_radius: float, load: float) -> LawInstance:
        a, b = self.ellipse(rolling_radius, load)
        l1, l2, l3 = flexibilities(a, b, self.shear_modulus, self.poisson_ratio)
        return law("fastsim", **self._common(rolling_radius, load),
                   friction_coefficient=self.friction_coefficient, semi_axis_x=a,
                   semi_axis_y=b, l1=l1, l2=l2, l3=l3, cells=self.cells)  # fmt: skip


class Polach(_Creep):
    """Polach's saturating formula (2000; reduction factors of 2005)."""

    type: Literal["polach"] = "polach"
    friction_coefficient: float = _friction()
    adhesion_reduction: float = Field(1.0, gt=0, le=1, description="k_A (1: Polach 2000)")
    slip_reduction: float = Field(1.0, gt=0, le=1, description="k_S <= k_A (1: Polach 2000)")
    _needs_ellipse = True

    def law(self, rolling_radius: float, load: float) -> LawInstance:
        a, b = self.ellipse(rolling_radius, load)
        c11, c22, c23, _ = kalker_coefficients(a / b, self.poisson_ratio)
        return law("polach", **self._common(rolling_radius, load),
                   friction_coefficient=self.friction_coefficient, semi_axis_x=a,
                   semi_axis_y=b, shear_modulus=self.shear_modulus, c11=c11, c22=c22, c23=c23,
                   adhesion_reduction=self.adhesion_reduction,
                   slip_reduction=self.slip_reduction)  # fmt: skip


Creep = Annotated[KalkerLinear | SaturatedKalker | Fastsim | Polach, Field(discriminator="type")]
