"""Bad input is refused before any solving, naming the field, the value with its unit, and what
would be valid -- through ``rv.Scenario(...)`` and through scenario files alike (DESIGN.md §4)."""

from __future__ import annotations

import copy
import json
import re

import numpy as np
import pytest
import yaml
from pydantic import model_validator

import railvib as rv
from railvib._model import Model
from railvib.errors import FieldProblems

ISSUE_EXAMPLE = """\
bridge:
  type: simply_supported_beam
  span: 25 m
  bending_stiffness: 8.3e9        # N m^2
  mass_per_length: 2303 kg/m
  damping_ratio: 0.0
  modes: 10
train:
  - {type: moving_force, load: 56.4 kN, position: 0 m}
  - {type: sprung_mass, mass: 5750 kg, stiffness: 1595 kN/m, damping: 0, position: 30 m}
speed: 100 km/h
solver: {time_step: 0.5 ms, after_exit: 0 s}
output: {stations: [6.25 m, 12.5 m]}
"""


def valid() -> dict:
    """A small valid scenario as plain data (what a YAML file holds)."""
    return {
        "bridge": {
            "type": "simply_supported_beam",
            "span": "25 m",
            "bending_stiffness": 8.3e9,
            "mass_per_length": "2303 kg/m",
            "damping_ratio": 0.0,
            "modes": 2,
        },
        "train": [
            {"type": "sprung_mass", "mass": "5750 kg", "stiffness": "1595 kN/m", "damping": 0}
        ],
        "speed": "100 km/h",
        "solver": {"time_step": "1 ms", "after_exit": "0 s"},
        "output": {"stations": ["6.25 m", "12.5 m"]},
    }


def errors_of(data: dict, tmp_path) -> list[rv.ModelError]:
    """The ModelErrors of ``data`` from the Python constructor and from a YAML and a JSON file."""
    found = []
    with pytest.raises(rv.ModelError) as info:
        rv.Scenario(**copy.deepcopy(data))
    found.append(info.value)
    for name, dump in (("bad.yaml", yaml.safe_dump), ("bad.json", json.dumps)):
        path = tmp_path / name
        path.write_text(dump(data), encoding="utf-8")
        with pytest.raises(rv.ModelError) as info:
            rv.load_scenario(path)
        assert name in str(info.value)  # the file is named
        found.append(info.value)
    return found


def problem(error: rv.ModelError, path: str) -> str:
    """The one problem line of ``error`` about the field ``path``."""
    lines = [p for p in error.problems if p.startswith(path)]
    assert len(lines) == 1, f"no single problem about {path!r} in {error.problems}"
    return lines[0]


def test_valid_scenario_round_trip():
    scenario = rv.Scenario(**valid())
    assert scenario.bridge.span == 25.0
    assert scenario.bridge.bending_stiffness == 8.3e9
    assert scenario.speed == pytest.approx(100 / 3.6)
    assert scenario.train[0].stiffness == 1.595e6
    assert scenario.solver.time_step == 1e-3
    again = rv.Scenario.validate_input(scenario.model_dump())
    assert again == scenario
    assert again.digest() == scenario.digest()


def test_model_error_is_a_value_error():
    assert issubclass(rv.ModelError, ValueError)
    assert issubclass(rv.ModelError, rv.RailvibError)


# --- one bad field at a time --------------------------------------------------------------------


def _set(data: dict, path: str, value) -> dict:
    """``data`` with ``value`` at a dotted path such as 'train.0.mass' (None deletes it)."""
    data = copy.deepcopy(data)
    *parents, last = path.split(".")
    node = data
    for key in parents:
        node = node[int(key)] if key.isdigit() else node[key]
    if value is None:
        del node[last]
    else:
        node[last] = value
    return data


def _rename(data: dict, path: str, new: str) -> dict:
    data = copy.deepcopy(data)
    *parents, last = path.split(".")
    node = data
    for key in parents:
        node = node[key]
    node[new] = node.pop(last)
    return data


