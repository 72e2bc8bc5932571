"""One sprung-mass passage (Yang & Yau 1997: 25 m beam, 10 modes, 2000 steps) — railvib against
OpenSeesPy's FE solution and scipy's solve_ivp, as ratios from one run on this machine.

Accuracy is measured against a 20-mode DOP853 solution at rtol 1e-10 while the vehicle is on the
beam (``_check_opensees_reference.modal_sprung_mass``): relative errors of the peak midspan
deflection and peak body acceleration, and the largest history error divided by the peak.
"Equal accuracy" = the cheapest competitor setting whose history errors are no larger than
railvib's at 2000 steps. Run: ``python benchmarks/bench_sprung_mass_passage.py``
(needs ``pip install openseespy`` and Debian's libblas3, liblapack3).

``--baseline PATH`` instead times ``simulate`` and the time stepping alone (the stream's
blocks) in this tree and in the tree at PATH, each in fresh processes (``PYTHONPATH``), in
alternating rounds, and prints the best of each with the ratios.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import railvib as rv
from _check_opensees_reference import modal_sprung_mass

CASE = dict(span=25.0, bending_stiffness=8.323e9, mass_per_length=2303.0, body_mass=5750.0,
            stiffness=1595e3, damping=0.0, speed=100 / 3.6)  # fmt: skip
CROSSING = CASE["span"] / CASE["speed"]
STEPS = 2000


def best_of(run, repeats=5):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        result = run()
        times.append(time.perf_counter() - start)
    return min(times), result


def errors(t, deflection, acceleration, reference):
    on = t <= CROSSING + 1e-12
    ref_w, ref_a = reference(t[on])
    w, a = deflection[on], acceleration[on]
    return {
        "peak_w": abs(w.min() / ref_w.min() - 1),
        "peak_a": abs(np.abs(a).max() / np.abs(ref_a).max() - 1),
        "hist_w": np.abs(w - ref_w).max() / np.abs(ref_w).max(),
        "hist_a": np.abs(a - ref_a).max() / np.abs(ref_a).max(),
    }


def railvib_scenario():
    return rv.Scenario(
        bridge={"type": "simply_supported_beam", "span": CASE["span"], "modes": 10,
                "bending_stiffness": CASE["bending_stiffness"],
                "mass_per_length": CASE["mass_per_length"]},
        train=[{"type": "sprung_mass", "mass": CASE["body_mass"], "stiffness": CASE["stiffness"]}],
        speed=CASE["speed"],
        solver={"time_step": CROSSING / STEPS, "after_exit": 0.0},
    )  # fmt: skip


def railvib_run():
    ds = rv.simulate(railvib_scenario())
    body = ds.vehicle_acceleration.sel(vehicle_dof="vehicle[0].body.bounce").values
    return ds.time.values, ds.bridge_displacement.sel(station=CASE["span"] / 2).values, body


def solve_ivp_run(rtol):
    history = modal_sprung_mass.__wrapped__(**CASE, n_modes=10, rtol=rtol)
    t = np.linspace(0, CROSSING, STEPS + 1)
    return (t, *history(t))


def opensees_run(n_elements, dt):
    from _opensees_reference import sprung_mass_passage

    keys = ("span", "bending_stiffness", "mass_per_length", "body_mass", "stiffness", "damping",
            "speed")  # fmt: skip
    out = sprung_mass_passage(**{k: CASE[k] for k in keys}, time_step=dt, after_exit=0.0,
                              n_elements=n_elements)  # fmt: skip
    return out, (out["time"], out["midspan_displacement"], out["body_acceleration"])


def floor_loop():
    """The floor: a plain numba loop of the same average-acceleration Newmark update for this
    case alone (sine modes, a massless rigid wheel under a sprung mass, no damping). With
    w = [φ(x); −1] the effective matrix is D + βh²k w wᵀ (D diagonal), solved by
    Sherman–Morrison in O(n) per step. Returns (seconds per passage, t, midspan w, body a)."""
    import numba

    n, span, v = 10, CASE["span"], CASE["speed"]
    j = np.arange(1, n + 1)
    omega = (j * np.pi / span) ** 2 * np.sqrt(CASE["bending_stiffness"] / CASE["mass_per_length"])
    amplitude = np.sqrt(2 / (CASE["mass_per_length"] * span))
    mass, k, h = CASE["body_mass"], CASE["stiffness"], CROSSING / STEPS
    weight = mass * 9.80665

    @numba.njit(cache=False)
    def run(steps):
        q, qd, qdd = np.zeros(n), np.zeros(n), np.zeros(n)
        z = zd = 0.0  # body displacement from its static position on the undeflected rail
        zdd = 0.0
        beta, gamma = 0.25, 0.5
        d = np.empty(n + 1)
        for i in range(n):
            d[i] = 1.0 + beta * h * h * omega[i] ** 2
        d[n] = mass
        midspan, body = np.zeros(steps + 1), np.zeros(steps + 1)
        phi, w_mid = np.empty(n), np.empty(n)
        for i in range(n):
            w_mid[i] = amplitude * np.sin((i + 1) * np.pi / 2)
        b, dw = np.empty(n + 1), np.empty(n + 1)
        for s in range(1, steps + 1):
            x = v * s * h
            for i in range(n):
                phi[i] = amplitude * np.sin((i + 1) * np.pi * x / span) if x <= span else 0.0
            # predictor, then K·(predicted displacements) through w: K = diag(ω², 0) + k w wᵀ
            wd = -(z + h * zd + (0.5 - beta) * h * h * zdd)
            for i in range(n):
                qp = q[i] + h * qd[i] + (0.5 - beta) * h * h * qdd[i]
                wd += phi[i] * qp
                b[i] = -omega[i] ** 2 * qp - phi[i] * weight
            for i in range(n):
                b[i] -= k * phi[i] * wd
            b[n] = k * wd
            wb = ww = 0.0
            for i in range(n + 1):
                wi = phi[i] if i < n else -1.0
                dw[i] = wi / d[i]
                wb += wi * b[i] / d[i]
                ww += wi * dw[i]
            f = beta * h * h * k * wb / (1.0 + beta * h * h * k * ww)
            for i in range(n):
                a = b[i] / d[i] - f * dw[i]
                q[i] += h * qd[i] + h * h * ((0.5 - beta) * qdd[i] + beta * a)
                qd[i] += h * ((1 - gamma) * qdd[i] + gamma * a)
                qdd[i] = a
            a = b[n] / d[n] - f * dw[n]
            z += h * zd + h * h * ((0.5 - beta) * zdd + beta * a)
            zd += h * ((1 - gamma) * zdd + gamma * a)
            zdd = a
            total = 0.0
            for i in range(n):
                total += w_mid[i] * q[i]
            midspan[s], body[s] = total, zdd
        return midspan, body

    run(10)
    seconds, (midspan, body) = best_of(lambda: run(STEPS))
    return seconds, np.arange(STEPS + 1) * h, midspan, body


def show(name, seconds, err):
    print(
        f"{name:<38} {seconds * 1e3:9.2f} ms   peak w {err['peak_w']:.1e}  peak a "
        f"{err['peak_a']:.1e}  history w {err['hist_w']:.1e}  history a {err['hist_a']:.1e}"
    )


def main():
    reference = modal_sprung_mass(**CASE, n_modes=20, rtol=1e-10)
    railvib_run()  # compile / load the kernel once
    ours_s, ours = best_of(railvib_run)
    ours_err = errors(*ours, reference)
    show(f"railvib simulate ({STEPS} steps)", ours_s, ours_err)
    system = rv.assemble(railvib_scenario())
    loop_s, _ = best_of(lambda: list(rv.integrate(system).blocks()))
    label = "railvib time stepping only"
    print(f"{label:<38} {loop_s * 1e3:9.2f} ms   (same run, no assembly/Dataset)")
    floor_s, *floor = floor_loop()
    show("plain numba loop, same update (floor)", floor_s, errors(*floor, reference))

    def good_enough(err):
        return err["hist_w"] <= ours_err["hist_w"] and err["hist_a"] <= ours_err["hist_a"]

    results = {}
    for rtol in (1e-4, 1e-6, 1e-8):
        s, out = best_of(lambda rtol=rtol: solve_ivp_run(rtol), repeats=2)
        results[("solve_ivp", rtol)] = (s, errors(*out, reference))
        show(f"solve_ivp DOP853 rtol {rtol:g}", *results[("solve_ivp", rtol)])
    for n_el, dt in ((10, CROSSING / STEPS), (10, 2e-4), (10, 1e-4), (20, 5e-5), (20, 2.5e-5)):
        raw, out = opensees_run(n_el, dt)
        results[("opensees", n_el, dt)] = (raw["wall_time_s"], errors(*out, reference))
        show(f"OpenSeesPy {n_el} el, dt {dt * 1e3:.3g} ms", *results[("opensees", n_el, dt)])

    print()
    same_steps = results[("opensees", 10, CROSSING / STEPS)][0]
    print(f"same 2000 steps: OpenSeesPy loop / railvib simulate = {same_steps / ours_s:.1f}x")
    print(f"same 2000 steps: OpenSeesPy loop / railvib time stepping = {same_steps / loop_s:.1f}x")
    print(f"same 2000 steps: railvib time stepping / numba floor = {loop_s / floor_s:.1f}x, "
          f"railvib simulate / numba floor = {ours_s / floor_s:.1f}x")  # fmt: skip
    for family in ("opensees", "solve_ivp"):
        fits = [(s, k) for k, (s, e) in results.items() if k[0] == family and good_enough(e)]
        if fits:
            s, key = min(fits)
            print(f"equal accuracy: {family} {key[1:]} / railvib = {s / ours_s:.1f}x")
        else:
            s, key = min((s, k) for k, (s, e) in results.items() if k[0] == family)
            print(f"equal accuracy: no {family} setting tried reached railvib's accuracy; "
                  f"its cheapest run / railvib = {s / ours_s:.1f}x (a lower bound)")  # fmt: skip


def worker():
    """Best-of-20 ``simulate`` and stepping times of this process's railvib, as JSON."""
    railvib_run()
    system = rv.assemble(railvib_scenario())
    simulate_s = best_of(lambda: rv.simulate(railvib_scenario()), repeats=20)[0]
    stepping_s = best_of(lambda: list(rv.integrate(system).blocks()), repeats=20)[0]
    print(json.dumps({"simulate": simulate_s, "stepping": stepping_s}))


