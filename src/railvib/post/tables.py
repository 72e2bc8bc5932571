"""Tidy tables (pandas DataFrames) of results, for CSV output and printing."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .metrics import (
    dynamic_amplification,
    max_deck_acceleration,
    max_deflection,
    span_summary,
    station_names,
)

if TYPE_CHECKING:
    import pandas as pd
    import xarray as xr


def _station_location(x: float, name: str, single_span: bool) -> str:
    """``x = 12.5 m (midspan)`` on a single span (other stations by position only, as
    before), ``x = 10 m (span 1 midspan)``, ``x = 20 m (support 2)`` or ``x = 33 m (span 2)``
    on several spans."""
    if single_span:
        return f"x = {x:g} m" + (" (midspan)" if name == "span 1 midspan" else "")
    return f"x = {x:g} m ({name.split(' x = ')[0]})"


def run_table(ds: xr.Dataset) -> pd.DataFrame:
    """Headline quantities of one run: one row per (quantity, location). Locations are the
    stations (named by span on a bridge of several spans) and then every span (``span 1
    (0-20 m)``: the worst of its stations); a station on a support has no dynamic
    amplification row (its static deflection is zero). A run recorded with
    ``output.channels`` has the rows its channels give."""
    import pandas as pd

    rows = []
    if ds.sizes.get("station") and ("bridge_displacement" in ds or "bridge_acceleration" in ds):
        rows += _bridge_rows(ds)
    if "vehicle_acceleration" in ds:
        for dof, value in abs(ds.vehicle_acceleration).max("time").to_series().items():
            unit = "rad/s^2" if dof.rsplit(".", 1)[-1] in {"roll", "pitch", "yaw"} else "m/s^2"
            rows.append(("max vehicle acceleration", dof, float(value), unit))
    if "contact_force" in ds:
        force = ds.contact_force
        for wheel in ds.wheel.values:
            one = force.sel(wheel=wheel)
            rows.append(("min contact force", str(wheel), float(one.min()), "N"))
            rows.append(("max contact force", str(wheel), float(one.max()), "N"))
    if "rail_link" in ds.dims:
        rows += _lateral_rows(ds) + _lateral_deck_rows(ds)
    if "coupling_force" in ds:  # coupled trains: the hook's pull and the buffers' push
        for coupling in ds.coupling.values:
            force = ds.coupling_force.sel(coupling=coupling)
            rows.append(("max coupling tension", str(coupling), float(force.max()), "N"))
            rows.append(("max coupling compression", str(coupling), float(-force.min()), "N"))
    if "energy_residual" in ds.attrs:  # railvib.post.energy: the balance's check line
        rows.append(("energy balance residual", f"of the scale {ds.attrs['energy_scale']:.3g} J",
                     100 * float(ds.attrs["energy_residual"]), "%"))  # fmt: skip
    return pd.DataFrame(rows, columns=["quantity", "location", "value", "unit"])


def _bridge_rows(ds: xr.Dataset) -> list[tuple]:
    """Per station, then per span: deflection, dynamic amplification, deck acceleration (those
    the recorded channels give)."""
    spans = span_summary(ds)
    single = spans.sizes["span"] == 1
    per_station = {}
    if "bridge_displacement" in ds:
        per_station["max deflection"] = (max_deflection(ds), "m")
        if "bridge_static_displacement" in ds:
            per_station["dynamic amplification"] = (dynamic_amplification(ds), "-")
    if "bridge_acceleration" in ds:
        per_station["max deck acceleration"] = (max_deck_acceleration(ds), "m/s^2")
    rows = []
    for x, name in zip(ds.station.values, station_names(ds), strict=True):
        where = _station_location(float(x), name, single)
        for quantity, (values, unit) in per_station.items():
            value = float(values.sel(station=x))
            if quantity != "dynamic amplification" or np.isfinite(value):
                rows.append((quantity, where, value, unit))
    names = {"max deflection": "max_deflection", "dynamic amplification": "dynamic_amplification",
             "max deck acceleration": "max_deck_acceleration"}  # fmt: skip
    for span in spans.span.values:
        one = spans.sel(span=span)
        where = f"span {int(span)}"
        if "span_start" in one.coords:
            where += f" ({float(one.span_start):g}-{float(one.span_end):g} m)"
        for quantity, (_, unit) in per_station.items():
            rows.append((quantity, where, float(one[names[quantity]]), unit))
    return rows


def _lateral_rows(ds: xr.Dataset) -> list[tuple]:
    """Wheelsets that steer: largest lateral shift and flange force and the EN 14363
    running-safety quantities (:mod:`railvib.post.safety`; skipped for a run shorter than their
    2 m window or without their channels). With one vehicle its ``vehicle[0].`` prefix is left
    out of the locations (80 columns)."""
    from ..errors import ModelError
    from .safety import safety_table

    names = [str(n) for n in ds.rail_link.values]
    single = all(n.startswith("vehicle[0].") for n in names)

    def where(name: str) -> str:
        return name.removeprefix("vehicle[0].") if single else name

    rows = []
    for link in names:
        at = ds.sel(rail_link=link)
        if "wheel_lateral_shift" in ds:
            rows.append(("max |lateral shift|", where(link),
                         float(abs(at.wheel_lateral_shift).max()), "m"))  # fmt: skip
        if "flange_force" in ds:
            rows.append(("max flange force", where(link), float(at.flange_force.max()), "N"))
    try:
        for row in safety_table(ds).itertuples():
            unit = "N" if row.quantity.endswith(" N") else "-"
            verdict = "ok" if row.ok else "EXCEEDED"
            rows.append((f"{row.quantity.removesuffix(' N')} ≤ {row.limit:.3g} {verdict}",
                         where(row.where), row.value, unit))  # fmt: skip
    except ModelError:
        pass  # the run is too short for the EN 14363 processing, or lacks its channels
    return rows


def _lateral_deck_rows(ds: xr.Dataset) -> list[tuple]:
    """The deck's lateral response and the alignment's largest uncompensated acceleration."""
    rows = []
    for name in ("bridge_lateral_displacement", "bridge_lateral_acceleration"):
        if name in ds:
            value = abs(ds[name]).max("time")
            unit = "m" if name.endswith("displacement") else "m/s^2"
            for x in ds.station.values:
                rows.append((f"max {name.removeprefix('bridge_').replace('_', ' ')}",
                             f"x = {x:g} m", float(value.sel(station=x)), unit))  # fmt: skip
    if "uncompensated_lateral_acceleration" in ds:
        rows.append(("max |a_nc| (uncompensated)", "wheels",
                     float(abs(ds.uncompensated_lateral_acceleration).max()), "m/s^2"))
    return rows


def sweep_table(summary: xr.Dataset) -> pd.DataFrame:
    """One row per case, speed and span (``span``, 1-based from the entry end): the deflection
    and dynamic amplification at the span's midpoint, the largest deck acceleration over the
    span's stations and (with vehicles) the largest vehicle acceleration."""
    import xarray as xr

    spans = span_summary(summary)
    columns = {
        "max_deflection_midspan_m": spans.midspan_max_deflection,
        "dynamic_amplification_midspan": spans.midspan_dynamic_amplification,
        "max_deck_acceleration_m_s2": spans.max_deck_acceleration,
    }
    if "max_vehicle_acceleration" in summary:
        columns["max_vehicle_acceleration_m_s2"] = summary.max_vehicle_acceleration.max(
            "vehicle_dof"
        )
    frame = xr.Dataset(columns).reset_coords(drop=True)
    dims = [d for d in frame.dims if d != "span"] + ["span"]
    frame = frame.transpose(*dims).to_dataframe().reset_index()
    frame.insert(frame.columns.get_loc("speed") + 1, "speed_km_h", frame["speed"] * 3.6)
    return frame
