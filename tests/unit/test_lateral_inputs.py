"""Bad input to the lateral models is an error naming the field, the value and what is valid
(docs/conventions.md): the creep model, wheelsets that steer, the alignment of a run."""

from __future__ import annotations

import pytest

import railvib as rv
from railvib.errors import ModelError

WHEELSET = {"type": "wheelset", "mass": 1300, "yaw_inertia": 688, "axle_load": 1e5,
            "conicity": 0.05, "lateral_stiffness": 5e5}


def _scenario(**fields):
    return rv.Scenario.model_validate({"train": [WHEELSET], "speed": 20.0,
                                       "solver": {"duration": 0.5}, **fields})


def _problems(error) -> str:
    return str(error.value)


def test_wheelsets_that_steer_need_a_creep_model():
    with pytest.raises(ModelError, match="no 'creep' model") as error:
        rv.simulate(_scenario())
    assert "kalker_linear" in _problems(error)


@pytest.mark.parametrize("creep, message", [
    ({"type": "kalker_linear", "f11": 1e7}, "give all of f11, f22, f23, f33 or none"),
    ({"type": "kalker_linear"}, "rail_profile_radius: required (m)"),
    ({"type": "fastsim", "f11": 1e7, "f22": 1e7, "f23": 0, "f33": 0,
      "friction_coefficient": 0.3}, "rail_profile_radius: required (m) for the contact ellipse"),
    ({"type": "saturated_kalker", "rail_profile_radius": 0.3}, "friction_coefficient"),
    ({"type": "saturated_kalker", "rail_profile_radius": 0.3, "friction_coefficient": 1.5},
     "friction_coefficient"),
    ({"type": "coulomb"}, "creep"),
])  # fmt: skip
def test_invalid_creep_models(creep, message):
    with pytest.raises((ModelError, ValueError)) as error:
        _scenario(creep=creep)
    assert message in _problems(error)


def test_invalid_wheelset_fields_name_the_field_and_the_bound():
    with pytest.raises((ModelError, ValueError)) as error:
        rv.Scenario.model_validate({"train": [{**WHEELSET, "conicity": 0.0,
                                               "flange_clearance": "-2 mm"}],
                                    "speed": 20.0, "solver": {"duration": 0.5}})  # fmt: skip
    text = _problems(error)
    assert "conicity" in text and "flange_clearance" in text


def test_a_run_beyond_the_alignment_is_refused_with_the_chainage():
    alignment = {"segments": [{"type": "tangent", "length": 5}]}
    creep = {"type": "kalker_linear", "rail_profile_radius": 0.3}
    with pytest.raises(ModelError, match="outside the alignment"):
        rv.simulate(_scenario(alignment=alignment, creep=creep))


def test_a_lateral_defect_needs_a_known_direction():
    with pytest.raises((ModelError, ValueError)) as error:
        _scenario(irregularity={"defects": [{"type": "cosine_bump", "position": 1, "length": 1,
                                             "height": 0.001, "direction": "sideways"}]})
    assert "direction" in _problems(error)


def test_conicity_from_real_profiles_is_the_en15302_value():
    """``conicity: {wheel, rail, amplitude}`` is railvib.contact.equivalent_conicity on the
    contact table of the same geometry (the EN 15302 implementation verified in
    tests/unit/test_equivalent_conicity.py), 1e-12; unknown profiles are refused by name."""
    import numpy as np

    from railvib.contact import WheelsetGeometry, equivalent_conicity, load_profile
    from railvib.vehicles import Wheelset

    model = Wheelset.model_validate({**WHEELSET, "conicity": {"amplitude": "4 mm"}})
    table = WheelsetGeometry(load_profile("S1002"), load_profile("UIC60"),
                             nominal_radius=0.46).contact_table(np.linspace(-6e-3, 6e-3, 121))
    expected = equivalent_conicity(table.lateral_shift, table.rolling_radius_difference, 4e-3)
    assert model.cone == pytest.approx(expected, rel=1e-12)
    assert model.subsystem().rail_links[0].conicity == model.cone
    with pytest.raises((ModelError, ValueError), match="profile 'S1003' is not shipped"):
        Wheelset.model_validate({**WHEELSET, "conicity": {"wheel": "S1003"}})


def test_modes_on_rigid_track_hold_the_steering_wheelsets():
    """On rigid track (wheels held) the lateral and yaw of wheelsets that steer are held too:
    without creep they would float (modes at 0 Hz); the suspension modes remain."""
    from railvib.vehicles import FreightWagon3D

    modes = rv.vehicle_modes(FreightWagon3D())
    assert modes.frequencies.min() > 0.1
    assert not any("wheelset" in d and d.endswith(("lateral", "yaw")) for d in modes.dof_names)
    assert any(label == "body lateral" for label in modes.labels)
