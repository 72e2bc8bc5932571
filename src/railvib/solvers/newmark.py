"""Fixed-step Newmark-family integration of the coupled system (acceleration form).

HHT-α (Hilber, Hughes & Taylor 1977, Earthq. Eng. Struct. Dyn. 5:283) with α ∈ [−1/3, 0],
β = (1 − α)²/4, γ = 1/2 − α; α = 0 is average-acceleration Newmark (trapezoidal rule):

    ỹ = y_n + h ẏ_n + h²(1/2 − β) ÿ_n,   ỹ' = ẏ_n + h(1 − γ) ÿ_n
    M a + (1 + α) R_int(y_{n+1}, ẏ_{n+1}, t_{n+1}) − α R_int(y_n, ẏ_n, t_n) = 0
    y_{n+1} = ỹ + βh² a,   ẏ_{n+1} = ỹ' + γh a,   ÿ_{n+1} = a

where R_int(y, ẏ, t) = R(y, ẏ, 0, t). Because R is linear in (y, ẏ, ÿ) at fixed t, one solve
with S = M + (1 + α)(γh C + βh² K) per step is exact for linear laws; nonlinear laws iterate
(modified Newton with S at their static tangents). The run starts from :func:`initial_state`:
static equilibrium on the rail under the wheels, bridge and sprung parts at rest, the wheels
moving with the rail (on a smooth rail before the bridge: at rest).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from .._kernels import MAX_CONTACT_ITERATIONS, advance_block, compiled_advance_block
from ..assembly import CoupledSystem, Kinematics, WheelPoints
from ..assembly.system import FORCE
from ..contracts import TABULATED, RunMaxima, StepState, block_outputs, no_maxima, workspace
from ..errors import NumericalError
from ..irregularity import warn_resolution
from ..limits import check_steps, values_per_step
from .effective_operator import EffectiveOperator
from .time_step import checked_time_step, governing_limit


@dataclass(frozen=True)
class State:
    step: int
    time: float
    displacement: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    kinematics: Kinematics


@dataclass(frozen=True)
class StateBlock:
    """Consecutive states as arrays with a leading time axis (what the integrator produces)."""

    first_step: int
    time: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    vehicle_displacement: np.ndarray
    vehicle_velocity: np.ndarray
    vehicle_acceleration: np.ndarray
    contact_force: np.ndarray
    element_force: np.ndarray
    element_deflection: np.ndarray
    rail_force: np.ndarray  # (K, L, 3) of the tangential wheel–rail links
    rail_creepage: np.ndarray
    rail_shift: np.ndarray  # (K, L)
    flange_force: np.ndarray
    wheel_position: np.ndarray
    wheel_irregularity: np.ndarray

    def states(self) -> Iterator[State]:
        for k, t in enumerate(self.time):
            kin = Kinematics(
                self.wheel_position[k], self.vehicle_displacement[k], self.vehicle_velocity[k],
                self.vehicle_acceleration[k], self.contact_force[k], self.element_force[k],
                self.element_deflection[k], rail_force=self.rail_force[k],
                rail_creepage=self.rail_creepage[k], rail_shift=self.rail_shift[k],
                flange_force=self.flange_force[k],
            )  # fmt: skip
            yield State(self.first_step + k, float(t), self.displacement[k], self.velocity[k],
                        self.acceleration[k], kin)  # fmt: skip


STATIC_MASS_WEIGHT = 1e-6
"""w (1/s²) of the static operator K + w M when some DOF has no static stiffness."""


def static_state(system: CoupledSystem, time: float, *, compiled: bool = True) -> np.ndarray:
    """y solving R(y, 0, 0, t) = 0: static equilibrium under gravity and the moving loads, the
    vehicles on the rail under their wheels."""
    points = system.wheel_points(time)
    zero = np.zeros(len(system.dof_names))
    return _equilibrium(system, time, points, zero, zero, _on_the_rail(system, points),
                        compiled=compiled)[0]  # fmt: skip


def initial_state(
    system: CoupledSystem, time: float, *, compiled: bool = True
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(y, ẏ, ÿ) the run starts from (docs/theory/coupled_system.md, "The initial state").

    The bridge and the vehicle DOFs not in contact are at rest; every wheel on a contact law
    moves with the rail point under it, as a rigid contact's wheel does: ż_w = vφ'ᵀq + v r',
    z̈_w = v²φ''ᵀq + v² r'' (q̇ = q̈ = 0), and y solves R(y, ẏ, ÿ, t) = 0. On a smooth rail off
    the deck this is the state at rest; on a rough rail a wheel at rest would hit the rail
    rising at v r' (an impact whose force grows as √k with the contact stiffness)."""
    return _initial_state(system, time, system.wheel_points(time), compiled=compiled)[:3]


