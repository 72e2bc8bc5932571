"""Numerical kernels of the coupled system: pure array functions.

They run as plain NumPy (the reference path) and compiled by numba (the default path of the
integrator): one source, two executions. Their inputs and outputs are the named containers of
:mod:`railvib.contracts`; force laws are called through :mod:`railvib.laws.dispatch`.

* :func:`coupled_residual` -- R(y, ẏ, ÿ, t), see :mod:`railvib.assembly.system`;
* :func:`railvib._effective_solve.effective_solve` -- S d = b by elimination + Woodbury, see
  :mod:`railvib.solvers.effective_operator` (its factors once per step: ``solve_factors``);
* :func:`railvib._wheel_shapes.wheel_shapes` -- the mode shapes at the wheels in the step loop
  (sines, Hermite elements);
* :func:`advance_block` -- HHT-α / Newmark steps over a block, see :mod:`railvib.solvers.newmark`.

numba's on-disk cache is keyed on the file of the compiled function only; :func:`_compiled`
therefore keeps the cache in a folder named by a digest of every kernel source (this file, the
contracts and the force laws), so that a change to any of them recompiles.
"""

from __future__ import annotations

from functools import cache

import numpy as np

from ._effective_solve import dot, effective_solve, solution, solve_factors
from ._jit import jitable
from ._unmanaged import unmanaged
from ._wheel_shapes import shape_table, wheel_shapes
from .contracts import TABULATED, step_scratch
from .laws.dispatch import law_force, law_update, tangential_force

MAX_CONTACT_ITERATIONS = 50


