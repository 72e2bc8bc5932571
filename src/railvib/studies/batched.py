"""Batched speed sweeps for moving forces on a modal bridge (the linear, time-invariant case).

With only moving forces, every mode is an independent scalar equation
``q̈_j + 2ζ_jω_j q̇_j + ω_j² q_j = −Σ_w P_w φ_j(v t − d_w)``, so all speeds of a sweep and all
modes advance together along one array axis. Each speed keeps exactly the time grid and step of
its own one-speed run (:func:`railvib.solvers.run_grid`, the grid ``StateStream`` steps on),
and the recursion is the same HHT-α/Newmark update in the same form as the general
integrator (railvib._kernels.advance_block with no coupled wheels), so a batched sweep equals
the one-by-one runs to round-off. Every speed is assembled by
:func:`railvib.assembly.build.assemble_speeds`: the speed-independent parts (train, tables,
modes, stations) once per case, the rest by the same code as :func:`railvib.assemble`
(speed-dependent terms such as the centrifugal loads of a curved deck included), and the
stations are read through the same ``structure.station_shapes``. The summary maxima are taken
on the fly in a compiled kernel (:mod:`railvib.studies._batch_kernel`), all speeds of a case in
one call; no histories are kept. What cannot be batched is named by :func:`batch_obstacle`,
and the sweep then runs one speed at a time (and says so).
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import xarray as xr

from ..assembly.build import assemble_speeds
from ..contracts import BatchInputs, BatchMaxima
from ..errors import ModelError
from ..results import bridge_coords
from ..scenario import Scenario
from ..solvers import EffectiveOperator, RunGrid, run_grid
from ._batch_kernel import compiled_modal_batch_maxima, modal_batch_maxima
from .fields import speeds_in_si

BATCH_SIZE = 32  # speeds advanced together with the numpy forcing
CHUNKS_PER_THREAD = 4  # chunks of speeds per thread


def batch_obstacle(scenario: Scenario) -> str | None:
    """Why the speeds of ``scenario`` cannot advance together (None when they can): vehicles
    with DOFs couple to the deck; a track's extent, and so its modes, depend on the speed."""
    coupled = sorted({vehicle.type for vehicle in scenario.train} - {"moving_force"})
    if coupled:
        return f"vehicles of type {', '.join(coupled)} have DOFs coupled to the structure"
    if scenario.track is not None:
        return "a track model's extent (and so its modes) depends on the speed"
    return None


def is_batchable(scenario: Scenario) -> bool:
    """True when every speed can advance together (:func:`batch_obstacle` is None)."""
    return batch_obstacle(scenario) is None


def _forcing(system, times: np.ndarray) -> np.ndarray:
    """Σ_w P_w φ(x_w(t)) − prescribed modal loads at each time (the load rows of the
    residual). Only the steps each wheel spends on the deck are evaluated."""
    h, start = times[1] - times[0], times[0]
    v, (x_first, x_last) = system.speed, system.structure.extent
    # step k has x = v (start + k h) − d; loaded for x_first ≤ x ≤ x_last (bounds widened by
    # one step and then tested exactly, so round-off cannot drop a step)
    first = np.floor(((system.wheel_distance + x_first) / v - start) / h).astype(int) - 1
    last = np.ceil(((system.wheel_distance + x_last) / v - start) / h).astype(int) + 1
    first, last = np.clip(first, 0, times.size - 1), np.clip(last, 0, times.size - 1)
    counts = np.maximum(last - first + 1, 0)
    wheels = np.repeat(np.arange(first.size), counts)
    starts = np.cumsum(counts) - counts  # where each wheel's steps begin in the flat list
    rows = np.repeat(first - starts, counts) + np.arange(counts.sum())
    x = v * times[rows] - system.wheel_distance[wheels]
    on = (x >= x_first) & (x <= x_last)
    rows, wheels, x = rows[on], wheels[on], x[on]
    lateral = system.wheel_lateral[wheels]
    weighted = system.bridge.displacement_shapes(x, lateral) * system.wheel_load[wheels, None]
    loads = np.stack(
        [np.bincount(rows, weights=column, minlength=times.size) for column in weighted.T], axis=1
    )
    x_all = v * times[:, None] - system.wheel_distance[None, :]
    return loads - system.modal_load(x_all) if system.bridge.radial_shapes else loads


def sine_forcing_applies(system) -> bool:
    """True when the load rows of ``system`` can be evaluated in the kernel from the closed-form
    sine shapes (no speed-dependent prescribed loads: no radial shapes)."""
    return system.bridge.sine is not None and system.bridge.radial_shapes is None


