"""Track reduction to modes, cold and from the disk cache: this tree against a baseline tree
(and optionally the dense ``eigh`` of the whole pencil) in one run, as ratios.

Cases: 150 m of two-rail ballasted track (60E1 on 120 MN/m pads, 150 kg half-sleepers on
ballast and subgrade, cut-off 1 kHz) on the ground, and the same over a 25 m deck. Each
measurement is a fresh process on one tree (``PYTHONPATH=<tree>/src``; the trees alternate
for ``--rounds`` rounds, and the minimum and maximum of each are reported: the machine is
shared; the CPU seconds of the process, all its threads, are reported beside the wall time,
as they depend less on the other jobs). Timed in that process, after one untimed warm-up call
(imports, first-call costs):

* ``modes cold``: the eigen-solve alone (``track_modes.modes_below`` on the assembled K, M,
  with the track's mirror where the tree has one);
* ``structure cold``: ``track_structure`` (layout, assembly, modes, modal damping) with the
  cache off;
* ``structure cached``: ``track_structure`` again with the cache on and the structure stored
  (this tree: keyed by the description, no assembly; the baseline: keyed by K, M);
* ``dense`` (``--dense``): ``scipy.linalg.eigh`` of the whole pencil (this tree only).

Run:

    python benchmarks/bench_track_reduction.py [--baseline PATH] [--rounds 2] [--dense]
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

HERE = Path(__file__).resolve()
TREE = HERE.parents[1]


def _models(length: float):
    from railvib.bridges import SimplySupportedBeam
    from railvib.track import RailPads, RailsOnPads, Sleepers, Support

    track = RailsOnPads(
        support=Support(
            pads=RailPads(stiffness=120e6, damping=50e3),
            sleepers=Sleepers(mass=150.0, ballast_stiffness=100e6, ballast_damping=80e3,
                              ballast_mass=300.0, subgrade_stiffness=80e6),
        ),  # fmt: skip
        cutoff_frequency=1000.0,
    )
    deck = SimplySupportedBeam(span=25.0, modes=10, bending_stiffness=8.323e10,
                               mass_per_length=1e4)  # fmt: skip
    return track, {
        "ground": (None, 0.0, length),
        "25 m deck": (deck, -0.5 * (length - deck.span), 0.5 * (length + deck.span)),
    }


def timed(run) -> tuple[float, float]:
    """Wall and CPU seconds (``process_time``: every thread of the process) of ``run()``."""
    start, cpu = time.perf_counter(), time.process_time()
    run()
    return time.perf_counter() - start, time.process_time() - cpu


def worker(case: str, length: float, dense: bool) -> None:
    """The measurements of one case in this process (module docstring); prints JSON."""
    import numpy as np

    from railvib.assembly import physical_track_model, track_structure
    from railvib.assembly import track as assembly
    from railvib.assembly.track_modes import dense_modes_below, modes_below

    track, cases = _models(length)
    deck, start, end = cases[case]
    model = physical_track_model(track, deck, start, end)
    k, m = model.stiffness, model.mass
    limit = (2 * np.pi * track.cutoff_frequency) ** 2
    mirror = getattr(assembly, "track_mirror", None)
    extra = {} if mirror is None else {"mirror": mirror(model)}

    def solve():
        return modes_below(k, m, limit, **extra)

    out = {"dofs": int(k.shape[0])}
    os.environ["RAILVIB_TRACK_MODE_CACHE"] = "off"
    solve()  # warm-up
    out["modes cold"] = timed(solve)
    out["structure cold"] = timed(lambda: track_structure(track, deck, start, end))
    del os.environ["RAILVIB_TRACK_MODE_CACHE"]
    with tempfile.TemporaryDirectory(prefix="railvib-bench-cache-") as folder:
        os.environ["RAILVIB_CACHE_DIR"] = folder
        structure = track_structure(track, deck, start, end)  # stored
        out["structure cached"] = timed(lambda: track_structure(track, deck, start, end))
    out["modes"] = structure.n_modes
    if dense:
        values = []
        out["dense"] = timed(lambda: values.append(dense_modes_below(k, m, limit)[0]))
        difference = np.sqrt(values[0]) / structure.circular_frequencies - 1
        out["largest frequency difference to dense"] = float(np.max(np.abs(difference)))
    print(json.dumps(out))


def measure(tree: Path, case: str, length: float, dense: bool) -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree / "src"))
    command = [sys.executable, str(HERE), "--worker", case, "--length", str(length)]
    done = subprocess.run(command + (["--dense"] if dense else []), env=env,
                          capture_output=True, text=True, check=False)  # fmt: skip
    lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
    if done.returncode != 0 or not lines:
        raise RuntimeError(f"{tree}: {done.stderr.strip()[-2000:]}")
    return json.loads(lines[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, help="a baseline tree (a git worktree)")
    parser.add_argument("--rounds", type=int, default=2, help="alternating rounds")
    parser.add_argument("--length", type=float, default=150.0, help="track length (m)")
    parser.add_argument("--dense", action="store_true", help="also time dense eigh")
    parser.add_argument("--worker", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        worker(args.worker, args.length, args.dense)
        return
    trees = {"this tree": TREE} | ({"baseline": args.baseline} if args.baseline else {})
    timings = ("modes cold", "structure cold", "structure cached", "dense")
    for case in _models(args.length)[1]:
        runs: dict[str, list[dict]] = {label: [] for label in trees}
        for round_ in range(args.rounds):
            for label, tree in trees.items():
                dense = args.dense and label == "this tree" and round_ == 0
                runs[label].append(measure(tree, case, args.length, dense))
        first = runs["this tree"][0]
        print(f"{case}: {args.length:g} m two-rail ballasted track, {first['dofs']} DOFs, "
              f"{first['modes']} modes below 1 kHz; min–max of {args.rounds} rounds")  # fmt: skip
        if "largest frequency difference to dense" in first:
            print(f"  largest frequency difference to dense eigh "
                  f"{first['largest frequency difference to dense']:.1e}")  # fmt: skip
        for name in timings:
            cells = []
            for label in trees:
                values = [r[name] for r in runs[label] if name in r]
                if values:
                    wall, cpu = (sorted(v[i] for v in values) for i in (0, 1))
                    cells.append(f"{label} {wall[0]:6.3f}–{wall[-1]:6.3f} s "
                                 f"(cpu {cpu[0]:6.3f}–{cpu[-1]:6.3f})")  # fmt: skip
            if "baseline" in trees and name != "dense":
                ratio = min(r[name][0] for r in runs["baseline"]) / min(
                    r[name][0] for r in runs["this tree"]
                )
                cells.append(f"{ratio:5.1f}x faster")
            if cells:
                print(f"  {name:16s} " + "  ".join(cells))


if __name__ == "__main__":
    main()
