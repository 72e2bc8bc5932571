"""Compiled kernel of batched moving-force sweeps: Newmark/HHT-α on independent modal equations
with the sweep's summary maxima taken on the fly (no histories kept). Its own file: numba's
cache is keyed on the file of the compiled function."""

from __future__ import annotations

from functools import cache

import numpy as np

from .._jit import jitable

STATION_BLOCK = 256
"""Steps whose modal states (q, f, q̈) are kept and folded into the station maxima together
(:func:`fold_stations`)."""
ANCHOR_STEPS = 64
"""Steps between exact evaluations of the sine phasors sin, cos(k_j v t) (rotated in between:
the rotation's round-off, ~1e-16 a step, stays below ~1e-14)."""


def modal_batch_maxima(inputs, maxima):
    """Advance each run s from rest for ``n_steps[s]`` steps of ``time_step[s]`` from
    ``start_time[s]`` (t_k = t_0 + k h, the grid of the one-speed run) and keep, per station
    i, ``deflection[s, i] = max_t −w``, ``static[s, i] = max_t −w_static`` and
    ``acceleration[s, i] = max_t |a|`` with w = shapes·q, w_static = −shapes·(force/ω²) and
    a = acceleration_shapes·q̈ (``inputs``: :class:`railvib.contracts.BatchInputs`,
    ``maxima``: :class:`railvib.contracts.BatchMaxima`).

    The load rows of the residual, f_j(t_k) = Σ_w P_w φ_j(x_w(t_k)), are ``force[s, k, j]``
    or, with ``inputs.sine_forcing``, evaluated here from the closed form
    φ_j = (a_j + y_w b_j) sin(k_j x) for the wheels on the deck, x_first ≤ x_w ≤ x_last with
    x_w = v t_k − d_w (the test of the one-speed forcing). By increasing d_w those wheels are
    one run order[lo:hi] that only moves forward in time (:func:`wheel_window`, updated only
    at the steps where it changes, :func:`next_window_change`), so

        f_j = sin(k_j v t) Σ_run P a cos(k_j d) − cos(k_j v t) Σ_run P a sin(k_j d)

    with the sums rebuilt when the run changes and the phasor (sin, cos)(k_j v t) evaluated
    exactly every ``ANCHOR_STEPS`` steps and rotated by k_j v h in between. The update is that
    of railvib._kernels.advance_block without coupled wheels, term for term, so the maxima
    equal those of one-speed runs to round-off. The station values and their maxima are
    taken ``STATION_BLOCK`` steps at a time from the modal states kept for them
    (:func:`fold_stations`: the same sums and maxima in the same order as step by step,
    vectorised over the steps). Helpers get arrays, not the inputs tuple, and the per-step
    work is written out in the loop: each helper call costs ~10 ns a step, so helpers run
    only at window changes and once per block.
    """
    damping, stiffness, diagonal = inputs.damping, inputs.stiffness, inputs.diagonal
    h, alpha, n_steps, start = inputs.time_step, inputs.alpha, inputs.n_steps, inputs.start_time
    shapes, acceleration_shapes = inputs.shapes, inputs.acceleration_shapes
    deflection, static, acceleration = maxima.deflection, maxima.static, maxima.acceleration
    sine_forcing, force, wave_numbers = inputs.sine_forcing, inputs.force, inputs.wave_numbers
    distance, extent = inputs.wheel_distance, inputs.deck_extent
    beta, gamma = (1 - alpha) ** 2 / 4, 0.5 - alpha
    n, n_stations = damping.shape[0], shapes.shape[0]
    y, yd, ydd, r_int, f = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
    kept_y, kept_f = np.empty((n, STATION_BLOCK)), np.empty((n, STATION_BLOCK))
    kept_a, work = np.empty((n, STATION_BLOCK)), np.empty((3, STATION_BLOCK))
    kept = 0  # steps kept for the next fold
    order, cos_part, sin_part = wheel_tables(inputs)
    sine, cosine, rotate_sin, rotate_cos = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
    sum_cos, sum_sin = np.zeros(n), np.zeros(n)
    for s in range(h.shape[0]):
        hs, v, t0 = h[s], inputs.speed[s], start[s]
        lo = hi = 0  # wheels order[lo:hi] on the deck
        change, anchored = 0, 0  # next step the run changes; last exact phasor
        for j in range(wave_numbers.shape[0]):  # none without sine forcing
            rotate_sin[j] = np.sin(wave_numbers[j] * (v * hs))
            rotate_cos[j] = np.cos(wave_numbers[j] * (v * hs))
        for k in range(n_steps[s] + 1):
            if not sine_forcing:
                for j in range(n):
                    f[j] = force[s, k, j]
            elif k == change:
                lo, hi = wheel_window(t0 + hs * k, v, lo, hi, distance, order, extent)
                change = next_window_change(t0, hs, v, k, lo, hi, distance, order, extent)
                for j in range(n):
                    sum_cos[j] = sum_sin[j] = 0.0
                for i in range(lo, hi):
                    for j in range(n):
                        sum_cos[j] += cos_part[i, j]
                        sum_sin[j] += sin_part[i, j]
                anchored = k - ANCHOR_STEPS
            if sine_forcing and lo == hi:
                for j in range(n):
                    f[j] = 0.0
            elif sine_forcing:
                if k - anchored >= ANCHOR_STEPS:
                    for j in range(n):
                        phase = wave_numbers[j] * (v * (t0 + hs * k))
                        sine[j], cosine[j] = np.sin(phase), np.cos(phase)
                    anchored = k
                else:
                    for j in range(n):
                        last_sin, last_cos = sine[j], cosine[j]
                        sine[j] = last_sin * rotate_cos[j] + last_cos * rotate_sin[j]
                        cosine[j] = last_cos * rotate_cos[j] - last_sin * rotate_sin[j]
                for j in range(n):
                    f[j] = sine[j] * sum_cos[j] - cosine[j] * sum_sin[j]
            if k == 0:
                for j in range(n):
                    y[j] = yd[j] = ydd[j] = 0.0
                    r_int[j] = stiffness[j] * y[j] + f[j]
                for i in range(n_stations):
                    deflection[s, i] = static[s, i] = acceleration[s, i] = -np.inf
            else:
                for j in range(n):
                    y_pred = y[j] + hs * yd[j] + hs * hs * (0.5 - beta) * ydd[j]
                    yd_pred = yd[j] + hs * (1 - gamma) * ydd[j]
                    res = damping[j] * yd_pred + stiffness[j] * y_pred + f[j]
                    a = (alpha * r_int[j] - (1 + alpha) * res) / diagonal[s, j]
                    y[j] = y_pred + beta * hs * hs * a
                    yd[j] = yd_pred + gamma * hs * a
                    ydd[j] = a
                    if alpha != 0.0:
                        r_int[j] = damping[j] * yd[j] + stiffness[j] * y[j] + f[j]
            for j in range(n):
                kept_y[j, kept] = y[j]
                kept_f[j, kept] = f[j]
                kept_a[j, kept] = ydd[j]
            kept += 1
            if kept == STATION_BLOCK or k == n_steps[s]:
                fold_stations(kept, kept_y, kept_f, kept_a, stiffness, shapes,
                              acceleration_shapes, work, deflection[s], static[s],
                              acceleration[s])
                kept = 0


