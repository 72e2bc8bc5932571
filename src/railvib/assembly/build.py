"""Assembly: a scenario → its :class:`~railvib.assembly.CoupledSystem` (``assemble``), built once:
the whole train as one subsystem, wheel kinds and contact laws, force elements, rail links and
curve loads tabulated (:mod:`railvib.assembly.tables`), the structure (deck, or track on the
deck) reduced to its modes, the rails from the scenario's irregularity."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
from scipy.linalg import block_diag
from scipy.optimize import brentq

from ..bridges import ModalBridge
from ..contact import RigidContact
from ..errors import ModelError
from ..irregularity import FlatProfile, RailPair, RailProfile
from ..laws import LawInstance
from ..limits import check_extent
from ..scenario import Scenario
from ..track import TrackStructure
from ..units import format_value
from ..vehicles.subsystem import (
    CurveLoad,
    ForceElement,
    RailLink,
    VehicleSubsystem,
    Wheel,
    static_wheel_loads,
)
from .coupling import coupling_links, traction_row, train_ends
from .dofmap import DofMap
from .system import CONTACT, FORCE, RIGID, CoupledSystem, run_interval
from .tables import CurveTables, law_tables, rail_tables
from .track import track_structure
from .window import window_sinking


# -- assembly ---------------------------------------------------------------------------------
def train_subsystem(scenario: Scenario) -> VehicleSubsystem:
    """The whole train as one subsystem: DOFs ``vehicle[i].…``, block-diagonal matrices, wheels
    at their distance behind the head of the train, force elements over the train's DOFs, the
    couplings between consecutive vehicles (``scenario.coupling``)."""
    subsystems = [vehicle.subsystem() for vehicle in scenario.train]
    sizes = [len(s.dof_names) for s in subsystems]
    offsets = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(int).tolist()
    n = int(sum(sizes))

    def blocks(attr: str) -> np.ndarray:
        mats = [getattr(s, attr) for s in subsystems if getattr(s, attr).size]
        return block_diag(*mats) if mats else np.zeros((0, 0))

    gyroscopic = block_diag(*[np.zeros((size, size)) if s.gyroscopic is None else s.gyroscopic
                              for s, size in zip(subsystems, sizes, strict=True)])  # fmt: skip

    wheels, elements, links, curves = [], [], [], []

    def padded(row: np.ndarray, offset: int) -> np.ndarray:
        out = np.zeros(row.shape[:-1] + (n,))
        out[..., offset : offset + row.shape[-1]] = row
        return out

    for i, (vehicle, sub, offset) in enumerate(
        zip(scenario.train, subsystems, offsets, strict=True)
    ):
        first_wheel = len(wheels)
        for link in sub.rail_links:
            links.append(RailLink(first_wheel + link.wheel, link.side, padded(link.rows, offset),
                                  link.rolling_radius, link.conicity, link.half_gauge,
                                  link.flange_clearance, link.flange_stiffness,
                                  link.flange_damping))  # fmt: skip
        for load in sub.curve_loads:
            curves.append(CurveLoad(vehicle.position + load.offset, padded(load.lateral, offset),
                                    padded(load.vertical, offset),
                                    padded(load.curvature, offset)))  # fmt: skip
        for wheel in sub.wheels:
            dof = None if wheel.dof is None else offset + wheel.dof
            wheels.append(Wheel(f"vehicle[{i}].{wheel.name}", vehicle.position + wheel.offset,
                                dof=dof, load=wheel.load, lateral=wheel.lateral))  # fmt: skip
        for element in sub.elements:
            row = np.zeros(n)
            row[offset : offset + element.row.size] = element.row
            elements.append(ForceElement(f"vehicle[{i}].{element.name}", row, element.law))
    names = [f"vehicle[{i}].{d}" for i, s in enumerate(subsystems) for d in s.dof_names]
    gravity = np.concatenate([s.gravity for s in subsystems])
    if scenario.coupling is not None:
        elements += coupling_links(scenario.coupling, subsystems, offsets, n)
    return VehicleSubsystem(names, blocks("mass"), blocks("damping"), blocks("stiffness"),
                            gravity, wheels, elements, links, curves,
                            train_ends(subsystems, offsets, n),
                            gyroscopic.reshape(n, n))  # fmt: skip


def _check_traction(scenario: Scenario, last_wheel: float) -> None:
    """The traction force must be zero when the run starts (the start is static)."""
    if scenario.traction is None:
        return
    span = 0.0 if scenario.bridge is None else float(scenario.bridge.span)
    start = run_interval(scenario.solver, scenario.speed, span, last_wheel)[0]
    if scenario.traction.force_at(start) != 0.0:
        raise ModelError(f"traction.start = {scenario.traction.start:.6g} s: the force must start "
                         f"after the run does (t = {start:.6g} s, from static equilibrium)")


def static_gap(law: LawInstance, load: float) -> float:
    """The gap δ ≤ 0 at which a contact law carries the static wheel ``load`` (N): −F(δ) = N."""
    if load <= 0.0:
        return 0.0
    low = -1e-3
    while -law.force(low) < load:
        low *= 2.0
        if low < -1.0:
            raise ModelError(f"the contact law {law.name} cannot carry the static wheel load "
                             f"{load:.6g} N within 1 m of compression")  # fmt: skip
    return float(brentq(lambda d: -law.force(d) - load, low, 0.0, xtol=1e-15, rtol=1e-12))


def _wheel_sinking(wheels: list[Wheel], gaps: np.ndarray, n: int) -> np.ndarray:
    """Vehicle displacements that put each contact-law wheel at its static gap."""
    out = np.zeros(n)
    for wheel, gap in zip(wheels, gaps, strict=True):
        if wheel.dof is not None:
            out[wheel.dof] += gap
    return out


def _rail_index(lateral: float) -> int:
    """The rail profile a wheel at lateral y reads: 0 track axis, 1 left (y > 0), 2 right."""
    return 0 if lateral == 0 else (1 if lateral > 0 else 2)


def _track_structure(scenario: Scenario, deck: ModalBridge | None, interval, speed: float,
                     last_wheel: float, wheel_lateral: np.ndarray) -> TrackStructure:  # fmt: skip
    """The scenario's track over every wheel position of the run with a 10 m margin, from
    min(0, v t₀ − last wheel) − 10 m to max(L, v t_end) + 10 m; with ``track.flexible_length``
    ℓ only its part in the window [−ℓ, L + ℓ] (``track.modelled_extent``: wheels outside it
    ride on rigid ground, their mode shapes zero off the structure's extent). Rail stations
    must lie on the modelled track. Without the modes antisymmetric about the track axis when
    every wheel is on the axis (lateral position 0 in ``wheel_lateral``: it reads the mean of
    the rails, so it cannot excite them; docs/theory/track.md, "Reduction to modes")."""
    start, end = interval
    track = scenario.track
    length = deck.length if deck is not None else 0.0
    x_start = min(0.0, speed * start - last_wheel) - 10.0
    x_end = max(length, speed * end) + 10.0
    x_start, x_end = track.modelled_extent(length, x_start, x_end)
    outside = [x for x in scenario.rail_stations() if not x_start <= x <= x_end]
    if outside:
        window = track.flexible_length is not None
        raise ModelError(
            f"output.rail_stations: {', '.join(format_value(x, 'm') for x in outside)} lie off "
            f"the modelled track [{format_value(x_start, 'm')}, {format_value(x_end, 'm')}]; "
            "give rail stations within it"
            + (f" or a track.flexible_length longer than "
               f"{format_value(track.flexible_length, 'm')}" if window else "")
        )  # fmt: skip
    return track_structure(track, deck, x_start, x_end,
                           axis_loads=bool(np.all(wheel_lateral == 0.0)))  # fmt: skip


@dataclass(frozen=True)
class SpeedFreeParts:
    """What :func:`assemble` builds that no speed changes: the train subsystem and its static
    state, the wheel, law, rail-link and curve tables, the deck's modes and the stations. A
    sweep over speed builds them once per case (:func:`assemble_speeds`)."""

    train: VehicleSubsystem
    static_loads: np.ndarray
    distance: np.ndarray
    deck: ModalBridge | None
    tables: dict[str, Any]  # the CoupledSystem fields of wheels, elements, stations, rails


def speed_free_parts(scenario: Scenario) -> SpeedFreeParts:
    """The speed-independent part of ``assemble(scenario)``."""
    train = train_subsystem(scenario)
    static_u, static_loads = static_wheel_loads(train)
    wheels = train.wheels
    with_dof = np.array([w.dof is not None for w in wheels])
    rigid = isinstance(scenario.contact, RigidContact)
    kind = np.where(with_dof, RIGID if rigid else CONTACT, FORCE)
    contact_laws = [None if rigid or w.dof is None else scenario.contact.law() for w in wheels]
    gaps = np.array([0.0 if law is None else static_gap(law, n)
                     for law, n in zip(contact_laws, static_loads, strict=True)])  # fmt: skip
    element_deflection = np.array([e.row @ static_u for e in train.elements])
    contact_codes, contact_rows, contact_tangent = law_tables(contact_laws, gaps)
    element_codes, element_rows, element_tangent = law_tables(
        [e.law for e in train.elements], element_deflection
    )
    lateral = np.array([w.lateral for w in wheels], dtype=float)
    n_dofs = len(train.dof_names)
    tables = {
        "vehicle_dofs": DofMap(train.dof_names),
        "vehicle_mass": train.mass,
        "vehicle_stiffness": train.stiffness,
        "vehicle_gravity": train.gravity,
        "wheel_names": [w.name for w in wheels],
        "wheel_kind": kind.astype(np.int64),
        "wheel_dof": np.array([-1 if w.dof is None else w.dof for w in wheels], dtype=np.int64),
        "wheel_load": np.array([w.load for w in wheels], dtype=float),
        "wheel_static_load": static_loads,
        "vehicle_static_displacement": static_u + _wheel_sinking(wheels, gaps, len(static_u)),
        "wheel_rail": np.array([_rail_index(y) for y in lateral], dtype=np.int64),
        "wheel_lateral": lateral,
        "contact_law": contact_codes,
        "contact_parameters": contact_rows,
        "contact_tangent": contact_tangent,
        "element_names": [e.name for e in train.elements],
        "element_rows": np.array([e.row for e in train.elements]).reshape(
            len(train.elements), n_dofs
        ),
        "element_law": element_codes,
        "element_parameters": element_rows,
        "element_tangent": element_tangent,
        "rail": rail_tables(train.rail_links, [w.name for w in wheels], scenario.creep,
                            static_loads, n_dofs),
        "curve": CurveTables.of(train.curve_loads, n_dofs),
        "traction_row": (np.zeros(n_dofs) if scenario.traction is None
                         else traction_row(train.coupling)),
        "stations": np.array(scenario.stations()),
        "station_spans": np.array(scenario.station_spans(), dtype=np.int64),
        "station_names": np.array(scenario.station_labels(), dtype=str),
        "span_bounds": tuple(scenario.span_bounds()),
        "rail_stations": np.array(scenario.rail_stations()),
    }  # fmt: skip
    return SpeedFreeParts(
        train=train, static_loads=static_loads,
        distance=np.array([w.offset for w in wheels], dtype=float),
        deck=None if scenario.bridge is None else scenario.bridge.modal_basis(), tables=tables,
    )  # fmt: skip


class ScenarioProvenance(Mapping):
    """A system's provenance (title, scenario JSON and its SHA-256, seed), computed from its
    scenario when first read: the JSON costs more than the rest of one speed's assembly in a
    sweep, which never writes it."""

    def __init__(self, scenario: Scenario) -> None:
        self._scenario = scenario

    @cached_property
    def _items(self) -> dict[str, str]:
        scenario = self._scenario
        return {
            "title": f"railvib simulation of {scenario.name}",
            "scenario_sha256": scenario.digest(),
            "scenario_json": scenario.model_dump_json(),
            "seed": str(getattr(scenario.irregularity, "seed", None) or "none"),
        }

    def __getitem__(self, key: str) -> str:
        return self._items[key]

    def __iter__(self):
        return iter(self._items)

    def __len__(self) -> int:
        return len(self._items)


def assemble(
    scenario: Scenario,
    *,
    rails: RailPair | RailProfile | None = None,
    structure: ModalBridge | TrackStructure | None = None,
) -> CoupledSystem:
    """Build the coupled system of a scenario: blocks assembled once, wheels and links
    tabulated, the structure (deck, or track on the deck) reduced to its modes, rails from the
    scenario's irregularity. ``rails`` (a RailPair: wheels left of the track axis read the left
    rail, right of it the right one, on it the mean; or one profile for all) and ``structure``
    override what the scenario would give."""
    return system_at_speed(scenario, speed_free_parts(scenario), rails=rails,
                           structure=structure)  # fmt: skip


def assemble_speeds(scenario: Scenario, speeds) -> list[CoupledSystem]:
    """``assemble(scenario at v)`` for every v of ``speeds`` (m/s, floats already checked as
    the ``speed`` field, e.g. by :func:`railvib.studies.fields.speeds_in_si`), with the
    speed-independent parts (:func:`speed_free_parts`) built once: the same systems, by the
    same code, as one ``assemble`` per speed."""
    parts = speed_free_parts(scenario)
    return [system_at_speed(scenario.model_copy(update={"speed": float(v)}), parts)
            for v in speeds]  # fmt: skip


def system_at_speed(
    scenario: Scenario, parts: SpeedFreeParts, *,
    rails: RailPair | RailProfile | None = None,
    structure: ModalBridge | TrackStructure | None = None,
) -> CoupledSystem:  # fmt: skip
    """The coupled system of ``scenario`` from its speed-free ``parts`` and what depends on
    ``scenario.speed``: the run's interval, the track over it, centrifugal loads, the rails,
    the gyroscopic damping v G (see :func:`assemble`)."""
    train, wheels, static_loads = parts.train, parts.train.wheels, parts.static_loads
    distance = parts.distance
    last_wheel = float(distance.max())
    _check_traction(scenario, last_wheel)

    span = 0.0 if scenario.bridge is None else float(scenario.bridge.span)
    check_extent(scenario, run_interval(scenario.solver, scenario.speed, span, last_wheel),
                 last_wheel)  # fmt: skip
    deck = parts.deck
    length = deck.length if deck is not None else 0.0
    interval = run_interval(scenario.solver, scenario.speed, length, last_wheel)
    if structure is None:
        structure = (
            deck if scenario.track is None
            else _track_structure(scenario, deck, interval, scenario.speed, last_wheel,
                                  parts.tables["wheel_lateral"])
        )  # fmt: skip
        structure = ModalBridge.rigid_ground() if structure is None else structure
    bridge = structure.bridge if isinstance(structure, TrackStructure) else structure

    radial = np.zeros(len(wheels))
    radial_load_factor = getattr(scenario.bridge, "radial_load_factor", None)
    if radial_load_factor is not None and not train.rail_links:
        # curved decks: centrifugal forces ∝ static wheel loads (wheelsets that steer carry
        # them to the rails through their creep and flange forces instead)
        radial = radial_load_factor(scenario.speed) * static_loads
    if rails is None and scenario.irregularity is not None:
        x_start = scenario.speed * interval[0] - last_wheel - 1.0
        rails = scenario.irregularity.rails(x_start, scenario.speed * interval[1] + 1.0)
    lateral_profiles = (FlatProfile(),) * 3
    if isinstance(rails, RailPair):
        profiles = (rails.vertical(), rails.left_vertical, rails.right_vertical)
        lateral_profiles = (rails.alignment(), rails.left_lateral, rails.right_lateral)
    else:
        profiles = (FlatProfile(),) * 3 if rails is None else (rails, rails, rails)
    return CoupledSystem(
        bridge=bridge,
        structure=structure,
        vehicle_damping=train.damping + scenario.speed * train.gyroscopic,  # spin: v G
        wheel_distance=distance,
        wheel_radial_load=radial,
        traction=scenario.traction,
        speed=scenario.speed,
        solver=scenario.solver,
        rail_profiles=profiles,
        rail_lateral_profiles=lateral_profiles,
        alignment=scenario.alignment,
        irregularity=scenario.irregularity,
        provenance=ScenarioProvenance(scenario),
        wheel_window_sinking=(
            window_sinking(structure, distance, parts.tables["wheel_lateral"], static_loads)
            if isinstance(structure, TrackStructure) else np.zeros(0)
        ),
        **parts.tables,
    )