def _initial_state(
    system: CoupledSystem, time: float, points: WheelPoints, *, compiled: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray, Kinematics]:
    """(y, ẏ, ÿ, kinematics of R(y, ẏ, ÿ, t)) of :func:`initial_state`, the wheels at
    ``points`` (``system.wheel_points(time)``)."""
    n_y, n = len(system.dof_names), system.n_modes
    yd, ydd = np.zeros(n_y), np.zeros(n_y)
    y, kin = _equilibrium(system, time, points, yd, ydd, _on_the_rail(system, points),
                          compiled=compiled)  # fmt: skip
    contacts = system.contact_wheels
    rows = n + np.searchsorted(system.free_dofs, system.wheel_dof[contacts])
    v = system.speed
    for _ in range(MAX_CONTACT_ITERATIONS if contacts.size else 0):
        q = y[:n]
        velocity = v * (points.slope[contacts] @ q + points.profile_slope[contacts])
        acceleration = v**2 * (points.curvature[contacts] @ q + points.profile_curvature[contacts])
        if np.array_equal(velocity, yd[rows]) and np.array_equal(acceleration, ydd[rows]):
            break
        yd[rows], ydd[rows] = velocity, acceleration
        y, kin = _equilibrium(system, time, points, yd, ydd, y, compiled=compiled)
    return y, yd, ydd, kin


def _on_the_rail(system: CoupledSystem, points: WheelPoints) -> np.ndarray:
    """A first guess of the static y: the bridge undeflected and every vehicle standing on the
    rail under its wheels (wheel DOFs raised by the rail profile r(x_w) from their static
    position on level ground, wheelsets that steer shifted onto their rails' mean lateral
    position, the other DOFs following through the vehicle's stiffness). From
    y = 0 instead, a wheel on a rough rail would be pressed into it by the profile itself
    (millimetres, against 0.1 mm of static Hertz compression)."""
    u = system.vehicle_static_displacement.copy()
    wheels = np.flatnonzero(system.wheel_kind != FORCE)
    dofs, rise = system.wheel_dof[wheels], points.profile[wheels]
    lateral = _wheelset_lateral_dofs(system)  # wheelsets that steer: over their rails
    if lateral:
        shifts = {d: [] for d in lateral.values()}
        for c, d in lateral.items():
            shifts[d].append(points.lateral_profile[0, system.rail.wheel[c]])
        dofs = np.concatenate([dofs, list(shifts)]).astype(int)
        rise = np.concatenate([rise, [np.mean(v) for v in shifts.values()]])
    others = np.setdiff1d(system.free_dofs, dofs)
    k = system.tangent_matrices()[0]
    u[dofs] += rise
    if others.size and dofs.size:
        u[others] -= np.linalg.lstsq(k[np.ix_(others, others)], k[np.ix_(others, dofs)] @ rise,
                                     rcond=None)[0]  # fmt: skip
    y = np.zeros(len(system.dof_names))
    y[system.n_modes :] = u[system.free_dofs]
    return y


def _wheelset_lateral_dofs(system: CoupledSystem) -> dict[int, int]:
    """Rail link → the vehicle DOF its lateral row moves alone (a wheelset's lateral)."""
    out = {}
    for c in range(system.rail.size):
        moved = np.flatnonzero(system.rail.rows[c, 1])
        if moved.size == 1 and system.rail.rows[c, 1, moved[0]] == 1.0:
            out[c] = int(moved[0])
    return out


