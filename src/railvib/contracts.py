"""Named kernel contracts: the typed containers the numerical kernels read and write.

They are ``NamedTuple`` types of NumPy arrays and scalars, which numba accepts as arguments and
reads by attribute; nothing is passed or read by position. The vehicle matrices and the force
elements' rows are held by rows of their non-zero entries (:func:`sparse_rows`): a train's
matrices are block-diagonal per vehicle, and the products skipped are exact zeros, so the
arithmetic is that of the dense rows. Each is built in one place:
:attr:`railvib.assembly.CoupledSystem.residual_constants`,
:attr:`railvib.solvers.EffectiveOperator.constants`, :func:`step_inputs` and
:func:`block_outputs`.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ._jit import jitable


class ResidualConstants(NamedTuple):
    """Constants of the residual R(y, ẏ, ÿ, t) (``railvib._kernels.coupled_residual``)."""

    n_modes: int
    speed: float
    time_step: float  # h of the step the laws with a state advance over (inf: a static solve)
    bridge_damping: np.ndarray  # (n,) 2ζω
    bridge_stiffness: np.ndarray  # (n,) ω²
    vehicle_start: np.ndarray  # (n_v + 1,) M, C, K by rows: row d's entries at start[d]:start[d+1]
    vehicle_column: np.ndarray  # their columns (the union of the three patterns, ascending)
    vehicle_mass: np.ndarray  # M, C, K at those entries
    vehicle_damping: np.ndarray
    vehicle_stiffness: np.ndarray
    gravity: np.ndarray  # (n_v,) generalised weights
    free: np.ndarray  # (m,) vehicle DOFs solved for
    wheel_load: np.ndarray  # (W,) constant loads (moving forces), N downward
    rigid_wheel: np.ndarray  # wheels tied to the rail (constraint) ...
    rigid_dof: np.ndarray  # ... and their vehicle DOF
    contact_wheel: np.ndarray  # wheels on a contact force law ...
    contact_dof: np.ndarray  # ... their vehicle DOF,
    contact_law: np.ndarray  # ... law code and
    contact_parameters: np.ndarray  # ... parameter rows (contacts × laws.WIDTH)
    element_start: np.ndarray  # (E + 1,) deflection δ_e = g_e · u of vehicle force elements:
    element_column: np.ndarray  # g_e's non-zero entries at start[e]:start[e+1], their columns
    element_value: np.ndarray  # and values
    element_law: np.ndarray  # (E,) law codes
    element_parameters: np.ndarray  # (E, laws.WIDTH)
    rail_wheel: np.ndarray  # (L,) wheel of each tangential wheel–rail link (its N and position)
    rail_side: np.ndarray  # (L,) +1 left wheel, −1 right wheel
    rail_rows: np.ndarray  # (L, 3, n_v): contact point x, y and yaw over the vehicle DOFs
    rail_creep_rows: np.ndarray  # (L, 3, n_v): creepages from the displacements (−ψ in ξy)
    rail_track_gain: np.ndarray  # (L, 3, 3): creepages per (shift, rail velocity / v, curvature)
    rail_creepage_offset: np.ndarray  # (L, 3): constant creepages (spin of the coned tread)
    rail_gravity: np.ndarray  # (L,) lateral force −N·gain·shift of the inclined normal (1/m)
    rail_law: np.ndarray  # (L,) tangential law codes (laws.TANGENTIAL)
    rail_parameters: np.ndarray  # (L, laws.WIDTH)
    flange_law: np.ndarray  # (L,) law code of the flange on δ = side·shift, −1 for none
    flange_parameters: np.ndarray  # (L, laws.WIDTH)
    lateral_modes: bool  # the structure has lateral shapes at the wheels
    nonlinear: bool  # any law not linear: iterate each step


class SolveConstants(NamedTuple):
    """Constants of the effective solve S d = b (``railvib._effective_solve.effective_solve``)."""

    coupled: np.ndarray  # wheels coupled to the deck: rigid, then contact-law wheels
    n_modes: int
    speed: float
    diagonal: np.ndarray  # (n,) D
    inverse_start: np.ndarray  # S_ff⁻¹ (m × m) by rows of its non-zero entries (sparse_rows)
    inverse_column: np.ndarray
    inverse_value: np.ndarray
    coupling_start: np.ndarray  # H S_ff⁻¹ (r × m) likewise
    coupling_column: np.ndarray
    coupling_value: np.ndarray
    s_ff_inv_p: np.ndarray  # (m, 3r)
    response_start: np.ndarray  # (r + 1,): coupled wheel c moves the rows i at
    response_row: np.ndarray  # response_row[start[c]:start[c+1]] (S_ff⁻¹P[i, c|r+c|2r+c] ≠ 0)
    z: np.ndarray  # (r, 3r)


class StepInputs(NamedTuple):
    """Time-varying inputs over a block of steps: where the wheels are."""

    time: np.ndarray  # (K,) t_k: the wheels are at x_w = v t_k − d_w
    shapes: np.ndarray  # (K, 3, W, n) φ, φ', φ'' at the wheels, or (K, 3, 0, 0) when the
    # kernel evaluates them from the run's WheelShapes
    profile: np.ndarray  # (K, 3, W) r, r', r'' of the rail under the wheels
    modal_load: np.ndarray  # (K, n) prescribed generalised forces
    lateral_shapes: np.ndarray  # (K, 3, W, n) lateral mode shapes at the wheels, or (K, 3, 0, 0)
    lateral_profile: np.ndarray  # (K, 3, W) lateral rail position y, y', y'' under the wheels
    track_curvature: np.ndarray  # (K, W) curvature of the track axis at the wheels (1/m)
    vehicle_load: np.ndarray  # (K, n_v) prescribed vehicle loads (curves: inertia, cant, chords)


TABULATED, SINE, NODAL = 0, 1, 2
"""How the step loop gets the mode shapes at the wheels (:attr:`WheelShapes.kind`)."""


class WheelShapes(NamedTuple):
    """The deck's mode shapes φ_j, φ_j', φ_j'' at the wheels x_w = v t − d_w, evaluated in the
    step loop (``railvib._wheel_shapes.wheel_shapes``); zero off ``extent``.

    * TABULATED: read from ``StepInputs.shapes`` (decks whose shapes are only callables);
    * SINE: φ_j = A_wj sin(k_j x), φ_j' = A_wj k_j cos(k_j x), φ_j'' = −k_j² φ_j; when
      ``harmonic`` (k_j = (j + 1) k_0, as a simply supported span's), sin and cos of (j + 1) k_0 x
      by the angle-addition recurrence from one sin and cos of k_0 x;
    * NODAL: cubic Hermite elements on ``nodes``, φ_j = Σ_l c_wl Σ_a N_a(ξ) V[l, e_la, j] over
      the lines l (the rails of a track, or a beam's bending and c_w = y_w times its torsion),
      N_a the Hermite functions of ``railvib.track.rail.hermite`` on the element holding x.
    """

    kind: int
    harmonic: bool  # SINE with k_j = (j + 1) k_0 (relative 1e-12)
    wheel_distance: np.ndarray  # (W,) d_w
    extent: np.ndarray  # (2,) first and last x (m) where the shapes may be non-zero
    wave_numbers: np.ndarray  # (n,) k_j (SINE)
    amplitude: np.ndarray  # (W, n) A_wj at each wheel's lateral position (SINE)
    nodes: np.ndarray  # (N,) ascending node positions (NODAL)
    element_dofs: np.ndarray  # (lines, N − 1, 4) rows of ``values`` of (w_i, θ_i, w_j, θ_j)
    values: np.ndarray  # (lines, n_dofs, n) V: the modes at each line's DOFs
    wheel_weight: np.ndarray  # (W, lines) c_wl


class RunMaxima(NamedTuple):
    """Summary maxima folded in after every step (a sweep's batched runs; empty arrays: none).

    Deck deflection w = s_i·q at the stations, static deflection s_i·q_s with q_s,j =
    Σ_w φ_j(x_w) ``static_modal[w, j]`` (the step-0 wheel forces over −ω²), deck acceleration
    a_i·q̈ over the modes kept, vehicle accelerations and contact forces; start them at the
    start state's values."""

    station_shapes: np.ndarray  # (S, n) s_i
    acceleration_shapes: np.ndarray  # (S, n) a_i: s_i on the modes kept (cut-off), 0 elsewhere
    static_modal: np.ndarray  # (W, n) −N_w(0) / ω_j²
    deflection: np.ndarray  # (S,) max −w
    static: np.ndarray  # (S,) max −w_static
    acceleration: np.ndarray  # (S,) max |a|
    vehicle_acceleration: np.ndarray  # (n_v,) max |ü|
    min_contact_force: np.ndarray  # (W,)
    max_contact_force: np.ndarray  # (W,)


class StepState(NamedTuple):
    """The integrator's state, updated in place: y, ẏ, ÿ and R_int(y, ẏ) (HHT-α)."""

    y: np.ndarray
    yd: np.ndarray
    ydd: np.ndarray
    r_int: np.ndarray


class Workspace(NamedTuple):
    """What a residual evaluation computes on the way (full vehicle motion, link forces)."""

    u: np.ndarray  # (n_v,)
    ud: np.ndarray
    udd: np.ndarray
    contact_force: np.ndarray  # (W,) compression positive
    contact_gap: np.ndarray  # (W,) δ = z_w − z_rail − r of contact-law wheels (0 elsewhere)
    contact_rate: np.ndarray  # (W,) δ̇
    element_force: np.ndarray  # (E,) F, tension positive
    element_deflection: np.ndarray  # (E,) δ
    element_load: np.ndarray  # (n_v,) Σ_e rows[e] F_e − Σ_l rail_rows[l]ᵀ F_l
    rail_force: np.ndarray  # (L, 3) Fx, Fy, Mz of the rail on the wheel (creep, gravity, flange)
    rail_creepage: np.ndarray  # (L, 3) ξx, ξy, φ
    rail_shift: np.ndarray  # (L,) lateral shift of the wheelset over this wheel's rail
    flange_force: np.ndarray  # (L,) flange law force (≥ 0)
    law_state: np.ndarray  # (E, laws.STATE_WIDTH) committed states of the elements' laws (NaN:
    # relaxed at the current deflection; the static start)
    law_trial: np.ndarray  # (E, laws.STATE_WIDTH) their states at the evaluated deflection


class StepScratch(NamedTuple):
    """Scratch arrays of a step, allocated once per block (kept out of :class:`Workspace`:
    every array of a contract passed to a compiled call costs a reference count)."""

    shapes: np.ndarray  # (3, W, n) φ, φ', φ'' at the wheels at the current step (WheelShapes)
    # the effective solve's factors at the current step (``_kernels.solve_factors``):
    on: np.ndarray  # (W,) int: positions in SolveConstants.coupled of the wheels on the deck
    count: np.ndarray  # (2,) int: [wheels on the deck r_on, 1 when the factors are not finite]
    u: np.ndarray  # (W, n) D⁻¹U: φ_j(x_w) / D_j, rows of the wheels on the deck
    v: np.ndarray  # (W, n) Vᵀ = Z Ξ, likewise
    capacitance: np.ndarray  # (W, W) I + Vᵀ D⁻¹ U (r_on × r_on)
    g: np.ndarray  # (W,) per solve: (H S_ff⁻¹) b_f
    c: np.ndarray  # (n,) per solve: D⁻¹ (b_q − Φ_Wᵀ g)
    rhs: np.ndarray  # (W,) per solve: Vᵀ D⁻¹ c


@jitable
def step_scratch(n_wheels: int, n_modes: int) -> StepScratch:
    return StepScratch(np.zeros((3, n_wheels, n_modes)), np.zeros(n_wheels, dtype=np.int64),
                       np.zeros(2, dtype=np.int64), np.zeros((n_wheels, n_modes)),
                       np.zeros((n_wheels, n_modes)), np.zeros((n_wheels, n_wheels)),
                       np.zeros(n_wheels), np.zeros(n_modes), np.zeros(n_wheels))  # fmt: skip


class BlockOutputs(NamedTuple):
    """Per-step results of a block (leading axis: step); the names of ``StateBlock``'s fields."""

    displacement: np.ndarray  # y
    velocity: np.ndarray  # ẏ
    acceleration: np.ndarray  # ÿ
    vehicle_displacement: np.ndarray  # u (all vehicle DOFs)
    vehicle_velocity: np.ndarray
    vehicle_acceleration: np.ndarray
    contact_force: np.ndarray
    element_force: np.ndarray
    element_deflection: np.ndarray
    rail_force: np.ndarray  # (steps, L, 3)
    rail_creepage: np.ndarray  # (steps, L, 3)
    rail_shift: np.ndarray  # (steps, L)
    flange_force: np.ndarray  # (steps, L)


def sparse_rows(*matrices: np.ndarray) -> tuple[np.ndarray, ...]:
    """(start, column, values of each matrix): the rows of ``matrices`` (same shape) at the
    union of their non-zero patterns, columns ascending within a row."""
    shape = matrices[0].shape
    pattern = np.zeros(shape, dtype=bool)
    for matrix in matrices:
        pattern |= matrix != 0.0
    rows, columns = np.nonzero(pattern)  # row-major: columns ascending in each row
    start = np.zeros(shape[0] + 1, dtype=np.int64)
    np.cumsum(np.bincount(rows, minlength=shape[0]), out=start[1:])
    return (start, columns.astype(np.int64),
            *(np.ascontiguousarray(m[rows, columns], dtype=float) for m in matrices))  # fmt: skip


def workspace(n_vehicle: int, n_wheels: int, n_elements: int, n_rail: int = 0) -> Workspace:
    """A workspace whose law states are relaxed (NaN): the first evaluation places them."""
    from .laws import STATE_WIDTH

    return Workspace(np.empty(n_vehicle), np.empty(n_vehicle), np.empty(n_vehicle),
                     np.empty(n_wheels), np.zeros(n_wheels), np.zeros(n_wheels),
                     np.empty(n_elements), np.empty(n_elements), np.empty(n_vehicle),
                     np.zeros((n_rail, 3)), np.zeros((n_rail, 3)), np.zeros(n_rail),
                     np.zeros(n_rail), np.full((n_elements, STATE_WIDTH), np.nan),
                     np.full((n_elements, STATE_WIDTH), np.nan))  # fmt: skip


def block_outputs(steps: int, n_y: int, n_vehicle: int, n_wheels: int,
                  n_elements: int, n_rail: int = 0) -> BlockOutputs:  # fmt: skip
    def rows(*width: int) -> np.ndarray:
        return np.empty((steps, *width))

    return BlockOutputs(*(rows(n_y) for _ in range(3)), *(rows(n_vehicle) for _ in range(3)),
                        rows(n_wheels), rows(n_elements), rows(n_elements), rows(n_rail, 3),
                        rows(n_rail, 3), rows(n_rail), rows(n_rail))  # fmt: skip


def no_maxima(n_modes: int) -> RunMaxima:
    """Maxima that fold nothing (a recorded run)."""
    none = np.zeros((0, n_modes))
    return RunMaxima(none, none.copy(), none.copy(), *(np.zeros(0) for _ in range(6)))


class BatchInputs(NamedTuple):
    """Inputs of the batched moving-force sweep kernel (``studies._batch_kernel``), one run s
    per speed, on the time grid t_k = start_time + k time_step. The load rows come either from
    ``force`` or, with ``sine_forcing``, from the closed-form sine shapes evaluated in the step
    loop (``force`` is then (S, 0, n))."""

    sine_forcing: bool
    force: np.ndarray  # (S, K, n) Σ_w P_w φ_j(x_w(t_k)) − prescribed modal loads
    start_time: np.ndarray  # (S,) t_0 of each run
    speed: np.ndarray  # (S,) m/s
    wheel_distance: np.ndarray  # (W,) d_w behind the first wheel: x_w = v t − d_w
    wheel_load: np.ndarray  # (W,) P_w (N, z up: a weight is negative)
    wheel_lateral: np.ndarray  # (W,) y_w
    deck_extent: np.ndarray  # (2,) the x where the shapes can be non-zero
    wave_numbers: np.ndarray  # (n,) k_j: φ_j = (a_j + y b_j) sin(k_j x) on the deck
    amplitudes: np.ndarray  # (n,) a_j
    per_lateral: np.ndarray  # (n,) b_j
    damping: np.ndarray  # (n,) 2ζω
    stiffness: np.ndarray  # (n,) ω²
    diagonal: np.ndarray  # (S, n) 1 + (1+α)(γh 2ζω + βh²ω²)
    time_step: np.ndarray  # (S,)
    alpha: float  # HHT-α
    n_steps: np.ndarray  # (S,)
    shapes: np.ndarray  # (stations, n) deck displacement
    acceleration_shapes: np.ndarray  # (stations, n): the modes kept for the acceleration


class BatchMaxima(NamedTuple):
    """Maxima the batched kernel writes, (S, stations) each."""

    deflection: np.ndarray  # max −w
    static: np.ndarray  # max −w_static
    acceleration: np.ndarray  # max |a|
