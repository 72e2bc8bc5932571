"""Scenario: the single, frozen, validated input of a run.

A scenario is a bridge, a train (vehicles at distances behind the head of the train, all at one
constant speed), the wheel–rail contact law, the solver settings and the output stations. Time
t = 0 is the instant the leading axle enters the bridge; the approach run has negative time.
"""

from __future__ import annotations

import hashlib
from typing import Literal

import numpy as np
from pydantic import Field, field_validator, model_validator

from ._model import Model
from .bridges import Bridge
from .bridges.stations import (
    default_stations,
    midpoints,
    span_bounds,
    station_names,
    station_spans,
)
from .contact import Contact, RigidContact
from .contact.tangential import Creep
from .errors import FieldProblems, ModelError
from .irregularity import Irregularity
from .limits import DEFAULT_MAX_MEMORY, DEFAULT_MAX_STEPS
from .track import Alignment, Track
from .units import format_value, quantity
from .vehicles import Vehicle
from .vehicles.coupling import CouplingSpec, TractionSpec

MAX_SPEED = 250.0  # m/s (900 km/h): above any railway vehicle ever run
Speed = quantity("m/s", gt=0, le=MAX_SPEED)


class SolverSettings(Model):
    """Time integration: Newmark average acceleration by default, or HHT-α; or an explicit
    adaptive Runge–Kutta method (``dop853``, ``rk45``: scipy's, as seed paper 000 integrates;
    a cross-check for nonlinear runs, railvib.solvers.runge_kutta)."""

    method: Literal["newmark", "hht", "dop853", "rk45"] = Field(
        "newmark", description="Newmark average acceleration, HHT-α (numerical damping), or an "
        "adaptive Runge–Kutta method (dop853, rk45; outputs every time_step)"
    )
    relative_tolerance: quantity("", gt=0, le=1e-2) | None = Field(
        None, description="Runge–Kutta methods: relative error per step (default 1e-8)"
    )
    absolute_tolerance: quantity("", gt=0) | None = Field(
        None, description="Runge–Kutta methods: absolute error per step, SI of each state "
        "(default 1e-12)"
    )
    alpha: quantity("", ge=-1 / 3, le=0) | None = Field(
        None, description="HHT-α parameter in [-1/3, 0] (method 'hht' only; default -0.05)"
    )
    time_step: quantity("s", gt=0) | None = Field(
        None,
        description="fixed step; default: 0.5 % accuracy on peaks at the frequencies the "
        "outputs need (railvib.solvers.time_step)",
    )
    time_step_rule: Literal["outputs", "all_modes"] = Field(
        "outputs",
        description="frequencies the default step resolves: 'outputs' (deck modes, vehicle "
        "and wheel-on-track modes, passage frequencies, irregularity) or 'all_modes' (also "
        "every track mode, as before)",
    )
    after_exit: quantity("s", ge=0) = Field(
        1.0, description="free-vibration time after the last axle leaves the bridge"
    )
    approach: quantity("m", ge=0) = Field(
        0.0, description="distance the leading axle runs on rigid ground before the bridge"
    )
    duration: quantity("s", gt=0) | None = Field(
        None, description="run time from the start (overrides after_exit; needed without a bridge)"
    )
    max_memory: quantity("byte", gt=0) = Field(
        DEFAULT_MAX_MEMORY,
        description="largest size of the recorded results (bytes, or e.g. '8 GB'); a larger "
        "run is refused before it starts (railvib.limits)",
    )
    max_steps: int = Field(
        DEFAULT_MAX_STEPS, ge=1,
        description="most time steps of a run; more is refused before it starts (10 million "
        "take ~3 min on the smallest model)",
    )  # fmt: skip

    @model_validator(mode="after")
    def _alpha_only_for_hht(self) -> SolverSettings:
        problems = []
        if self.method != "hht" and self.alpha is not None:
            problems.append(("alpha", f"{self.alpha:.6g} applies only to method 'hht'; remove "
                             "it or set method: hht"))  # fmt: skip
        for name in ("relative_tolerance", "absolute_tolerance"):
            if self.method in ("newmark", "hht") and getattr(self, name) is not None:
                problems.append((name, "applies only to the Runge–Kutta methods (dop853, "
                                 f"rk45), not to method '{self.method}'"))  # fmt: skip
        if problems:
            raise FieldProblems(problems)
        return self

    @property
    def runge_kutta(self) -> bool:
        """An explicit adaptive Runge–Kutta method (dop853, rk45)."""
        return self.method in ("dop853", "rk45")

    @property
    def hht_alpha(self) -> float:
        """α of the HHT scheme (0 for average-acceleration Newmark and the Runge–Kutta
        methods)."""
        if self.method != "hht":
            return 0.0
        return -0.05 if self.alpha is None else self.alpha


