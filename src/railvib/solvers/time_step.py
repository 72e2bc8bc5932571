"""Choice and check of the fixed time step: from what the outputs need, not from every mode.

**Accuracy target.** The default step keeps the error of reported peaks (deck displacement and
acceleration, vehicle response, contact force) below ``PEAK_ERROR`` = 0.5 %. Newmark average
acceleration (and HHT-α, whose α only adds damping) is unconditionally stable for a linear
system, so stability never bounds the step; its error is a *period* error: a component of
circular frequency ω is followed at ω̃ with relative period elongation

    δ(ωh) ≈ (ωh)²/12        (N = 2π/(ωh) steps per period: δ = π²/(3N²)).

What that does to a peak depends on how the component is excited:

* **Resonant (or free) vibration of a lightly damped deck mode.** Near resonance the amplitude
  is A ∝ 1/√((1 − r²)² + (2ζr)²), r = Ω/ω, whose logarithmic slope |d ln A/d ln ω| is at most
  ≈ 1/(2ζ) (on the flanks of the peak; ½(δ/ζ)² at exact resonance). A period error δ therefore
  moves a resonant peak by up to δ/(2ζ): the admissible error is ``δ ≤ 2 ζ_eff ε``.
  Equivalently, a free vibration keeps its memory over about 1/(2πζ) cycles and gathers the
  phase error 2π δ/(2πζ) = δ/ζ there. A resonance of a passing train builds up only while the
  loads are on the deck, for N_c = f T_load cycles (T_load = (L + train length)/v), so the
  effective damping is ``ζ_eff = max(ζ, 1/(2π N_c))`` (an undamped deck does not ask for an
  infinitely small step). With ζ = 1 %, ε = 0.5 %: δ ≤ 1e-4, 181 steps per period.
  This applies to the deck modes the train can drive in resonance: those inside the band of
  the moving loads (the passage of a mode shape j of a deck of length L is a sine pulse of
  j half waves lasting L/v; its spectrum, times the comb of the axle pattern at v/D and
  harmonics, has its main lobe below ``(n + 2) v/(2L)``, n the highest retained deck mode), and
  always the fundamental, which every regular train drives at its resonance speeds
  v = f₁ D/k.
* **Transient content** (deck modes above the load band, excited at each axle's entry and exit;
  vehicle modes; the wheel on the track (P2); the passage frequencies of the highest mode shape,
  of the sleepers v/d and of the shortest irregularity wavelength v/λ_min): these do not build
  up, and their share of a peak is a fraction of it (for the HSLM-A1 resonance on 20 m,
  mode 3 at 45 Hz carries 5.5 % of the acceleration peak). Their admissible period error is
  ``δ ≤ ε/2`` = 0.25 % (36 steps per period). At 20 steps per period (δ = 0.82 %, the old
  rule) the phase error of mode 3 gathered over its ~16 damped cycles put the HSLM-A1 peak
  1.4 % high; at 36 it is within 0.05 %.

Each needed frequency f with its admissible δ gives ``h = √(12 δ)/(2π f)``; the default step is
the smallest of these (:func:`time_step_limits` lists them, with what each one is).

**What is not needed.** The modes of a track (rails, pads, sleepers: hundreds of modes up to
the track's cut-off) are linear and unconditionally stable under the scheme: unresolved high
track modes are not followed (their phase is wrong, their amplitude stays bounded) and do not
enter the outputs' peaks, which the deck modes, the wheel on the track (P2) and the sleeper
passing govern. With a track, the deck modes are ``system.track.deck``'s, and the P2 frequency
is that of the vehicle with each wheel on the track's static point stiffness (the deck held
rigid: an upper bound, so a conservative frequency) in series with the contact spring.
``solver.time_step_rule = "all_modes"`` restores the old behaviour of resolving every mode of
the modal basis (track modes included) as a deck mode of interest.

**Refusal.** A given step is refused if a needed frequency gets fewer than
``MINIMUM_STEPS_PER_PERIOD`` = 4 steps per period (twice the Nyquist limit: the component is
not represented at all); the message names the component, its frequency, the largest step
that resolves it and the default. Steps between the default and that limit are accepted:
they are stable, only less accurate than the target.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.sparse.linalg as spla

from ..assembly import CoupledSystem
from ..errors import ModelError
from ..irregularity import shortest_wavelength
from ..irregularity.resolution import shortest_wavelength_field

PEAK_ERROR = 0.005
"""Target relative error ε of reported peaks at the default step."""
TRANSIENT_PERIOD_ERROR = PEAK_ERROR / 2
"""Admissible period error of transient (non-resonant) components."""
MINIMUM_STEPS_PER_PERIOD = 4
"""Fewer steps per period of a needed frequency than this and a step is refused."""


@dataclass(frozen=True)
class StepLimit:
    """One frequency the outputs need, and the step its accuracy target allows."""

    what: str
    frequency: float  # Hz
    period_error: float  # admissible relative period error δ
    oscillatory: bool = True  # False: a decay rate |λ|/2π, for accuracy only (never refused)
    field: str = ""  # the scenario field(s) that set the frequency, for messages

    @property
    def source(self) -> str:
        """``what`` with the field that sets it: "irregularity wavelength 2 mm (v/λ_min) of
        irregularity.defects[0].length"."""
        return f"{self.what} of {self.field}" if self.field else self.what

    @property
    def time_step(self) -> float:
        """Largest step meeting the target: (ωh)²/12 = δ."""
        return math.sqrt(12.0 * self.period_error) / (2.0 * math.pi * self.frequency)

    @property
    def steps_per_period(self) -> float:
        return 1.0 / (self.frequency * self.time_step)

    @property
    def largest_step(self) -> float:
        """Largest step that still represents the frequency (refusal limit)."""
        return 1.0 / (MINIMUM_STEPS_PER_PERIOD * self.frequency)


