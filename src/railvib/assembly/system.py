"""CoupledSystem: constant blocks of the vehicle–bridge system and its residual.

Unknowns are ``y = [q, u_f]``: bridge modal coordinates q and the vehicle DOFs u_f that are not
tied to the rail by a rigid contact. A rigid wheel's displacement is the constraint
(DESIGN.md §1)

    z_w = φ(x_w)ᵀ q + r(x_w),  ż_w = φᵀq̇ + vφ'ᵀq + v r',  z̈_w = φᵀq̈ + 2vφ'ᵀq̇ + v²φ''ᵀq + v² r'',

with x_w = v t − d_w the wheel's position (d_w its distance behind the head of the train).
The reduced residual is Tᵀ(M Ẍ + C Ẋ + K X − f) of the full system, which is

    R_q = q̈ + 2ζω q̇ + ω² q + Σ_w φ(x_w) N_w,
    R_f = [M_v ü + C_v u̇ + K_v u + Σ_e g_e F_e − f_v]_f − (N on contact-law wheels),

where N_w is the contact force on wheel w (compression positive): the moving-force load, the
rigid wheel's equation-of-motion residual (the force the constraint must supply), or −F of the
wheel's contact force law (:mod:`railvib.laws`) at the gap δ = z_w − φᵀq − r; F_e is the force
of the vehicle's force element e at its deflection δ_e = g_eᵀu. With linear laws the residual
is linear in (y, ẏ, ÿ) at fixed t.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np

from .._kernels import compiled_residual, compiled_shape_table, coupled_residual
from ..bridges import ModalBridge
from ..contracts import (
    NODAL,
    SINE,
    TABULATED,
    ResidualConstants,
    WheelShapes,
    sparse_rows,
    workspace,
)
from ..irregularity import FlatProfile, RailProfile
from ..laws import LAWS
from ..scenario import SolverSettings
from ..track import TrackStructure
from ..units import GRAVITY
from .dofmap import DofMap
from .tables import CurveTables, RailTables
from .wheel_points import Kinematics, WheelPoints

FORCE, RIGID, CONTACT = 0, 1, 2
"""Wheel kinds: a moving force (no DOF), a rigid constraint, a contact force law."""

SHAPE_BYTES = 16 * 2**20
"""Bytes of mode values at the wheels evaluated at once outside the step loop (bounds the
working set of :meth:`CoupledSystem.wheel_contractions`)."""


def run_interval(solver: SolverSettings, speed: float, length: float,
                 last_wheel: float) -> tuple[float, float]:  # fmt: skip
    """(start, end) time of a run: the leading axle ``solver.approach`` before the bridge, to
    ``start + solver.duration`` or the exit of the last wheel (``last_wheel`` m behind the
    first) from a bridge of ``length`` plus ``solver.after_exit``."""
    start = -solver.approach / speed
    if solver.duration is not None:
        return start, start + solver.duration
    return start, (length + last_wheel) / speed + solver.after_exit


@dataclass(frozen=True)
class CoupledSystem:
    """Assembled model: constant matrices, wheel and link tables, and the residual R(y, ẏ, ÿ, t).

    ``bridge`` is the modal basis the wheels load (the deck, or the track on the deck);
    ``structure`` presents the outputs (deck stations, rails) to :func:`railvib.record`:
    a :class:`~railvib.bridges.ModalBridge` or a :class:`~railvib.track.TrackStructure`.
    Contact laws and force elements carry their law codes and parameter rows
    (:mod:`railvib.laws`) and the tangents at the static state that the effective operator uses.
    Later stages read only this object: what they need of the scenario is copied here.
    """

    bridge: ModalBridge
    structure: ModalBridge | TrackStructure
    vehicle_dofs: DofMap
    vehicle_mass: np.ndarray
    vehicle_damping: np.ndarray
    vehicle_stiffness: np.ndarray
    vehicle_gravity: np.ndarray
    wheel_names: list[str]
    wheel_distance: np.ndarray
    wheel_kind: np.ndarray
    wheel_dof: np.ndarray
    wheel_load: np.ndarray
    wheel_static_load: np.ndarray  # N, on rigid level ground
    vehicle_static_displacement: np.ndarray
    wheel_rail: np.ndarray
    wheel_lateral: np.ndarray
    wheel_radial_load: np.ndarray
    contact_law: np.ndarray  # per wheel: law code, −1 without a contact law
    contact_parameters: np.ndarray  # per wheel: parameter row
    contact_tangent: np.ndarray  # per wheel: (dF/dδ, dF/dδ̇) at the static state
    element_names: list[str]
    element_rows: np.ndarray
    element_law: np.ndarray
    element_parameters: np.ndarray
    element_tangent: np.ndarray
    rail: RailTables
    curve: CurveTables
    speed: float
    stations: np.ndarray  # m along the bridge
    station_spans: np.ndarray  # 1-based span of each station
    station_names: np.ndarray  # "span 1 midspan", ...
    span_bounds: tuple[tuple[float, float], ...]
    rail_stations: np.ndarray
    solver: SolverSettings
    rail_profiles: tuple[RailProfile, ...] = (FlatProfile(),) * 3
    rail_lateral_profiles: tuple[RailProfile, ...] = (FlatProfile(),) * 3
    alignment: Any = None
    irregularity: Any = None
    traction: Any = None  # TractionSpec: F(t) on the head vehicle
    traction_row: np.ndarray | None = None  # (n_v,) where it acts
    provenance: Mapping[str, object] = field(default_factory=dict)
    # m per wheel: static sinking on a window's nominal track (railvib.assembly.window); the
    # ground beyond the window and its ramps is lowered by it times (1 − S(x)). Empty: none
    wheel_window_sinking: np.ndarray = field(default_factory=lambda: np.zeros(0))

    # -- layout -------------------------------------------------------------------------
    @property
    def n_modes(self) -> int:
        return self.bridge.n_modes

    @cached_property
    def rigid_wheels(self) -> np.ndarray:
        return np.flatnonzero(self.wheel_kind == RIGID)

    @cached_property
    def contact_wheels(self) -> np.ndarray:
        """Wheels on a contact force law (linear, Hertz, …)."""
        return np.flatnonzero(self.wheel_kind == CONTACT)

    @cached_property
    def free_dofs(self) -> np.ndarray:
        """Vehicle DOF indices solved for (all but the rigidly constrained wheels)."""
        tied = set(self.wheel_dof[self.rigid_wheels].tolist())
        return np.array([i for i in range(len(self.vehicle_dofs)) if i not in tied], dtype=int)

    @cached_property
    def dof_names(self) -> list[str]:
        """Names of the unknowns y = [q, u_f]."""
        return self.bridge.dof_names + [self.vehicle_dofs.names[i] for i in self.free_dofs]

    @cached_property
    def _interval(self) -> tuple[float, float]:
        return run_interval(self.solver, self.speed, self.bridge.length,
                            float(self.wheel_distance.max()))  # fmt: skip

    @property
    def start_time(self) -> float:
        return self._interval[0]

    @property
    def end_time(self) -> float:
        """``start_time + solver.duration`` if given, else the last axle's exit + after_exit."""
        return self._interval[1]

    @property
    def track(self) -> TrackStructure | None:
        """The track structure when the wheels run on a track model, else None."""
        return self.structure if isinstance(self.structure, TrackStructure) else None

    @property
    def nonlinear(self) -> bool:
        """Any contact law or force element not linear, or any tangential wheel–rail link (its
        forces scale with the normal load and couple to the deck's lateral modes outside the
        step operator): each step iterates."""
        codes = np.concatenate([self.contact_law[self.contact_wheels], self.element_law])
        return self.rail.size > 0 or any(not LAWS[int(c)].LINEAR for c in codes)

    @cached_property
    def mechanisms(self) -> int:
        """How many motions of the free vehicle DOFs no stiffness holds at the static state
        (the contact laws holding their wheels): a coupled train's longitudinal motion, a
        wagon's chain of bodies along the track. K alone is singular on them (counted by the
        singular values of K_ff below 1e-10 of the largest)."""
        k = self.tangent_matrices()[0]
        free = self.free_dofs
        if not free.size:
            return 0
        k_ff = k[np.ix_(free, free)].copy()
        for w in self.contact_wheels:
            row = int(np.searchsorted(free, self.wheel_dof[w]))
            k_ff[row, row] += max(abs(float(self.contact_tangent[w, 0])), 1.0)
        values = np.linalg.svd(k_ff, compute_uv=False)
        return int(np.sum(values <= 1e-10 * values.max(initial=0.0)))

    def wheel_positions(self, t: float) -> np.ndarray:
        return self.speed * t - self.wheel_distance

    def rail_profile_values(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """r, r', r'' under each wheel at positions ``x`` (last axis: wheels); each wheel reads
        the rail of ``rail_profiles`` (track axis, left, right) given by ``wheel_rail``, with
        a flexible-track window's ground lowered by ``wheel_window_sinking`` (1 − S(x))."""
        out = [np.zeros(x.shape) for _ in range(3)]
        for index, profile in enumerate(self.rail_profiles):
            on = self.wheel_rail == index
            if on.any():
                xs = x[..., on]
                for values, method in zip(out, ("at", "slope_at", "curvature_at"), strict=True):
                    values[..., on] = getattr(profile, method)(xs)
        if self.wheel_window_sinking.size:  # the ground beyond a window, lowered by w_s (1 − S)
            fraction, slope, curvature = self.track.layout.nominal_fraction(x)
            sinking = self.wheel_window_sinking
            out[0] -= sinking * (1.0 - fraction)
            out[1] += sinking * slope
            out[2] += sinking * curvature
        return out[0], out[1], out[2]

    def rail_lateral_values(self, x: np.ndarray) -> np.ndarray:
        """(..., 3, W): the lateral position y, y', y'' of the rail under each wheel (alignment
        irregularity; the rail of ``rail_lateral_profiles`` given by ``wheel_rail``)."""
        out = np.zeros(x.shape[:-1] + (3,) + x.shape[-1:])
        for index, profile in enumerate(self.rail_lateral_profiles):
            on = self.wheel_rail == index
            if on.any() and not isinstance(profile, FlatProfile):
                xs = x[..., on]
                for d, method in enumerate(("at", "slope_at", "curvature_at")):
                    out[..., d, on] = getattr(profile, method)(xs)
        return out

    def track_curvature_at(self, x: np.ndarray) -> np.ndarray:
        """κ (1/m) of the alignment at the running coordinates ``x`` (zero without one)."""
        if self.alignment is None:
            return np.zeros(x.shape)
        return np.asarray(self.alignment.curvature(self.alignment.chainage(x)), dtype=float)

    def vehicle_load(self, head: np.ndarray) -> np.ndarray:
        """(..., n_v) prescribed vehicle loads with the head of the train at ``head`` (m): the
        curve loads (:class:`~railvib.vehicles.subsystem.CurveLoad`) of the alignment and the
        traction force F(t = head/v) on the head vehicle."""
        head = np.asarray(head, dtype=float)
        out = np.zeros(head.shape + (len(self.vehicle_dofs),))
        if self.traction is not None:
            out += self.traction.force_at(head / self.speed)[..., None] * self.traction_row
        if self.alignment is None or not self.curve.offsets.size:
            return out
        x = head[..., None] - self.curve.offsets
        s = self.alignment.chainage(x)
        kappa = np.asarray(self.alignment.curvature(s), dtype=float)
        phi = np.asarray(self.alignment.cant_angle(s), dtype=float)
        v2k = self.speed**2 * kappa
        a_y = GRAVITY * np.sin(phi) - v2k * np.cos(phi)
        a_z = GRAVITY * (1.0 - np.cos(phi)) - v2k * np.sin(phi)
        return (out + a_y @ self.curve.lateral + a_z @ self.curve.vertical
                + kappa @ self.curve.curvature)  # fmt: skip

    def lateral_shapes_at(self, x: np.ndarray) -> np.ndarray:
        """(..., 3, W, n) the deck's lateral mode shapes at the wheels (for the rail links), or
        an empty (..., 3, 0, 0) when the deck has none or no wheel steers."""
        shapes = self.bridge.lateral_shapes
        if shapes is None or not self.rail.size:
            return np.zeros(x.shape[:-1] + (3, 0, 0))
        shape = x.shape + (self.n_modes,)
        values = shapes(x.ravel(), self.lateral_of(x).ravel())
        return np.stack([v.reshape(shape) for v in values], axis=-3)

    def lateral_of(self, x: np.ndarray) -> np.ndarray:
        """Lateral positions (m, +left) of the wheels, broadcast to ``x`` (last axis: wheels)."""
        return np.broadcast_to(self.wheel_lateral, x.shape)

    def modal_load(self, x: np.ndarray) -> np.ndarray:
        """Prescribed generalised forces with the wheels at ``x`` (last axis: wheels): the
        constant radial (outward) wheel forces F_w on a deck with radial mode shapes ψ,
        Σ_w F_w ψ(x_w); zero for decks without them."""
        radial = self.bridge.radial_shapes
        if radial is None or not np.any(self.wheel_radial_load):
            return np.zeros(x.shape[:-1] + (self.n_modes,))
        psi = radial(x.ravel(), self.lateral_of(x).ravel())[0].reshape(x.shape + (self.n_modes,))
        return np.einsum("...wj,w->...j", psi, self.wheel_radial_load)

    def wheel_points(self, t: float) -> WheelPoints:
        """Wheel points at time t (arrays over wheels, and wheels × modes)."""
        x = self.wheel_positions(t)
        phi, dphi, ddphi = self.bridge.shapes(x, self.lateral_of(x))
        return WheelPoints(np.float64(t), x, phi, dphi, ddphi, *self.rail_profile_values(x),
                           self.modal_load(x), self.lateral_shapes_at(x[None])[0],
                           self.rail_lateral_values(x), self.track_curvature_at(x),
                           self.vehicle_load(self.speed * t))  # fmt: skip

    def wheel_points_block(self, times: np.ndarray, *, shapes: bool = True) -> WheelPoints:
        """Wheel points at many times: arrays with a leading time axis. ``shapes=False`` leaves
        the mode shapes out ((K, 0, 0): the kernels evaluate them from :attr:`wheel_shapes`)."""
        times = np.asarray(times, dtype=float)
        x = self.speed * times[:, None] - self.wheel_distance[None, :]
        if shapes:
            phi, dphi, ddphi = self.shapes_at_wheels(x)
        else:
            phi = dphi = ddphi = np.zeros((times.size, 0, 0))
        return WheelPoints(times, x, phi, dphi, ddphi, *self.rail_profile_values(x),
                           self.modal_load(x), self.lateral_shapes_at(x),
                           self.rail_lateral_values(x), self.track_curvature_at(x),
                           self.vehicle_load(self.speed * np.asarray(times)))  # fmt: skip

    def shapes_at_wheels(self, x: np.ndarray, derivatives: bool = True):
        """φ, φ', φ'' (or φ alone), each (K, W, n), at the wheel positions ``x`` (K, W): by the
        step loop's compiled evaluation where :attr:`wheel_shapes` has one (the same values
        as the run's), else by the deck's shape functions."""
        x = np.asarray(x, dtype=float)
        orders = 3 if derivatives else 1
        if self.wheel_shapes.kind == TABULATED:
            lateral = self.lateral_of(x).ravel()
            values = (self.bridge.shapes(x.ravel(), lateral) if derivatives
                      else (self.bridge.displacement_shapes(x.ravel(), lateral),))  # fmt: skip
            out = tuple(a.reshape(x.shape + (self.n_modes,)) for a in values)
        else:
            table = np.empty((x.shape[0], orders, x.shape[1], self.n_modes))
            compiled_shape_table()(np.ascontiguousarray(x), self.wheel_shapes, table)
            out = tuple(table[:, d] for d in range(orders))
        return out if derivatives else out[0]

    def wheel_contractions(self, x: np.ndarray, *, q: np.ndarray | None = None,
                           weights: np.ndarray | None = None, loads: np.ndarray | None = None
                           ) -> tuple[np.ndarray | None, ...]:  # fmt: skip
        """(h, g, s): the mode values at the wheel positions ``x`` (K, W) contracted with the
        modal coordinates ``q`` (K, n), with per-wheel weights ``weights`` (K, C, W) and with
        fixed wheel loads ``loads`` (W,),

            h_kw = φ(x_kw)ᵀ q_k  (K, W),  g_kc = Σ_w c_kcw φ(x_kw)  (K, C, n),
            s_k = Σ_w N_w φ(x_kw)  (K, n),

        each None where its argument is; φ from :meth:`shapes_at_wheels` without derivatives,
        ``SHAPE_BYTES`` of them at a time (the rail under the wheels and the modal loads of
        wheel forces: the energy balance and the static response)."""
        k, wheels, n = x.shape[0], x.shape[1], self.n_modes
        height = None if q is None else np.zeros((k, wheels))
        weighted = None if weights is None else np.zeros((k, weights.shape[1], n))
        loaded = None if loads is None else np.zeros((k, n))
        rows = max(1, SHAPE_BYTES // (8 * max(wheels * n, 1)))
        for start in range(0, k if wheels and n else 0, rows):
            part = slice(start, start + rows)
            phi = self.shapes_at_wheels(x[part], derivatives=False)  # (K, W, n)
            if height is not None:
                np.matmul(phi, q[part][:, :, None], out=height[part][:, :, None])
            if weighted is not None:
                np.matmul(weights[part], phi, out=weighted[part])
            if loaded is not None:
                np.matmul(loads, phi, out=loaded[part])
        return height, weighted, loaded

    # -- physics ------------------------------------------------------------------------
    def tangent_matrices(self, element_tangent: np.ndarray | None = None,
                         flange_tangent: np.ndarray | None = None):  # fmt: skip
        """Vehicle (K + K_t, C + C_t): the constant matrices plus the force elements' tangents,
        K_t = Σ_e k_e g_e g_eᵀ (C_t likewise), at the static state unless ``element_tangent``
        ((E, 2) of dF/dδ, dF/dδ̇) is given, plus the wheel–rail links' reference tangents
        (:meth:`RailTables.tangents`, with the flanges' ``flange_tangent`` when given)."""
        rows = self.element_rows
        tangent = self.element_tangent if element_tangent is None else element_tangent
        k_rail, c_rail = self.rail.tangents(self.speed, flange_tangent)
        return (self.vehicle_stiffness + rows.T @ (tangent[:, :1] * rows) + k_rail,
                self.vehicle_damping + rows.T @ (tangent[:, 1:] * rows) + c_rail)  # fmt: skip

    def law_tangents(self, kinematics: Kinematics) -> tuple[np.ndarray, ...]:
        """(contact, element, flange) tangents (dF/dδ, dF/dδ̇) of the force laws at the state
        of ``kinematics`` (a :meth:`residual` evaluation): the operator of a full Newton step
        of the static start (the creep laws keep their reference tangent; laws with a state
        are relaxed there and have none)."""
        contact = np.zeros_like(self.contact_tangent)
        for w in self.contact_wheels:
            contact[w] = LAWS[int(self.contact_law[w])].tangent(
                self.contact_parameters, w, kinematics.contact_gap[w], kinematics.contact_rate[w])
        element = np.zeros_like(self.element_tangent)
        rates = self.element_rows @ kinematics.vehicle_velocity
        for e, code in enumerate(self.element_law):
            if getattr(LAWS[int(code)], "STATE", 0):
                continue  # relaxed in a static solve: no force, no tangent
            element[e] = LAWS[int(code)].tangent(self.element_parameters, e,
                                                 kinematics.element_deflection[e], rates[e])
        flange = np.zeros((self.rail.size, 2))
        if self.rail.size:
            rate = self.rail.rows[:, 1] @ kinematics.vehicle_velocity  # the rails at rest
            flange = self.rail.flange_tangents(kinematics.rail_shift, rate)
        return contact, element, flange

    def residual(
        self, points: WheelPoints, y: np.ndarray, yd: np.ndarray, ydd: np.ndarray,
        *, compiled: bool = True,
    ) -> tuple[np.ndarray, Kinematics]:  # fmt: skip
        """Reduced residual R(y, ẏ, ÿ, t) (see module docstring) and the kinematics behind it,
        with the wheels at ``points = wheel_points(t)``; ``compiled=False`` evaluates the same
        kernel as plain Python."""
        out = np.empty(y.size)
        kernel = compiled_residual() if compiled else coupled_residual
        work = workspace(len(self.vehicle_dofs), len(self.wheel_names), len(self.element_names),
                         self.rail.size)  # fmt: skip
        inputs = points.step_inputs()
        kernel(y, yd, ydd, inputs.shapes[0], 0, inputs, self.residual_constants, work, out)
        return out, Kinematics(points.position, work.u, work.ud, work.udd, work.contact_force,
                               work.element_force, work.element_deflection, work.contact_gap,
                               work.contact_rate, work.rail_force, work.rail_creepage,
                               work.rail_shift, work.flange_force,
                               work.law_trial)  # fmt: skip

    @cached_property
    def wheel_shapes(self) -> WheelShapes:
        """The kernels' :class:`~railvib.contracts.WheelShapes`: the deck's sine closed form or
        nodal element values at the wheels, evaluated in the step loop; TABULATED (shapes from
        ``wheel_points_block``) for decks with neither."""
        bridge, n, wheels = self.bridge, self.n_modes, len(self.wheel_names)
        c = np.ascontiguousarray
        empty = dict(wave_numbers=np.zeros(n), amplitude=np.zeros((wheels, n)),
                     nodes=np.zeros(2), element_dofs=np.zeros((0, 1, 4), dtype=np.int64),
                     values=np.zeros((0, 0, n)), wheel_weight=np.zeros((wheels, 0)))  # fmt: skip
        common = dict(wheel_distance=c(self.wheel_distance, dtype=float))
        if bridge.sine is not None:
            sine = bridge.sine
            amplitude = sine.amplitudes[None, :] + self.wheel_lateral[:, None] * sine.per_lateral
            k = np.asarray(sine.wave_numbers, dtype=float)
            harmonic = bool(k.size) and bool(np.allclose(k, k[0] * np.arange(1, k.size + 1),
                                                         rtol=1e-12, atol=0.0))  # fmt: skip
            return WheelShapes(kind=SINE, harmonic=harmonic,
                               extent=np.array([0.0, sine.length]), **common,
                               **(empty | dict(wave_numbers=c(sine.wave_numbers, dtype=float),
                                               amplitude=c(amplitude, dtype=float))))  # fmt: skip
        if bridge.nodal is not None:
            nodal = bridge.nodal
            return WheelShapes(kind=NODAL, harmonic=False,
                               extent=np.array(nodal.extent, dtype=float), **common,
                               **(empty | dict(nodes=c(nodal.nodes, dtype=float),
                                               element_dofs=c(nodal.element_dofs, dtype=np.int64),
                                               values=c(nodal.values, dtype=float),
                                               wheel_weight=c(nodal.line_weights(
                                                   self.wheel_lateral), dtype=float))))  # fmt: skip
        return WheelShapes(kind=TABULATED, harmonic=False, extent=np.zeros(2), **common, **empty)

    @cached_property
    def residual_constants(self) -> ResidualConstants:
        """The kernels' :class:`~railvib.contracts.ResidualConstants` of single evaluations
        (the laws with a state relaxed: a static solve)."""
        return self.step_constants(np.inf)

    def step_constants(self, time_step: float) -> ResidualConstants:
        """The kernels' :class:`~railvib.contracts.ResidualConstants` of steps of
        ``time_step`` seconds (built here only)."""
        omega, zeta = self.bridge.circular_frequencies, self.bridge.damping_ratios
        rig, con = self.rigid_wheels, self.contact_wheels
        vehicle = sparse_rows(self.vehicle_mass, self.vehicle_damping, self.vehicle_stiffness)
        elements = sparse_rows(self.element_rows)
        return ResidualConstants(
            n_modes=self.n_modes,
            speed=float(self.speed),
            time_step=float(time_step),
            bridge_damping=2 * zeta * omega,
            bridge_stiffness=omega**2,
            vehicle_start=vehicle[0],
            vehicle_column=vehicle[1],
            vehicle_mass=vehicle[2],
            vehicle_damping=vehicle[3],
            vehicle_stiffness=vehicle[4],
            gravity=self.vehicle_gravity,
            free=self.free_dofs,
            wheel_load=self.wheel_load,
            rigid_wheel=rig,
            rigid_dof=self.wheel_dof[rig],
            contact_wheel=con,
            contact_dof=self.wheel_dof[con],
            contact_law=self.contact_law[con],
            contact_parameters=np.ascontiguousarray(self.contact_parameters[con]),
            element_start=elements[0],
            element_column=elements[1],
            element_value=elements[2],
            element_law=self.element_law,
            element_parameters=self.element_parameters,
            rail_wheel=self.rail.wheel,
            rail_side=self.rail.side,
            rail_rows=self.rail.rows,
            rail_creep_rows=self.rail.creep_rows,
            rail_track_gain=self.rail.track_gain,
            rail_creepage_offset=self.rail.creepage_offset,
            rail_gravity=self.rail.gravity,
            rail_law=self.rail.law,
            rail_parameters=self.rail.parameters,
            flange_law=self.rail.flange_law,
            flange_parameters=self.rail.flange_parameters,
            lateral_modes=bool(self.bridge.lateral_shapes is not None and self.rail.size),
            nonlinear=self.nonlinear,
        )