@jitable
def coupled_residual(y, yd, ydd, shapes, k, inputs, rc, work, out):
    """Write into ``out`` the reduced residual R and into ``work`` the full vehicle motion, the
    contact forces N (compression positive) and the force elements' deflections and forces.

    Step ``k`` of the ``inputs`` (:class:`~railvib.contracts.StepInputs`) is used, with the mode
    shapes at the wheels ``shapes`` (3, W, n) of that step; ``rc`` is the
    :class:`~railvib.contracts.ResidualConstants`. A rigid wheel's DOF follows the rail (its
    contact force is what its equation of motion needs); a contact-law wheel is a link to the
    rail under it with gap δ = z_w − z_rail − r and N = −F(δ, δ̇); a force element is a link
    between vehicle points with δ = rows·u, adding rows·F to the vehicle equations (a law with
    a state starts from ``work.law_state`` and leaves its new state in ``work.law_trial``). A
    tangential wheel–rail link (docs/theory/lateral.md) computes the creepages of its wheel from
    the vehicle motion, the lateral shift over its rail (deck lateral shapes and rail alignment:
    the rolling-radius difference), the rail material's lateral velocity (the deck's) and the
    track curvature, its creep forces from its tangential law at the wheel's normal
    force, the gravitational and flange forces from the shift, and loads the vehicle through its
    rows and the deck through the lateral shapes. Prescribed vehicle loads (curves) enter the
    vehicle equations. Written as loops: the arrays are small and this runs compiled once per
    step.
    """
    profile = inputs.profile
    n, v = rc.n_modes, rc.speed
    u, ud, udd, force = work.u, work.ud, work.udd, work.contact_force
    u[:], ud[:], udd[:] = 0.0, 0.0, 0.0
    for i in range(rc.free.size):
        u[rc.free[i]], ud[rc.free[i]], udd[rc.free[i]] = y[n + i], yd[n + i], ydd[n + i]
    for i in range(rc.rigid_wheel.size):
        w, d = rc.rigid_wheel[i], rc.rigid_dof[i]
        if n > 32:
            s0, s1, s2 = shapes[0, w], shapes[1, w], shapes[2, w]
            z, s1y = dot(s0, y), dot(s1, y)
            zd = dot(s0, yd) + v * s1y
            zdd = dot(s0, ydd) + 2 * v * dot(s1, yd) + v * v * dot(s2, y)
        else:  # one pass over the few modes
            z = zd = zdd = 0.0
            for j in range(n):
                z += shapes[0, w, j] * y[j]
                zd += shapes[0, w, j] * yd[j] + v * shapes[1, w, j] * y[j]
                zdd += (shapes[0, w, j] * ydd[j] + 2 * v * shapes[1, w, j] * yd[j]
                        + v * v * shapes[2, w, j] * y[j])  # fmt: skip
        u[d], ud[d], udd[d] = (
            z + profile[k, 0, w],
            zd + v * profile[k, 1, w],
            zdd + v * v * profile[k, 2, w],
        )
    work.element_load[:] = 0.0
    for e in range(rc.element_law.size):
        delta = rate = 0.0
        for a in range(rc.element_start[e], rc.element_start[e + 1]):
            delta += rc.element_value[a] * u[rc.element_column[a]]
            rate += rc.element_value[a] * ud[rc.element_column[a]]
        f = law_update(rc.element_law[e], rc.element_parameters, e, delta, rate,
                       work.law_state, work.law_trial, rc.time_step)  # fmt: skip
        work.element_deflection[e], work.element_force[e] = delta, f
        for a in range(rc.element_start[e], rc.element_start[e + 1]):
            work.element_load[rc.element_column[a]] += rc.element_value[a] * f
    force[:] = rc.wheel_load
    for i in range(rc.rigid_wheel.size):  # the rigid wheel's own equation gives its contact force
        d = rc.rigid_dof[i]
        force[rc.rigid_wheel[i]] = (work.element_load[d] - rc.gravity[d]
                                    - inputs.vehicle_load[k, d]
                                    + _vehicle_row(rc, d, u, ud, udd))  # fmt: skip
    for i in range(rc.contact_wheel.size):
        w, d = rc.contact_wheel[i], rc.contact_dof[i]
        gap = u[d] - profile[k, 0, w] - dot(shapes[0, w], y)
        rate = ud[d] - v * profile[k, 1, w] - dot(shapes[0, w], yd) - v * dot(shapes[1, w], y)
        work.contact_gap[w], work.contact_rate[w] = gap, rate
        force[w] = -law_force(rc.contact_law[i], rc.contact_parameters, i, gap, rate)
    if rc.rail_wheel.size:  # (a call passes the contracts by value: skip it when empty)
        _rail_links(y, yd, u, ud, k, inputs, rc, work)
    lateral = inputs.lateral_shapes
    for j in range(n):
        out[j] = (ydd[j] + rc.bridge_damping[j] * yd[j] + rc.bridge_stiffness[j] * y[j]
                  - inputs.modal_load[k, j])  # fmt: skip
    for w in range(force.size):  # + Φ_Wᵀ N, wheel by wheel (zero rows: wheels off the deck)
        f = force[w]
        if f != 0.0:
            for j in range(n):
                out[j] += shapes[0, w, j] * f
    if rc.lateral_modes:
        for c in range(rc.rail_wheel.size):
            w, f = rc.rail_wheel[c], work.rail_force[c, 1]
            for j in range(n):
                out[j] += lateral[k, 0, w, j] * f
    for i in range(rc.free.size):
        d = rc.free[i]
        out[n + i] = (work.element_load[d] - rc.gravity[d] - inputs.vehicle_load[k, d]
                      + _vehicle_row(rc, d, u, ud, udd))  # fmt: skip
    for i in range(rc.contact_wheel.size):
        d = rc.contact_dof[i]
        for m in range(rc.free.size):
            if rc.free[m] == d:
                out[n + m] -= force[rc.contact_wheel[i]]


@jitable(inline="always")
def _vehicle_row(rc, d, u, ud, udd):
    """Row d of M ü + C u̇ + K u, over the row's non-zero entries."""
    total = 0.0
    for a in range(rc.vehicle_start[d], rc.vehicle_start[d + 1]):
        j = rc.vehicle_column[a]
        total += (rc.vehicle_mass[a] * udd[j] + rc.vehicle_damping[a] * ud[j]
                  + rc.vehicle_stiffness[a] * u[j])  # fmt: skip
    return total


