"""Checks of one run (EN 1990 A2 deck acceleration, deflection and comfort; contact) as
:class:`~railvib.post.eurocode.CheckResult` rows, for reports (``railvib report``).

* per span: peak deck acceleration from the modes up to the EN 1990 A2.4.4.2.1(4)P cut-off
  max(30 Hz, 1.5 f1, f3) (every mode with fewer than three) against γ_bt / γ_df; the largest
  deflection against L/600 (A2.4.4.2.3(1); the standard applies it to LM71 × Φ, here to the
  run's own train);
* per car body: the peak vertical acceleration b_v against the "very good" level of Table A2.9
  (A2.4.4.3.1(2));
* per wheel with contact (not a moving force): the largest unloading ΔQ/Q0 = 1 − Q_min/Q0
  against 1 (Q0 the static load at the start): above 1 the wheel leaves the rail. No standard
  limit is applied (wheel-unloading limits such as 0.6 are national rules);
* with wheelsets that steer (:mod:`railvib.post.safety`, EN 14363 processing): the derailment
  quotient (Y/Q)₂ₘ of every wheel against 0.8 and the track shifting force (ΣY)₂ₘ of every
  wheelset against Prud'homme's α(10 kN + P0/3) (skipped for a run shorter than the 2 m
  window).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .eurocode import (
    CheckResult,
    comfort_check,
    deck_acceleration_check,
    vertical_deflection_check,
)
from .metrics import deck_acceleration_cutoff, span_summary

if TYPE_CHECKING:
    import xarray as xr


def car_body_dofs(ds: xr.Dataset) -> list[str]:
    """The vertical car-body DOFs (``….body.bounce`` / ``….body.z``) of a run."""
    return [str(d) for d in ds.vehicle_dof.values
            if ".body." in str(d) and str(d).endswith(("bounce", ".z"))]  # fmt: skip


def run_checks(ds: xr.Dataset, track: str = "ballasted") -> list[tuple[str, CheckResult]]:
    """(where, check) for every check of the module docstring that the run allows (and its
    recorded channels: a run recorded with ``output.channels`` skips the others)."""
    rows = []
    if ds.sizes.get("station") and ("bridge_displacement" in ds or "bridge_acceleration" in ds):
        modes = ds.sizes.get("mode", 0)
        cutoff = (deck_acceleration_cutoff(ds)
                  if modes >= 3 and "bridge_modal_acceleration" in ds else None)  # fmt: skip
        spans = span_summary(ds, cutoff_frequency=cutoff)
        for span in spans.span.values:
            one = spans.sel(span=span)
            where = f"span {int(span)}"
            if "max_deck_acceleration" in one:
                rows.append((where, deck_acceleration_check(float(one.max_deck_acceleration),
                                                            track)))  # fmt: skip
            if "span_length" in one.coords and "max_deflection" in one:
                rows.append((where, vertical_deflection_check(
                    max(float(one.max_deflection), 0.0), float(one.span_length))))  # fmt: skip
    for dof in car_body_dofs(ds) if "vehicle_acceleration" in ds else ():
        peak = float(abs(ds.vehicle_acceleration.sel(vehicle_dof=dof)).max())
        rows.append((dof, comfort_check(peak)))
    for wheel in ds.wheel.values if "contact_force" in ds else ():
        force = ds.contact_force.sel(wheel=wheel).values
        if np.ptp(force) == 0.0:
            continue  # a moving force (its load never changes): nothing to check
        static = float(force[0])
        if static <= 0:
            continue
        unloading = 1.0 - float(force.min()) / static
        rows.append((str(wheel), CheckResult(
            "wheel unloading ΔQ/Q0 (contact kept while ≤ 1)", unloading, 1.0, "1", unloading,
            unloading <= 1.0, "railvib: loss of wheel–rail contact (no standard limit)")))
    if "rail_link" in ds.dims:
        rows += _safety_checks(ds)
    return rows


def _safety_checks(ds: xr.Dataset) -> list[tuple[str, CheckResult]]:
    from ..errors import ModelError
    from .safety import running_safety

    try:
        result = running_safety(ds)
    except ModelError:
        return []
    rows = []
    limit = float(result.derailment_quotient_limit)
    for link in result.rail_link.values:
        value = abs(float(result.derailment_quotient.sel(rail_link=link)))
        rows.append((str(link), CheckResult("derailment quotient (Y/Q)2m", value, limit, "1",
                                            value / limit, value <= limit,
                                            "EN 14363: 0.8 for R ≥ 250 m")))  # fmt: skip
    for wheelset in result.wheelset.values:
        at = result.sel(wheelset=wheelset)
        value, bound = abs(float(at.track_shifting_force)), float(at.track_shifting_force_limit)
        rows.append((str(wheelset), CheckResult("track shifting force (ΣY)2m", value, bound, "N",
                                                value / bound, value <= bound,
                                                "EN 14363, Prud'homme α(10 kN + P0/3)")))
    return rows
