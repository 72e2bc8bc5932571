"""Limits on the size of a run, checked before any work: steps, recorded values, sampled rails,
track length.

A run of ``n`` steps records, per step, every output channel once (``record`` folds the
integrator's blocks into the channels one block at a time: the blocks and the energy balance's
windows are a working set that does not grow with ``n``)::

    values per step = 1 + 3 n_m + 3 n_v + 4 n_w + 4 n_e + 8 n_s + 9 n_r + 12 n_l

(n_m modes: modal displacement, velocity, acceleration; n_v vehicle DOFs: displacement,
velocity, acceleration; n_w wheels: contact force, position, irregularity, contact loss; n_e
force elements: force, deflection and up to two law channels; n_s deck stations: deflection,
velocity, acceleration, static deflection and up to four lateral, twist and radial channels;
n_r rail stations with a track: rail, pad and sleeper values on the axis and per rail; n_l
wheel–rail links: shift, forces, creepages), 8 bytes each: at least the size of the recorded
Dataset (tested on the examples). A run is refused with a :class:`ModelError`,
before the first step, when

* ``(n + 1) × values per step × 8 B`` exceeds ``solver.max_memory`` (default 2 GB), or
* ``n`` exceeds ``solver.max_steps`` (default 10 million: about 3 minutes at
  ``STEP_COST`` = 20 µs per step, the measured cost of the smallest model -- a sprung mass on a
  10-mode beam -- on one core; larger models cost more per step), or
* the rails' sampled random profile over the run, ``length/spacing`` points of
  ``PROFILE_BYTES_PER_SAMPLE`` bytes per component, exceeds ``solver.max_memory``, or
* a track model would have to cover more than ``MAX_TRACK_LENGTH`` (5 km) of track.

The message names what sets the size: the run time (``solver.duration``, or the passage
``(solver.approach + bridge.span + train length)/speed`` plus ``solver.after_exit``) and the
step (``solver.time_step``, or the field that sets the default step, e.g.
``irregularity.defects[0].length``), with their values, and what to change.
"""

from __future__ import annotations

import math

from .errors import ModelError
from .units import format_value

BYTES_PER_VALUE = 8
DEFAULT_MAX_MEMORY = 2e9
"""Default ``solver.max_memory`` (bytes)."""
DEFAULT_MAX_STEPS = 10_000_000
"""Default ``solver.max_steps``."""
STEP_COST = 20e-6
"""Seconds per step of the smallest model (sprung mass, 10 modes) on one core: the basis of
the time a run is said to take."""
PROFILE_BYTES_PER_SAMPLE = 80
"""Bytes per grid point of a synthesised random profile (grid, values, FFT workspace, cubic
spline coefficients)."""
MAX_TRACK_LENGTH = 5000.0
"""Longest track (m) a track model is built over (its modes grow with the length)."""


def _gb(value: float) -> str:
    return f"{value / 1e9:.3g} GB"


def _passage(solver, speed: float, span: float, train_length: float) -> float:
    """Time (s) from the start of the run to the last wheel's exit."""
    return (solver.approach + span + train_length) / speed


def _duration(solver, speed: float, span: float, train_length: float) -> float:
    """Run time (s): ``solver.duration``, or the passage plus ``solver.after_exit``."""
    if solver.duration is not None:
        return solver.duration
    return _passage(solver, speed, span, train_length) + solver.after_exit


def _duration_text(solver, speed: float, span: float, train_length: float) -> str:
    """The fields that set :func:`_duration`, with their values (for messages only)."""
    if solver.duration is not None:
        return f"solver.duration = {format_value(solver.duration, 's')}"
    passage = _passage(solver, speed, span, train_length)
    parts = [f"bridge.span {format_value(span, 'm')}"]
    if train_length:
        parts.append(f"train length {format_value(train_length, 'm')}")
    if solver.approach:
        parts.insert(0, f"solver.approach {format_value(solver.approach, 'm')}")
    return (
        f"the passage of {' + '.join(parts)} at speed = {format_value(speed, 'm/s')} "
        f"({format_value(passage, 's')}) + solver.after_exit = "
        f"{format_value(solver.after_exit, 's')}"
    )