@jitable
def _rail_links(y, yd, u, ud, k, inputs, rc, work):
    """The tangential wheel–rail links (see :func:`coupled_residual`): creepages, creep forces
    at the wheels' normal forces, gravitational and flange forces; their load on the vehicle is
    subtracted from ``work.element_load``."""
    n, v, n_vehicle = rc.n_modes, rc.speed, rc.gravity.size
    lateral, profile = inputs.lateral_shapes, inputs.lateral_profile
    for c in range(rc.rail_wheel.size):
        w, side = rc.rail_wheel[c], rc.rail_side[c]
        # the rail's lateral position under the wheel and its rate along the moving contact
        # (the flange's δ̇), and the rail material's own velocity (the creepage's)
        track, track_rate, material = profile[k, 0, w], v * profile[k, 1, w], 0.0
        if rc.lateral_modes:
            for j in range(n):
                track += lateral[k, 0, w, j] * y[j]
                material += lateral[k, 0, w, j] * yd[j]
                track_rate += lateral[k, 0, w, j] * yd[j] + v * lateral[k, 1, w, j] * y[j]
        shift, shift_rate = -track, -track_rate
        for j in range(n_vehicle):
            shift += rc.rail_rows[c, 1, j] * u[j]
            shift_rate += rc.rail_rows[c, 1, j] * ud[j]
        kappa = inputs.track_curvature[k, w]
        for m in range(3):
            xi = (rc.rail_creepage_offset[c, m] + rc.rail_track_gain[c, m, 0] * shift
                  + rc.rail_track_gain[c, m, 1] * material / v
                  + rc.rail_track_gain[c, m, 2] * kappa)  # fmt: skip
            for j in range(n_vehicle):
                xi += rc.rail_rows[c, m, j] * ud[j] / v + rc.rail_creep_rows[c, m, j] * u[j]
            work.rail_creepage[c, m] = xi
        normal = work.contact_force[w]
        fx, fy, mz = tangential_force(rc.rail_law[c], rc.rail_parameters, c,
                                      work.rail_creepage[c, 0], work.rail_creepage[c, 1],
                                      work.rail_creepage[c, 2], normal)  # fmt: skip
        if normal > 0.0:
            fy -= normal * rc.rail_gravity[c] * shift
        flange = 0.0
        if rc.flange_law[c] >= 0:
            flange = law_force(rc.flange_law[c], rc.flange_parameters, c, side * shift,
                               side * shift_rate)  # fmt: skip
        fy -= side * flange
        work.rail_force[c, 0], work.rail_force[c, 1], work.rail_force[c, 2] = fx, fy, mz
        work.rail_shift[c], work.flange_force[c] = shift, flange
        for j in range(n_vehicle):
            work.element_load[j] -= (rc.rail_rows[c, 0, j] * fx + rc.rail_rows[c, 1, j] * fy
                                     + rc.rail_rows[c, 2, j] * mz)  # fmt: skip


@jitable(inline="always")
def _step_shapes(k, inputs, v, ws, out):
    """φ, φ', φ'' (3, W, n) at the wheels at step k: tabulated in ``inputs`` or evaluated
    into ``out``."""
    if ws.kind == TABULATED:
        return inputs.shapes[k]
    wheel_shapes(inputs.time[k], v, ws, out)
    return out


@jitable
def _law_iterations(state, res, rhs, a, zero, shapes, k, inputs, h, alpha, beta, gamma,
                    tolerance, rc, sc, work, scratch):  # fmt: skip
    """Modified Newton on g(a) = R(y, ẏ, a) + α(R_int(y, ẏ) − R_int,n) with the operator S of
    the laws' reference tangents; True when |g| ≤ tolerance. Updates y, ẏ, ÿ."""
    y, yd, ydd = state.y, state.yd, state.ydd
    size = y.size
    for _ in range(MAX_CONTACT_ITERATIONS):
        coupled_residual(y, yd, ydd, shapes, k, inputs, rc, work, res)
        if alpha != 0.0:
            coupled_residual(y, yd, zero, shapes, k, inputs, rc, work, rhs)
            for i in range(size):
                res[i] += alpha * (rhs[i] - state.r_int[i])
        if np.max(np.abs(res)) <= tolerance:
            return True
        for i in range(size):
            rhs[i] = -res[i]
        effective_solve(rhs, shapes, sc, scratch, a)
        for i in range(size):
            y[i] += beta * h * h * a[i]
            yd[i] += gamma * h * a[i]
            ydd[i] += a[i]
    return False