def against_baseline(baseline: Path, rounds: int = 3):
    """This tree against ``baseline``: fresh processes, alternating, best of all rounds."""
    trees = {"this tree": Path(__file__).resolve().parents[1], "baseline": baseline}
    best = {label: {"simulate": [], "stepping": []} for label in trees}
    for _ in range(rounds):
        for label, tree in trees.items():
            env = dict(os.environ, PYTHONPATH=str(tree / "src"))
            done = subprocess.run([sys.executable, __file__, "--worker"], env=env, check=True,
                                  capture_output=True, text=True)  # fmt: skip
            for key, value in json.loads(done.stdout.splitlines()[-1]).items():
                best[label][key].append(value)
    for label, times in best.items():
        print(f"{label:10s} simulate {min(times['simulate']) * 1e3:7.2f} ms "
              f"(rounds {', '.join(f'{t * 1e3:.2f}' for t in times['simulate'])}), "
              f"time stepping {min(times['stepping']) * 1e3:7.2f} ms")  # fmt: skip
    for key in ("simulate", "stepping"):
        ratio = min(best["baseline"][key]) / min(best["this tree"][key])
        print(f"{key}: this tree {ratio:.2f}x faster than the baseline")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, help="a baseline tree (a git worktree)")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        worker()
    elif args.baseline:
        against_baseline(args.baseline)
    else:
        main()
