"""The mode shapes the step kernel evaluates at the wheels (``railvib._wheel_shapes.wheel_shapes``,
issue 17) equal the deck's own shape functions (``ModalBridge.shapes``, NumPy).

Reference: ``system.bridge.shapes(x, y)`` at the wheel positions of the same instants — the
sine closed form of ``SineModes`` (by the angle-addition recurrence for harmonic wave numbers,
one sin and cos per mode otherwise) and the Hermite interpolation of ``TrackStructure.rail_shapes``
and ``ContinuousBeam``'s nodal modes (with its torsion line weighted by y). Both evaluate the
same formulas in another order of summation, so the tolerance is 1e-12 of the largest shape
value. The instants include wheels before, on and past a deck (zero rows off ``extent``).

The recorder's contractions of the mode values at the wheels (``CoupledSystem.
wheel_contractions``: φᵀq per wheel, Σ_w c_w φ_w for per-sample and fixed wheel weights, the
energy balance's rail height and modal contact loads and the static response) equal the same
sums over the (time, wheel, mode) tables of ``wheel_points_block`` that they replace (the former
formulas, ``numpy.einsum``), to 1e-12 of the largest sum, evaluated in several parts.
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


EVRIPOS = EXAMPLES / "evripos.yaml"


def contraction_cases():
    yield from scenarios()
    yield "tabulated plate", TABULATED, load_scenario(EVRIPOS)


@pytest.mark.parametrize(("name", "kind", "scenario"), list(contraction_cases()),
                         ids=[s[0] for s in contraction_cases()])  # fmt: skip
def test_wheel_contractions_equal_the_sums_over_the_shape_tables(name, kind, scenario,
                                                                 monkeypatch):  # fmt: skip
    system = rv.assemble(scenario)
    assert system.wheel_shapes.kind == kind
    times = np.linspace(system.start_time, system.end_time, 37)
    wheels, n = len(system.wheel_names), system.n_modes
    monkeypatch.setattr("railvib.assembly.system.SHAPE_BYTES", 8 * 5 * wheels * n)  # 8 parts
    rng = np.random.default_rng(7)
    q, weights = rng.normal(size=(times.size, n)), rng.normal(size=(times.size, 3, wheels))
    loads = rng.normal(size=wheels)
    phi = system.wheel_points_block(times).phi
    expected = (np.einsum("twj,tj->tw", phi, q), np.einsum("tcw,twj->tcj", weights, phi),
                np.einsum("twj,w->tj", phi, loads))  # fmt: skip
    x = system.speed * times[:, None] - system.wheel_distance[None, :]
    got = system.wheel_contractions(x, q=q, weights=weights, loads=loads)
    for what, a, b in zip(("φᵀq", "Σ c φ", "Σ N φ"), got, expected, strict=True):
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-12 * np.abs(b).max(),
                                   err_msg=f"{name}: {what}")  # fmt: skip
    assert np.abs(expected[0]).max() > 0
    assert system.wheel_contractions(x, loads=loads)[:2] == (None, None)


def test_decks_with_only_shape_callables_stay_tabulated():
    plate = load_scenario(EVRIPOS)
    assert rv.assemble(plate).wheel_shapes.kind == TABULATED  # a cable-stayed deck, no track