def check_steps(solver, *, speed: float, span: float, train_length: float, time_step: float,
                step_source, values_per_step: int) -> None:  # fmt: skip
    """ModelError if the steps of the run exceed ``solver.max_steps`` or their
    recorded values ``solver.max_memory`` (module docstring). ``step_source`` says what set
    ``time_step`` (``"solver.time_step = 0.2 ms"``), or is a function returning that (called
    only for the message)."""
    duration = _duration(solver, speed, span, train_length)
    steps = duration / time_step if time_step > 0 else math.inf
    max_steps = int(getattr(solver, "max_steps", DEFAULT_MAX_STEPS))
    max_memory = float(getattr(solver, "max_memory", DEFAULT_MAX_MEMORY))
    size = (steps + 1) * values_per_step * BYTES_PER_VALUE
    if not math.isfinite(steps) or steps > max_steps or size > max_memory:
        over = []
        if not math.isfinite(steps) or steps > max_steps:
            minutes = steps * STEP_COST / 60
            over.append(
                f"more than solver.max_steps = {max_steps:.3g} steps (at "
                f"~{STEP_COST * 1e6:.0f} µs per step it would run for ~{minutes:.3g} min or "
                "longer)"
            )
        if not math.isfinite(size) or size > max_memory:
            over.append(
                f"~{_gb(size)} of results ({values_per_step} values per step, 8 bytes each), "
                f"more than solver.max_memory = {_gb(max_memory)}"
            )
        source = step_source() if callable(step_source) else step_source
        why = _duration_text(solver, speed, span, train_length)
        raise ModelError(
            f"the run is too large: {steps:.4g} steps of {source} over "
            f"{format_value(duration, 's')} ({why}); that is {' and '.join(over)}. Use a "
            "larger solver.time_step, a higher speed, a shorter solver.after_exit or "
            "solver.duration, a shorter bridge.span, or raise solver.max_steps / "
            "solver.max_memory (e.g. '8 GB') if the machine has the time and memory",
            title="run too large",
        )


def check_extent(scenario, interval: tuple[float, float], last_wheel: float) -> None:
    """Before building rails or a track over the run (``interval``, s): the sampled random
    profile within ``solver.max_memory`` and the track within ``MAX_TRACK_LENGTH``; and, with
    a given ``solver.time_step``, the number of steps (:func:`check_steps`, counting only the
    values known before assembly)."""
    solver, speed = scenario.solver, scenario.speed
    span = 0.0 if scenario.bridge is None else float(scenario.bridge.span)
    length = speed * (interval[1] - interval[0]) + last_wheel + span
    if solver.time_step is not None:
        stations = len(scenario.stations()) if scenario.bridge is not None else 0
        check_steps(solver, speed=speed, span=span, train_length=last_wheel,
                    time_step=solver.time_step,
                    step_source=f"solver.time_step = {format_value(solver.time_step, 's')}",
                    values_per_step=4 * stations + 3 * len(scenario.train))  # fmt: skip
    spec = scenario.irregularity
    if spec is not None and spec.psd is not None:
        spacing = spec.sample_spacing or spec.wavelength_min / 20
        samples = length / spacing
        size = samples * PROFILE_BYTES_PER_SAMPLE * len(spec.components)
        max_memory = float(solver.max_memory)
        if not math.isfinite(size) or size > max_memory:
            field = "sample_spacing" if spec.sample_spacing else "wavelength_min"
            why = _duration_text(solver, speed, span, last_wheel)
            raise ModelError(
                f"irregularity.{field}: the random profile would be sampled at {samples:.4g} "
                f"points (every {format_value(spacing, 'm')} over {format_value(length, 'm')} "
                f"of track: {why}), ~{_gb(size)}, more than solver.max_memory = "
                f"{_gb(max_memory)}; use a longer irregularity.{field}, a shorter run or "
                "raise solver.max_memory",
                title="run too large",
            )
    if scenario.track is not None and scenario.track.flexible_length is not None:
        length = min(length, span + 2 * float(scenario.track.flexible_length))
    if scenario.track is not None and length > MAX_TRACK_LENGTH:
        why = _duration_text(solver, speed, span, last_wheel)
        raise ModelError(
            f"track: the track model would cover {format_value(length, 'm')} ({why}); at most "
            f"{format_value(MAX_TRACK_LENGTH, 'm')} is supported. Set track.flexible_length "
            "(flexible track only that far before and after the deck), or shorten "
            "solver.after_exit, solver.duration or solver.approach",
            title="run too large",
        )


def values_per_step(system) -> int:
    """Recorded values per step of an assembled system (module docstring)."""
    n_v, n_w, n_e = len(system.vehicle_dofs), len(system.wheel_names), len(system.element_names)
    rails = len(system.rail_stations) if system.track is not None else 0
    return (1 + 3 * system.n_modes + 3 * n_v + 4 * n_w + 4 * n_e + 8 * len(system.stations)
            + 9 * rails + 12 * system.rail.size)  # fmt: skip
