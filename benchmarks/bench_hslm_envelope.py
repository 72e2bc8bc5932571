"""The CALDINTAV-style HSLM envelope — HSLM-A1..A10 over a 20 m simply supported span, 3 modes,
2 s of free vibration after the exit — this tree against a baseline tree in the same run, and
against a plain numba loop of the same recursion (the floor), as ratios.

Three timings, each tree in its own subprocess (``PYTHONPATH=<tree>/src``), the trees
alternating for ``--rounds`` rounds (minimum kept: the machine is shared):

1. the ``railvib.studies.sweep`` call for 200 speeds (140–420 km/h) × 10 trains in a warm
   process (kernels compiled and cached), serial with its process CPU time (steadier than the
   wall time on a shared machine) and the share spent in the batched kernel, and on 2
   threads (``executor="threads", workers=2``; its maxima checked equal);
2. the whole ``railvib sweep`` process for 141 speeds (``--vary speed=140:420:2km/h``):
   start-up, parsing, the ten cases, the files and plots it writes (and, for a tree that has
   it, ``--no-plots``: the tables and ``sweep.nc`` only);
3. the floor: a standalone ``numba.njit`` loop of the same Newmark recursion with the forcing
   Σ_w P_w φ_j(v t − d_w) summed directly over the wheels on the deck, on the same time grids
   (taken from railvib), keeping the same maxima — set-up not timed. Its peak values are
   compared with railvib's.

Run:

    git worktree add /tmp/railvib-base f3ce8b0      # the commit before a change
    python benchmarks/bench_hslm_envelope.py --baseline /tmp/railvib-base
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SCENARIO = """\
name: hslm-envelope
bridge: {type: simply_supported_beam, span: 20 m, bending_stiffness: 2.43e10 N*m**2,
         mass_per_length: 15 t/m, damping_ratio: 0.01, modes: 3}
train: HSLM-A1
speed: 200 km/h
solver: {after_exit: 2 s}
"""
SPEEDS = "speed=140:420:2km/h"  # 141 speeds, the whole-process case
TRAINS = "HSLM-A1..A10"
PROBE = r"""
import json, sys, time
import numpy as np
import railvib as rv
import railvib.studies.batched as batched
from railvib.studies import sweep
scenario = rv.load_scenario(sys.argv[1])
speeds = list(np.linspace(140.0, 420.0, 200) / 3.6)
trains = [f"HSLM-A{i}" for i in range(1, 11)]
kernel_s = [0.0]
compiled = batched.compiled_modal_batch_maxima()
def timed_kernel(*args):
    start = time.perf_counter()
    compiled(*args)
    kernel_s[0] += time.perf_counter() - start
batched.compiled_modal_batch_maxima = lambda: timed_kernel
threads = {"executor": "threads", "workers": 2}
sweep(scenario, {"speed": speeds[:2]}, trains=trains[:1], executor="serial")  # warm
sweep(scenario, {"speed": speeds[:2]}, trains=trains[:1], **threads)
best = kernel = on_threads = cpu = float("inf")
for _ in range(3):
    kernel_s[0] = 0.0
    start, start_cpu = time.perf_counter(), time.process_time()
    result = sweep(scenario, {"speed": speeds}, trains=trains, executor="serial")
    seconds = time.perf_counter() - start
    cpu = min(cpu, time.process_time() - start_cpu)
    if seconds < best:
        best, kernel = seconds, kernel_s[0]
    start = time.perf_counter()
    threaded = sweep(scenario, {"speed": speeds}, trains=trains, **threads)
    on_threads = min(on_threads, time.perf_counter() - start)
    assert threaded.max_deflection.equals(result.max_deflection)
print(json.dumps({"sweep_s": best, "kernel_s": kernel, "threads_s": on_threads, "cpu_s": cpu,
                  "peak_deflection": float(result.max_deflection.max()),
                  "peak_acceleration": float(result.max_deck_acceleration.max())}))
