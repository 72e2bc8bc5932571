"""Parameter sweeps: every train × every value of the varied fields × every speed.

``sweep`` maps ``simulate`` over scenario copies and reduces each run to its summary
(:func:`case_summary`): max deflection, dynamic amplification and max deck acceleration per
station, max vehicle acceleration per DOF and contact-force extremes per wheel. Trains of moving
forces advance all speeds of a case together (:mod:`railvib.studies.batched`), and so do
vehicles with DOFs on decks with sine mode shapes (:mod:`railvib.studies.coupled_batch`: one
compiled run per speed, summary maxima on the fly, speeds on threads with
``executor="threads"``); anything else is mapped over an executor, one run per speed. The
result is an ``xarray.Dataset`` with dims (``train``, the varied fields, ``speed``) for the
summary quantities.
"""

from __future__ import annotations

import itertools
import os
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np
import xarray as xr

from ..errors import ModelError, RailvibError, RailvibWarning
from ..post import dynamic_amplification, max_deck_acceleration, max_deflection
from ..results import __version__
from ..scenario import Scenario
from ..simulate import simulate
from .batched import batch_obstacle, batched_speed_summary
from .coupled_batch import coupled_batch_obstacle, coupled_speed_summary
from .executors import SweepExecutor, check_executor, map_cases
from .fields import speeds_in_si, with_field, with_speed, with_train


@dataclass(frozen=True)
class Case:
    """One cell of the outer grid: a train and values of the varied fields (all speeds)."""

    index: int
    train: str | None
    values: tuple[tuple[str, Any], ...]
    label: str


def case_summary(ds: xr.Dataset, cutoff_frequency: float | None = None) -> xr.Dataset:
    """Summary quantities of one run (or of a batch with extra leading dims), per station
    with the run's ``station_span`` and ``station_name`` coordinates;
    :func:`railvib.post.span_summary` of it gives them per span."""
    out = {
        "max_deflection": max_deflection(ds),
        "dynamic_amplification": dynamic_amplification(ds),
        "max_deck_acceleration": max_deck_acceleration(ds, cutoff_frequency=cutoff_frequency),
    }
    if "bridge_lateral_displacement" in ds:
        out["max_lateral_displacement"] = abs(ds.bridge_lateral_displacement).max("time")
        out["max_lateral_acceleration"] = abs(ds.bridge_lateral_acceleration).max("time")
    if "vehicle_acceleration" in ds and ds.sizes.get("vehicle_dof", 0):
        out["max_vehicle_acceleration"] = abs(ds.vehicle_acceleration).max("time")
    if "contact_force" in ds and ds.sizes.get("wheel", 0):
        out["min_contact_force"] = ds.contact_force.min("time")
        out["max_contact_force"] = ds.contact_force.max("time")
    if "contact_force_lateral" in ds and ds.contact_force_lateral.dims == ("time", "rail_link"):
        out |= _section_values(ds)
    units = {"max_deflection": "m", "dynamic_amplification": "1", "max_deck_acceleration": "m/s^2",
             "max_lateral_displacement": "m", "max_lateral_acceleration": "m/s^2",
             "max_vehicle_acceleration": "m/s^2 or rad/s^2", "min_contact_force": "N",
             "max_contact_force": "N"}  # fmt: skip
    summary = xr.Dataset(out)
    for name in summary.data_vars:
        summary[name].attrs.setdefault("units", units.get(name, "1"))
    return summary.drop_vars([c for c in ("time_of",) if c in summary.coords])


def _section_values(ds: xr.Dataset) -> dict[str, xr.DataArray]:
    """The run's EN 14363 section values (:func:`railvib.post.safety_statistics.section_values`;
    none for a run shorter than the 2 m window), for the statistical evaluation over the cases
    of a study (e.g. over irregularity seeds)."""
    from ..post.safety_statistics import section_values

    try:
        values = section_values([ds]).isel(section=0, drop=True)
    except ModelError:
        return {}
    return dict(values.data_vars)


def cases(
    scenario: Scenario, vary: Mapping[str, Sequence], trains: Sequence[str] | None
) -> list[Case]:
    """The outer grid (speed is the inner axis and never part of a case)."""
    fields = [(name, list(values)) for name, values in vary.items() if name != "speed"]
    grid = itertools.product(*(values for _, values in fields)) if fields else [()]
    out = []
    for i, (train, combo) in enumerate(itertools.product(trains or [None], list(grid))):
        values = tuple((name, value) for (name, _), value in zip(fields, combo, strict=True))
        parts = ([train] if train else []) + [f"{n}={v}" for n, v in values]
        out.append(Case(i, train, values, ", ".join(parts) or scenario.name))
    return out


def case_scenario(scenario: Scenario, case: Case) -> Scenario:
    if case.train is not None:
        scenario = with_train(scenario, case.train)
    for name, value in case.values:
        scenario = with_field(scenario, name, value)
    return scenario