CASES = {
    # name: (data, field path the problem starts with, fragments of that problem)
    "typo span": (
        _rename(valid(), "bridge.span", "spam"),
        "bridge.spam",
        ["unknown field", "spelling", "25 m"],
    ),
    "typo train": (_rename(valid(), "train", "trian"), "trian", ["unknown field"]),
    "negative mass": (
        _set(valid(), "train.0.mass", "-5750 kg"),
        "train[0].mass",
        ["-5750 kg", "> 0 kg"],
    ),
    "negative mass as a number": (
        _set(valid(), "train.0.mass", -5750),
        "train[0].mass",
        ["-5750 kg", "> 0 kg"],
    ),
    "speed in kg": (_set(valid(), "speed", "100 kg"), "speed", ["100 kg", "m/s", "[mass]"]),
    "negative speed": (
        _set(valid(), "speed", "-100 km/h"),
        "speed",
        ["-27.7778 m/s", "-100 km/h", "> 0 m/s"],
    ),
    "zero speed": (_set(valid(), "speed", 0), "speed", ["0 m/s", "> 0 m/s"]),
    "speed above the limit": (
        _set(valid(), "speed", "1000 m/s"),
        "speed",
        ["1000 m/s", "<= 250 m/s"],
    ),
    "speed not a number": (_set(valid(), "speed", "fast"), "speed", ["'fast'", "m/s"]),
    "station outside the span": (
        _set(valid(), "output.stations", ["6.25 m", "30 m"]),
        "output.stations[1]",
        ["30 m", "outside the span", "[0 m, 25 m]"],
    ),
    "negative station": (
        _set(valid(), "output.stations", ["-1 m"]),
        "output.stations[0]",
        ["-1 m", ">= 0 m"],
    ),
    "modes and cutoff_frequency": (
        _set(valid(), "bridge.cutoff_frequency", "30 Hz"),
        "bridge",
        ["exactly one", "modes", "cutoff_frequency"],
    ),
    "neither modes nor cutoff_frequency": (
        _set(valid(), "bridge.modes", None),
        "bridge",
        ["exactly one", "modes", "cutoff_frequency"],
    ),
    "alpha with newmark": (
        _set(valid(), "solver.alpha", -0.1),
        "solver",
        ["alpha", "-0.1", "hht"],
    ),
    "unknown vehicle type": (
        _set(valid(), "train.0.type", "bogie"),
        "train[0].type",
        ["'bogie'", "moving_force", "sprung_mass", "quarter_car"],
    ),
    "vehicle without type": (
        _set(valid(), "train.0.type", None),
        "train[0].type",
        ["missing"],
    ),
    "missing required field": (
        _set(valid(), "train.0.stiffness", None),
        "train[0].stiffness",
        ["missing"],
    ),
    "negative time step": (
        _set(valid(), "solver.time_step", "-1 ms"),
        "solver.time_step",
        ["-0.001 s", "> 0 s"],
    ),
    "negative contact stiffness": (
        _set(valid(), "contact", {"type": "linear", "stiffness": "-2 GN/m"}),
        "contact.stiffness",
        ["-2e+09 N/m", "> 0 N/m"],
    ),
    "empty train": (_set(valid(), "train", []), "train", ["at least 1"]),
}


@pytest.mark.parametrize("name", list(CASES))
def test_bad_field_is_named_with_value_and_valid_range(name, tmp_path):
    data, path, fragments = CASES[name]
    for error in errors_of(data, tmp_path):
        assert isinstance(error, ValueError)
        line = problem(error, path)
        for fragment in fragments:
            assert fragment in line, f"{fragment!r} missing from {line!r}"
        assert line in str(error)


def test_typo_also_reports_the_missing_field(tmp_path):
    for error in errors_of(_rename(valid(), "bridge.span", "spam"), tmp_path):
        assert "required field is missing" in problem(error, "bridge.span:")
    for error in errors_of(_rename(valid(), "train", "trian"), tmp_path):
        assert "required field is missing" in problem(error, "train:")


def test_field_paths_leave_out_union_tags(tmp_path):
    """pydantic puts the discriminator ('sprung_mass', 'linear') into error locations; the
    user's field path is ``train[0].mass``, not ``train[0].sprung_mass.mass``."""
    data = _set(valid(), "train.0.mass", "-1 kg")
    data["contact"] = {"type": "linear", "stiffness": 0}
    for error in errors_of(data, tmp_path):
        text = str(error)
        assert "sprung_mass.mass" not in text and "linear.stiffness" not in text
        problem(error, "train[0].mass")
        problem(error, "contact.stiffness")


def test_every_station_outside_the_span_is_listed():
    data = _set(valid(), "output.stations", ["30 m", "12 m", "26 m"])
    with pytest.raises(rv.ModelError) as info:
        rv.Scenario(**data)
    assert info.value.problems == [
        f"output.stations[{i}]: {x} is outside the span; stations must lie in [0 m, 25 m]"
        for i, x in ((0, "30 m"), (2, "26 m"))
    ]


