"""Track components: rail, rail pads, sleeper/ballast layers, Winkler foundation.

All discrete values are **per rail seat** (one rail on one sleeper): pad stiffness, the share of
a sleeper's mass under one rail (half a monoblock sleeper), the ballast (and subgrade) under that
rail seat. This is the 2-DOF rail–sleeper model of seed 002 (Table 1: m2 = 90.84 kg,
k1 = 90 MN/m, k2 = 25.5 MN/m) and its three-layer extension (rail–sleeper–ballast–subgrade,
Zhai, Wang & Lin 2004, *Vehicle System Dynamics* 41:1). Treating the two halves of a sleeper as
independent masses is exact for a rigid sleeper of length l = √3 g (g: distance between the rails),
whose roll inertia m l²/12 then equals m g²/4, the roll inertia of two point masses m/2 at ±g/2;
for l = 2.6 m, g = 1.5 m the difference is < 0.2 %.
"""

from __future__ import annotations

from pydantic import Field, model_validator

from .._model import Model
from ..units import quantity


class Rail(Model):
    """One rail as an Euler–Bernoulli beam. Defaults: 60E1 (EN 13674-1: I = 3038.3 cm⁴,
    60.21 kg/m) with E = 210 GPa."""

    bending_stiffness: quantity("N*m**2", gt=0) = Field(6.380e6, description="EI of one rail")
    mass_per_length: quantity("kg/m", gt=0) = Field(60.21, description="μ of one rail")


class RailPads(Model):
    """Rail pad (fastening) of one rail seat: a spring–dashpot between rail and sleeper (or the
    foundation where there are no sleepers)."""

    stiffness: quantity("N/m", gt=0) = Field(description="pad stiffness per rail seat")
    damping: quantity("N*s/m", ge=0) = Field(0.0, description="pad dashpot per rail seat")


class Sleepers(Model):
    """Sleeper share under one rail on ballast (two layers), optionally with a ballast mass on
    a subgrade spring (three layers): rail –pad– sleeper –ballast– [ballast mass –subgrade–]
    foundation."""

    mass: quantity("kg", gt=0) = Field(description="sleeper mass per rail seat (half a sleeper)")
    ballast_stiffness: quantity("N/m", gt=0) = Field(description="ballast spring per rail seat")
    ballast_damping: quantity("N*s/m", ge=0) = Field(
        0.0, description="ballast dashpot per rail seat"
    )
    ballast_mass: quantity("kg", gt=0) | None = Field(
        None, description="vibrating ballast mass per rail seat (three-layer model)"
    )
    subgrade_stiffness: quantity("N/m", gt=0) | None = Field(
        None, description="subgrade spring under the ballast mass (three-layer model)"
    )
    subgrade_damping: quantity("N*s/m", ge=0) = Field(
        0.0, description="subgrade dashpot under the ballast mass (three-layer model)"
    )

    @model_validator(mode="after")
    def _three_layers_complete(self) -> Sleepers:
        if (self.ballast_mass is None) != (self.subgrade_stiffness is None):
            raise ValueError(
                "a three-layer track needs both 'ballast_mass' and 'subgrade_stiffness' "
                f"(got ballast_mass={self.ballast_mass}, "
                f"subgrade_stiffness={self.subgrade_stiffness}); give both or neither"
            )
        return self

    @property
    def layers(self) -> int:
        """2: sleeper on ballast; 3: sleeper on ballast mass on subgrade."""
        return 2 if self.ballast_mass is None else 3


class Support(Model):
    """What holds the rail at each sleeper position: pads, and below them sleepers on ballast or
    (``sleepers: null``) the foundation itself (ground, or the deck: direct fastening)."""

    pads: RailPads = Field(description="rail pad of one rail seat")
    sleepers: Sleepers | None = Field(
        None, description="sleeper share on ballast; none: pads on the foundation (direct fixing)"
    )

    def stiffened(self, factor: float) -> Support:
        """This support with every spring and dashpot multiplied by ``factor`` (the masses
        kept): a window's ramp (:meth:`railvib.track.structure.TrackLayout.support_factor`)."""
        if factor == 1.0:
            return self

        def scaled(model: Model, *names: str) -> Model:
            return model.model_copy(update={n: factor * getattr(model, n) for n in names
                                            if getattr(model, n) is not None})  # fmt: skip

        sleepers = self.sleepers
        if sleepers is not None:
            sleepers = scaled(sleepers, "ballast_stiffness", "ballast_damping",
                              "subgrade_stiffness", "subgrade_damping")  # fmt: skip
        return self.model_copy(update={"pads": scaled(self.pads, "stiffness", "damping"),
                                       "sleepers": sleepers})


class WinklerFoundation(Model):
    """Continuous elastic foundation under one rail (Winkler): a distributed spring–dashpot
    per unit length between the rail and the ground (or the deck)."""

    stiffness: quantity("N/m**2", gt=0) = Field(description="foundation modulus k per rail")
    damping: quantity("N*s/m**2", ge=0) = Field(0.0, description="dashpot per unit length")