def _equilibrium(system: CoupledSystem, time: float, points: WheelPoints, yd: np.ndarray,
                 ydd: np.ndarray, y: np.ndarray, *,
                 compiled: bool) -> tuple[np.ndarray, Kinematics]:  # fmt: skip
    """(y, kinematics of R(y, ẏ, ÿ, t) there): y solving R(y, ẏ, ÿ, t) = 0 at fixed ẏ, ÿ
    from the guess ``y``, to
    |R| ≤ 1e-9 (1 + largest static wheel load): one solve for linear laws, Newton iterations
    with the laws' tangents at the current state for nonlinear ones (a contact that does not
    press keeps its static tangent, so a lifted wheel is still held). Piecewise-linear laws
    (a flange touching on one iterate, free on the next) would make Newton cycle: a step that
    would carry a free flange past its onset stops at the onset (the next step has its
    tangent), and a step that raises the largest residual is halved (up to 8 times). Motions
    that nothing holds statically (a coupled train's longitudinal motion: no load moves them
    either; :attr:`CoupledSystem.mechanisms`) make K singular: the operator then adds a
    vanishing mass term w M (w = 1e-6 s⁻²)."""
    scale = 1.0 + float(np.abs(system.wheel_static_load).max(initial=0.0))
    w_m = STATIC_MASS_WEIGHT if system.mechanisms else 0.0
    operator = EffectiveOperator(system, w_m, 0.0, 1.0)
    residual, kin = system.residual(points, y, yd, ydd, compiled=compiled)
    for _ in range(MAX_CONTACT_ITERATIONS):
        size = np.max(np.abs(residual), initial=0.0)
        if size <= 1e-9 * scale or not np.all(np.isfinite(y)):
            return y, kin  # a non-finite state is reported by the caller with its DOF
        if system.nonlinear:
            contact, element, flange = system.law_tangents(kin)
            contact = np.where(contact == 0.0, system.contact_tangent, contact)
            operator = EffectiveOperator(system, w_m, 0.0, 1.0,
                                         tangents=(contact, element, flange))  # fmt: skip
        step = operator.solve(points, residual, compiled=compiled)
        if system.rail.size:  # stop where a free flange would touch (then its tangent acts)
            _, trial_kin = system.residual(points, y - step, yd, ydd, compiled=compiled)
            step = step * system.rail.step_to_flange(kin.rail_shift, trial_kin.rail_shift)
        for _ in range(9 if system.nonlinear else 1):
            trial = y - step
            trial_residual, trial_kin = system.residual(points, trial, yd, ydd,
                                                        compiled=compiled)  # fmt: skip
            if np.max(np.abs(trial_residual), initial=0.0) < size:
                break
            step = 0.5 * step
        y, residual, kin = trial, trial_residual, trial_kin
    worst = system.dof_names[int(np.argmax(np.abs(residual)))]
    raise NumericalError("static equilibrium with the force laws did not converge", time=time,
                         step=0, dof=worst)  # fmt: skip


def _step_source(system: CoupledSystem, given: float | None, time_step: float) -> str:
    """What set the step, for messages: the given ``solver.time_step`` or the field behind
    the default (``irregularity.defects[0].length``)."""
    if given is not None:
        return f"solver.time_step = {time_step:.6g} s"
    limit = governing_limit(system)
    return (f"the default solver.time_step {time_step:.6g} s (set by the {limit.source} at "
            f"{limit.frequency:.6g} Hz)")  # fmt: skip


@dataclass(frozen=True)
class RunGrid:
    """The time grid of a run: t_k = ``start_time`` + k ``time_step``, k = 0 … ``n_steps``."""

    start_time: float
    time_step: float
    n_steps: int

    def times(self) -> np.ndarray:
        """t_0 … t_n as an array."""
        return self.start_time + self.time_step * np.arange(self.n_steps + 1)


def run_grid(system: CoupledSystem, time_step: float | None = None) -> RunGrid:
    """The grid a run of ``system`` steps on (the :class:`StateStream`'s): the given
    ``time_step`` (else ``solver.time_step``, else the default rule) checked against the
    frequencies the outputs need (:func:`checked_time_step`), the irregularity's resolution
    warned about, and the run refused (ModelError) when it exceeds ``solver.max_steps`` or
    ``solver.max_memory``. A batched sweep reads only this of each speed's run."""
    given = system.solver.time_step if time_step is None else time_step
    step = checked_time_step(system, given)
    if system.irregularity is not None:
        warn_resolution(system.irregularity, system.speed, step)
    check_steps(
        system.solver, speed=system.speed, span=system.bridge.length,
        train_length=float(system.wheel_distance.max(initial=0.0)), time_step=step,
        values_per_step=values_per_step(system),
        step_source=lambda: _step_source(system, given, step),
    )  # fmt: skip
    start = system.start_time
    return RunGrid(start, step, int(np.ceil((system.end_time - start) / step - 1e-9)))


