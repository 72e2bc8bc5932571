"""Runge–Kutta integration (``solver.method: dop853``) against the Newmark engine and a
published benchmark.

* Yang & Yau (1997) sprung mass on a 25 m beam at 100 km/h: midspan deflection 2.4076 mm
  (tests/verification/test_vehicles_against_ode.py computes it independently), 0.1 %.
* A nonlinear run — the quarter car of examples/quarter_car.yaml with its bump stop over a dip
  — by Newmark at 0.1 ms and by DOP853 (rtol 1e-8): peak deflection and contact force to 1e-4
  (Newmark's O(h²) error at this step; observed 7e-6 and 3e-5).
* A massless DOF on a contact law (a sprung mass on Hertz contact) makes the mass operator
  singular: refused, naming the DOF; tolerances are refused with the Newmark methods.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import railvib as rv
from railvib.errors import ModelError

EXAMPLES = Path(__file__).parents[2] / "examples"


@pytest.mark.slow  # ~25 s: 10 modes through an explicit method
def test_dop853_reproduces_the_yang_yau_benchmark():
    scenario = rv.Scenario.model_validate({
        "bridge": {"type": "simply_supported_beam", "span": 25.0, "bending_stiffness": 2.87e9 * 2.9,
                   "mass_per_length": 2303.0, "modes": 10},
        "train": [{"type": "sprung_mass", "mass": 5750.0, "stiffness": 1.595e6}],
        "speed": "100 km/h", "solver": {"method": "dop853", "time_step": 2e-4,
                                        "after_exit": 0.0}})  # fmt: skip
    ds = rv.simulate(scenario)
    assert float(rv.post.max_deflection(ds, 12.5)) == pytest.approx(2.4076e-3, rel=1e-3)
    assert ds.attrs["n_function_evaluations"] > 0 and ds.attrs["solver_method"] == "dop853"


def test_dop853_agrees_with_newmark_on_a_nonlinear_run():
    base = rv.load_scenario(EXAMPLES / "quarter_car.yaml").model_dump()
    peaks = {}
    for method in ("newmark", "dop853"):
        data = {**base, "solver": {**base["solver"], "method": method, "time_step": 1e-4}}
        ds = rv.simulate(rv.Scenario.model_validate(data))
        peaks[method] = (float(rv.post.max_deflection(ds).max()), float(ds.contact_force.max()))
    np.testing.assert_allclose(peaks["dop853"], peaks["newmark"], rtol=1e-4)


def test_singular_mass_and_misplaced_tolerances_are_refused():
    scenario = rv.Scenario.model_validate({
        "train": [{"type": "sprung_mass", "mass": 5750.0, "stiffness": 1.595e6}],
        "contact": {"type": "hertz", "wheel_radius": 0.46}, "speed": 20.0,
        "solver": {"method": "rk45", "duration": 0.1}})  # fmt: skip
    with pytest.raises(ModelError, match="wheel.bounce have none"):
        rv.simulate(scenario)
    with pytest.raises((ModelError, ValueError), match="relative_tolerance: applies only"):
        rv.Scenario.model_validate({"train": [{"type": "moving_force", "load": 1e5}],
                                    "speed": 20.0, "solver": {"duration": 0.1,
                                                              "relative_tolerance": 1e-6}})