def test_stations_on_the_supports_are_valid():
    scenario = rv.Scenario(**_set(valid(), "output.stations", ["0 m", "25 m"]))
    assert scenario.stations() == [0.0, 12.5, 25.0]


def test_several_problems_are_reported_at_once(tmp_path):
    data = _rename(valid(), "bridge.span", "spam")
    data["train"][0]["mass"] = "-5750 kg"
    data["train"].append({"type": "bogie", "load": "10 kN"})
    data["speed"] = "100 kg"
    data["solver"]["alpha"] = -0.1
    data["output"]["stations"] = ["-1 m"]
    for error in errors_of(data, tmp_path):
        assert len(error.problems) == 7, error.problems
        assert "-5750 kg" in problem(error, "train[0].mass")
        assert "bogie" in problem(error, "train[1].type")
        assert "[mass]" in problem(error, "speed")
        assert "alpha" in problem(error, "solver")
        assert "-1 m" in problem(error, "output.stations[0]")
        problem(error, "bridge.spam")
        problem(error, "bridge.span:")
        assert all(p in str(error) for p in error.problems)


def test_python_constructor_with_numbers_shows_si_value():
    data = valid() | {"speed": -27.5}
    with pytest.raises(rv.ModelError) as info:
        rv.Scenario(**data)
    assert "-27.5 m/s" in problem(info.value, "speed")


def test_component_constructors_raise_model_error():
    from railvib.bridges import SimplySupportedBeam
    from railvib.vehicles import SprungMass

    with pytest.raises(rv.ModelError, match=r"mass: -5750 kg is not valid; must be > 0 kg"):
        SprungMass(mass="-5750 kg", stiffness="1595 kN/m")
    with pytest.raises(rv.ModelError, match="span"):
        SimplySupportedBeam(span="-25 m", bending_stiffness=1e9, mass_per_length=1e3, modes=1)
    with pytest.raises(rv.ModelError, match="alpha"):
        rv.SolverSettings(method="newmark", alpha=-0.1)
    assert rv.SolverSettings(method="hht", alpha="-0.1").hht_alpha == -0.1


# --- file-level problems ------------------------------------------------------------------------


def test_missing_file(tmp_path):
    with pytest.raises(rv.ModelError, match="does not exist") as info:
        rv.load_scenario(tmp_path / "nowhere.yaml")
    assert "nowhere.yaml" in str(info.value)


@pytest.mark.parametrize(
    ("name", "text", "fragment"),
    [
        ("broken.yaml", "bridge: {span: 25 m\n", "not valid YAML/JSON"),
        ("broken.json", '{"bridge": ', "not valid YAML/JSON"),
        ("list.yaml", "- 1\n- 2\n", "a scenario is a mapping"),
        ("empty.yaml", "", "a scenario is a mapping"),
    ],
)
def test_unreadable_file(tmp_path, name, text, fragment):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    with pytest.raises(rv.ModelError, match=fragment) as info:
        rv.load_scenario(path)
    assert name in str(info.value)


def test_unsafe_yaml_tags_are_refused(tmp_path):
    path = tmp_path / "evil.yaml"
    path.write_text("bridge: !!python/object/apply:os.system ['true']\n", encoding="utf-8")
    with pytest.raises(rv.ModelError, match="not valid YAML"):
        rv.load_scenario(path)


# --- the time step must resolve the model -------------------------------------------------------

TEN_MODES = _set(valid(), "bridge.modes", 10) | {"solver": {"time_step": "0.05 s", "after_exit": 0}}


def ten_modes_with(time_step: float) -> rv.Scenario:
    return rv.Scenario(**_set(TEN_MODES, "solver.time_step", time_step))


def test_too_large_time_step_is_refused_with_a_step_that_works():
    scenario = rv.Scenario(**TEN_MODES)  # the file itself is valid ...
    with pytest.raises(rv.ModelError) as info:
        rv.simulate(scenario)  # ... but the step cannot resolve a 10-mode model
    message = str(info.value)
    assert "solver.time_step = 0.05 s" in message
    assert not isinstance(info.value, rv.NumericalError)
    suggested = float(re.search(r"([0-9.e+-]+) s is the default", message)[1])
    assert 0 < suggested < 0.05
    ds = rv.simulate(ten_modes_with(suggested))
    assert ds.attrs["time_step"] == pytest.approx(suggested)
    assert np.isfinite(ds.bridge_displacement).all()


