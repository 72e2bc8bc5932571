"""Cars with bogies, built by the multibody builder (``railvib.vehicles.multibody``).

Vehicle frame: origin at the car body's geometric centre, x forward, y to the left, z up.
Bogie 0 leads (its centre at x = +s/2 for bogie spacing s), bogie 1 trails; wheelset
``2i + k`` is axle k (0: leading) of bogie i, at ±w/2 (wheelbase w) from the bogie centre.
``position`` is the distance of the leading axle behind the head of the train; a wheel's offset
is its distance behind the leading axle; cars of a train are ``length`` apart (:func:`train`).

Models (DOFs on rigid track in brackets; ``docs/theory/vehicles.md`` derives each one):

* ``car_bogie_wheel``: the 3-DOF wagon–bogie–wheel of seed 002 (Eq. 19) for one axle
  (body, bogie and wheelset bounce; [2]).
* ``pitch_plane_car``: body bounce/pitch, two bogies bounce/pitch, four wheelsets (10 [6]).
* ``coach_3d``: body and bogies bounce/roll/pitch, wheelsets bounce/roll expressed by their
  left and right wheel displacements (17 [9]).
* ``freight_wagon_9dof``: the 9-DOF wagon of seed 004 — as ``coach_3d`` with massless wheelsets
  (kinematic inputs), an eccentric centre of mass (e_x, e_y), a product of inertia D_xy and,
  optionally, every spring and dashpot at its own coordinates.

Every field left out is taken from ``parameter_set`` (``railvib.vehicles.parameters``);
stiffness and damping are per spring: primary per axle box, secondary per bogie side (the
pitch-plane model puts both sides in its plane).
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field, field_validator, model_validator

from .._model import Model
from ..errors import FieldProblems
from ..units import format_value, quantity
from .coupling import with_coupling_ends
from .multibody import (
    Attachment,
    BumpStop,
    LawElement,
    MultibodyModel,
    RigidBody,
    SpringDamper,
    WheelContact,
    inertia_tensor,
)
from .parameters import parameter_set, parameter_set_names
from .simple import POSITION_HELP, Position, StopSpec
from .subsystem import VehicleSubsystem

FROM_SET = "(default: from parameter_set)"

Mass = quantity("kg", gt=0)
Unsprung = quantity("kg", ge=0)
Inertia = quantity("kg*m^2", gt=0)
InertiaOrZero = quantity("kg*m^2", ge=0)
Stiffness = quantity("N/m", gt=0)
Damping = quantity("N*s/m", ge=0)
Distance = quantity("m", gt=0)
Coordinate = quantity("m")


def _from_set(description: str) -> Any:
    return Field(None, description=f"{description} {FROM_SET}")


class _Car(Model):
    """Shared by the cars: a parameter set fills every field left out; ``length`` spaces trains."""

    parameter_set: str = Field(
        "manchester_benchmark_1", description="named set the fields left out are taken from"
    )
    position: Position = Field(0.0, description=POSITION_HELP)
    length: Distance = _from_set("car length: the spacing of consecutive cars in a train")

    @classmethod
    def _from_values(cls, values: dict[str, float]) -> dict[str, float]:
        """Model fields from a set's per-component values (same names by default)."""
        return dict(values)

    @model_validator(mode="before")
    @classmethod
    def _fill_from_parameter_set(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            return data
        name = data.get("parameter_set", cls.model_fields["parameter_set"].default)
        if name not in parameter_set_names():
            return data  # the field validator reports it
        entry = parameter_set(name)
        tag = cls.model_fields["type"].default
        values = {**(cls._from_values(entry.values) if entry.values else {}),
                  **entry.models.get(tag, {})}  # fmt: skip
        fields = [f for f, info in cls.model_fields.items()
                  if (info.description or "").endswith(FROM_SET)]  # fmt: skip
        missing = [f for f in fields if f not in data and f not in values]
        if missing:
            raise ValueError(
                f"parameter set {name!r} gives no {', '.join(missing)} for model {tag!r}; "
                "give them explicitly or choose another parameter_set"
            )
        return {**{f: values[f] for f in fields if f not in data}, **data}

    @field_validator("parameter_set")
    @classmethod
    def _known_set(cls, name: str) -> str:
        if name not in parameter_set_names():
            raise ValueError(
                f"unknown parameter set {name!r}; valid names: {', '.join(parameter_set_names())}"
            )
        return name

    def multibody(self) -> MultibodyModel:
        raise NotImplementedError

    def subsystem(self) -> VehicleSubsystem:
        return self.multibody().subsystem()


class CarBogieWheel(_Car):
    """Seed 002's 3-DOF wagon–bogie–wheel model (Eq. 19) for one axle: the body share on the
    secondary suspension (k2, c2), the bogie share on the primary (k1, c1), the wheelset on the
    rail. Defaults: per-axle shares of Manchester benchmark vehicle 1 (a quarter of the body, half
    a bogie, both axle boxes of one axle, one side of a bogie shared by its two axles);
    ``parameter_set: paper_002_table_1`` gives 002's Table 1 stiffness and damping."""

    type: Literal["car_bogie_wheel"] = "car_bogie_wheel"
    body_mass: Mass = _from_set("body mass carried by this axle")
    bogie_mass: Mass = _from_set("bogie mass carried by this axle")
    wheelset_mass: Unsprung = _from_set("wheelset mass")
    secondary_stiffness: Stiffness = _from_set("body–bogie spring k2 of this axle")
    secondary_damping: Damping = _from_set("body–bogie dashpot c2 of this axle")
    primary_stiffness: Stiffness = _from_set("bogie–wheelset spring k1 of this axle")
    primary_damping: Damping = _from_set("bogie–wheelset dashpot c1 of this axle")

    @classmethod
    def _from_values(cls, values: dict[str, float]) -> dict[str, float]:
        """Per-axle shares of a car on two two-axle bogies."""
        return {
            "body_mass": values["body_mass"] / 4,
            "bogie_mass": values["bogie_mass"] / 2,
            "wheelset_mass": values["wheelset_mass"],
            "secondary_stiffness": values["secondary_stiffness"],  # 2 sides / 2 axles
            "secondary_damping": values["secondary_damping"],
            "primary_stiffness": 2 * values["primary_stiffness"],  # 2 axle boxes
            "primary_damping": 2 * values["primary_damping"],
            "length": values["length"] / 4,
        }

    def multibody(self) -> MultibodyModel:
        bodies = [
            RigidBody("body", self.body_mass),
            RigidBody("bogie", self.bogie_mass),
            RigidBody("wheelset", self.wheelset_mass),
        ]
        elements = [
            SpringDamper("secondary", Attachment("body"), Attachment("bogie"),
                         self.secondary_stiffness, self.secondary_damping),
            SpringDamper("primary", Attachment("bogie"), Attachment("wheelset"),
                         self.primary_stiffness, self.primary_damping),
        ]  # fmt: skip
        return MultibodyModel(bodies, elements, [WheelContact("wheelset", "wheelset")])


class _TwoBogieCar(_Car):
    """A car body on two two-axle bogies; builds the pitch-plane and the 3-D models alike."""

    body_mass: Mass = _from_set("car body mass")
    body_pitch_inertia: Inertia = _from_set("car body pitch moment of inertia")
    bogie_mass: Mass = _from_set("bogie frame mass")
    bogie_pitch_inertia: Inertia = _from_set("bogie frame pitch moment of inertia")
    wheelset_mass: Unsprung = _from_set("wheelset mass")
    primary_stiffness: Stiffness = _from_set("primary vertical spring per axle box")
    primary_damping: Damping = _from_set("primary vertical dashpot per axle box")
    secondary_stiffness: Stiffness = _from_set("secondary vertical spring per bogie side")
    secondary_damping: Damping = _from_set("secondary vertical dashpot per bogie side")
    bogie_spacing: Distance = _from_set("distance between the bogie centres")
    wheelbase: Distance = _from_set("axle spacing of a bogie")
    secondary_stop: StopSpec | None = Field(
        None, description="bump stop at each secondary spring (body–bogie, vertical)"
    )
    longitudinal: bool = Field(
        False, description="a longitudinal DOF of the car body carrying the whole car's mass "
        "(bogies and wheelsets follow it): for couplings and traction"
    )
    coupler_height: Coordinate = Field(
        0.0, description="height of the couplers and buffers above the car body's reference"
    )

    @model_validator(mode="after")
    def _geometry(self) -> _TwoBogieCar:
        if self.wheelbase >= self.bogie_spacing:
            raise FieldProblems([("wheelbase", (
                f"{format_value(self.wheelbase, 'm')} must be smaller than "
                f"bogie_spacing = {format_value(self.bogie_spacing, 'm')} "
                "(the bogies would overlap)"
            ))])  # fmt: skip
        return self

    # -- geometry ------------------------------------------------------------------------
    def bogie_x(self, i: int) -> float:
        return (0.5 - i) * self.bogie_spacing

    def axle_x(self, j: int) -> float:
        return self.bogie_x(j // 2) + (0.5 - j % 2) * self.wheelbase

    def lateral(self, which: str) -> float:
        """Half lateral spacing (m) of ``primary``, ``secondary``, ``damper``, ``contact``
        points; zero in the pitch plane, where both sides act in the plane."""
        return 0.0

    # -- bodies, elements, wheels ---------------------------------------------------------
    def body_motions(self, *motions: str) -> tuple[str, ...]:
        """The car body's motions: ``motions``, and its longitudinal one with ``longitudinal``."""
        return ("longitudinal", *motions) if self.longitudinal else motions

    def car_body(self) -> RigidBody:
        return RigidBody("body", self.body_mass, (0.0, self.body_pitch_inertia, 0.0),
                         motions=self.body_motions("bounce", "pitch"))  # fmt: skip

    def bogie(self, i: int) -> RigidBody:
        return RigidBody(f"bogie[{i}]", self.bogie_mass, (0.0, self.bogie_pitch_inertia, 0.0),
                         position=(self.bogie_x(i), 0, 0), motions=("bounce", "pitch"))  # fmt: skip

    def wheelset(self, j: int) -> RigidBody:
        return RigidBody(f"wheelset[{j}]", self.wheelset_mass, position=(self.axle_x(j), 0, 0))

    def wheel_contacts(self, j: int) -> list[WheelContact]:
        return [WheelContact(f"wheelset[{j}]", f"wheelset[{j}]")]

    @staticmethod
    def _link(name: str, upper: str, lower: str, point, stiffness: float, damping: float):
        """A vertical spring–dashpot between the same point of two bodies."""
        return SpringDamper(
            name, Attachment(upper, point), Attachment(lower, point), stiffness, damping
        )

    def suspension(self) -> list[SpringDamper]:
        """Secondary springs at the bogie centres (dashpots at their own lateral arm when it
        differs) and primary springs over each axle box, left (+y) and right."""
        elements = []
        spring_y, damper_y = self.lateral("secondary"), self.lateral("damper")
        k_s, c_s = self.secondary_stiffness, self.secondary_damping
        for i in range(2):
            x, bogie = self.bogie_x(i), f"bogie[{i}]"
            for side, sign in (("left", 1), ("right", -1)):
                tag = f"secondary[{i}].{side}"
                if spring_y == damper_y:
                    parts = [(tag, spring_y, k_s, c_s)]
                else:
                    parts = [(f"{tag}.spring", spring_y, k_s, 0.0),
                             (f"{tag}.damper", damper_y, 0.0, c_s)]  # fmt: skip
                for name, y, k, c in parts:
                    elements.append(self._link(name, "body", bogie, (x, sign * y, 0), k, c))
        y = self.lateral("primary")
        for j in range(4):
            for side, sign in (("left", 1), ("right", -1)):
                point = (self.axle_x(j), sign * y, 0)
                elements.append(
                    self._link(f"primary[{j}].{side}", f"bogie[{j // 2}]", f"wheelset[{j}]",
                               point, self.primary_stiffness, self.primary_damping)
                )  # fmt: skip
        return elements

    def stops(self) -> list[LawElement]:
        """``secondary_stop`` at every secondary spring, between the same body and bogie points."""
        spec = self.secondary_stop
        if spec is None:
            return []
        springs = [e for e in self.suspension()
                   if e.name.startswith("secondary") and e.stiffness > 0]  # fmt: skip
        return [
            BumpStop(f"{e.name.removesuffix('.spring')}.stop", e.first, e.second,
                     spec.clearance, spec.stiffness, spec.damping)
            for e in springs
        ]  # fmt: skip

    def multibody(self) -> MultibodyModel:
        bodies = [self.car_body(), self.bogie(0), self.bogie(1)]
        bodies += [self.wheelset(j) for j in range(4)]
        wheels = [w for j in range(4) for w in self.wheel_contacts(j)]
        return MultibodyModel(bodies, self.suspension(), wheels, self.stops())

    def subsystem(self) -> VehicleSubsystem:
        """The multibody subsystem; with ``longitudinal``, the bogies' and wheelsets' mass on
        the body's longitudinal DOF and the car's coupling ends (``length`` apart)."""
        model = self.multibody()
        sub = model.subsystem()
        if not self.longitudinal:
            return sub
        return with_coupling_ends(model, sub, body="body", length=self.length,
                                  carried=2 * self.bogie_mass + 4 * self.wheelset_mass,
                                  height=self.coupler_height)  # fmt: skip


class PitchPlaneCar(_TwoBogieCar):
    """2-D pitch-plane car: body bounce/pitch, two bogies bounce/pitch, four wheelsets (10 DOF).
    Default: Manchester benchmark vehicle 1; both sides' springs act in the plane."""

    type: Literal["pitch_plane_car"] = "pitch_plane_car"


class _ThreeDCar(_TwoBogieCar):
    """Vertical 3-D car: bounce, roll and pitch of body and bogies; wheelsets bounce and roll,
    with DOFs the vertical displacements of their left and right wheels."""

    body_roll_inertia: Inertia = _from_set("car body roll moment of inertia")
    bogie_roll_inertia: Inertia = _from_set("bogie frame roll moment of inertia")
    wheelset_roll_inertia: InertiaOrZero = _from_set("wheelset roll moment of inertia")
    primary_lateral_spacing: Distance = _from_set("lateral distance of the primary springs")
    secondary_lateral_spacing: Distance = _from_set("lateral distance of the secondary springs")
    secondary_damper_lateral_spacing: Distance = _from_set(
        "lateral distance of the secondary dashpots"
    )
    contact_lateral_spacing: Distance = _from_set("lateral distance of the wheel–rail contacts")

    @classmethod
    def _from_values(cls, values: dict[str, float]) -> dict[str, float]:
        values = dict(values)
        spring = values.get("secondary_lateral_spacing")
        values.setdefault("secondary_damper_lateral_spacing", spring)
        return values

    def lateral(self, which: str) -> float:
        spacing = {
            "primary": self.primary_lateral_spacing,
            "secondary": self.secondary_lateral_spacing,
            "damper": self.secondary_damper_lateral_spacing,
            "contact": self.contact_lateral_spacing,
        }[which]
        return spacing / 2

    def car_body(self) -> RigidBody:
        tensor = inertia_tensor(self.body_roll_inertia, self.body_pitch_inertia, 0.0)
        return RigidBody("body", self.body_mass, tensor,
                         motions=self.body_motions("bounce", "roll", "pitch"))  # fmt: skip

    def bogie(self, i: int) -> RigidBody:
        return RigidBody(
            f"bogie[{i}]",
            self.bogie_mass,
            (self.bogie_roll_inertia, self.bogie_pitch_inertia, 0.0),
            position=(self.bogie_x(i), 0, 0),
            motions=("bounce", "roll", "pitch"),
        )

    def wheelset(self, j: int) -> RigidBody:
        x, a = self.axle_x(j), self.lateral("contact")
        return RigidBody(
            f"wheelset[{j}]",
            self.wheelset_mass,
            (self.wheelset_roll_inertia, 0.0, 0.0),
            position=(x, 0, 0),
            motions=("bounce", "roll"),
            dof_points=(("left", (x, a, 0)), ("right", (x, -a, 0))),
        )

    def wheel_contacts(self, j: int) -> list[WheelContact]:
        body = f"wheelset[{j}]"
        return [WheelContact(f"{body}.{side}", body, side) for side in ("left", "right")]


class Coach3D(_ThreeDCar):
    """Vertical 3-D passenger coach (17 DOF, 9 on rigid track). Default: Manchester benchmark
    vehicle 1."""

    type: Literal["coach_3d"] = "coach_3d"


class PrimarySpring(Model):
    """One primary spring–dashpot of the 9-DOF wagon: bogie 0 (leading) or 1, at (x, y) from the
    bogie centre; it rests on the axle box of the axle on its side of the bogie centre."""

    bogie: Literal[0, 1] = Field(description="bogie: 0 leading, 1 trailing")
    x: Coordinate = Field(description="position ahead of the bogie centre (not 0)")
    y: Coordinate = Field(description="position left of the bogie centre")
    stiffness: quantity("N/m", ge=0) = Field(description="spring stiffness")
    damping: Damping = Field(0.0, description="dashpot")

    @field_validator("x")
    @classmethod
    def _off_centre(cls, x: float) -> float:
        if x == 0:
            raise ValueError("x = 0 m is over no axle; a primary spring sits ahead of (x > 0) "
                             "or behind (x < 0) the bogie centre")  # fmt: skip
        return x


class SecondarySpring(Model):
    """One secondary spring–dashpot of the 9-DOF wagon between the body and bogie 0 or 1, at
    (x, y) from the bogie centre."""

    bogie: Literal[0, 1] = Field(description="bogie: 0 leading, 1 trailing")
    x: Coordinate = Field(0.0, description="position ahead of the bogie centre")
    y: Coordinate = Field(description="position left of the bogie centre")
    stiffness: quantity("N/m", ge=0) = Field(description="spring stiffness")
    damping: Damping = Field(0.0, description="dashpot")


class FreightWagon9Dof(_ThreeDCar):
    """Seed 004's 9-DOF wagon: body bounce/roll/pitch with the centre of mass at
    (``eccentricity_x``, ``eccentricity_y``) from the geometric centre and product of inertia
    ``body_product_of_inertia`` (D_xy = ∫xy dm about the centre of mass), two bogies
    bounce/roll/pitch, and massless wheelsets (the wheels are kinematic inputs; give
    ``wheelset_mass`` to carry their weight). ``primary_springs`` / ``secondary_springs``, when
    given, replace the symmetric springs (004's per-quadrant springs at their own coordinates).
    Default: the Y25 hopper wagon of seed 001 (vertical part)."""

    type: Literal["freight_wagon_9dof"] = "freight_wagon_9dof"
    parameter_set: str = Field(
        "freight_wagon_001", description="named set the fields left out are taken from"
    )
    wheelset_mass: Unsprung = Field(0.0, description="wheelset mass (004: massless)")
    wheelset_roll_inertia: InertiaOrZero = Field(0.0, description="wheelset roll inertia")
    eccentricity_x: Coordinate = Field(0.0, description="centre of mass ahead of the centre")
    eccentricity_y: Coordinate = Field(0.0, description="centre of mass left of the centre")
    body_product_of_inertia: quantity("kg*m^2") = Field(
        0.0, description="D_xy = ∫x y dm of the body about its centre of mass"
    )
    primary_springs: list[PrimarySpring] | None = Field(
        None, description="each primary spring at its own coordinates (replaces the symmetric ones)"
    )
    secondary_springs: list[SecondarySpring] | None = Field(
        None, description="each secondary spring at its coordinates (replaces the symmetric ones)"
    )

    @classmethod
    def _from_values(cls, values: dict[str, float]) -> dict[str, float]:
        values = super()._from_values(values)
        for unsprung in ("wheelset_mass", "wheelset_roll_inertia"):
            values.pop(unsprung, None)  # 004: the wheels are massless inputs
        return values

    def car_body(self) -> RigidBody:
        tensor = inertia_tensor(self.body_roll_inertia, self.body_pitch_inertia, 0.0,
                                xy=self.body_product_of_inertia)  # fmt: skip
        return RigidBody(
            "body",
            self.body_mass,
            tensor,
            centre_of_mass_offset=(self.eccentricity_x, self.eccentricity_y, 0.0),
            motions=self.body_motions("bounce", "roll", "pitch"),
        )

    def suspension(self) -> list[SpringDamper]:
        symmetric = super().suspension()
        elements = []
        if self.secondary_springs is None:
            elements += [e for e in symmetric if e.name.startswith("secondary")]
        else:
            for n, s in enumerate(self.secondary_springs):
                point = (self.bogie_x(s.bogie) + s.x, s.y, 0)
                bogie = f"bogie[{s.bogie}]"
                name = f"secondary_springs[{n}]"
                elements.append(self._link(name, "body", bogie, point, s.stiffness, s.damping))
        if self.primary_springs is None:
            elements += [e for e in symmetric if e.name.startswith("primary")]
        else:
            for n, s in enumerate(self.primary_springs):
                axle = 2 * s.bogie + (0 if s.x > 0 else 1)
                point = (self.bogie_x(s.bogie) + s.x, s.y, 0)
                ends = (f"bogie[{s.bogie}]", f"wheelset[{axle}]")
                name = f"primary_springs[{n}]"
                elements.append(self._link(name, *ends, point, s.stiffness, s.damping))
        return elements


def train(car: _Car, count: int) -> list[_Car]:
    """``count`` copies of ``car``, each ``car.length`` behind the one ahead (the first at
    ``car.position``)."""
    return [
        car.model_copy(update={"position": car.position + i * car.length}) for i in range(count)
    ]
