"""Batched coupled sweep against one-by-one runs (issue 17): a train of 8 pitch-plane cars
(Manchester benchmark vehicle 1: body, two bogies, four wheelsets each; 80 vehicle DOFs, 32
rigid wheels) over a 25 m simply supported beam (6 modes), speeds 100–350 km/h.

* one-by-one: ``sweep(..., batch=False)``, i.e. ``case_summary(simulate(...))`` per speed
  (every channel recorded), timed on a subset of the speeds;
* batched: ``sweep(...)`` over all speeds (``StateStream.fold_maxima``: the same kernel, the
  maxima folded in the step loop, nothing recorded), ``executor="serial"`` and ``"threads"``
  (``--threads`` workers);
* with ``--baseline PATH`` (a source tree, e.g. a worktree of the commit before issue 17's
  kernel work), that tree's one-by-one runs of the same subset, in a subprocess.

Per-passage times and the ratio one-by-one / batched come from the same run, for each of
``--rounds`` rounds (the machine is shared: give the range). The batched and one-by-one
maxima of the subset are compared (largest relative difference printed).
Run: ``python benchmarks/bench_coupled_sweep.py [--speeds 200] [--subset 8] [--rounds 2]``.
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
from railvib.studies import sweep

BRIDGE = {"type": "simply_supported_beam", "span": 25.0, "bending_stiffness": 2.5e10,
          "mass_per_length": 1.0e4, "damping_ratio": 0.01, "modes": 6}  # fmt: skip


def scenario() -> rv.Scenario:
    train = [{"type": "pitch_plane_car", "position": 25.0 * i} for i in range(8)]
    return rv.Scenario(bridge=BRIDGE, train=train, speed=50.0, solver={"after_exit": 0.2})


def timed(run):
    start = time.perf_counter()
    result = run()
    return time.perf_counter() - start, result


BASELINE = r"""
import json, sys, time
sys.path.insert(0, sys.argv[1])
from bench_coupled_sweep import scenario
from railvib.studies import sweep
speeds = json.loads(sys.argv[2])
sweep(scenario(), {"speed": speeds[:1]}, batch=False)
start = time.perf_counter()
sweep(scenario(), {"speed": speeds}, batch=False)
print(json.dumps((time.perf_counter() - start) / len(speeds)))
"""


def baseline_per_passage(tree: Path, speeds) -> float:
    """One-by-one seconds per passage of the baseline source ``tree`` (a subprocess)."""
    env = dict(os.environ, PYTHONPATH=str(tree / "src"))
    here = str(Path(__file__).resolve().parent)
    done = subprocess.run([sys.executable, "-c", BASELINE, here, json.dumps(speeds)], env=env,
                          capture_output=True, text=True, check=True)  # fmt: skip
    return float(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--speeds", type=int, default=200)
    parser.add_argument("--subset", type=int, default=8, help="one-by-one runs timed")
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--baseline", type=Path, help="source tree timed one-by-one")
    args = parser.parse_args()
    model = scenario()
    speeds = list(np.linspace(100, 350, args.speeds) / 3.6)
    subset = speeds[:: max(1, len(speeds) // args.subset)][: args.subset]
    sweep(model, {"speed": speeds[:1]})  # warm-up: load (or compile) the kernels
    sweep(model, {"speed": speeds[:1]}, batch=False)
    system = rv.assemble(model)
    print(f"8 pitch-plane cars ({len(system.vehicle_dofs)} vehicle DOFs, "
          f"{len(system.wheel_names)} wheels), 25 m beam, 6 modes, {len(speeds)} speeds "
          f"{speeds[0] * 3.6:.0f}-{speeds[-1] * 3.6:.0f} km/h; one-by-one on "
          f"{len(subset)}")  # fmt: skip
    for r in range(args.rounds):
        serial_s, reference = timed(lambda: sweep(model, {"speed": subset}, batch=False))
        batched_s, batched = timed(lambda: sweep(model, {"speed": speeds}, executor="serial"))
        threads_s, threaded = timed(lambda: sweep(model, {"speed": speeds}, executor="threads",
                                                  workers=args.threads))  # fmt: skip
        per = {"one-by-one": serial_s / len(subset), "batched": batched_s / len(speeds),
               f"batched, {args.threads} threads": threads_s / len(speeds)}  # fmt: skip
        worst = max(float(np.max(np.abs(batched[name].sel(speed=subset).values
                                        / reference[name].values - 1)))
                    for name in reference.data_vars)  # fmt: skip
        same = all(np.array_equal(batched[n].values, threaded[n].values) for n in batched)
        print(f"round {r + 1}: " + ", ".join(f"{k} {v * 1e3:.1f} ms" for k, v in per.items())
              + " per passage")  # fmt: skip
        print(f"   one-by-one / batched = {per['one-by-one'] / per['batched']:.1f}x, "
              f"/ threads = {per['one-by-one'] / per[f'batched, {args.threads} threads']:.1f}x;"
              f" largest relative difference {worst:.1e}; threads identical: {same}")  # fmt: skip
        if args.baseline:
            base = baseline_per_passage(args.baseline, [float(v) for v in subset])
            print(f"   baseline one-by-one {base * 1e3:.1f} ms per passage: / batched = "
                  f"{base / per['batched']:.1f}x, / one-by-one here = "
                  f"{base / per['one-by-one']:.1f}x")  # fmt: skip


if __name__ == "__main__":
    main()