def _rule(system: CoupledSystem) -> str:
    return getattr(system.solver, "time_step_rule", "outputs")


def _finite_frequencies(stiffness: np.ndarray, damping: np.ndarray,
                        mass: np.ndarray) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """(natural frequencies, decay rates) in Hz: |λ|/2π of the eigenvalues λ of
    M λ² + C λ + K that are complex (underdamped modes) and real (damping-dominated modes: a
    bogie on stiff primary dashpots relaxes in ~1 ms, and resolving that matters for its
    peaks). DOFs without mass are first condensed statically (K* = K_mm − K_m0 K_00⁻¹ K_0m, their
    dashpots dropped), so a massless wheel's own first-order lag does not set the step."""
    massive = np.any(mass != 0.0, axis=1)
    k_mm = stiffness[np.ix_(massive, massive)]
    if not massive.all():
        k_m0, k_00 = stiffness[np.ix_(massive, ~massive)], stiffness[np.ix_(~massive, ~massive)]
        k_mm = k_mm - k_m0 @ np.linalg.lstsq(k_00, k_m0.T, rcond=None)[0]
    c_mm, m_mm = damping[np.ix_(massive, massive)], mass[np.ix_(massive, massive)]
    n = m_mm.shape[0]
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-k_mm, -c_mm]])
    b = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), m_mm]])
    eig = scipy.linalg.eigvals(a, b)
    eig = eig[np.isfinite(eig) & (np.abs(eig) > 0)]
    complex_ = np.abs(eig.imag) > 1e-9 * np.abs(eig)
    return np.abs(eig[complex_]) / (2 * np.pi), np.abs(eig[~complex_]) / (2 * np.pi)


def vehicle_frequencies(system: CoupledSystem) -> tuple[np.ndarray, np.ndarray]:
    """(frequencies, decay rates) in Hz (:func:`_finite_frequencies`) of the vehicles standing
    on rigid track, contact laws at their static tangents."""
    if not len(system.vehicle_dofs):  # moving forces only (no free DOFs to look up)
        return np.zeros(0), np.zeros(0)
    free = system.free_dofs
    if free.size == 0:
        return np.zeros(0), np.zeros(0)
    stiffness, damping = (m[np.ix_(free, free)].copy() for m in system.tangent_matrices())
    lin = system.contact_wheels
    pos = np.searchsorted(free, system.wheel_dof[lin])
    stiffness[pos, pos] += system.contact_tangent[lin, 0]
    damping[pos, pos] += system.contact_tangent[lin, 1]
    return _finite_frequencies(stiffness, damping, system.vehicle_mass[np.ix_(free, free)])