def _one_speed(args: tuple[Scenario, float, float | None]) -> xr.Dataset:
    scenario, speed, cutoff = args
    return case_summary(simulate(with_speed(scenario, speed)), cutoff)


def _cutoff(model: Scenario, cutoff_frequency: float | str | None) -> float | None:
    if cutoff_frequency != "en1990":
        return cutoff_frequency
    from ..post.eurocode import acceleration_cutoff_frequency

    return acceleration_cutoff_frequency(model.bridge.modal_basis().frequencies)


def _third_mode_frequency(model: Scenario) -> float | None:
    """f3 (Hz) of the bridge with three modes retained (None where it cannot be had)."""
    data = model.bridge.model_dump()
    data.update(modes=3, cutoff_frequency=None)
    try:
        bridge = type(model.bridge).validate_input(data)
        return float(np.sort(bridge.modal_basis().frequencies)[2])
    except (RailvibError, IndexError, ValueError):
        return None


def check_en1990_cutoff(
    scenario: Scenario, vary: Mapping[str, Sequence] | None = None,
    trains: Sequence[str] | None = None,
) -> None:  # fmt: skip
    """Raise :class:`ModelError` unless every case's bridge retains the three modes that
    EN 1990 A2.4.4.2.1(4)'s cut-off max(30 Hz, 1.5 f1, f3) needs, naming the field to change
    (``bridge.modes`` or ``bridge.cutoff_frequency``) and the value that would do. Run before
    a sweep with ``cutoff_frequency="en1990"``, so that it fails before any case is run."""
    problems: list[str] = []
    for case in cases(scenario, dict(vary or {}), trains):
        model = case_scenario(scenario, case)
        where = "" if case.label == scenario.name else f"case {case.label}: "
        if model.bridge is None:
            problems.append(f"{where}bridge: none given; the EN 1990 A2 deck-acceleration "
                            "cut-off max(30 Hz, 1.5 f1, f3) needs a bridge")  # fmt: skip
            continue
        frequencies = model.bridge.modal_basis().frequencies
        if len(frequencies) >= 3:
            continue
        bridge = model.bridge
        kept = (f"bridge.modes = {bridge.modes}" if bridge.modes is not None else
                f"bridge.cutoff_frequency = {bridge.cutoff_frequency:.6g} Hz")  # fmt: skip
        f3 = _third_mode_frequency(model)
        # rounded up to 4 digits, so that the value given is enough
        scale = 10.0 ** (3 - np.floor(np.log10(f3))) if f3 else 1.0
        cutoff = "" if f3 is None else f" ({np.ceil(f3 * scale) / scale:.4g} Hz)"
        problems.append(
            f"{where}{kept} keeps {len(frequencies)} mode(s); the EN 1990 A2.4.4.2.1(4) "
            "deck-acceleration cut-off max(30 Hz, 1.5 f1, f3) needs the third mode: set "
            f"bridge.modes to 3 or more, or bridge.cutoff_frequency to at least the third "
            f"natural frequency{cutoff}"
        )
    if problems:
        raise ModelError(list(dict.fromkeys(problems)), title="too few bridge modes for EN 1990")


def batch_path(model: Scenario) -> tuple[str | None, str | None]:
    """(path, obstacle): ``"forces"`` (moving forces, :mod:`railvib.studies.batched`),
    ``"coupled"`` (vehicles with DOFs, :mod:`railvib.studies.coupled_batch`) or None with the
    reason the speeds must run one at a time."""
    obstacle = batch_obstacle(model)
    if obstacle is None:
        return "forces", None
    if not any(vehicle.type != "moving_force" for vehicle in model.train):
        return None, obstacle
    obstacle = coupled_batch_obstacle(model)
    return ("coupled", None) if obstacle is None else (None, obstacle)


def run_case(
    scenario: Scenario, case: Case, *, speeds: Sequence,
    cutoff_frequency: float | str | None = None,
    executor: SweepExecutor = "auto", workers: int | None = None, batch: bool = True,
) -> xr.Dataset:  # fmt: skip
    """Summary of one case over all speeds (dim ``speed``, m/s): batched speeds on ``workers``
    threads with ``threads`` or ``auto``, speeds one at a time on ``executor``'s pool (serial
    with ``auto``)."""
    model = case_scenario(scenario, case)
    cutoff_frequency = _cutoff(model, cutoff_frequency)
    si_speeds = speeds_in_si(speeds)
    path, obstacle = batch_path(model) if batch else (None, "batching switched off")
    if batch and obstacle is not None and len(si_speeds) > 1:
        warnings.warn(f"{case.label}: running the {len(si_speeds)} speeds one at a time, "
                      f"not batched: {obstacle}", RailvibWarning, stacklevel=2)  # fmt: skip
    threads = (workers or os.cpu_count() or 1) if executor in ("auto", "threads") else 1
    if path == "forces":
        summary = batched_speed_summary(model, si_speeds, cutoff_frequency, threads=threads)
    elif path == "coupled":
        summary = coupled_speed_summary(model, si_speeds, cutoff_frequency, threads=threads)
    else:
        jobs = [(model, v, cutoff_frequency) for v in si_speeds]
        runs = list(map_cases(_one_speed, jobs, "serial" if executor == "auto" else executor,
                              workers))  # fmt: skip
        summary = xr.concat(runs, dim=xr.DataArray(si_speeds, dims="speed", name="speed"))
    summary = summary.assign_coords(speed=("speed", np.array(si_speeds), {"units": "m/s"}))
    summary.attrs["case"] = case.label
    summary.attrs["batched"] = "yes" if obstacle is None else f"no: {obstacle}"
    summary.attrs["bridge_span"] = model.bridge.span if model.bridge else 0.0
    summary.attrs["acceleration_cutoff_hz"] = (
        "all modes" if cutoff_frequency is None else cutoff_frequency
    )
    return summary


