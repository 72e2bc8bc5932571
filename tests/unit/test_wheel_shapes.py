"""The mode shapes the step kernel evaluates at the wheels (``railvib._wheel_shapes.wheel_shapes``,
issue 17) equal the deck's own shape functions (``ModalBridge.shapes``, NumPy).

Reference: ``system.bridge.shapes(x, y)`` at the wheel positions of the same instants — the
sine closed form of ``SineModes`` (by the angle-addition recurrence for harmonic wave numbers,
one sin and cos per mode otherwise) and the Hermite interpolation of ``TrackStructure.rail_shapes``
and ``ContinuousBeam``'s nodal modes (with its torsion line weighted by y). Both evaluate the
same formulas in another order of summation, so the tolerance is 1e-12 of the largest shape
value. The instants include wheels before, on and past a deck (zero rows off ``extent``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import railvib as rv
from railvib._wheel_shapes import wheel_shapes
from railvib.contracts import NODAL, SINE, TABULATED
from railvib.io.scenario_files import load_scenario

QUARTER = {"type": "quarter_car", "body_mass": 4000.0, "wheel_mass": 800.0, "stiffness": 1.2e6,
           "damping": 2e4}  # fmt: skip
COACH = {"type": "coach_3d"}
EXAMPLES = Path(__file__).parents[2] / "examples"


def scenarios():
    beam = {"type": "simply_supported_beam", "span": 20.0, "bending_stiffness": 1.2e10,
            "mass_per_length": 8000.0, "modes": 4}  # fmt: skip
    continuous = {"type": "continuous_beam", "spans": [10.0, 12.0], "bending_stiffness": 8e9,
                  "mass_per_length": 3000.0, "elements_per_span": 6, "modes": 5}  # fmt: skip
    track = {"type": "rails_on_pads", "rails": 2, "sleeper_spacing": 0.6,
             "support": {"pads": {"stiffness": 120e6, "damping": 50e3},
                         "sleepers": {"mass": 150.0, "ballast_stiffness": 100e6}},
             "cutoff_frequency": 400.0}  # fmt: skip
    yield "sine", SINE, rv.Scenario(bridge=beam, train=[QUARTER], speed=30.0)
    # 60 harmonics: the angle-addition recurrence's drift over j (k_j = j π / L)
    yield "sine, 60 modes", SINE, rv.Scenario(bridge=beam | {"modes": 60}, train=[QUARTER],
                                              speed=30.0)  # fmt: skip
    # bending and torsion families share wave numbers: not harmonic, one sin/cos per mode
    yield "sine, thin-walled", SINE, load_scenario(EXAMPLES / "wheelset_on_thin_walled_beam.yaml")
    yield "nodal beam", NODAL, rv.Scenario(bridge=continuous, train=[QUARTER], speed=30.0)
    twisting = continuous | {"torsional_stiffness": 2e9, "polar_mass_moment": 4000.0}
    yield "nodal beam, torsion", NODAL, rv.Scenario(bridge=twisting, train=[COACH], speed=30.0)
    yield "nodal track", NODAL, rv.Scenario(bridge=beam | {"span": 6.0}, track=track,
                                            train=[COACH], speed=30.0,
                                            solver={"approach": 2.0})  # fmt: skip


@pytest.mark.parametrize(("name", "kind", "scenario"), list(scenarios()),
                         ids=[s[0] for s in scenarios()])  # fmt: skip
def test_kernel_shapes_equal_the_decks_shape_functions(name, kind, scenario):
    system = rv.assemble(scenario)
    shapes = system.wheel_shapes
    assert shapes.kind == kind
    assert shapes.harmonic == (name in ("sine", "sine, 60 modes"))
    times = np.linspace(system.start_time, system.end_time, 41)
    reference = system.wheel_points_block(times)
    out = np.empty((3, len(system.wheel_names), system.n_modes))
    scale = max(np.abs(reference.phi).max(), np.abs(reference.slope).max(),
                np.abs(reference.curvature).max())  # fmt: skip
    for k, t in enumerate(times):
        wheel_shapes(t, system.speed, shapes, out)
        for d, expected in enumerate((reference.phi, reference.slope, reference.curvature)):
            np.testing.assert_allclose(out[d], expected[k], rtol=0, atol=1e-12 * scale,
                                       err_msg=f"{name}: derivative {d} at t = {t}")  # fmt: skip
    assert np.abs(reference.phi).max() > 0
    if scenario.track is None:  # (a track runs under the wheels all the time)
        assert (reference.phi == 0).all(axis=-1).any()


def test_decks_with_only_shape_callables_stay_tabulated():
    plate = load_scenario(EXAMPLES / "evripos.yaml")
    assert rv.assemble(plate).wheel_shapes.kind == TABULATED  # a cable-stayed deck, no track
