"""Speed sweeps — railvib's batched path against the one-speed-at-a-time path and OpenSeesPy.

A. HSLM-A1 over a 20 m simply supported span (3 modes, moving forces), 200 speeds 150–420 km/h:
   batched sweep vs ``sweep(batch=False)`` (one ``simulate`` per speed) vs OpenSeesPy (10 elastic
   beam elements, the same time step, forces as consistent nodal loads) — per-passage times, with
   the one-by-one and OpenSees figures measured on a subset of the speeds.
B. the 10-train HSLM-A1..A10 envelope over the same bridge at 200 speeds (target: < 10 s).
C. the Yang & Yau sprung mass over the 25 m beam at 200 speeds (not batchable: mapped over the
   executor) vs OpenSeesPy's staggered VBI per passage.
Run: ``python benchmarks/bench_sweep.py`` (needs openseespy). Ratios come from this one run.
"""

from __future__ import annotations

import time

import numpy as np

import railvib as rv
from _opensees_reference import force_train_passage, sprung_mass_passage
from railvib.studies import sweep
from railvib.vehicles.catalogue import axle_loads

BRIDGE = {"type": "simply_supported_beam", "span": 20.0, "bending_stiffness": 2.43e10,
          "mass_per_length": 15e3, "damping_ratio": 0.01, "modes": 3}  # fmt: skip
SPEEDS = [f"{v:.4f} km/h" for v in np.linspace(150, 420, 200)]
YANG_YAU = {"type": "simply_supported_beam", "span": 25.0, "bending_stiffness": 8.323e9,
            "mass_per_length": 2303.0, "modes": 10}  # fmt: skip


def timed(run):
    start = time.perf_counter()
    result = run()
    return time.perf_counter() - start, result


def hslm(train="HSLM-A1"):
    return rv.Scenario(bridge=BRIDGE, train=train, speed=50.0, solver={"after_exit": 1.0})


def part_a():
    model = hslm()
    sweep(model, {"speed": SPEEDS[:2]})  # warm-up (compile/load kernels)
    batched_s, _ = timed(lambda: sweep(model, {"speed": SPEEDS}))
    subset = SPEEDS[::40]
    serial_s, _ = timed(lambda: sweep(model, {"speed": subset}, batch=False))
    step = rv.integrate(rv.assemble(model)).time_step
    distances, loads = axle_loads("HSLM-A1")
    ops_s = 0.0
    for v in subset[:3]:
        speed = rv.studies.with_field(model, "speed", v).speed
        run = force_train_passage(span=20.0, bending_stiffness=2.43e10, mass_per_length=15e3,
                                  loads=loads, distances=distances, speed=speed,
                                  time_step=step, after_exit=1.0, n_elements=10)  # fmt: skip
        ops_s += run["wall_time_s"]
    per = {"batched": batched_s / len(SPEEDS), "one-by-one": serial_s / len(subset),
           "OpenSeesPy": ops_s / 3}  # fmt: skip
    print(f"A. HSLM-A1, 20 m, 3 modes, {len(SPEEDS)} speeds, step {step * 1e3:.3g} ms")
    for name, seconds in per.items():
        print(f"   {name:<12} {seconds * 1e3:9.2f} ms per passage")
    print(f"   one-by-one / batched = {per['one-by-one'] / per['batched']:.1f}x; "
          f"OpenSeesPy / batched = {per['OpenSeesPy'] / per['batched']:.0f}x")  # fmt: skip


def part_b():
    trains = [f"HSLM-A{i}" for i in range(1, 11)]
    seconds, summary = timed(lambda: sweep(hslm(), {"speed": SPEEDS}, trains=trains))
    envelope = summary.max_deck_acceleration.max(["train", "station"])
    worst = float(envelope.speed[int(envelope.argmax("speed"))]) * 3.6
    print(f"B. HSLM-A1..A10 x {len(SPEEDS)} speeds envelope: {seconds:.2f} s "
          f"({seconds / (10 * len(SPEEDS)) * 1e3:.2f} ms per passage); peak deck acceleration "
          f"{float(envelope.max()):.2f} m/s^2 at {worst:.0f} km/h")  # fmt: skip


def part_c():
    model = rv.Scenario(bridge=YANG_YAU, train=[{"type": "sprung_mass", "mass": 5750.0,
                        "stiffness": 1595e3}], speed=27.0, solver={"after_exit": 0.0})  # fmt: skip
    speeds = list(np.linspace(20.0, 80.0, 200))
    sweep(model, {"speed": speeds[:2]}, executor="serial")
    serial_s, _ = timed(lambda: sweep(model, {"speed": speeds}, executor="serial"))
    pool_s, _ = timed(lambda: sweep(model, {"speed": speeds}, executor="process", workers=2))
    ops_s = 0.0
    for v in speeds[:: 200 // 3][:3]:
        step = rv.integrate(rv.assemble(model.model_copy(update={"speed": v}))).time_step
        run = sprung_mass_passage(span=25.0, bending_stiffness=8.323e9, mass_per_length=2303.0,
                                  body_mass=5750.0, stiffness=1595e3, damping=0.0, speed=v,
                                  time_step=step, after_exit=0.0, n_elements=10)  # fmt: skip
        ops_s += run["wall_time_s"]
    per = {"railvib serial": serial_s / 200, "railvib 2 processes": pool_s / 200,
           "OpenSeesPy": ops_s / 3}  # fmt: skip
    print("C. sprung mass, 25 m beam, 10 modes, 200 speeds (default step)")
    for name, seconds in per.items():
        print(f"   {name:<20} {seconds * 1e3:9.2f} ms per passage")
    print(f"   OpenSeesPy / railvib serial = {per['OpenSeesPy'] / per['railvib serial']:.0f}x, "
          f"/ 2 processes = {per['OpenSeesPy'] / per['railvib 2 processes']:.0f}x")  # fmt: skip


if __name__ == "__main__":
    part_a()
    part_b()
    part_c()
