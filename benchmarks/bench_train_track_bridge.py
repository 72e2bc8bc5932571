"""Train–track–bridge runs: time split and peak memory, this tree against a baseline tree in
one run.

Cases (issue 17):

* ``4 cars``: four pitch-plane cars (Manchester benchmark vehicles, 25 m apart, 16 wheels) at
  60 m/s over a 25 m simply supported span on a two-rail ballasted track (60E1 on 120 MN/m
  pads, 150 kg half-sleepers on ballast and subgrade), Hertz contact, track modes up to
  300 Hz. Targets: < 10 s and < 1.5 GiB peak resident memory.
* ``400 m train``: sixteen such cars (400 m) crossing a 100 m span on the same track, modelled
  over a window of ``track.flexible_length: 50 m`` before and after the deck (rails pinned at
  its ends; wheels beyond on rigid ground; docs/theory/track.md, "Flexible track window"); the
  results stream into the netCDF file (``record(raw, path=...)``, as the CLI does: 50 000+
  steps of ~1000 modal channels do not fit in memory). Target: < 2 GiB peak resident memory.
  Why 50 m: on the ``4 cars`` case (rails pinned in both) the window against the full track
  gives, for ℓ = 20, 35, 50 m, midspan displacement peaks within 5.0e-4, 3.7e-4, 2.0e-4,
  acceleration peaks within 7.8e-3, 1.2e-3, 6.2e-4 and contact-force peaks on the deck within
  1.0e-3, 2.6e-4, 1.8e-4 (force histories on the deck within 4.5e-3, 2.0e-3, 1.2e-3 of the
  static wheel load): at 50 m the truncation is below the 1e-3 the other modelling choices
  (300 Hz cut-off, modal damping) allow, and the car (21.6 m of wheels) is off the 25 m ramp
  whenever a wheel is on the deck.

Every run is a fresh Python process (``python bench_train_track_bridge.py --worker ...`` with
``PYTHONPATH=<tree>/src``) with the track-mode cache off (a cold reduction) and its address
space limited to ``--memory-limit`` (default 20 GiB, ``resource.setrlimit(RLIMIT_AS)``) so a
run that needs more fails with MemoryError instead of taking the machine down. Each tree first
runs ``--quick``'s short case in a process of its own (the numba kernels compile into their
disk cache, so no compilation counts in a measured run's time or memory); a measured process
runs that short case once more (loading the kernels), then times the case: track reduction
(``track_structure``, inside the assembly), the rest of the assembly, the integration (the
stream steps lazily as ``record`` pulls its blocks: the time inside those pulls), the rest of
``record`` and the netCDF write; its peak resident set size is
``resource.getrusage(RUSAGE_SELF).ru_maxrss`` at the end. The scenario is the same YAML text in
both trees (railvib's scenario API: ``scenario_from_text``, ``assemble``, ``integrate``,
``record``, ``write_results``). Run:

    python benchmarks/bench_train_track_bridge.py [--baseline PATH] [--quick] [--case 4-cars]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve()
TREE = HERE.parents[1]

TRACK = """track:
  type: rails_on_pads
  rails: 2
  sleeper_spacing: 0.6 m
  support:
    pads: {stiffness: 120 MN/m, damping: 50 kN*s/m}
    sleepers: {mass: 150 kg, ballast_stiffness: 100 MN/m, ballast_damping: 80 kN*s/m,
               ballast_mass: 300 kg, subgrade_stiffness: 80 MN/m}
  cutoff_frequency: 300 Hz
