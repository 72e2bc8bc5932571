"""Kernels of the mode shapes at the wheels: φ, φ', φ'' of the deck's modes at x_w = v t − d_w
from a :class:`~railvib.contracts.WheelShapes` (the closed form of sine decks, or cubic Hermite
interpolation of nodal mode values), evaluated in the step loop of
:func:`railvib._kernels.advance_block` and, by :func:`shape_table`, for the recorder. Pure
array functions, compiled with the other kernels (:mod:`railvib._kernels`) or run as NumPy.
"""

from __future__ import annotations

import numpy as np

from ._jit import jitable
from .contracts import SINE


@jitable(inline="always")
def wheel_shapes(t, v, ws, out):
    """Write into ``out`` (3, W, n) φ, φ', φ'' of the modes at the wheels x_w = v t − d_w from
    the closed form or nodal values of ``ws`` (:class:`~railvib.contracts.WheelShapes`, kind
    SINE or NODAL); rows of wheels off ``ws.extent`` are zero."""
    out[:, :, :] = 0.0
    for w in range(ws.wheel_distance.size):
        _shapes_at(w, v * t - ws.wheel_distance[w], ws, out)


def shape_table(x, ws, out):
    """Write into ``out`` (K, d, W, n) the first d of φ, φ', φ'' (d = 1 or 3) at the wheel
    positions ``x`` (K, W), as the step loop evaluates them (:func:`wheel_shapes`): the
    recorder's and the energy balance's shapes of a run."""
    out[:] = 0.0
    for k in range(x.shape[0]):
        for w in range(x.shape[1]):
            _shapes_at(w, x[k, w], ws, out[k])


@jitable(inline="always")
def _shapes_at(w, x, ws, out):
    """Add into ``out[:, w]`` (rows d < out.shape[0] of φ, φ', φ'') the shapes at x of wheel w
    (zero rows, left as they are, off ``ws.extent``)."""
    if x < ws.extent[0] or x > ws.extent[1]:
        return
    n, orders = out.shape[2], out.shape[0]
    if ws.kind == SINE:
        base = ws.wave_numbers[0] * x if n else 0.0
        s1, c1 = np.sin(base), np.cos(base)
        sin_kx, cos_kx = s1, c1
        for j in range(n):
            k, a = ws.wave_numbers[j], ws.amplitude[w, j]
            if not ws.harmonic:
                sin_kx, cos_kx = np.sin(k * x), np.cos(k * x)
            phi = a * sin_kx
            out[0, w, j] = phi
            if orders > 1:
                out[1, w, j], out[2, w, j] = a * k * cos_kx, -(k * k) * phi
            if ws.harmonic:  # sin, cos of (j + 2) k_0 x
                sin_kx, cos_kx = sin_kx * c1 + cos_kx * s1, cos_kx * c1 - sin_kx * s1
        return
    nodes = ws.nodes
    e = min(max(np.searchsorted(nodes, x, side="right") - 1, 0), nodes.size - 2)
    h = nodes[e + 1] - nodes[e]
    xi = min(max((x - nodes[e]) / h, 0.0), 1.0)
    x2, x3 = xi * xi, xi * xi * xi
    basis = ((1 - 3 * x2 + 2 * x3, h * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, h * (x3 - x2)),
             ((6 * x2 - 6 * xi) / h, 1 - 4 * xi + 3 * x2, (6 * xi - 6 * x2) / h,
              3 * x2 - 2 * xi),
             ((12 * xi - 6) / h**2, (6 * xi - 4) / h, (6 - 12 * xi) / h**2,
              (6 * xi - 2) / h))  # fmt: skip
    for line in range(ws.values.shape[0]):
        c = ws.wheel_weight[w, line]
        if c == 0.0:
            continue
        dofs, values = ws.element_dofs[line, e], ws.values[line]
        r0, r1, r2, r3 = dofs[0], dofs[1], dofs[2], dofs[3]
        f = (c * basis[0][0], c * basis[0][1], c * basis[0][2], c * basis[0][3])
        if orders == 1:
            for j in range(n):
                out[0, w, j] += (f[0] * values[r0, j] + f[1] * values[r1, j]
                                 + f[2] * values[r2, j] + f[3] * values[r3, j])  # fmt: skip
            continue
        g = (c * basis[1][0], c * basis[1][1], c * basis[1][2], c * basis[1][3])
        s = (c * basis[2][0], c * basis[2][1], c * basis[2][2], c * basis[2][3])
        for j in range(n):  # the element's four nodal rows, read once for the three orders
            v0, v1, v2, v3 = values[r0, j], values[r1, j], values[r2, j], values[r3, j]
            out[0, w, j] += f[0] * v0 + f[1] * v1 + f[2] * v2 + f[3] * v3
            out[1, w, j] += g[0] * v0 + g[1] * v1 + g[2] * v2 + g[3] * v3
            out[2, w, j] += s[0] * v0 + s[1] * v1 + s[2] * v2 + s[3] * v3
