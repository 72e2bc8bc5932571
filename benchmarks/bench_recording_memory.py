"""Peak memory of a train–track–bridge run against its recorded result: this tree against a
baseline tree in the same run, at two run lengths (the peak of a recorder that keeps every
block grows with the steps; a streaming one's stays the result plus a fixed working set).

Case: pitch-plane cars at 60 m/s over a 25 m simply supported deck (6 modes) under a ballasted
track on pads (sleepers on ballast), the track reduced to its modes below 300 Hz; ``--case
issue`` is issue 17's case (4 cars, two rails: ~1000 modes, 16 wheels; the baseline needs
~24 GB for it, so give ``--no-baseline`` on a smaller machine). Each run is a subprocess
(``PYTHONPATH=<tree>/src``) that reports its peak resident set (``ru_maxrss``) and the
Dataset's bytes; this tree runs both in memory and streamed into a netCDF file (``path=``).
The reduced track is cached on disk (railvib.assembly.mode_cache): a warm-up run fills it.
Run:

    git worktree add /tmp/railvib-base <ref>     # e.g. the commit before a change
    python benchmarks/bench_recording_memory.py --baseline /tmp/railvib-base
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

PROBE = r"""
import json, resource, sys, time, warnings
warnings.simplefilter("ignore")
import railvib as rv
cars, rails, after, path = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
sleepers = {"mass": "150 kg", "ballast_stiffness": "100 MN/m", "ballast_damping": "80 kN*s/m"}
if rails == 2:
    sleepers |= {"ballast_mass": "300 kg", "subgrade_stiffness": "80 MN/m"}
scenario = rv.Scenario.model_validate({
    "bridge": {"type": "simply_supported_beam", "span": "25 m", "bending_stiffness": 8.323e9,
               "mass_per_length": 2303.0, "damping_ratio": 0.02, "modes": 6},
    "train": [{"type": "pitch_plane_car", "position": 25.0 * i} for i in range(cars)],
    "speed": "60 m/s",
    "track": {"type": "rails_on_pads", "rails": rails, "sleeper_spacing": "0.6 m",
              "support": {"pads": {"stiffness": "120 MN/m", "damping": "50 kN*s/m"},
                          "sleepers": sleepers},
              "cutoff_frequency": "300 Hz"},
    "solver": {"after_exit": f"{after} s", "max_memory": "100 GB"}})
system = rv.assemble(scenario)
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
start = time.perf_counter()
stream = rv.integrate(system)
ds = rv.record(stream) if path == "-" else rv.record(stream, path=path)
seconds = time.perf_counter() - start
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
print(json.dumps({"peak": peak, "assembled": before, "result": int(ds.nbytes),
                  "steps": int(ds.sizes["time"]), "modes": int(system.n_modes),
                  "wheels": len(system.wheel_names), "s": seconds,
                  "peak_deflection": float(-ds.bridge_displacement.min())}))
"""

CASES = {"small": (2, 1), "issue": (4, 2)}
"""(cars, rails) of each case."""


def measure(tree: Path, cars: int, rails: int, after: float, path: str = "-") -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree / "src"))
    done = subprocess.run([sys.executable, "-c", PROBE, str(cars), str(rails), str(after), path],
                          env=env, capture_output=True, text=True)  # fmt: skip
    if done.returncode:
        return {"failed": f"exit {done.returncode}: {done.stderr.strip().splitlines()[-1:]}"}
    return json.loads(done.stdout.strip().splitlines()[-1])


def _mb(value: float) -> str:
    return f"{value / 2**20:8.0f} MiB"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, help="baseline source tree")
    parser.add_argument("--no-baseline", action="store_true", help="measure this tree only")
    parser.add_argument("--tree", type=Path, default=Path(__file__).parents[1],
                        help="tree to measure (default: this checkout)")
    parser.add_argument("--case", choices=sorted(CASES), default="small")
    parser.add_argument("--after-exit", type=float, nargs="+", default=[0.3, 1.5],
                        help="free vibration after the passage (s): one run length each")
    args = parser.parse_args()
    if args.baseline is None and not args.no_baseline:
        parser.error("give --baseline PATH or --no-baseline")
    cars, rails = CASES[args.case]
    trees = {"this tree": args.tree.resolve()}
    if not args.no_baseline:
        trees = {"baseline": args.baseline.resolve()} | trees
    for tree in trees.values():  # warm: each tree's kernels compiled, the track modes cached
        measure(tree, cars, rails, 0.0)
    print(f"peak resident memory of a run: {cars} pitch-plane cars, {rails} rail(s) on pads over "
          "a 25 m deck (record = result in memory; file = streamed into results.nc)")
    with tempfile.TemporaryDirectory() as folder:
        for after in args.after_exit:
            runs = {name: measure(tree, cars, rails, after) for name, tree in trees.items()}
            runs["this tree, file"] = measure(trees["this tree"], cars, rails, after,
                                              str(Path(folder) / "results.nc"))  # fmt: skip
            head = next((r for r in runs.values() if "steps" in r), {})
            print(f"after_exit {after:g} s: {head.get('steps')} steps, {head.get('modes')} "
                  f"modes, {head.get('wheels')} wheels, result {_mb(head.get('result', 0))}")
            for name, run in runs.items():
                if "failed" in run:
                    print(f"  {name:16s} failed ({run['failed']})")
                    continue
                work = run["peak"] - run["assembled"] - (0 if "file" in name else run["result"])
                print(f"  {name:16s} peak {_mb(run['peak'])}  after assembly "
                      f"{_mb(run['assembled'])}  working set {_mb(work)}  run "
                      f"{run['s']:6.1f} s  peak deflection {run['peak_deflection']:.6e} m")
            if "baseline" in runs and "peak" in runs["baseline"]:
                ratio = runs["baseline"]["peak"] / runs["this tree"]["peak"]
                print(f"  peak ratio baseline / this tree: {ratio:.2f}×")


if __name__ == "__main__":
    main()