"""


def floor_loop():
    """The floor's njit loops (compiled on first call, cached): the recursion with the forcing
    summed directly, and with railvib's windowed phasor forcing."""
    import numba
    import numpy as np

    @numba.njit(cache=True, error_model="numpy")
    def loop(h, t0, v, n_steps, d, p, k, a, c, kk, stations, maxima):
        n, n_st = c.shape[0], stations.shape[0]
        y, yd, ydd, f = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
        for s in range(h.shape[0]):
            hs = h[s]
            diag = 1.0 + 0.5 * hs * c + 0.25 * hs * hs * kk  # average acceleration (α = 0)
            y[:], yd[:], ydd[:] = 0.0, 0.0, 0.0
            maxima[s] = -np.inf
            for step in range(n_steps[s] + 1):
                t = t0[s] + hs * step
                f[:] = 0.0
                for w in range(d.shape[0]):
                    x = v[s] * t - d[w]
                    if 0.0 <= x <= 20.0:
                        for j in range(n):
                            f[j] += a[j] * np.sin(k[j] * x) * p[w]
                if step > 0:
                    for j in range(n):
                        y_pred = y[j] + hs * yd[j] + 0.25 * hs * hs * ydd[j]
                        yd_pred = yd[j] + 0.5 * hs * ydd[j]
                        ydd[j] = -(c[j] * yd_pred + kk[j] * y_pred + f[j]) / diag[j]
                        y[j] = y_pred + 0.25 * hs * hs * ydd[j]
                        yd[j] = yd_pred + 0.5 * hs * ydd[j]
                for i in range(n_st):
                    w_ = acc = 0.0
                    for j in range(n):
                        w_ += y[j] * stations[i, j]
                        acc += ydd[j] * stations[i, j]
                    maxima[s, 0] = max(maxima[s, 0], -w_)
                    maxima[s, 1] = max(maxima[s, 1], abs(acc))

    @numba.njit(cache=True, error_model="numpy")
    def windowed(h, t0, v, n_steps, d, p, k, a, c, kk, stations, maxima):
        """The same, with railvib's forcing method: the run of wheels on the deck tested per
        step, its sums Σ P a cos(k d), Σ P a sin(k d) rebuilt when it changes, and phasors
        sin, cos(k v t) exact every 64 steps and rotated in between (d sorted)."""
        n, n_st, n_w = c.shape[0], stations.shape[0], d.shape[0]
        y, yd, ydd, f = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
        sn, cs, rs, rc = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
        sc, ss = np.zeros(n), np.zeros(n)
        for s in range(h.shape[0]):
            hs = h[s]
            diag = 1.0 + 0.5 * hs * c + 0.25 * hs * hs * kk
            y[:], yd[:], ydd[:] = 0.0, 0.0, 0.0
            rs[:], rc[:] = np.sin(k * (v[s] * hs)), np.cos(k * (v[s] * hs))
            maxima[s] = -np.inf
            lo = hi = 0
            since = 64
            for step in range(n_steps[s] + 1):
                t = t0[s] + hs * step
                moved = False
                while hi < n_w and v[s] * t - d[hi] >= 0.0:
                    hi += 1
                    moved = True
                while lo < hi and v[s] * t - d[lo] > 20.0:
                    lo += 1
                    moved = True
                if moved:
                    sc[:], ss[:] = 0.0, 0.0
                    for w in range(lo, hi):
                        sc += a * p[w] * np.cos(k * d[w])
                        ss += a * p[w] * np.sin(k * d[w])
                if moved or since >= 64:
                    for j in range(n):
                        sn[j], cs[j] = np.sin(k[j] * (v[s] * t)), np.cos(k[j] * (v[s] * t))
                    since = 0
                else:
                    for j in range(n):
                        last = sn[j]
                        sn[j] = last * rc[j] + cs[j] * rs[j]
                        cs[j] = cs[j] * rc[j] - last * rs[j]
                    since += 1
                for j in range(n):
                    f[j] = sn[j] * sc[j] - cs[j] * ss[j]
                if step > 0:
                    for j in range(n):
                        y_pred = y[j] + hs * yd[j] + 0.25 * hs * hs * ydd[j]
                        yd_pred = yd[j] + 0.5 * hs * ydd[j]
                        ydd[j] = -(c[j] * yd_pred + kk[j] * y_pred + f[j]) / diag[j]
                        y[j] = y_pred + 0.25 * hs * hs * ydd[j]
                        yd[j] = yd_pred + 0.5 * hs * ydd[j]
                for i in range(n_st):
                    w_ = acc = 0.0
                    for j in range(n):
                        w_ += y[j] * stations[i, j]
                        acc += ydd[j] * stations[i, j]
                    maxima[s, 0] = max(maxima[s, 0], -w_)
                    maxima[s, 1] = max(maxima[s, 1], abs(acc))

    return loop, windowed


