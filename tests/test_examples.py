"""Every example runs and produces its headline number: the scripts in docs/examples and the
scenario files in examples/ (one per model type).

Scripts: the sprung-mass example's midspan deflection equals the Yang & Yau (1997) benchmark
value computed independently in tests/verification/test_vehicles_against_ode.py (2.4076 mm,
0.1 %), and the interaction raises the response above the moving force's.

Scenario files (through ``railvib.load_scenario`` + ``simulate``, as written: each is short):
every channel is finite, every model type of the unions (bridges, vehicles, tracks, contacts,
defects) and the PSD irregularity appears in at least one file, every file validates against
the JSON Schema of ``railvib schema``, and each checks one number:

* ``simply_supported_beam``: at 20 km/h the midspan deflection is the static P L³/(48 EI)
  = 3.911 mm within 2 % (observed +0.6 %, the dynamic increment at this low speed);
* ``sprung_mass``: the Yang & Yau benchmark 2.4076 mm (0.1 %, as the script above);
* ``moving_force``: the midspan dynamic amplification lies in (1, 1.2) (observed 1.088);
* the vehicle examples on smooth rails: the contact forces of the first sample add up to the
  vehicles' weight from ``railvib.static_equilibrium`` (1e-9: every vehicle starts in static
  equilibrium, docs/conventions.md); with a random profile or a discretely supported track
  under the wheels at t0 within 2 % (observed 1.5 % and 0.4 %; 4 % for the braking train's
  sixteen wheelsets on FRA class 5 rails, observed 2.9 %, and the three 48-DOF wagons',
  2.8 %), 5 % for the paper-001 wagon on FRA class 3 rails in its canted curve (the weight's
  share normal to the rail plane and the wheelsets' inertia as they follow the rough rail);
* wheelsets that steer: the flange touches where the example says so, and the lateral forces
  move the deck laterally; the passenger wagon's cant deficiency closes its secondary lateral
  stops;
* decks with torsion twist, curved decks move radially (non-zero channels);
* ``levy_plate``: the track 2 m left of the deck's centre line, so the left rail (nearer the free
  edge) moves more than the right one (observed 27.0 against 26.6 mm: the torsional modes);
* ``evripos``: symmetric wheel pairs on the centred track excite no torsional (antisymmetric)
  plate mode: |twist| < 1e-9 rad (observed 2e-12, round-off);
* ``recorded_channels``: the Dataset holds exactly the channels of ``output.channels``, sampled
  every ``output.decimate`` steps of the integrator;
* ``braking_train_on_bridge``: once the braking force is held, the first coupling carries
  3/4 of it (it decelerates the three coaches behind: F·M_behind/M), within 5 % over the last
  200 samples (the passage and the rails keep the couplings oscillating by a few kN);
* ``track_window``: the car starts on rigid ground before the flexible-track window (its first
  contact forces are its weight, 1e-9) and sinks into the track in it (rail displacement
  > 0.1 mm; tests/verification/test_track_window.py checks the window against the full track);
* ``passenger_train_on_bridge`` (three 48-DOF wagons): the couplings carry 2/3 and 1/3 of the
  braking force (5 %), and the running-safety table (Y/Q, ΔQ/Q0, ΣY) passes.
"""

from __future__ import annotations

import json
import runpy
import typing
from pathlib import Path

import numpy as np
import pytest
import yaml

import railvib as rv