@jitable
def fold_stations(m, kept_y, kept_f, kept_a, stiffness, shapes, acceleration_shapes, work,
                  deflection, static, acceleration):
    """Fold the ``m`` kept steps (columns of ``kept_y``, ``kept_f``, ``kept_a``: q, f, q̈ by
    mode) into the station maxima: per station i, w = Σ_j q_j φ_ij, w_static =
    Σ_j (−f_j/ω_j²) φ_ij and a = Σ_j q̈_j ψ_ij are summed in mode order for each step
    (the loops over the steps vectorise; no step's sum is reassociated), then
    max(−w), max(−w_static), max|a| taken over the steps in step order: bit for bit the
    values of folding every step as it is taken. ``kept_f`` is overwritten; ``work`` is
    (3, ≥ m) scratch."""
    n = kept_y.shape[0]
    for j in range(n):
        k_j = stiffness[j]
        for k in range(m):
            kept_f[j, k] = -kept_f[j, k] / k_j  # now w_static's modal part
    for i in range(shapes.shape[0]):
        for k in range(m):
            work[0, k] = work[1, k] = work[2, k] = 0.0
        for j in range(n):
            phi, psi = shapes[i, j], acceleration_shapes[i, j]
            for k in range(m):
                work[0, k] += kept_y[j, k] * phi
                work[1, k] += kept_f[j, k] * phi
                work[2, k] += kept_a[j, k] * psi
        d, st, a = deflection[i], static[i], acceleration[i]
        for k in range(m):
            d = max(d, -work[0, k])
            st = max(st, -work[1, k])
            a = max(a, abs(work[2, k]))
        deflection[i], static[i], acceleration[i] = d, st, a