def track_point_stiffness(system: CoupledSystem, lateral: float) -> float:
    """Static stiffness (N/m) of the rail under a wheel at ``lateral`` with the deck held
    rigid: the largest over a sleeper and a mid-bay point on the deck and on the ground."""
    physical = system.track.physical
    layout = physical.layout
    keep = np.ones(physical.free.size, dtype=bool)
    deck = layout.deck
    if deck is not None and deck.n_modes:
        deck_dofs = physical.deck_offset + np.arange(deck.n_modes)
        keep[np.isin(physical.free, deck_dofs)] = False
    stiffness = physical.stiffness.tocsc()[keep][:, keep]
    solve = spla.splu(stiffness.tocsc()).solve
    start, end = layout.mesh.start, layout.mesh.end
    centres = [start + 0.3 * (end - start)]
    if deck is not None and deck.length > 0:
        centres.append(0.5 * deck.length)
    seats = np.unique([seat.position for seat in layout.seats])
    points = list(centres)
    if seats.size >= 2:
        bay = float(np.min(np.diff(seats)))
        for c in centres:
            nearest = float(seats[np.argmin(np.abs(seats - c))])
            points += [nearest, nearest + 0.5 * bay]
    y = lateral if layout.lines == 2 and lateral != 0.0 else None
    best = 0.0
    for x in points:
        a = physical.rail_vector(x, y)[keep]
        flexibility = float(a @ solve(a))
        if flexibility > 0:
            best = max(best, 1.0 / flexibility)
    return best


def wheel_on_track_frequencies(system: CoupledSystem) -> tuple[np.ndarray, np.ndarray]:
    """(frequencies, decay rates) in Hz of the vehicles with each wheel on the track's point
    stiffness (deck rigid) in series with its contact spring: body modes and the P2
    (wheel-on-track) modes."""
    n = len(system.vehicle_dofs)
    if n == 0:
        return np.zeros(0), np.zeros(0)
    stiffness, damping = system.tangent_matrices()
    cache: dict[float, float] = {}
    for w in np.flatnonzero(system.wheel_dof >= 0):
        y = float(system.wheel_lateral[w])
        if y not in cache:
            cache[y] = track_point_stiffness(system, y)
        k_track, k_contact = cache[y], float(system.contact_tangent[w, 0])
        spring = k_track if k_contact <= 0 else 1.0 / (1.0 / k_track + 1.0 / k_contact)
        d = system.wheel_dof[w]
        stiffness[d, d] += spring
    return _finite_frequencies(stiffness, damping, system.vehicle_mass)


def _deck(system: CoupledSystem):
    """The modal deck whose modes are recorded (the track's deck when a track is present)."""
    if system.track is not None:
        return system.track.deck
    return system.bridge if system.bridge.n_modes else None