def batched_speed_summary(
    scenario: Scenario, speeds, cutoff_frequency: float | None = None,
    *, compiled: bool = True, closed_form: bool = True, threads: int = 1,
) -> xr.Dataset:  # fmt: skip
    """The sweep summary (``max_deflection``, ``dynamic_amplification``,
    ``max_deck_acceleration`` per speed and station) of all ``speeds`` (m/s, or strings with
    units) at once, without keeping histories; the same quantities as
    :func:`railvib.studies.sweep.case_summary` of one run per speed. The deck acceleration uses
    the modes up to ``cutoff_frequency`` (Hz). Sine-mode decks have their forcing evaluated in
    the kernel, all speeds in one call (``closed_form=False``: the numpy forcing, as for every
    other deck, in chunks of ``BATCH_SIZE`` speeds of similar run length). ``threads`` > 1
    advances chunks of the speeds side by side (the compiled kernel releases the GIL); every
    speed is advanced alone by the same code, so the results do not depend on it."""
    obstacle = batch_obstacle(scenario)
    if obstacle is not None:
        raise ModelError(f"this scenario cannot be batched over speed: {obstacle}")
    speeds = speeds_in_si(speeds)
    systems = assemble_speeds(scenario, speeds)
    grids = [run_grid(system) for system in systems]  # each speed's own run's grid
    base = systems[0]
    alpha = float(base.solver.hht_alpha)
    in_kernel = closed_form and sine_forcing_applies(base)
    shapes = base.structure.station_shapes(base.stations)
    n = base.n_modes
    keep = np.ones(n) if cutoff_frequency is None else base.bridge.frequencies <= cutoff_frequency
    sine = base.bridge.sine
    constants = base.residual_constants
    none = np.zeros(0)
    shared = dict(
        sine_forcing=in_kernel, wheel_distance=np.asarray(base.wheel_distance, dtype=float),
        wheel_load=np.asarray(base.wheel_load, dtype=float),
        wheel_lateral=np.asarray(base.wheel_lateral, dtype=float),
        deck_extent=np.asarray(base.structure.extent, dtype=float),
        wave_numbers=sine.wave_numbers if in_kernel else none,
        amplitudes=sine.amplitudes if in_kernel else none,
        per_lateral=sine.per_lateral if in_kernel else none,
        damping=constants.bridge_damping, stiffness=constants.bridge_stiffness,
        alpha=alpha, shapes=shapes, acceleration_shapes=shapes * keep,
    )  # fmt: skip
    diagonals = _diagonals(systems, grids, alpha)
    per_speed = dict(
        start_time=np.array([grid.start_time for grid in grids]),
        speed=np.array([system.speed for system in systems], dtype=float),
        diagonal=np.array([diagonals[grid.time_step] for grid in grids]),
        time_step=np.array([grid.time_step for grid in grids]),
        n_steps=np.array([grid.n_steps for grid in grids], dtype=np.int64),
    )  # fmt: skip
    maxima = BatchMaxima(*(np.empty((len(grids), shapes.shape[0])) for _ in range(3)))
    kernel = compiled_modal_batch_maxima() if compiled else modal_batch_maxima

    def advance(chunk: np.ndarray) -> None:
        """Advance the speeds ``chunk`` (indices) and write their rows of ``maxima``."""
        force = np.zeros((chunk.size, 0 if in_kernel else lengths[chunk].max(), n))
        if not in_kernel:
            for row, i in enumerate(chunk):
                force[row, : lengths[i]] = _forcing(systems[i], grids[i].times())
        part = BatchMaxima(*(np.empty((chunk.size, shapes.shape[0])) for _ in range(3)))
        kernel(BatchInputs(force=force, **{k: v[chunk] for k, v in per_speed.items()},
                           **shared), part)  # fmt: skip
        for whole, values in zip(maxima, part, strict=True):
            whole[chunk] = values

    lengths = per_speed["n_steps"] + 1
    # in the kernel: one call; numpy forcing: chunks of BATCH_SIZE, bounding the load array;
    # on threads: at least CHUNKS_PER_THREAD per thread, so threads that finish early take more
    count = 1 if in_kernel else -(-lengths.size // BATCH_SIZE)
    chunks = speed_chunks(lengths, max(count, CHUNKS_PER_THREAD * threads if threads > 1 else 1))
    if threads > 1 and len(chunks) > 1:
        with ThreadPoolExecutor(max_workers=threads) as pool:
            list(pool.map(advance, chunks))
    else:
        for chunk in chunks:
            advance(chunk)
    deflection, static, acceleration = maxima
    dims = ("speed", "station")
    stations = {k: v for k, v in bridge_coords(base).items() if v[0] == "station"}
    coords = {"speed": ("speed", np.asarray(speeds, dtype=float), {"units": "m/s"})} | stations
    return xr.Dataset(
        {
            "max_deflection": (dims, deflection, {"units": "m"}),
            "dynamic_amplification": (dims, deflection / static, {"units": "1"}),
            "max_deck_acceleration": (dims, acceleration, {"units": "m/s^2"}),
        },
        coords=coords,
    )


def speed_chunks(lengths: np.ndarray, count: int) -> list[np.ndarray]:
    """The speeds (indices into ``lengths``, their run lengths in steps) in ``count`` chunks
    (fewer if there are fewer speeds) of similar run length, longest first: little padding of
    the numpy forcing's load array, and threads that take chunks as they finish end
    together."""
    order = np.argsort(-lengths, kind="stable")
    return np.array_split(order, min(count, order.size))


def _diagonals(systems: list, grids: list[RunGrid], alpha: float) -> dict[float, np.ndarray]:
    """The effective operator's diagonal 1 + (1+α)(γh 2ζω + βh²ω²) for each time step h of
    ``grids`` (of the first of ``systems`` with it: moving forces have no vehicle DOFs, so it
    depends on h alone)."""
    out = {}
    for system, grid in zip(systems, grids, strict=True):
        h = grid.time_step
        if h not in out:
            beta, gamma = (1 - alpha) ** 2 / 4, 0.5 - alpha
            w_c, w_k = (1 + alpha) * gamma * h, (1 + alpha) * beta * h**2
            out[h] = EffectiveOperator(system, 1.0, w_c, w_k).diagonal
    return out