@jitable
def wheel_tables(inputs):
    """(order, P_w (a_j + y_w b_j) cos(k_j d_w), P_w (a_j + y_w b_j) sin(k_j d_w)): the wheels
    by increasing distance d_w (stable), and their load on sine mode j split as
    sin(k(vt − d)) = sin(kvt) cos(kd) − cos(kvt) sin(kd). Empty tables without sine forcing."""
    order = np.argsort(inputs.wheel_distance, kind="mergesort")
    n_wheels = order.shape[0] if inputs.sine_forcing else 0
    n = inputs.wave_numbers.shape[0]
    cos_part, sin_part = np.zeros((n_wheels, n)), np.zeros((n_wheels, n))
    for i in range(n_wheels):
        w = order[i]
        d, load, lateral = inputs.wheel_distance[w], inputs.wheel_load[w], inputs.wheel_lateral[w]
        for j in range(n):
            weight = (inputs.amplitudes[j] + lateral * inputs.per_lateral[j]) * load
            cos_part[i, j] = weight * np.cos(inputs.wave_numbers[j] * d)
            sin_part[i, j] = weight * np.sin(inputs.wave_numbers[j] * d)
    return order, cos_part, sin_part


@jitable
def _entered(t: float, v: float, d: float, extent) -> bool:
    return v * t - d >= extent[0]


@jitable
def _left(t: float, v: float, d: float, extent) -> bool:
    return v * t - d > extent[1]


@jitable
def wheel_window(t: float, v: float, lo: int, hi: int, distance, order, extent):
    """(lo, hi) at time t, from those of an earlier time: the wheels order[lo:hi] have
    x_first ≤ v t − d ≤ x_last (``extent``)."""
    while hi < order.shape[0] and _entered(t, v, distance[order[hi]], extent):
        hi += 1
    while lo < hi and _left(t, v, distance[order[lo]], extent):
        lo += 1
    return lo, hi


@jitable
def next_window_change(t0: float, h: float, v: float, k: int, lo: int, hi: int, distance,
                       order, extent) -> int:  # fmt: skip
    """The first step after ``k`` at which wheel order[hi] enters or order[lo] leaves the deck
    (t = t0 + step h; a step past any run when neither will): estimated from the closed form,
    then set by the exact tests of :func:`wheel_window`, which are monotone in time."""
    out = np.iinfo(np.int64).max
    if hi < order.shape[0]:
        d = distance[order[hi]]
        out = min(out, _first_step(t0, h, v, d, extent, k, True))
    if lo < hi:
        d = distance[order[lo]]
        out = min(out, _first_step(t0, h, v, d, extent, k, False))
    return out


@jitable
def _first_step(t0: float, h: float, v: float, d: float, extent, k: int, entry: bool) -> int:
    """The first step after ``k`` at which the wheel at ``d`` has entered (``entry``) or left
    the deck."""
    bound = extent[0] if entry else extent[1]
    guess = max(k + 1, int(np.floor(((d + bound) / v - t0) / h)))
    step = guess
    while step > k + 1 and _crossed(t0 + h * (step - 1), v, d, extent, entry):
        step -= 1
    while not _crossed(t0 + h * step, v, d, extent, entry):
        step += 1
    return step


@jitable
def _crossed(t: float, v: float, d: float, extent, entry: bool) -> bool:
    return _entered(t, v, d, extent) if entry else _left(t, v, d, extent)


@cache
def compiled_modal_batch_maxima():
    """``modal_batch_maxima`` compiled by numba (on first use; cached on disk), releasing the
    GIL while it runs (``nogil``: chunks of speeds on threads run side by side)."""
    import numba

    from .._jit import register

    register()
    return numba.njit(cache=True, error_model="numpy", nogil=True)(modal_batch_maxima)
