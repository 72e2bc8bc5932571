"""One moving-force passage (a 25 m beam, 10 modes, 2000 steps; the sprung-mass case's beam
under the body's weight) — railvib against OpenSeesPy's FE solution and a plain numba loop of
the same modal Newmark update (the floor), as ratios from one run on this machine.

Printed: the best of 5 of railvib's whole ``simulate`` and of its time stepping alone
(``list(integrate(system).blocks())``), the OpenSeesPy loop (10 elements, the same 2000 steps),
the floor, the ratios and each one's peak midspan deflection (railvib and the floor step the
same 10-mode model by the same rule, so theirs agree to round-off; OpenSeesPy's 10 cubic
elements differ by their discretisation). Run:
``python benchmarks/bench_moving_force_passage.py`` (needs ``pip install openseespy`` and
Debian's libblas3, liblapack3).
"""

from __future__ import annotations

import numpy as np

import railvib as rv
from bench_sprung_mass_passage import CASE, CROSSING, STEPS, best_of

LOAD = CASE["body_mass"] * 9.80665


def railvib_scenario() -> rv.Scenario:
    return rv.Scenario(
        bridge={"type": "simply_supported_beam", "span": CASE["span"], "modes": 10,
                "bending_stiffness": CASE["bending_stiffness"],
                "mass_per_length": CASE["mass_per_length"]},
        train=[{"type": "moving_force", "load": LOAD}],
        speed=CASE["speed"],
        solver={"time_step": CROSSING / STEPS, "after_exit": 0.0},
    )  # fmt: skip


def floor_loop():
    """Average-acceleration Newmark of q̈_j + ω_j² q_j = −P φ_j(vt), mode by mode, in one
    numba loop; returns (seconds, peak midspan deflection)."""
    import numba

    n, span, v, h = 10, CASE["span"], CASE["speed"], CROSSING / STEPS
    j = np.arange(1, n + 1)
    omega = (j * np.pi / span) ** 2 * np.sqrt(CASE["bending_stiffness"] / CASE["mass_per_length"])
    amplitude = np.sqrt(2 / (CASE["mass_per_length"] * span))

    @numba.njit(cache=False)
    def run(steps):
        q, qd, qdd = np.zeros(n), np.zeros(n), np.zeros(n)
        peak = 0.0
        for s in range(1, steps + 1):
            x = v * s * h
            w = 0.0
            for i in range(n):
                force = -LOAD * amplitude * np.sin((i + 1) * np.pi * x / span)
                qp = q[i] + h * qd[i] + 0.25 * h * h * qdd[i]
                a = (force - omega[i] ** 2 * qp) / (1.0 + 0.25 * h * h * omega[i] ** 2)
                q[i] = qp + 0.25 * h * h * a
                qd[i] += 0.5 * h * (qdd[i] + a)
                qdd[i] = a
                w += amplitude * np.sin((i + 1) * np.pi / 2) * q[i]
            peak = max(peak, -w)
        return peak

    run(10)
    return best_of(lambda: run(STEPS))


def main() -> None:
    from _opensees_reference import moving_force_passage

    scenario = railvib_scenario()
    rv.simulate(scenario)  # load (or compile) the kernels once
    ours_s, ds = best_of(lambda: rv.simulate(scenario))
    system = rv.assemble(scenario)
    stepping_s, _ = best_of(lambda: list(rv.integrate(system).blocks()))
    ops = moving_force_passage(span=CASE["span"], bending_stiffness=CASE["bending_stiffness"],
                               mass_per_length=CASE["mass_per_length"], load=LOAD,
                               speed=CASE["speed"], time_step=CROSSING / STEPS, after_exit=0.0,
                               n_elements=10)  # fmt: skip
    floor_s, floor_peak = floor_loop()
    peaks = {
        "railvib simulate": float(-ds.bridge_displacement.sel(station=CASE["span"] / 2).min()),
        "OpenSeesPy, 10 elements": float(-ops["midspan_displacement"].min()),
        "numba floor": floor_peak,
    }
    times = {"railvib simulate": ours_s, "railvib time stepping only": stepping_s,
             "OpenSeesPy, 10 elements": ops["wall_time_s"], "numba floor": floor_s}  # fmt: skip
    print(f"moving force {LOAD / 1e3:.1f} kN at {CASE['speed'] * 3.6:.0f} km/h over a "
          f"{CASE['span']:.0f} m beam, 10 modes, {STEPS} steps")  # fmt: skip
    for name, seconds in times.items():
        peak = peaks.get(name)
        shown = f"   peak midspan deflection {peak * 1e3:.4f} mm" if peak is not None else ""
        print(f"{name:<30} {seconds * 1e3:9.3f} ms{shown}")
    print(f"OpenSeesPy / railvib simulate = {ops['wall_time_s'] / ours_s:.1f}x; "
          f"/ railvib time stepping = {ops['wall_time_s'] / stepping_s:.1f}x")
    print(f"railvib time stepping / numba floor = {stepping_s / floor_s:.1f}x; "
          f"simulate / floor = {ours_s / floor_s:.1f}x")


if __name__ == "__main__":
    main()