ROOT = Path(__file__).parents[1]
EXAMPLES = sorted((ROOT / "docs" / "examples").glob("*.py"))
SCENARIOS = sorted((ROOT / "examples").glob("*.yaml"))
ROUGH_AT_START = {"irregularity_psd": 0.02, "rails_on_pads": 0.02, "freight_wagon_3d": 0.05,
                  "braking_train_on_bridge": 0.04, "passenger_train_on_bridge": 0.04}


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_example_runs(path, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # scripts write their plots into the working folder
    runpy.run_path(str(path), run_name="__main__")


# -- scenario files ---------------------------------------------------------------------------
def _check_number(name: str, scenario: rv.Scenario, ds) -> None:
    if name == "simply_supported_beam":
        bridge, load = scenario.bridge, scenario.train[0].load
        static = load * bridge.span**3 / (48 * bridge.bending_stiffness)
        assert float(rv.post.max_deflection(ds, 12.5)) == pytest.approx(static, rel=0.02)
    elif name == "sprung_mass":
        assert float(rv.post.max_deflection(ds, 12.5)) == pytest.approx(2.4076e-3, rel=1e-3)
    elif name == "moving_force":
        assert 1.0 < float(rv.post.dynamic_amplification(ds, 12.5)) < 1.2
    if any(v.type != "moving_force" for v in scenario.train):
        weight = sum(rv.static_equilibrium(v).total_load for v in scenario.train)
        first = float(ds.contact_force.isel(time=0).sum())
        assert first == pytest.approx(weight, rel=ROUGH_AT_START.get(name, 1e-9))
    if name in ("thin_walled_beam", "coach_3d"):
        assert float(np.abs(ds.bridge_twist).max()) > 0
    if name == "levy_plate":
        peak = abs(ds.rail_displacement_per_rail).max("time")
        assert float(peak.sel(rail="left").max()) > float(peak.sel(rail="right").max())
    if name == "evripos":
        assert float(np.abs(ds.bridge_twist).max()) < 1e-9
    if name in ("curved_beam", "freight_wagon_9dof"):
        assert float(np.abs(ds.bridge_radial_displacement).max()) > 0
    if name in ("freight_wagon_3d", "wheelset_on_thin_walled_beam"):
        assert float(np.abs(ds.bridge_lateral_displacement).max()) > 0
    if name in ("freight_wagon_3d", "wheelset", "wheelset_curve", "passenger_wagon_3d"):
        assert bool(ds.flange_contact.any())
    if name == "passenger_wagon_3d":  # the cant deficiency closes the secondary lateral stops
        engaged = ds.stop_engaged.any("time")
        stops = [str(n) for n in engaged[engaged.dims[0]].values if "lateral_stop" in str(n)]
        assert stops and bool(engaged.sel({engaged.dims[0]: stops}).all())
    if name == "passenger_train_on_bridge":  # 2/3 and 1/3 of the braking force; safe
        braking = float(scenario.traction.force)
        final = ds.coupling_force.isel(time=slice(-200, None)).mean("time").values
        np.testing.assert_allclose(final, [2 * braking / 3, braking / 3], rtol=0.05)
        assert bool(rv.post.safety.safety_table(ds).ok.all())
    if name == "recorded_channels":  # only the channels asked for, every 4th step
        assert set(ds.data_vars) == set(scenario.output.channels)
        assert float(ds.time[1] - ds.time[0]) == pytest.approx(4 * ds.attrs["time_step"])
    if name == "track_window":  # every wheel starts on rigid ground, then runs on the track
        assert float(ds.wheel_position.isel(time=0).max()) < -float(scenario.track.flexible_length)
        assert float(np.abs(ds.rail_displacement).max()) > 1e-4  # m: the wheels' sinking
    if name == "braking_train_on_bridge":  # the leading coupling holds back 3 of 4 coaches
        braking = float(scenario.traction.force)
        final = ds.coupling_force.sel(coupling="coupling[0]").isel(time=slice(-200, None))
        assert float(final.mean()) == pytest.approx(0.75 * braking, rel=0.05)


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_example_scenario_runs(path):
    scenario = rv.load_scenario(path)
    ds = rv.simulate(scenario)
    for name, channel in ds.data_vars.items():
        if channel.dtype.kind == "f":
            assert np.isfinite(channel.values).all(), name
    assert float(np.abs(ds.contact_force).max()) > 0
    _check_number(path.stem, scenario, ds)


def _tags(union) -> set[str]:
    members = typing.get_args(typing.get_args(union)[0])
    return {m.model_fields["type"].default for m in members}


def test_every_model_type_has_an_example():
    from railvib.bridges import Bridge
    from railvib.contact import Contact, Creep
    from railvib.irregularity.spec import Defect
    from railvib.track import Track
    from railvib.vehicles import Vehicle

    scenarios = [rv.load_scenario(p) for p in SCENARIOS]
    used = {
        "bridge": {s.bridge.type for s in scenarios if s.bridge},
        "vehicle": {v.type for s in scenarios for v in s.train},
        "track": {s.track.type for s in scenarios if s.track},
        "contact": {s.contact.type for s in scenarios},
        "creep": {s.creep.type for s in scenarios if s.creep},
        "defect": {d.type for s in scenarios if s.irregularity for d in s.irregularity.defects},
    }
    expected = {"bridge": _tags(Bridge), "vehicle": _tags(Vehicle), "track": _tags(Track),
                "contact": _tags(Contact), "creep": _tags(Creep),
                "defect": _tags(Defect) - {"measured"}}  # fmt: skip (measured: needs a file)
    for family, tags in expected.items():
        assert tags <= used[family], f"{family}: no example for {sorted(tags - used[family])}"
    assert any(s.irregularity and s.irregularity.psd for s in scenarios)
    texts = {p.stem: p.read_text(encoding="utf-8") for p in SCENARIOS}
    assert all("# " in text.splitlines()[0] for text in texts.values())  # each says what it is
    assert any("three" in t or "ballast_mass" in t for t in texts.values())  # nested layers
    assert any("elastic_bearing" in t for t in texts.values())
    assert any("bump_stop" in t for t in texts.values())


@pytest.fixture(scope="module")
def schema_validator():
    jsonschema = pytest.importorskip("jsonschema")
    from typer.testing import CliRunner

    from railvib.cli import app

    result = CliRunner().invoke(app, ["schema"])
    assert result.exit_code == 0
    schema = json.loads(result.output)
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_example_scenario_validates_against_the_schema(path, schema_validator):
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    errors = [e.message for e in schema_validator.iter_errors(data)]
    assert not errors, errors


def test_schema_accepts_a_catalogue_train_and_refuses_an_unknown_one(schema_validator):
    base = {"speed": "300 km/h", "solver": {"duration": "1 s"}}
    assert schema_validator.is_valid({**base, "train": "HSLM-A1"})
    assert not schema_validator.is_valid({**base, "train": "HSLM-A99"})
    assert not schema_validator.is_valid({**base, "train": []})  # at least one vehicle
    rv.Scenario.validate_input({**base, "train": "HSLM-A1"})  # the loader agrees