class OutputSettings(Model):
    """Where bridge responses are recorded. The midspan of every span is always included;
    with no stations given, the quarter, mid and three-quarter point of every span are
    recorded."""

    stations: list[quantity("m", ge=0)] | None = Field(
        None, description="positions along the bridge (m from the entry support)"
    )
    rail_stations: list[quantity("m")] | None = Field(
        None,
        description="positions along the track for rail outputs (with a track model); "
        "default: the bridge stations, or x = 0 without a bridge",
    )
    channels: list[str] | None = Field(
        None, min_length=1,
        description="channels to record (railvib.channels.CHANNELS); default: every channel "
        "of the run's model. The mode shapes (station_shape, deck_shape) come with the modal "
        "channels",
    )
    decimate: int = Field(
        1, ge=1,
        description="record every k-th step (the time coordinate follows); peaks of a "
        "decimated history are those of its samples. The energy balance uses every step",
    )  # fmt: skip

    @field_validator("channels")
    @classmethod
    def _known_channels(cls, names: list[str] | None) -> list[str] | None:
        from .channels import unknown_channels

        problems = unknown_channels(names or [])
        if problems:
            raise ValueError(problems[0])
        if names is not None and len(set(names)) < len(names):
            raise ValueError(f"names a channel twice: {names}")
        return names


def _train_schema(schema: dict) -> None:
    """JSON Schema of ``train``: the list of vehicles, or a catalogue train by name (what
    :meth:`Scenario._catalogue_name` accepts)."""
    from .vehicles.catalogue import train_names

    listed = {key: schema.pop(key) for key in ("type", "items", "minItems") if key in schema}
    schema["anyOf"] = [listed, {"type": "string", "enum": train_names()}]