def test_largest_step_named_in_the_message_is_accepted():
    with pytest.raises(rv.ModelError) as info:
        rv.simulate(rv.Scenario(**TEN_MODES))
    largest = float(re.search(r"needs a step <= ([0-9.e+-]+) s", str(info.value))[1])
    rv.simulate(ten_modes_with(largest))


# --- the issue's example file -------------------------------------------------------------------


def _check_issue_example(scenario: rv.Scenario) -> None:
    assert scenario.bridge.bending_stiffness == 8.3e9  # YAML 1.1 text '8.3e9' read as SI
    assert scenario.train[0].load == 56400.0
    assert scenario.train[1].mass == 5750.0 and scenario.train[1].stiffness == 1.595e6
    assert scenario.train[1].position == 30.0
    assert scenario.speed == pytest.approx(100 / 3.6)
    assert scenario.solver.time_step == 5e-4
    ds = rv.simulate(scenario)
    np.testing.assert_allclose(ds.station.values, [6.25, 12.5])
    for name in ("bridge_displacement", "bridge_acceleration", "vehicle_acceleration"):
        assert np.isfinite(ds[name]).all()
    assert list(ds.wheel.values) == ["vehicle[0].wheel[0]", "vehicle[1].wheel[0]"]
    # the deck sags under the train: downward (negative z) midspan deflection of about a mm
    assert -5e-3 < float(ds.bridge_displacement.sel(station=12.5).min()) < -1e-4


def test_issue_example_yaml_loads_and_runs(tmp_path):
    path = tmp_path / "bridge.yaml"
    path.write_text(ISSUE_EXAMPLE, encoding="utf-8")
    _check_issue_example(rv.load_scenario(path))


def test_issue_example_json_loads_and_runs(tmp_path):
    data = yaml.safe_load(ISSUE_EXAMPLE)
    data["bridge"]["bending_stiffness"] = 8.3e9  # JSON has real numbers
    path = tmp_path / "bridge.json"
    path.write_text(json.dumps(data, indent=2), encoding="utf-8")
    scenario = rv.load_scenario(path)
    assert scenario == rv.load_scenario(_write(tmp_path / "same.yaml", ISSUE_EXAMPLE))
    _check_issue_example(scenario)


def _write(path, text):
    path.write_text(text, encoding="utf-8")
    return path


def test_midspan_is_always_a_station():
    scenario = rv.Scenario(**_set(valid(), "output.stations", ["6.25 m"]))
    assert scenario.stations() == [6.25, 12.5]
    again = rv.Scenario(**_set(valid(), "output.stations", ["12.5 m", "6.25 m", "12.5 m"]))
    assert again.stations() == [6.25, 12.5]


def test_default_stations_are_quarter_points_and_midspan():
    data = _set(valid(), "output", None)
    scenario = rv.Scenario(**data)
    assert scenario.stations() == [6.25, 12.5, 18.75]
    ds = rv.simulate(scenario)
    np.testing.assert_allclose(ds.station.values, [6.25, 12.5, 18.75])
    empty = rv.Scenario(**_set(valid(), "output", {}))
    assert empty.stations() == [6.25, 12.5, 18.75]


class _Checked(Model):
    """A model whose validator finds problems at three relative paths."""

    a: float = 1.0

    @model_validator(mode="after")
    def _check(self) -> _Checked:
        raise FieldProblems([("a", "bad a"), ("b[0]", "bad b"), ("", "bad as a whole")])


class _Holder(Model):
    inner: _Checked | None = None
    items: list[_Checked] = []


def test_a_validators_problems_get_their_full_field_paths():
    """FieldProblems paths are relative to the model that raises them: each problem gets the
    enclosing path in front, on a line of its own (never joined with '; ')."""
    with pytest.raises(rv.ModelError) as direct:
        _Checked()
    assert direct.value.problems == ["a: bad a", "b[0]: bad b", "bad as a whole"]
    with pytest.raises(rv.ModelError) as nested:
        _Holder(inner={}, items=[{"a": 2.0}])
    assert nested.value.problems == [
        "inner.a: bad a", "inner.b[0]: bad b", "inner: bad as a whole",
        "items[0].a: bad a", "items[0].b[0]: bad b", "items[0]: bad as a whole",
    ]  # fmt: skip
