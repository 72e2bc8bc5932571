"""The effective solve of the step kernel: S d = b by elimination and the Woodbury identity
(:mod:`railvib.solvers.effective_operator`), with what depends on the step's wheel shapes
alone factored once per step. Pure array functions, compiled with the other kernels
(:mod:`railvib._kernels`) or run as NumPy.
"""

from __future__ import annotations

import numpy as np

from ._jit import jitable


@jitable
def solve_factors(shapes, sc, scratch):
    """Write into ``scratch`` (:class:`~railvib.contracts.StepScratch`) the factors of the
    effective solve at the wheel shapes ``shapes`` (3, W, n) of :mod:`railvib.solvers.
    effective_operator` that change with the step only: the wheels on the deck (zero shape
    rows drop out of the r×r system, so its size r_on is the number of coupled wheels on the
    deck), D⁻¹U, Vᵀ = Z Ξ and the capacitance matrix I + Vᵀ D⁻¹ U. O(r_on² n) once per step;
    every solve of the step (predictor, law iterations) reuses them (``sc``:
    :class:`~railvib.contracts.SolveConstants`). A call, not inlined: inlined into
    :func:`railvib._kernels.advance_block` (numba 0.68) its results were wrong once two wheels
    were on the deck, while the same source called, or run as NumPy, was right
    (``tests/unit/test_integrator.py`` compares the two paths)."""
    n, speed, coupled, diagonal = sc.n_modes, sc.speed, sc.coupled, sc.diagonal
    r = coupled.size
    on = scratch.on
    n_on = 0
    for i in range(r):
        w = coupled[i]
        for j in range(n):
            if shapes[0, w, j] != 0.0 or shapes[1, w, j] != 0.0 or shapes[2, w, j] != 0.0:
                on[n_on] = i
                n_on += 1
                break
    scratch.count[0], scratch.count[1] = n_on, 0
    d_inv_u, vt = scratch.u[:n_on], scratch.v[:n_on]
    for p in range(n_on):
        w = coupled[on[p]]
        for j in range(n):
            d_inv_u[p, j] = shapes[0, w, j] / diagonal[j]
    vt[:, :] = 0.0
    for p in range(n_on):
        for c in range(n_on):
            w = coupled[on[c]]
            z0, z1, z2 = sc.z[on[p], on[c]], sc.z[on[p], r + on[c]], sc.z[on[p], 2 * r + on[c]]
            if z0 != 0.0 or z1 != 0.0 or z2 != 0.0:  # (else wheels of different vehicles)
                z1, z2 = z1 * speed, z2 * speed**2
                for j in range(n):
                    vt[p, j] += (z0 * shapes[0, w, j] + z1 * shapes[1, w, j]
                                 + z2 * shapes[2, w, j])  # fmt: skip
    capacitance = scratch.capacitance[:n_on, :n_on]  # I + Vᵀ D⁻¹ U
    if n > 32:
        capacitance[:, :] = np.dot(vt, d_inv_u.T)  # one BLAS gemm
    else:
        for p in range(n_on):
            for c in range(n_on):
                capacitance[p, c] = dot(vt[p], d_inv_u[c])
    for p in range(n_on):
        capacitance[p, p] += 1.0
    if not np.all(np.isfinite(capacitance)):
        scratch.count[1] = 1  # reported by the integrator as a NumericalError


@jitable(inline="always")
def dot(a, b):
    """Σ_j a_j b_j over the entries of the 1-D array a (b may be longer: a state y whose first
    n entries are the modes); BLAS above 32 terms, a loop below (the call costs more)."""
    if a.size > 32:
        return np.dot(a, b[: a.size])
    total = 0.0
    for i in range(a.size):
        total += a[i] * b[i]
    return total


@jitable(inline="always")
def effective_solve(b, shapes, sc, scratch, out):
    """Write into ``out`` the d with S d = b, by the elimination and Woodbury identity of
    :mod:`railvib.solvers.effective_operator`, with the step's factors in ``scratch`` (written
    by :func:`solve_factors` for these ``shapes``): O(r_on n) per solve."""
    n, speed, coupled, diagonal = sc.n_modes, sc.speed, sc.coupled, sc.diagonal
    m, r = b.size - n, coupled.size
    n_on, on = scratch.count[0], scratch.on
    g = scratch.g  # (H S_ff⁻¹) b_f
    for i in range(r):
        g[i] = 0.0
        for e in range(sc.coupling_start[i], sc.coupling_start[i + 1]):
            g[i] += sc.coupling_value[e] * b[n + sc.coupling_column[e]]
    d_inv_c = scratch.c  # D⁻¹ (b_q − Φ_Wᵀ g)
    for j in range(n):
        d_inv_c[j] = b[j]
    for p in range(n_on):
        w, factor = coupled[on[p]], g[on[p]]
        for j in range(n):
            d_inv_c[j] -= shapes[0, w, j] * factor
    for j in range(n):
        d_inv_c[j] /= diagonal[j]
        out[j] = d_inv_c[j]
    # (inlined into the step: no early return, and no names of the step's variables)
    d_inv_u, vt, vt_c = scratch.u, scratch.v, scratch.rhs[:n_on]
    finite = scratch.count[1] == 0
    for p in range(n_on):
        vt_c[p] = dot(vt[p], d_inv_c)  # Vᵀ D⁻¹ c
        finite = finite and np.isfinite(vt_c[p])
    # D⁻¹c − D⁻¹U (I + Vᵀ D⁻¹ U)⁻¹ Vᵀ D⁻¹ c
    if finite and n_on == 1:  # the scalar case, without LAPACK's call overhead
        x0 = vt_c[0] / scratch.capacitance[0, 0]
        for j in range(n):
            out[j] -= d_inv_u[0, j] * x0
    elif finite and n_on > 1:
        x = np.linalg.solve(scratch.capacitance[:n_on, :n_on], vt_c)
        for c in range(n_on):
            for j in range(n):
                out[j] -= d_inv_u[c, j] * x[c]
    for i in range(m):  # u = S_ff⁻¹ b_f − (S_ff⁻¹ P) Ξ q, over the non-zero entries
        total = 0.0
        for e in range(sc.inverse_start[i], sc.inverse_start[i + 1]):
            total += sc.inverse_value[e] * b[n + sc.inverse_column[e]]
        out[n + i] = total
    modal = out[:n]
    for c in range(n_on):  # wheel by wheel: Ξ q at the wheel (φ, vφ', v²φ'' · q), then rows
        w, col = coupled[on[c]], on[c]
        at0 = dot(shapes[0, w], modal)
        at1, at2 = speed * dot(shapes[1, w], modal), speed**2 * dot(shapes[2, w], modal)
        for e in range(sc.response_start[col], sc.response_start[col + 1]):
            i = sc.response_row[e]
            out[n + i] -= (sc.s_ff_inv_p[i, col] * at0 + sc.s_ff_inv_p[i, r + col] * at1
                           + sc.s_ff_inv_p[i, 2 * r + col] * at2)  # fmt: skip
    if not finite:
        out[:] = np.nan  # reported by the integrator as a NumericalError


def solution(b, shapes, sc, scratch, out):
    """:func:`solve_factors` then :func:`effective_solve`: one solve from Python."""
    solve_factors(shapes, sc, scratch)
    effective_solve(b, shapes, sc, scratch, out)