class Scenario(Model):
    """A train crossing a bridge at constant speed."""

    name: str = Field("scenario", description="label of the run (tables, plots, files)")
    bridge: Bridge | None = Field(None, description="none: vehicles on rigid track")
    train: list[Vehicle] = Field(
        min_length=1,
        description="vehicles, head of the train first, or a catalogue name",
        json_schema_extra=_train_schema,
    )
    speed: Speed = Field(description="constant speed of the train")
    contact: Contact = Field(
        default_factory=RigidContact, description="wheel–rail normal contact law, every wheel"
    )
    creep: Creep | None = Field(
        None, description="wheel–rail tangential contact of wheelsets that steer (lateral DOFs)"
    )
    track: Track | None = Field(
        None, description="rails on pads/sleepers/ballast or on a Winkler foundation"
    )
    alignment: Alignment | None = Field(
        None, description="the track in plan and its cant (tangents, transitions, curves)"
    )
    irregularity: Irregularity | None = Field(
        None, description="rail irregularity: random profile from a PSD, defects, measured file"
    )
    coupling: CouplingSpec | None = Field(
        None, description="couplers and buffers between consecutive vehicles (each needs a "
        "longitudinal DOF)"
    )
    traction: TractionSpec | None = Field(
        None, description="traction (+) or braking (−) force on the head vehicle over time "
        "(t = 0 when the head of the train is at x = 0)"
    )
    solver: SolverSettings = Field(
        default_factory=SolverSettings, description="time integration and run length"
    )
    output: OutputSettings = Field(
        default_factory=OutputSettings, description="where responses are recorded"
    )

    @field_validator("train", mode="before")
    @classmethod
    def _catalogue_name(cls, value: object) -> object:
        """A train given by catalogue name (``HSLM-A1``) becomes its moving forces."""
        if isinstance(value, str):
            from .vehicles.catalogue import catalogue_train

            return [vehicle.model_dump() for vehicle in catalogue_train(value)]
        return value

    @model_validator(mode="after")
    def _stations_on_the_bridge(self) -> Scenario:
        if self.bridge is None:
            problems = []
            if self.solver.duration is None:
                problems.append(("solver.duration", "required without a bridge (e.g. '2 s')"))
            if self.output.stations:
                problems.append(("output.stations", "need a bridge; remove them or add a "
                                 "bridge"))  # fmt: skip
            if problems:
                raise FieldProblems(problems)
            return self
        span = self.bridge.span
        bad = [
            (f"output.stations[{i}]", f"{format_value(x, 'm')} is outside the span; stations "
             f"must lie in [0 m, {format_value(span, 'm')}]")
            for i, x in enumerate(self.output.stations or [])
            if x > span
        ]  # fmt: skip
        if bad:
            raise FieldProblems(bad)
        return self

    @model_validator(mode="after")
    def _deck_follows_its_curve(self) -> Scenario:
        """A curved deck on an alignment lies on a curve of its own radius and direction."""
        bridge, alignment = self.bridge, self.alignment
        if alignment is None or getattr(bridge, "type", None) != "curved_beam":
            return self
        try:
            kappa = np.asarray(alignment.curvature(alignment.chainage(
                np.linspace(0.0, bridge.span, 5))))  # fmt: skip
        except ModelError as error:
            raise FieldProblems([("alignment", f"the bridge must lie on it; {p}")
                                 for p in error.problems]) from None
        expected = (1.0 if bridge.turn == "left" else -1.0) / bridge.radius
        if np.abs(kappa - expected).max() > 0.01 * abs(expected):
            worst = float(kappa[np.argmax(np.abs(kappa - expected))])
            where = "a tangent" if worst == 0 else (
                f"a {'left' if worst > 0 else 'right'} curve of radius "
                f"{format_value(1 / abs(worst), 'm')}")  # fmt: skip
            raise FieldProblems([("bridge", (
                f"a curved_beam (radius {format_value(bridge.radius, 'm')}, turn "
                f"{bridge.turn}) must lie on a curve of its radius and direction; the alignment "
                f"puts it on {where} (move alignment.bridge_at or change bridge.radius/turn)"))])
        return self

    def span_bounds(self) -> list[tuple[float, float]]:
        """(start, end) of each span of the bridge in m (none without a bridge)."""
        return [] if self.bridge is None else span_bounds(self.bridge)

    def stations(self) -> list[float]:
        """Recording positions (m), sorted: as given plus the midspan of every span, or by
        default the quarter, mid and three-quarter point of every span (none without a
        bridge)."""
        if self.bridge is None:
            return []
        bounds = self.span_bounds()
        given = self.output.stations
        chosen = default_stations(bounds) if given is None else [*given, *midpoints(bounds)]
        return sorted(set(chosen))

    def station_spans(self) -> list[int]:
        """1-based span index of each of :meth:`stations` (an inner support counts to the span
        that ends there)."""
        return [int(k) for k in station_spans(self.stations(), self.span_bounds())]

    def station_labels(self) -> list[str]:
        """Name of each of :meth:`stations`: ``"span 1 L/4"``, ``"span 2 midspan"``,
        ``"support 2"``, ``"span 1 x = 6.1 m"`` (:func:`railvib.bridges.stations.station_names`)."""
        return station_names(self.stations(), self.span_bounds())

    def rail_stations(self) -> list[float]:
        """Rail output positions (m): as given, else the bridge stations, else x = 0."""
        if self.output.rail_stations is not None:
            return sorted(set(self.output.rail_stations))
        return self.stations() or [0.0]

    def digest(self) -> str:
        """SHA-256 of the scenario's canonical JSON (provenance of results)."""
        return hashlib.sha256(self.model_dump_json().encode()).hexdigest()
