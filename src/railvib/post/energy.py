"""Energy balance of a run: the work of every force against the energy stored and dissipated.

With the recorded samples n = 0 … N−1 (increments Δ, step means X̄ = (X_n + X_n+1)/2), every
force F acting through a coordinate s does the work Σ_n F̄ Δs (trapezoidal quadrature in the
displacement), dampers included: their dissipation ∫u̇ᵀCu̇ dt is Σ Δuᵀ C ū̇. Terms, each
cumulated from the first sample (J; docs/theory/energy.md):

* vehicle: kinetic ½u̇ᵀMu̇ and elastic ½uᵀKu of the linear suspension (K's symmetric part, from
  the unstrained state), both as changes; the dampers' dissipation; the work of
  gravity Σ gᵀΔu, of the prescribed vehicle loads (curves) and of K's skew part, if any;
* force elements: the work absorbed Σ F̄_e Δδ_e, its recoverable part U_e(δ) − U_e(δ_0) with
  U_e = ∫F_e(δ, 0) dδ the potential of the law at rest, and the rest, dissipated;
* structure (deck or track modes, unit modal masses): ½Σ(q̇² + ω²q²) and ∫Σ 2ζω q̇² dt; the work
  of the prescribed modal loads (radial wheel forces);
* wheel–rail contact: the work of N on the vehicle, Σ N̄ Δu_w, and on the structure,
  −Σ Δqᵀ(ΦᵀN)‾ (moving forces: the only input of a moving-force run); the contact law's own
  absorbed energy −Σ N̄ Δδ (recoverable part as for the elements); the rest, the work of the
  moving contact points Σ N̄ Δz_c − Σ Δqᵀ(ΦᵀN)‾ (z_c the rail under the wheel): ∫N v ∂z_c/∂x dt,
  the energy the traction at constant speed puts in over a deflected or uneven rail;
* tangential wheel–rail links: the work of their creep, gravitational and flange forces on the
  vehicle and on the deck's lateral modes.

The residual R = Δ(stored) + dissipated − work in is zero for exact integration. The
average-acceleration Newmark method makes it zero to round-off for a linear system of free DOFs,
damped or not, and to the iterations' tolerance with nonlinear laws: its Δu = h ū̇ and
Δu̇ = h ü‾ make the quadrature in displacement exact. Rigidly constrained wheels with mass and
Runge–Kutta outputs leave O(h²); HHT-α's numerical dissipation shows as a negative R. A rigid
wheel follows the rail's slope: where that jumps (a profile's kink, the ends of a deck that
deflects) its velocity jumps by v Δ(slope) and its kinetic energy by ½ m v² Δ(slope)² with no
force doing the work (an impact the rigid contact does not resolve), which R shows. R's scale
is the largest magnitude any term reaches, at least ``SCALE_FLOOR`` times the static strain and
gravity energies (a run where nothing moves).

The terms are sums over the steps, so :class:`EnergyAccumulator` books them window by window
(:func:`window_samples`, each window starting from the last sample of the one before): a run is
balanced while it streams (:func:`railvib.record`), in a working set bounded independently of
its length, with the same windows whether the samples come from the integrator's blocks or from
a recorded Dataset.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np
import xarray as xr

from ..errors import ModelError
from ..laws import LAWS

if TYPE_CHECKING:
    from ..assembly import CoupledSystem

CHUNK = 2048
"""Samples per window of the balance at most (:func:`window_samples`)."""

WINDOW_BYTES = 32 * 2**20
"""Bytes of modal samples (q, q̇ and the contact forces' two modal loads) per window at most."""

LATERAL_BYTES = 64 * 2**20
"""Bytes of lateral deck shapes at the wheels evaluated at once (bounds the working set)."""

SCALE_FLOOR = 1e-9
"""The energy scale is at least this fraction of the static strain and gravity energies."""

STORED = ("vehicle_kinetic", "suspension_elastic", "structure_energy")
DISSIPATED = ("suspension_dissipation", "structure_dissipation", "element_work", "contact_work")
INPUTS = ("gravity_work", "vehicle_load_work", "modal_load_work", "moving_contact_work",
          "moving_force_work", "rail_link_work", "circulatory_work")  # fmt: skip


class EnergyInputs(NamedTuple):
    """The samples the balance needs, arrays with a leading time axis."""

    time: np.ndarray
    u: np.ndarray  # vehicle displacement (t, n_v)
    ud: np.ndarray
    force: np.ndarray  # contact force (t, W)
    q: np.ndarray  # modal displacement (t, n)
    qd: np.ndarray
    rail_force: np.ndarray  # (t, L, 3) of the tangential links: F_x, F_y, M_z
    element_force: np.ndarray  # (t, E)
    element_deflection: np.ndarray
    height: np.ndarray  # φ(x_w)ᵀq (t, W): the deflected rail under the wheels, no profile
    on_modes: np.ndarray  # (t, 2, n): −Σ_w N_w φ(x_w) of the moving forces, of the others

    @classmethod
    def of_block(cls, block, n_modes: int, on_modes: np.ndarray,
                 height: np.ndarray) -> EnergyInputs:  # fmt: skip
        """From an integrator's :class:`~railvib.solvers.StateBlock` and its wheel terms
        (:meth:`CoupledSystem.wheel_contractions` with :func:`contact_weights`)."""
        return cls(block.time, block.vehicle_displacement, block.vehicle_velocity,
                   block.contact_force, block.displacement[:, :n_modes],
                   block.velocity[:, :n_modes], block.rail_force, block.element_force,
                   block.element_deflection, height, on_modes)  # fmt: skip

    @classmethod
    def of_dataset(cls, ds: xr.Dataset, system: CoupledSystem, part: slice) -> EnergyInputs:
        """From the samples ``part`` of a recorded run (the channels :func:`needed_channels`)."""
        at = ds.isel(time=part)
        t = at.time.values
        zeros = np.zeros((t.size, 0))
        q = at.bridge_modal_displacement.values if system.n_modes else zeros
        qd = at.bridge_modal_velocity.values if system.n_modes else zeros
        rail = np.zeros((t.size, 0, 3))
        if system.rail.size:
            rail = np.stack([at.creep_force.sel(direction="longitudinal").values,
                             at.contact_force_lateral.values, at.creep_moment.values], axis=-1)
        elements = ((at.element_force.values, at.element_deflection.values)
                    if system.element_names else (zeros, zeros))  # fmt: skip
        force = at.contact_force.values
        height, on_modes, _ = system.wheel_contractions(
            system.wheel_positions(t[:, None]), q=q, weights=contact_weights(system, force))
        return cls(t, at.vehicle_displacement.values, at.vehicle_velocity.values, force, q, qd,
                   rail, *elements, height, on_modes)  # fmt: skip


def contact_weights(system: CoupledSystem, force: np.ndarray) -> np.ndarray:
    """(t, 2, W): −N_w on the moving forces (row 0) and on the wheels with a DOF (row 1), zero
    elsewhere: the weights of :meth:`CoupledSystem.wheel_contractions` that give
    :attr:`EnergyInputs.on_modes`."""
    from ..assembly.system import FORCE

    is_force = system.wheel_kind == FORCE
    return np.stack([np.where(is_force, -force, 0.0), np.where(is_force, 0.0, -force)], axis=1)


def window_samples(system: CoupledSystem) -> int:
    """Samples per window of the balance of ``system``: ``CHUNK``, halved (down to 64) until
    the window's 4 n modal values per sample fit ``WINDOW_BYTES``. It depends on the system
    alone, so the windows' edges do not depend on how samples arrive."""
    size = CHUNK
    while size > 64 and size * 4 * 8 * system.n_modes > WINDOW_BYTES:
        size //= 2
    return size


def needed_channels(system: CoupledSystem) -> list[str]:
    """The channels :func:`energy_balance` reads from a run of ``system``."""
    names = ["vehicle_displacement", "vehicle_velocity", "contact_force"]
    if system.n_modes:
        names += ["bridge_modal_displacement", "bridge_modal_velocity"]
    if system.rail.size:
        names += ["creep_force", "contact_force_lateral", "creep_moment"]
    if system.element_names:
        names += ["element_force", "element_deflection"]
    return names


def step_work(force: np.ndarray, displacement: np.ndarray) -> np.ndarray:
    """Σ F̄ Δs cumulated from the first sample (axis 0; sums over any further axes of equal
    shape), the trapezoidal rule in the displacement; zero without a force (the samples are
    finite: the integrator checks them)."""
    if not force.any():
        return np.zeros(force.shape[0])
    steps = force.shape[0] - 1
    total = (force[1:] + force[:-1]).reshape(steps, -1)
    change = np.diff(displacement, axis=0).reshape(steps, -1)
    increments = 0.5 * np.einsum("ti,ti->t", total, change)
    return np.concatenate([[0.0], np.cumsum(increments)])


def recoverable_energy(code: int, parameters: np.ndarray, row: int,
                       deflection: np.ndarray, points: int = 4001) -> np.ndarray:  # fmt: skip
    """U(δ(t)) − U(δ(0)) with U = ∫F(δ, 0) dδ the potential of the law ``code`` at rest (row
    ``row`` of the parameter table), by the trapezoidal rule on ``points`` deflections spanning
    the run's (zero for a purely dissipative law such as friction)."""
    law = LAWS[int(code)]
    low, high = float(deflection.min()), float(deflection.max())
    if high == low:
        return np.zeros(deflection.shape)
    grid = np.linspace(low, high, points)
    force = np.array([law.force(parameters, row, s, 0.0) for s in grid])
    potential = np.concatenate([[0.0], np.cumsum(0.5 * (force[1:] + force[:-1]) * np.diff(grid))])
    values = np.interp(deflection, grid, potential)
    return values - values[0]


def element_recoverable(system: CoupledSystem, e: int, force: np.ndarray,
                        deflection: np.ndarray) -> np.ndarray:  # fmt: skip
    """The recoverable energy of force element ``e`` over time: for a law with a state, what
    its internal spring holds (the law's ``stored_energy`` of the recorded force), else
    :func:`recoverable_energy` of its deflection."""
    law = LAWS[int(system.element_law[e])]
    if getattr(law, "STATE", 0):
        stored = law.stored_energy(force, system.element_parameters[e])
        return stored - stored[0]
    return recoverable_energy(system.element_law[e], system.element_parameters, e, deflection)


def _at_wheels(system: CoupledSystem, times: np.ndarray, lateral_force: np.ndarray | None):
    """Part by part over time (``LATERAL_BYTES`` of lateral shapes at a time): the rail
    profile r under the wheels (time, wheel), the generalised forces of the tangential links'
    lateral forces on the modes, of the prescribed modal loads, and the prescribed vehicle
    loads."""
    n = system.n_modes
    profile = np.empty((times.size, len(system.wheel_names)))
    rail_modes, modal_load = np.zeros((times.size, n)), np.zeros((times.size, n))
    vehicle_load = np.zeros((times.size, len(system.vehicle_dofs)))
    rows = max(1, LATERAL_BYTES // (8 * 3 * max(profile.shape[1], 1) * max(n, 1)))
    for start in range(0, times.size, rows):
        part = slice(start, start + rows)
        points = system.wheel_points_block(times[part], shapes=False)
        profile[part] = points.profile
        if lateral_force is not None and points.lateral_shapes.shape[-1] == n and n:
            shapes = points.lateral_shapes[:, 0][:, system.rail.wheel]  # (t, L, n)
            rail_modes[part] = -np.einsum("tcj,tc->tj", shapes, lateral_force[part])
        modal_load[part] = points.modal_load
        vehicle_load[part] = points.vehicle_load
    return profile, rail_modes, modal_load, vehicle_load


def window_terms(system: CoupledSystem, w: EnergyInputs) -> tuple[dict[str, np.ndarray],
                                                                  np.ndarray]:  # fmt: skip
    """(terms, gap): every term of the module docstring over the samples of ``w``, counted
    from its first sample (the terms of ``STORED + DISSIPATED + INPUTS``, the contact work on
    the vehicle and on the structure, and ``element_work_each`` (time, element)), and the
    contact-law wheels' gaps (time, wheel) for their recoverable energy."""
    from ..assembly.system import CONTACT, FORCE

    u, ud, q, qd, force = w.u, w.ud, w.q, w.qd, w.force
    mass, damping = system.vehicle_mass, system.vehicle_damping
    stiffness = 0.5 * (system.vehicle_stiffness + system.vehicle_stiffness.T)
    skew = system.vehicle_stiffness - stiffness
    kinetic = 0.5 * np.einsum("ti,ti->t", ud @ mass, ud)
    elastic = 0.5 * np.einsum("ti,ti->t", u @ stiffness, u)
    terms = {
        "vehicle_kinetic": kinetic - kinetic[0],
        "suspension_elastic": elastic - elastic[0],
        "suspension_dissipation": step_work(ud @ damping.T, u),
        "gravity_work": (u - u[0]) @ system.vehicle_gravity,
        "circulatory_work": -step_work(u @ skew.T, u),  # a non-symmetric K's skew part
    }
    lateral = w.rail_force[..., 1] if system.rail.size else None
    profile, rail_modes, modal_load, vehicle_load = _at_wheels(system, w.time, lateral)
    rail, on_modes = w.height + profile, w.on_modes
    terms["vehicle_load_work"] = step_work(vehicle_load, u)
    omega, zeta = system.bridge.circular_frequencies, system.bridge.damping_ratios
    structure = 0.5 * (np.einsum("tj,tj->t", qd, qd) + np.einsum("tj,j,tj->t", q, omega**2, q))
    terms["structure_energy"] = structure - structure[0]
    terms["structure_dissipation"] = step_work(2 * zeta * omega * qd, q)
    terms["modal_load_work"] = step_work(modal_load, q)
    terms["moving_force_work"] = step_work(on_modes[:, 0], q)
    has_dof = np.flatnonzero(system.wheel_kind != FORCE)
    n_on = force[:, has_dof]
    terms["contact_work_on_vehicle"] = step_work(n_on, u[:, system.wheel_dof[has_dof]])
    terms["contact_work_on_structure"] = step_work(on_modes[:, 1], q)
    contact = np.flatnonzero(system.wheel_kind == CONTACT)
    gap = u[:, system.wheel_dof[contact]] - rail[:, contact]
    terms["contact_work"] = step_work(-force[:, contact], gap)
    terms["moving_contact_work"] = (step_work(n_on, rail[:, has_dof])
                                    + terms["contact_work_on_structure"])  # fmt: skip
    terms["rail_link_work"] = np.zeros(w.time.size)
    if lateral is not None:
        rows = system.rail.rows
        on_vehicle = w.rail_force.reshape(w.time.size, -1) @ rows.reshape(-1, rows.shape[-1])
        terms["rail_link_work"] = step_work(on_vehicle, u) + step_work(rail_modes, q)
    each = [step_work(w.element_force[:, e], w.element_deflection[:, e])
            for e in range(w.element_force.shape[1])]  # fmt: skip
    terms["element_work_each"] = np.stack(each, axis=1) if each else np.zeros((w.time.size, 0))
    terms["element_work"] = terms["element_work_each"].sum(axis=1)
    return terms, gap


class EnergyAccumulator:
    """The balance of a run fed sample blocks in time order (:meth:`add`): windows of
    :func:`window_samples`, each term continued from the window before; running maxima give
    the scale and the relative residual. With ``keep``, the terms' histories (and what the
    recoverable energies need) are kept for :meth:`dataset`; without, the working set does
    not grow."""

    def __init__(self, system: CoupledSystem, keep: bool = False) -> None:
        self.system, self.keep = system, keep
        self.window = window_samples(system)
        self._pending: list[EnergyInputs] = []
        self._held = 0  # pending samples
        self._last: EnergyInputs | None = None  # the previous window's last sample
        self._carry: dict[str, np.ndarray] = {}
        self._largest: dict[str, float] = dict.fromkeys(STORED + DISSIPATED + INPUTS, 0.0)
        self._residual = 0.0
        self._static = 0.0
        self._kept: list[tuple[dict[str, np.ndarray], np.ndarray, ...]] = []

    def add(self, inputs: EnergyInputs) -> None:
        """Book the samples ``inputs`` (the run's next ones): the whole windows now, the rest
        copied (the caller's arrays are not held)."""
        self._pending.append(inputs)
        self._held += inputs.time.size
        while self._held >= self.window:
            self._book_next(self.window)
        if self._pending:  # the last piece is what is left of ``inputs``
            self._pending[-1] = EnergyInputs._make(np.array(a) for a in self._pending[-1])

    def _book_next(self, count: int) -> None:
        """Book the next ``count`` pending samples as one window, the previous window's last
        sample first (one copy of the window; the pending blocks are sliced, not copied)."""
        pieces = [] if self._last is None else [self._last]
        skip, taken = len(pieces), 0
        while taken < count:
            piece = self._pending[0]
            take = min(count - taken, piece.time.size)
            pieces.append(EnergyInputs._make(a[:take] for a in piece))
            if take == piece.time.size:
                self._pending.pop(0)
            else:
                self._pending[0] = EnergyInputs._make(a[take:] for a in piece)
            taken += take
        self._held -= count
        window = EnergyInputs._make(np.concatenate(a) for a in zip(*pieces, strict=True))
        self._book(window, skip)

    def _book(self, window: EnergyInputs, skip: int) -> None:
        """Book the samples of ``window`` after its first ``skip`` (the sample booked last)."""
        first = not skip
        now = EnergyInputs._make(a[skip:] for a in window)
        terms, gap = window_terms(self.system, window)
        values = {name: v[skip:] + self._carry.get(name, 0.0) for name, v in terms.items()}
        self._carry = {name: v[-1] for name, v in values.items()}
        self._last = EnergyInputs._make(a[-1:].copy() for a in now)
        if first:
            u0, system = now.u[:1], self.system
            stiffness = 0.5 * (system.vehicle_stiffness + system.vehicle_stiffness.T)
            elastic = 0.5 * ((u0 @ stiffness) * u0).sum()
            self._static = SCALE_FLOOR * (abs(float(elastic))
                                          + abs(float(u0[0] @ system.vehicle_gravity)))
        for name in self._largest:
            self._largest[name] = max(self._largest[name], float(np.abs(values[name]).max()))
        residual = (sum(values[n] for n in STORED + DISSIPATED) - sum(values[n] for n in INPUTS))
        self._residual = max(self._residual, float(np.abs(residual).max()))
        if self.keep:
            self._kept.append((values, now.time, now.element_force, now.element_deflection,
                               gap[skip:]))  # fmt: skip

    def finish(self) -> EnergyAccumulator:
        """Book what is pending (call once, after the last :meth:`add`)."""
        if self._held:
            self._book_next(self._held)
        return self

    @property
    def scale(self) -> float:
        """J: the largest magnitude of any term, at least the static floor."""
        return max([*self._largest.values(), self._static])

    @property
    def residual_relative(self) -> float:
        """max |R| / scale."""
        return self._residual / self.scale if self.scale else 0.0

    def dataset(self) -> xr.Dataset:
        """The terms over time (needs ``keep``; after :meth:`finish`)."""
        from ..assembly.system import CONTACT

        system = self.system
        parts, *kept = zip(*self._kept, strict=True)
        values = {name: np.concatenate([p[name] for p in parts]) for name in parts[0]}
        time, force, deflection, gap = (np.concatenate(a) for a in kept)
        each = values.pop("element_work_each")
        data = {name: ("time", v, {"units": "J"}) for name, v in values.items()}
        contact = np.flatnonzero(system.wheel_kind == CONTACT)
        data["contact_recoverable"] = ("time", sum(
            (recoverable_energy(system.contact_law[w], system.contact_parameters, w, gap[:, i])
             for i, w in enumerate(contact)), np.zeros(time.size)), {"units": "J"})  # fmt: skip
        coords = {"time": time}
        if system.element_names:
            recoverable = np.stack([element_recoverable(system, e, force[:, e],
                                                        deflection[:, e])
                                    for e in range(each.shape[1])], axis=1)  # fmt: skip
            data["element_work_each"] = (("time", "element"), each, {"units": "J"})
            data["element_recoverable"] = (("time", "element"), recoverable, {"units": "J"})
            coords["element"] = np.array(system.element_names, dtype=str)
        out = xr.Dataset(data, coords=coords)
        residual = (sum(out[n] for n in STORED + DISSIPATED) - sum(out[n] for n in INPUTS))
        out["residual"] = residual.assign_attrs(units="J")
        out.attrs = {"energy_scale": self.scale, "residual_relative": self.residual_relative}
        return out


def energy_balance(ds: xr.Dataset, system: CoupledSystem) -> xr.Dataset:
    """The terms of the module docstring over ``time`` for a run ``ds`` of ``system`` (one
    :func:`railvib.record` Dataset with every step and the channels :func:`needed_channels`),
    with ``residual`` and the attrs ``energy_scale`` (J) and ``residual_relative``
    (max |R| / scale). Read a window of samples at a time (a Dataset opened from a file stays on
    disk but for the terms)."""
    missing = [name for name in needed_channels(system) if name not in ds]
    problems = []
    if missing:
        problems.append(f"output.channels: the energy balance needs {', '.join(missing)}, "
                        "which this run did not record")  # fmt: skip
    step = int(ds.attrs.get("decimate", 1))
    if step != 1:
        problems.append(f"output.decimate = {step}: the energy balance needs every step")
    if problems:
        raise ModelError(problems, title="energy balance not available")
    balance = EnergyAccumulator(system, keep=True)
    for start in range(0, ds.sizes["time"], balance.window):
        balance.add(EnergyInputs.of_dataset(ds, system, slice(start, start + balance.window)))
    return balance.finish().dataset()