class StateStream:
    """The states of a run from ``start_time`` to ``end_time``, one per step.

    Iterating yields :class:`State` objects; :meth:`blocks` yields the same states as
    :class:`StateBlock` arrays (faster to consume). ``compiled=False`` runs the plain-Python
    reference path of the same step function.
    """

    block_size = 1024

    def __init__(
        self, system: CoupledSystem, time_step: float | None = None, *, compiled: bool = True
    ) -> None:
        self.system = system
        grid = run_grid(system, time_step)
        self.time_step, self.n_steps = grid.time_step, grid.n_steps
        self.start_time, self.times = grid.start_time, grid.times()
        self.alpha = system.solver.hht_alpha
        self.compiled = compiled

    def __len__(self) -> int:
        return self.n_steps + 1

    def __iter__(self) -> Iterator[State]:
        for block in self.blocks():
            yield from block.states()

    def blocks(self) -> Iterator[StateBlock]:
        """The run as :class:`StateBlock` arrays: the start state, then blocks of
        :attr:`block_size` steps."""
        y, yd, ydd, r_int, start, kin = self._start()
        yield StateBlock(0, self.times[:1], y[None], yd[None], ydd[None],
                         kin.vehicle_displacement[None], kin.vehicle_velocity[None],
                         kin.vehicle_acceleration[None], kin.contact_force[None],
                         kin.element_force[None], kin.element_deflection[None],
                         kin.rail_force[None], kin.rail_creepage[None], kin.rail_shift[None],
                         kin.flange_force[None], start.position[None],
                         start.profile[None])  # fmt: skip
        state = StepState(y.copy(), yd.copy(), ydd.copy(), r_int.copy())
        for first, times, points, outputs in self._steps(state, kin, no_maxima(self.system.n_modes),
                                                         record=True):  # fmt: skip
            yield StateBlock(first, times, **outputs._asdict(), wheel_position=points.position,
                             wheel_irregularity=points.profile)

    def start_state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, Kinematics]:
        """(y, ẏ, ÿ, kinematics) at the first instant (see :func:`initial_state`)."""
        y, yd, ydd, _, _, kin = self._start()
        return y, yd, ydd, kin

    def fold_maxima(self, maxima: RunMaxima) -> None:
        """Advance the whole run without recording it, folding every step into ``maxima``
        (:class:`~railvib.contracts.RunMaxima`, started at the start state's values; the
        batched sweeps of vehicles with DOFs). The steps are those :meth:`blocks` takes, by the
        same kernel; a step that fails is re-run recorded, to raise the error with its DOF."""
        y, yd, ydd, r_int, _, kin = self._start()
        state = StepState(y.copy(), yd.copy(), ydd.copy(), r_int.copy())
        for _ in self._steps(state, kin, maxima, record=False):
            pass

    def _start(self):
        """(y, ẏ, ÿ, R_int, wheel points, kinematics) at the first instant."""
        system, t0 = self.system, self.times[0]
        start = system.wheel_points(t0)
        y, yd, ydd, kin = _initial_state(system, t0, start, compiled=self.compiled)
        if not np.all(np.isfinite(y)):
            self._fail(0, y, "non-finite static equilibrium")
        r_int, _ = system.residual(start, y, yd, np.zeros_like(y), compiled=self.compiled)
        return y, yd, ydd, r_int, start, kin

    def _steps(self, state: StepState, start: Kinematics, maxima: RunMaxima, *, record: bool):
        """(first step, times, wheel points, outputs) of each block advanced from ``state``
        (outputs without rows unless ``record``); raises NumericalError on a failed step."""
        system, h, alpha = self.system, self.time_step, self.alpha
        beta, gamma = (1 - alpha) ** 2 / 4, 0.5 - alpha
        w_c, w_k = (1 + alpha) * gamma * h, (1 + alpha) * beta * h**2
        solve_constants = EffectiveOperator(system, 1.0, w_c, w_k).constants
        step_block = compiled_advance_block() if self.compiled else advance_block
        sizes = (state.y.size, len(system.vehicle_dofs), len(system.wheel_names),
                 len(system.element_names), system.rail.size)  # fmt: skip
        work = workspace(*sizes[1:])
        work.law_state[:] = start.law_state  # laws with a state: relaxed at the static start
        constants, shapes = system.step_constants(h), system.wheel_shapes
        tabulated = shapes.kind == TABULATED
        for first in range(1, self.n_steps + 1, self.block_size):
            times = self.times[first : first + self.block_size]
            points = system.wheel_points_block(times, shapes=tabulated)
            outputs = block_outputs(times.size if record else 0, *sizes)
            bad = step_block(state, points.step_inputs(), h, alpha, constants, solve_constants,
                             shapes, work, outputs, maxima)  # fmt: skip
            if bad != -1 and not record:
                for _ in self.blocks():  # the same steps, recorded: raises with the DOF
                    pass
            if bad >= 0:
                self._fail(first + bad, outputs.acceleration[bad], "non-finite acceleration")
            if bad <= -2:
                self._not_converged(first - 2 - bad, state)
            if record:
                self._check_finite(first, times, outputs)
            yield first, times, points, outputs

    def _check_finite(self, first: int, times: np.ndarray, outputs) -> None:
        """NumericalError at the first non-finite state or contact/element force of a block."""
        system = self.system
        done = times.size
        for name in ("displacement", "velocity", "acceleration"):
            values = getattr(outputs, name)[:done]
            if not np.isfinite(values).all():
                k = int(np.flatnonzero(~np.isfinite(values).all(axis=1))[0])
                self._fail(first + k, values[k], f"non-finite {name}")
        for name in ("contact_force", "element_force"):
            values = getattr(outputs, name)[:done]
            if values.size and not np.isfinite(values).all():
                k, j = (int(i[0]) for i in np.nonzero(~np.isfinite(values)))
                names = system.wheel_names if name == "contact_force" else system.element_names
                raise NumericalError(f"non-finite {name.replace('_', ' ')} on {names[j]}",
                                     time=float(self.times[first + k]), step=first + k,
                                     dof=names[j])  # fmt: skip

    def _not_converged(self, step: int, state: StepState) -> None:
        """NumericalError for force-law iterations that did not converge at ``step``: the
        residual is recomputed at the last iterate to name the DOF with the largest residual
        and, with contact laws, the wheel with the largest residual on its DOF."""
        system = self.system
        where = ""
        dof = None
        try:
            points = system.wheel_points(float(self.times[step]))
            residual, kin = system.residual(points, state.y, state.yd, state.ydd,
                                            compiled=self.compiled)  # fmt: skip
            size = np.nan_to_num(np.abs(residual), nan=np.inf)
            dof = system.dof_names[int(np.argmax(size))]
            contacts = system.contact_wheels
            if contacts.size:
                rows = system.n_modes + np.searchsorted(system.free_dofs,
                                                        system.wheel_dof[contacts])  # fmt: skip
                w = int(contacts[int(np.argmax(size[rows]))])
                force = float(kin.contact_force[w])
                where = (f" on wheel {system.wheel_names[w]} (contact force {force:.6g} N, "
                         f"residual {float(size[rows].max()):.3g} N)")  # fmt: skip
        except Exception:  # noqa: BLE001 - naming is best effort; the failure is reported
            pass
        raise NumericalError(
            f"force-law iterations did not converge in {MAX_CONTACT_ITERATIONS} iterations"
            f"{where} (a stiff contact or stop: try a smaller solver.time_step)",
            time=float(self.times[step]), step=step, dof=dof,
        )  # fmt: skip

    def _fail(self, step: int, values: np.ndarray, what: str) -> None:
        finite = np.isfinite(values)
        dof = self.system.dof_names[int(np.flatnonzero(~finite)[0])] if not finite.all() else None
        raise NumericalError(what, time=float(self.times[step]), step=step, dof=dof)


def integrate(
    system: CoupledSystem, time_step: float | None = None, *, compiled: bool = True
) -> StateStream:
    """States of the coupled system over the run (a lazy stream; iterate to advance): Newmark /
    HHT-α, or the Runge–Kutta stream of :mod:`railvib.solvers.runge_kutta` for
    ``solver.method`` dop853 or rk45."""
    if system.solver.runge_kutta:
        from .runge_kutta import RungeKuttaStream

        return RungeKuttaStream(system, time_step, compiled=compiled)
    return StateStream(system, time_step, compiled=compiled)