def sweep(
    scenario: Scenario,
    vary: Mapping[str, Sequence] | None = None,
    *,
    trains: Sequence[str] | None = None,
    cutoff_frequency: float | str | None = None,
    executor: SweepExecutor = "auto",
    workers: int | None = None,
    batch: bool = True,
    on_case: Callable[[Case, xr.Dataset], None] | None = None,
    done: Mapping[int, xr.Dataset] | None = None,
) -> xr.Dataset:
    """Summary Dataset over (``train``, varied fields, ``speed``).

    ``vary`` maps field paths to values (floats in SI or strings with units), e.g.
    ``{"speed": ["100 km/h", "110 km/h"], "bridge.damping_ratio": [0.01, 0.02]}``; without a
    ``speed`` entry the scenario's speed is used. ``trains`` are catalogue names.
    ``cutoff_frequency`` (Hz) limits the modes in the deck acceleration; ``"en1990"`` applies
    EN 1990 A2.4.4.2.1's max(30 Hz, 1.5 f1, f3) to each case's bridge (every case must keep
    three modes: :func:`check_en1990_cutoff` says which field to change). ``done``
    holds summaries of cases already computed (resuming); ``on_case`` is called as each case
    finishes. ``executor``: ``"auto"`` (the default) advances the speeds of each batchable
    case side by side on ``workers`` threads (default: the CPU count; the batched kernels
    release the GIL) and runs everything else serially; ``"threads"`` also runs speeds that
    cannot be batched, or the cases of a one-speed sweep, on threads; ``"process"`` runs the
    cases (or, for one case, its speeds) in processes; ``"serial"`` uses one thread. The
    results do not depend on the executor or the number of workers (docs/performance.md).
    """
    vary = dict(vary or {})
    check_executor(executor)
    if cutoff_frequency == "en1990":
        check_en1990_cutoff(scenario, vary, trains)
    speeds = speeds_in_si(vary.get("speed", [scenario.speed]))  # parsed once, not per case
    results = dict(done or {})
    grid = cases(scenario, vary, trains)
    todo = [case for case in grid if case.index not in results]
    # threads: over the speeds of each case (where the batched kernels release the GIL) when
    # there are several; processes: over the cases when there are several; else the other way
    by_case = executor in ("threads", "process") and len(todo) > 1 and (
        executor == "process" or len(speeds) == 1)
    inner = "serial" if by_case else executor
    run = partial(run_case, scenario, speeds=speeds, cutoff_frequency=cutoff_frequency,
                  executor=inner, workers=workers, batch=batch)  # fmt: skip
    summaries = map_cases(run, todo, executor if by_case else "serial", workers)
    for case, summary in zip(todo, summaries, strict=True):
        results[case.index] = summary
        if on_case is not None:
            on_case(case, summary)
    combined = combine(grid, results, vary, trains)
    combined.attrs |= {
        "scenario_json": scenario.model_dump_json(),
        "bridge_span": scenario.bridge.span if scenario.bridge else 0.0,
        "railvib_version": __version__,
    }
    return combined


def combine(grid: list[Case], results: Mapping[int, xr.Dataset], vary, trains) -> xr.Dataset:
    """Stack case summaries into one Dataset with a dim per varied field (and ``train``)."""
    fields = [name for name in vary if name != "speed"]
    stacked = xr.concat([results[c.index] for c in grid], dim="case", combine_attrs="drop")
    index_values = {}
    if trains:
        index_values["train"] = [c.train for c in grid]
    for name in fields:
        index_values[name] = [dict(c.values)[name] for c in grid]
    if not index_values:
        return stacked.isel(case=0, drop=True)
    coords = {k: ("case", np.array(v, dtype=object if k == "train" else None))
              for k, v in index_values.items()}  # fmt: skip
    stacked = stacked.assign_coords(coords)
    if len(coords) == 1:
        return stacked.swap_dims(case=next(iter(coords)))
    return stacked.set_index(case=list(coords)).unstack("case")
