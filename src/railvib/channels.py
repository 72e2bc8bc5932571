"""The names of the channels a run can record (:func:`railvib.record`, ``output.channels``)
and the check that a result holds what a computation needs.

A run records every channel its model has unless ``output.channels`` names some; which ones
a model has is in :mod:`railvib.results`. The time-independent mode shapes (``station_shape``,
``deck_shape``) come with the recorded modal channels (or when named).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .errors import ModelError

if TYPE_CHECKING:
    import xarray as xr

CHANNELS: dict[str, str] = {
    "bridge_displacement": "deck displacement at the stations (m, z up)",
    "bridge_velocity": "deck velocity at the stations (m/s)",
    "bridge_acceleration": "deck acceleration at the stations (m/s^2)",
    "bridge_static_displacement": "the train's static response at the stations (m)",
    "bridge_modal_displacement": "modal coordinates of the structure (mass-normalised)",
    "bridge_modal_velocity": "their rates",
    "bridge_modal_acceleration": "their accelerations",
    "station_shape": "mode shapes at the stations (station, mode)",
    "deck_shape": "mode shapes on a fine grid along the deck (deck_x, mode)",
    "bridge_twist": "deck rotation about x at the stations (rad)",
    "bridge_radial_displacement": "outward deck displacement at the stations (m)",
    "bridge_lateral_displacement": "lateral deck displacement at the stations (m)",
    "bridge_lateral_acceleration": "lateral deck acceleration at the stations (m/s^2)",
    "vehicle_displacement": "vehicle DOFs (m or rad)",
    "vehicle_velocity": "vehicle DOF rates",
    "vehicle_acceleration": "vehicle DOF accelerations",
    "contact_force": "wheel–rail contact force (N, compression positive)",
    "wheel_position": "x of each wheel (m)",
    "wheel_irregularity": "rail profile under each wheel (m, z up)",
    "contact_loss": "the contact force is ≤ 0 (bool)",
    "element_force": "force of each vehicle force element (N, tension positive)",
    "element_deflection": "deflection of each force element (m)",
    "coupling_force": "longitudinal force of each coupling of a train (N, tension positive)",
    "engaged": "buffers or draft gear engaged (bool, per element)",
    "stop_engaged": "bump stop engaged (bool, per element)",
    "sliding": "friction element sliding (bool, per element)",
    "past_knee": "piecewise-linear element past a knee (bool, per element)",
    "flange_contact": "flange in contact (bool)",
    "rail_displacement": "rail displacement at the rail stations (m, track axis)",
    "rail_displacement_per_rail": "the same per rail",
    "pad_force": "pad force of the sleeper nearest each rail station (N)",
    "pad_force_per_rail": "the same per rail",
    "sleeper_displacement": "sleeper displacement nearest each rail station (m)",
    "sleeper_displacement_per_rail": "the same per rail",
    "wheel_lateral_shift": "lateral shift of each steering wheel over its rail (m)",
    "contact_force_lateral": "lateral force of the rail on each steering wheel (N)",
    "creep_force": "creep forces (N; longitudinal, lateral)",
    "creep_moment": "spin creep moment (N m)",
    "creepage": "creepages (longitudinal, lateral, spin)",
    "flange_force": "flange force (N)",
    "track_curvature": "alignment curvature at the wheels (1/m)",
    "cant_deficiency": "cant deficiency at the wheels (m)",
    "uncompensated_lateral_acceleration": "uncompensated lateral acceleration (m/s^2)",
}
"""Every channel name, with a one-line description (units and signs: railvib.results)."""


PLOT_CHANNELS = {
    "midspan_deflection": ("bridge_displacement",),
    "midspan_acceleration": ("bridge_acceleration",),
    "vehicle_acceleration": ("vehicle_acceleration",),
    "midspan_lateral": ("bridge_lateral_displacement", "bridge_lateral_acceleration"),
    "wheelset_lateral": ("wheel_position", "wheel_lateral_shift", "contact_force_lateral",
                         "flange_contact"),
    "coupling_forces": ("coupling_force", "element_force"),
    "derailment_quotients": ("contact_force", "contact_force_lateral", "wheel_position"),
    "car_body_comfort": ("vehicle_acceleration",),
}
"""The channels each standard plot draws (the function of the same name in
:mod:`railvib.post.plotting` and :mod:`railvib.post.train_plots`)."""


def unknown_channels(names: list[str]) -> list[str]:
    """Problem lines for the names in ``names`` that are not channels."""
    bad = [name for name in names if name not in CHANNELS]
    if not bad:
        return []
    return [f"unknown channel(s) {', '.join(map(repr, bad))}; valid: {', '.join(CHANNELS)}"]


def require(ds: xr.Dataset, names: list[str] | tuple[str, ...], purpose: str) -> None:
    """Raise :class:`ModelError` naming the channels of ``names`` that ``ds`` lacks (a run
    recorded with ``output.channels``) and what needs them."""
    missing = [name for name in names if name not in ds]
    if missing:
        raise ModelError(f"output.channels: {purpose} needs {', '.join(missing)}, which this "
                         "run did not record; add them to output.channels or leave it out",
                         title="channel not recorded")  # fmt: skip


def has(ds: xr.Dataset, *names: str) -> bool:
    """Whether ``ds`` holds every channel of ``names``."""
    return all(name in ds for name in names)
