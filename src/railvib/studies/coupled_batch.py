"""Batched speed sweeps of vehicles with DOFs (sprung masses, quarter cars, multibody trains).

Every speed is its own run, assembled (:func:`railvib.assembly.build.assemble_speeds`: what no
speed changes built once) and stepped by :class:`railvib.solvers.StateStream` exactly as
:func:`railvib.simulate` would: the same
static start, time grid, constants and compiled kernel (``railvib._kernels.advance_block``).
What differs is what is kept: :meth:`StateStream.fold_maxima` records no histories and folds
the sweep's summary maxima (:class:`~railvib.contracts.RunMaxima`) in after every step, so a
speed costs its stepping and no recording, channels or Dataset. The summaries equal those of
one-by-one runs (``case_summary(simulate(...))``) to round-off. The speeds are independent:
``threads`` runs them side by side (the kernel releases the GIL) with results that do not
depend on the number of threads. :func:`coupled_batch_obstacle` names what this path does not
summarise (those cases run one speed at a time).
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import xarray as xr

from ..assembly import CoupledSystem, assemble
from ..assembly.build import assemble_speeds
from ..contracts import RunMaxima
from ..errors import ModelError
from ..results import bridge_coords, static_modal_displacement
from ..scenario import Scenario
from ..solvers import StateStream
from .fields import speeds_in_si


def coupled_batch_obstacle(scenario: Scenario) -> str | None:
    """Why the speeds of a scenario with coupled vehicles cannot take the batched coupled path
    (None when they can)."""
    return scenario_obstacle(scenario) or system_obstacle(assemble(scenario))


def scenario_obstacle(scenario: Scenario) -> str | None:
    """What of a scenario the batched coupled path does not take, seen before assembly."""
    if scenario.bridge is None:
        return "there is no bridge"
    if scenario.track is not None:
        return "a track model's extent (and so its modes) depends on the speed"
    if scenario.solver.runge_kutta:
        return "Runge–Kutta runs are not stepped by the Newmark kernel"
    return None


def system_obstacle(system: CoupledSystem) -> str | None:
    """What of an assembled system's summary the folded maxima do not cover (None: all)."""
    if system.bridge.lateral_shapes is not None:
        return "the deck's lateral response is not among the folded maxima"
    if system.rail.size:
        return "the EN 14363 section values of wheelsets that steer need the histories"
    return None


def run_maxima(stream: StateStream, cutoff_frequency: float | None) -> RunMaxima:
    """The :class:`RunMaxima` of a run started at the values of its start state."""
    system = stream.system
    n = system.n_modes
    y, _, ydd, kin = stream.start_state()
    shapes = np.ascontiguousarray(system.structure.station_shapes(system.stations), dtype=float)
    keep = (np.ones(n) if cutoff_frequency is None
            else (system.bridge.frequencies <= cutoff_frequency).astype(float))  # fmt: skip
    start = system.wheel_points(float(stream.times[0]))
    q_static = static_modal_displacement(system, start.position[None], kin.contact_force)[0]
    static_modal = -kin.contact_force[:, None] / system.bridge.circular_frequencies**2
    return RunMaxima(
        station_shapes=shapes, acceleration_shapes=np.ascontiguousarray(shapes * keep),
        static_modal=np.ascontiguousarray(static_modal, dtype=float),
        deflection=-(shapes @ y[:n]), static=-(shapes @ q_static),
        acceleration=np.abs((shapes * keep) @ ydd[:n]),
        vehicle_acceleration=np.abs(kin.vehicle_acceleration),
        min_contact_force=kin.contact_force.copy(), max_contact_force=kin.contact_force.copy(),
    )  # fmt: skip


def speed_maxima(system: CoupledSystem, cutoff_frequency: float | None = None) -> RunMaxima:
    """The folded summary maxima of the run of an assembled ``system`` (one speed)."""
    obstacle = system_obstacle(system)
    if obstacle is not None:
        raise ModelError(f"this scenario cannot take the batched coupled path: {obstacle}")
    stream = StateStream(system)
    maxima = run_maxima(stream, cutoff_frequency)
    stream.fold_maxima(maxima)
    return maxima


def coupled_speed_summary(scenario: Scenario, speeds, cutoff_frequency: float | None = None,
                          *, threads: int = 1) -> xr.Dataset:  # fmt: skip
    """The sweep summary of :func:`railvib.studies.sweep.case_summary` for every speed (m/s, or
    strings with units) of a scenario with coupled vehicles, from folded maxima (``threads``
    speeds at a time; the results do not depend on it). What the assembled systems do not
    cover (:func:`system_obstacle`) is refused per speed, before it steps."""
    obstacle = scenario_obstacle(scenario)
    if obstacle is not None:
        raise ModelError(f"this scenario cannot take the batched coupled path: {obstacle}")
    speeds = speeds_in_si(speeds)
    systems = assemble_speeds(scenario, speeds)

    def one(system: CoupledSystem) -> RunMaxima:
        return speed_maxima(system, cutoff_frequency)

    if threads > 1:
        with ThreadPoolExecutor(max_workers=threads) as pool:
            runs = list(pool.map(one, systems))
    else:
        runs = [one(system) for system in systems]
    system = systems[0]

    def stacked(name: str) -> np.ndarray:
        return np.stack([getattr(run, name) for run in runs])

    stations = {k: v for k, v in bridge_coords(system).items() if v[0] == "station"}
    coords = stations | {
        "speed": ("speed", np.asarray(speeds, dtype=float), {"units": "m/s"}),
        "vehicle_dof": ("vehicle_dof", np.array(system.vehicle_dofs.names, dtype=str)),
        "wheel": ("wheel", np.array(system.wheel_names, dtype=str)),
    }
    at_station, per_dof, per_wheel = ("speed", "station"), ("speed", "vehicle_dof"), ("speed",
                                                                                      "wheel")
    deflection = stacked("deflection")
    with np.errstate(invalid="ignore", divide="ignore"):  # a station on a support: NaN
        amplification = deflection / stacked("static")
    data = {
        "max_deflection": (at_station, deflection, {"units": "m"}),
        "dynamic_amplification": (at_station, amplification, {"units": "1"}),
        "max_deck_acceleration": (at_station, stacked("acceleration"), {"units": "m/s^2"}),
        "max_vehicle_acceleration": (per_dof, stacked("vehicle_acceleration"),
                                     {"units": "m/s^2 or rad/s^2"}),
        "min_contact_force": (per_wheel, stacked("min_contact_force"), {"units": "N"}),
        "max_contact_force": (per_wheel, stacked("max_contact_force"), {"units": "N"}),
    }  # fmt: skip
    return xr.Dataset(data, coords=coords)
