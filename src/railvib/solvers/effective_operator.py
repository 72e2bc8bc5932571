"""Solve with the effective matrix S = w_m M_r + w_c C_r + w_k K_r of the coupled system.

S is never formed. With wheels W coupled to the deck (rigid and linear contacts), it has the
block structure (Φ_W: r×n mode values at the wheels; Ξ = [Φ_W; vΦ'_W; v²Φ''_W]: 3r×n)

    S = [ D + Φ_Wᵀ Q Ξ    Φ_Wᵀ H ]      D = w_m + 2ζω w_c + ω² w_k   (diagonal, modal bridge)
        [ P Ξ             S_ff   ]      Q, H, P, S_ff constant (vehicle blocks, contact laws)

so only Φ_W and Ξ change with time. Eliminating the vehicle block and applying the
Sherman–Morrison–Woodbury identity to the diagonal bridge block gives, per step, one r×r solve:

    u = S_ff⁻¹ b_f − (S_ff⁻¹P) Ξ q,   Z = Q − H S_ff⁻¹ P,
    (D + Φ_Wᵀ Z Ξ) q = b_q − Φ_Wᵀ (H S_ff⁻¹) b_f,
    (D + U Vᵀ)⁻¹ c = D⁻¹c − D⁻¹U (I + Vᵀ D⁻¹ U)⁻¹ Vᵀ D⁻¹ c,   U = Φ_Wᵀ, Vᵀ = Z Ξ.

The derivation of Q, H, P from the residual of :mod:`railvib.assembly.system` is in
docs/theory/coupled_system.md. Force laws enter with their tangents at the static state
(``contact_tangent``, ``element_tangent``: K_t = Σ_e k_e g_e g_eᵀ, C_t likewise), so S is the
exact operator of linear models and the modified-Newton operator of nonlinear ones.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np

from .._effective_solve import solution
from .._kernels import compiled_solve
from ..assembly import CoupledSystem, WheelPoints
from ..contracts import SolveConstants, sparse_rows, step_scratch
from ..errors import ModelError


class EffectiveOperator:
    """``solve(points, b)`` returns d with S(t) d = b for the weights (w_m, w_c, w_k), the
    wheels being at ``points = system.wheel_points(t)``."""

    def __init__(self, system: CoupledSystem, w_m: float, w_c: float, w_k: float,
                 tangents: tuple[np.ndarray, ...] | None = None) -> None:  # fmt: skip
        """``tangents``: (contact, element, flange) law tangents to use instead of the system's
        tangents at the static state (:meth:`CoupledSystem.law_tangents`)."""
        self.system = system
        contact_tangent, element_tangent, flange_tangent = (
            (system.contact_tangent, system.element_tangent, None) if tangents is None
            else tangents
        )  # fmt: skip
        bridge = system.bridge
        omega, zeta = bridge.circular_frequencies, bridge.damping_ratios
        self.diagonal = w_m + w_c * 2 * zeta * omega + w_k * omega**2

        mass = system.vehicle_mass
        stiff, damp = system.tangent_matrices(element_tangent, flange_tangent)
        s_v = w_m * mass + w_c * damp + w_k * stiff
        b_v = 2 * w_c * mass + w_k * damp
        m_v = w_k * mass
        free, rig, lin = system.free_dofs, system.rigid_wheels, system.contact_wheels
        self.coupled = np.concatenate([rig, lin])
        d_r = system.wheel_dof[rig]
        pos_l = np.searchsorted(free, system.wheel_dof[lin])
        k_l, c_l = contact_tangent[lin, 0], contact_tangent[lin, 1]
        a_l = w_k * k_l + w_c * c_l
        b_l = w_k * c_l
        nr, r, m = rig.size, self.coupled.size, free.size

        q = np.zeros((r, 3 * r))
        h = np.zeros((r, m))
        p = np.zeros((m, 3 * r))
        s_ff = s_v[np.ix_(free, free)].copy()
        for g, block in enumerate((s_v, b_v, m_v)):
            q[:nr, g * r : g * r + nr] = block[np.ix_(d_r, d_r)]
            p[:, g * r : g * r + nr] = block[np.ix_(free, d_r)]
        h[:nr] = s_v[np.ix_(d_r, free)]
        for i, (pos, a, b) in enumerate(zip(pos_l, a_l, b_l, strict=True)):
            q[nr + i, nr + i], q[nr + i, r + nr + i] = a, b
            h[nr + i, pos] = -a
            p[pos, nr + i], p[pos, r + nr + i] = -a, -b
            s_ff[pos, pos] += a

        if m:
            try:
                self.s_ff_inv = np.linalg.inv(s_ff)
            except np.linalg.LinAlgError:
                names = [system.vehicle_dofs.names[i] for i in free]
                raise ModelError(
                    f"the vehicle DOFs {names} have no unique solution (a free body without "
                    "stiffness or mass?); check the vehicle's springs and masses"
                ) from None
        else:
            self.s_ff_inv = np.zeros((0, 0))
        self.h_s_ff_inv = h @ self.s_ff_inv
        self.s_ff_inv_p = self.s_ff_inv @ p
        self.z = q - h @ self.s_ff_inv_p

    @cached_property
    def constants(self) -> SolveConstants:
        """The kernels' :class:`~railvib.contracts.SolveConstants` (built here only, once: the
        operator does not change after it is made)."""
        system = self.system
        r = self.coupled.size
        inverse = sparse_rows(self.s_ff_inv)
        coupling = sparse_rows(self.h_s_ff_inv)
        moved = self.s_ff_inv_p.reshape(-1, 3, r) != 0.0 if r else np.zeros((0, 3, 0), bool)
        response = sparse_rows(moved.any(axis=1).T.astype(float))  # (r × m): wheel → rows
        return SolveConstants(
            coupled=self.coupled.astype(np.int64), n_modes=system.n_modes,
            speed=float(system.speed), diagonal=self.diagonal,
            inverse_start=inverse[0], inverse_column=inverse[1], inverse_value=inverse[2],
            coupling_start=coupling[0], coupling_column=coupling[1], coupling_value=coupling[2],
            s_ff_inv_p=self.s_ff_inv_p, response_start=response[0], response_row=response[1],
            z=self.z,
        )  # fmt: skip

    def solve(self, points: WheelPoints, b: np.ndarray, *, compiled: bool = True) -> np.ndarray:
        """d with S d = b (``compiled=False``: the same kernel as plain Python)."""
        out = np.empty(b.size)
        kernel = compiled_solve() if compiled else solution
        scratch = step_scratch(points.position.shape[-1], self.constants.n_modes)
        kernel(b, points.step_inputs().shapes[0], self.constants, scratch, out)
        return out