contact: {type: hertz, wheel_radius: 0.46 m}
"""


def scenario_text(cars: int, span: float, duration=None, window=None) -> str:
    """The case's scenario (YAML): ``cars`` pitch-plane cars 25 m apart over ``span`` m, a 2 m
    approach and 0.6 s after the exit (~15 000 steps for 4 cars), the result-size guard
    raised to 16 GB (the address-space limit bounds the run instead); with ``window`` (m) the
    track's ``flexible_length`` (and pinned rail ends)."""
    train = "\n".join(f"  - {{type: pitch_plane_car, position: {25 * i} m}}" for i in range(cars))
    end = f"duration: {duration} s" if duration else "after_exit: 0.6 s"
    solver = f"{{approach: 2 m, {end}, max_memory: 16 GB}}"
    window_fields = "" if window is None else f"  ends: pinned\n  flexible_length: {window} m\n"
    track = TRACK.replace("  cutoff_frequency:", window_fields + "  cutoff_frequency:")
    return f"""name: train-track-bridge-{cars}-cars
bridge: {{type: simply_supported_beam, span: {span} m, bending_stiffness: 3.0e10 N*m^2,
         mass_per_length: 10 t/m, damping_ratio: 0.01, modes: 6}}
train:
{train}
speed: 60 m/s
{track}solver: {solver}
"""


CASES = {
    "4-cars": dict(cars=4, span=25.0),
    "400m-train": dict(cars=16, span=100.0, window=50.0),
}
STREAMED = {"400m-train"}
"""Cases whose results stream into the netCDF file as they are recorded (``record(raw,
path=...)``: the time is in ``record``, ``write`` is 0)."""
QUICK = dict(cars=1, span=25.0, duration=0.05)
"""The smoke case (and every worker's warm-up): one car, 0.05 s."""


def _time_blocks(stream) -> list[float]:
    """Time spent stepping when ``record`` pulls the stream's blocks (the integration runs
    lazily, block by block, as they are consumed): a one-element list that fills as it runs
    (stays 0 where the stream has no ``blocks``)."""
    spent = [0.0]
    blocks = getattr(stream, "blocks", None)
    if not callable(blocks):
        return spent

    def timed(*args, **kwargs):
        iterator = iter(blocks(*args, **kwargs))
        while True:
            start = time.perf_counter()
            block = next(iterator, None)
            spent[0] += time.perf_counter() - start
            if block is None:
                return
            yield block

    stream.blocks = timed
    return spent


def timed_case(text: str, out: Path, stream: bool = False) -> dict:
    """Run one scenario stage by stage; seconds per stage, sizes and the peak RSS. With
    ``stream`` ``record`` writes the file as it goes."""
    import railvib.assembly.build as build
    from railvib.assembly import assemble
    from railvib.io import scenario_from_text, write_results
    from railvib.results import record
    from railvib.solvers import integrate

    scenario = scenario_from_text(text, "<benchmark>")
    reduction = []
    track_structure = build.track_structure

    def timed_track_structure(*args, **kwargs):
        start = time.perf_counter()
        structure = track_structure(*args, **kwargs)
        reduction.append(time.perf_counter() - start)
        return structure

    build.track_structure = timed_track_structure
    try:
        times = {}
        start = time.perf_counter()
        system = assemble(scenario)
        times["assemble"] = time.perf_counter() - start - sum(reduction)
        times["track reduction"] = sum(reduction)
        start = time.perf_counter()
        raw = integrate(system)
        times["integrate"] = time.perf_counter() - start
        stepping = _time_blocks(raw)
        start = time.perf_counter()
        ds = record(raw, path=out / "results.nc") if stream else record(raw)
        times["record"] = time.perf_counter() - start - stepping[0]
        times["integrate"] += stepping[0]
        start = time.perf_counter()
        if not stream:
            write_results(ds, out / "results.nc")
        times["write"] = time.perf_counter() - start
    finally:
        build.track_structure = track_structure
    structure = system.structure
    return {
        "times": times,
        "modes": int(getattr(structure, "n_modes", 0)),
        "steps": int(ds.sizes["time"]),
        "dataset_mb": ds.nbytes / 2**20,
        "peaks": {name: float(abs(ds[name]).max()) for name in PEAKS if name in ds},
    }


PEAKS = ("bridge_displacement", "bridge_acceleration", "contact_force", "rail_displacement",
         "pad_force")  # fmt: skip
"""Result variables whose largest magnitude is compared between the trees."""