@jitable(inline="always")
def _fold_maxima(y, ydd, shapes, work, maxima, q_static):
    """Fold the accepted step into ``maxima`` (:class:`~railvib.contracts.RunMaxima`);
    ``q_static``: (n,) scratch."""
    n = maxima.station_shapes.shape[1]
    for j in range(n):
        total = 0.0
        for wheel in range(maxima.static_modal.shape[0]):
            total += shapes[0, wheel, j] * maxima.static_modal[wheel, j]
        q_static[j] = total
    for i in range(maxima.station_shapes.shape[0]):
        w = w_static = acc = 0.0
        for j in range(n):
            w += y[j] * maxima.station_shapes[i, j]
            w_static += q_static[j] * maxima.station_shapes[i, j]
            acc += ydd[j] * maxima.acceleration_shapes[i, j]
        maxima.deflection[i] = max(maxima.deflection[i], -w)
        maxima.static[i] = max(maxima.static[i], -w_static)
        maxima.acceleration[i] = max(maxima.acceleration[i], abs(acc))
    for d in range(maxima.vehicle_acceleration.size):
        maxima.vehicle_acceleration[d] = max(maxima.vehicle_acceleration[d], abs(work.udd[d]))
    for w in range(maxima.min_contact_force.size):
        maxima.min_contact_force[w] = min(maxima.min_contact_force[w], work.contact_force[w])
        maxima.max_contact_force[w] = max(maxima.max_contact_force[w], work.contact_force[w])


def advance_block(state, inputs, h, alpha, rc, sc, ws, work, outputs, maxima):
    """Advance K = len(inputs.time) steps from ``state`` (updated in place); write step k into
    ``outputs[...][k]`` (none when ``outputs`` have no rows) and fold it into ``maxima``
    (:class:`~railvib.contracts.RunMaxima`; none when empty).

    ``inputs`` hold the wheel points at the end of each step, the mode shapes there coming from
    ``ws`` (:class:`~railvib.contracts.WheelShapes`); the laws' states in ``work.law_state``
    are committed at the end of each step. Returns −1 when all steps are done, the index k of
    the first step with a non-finite acceleration (left in ``work.udd`` and, when recording,
    ``outputs.acceleration[k]``), or −2 − k when the law iterations of step k did not converge.
    """
    # the arguments' arrays, not reference-counted in the calls below (they live in the
    # caller's tuples for the whole call; see railvib._unmanaged)
    state, inputs, work = unmanaged(state), unmanaged(inputs), unmanaged(work)
    rc, sc, ws = unmanaged(rc), unmanaged(sc), unmanaged(ws)
    beta, gamma = (1 - alpha) ** 2 / 4, 0.5 - alpha
    tolerance = 1e-9
    for value in rc.gravity:
        tolerance = max(tolerance, 1e-9 * (1.0 + abs(value)))
    for value in rc.wheel_load:
        tolerance = max(tolerance, 1e-9 * (1.0 + abs(value)))
    y, yd, ydd, r_int = state.y, state.yd, state.ydd, state.r_int
    size = y.size
    zero, res, rhs, a = np.zeros(size), np.empty(size), np.empty(size), np.empty(size)
    y_pred, yd_pred, q_static = np.empty(size), np.empty(size), np.empty(rc.n_modes)
    recording = outputs.displacement.shape[0] > 0
    scratch = step_scratch(rc.wheel_load.size, rc.n_modes)
    for k in range(inputs.time.size):
        shapes = _step_shapes(k, inputs, rc.speed, ws, scratch.shapes)
        solve_factors(shapes, sc, scratch)
        for i in range(size):
            y_pred[i] = y[i] + h * yd[i] + h * h * (0.5 - beta) * ydd[i]
            yd_pred[i] = yd[i] + h * (1 - gamma) * ydd[i]
        coupled_residual(y_pred, yd_pred, zero, shapes, k, inputs, rc, work, res)
        for i in range(size):
            rhs[i] = alpha * r_int[i] - (1 + alpha) * res[i]
        effective_solve(rhs, shapes, sc, scratch, a)
        for i in range(size):
            if not np.isfinite(a[i]):
                if recording:
                    outputs.acceleration[k] = a
                return k
            y[i] = y_pred[i] + beta * h * h * a[i]
            yd[i] = yd_pred[i] + gamma * h * a[i]
            ydd[i] = a[i]
        # nonlinear laws: modified Newton with the operator of their reference tangents;
        # linear models are exact after one solve.
        if rc.nonlinear and not _law_iterations(
            state, res, rhs, a, zero, shapes, k, inputs, h, alpha, beta, gamma, tolerance, rc,
            sc, work, scratch,
        ):  # fmt: skip
            return -2 - k
        if not rc.nonlinear or alpha != 0.0:  # (else the iterations' last evaluation was here)
            coupled_residual(y, yd, ydd, shapes, k, inputs, rc, work, res)
        if recording:
            outputs.displacement[k], outputs.velocity[k], outputs.acceleration[k] = y, yd, ydd
            outputs.vehicle_displacement[k] = work.u
            outputs.vehicle_velocity[k] = work.ud
            outputs.vehicle_acceleration[k] = work.udd
            outputs.contact_force[k] = work.contact_force
            outputs.element_force[k] = work.element_force
            outputs.element_deflection[k] = work.element_deflection
            outputs.rail_force[k] = work.rail_force
            outputs.rail_creepage[k] = work.rail_creepage
            outputs.rail_shift[k] = work.rail_shift
            outputs.flange_force[k] = work.flange_force
        if maxima.station_shapes.shape[0] or maxima.min_contact_force.size:
            _fold_maxima(y, ydd, shapes, work, maxima, q_static)
        if alpha != 0.0:
            coupled_residual(y, yd, zero, shapes, k, inputs, rc, work, r_int)
        work.law_state[:, :] = work.law_trial  # the step is accepted: commit the law states
    return -1


