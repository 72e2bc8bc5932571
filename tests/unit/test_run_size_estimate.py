"""The run-size guard's estimate of a recorded run (``railvib.limits.values_per_step``) bounds
the Dataset ``record`` returns, and not by much.

Reference: ``Dataset.nbytes`` of the full recording of each example below (every channel, no
decimation), per recorded step. The estimate must be at least that (the guard refuses a run
before its recording would exceed ``solver.max_memory``) and at most 3 times it (a looser
guard refuses runs that fit): its terms count each channel family at its widest (law channels
and lateral deck channels that a model may not have).
"""

from __future__ import annotations

from pathlib import Path

import pytest

import railvib as rv
from railvib.io.scenario_files import load_scenario
from railvib.limits import BYTES_PER_VALUE, values_per_step

EXAMPLES = Path(__file__).parents[2] / "examples"


@pytest.mark.parametrize("name", ["sprung_mass", "quarter_car", "wheelset", "thin_walled_beam",
                                  "braking_train_on_bridge", "rails_on_pads"])  # fmt: skip
def test_estimate_bounds_the_recorded_dataset(name):
    scenario = load_scenario(EXAMPLES / f"{name}.yaml")
    system = rv.assemble(scenario)
    ds = rv.simulate(scenario)
    per_step = ds.nbytes / ds.sizes["time"]
    estimate = values_per_step(system) * BYTES_PER_VALUE
    assert per_step <= estimate <= 3 * per_step, (name, per_step, estimate)