def time_step_limits(system: CoupledSystem) -> list[StepLimit]:
    """Every frequency the outputs need with its admissible period error (module docstring)."""
    v, eps = float(system.speed), PEAK_ERROR
    limits: list[StepLimit] = []
    deck = _deck(system)
    if deck is not None and deck.n_modes and deck.length > 0:
        freqs, zetas = np.asarray(deck.frequencies), np.asarray(deck.damping_ratios)
        n = deck.n_modes
        load_time = (deck.length + float(np.max(system.wheel_distance, initial=0.0))) / v
        band = (n + 2) * v / (2 * deck.length)
        fundamental = int(np.argmin(freqs))
        for j, (f, zeta) in enumerate(zip(freqs, zetas, strict=True)):
            if f <= 0:
                continue
            limits.append(StepLimit(f"deck mode {j + 1}", float(f), TRANSIENT_PERIOD_ERROR))
            if f <= band or j == fundamental:
                zeta_eff = max(float(zeta), 1.0 / (2 * np.pi * f * load_time))
                limits.append(StepLimit(f"deck mode {j + 1} in resonance (ζ_eff = {zeta_eff:.3g})",
                                        float(f), 2.0 * zeta_eff * eps))  # fmt: skip
        limits.append(StepLimit(f"passage of deck mode shape {n} (n·v/(2L))",
                                n * v / (2 * deck.length), TRANSIENT_PERIOD_ERROR))  # fmt: skip
    if system.track is not None:
        vehicle = wheel_on_track_frequencies(system)
        label = "vehicle on the track (body and P2 wheel-on-track modes)"
        seats = np.unique([seat.position for seat in system.track.layout.seats])
        if seats.size >= 2:
            d = float(np.min(np.diff(seats)))
            limits.append(StepLimit(f"sleeper passing v/d (d = {d:.4g} m)", v / d,
                                    TRANSIENT_PERIOD_ERROR))  # fmt: skip
        if _rule(system) == "all_modes":
            f_all = float(system.bridge.frequencies.max(initial=0.0))
            if f_all > 0:
                limits.append(StepLimit("highest track/deck mode (time_step_rule all_modes)",
                                        f_all, TRANSIENT_PERIOD_ERROR))  # fmt: skip
    else:
        vehicle = vehicle_frequencies(system)
        label = "vehicle mode on rigid track"
    modes, rates = vehicle
    if modes.size and modes.max() > 0:
        limits.append(StepLimit(label, float(modes.max()), TRANSIENT_PERIOD_ERROR,
                                field="train (masses, stiffnesses) and contact"))
    if rates.size and rates.max() > 0:
        limits.append(StepLimit("vehicle decay rate of a damping-dominated mode",
                                float(rates.max()), TRANSIENT_PERIOD_ERROR, oscillatory=False))
    spec = system.irregularity
    shortest = shortest_wavelength(spec) if spec is not None else None
    if shortest:
        limits.append(StepLimit(f"irregularity wavelength {shortest:.4g} m (v/λ_min)",
                                v / shortest, TRANSIENT_PERIOD_ERROR,
                                field=shortest_wavelength_field(spec) or ""))  # fmt: skip
    return limits


def governing_limit(system: CoupledSystem) -> StepLimit:
    """The limit that sets the default step."""
    limits = time_step_limits(system)
    if not limits:
        raise ModelError("the model has no natural frequency to choose a time step from; "
                         "give solver.time_step")  # fmt: skip
    return min(limits, key=lambda limit: limit.time_step)


def highest_frequency(system: CoupledSystem) -> float:
    """The highest frequency (Hz) the outputs need (module docstring)."""
    return max((limit.frequency for limit in time_step_limits(system)), default=0.0)


def default_time_step(system: CoupledSystem) -> float:
    """The step meeting the peak-error target on every needed frequency (module docstring)."""
    return governing_limit(system).time_step


def _round_down(value: float, digits: int = 4) -> float:
    """``value`` cut (not rounded) to ``digits`` significant digits, so it stays admissible."""
    scale = 10.0 ** (np.floor(np.log10(value)) - digits + 1)
    return float(np.floor(value / scale) * scale)


def checked_time_step(system: CoupledSystem, time_step: float | None) -> float:
    """The step to use: the given one if it resolves every needed frequency, else the
    default."""
    if time_step is None:
        return default_time_step(system)
    limits = time_step_limits(system)
    needed = [limit for limit in limits if limit.oscillatory]
    if not needed:
        return float(time_step)  # nothing the outputs need to resolve
    worst = min(needed, key=lambda limit: limit.largest_step)
    if time_step > worst.largest_step:
        default = min(limits, key=lambda limit: limit.time_step)
        raise ModelError(
            f"solver.time_step = {time_step:.6g} s cannot resolve the model: the "
            f"{worst.source} at {worst.frequency:.6g} Hz needs a step "
            f"<= {_round_down(worst.largest_step):.6g} s ({MINIMUM_STEPS_PER_PERIOD} steps per "
            f"period); {_round_down(default.time_step):.6g} s is the default (set by the "
            f"{default.source} at {default.frequency:.6g} Hz, {default.steps_per_period:.3g} "
            f"steps per period for a {100 * PEAK_ERROR:g} % peak accuracy). Use a smaller "
            "step or retain fewer modes."
        )
    return float(time_step)