def _kernel_sources_digest() -> str:
    """SHA-256 (16 hex digits) of the sources every compiled kernel is built from."""
    import hashlib
    from pathlib import Path

    here = Path(__file__).parent
    files = [Path(__file__), here / "_effective_solve.py", here / "_wheel_shapes.py",
             here / "contracts.py",
             here / "_jit.py", here / "_unmanaged.py", *sorted((here / "laws").glob("*.py"))]
    digest = hashlib.sha256()
    for path in files:
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def _cache_folder():
    """The folder of numba's cache of the kernels: ``railvib/__pycache__/numba-<digest>``, or
    ``~/.cache/railvib/numba-<digest>`` where the package folder is read-only; a
    ``NUMBA_CACHE_DIR`` set by the user is left as it is (None is returned)."""
    import os
    from pathlib import Path

    if os.environ.get("NUMBA_CACHE_DIR"):
        return None
    name = f"numba-{_kernel_sources_digest()}"
    folder = Path(__file__).parent / "__pycache__" / name
    try:
        folder.mkdir(parents=True, exist_ok=True)
        (folder / ".writable").touch()
    except OSError:
        folder = Path.home() / ".cache" / "railvib" / name
        folder.mkdir(parents=True, exist_ok=True)
    return folder


def cache_is_cold(function=None) -> bool:
    """True when numba's on-disk cache holds no compiled ``function`` (default:
    :func:`advance_block`, the time-stepping kernel) yet: its first use compiles it (25 s to
    2 min). Looks for the cache's index files (``_kernels.<name>-*.nbi``)."""
    import os
    from pathlib import Path

    name = (function or advance_block).__name__
    folder = _cache_folder() or Path(os.environ["NUMBA_CACHE_DIR"])
    return next(folder.rglob(f"_kernels.{name}-*.nbi"), None) is None


def _compiled(function, **options):
    """``function`` compiled by numba, its cache in :func:`_cache_folder`, keyed on the kernel
    sources. numba reads the folder when the function is decorated, so the setting is restored
    at once. A cold cache is announced at INFO on the ``railvib`` logger (the compile itself
    happens on the first call)."""
    import logging
    import warnings

    import numba
    from numba.core.errors import NumbaIRAssumptionWarning

    from ._jit import register

    register()
    # numba's own pedantic check of its IR after inlining (``_vehicle_row``'s loop variable);
    # it says nothing about the user's model, so it is not shown to them
    warnings.filterwarnings("ignore", category=NumbaIRAssumptionWarning)
    if cache_is_cold(function):
        logging.getLogger("railvib").info(
            "compiling the %s kernel (first run only, ~30 s; `railvib compile` does it ahead)",
            function.__name__,
        )
    folder = _cache_folder()
    if folder is None:
        return numba.njit(cache=True, error_model="numpy", **options)(function)
    previous, numba.config.CACHE_DIR = numba.config.CACHE_DIR, str(folder)
    try:
        return numba.njit(cache=True, error_model="numpy", **options)(function)
    finally:
        numba.config.CACHE_DIR = previous


@cache
def compiled_residual():
    """``coupled_residual`` compiled, for single evaluations from Python."""
    return _compiled(coupled_residual)


@cache
def compiled_solve():
    """``solution`` compiled, for single solves from Python."""
    return _compiled(solution)


@cache
def compiled_shape_table():
    """``shape_table`` compiled (on first use; cached on disk)."""
    return _compiled(shape_table)


@cache
def compiled_advance_block():
    """``advance_block`` compiled (on first use; cached on disk), without the GIL: runs of
    independent speeds may step on threads side by side."""
    return _compiled(advance_block, nogil=True)