def worker(case: str) -> None:
    """One measured run in this process (see the module docstring); prints a JSON line."""
    os.environ["RAILVIB_TRACK_MODE_CACHE"] = "off"
    with tempfile.TemporaryDirectory(prefix="railvib-ttb-") as folder:
        out = Path(folder)
        result = {"case": case}
        try:
            start = time.perf_counter()
            timed_case(scenario_text(**QUICK), out)
            result["warm_up"] = time.perf_counter() - start
            spec = QUICK if case == "quick" else CASES[case]
            result |= timed_case(scenario_text(**spec), out, stream=case in STREAMED)
        except MemoryError:
            result["failed"] = "MemoryError (address-space limit)"
        except Exception as error:  # noqa: BLE001 - reported, the other runs go on
            result["failed"] = f"{type(error).__name__}: {error}"[:300]
    result["peak_rss_gib"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2**20
    print(json.dumps(result))


def run_in_subprocess(tree: Path, case: str, memory_limit: float, timeout: float) -> dict:
    """``worker(case)`` in a fresh process on ``tree``'s sources under an address-space
    limit; its JSON, or what stopped it."""
    env = dict(os.environ, PYTHONPATH=str(tree / "src"))

    def limit() -> None:
        size = int(memory_limit * 2**30)
        resource.setrlimit(resource.RLIMIT_AS, (size, size))

    start = time.perf_counter()
    try:
        done = subprocess.run([sys.executable, str(HERE), "--worker", case], env=env,
                              capture_output=True, text=True, timeout=timeout,
                              preexec_fn=limit)  # fmt: skip # noqa: PLW1509
    except subprocess.TimeoutExpired:
        return {"case": case, "failed": f"did not finish in {timeout:g} s"}
    lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
    if done.returncode != 0 or not lines:
        tail = (done.stderr or done.stdout).strip().splitlines()[-1:] or [""]
        return {"case": case, "failed": f"exit {done.returncode}: {tail[0][:200]}",
                "wall": time.perf_counter() - start}  # fmt: skip
    return json.loads(lines[-1])


def show(label: str, result: dict) -> None:
    if "failed" in result:
        rss = result.get("peak_rss_gib")
        print(f"  {label:9s} FAILED: {result['failed']}"
              + (f" (peak RSS {rss:.2f} GiB)" if rss else ""))  # fmt: skip
        return
    times = result["times"]
    split = ", ".join(f"{name} {value:.2f}" for name, value in times.items())
    print(f"  {label:9s} total {sum(times.values()):7.2f} s ({split}); peak RSS "
          f"{result['peak_rss_gib']:.2f} GiB; {result['modes']} modes, {result['steps']} "
          f"steps, dataset {result['dataset_mb']:.0f} MiB")  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, help="a baseline tree (a git worktree)")
    parser.add_argument("--quick", action="store_true", help="the short smoke case only")
    parser.add_argument("--case", choices=sorted(CASES), action="append",
                        help="cases to run (default: all)")  # fmt: skip
    parser.add_argument("--memory-limit", type=float, default=20.0, help="GiB per run")
    parser.add_argument("--timeout", type=float, default=1800.0, help="seconds per run")
    parser.add_argument("--worker", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        worker(args.worker)
        return
    trees = {"this tree": TREE} | ({"baseline": args.baseline} if args.baseline else {})
    cases = ["quick"] if args.quick else (args.case or list(CASES))
    for tree in trees.values():  # compile the kernels into their cache, untimed
        run_in_subprocess(tree, "quick", args.memory_limit, args.timeout)
    for case in cases:
        print(f"{case}:")
        results = {}
        for label, tree in trees.items():
            results[label] = run_in_subprocess(tree, case, args.memory_limit, args.timeout)
            show(label, results[label])
        done = [r for r in results.values() if "failed" not in r]
        if len(done) == 2:
            a, b = done
            ratio = sum(b["times"].values()) / sum(a["times"].values())
            change = max((abs(a["peaks"][n] / b["peaks"][n] - 1) for n in a["peaks"]
                          if n in b["peaks"] and b["peaks"][n]), default=float("nan"))  # fmt: skip
            print(f"  this tree {ratio:.2f}x faster than the baseline; peak RSS "
                  f"{b['peak_rss_gib'] / a['peak_rss_gib']:.2f}x lower; largest peak change "
                  f"{change:.1e}")  # fmt: skip


if __name__ == "__main__":
    main()