def floor(scenario_path: Path) -> dict:
    """Time the floor loop over the 10 trains × 200 speeds (set-up from railvib, untimed)."""
    import numpy as np

    import railvib as rv
    from railvib.solvers import StateStream

    scenario = rv.load_scenario(scenario_path)
    speeds = np.linspace(140.0, 420.0, 200) / 3.6
    loops = floor_loop()
    cases, steps = [], 0
    for i in range(1, 11):
        case = rv.studies.with_field(scenario, "train", f"HSLM-A{i}")
        grids = [StateStream(rv.assemble(case.model_copy(update={"speed": float(v)})))
                 for v in speeds]  # fmt: skip
        system = grids[0].system
        assert grids[0].alpha == 0.0 and system.structure.extent == (0.0, 20.0)
        bridge = system.bridge
        omega, zeta = bridge.circular_frequencies, bridge.damping_ratios
        order = np.argsort(system.wheel_distance, kind="stable")
        args = (np.array([g.time_step for g in grids]), np.array([g.times[0] for g in grids]),
                np.array([g.system.speed for g in grids]),
                np.array([g.n_steps for g in grids], dtype=np.int64),
                np.asarray(system.wheel_distance, dtype=float)[order],
                np.asarray(system.wheel_load, dtype=float)[order], bridge.sine.wave_numbers,
                bridge.sine.amplitudes, 2 * zeta * omega, omega**2,
                system.structure.station_shapes(system.stations))  # fmt: skip
        steps += int(sum(g.n_steps + 1 for g in grids))
        cases.append(args)
    out = {"steps": steps}
    for name, loop in zip(("floor", "windowed"), loops, strict=True):
        maxima = np.zeros((speeds.size, 2))
        loop(*cases[0], maxima)  # compile / load
        best, top = float("inf"), np.zeros(2)
        for _ in range(3):
            start = time.perf_counter()
            top = np.zeros(2)
            for args in cases:
                loop(*args, maxima)
                top = np.maximum(top, maxima.max(axis=0))
            best = min(best, time.perf_counter() - start)
        out |= {f"{name}_s": best, f"{name}_peaks": [float(x) for x in top]}
    return out


def cli(folder: Path, out: str, *extra: str) -> list[str]:
    return [sys.executable, "-c", "from railvib.cli import app; app()", "sweep",
            str(folder / "scenario.yaml"), "--vary", SPEEDS, "--train", TRAINS,
            "--out", str(folder / out), *extra]  # fmt: skip


def has_no_plots(tree: Path) -> bool:
    return "--no-plots" in (tree / "src" / "railvib" / "cli.py").read_text()


def measure(name: str, tree: Path, folder: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree / "src"))
    out = {}
    variants = {"process_s": ()} | ({"no_plots_s": ("--no-plots",)} if has_no_plots(tree) else {})
    for key, extra in variants.items():
        start = time.perf_counter()
        subprocess.run(cli(folder, f"out-{name}-{key}", *extra), env=env, check=True,
                       capture_output=True)  # fmt: skip
        out[key] = time.perf_counter() - start
    done = subprocess.run([sys.executable, "-c", PROBE, str(folder / "scenario.yaml")], env=env,
                          capture_output=True, text=True, check=True)  # fmt: skip
    return out | json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, required=True, help="baseline source tree")
    parser.add_argument("--tree", type=Path, default=Path(__file__).resolve().parents[1])
    parser.add_argument("--rounds", type=int, default=3, help="alternating subprocess rounds")
    args = parser.parse_args()
    loads = os.getloadavg()
    folder = Path(tempfile.mkdtemp(prefix="railvib-hslm-"))
    (folder / "scenario.yaml").write_text(SCENARIO)
    trees = {"baseline": args.baseline.resolve(), "this tree": args.tree.resolve()}
    for name, tree in trees.items():  # compile and cache each tree's kernels
        env = dict(os.environ, PYTHONPATH=str(tree / "src"))
        subprocess.run(cli(folder, f"warm-{name.replace(' ', '-')}"), env=env, check=True,
                       capture_output=True)  # fmt: skip
    runs = {name: [] for name in trees}
    for _ in range(args.rounds):
        for name, tree in trees.items():
            runs[name].append(measure(name.replace(" ", "-"), tree, folder))
    best = {name: {key: min(r[key] for r in rs) for key in rs[0]} for name, rs in runs.items()}
    low = floor(folder / "scenario.yaml")
    base, new = best["baseline"], best["this tree"]
    steps = low["steps"]
    print(f"HSLM-A1..A10, 20 m span, 3 modes, 2 s free vibration; minima of {args.rounds} "
          f"alternating rounds; {steps / 1e6:.1f} M steps in the 200-speed sweep; load "
          f"average {loads[0]:.2f} at the start, {os.getloadavg()[0]:.2f} at the end "
          f"({os.cpu_count()} CPUs)")  # fmt: skip
    print(f"  sweep() 10 x 200 speeds  baseline {base['sweep_s']:7.3f} s   this tree "
          f"{new['sweep_s']:7.3f} s   {base['sweep_s'] / new['sweep_s']:5.2f}x faster")
    print(f"    its process CPU time   baseline {base['cpu_s']:7.3f} s   this tree "
          f"{new['cpu_s']:7.3f} s   {base['cpu_s'] / new['cpu_s']:5.2f}x less")  # fmt: skip
    print(f"  the same on 2 threads    baseline {base['threads_s']:7.3f} s   this tree "
          f"{new['threads_s']:7.3f} s   {base['sweep_s'] / new['threads_s']:5.2f}x the "
          "baseline's serial")  # fmt: skip
    print(f"    of which the kernel    baseline {base['kernel_s']:7.3f} s   this tree "
          f"{new['kernel_s']:7.3f} s   ({new['kernel_s'] / steps * 1e9:.0f} ns/step; "
          f"baseline {base['kernel_s'] / steps * 1e9:.0f} ns/step)")  # fmt: skip
    for key, label in (("floor", "plain numba loop floor"), ("windowed", "  same, windowed sines")):
        print(f"    {label} {low[key + '_s']:7.3f} s ({low[key + '_s'] / steps * 1e9:.0f} "
              f"ns/step): this tree's whole sweep = {new['sweep_s'] / low[key + '_s']:.2f}x it, "
              f"its kernel {new['kernel_s'] / low[key + '_s']:.2f}x")  # fmt: skip
    print(f"  railvib sweep process, 141 speeds: baseline {base['process_s']:6.2f} s   this tree "
          f"{new['process_s']:6.2f} s   {base['process_s'] / new['process_s']:5.2f}x faster")
    if "no_plots_s" in new:
        print(f"    this tree --no-plots: {new['no_plots_s']:6.2f} s "
              f"({base['process_s'] / new['no_plots_s']:.2f}x the baseline's default process)")
    print("  peaks over the 200-speed sweep: deflection (m), acceleration (m/s^2)")
    for name, values in (("baseline", [base["peak_deflection"], base["peak_acceleration"]]),
                         ("this tree", [new["peak_deflection"], new["peak_acceleration"]]),
                         ("floor", low["floor_peaks"]), ("windowed", low["windowed_peaks"])):
        print(f"    {name:10s} {values[0]:.12e}  {values[1]:.12e}")  # fmt: skip


if __name__ == "__main__":
    main()
