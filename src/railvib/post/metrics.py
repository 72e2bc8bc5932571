"""Metrics of a run, computed from its results Dataset (DESIGN.md §5 channels).

Deflection is reported downward positive: ``deflection = −bridge_displacement``.
Per-station metrics (``max_deflection``, ``dynamic_amplification``, …) have the ``station``
dim; :func:`span_summary` reduces them to one value per span (dim ``span``): the worst station
of each span, where a station on a support (no static deflection, so no dynamic amplification)
drops out of the span's dynamic amplification instead of making it NaN.
"""

from __future__ import annotations

import json
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from ..bridges import stations as named
from ..channels import require
from ..errors import ModelError

if TYPE_CHECKING:
    import xarray as xr


@lru_cache(maxsize=32)
def _bounds_of_bridge_json(text: str) -> tuple[tuple[float, float], ...]:
    from pydantic import TypeAdapter

    from ..bridges import Bridge

    return tuple(named.span_bounds(TypeAdapter(Bridge).validate_python(json.loads(text))))


def span_bounds(ds: xr.Dataset | xr.DataArray) -> list[tuple[float, float]]:
    """(start, end) of each span in m: from the bridge of the scenario in the attrs
    (``scenario_json``, written by ``simulate`` and ``sweep``), else one span
    [0, ``bridge_span``]."""
    text = ds.attrs.get("scenario_json")
    if text:
        bridge = json.loads(text).get("bridge")
        if bridge:
            return list(_bounds_of_bridge_json(json.dumps(bridge, sort_keys=True)))
    span = float(ds.attrs.get("bridge_span", 0.0))
    return [(0.0, span)] if span > 0 else []


def station_spans(ds: xr.Dataset | xr.DataArray) -> xr.DataArray:
    """1-based span index of each station (int, dim ``station``): the ``station_span``
    coordinate, or else from :func:`span_bounds`."""
    import xarray as xr

    if "station_span" in ds.coords and not ds.station_span.isnull().any():
        return ds.station_span.astype(int)
    bounds = span_bounds(ds) or [(0.0, float(np.max(ds.station, initial=0.0)))]
    spans = named.station_spans(ds.station.values, bounds)
    return xr.DataArray(spans, dims="station", coords={"station": ds.station}, name="station_span")


def station_names(ds: xr.Dataset | xr.DataArray) -> list[str]:
    """Name of each station (``"span 1 midspan"``, …): the ``station_name`` coordinate, or else
    from :func:`span_bounds` (:func:`railvib.bridges.stations.station_names`)."""
    if "station_name" in ds.coords:
        return [str(n) for n in ds.station_name.values]
    return named.station_names(ds.station.values, span_bounds(ds))


def midspans(ds: xr.Dataset | xr.DataArray) -> list[float]:
    """Midspan of every span (m), each one of the stations: the stations named
    ``"span k midspan"``, or else the midpoints of :func:`span_bounds`."""
    if not ds.sizes.get("station"):
        raise ModelError("this run has no bridge stations (vehicle-only run)")
    if "station_name" in ds.coords:
        names = [str(n) for n in ds.station_name.values]
        found = {int(n.split()[1]): float(x) for n, x in zip(names, ds.station.values, strict=True)
                 if n.startswith("span ") and n.endswith(" midspan")}  # fmt: skip
        if found and sorted(found) == list(range(1, len(found) + 1)):
            return [found[k] for k in sorted(found)]
    return named.midpoints(span_bounds(ds))


def midspan(ds: xr.Dataset | xr.DataArray, span: int | None = None) -> float:
    """Position of the midspan of span ``span`` (1-based; may be left out for a single-span
    bridge) in m; always one of the stations."""
    middles = midspans(ds)
    if span is None:
        if len(middles) > 1:
            raise ModelError(
                f"this bridge has {len(middles)} spans (midspans at "
                f"{', '.join(f'{x:g} m' for x in middles)}); give span = 1 … {len(middles)}"
            )
        span = 1
    if not 1 <= span <= len(middles):
        raise ModelError(f"span = {span} is not a span of this bridge; valid: 1 … {len(middles)}")
    return middles[span - 1]


def per_span(da: xr.DataArray, spans: xr.DataArray | None = None) -> xr.DataArray:
    """Largest value over the stations of each span (dim ``span``, 1-based coordinate);
    ``spans`` is :func:`station_spans` of the data (by default of ``da`` itself)."""
    spans = station_spans(da) if spans is None else spans
    spans = spans.rename("span").reset_coords(drop=True)
    da = da.drop_vars([c for c in da.coords if c != "station" and "station" in da[c].dims])
    return da.groupby(spans).max("station")


def _at(da: xr.DataArray, station: float | None) -> xr.DataArray:
    return da if station is None else da.sel(station=station, method="nearest")


def max_deflection(ds: xr.Dataset, station: float | None = None) -> xr.DataArray:
    """Largest downward deflection over time (m), per station or at the nearest ``station``."""
    require(ds, ["bridge_displacement"], "the deflection")
    return (-_at(ds.bridge_displacement, station)).max("time")


def dynamic_amplification(ds: xr.Dataset, station: float | None = None) -> xr.DataArray:
    """Dynamic amplification factor: max dynamic deflection / max static deflection of the same
    train (static wheel loads at the same positions, same modal model)."""
    require(ds, ["bridge_displacement", "bridge_static_displacement"], "dynamic amplification")
    dynamic = max_deflection(ds, station)
    static = (-_at(ds.bridge_static_displacement, station)).max("time")
    ratio = dynamic / static
    ratio.attrs = {"units": "1", "long_name": "dynamic amplification"}  # not the channels' m
    return ratio


def deck_acceleration(ds: xr.Dataset, cutoff_frequency: float | None = None) -> xr.DataArray:
    """Vertical deck acceleration at the stations (m/s²), from the modes with frequency up to
    ``cutoff_frequency`` (Hz; modal truncation as EN 1990 A2.4.4.2.1 allows), or all modes."""
    import xarray as xr

    if cutoff_frequency is None:
        require(ds, ["bridge_acceleration"], "the deck acceleration")
        return ds.bridge_acceleration
    require(ds, ["bridge_modal_acceleration", "station_shape"],
            "the deck acceleration with a cut-off frequency")  # fmt: skip
    keep = ds.mode_frequency <= cutoff_frequency
    modal = ds.bridge_modal_acceleration.where(keep, 0.0)
    return xr.dot(modal, ds.station_shape, dim="mode")


def deck_acceleration_cutoff(ds: xr.Dataset) -> float:
    """EN 1990 A2.4.4.2.1(4)P cut-off (Hz) for the run's deck accelerations,
    max(30 Hz, 1.5 f1, f3) of the ``mode_frequency`` coordinate
    (:func:`railvib.post.eurocode.acceleration_cutoff_frequency`); a run with fewer than three
    modes raises :class:`~railvib.errors.ModelError` (f3 is unknown, though every mode it has
    lies below the cut-off)."""
    from .eurocode import acceleration_cutoff_frequency

    if "mode_frequency" not in ds.coords:
        raise ModelError("this run has no bridge modes (mode_frequency) to apply a cut-off to")
    return acceleration_cutoff_frequency(ds.mode_frequency.values)


def max_deck_acceleration(
    ds: xr.Dataset, station: float | None = None, cutoff_frequency: float | None = None
) -> xr.DataArray:
    """Largest absolute vertical deck acceleration (m/s²), optionally from the modes up to
    ``cutoff_frequency`` (Hz) only."""
    return abs(_at(deck_acceleration(ds, cutoff_frequency), station)).max("time")


def max_vehicle_acceleration(ds: xr.Dataset) -> xr.DataArray:
    """Largest absolute acceleration of each vehicle DOF (m/s² or rad/s²)."""
    require(ds, ["vehicle_acceleration"], "the vehicle accelerations")
    return abs(ds.vehicle_acceleration).max("time")


def span_summary(ds: xr.Dataset, cutoff_frequency: float | None = None) -> xr.Dataset:
    """Per-span values (dim ``span``, 1-based; coords ``midspan``, ``span_start``,
    ``span_end``, ``span_length`` in m) of a run Dataset or of a sweep summary
    (:func:`railvib.studies.sweep.case_summary`), the worst station of each span:

    * ``max_deflection`` (m, down positive) and ``max_deck_acceleration`` (m/s²; for a run
      from the modes up to ``cutoff_frequency``): the largest over the span's stations;
    * ``dynamic_amplification``: the largest over the span's stations where it is defined
      (a station on a support has no static deflection and drops out, so the span's value is
      never NaN);
    * ``midspan_max_deflection``, ``midspan_dynamic_amplification``: at the span's midpoint.

    Extra dims of the summary (``speed``, ``train``, varied fields) are kept. Of a run
    recorded with ``output.channels``, the values its channels give (at least one)."""
    import xarray as xr

    if "time" in ds.dims:
        values = {}
        if "bridge_displacement" in ds:
            values["max_deflection"] = max_deflection(ds)
            if "bridge_static_displacement" in ds:
                values["dynamic_amplification"] = dynamic_amplification(ds)
        if ("bridge_acceleration" if cutoff_frequency is None
                else "bridge_modal_acceleration") in ds:  # fmt: skip
            values["max_deck_acceleration"] = max_deck_acceleration(
                ds, cutoff_frequency=cutoff_frequency)
        if not values:
            require(ds, ["bridge_displacement", "bridge_acceleration"], "the span summary")
    else:
        values = {name: ds[name] for name in ("max_deflection", "dynamic_amplification",
                                              "max_deck_acceleration")}  # fmt: skip
    spans = station_spans(ds)
    out = xr.Dataset({name: per_span(v, spans) for name, v in values.items()})
    middles = np.array(midspans(ds))
    if middles.size == out.sizes["span"] and "max_deflection" in out:

        def at_middles(da: xr.DataArray) -> xr.DataArray:
            picked = da.sel(station=xr.DataArray(middles, dims="span"), method="nearest")
            return picked.drop_vars([c for c in picked.coords if c.startswith("station")])

        out["midspan_max_deflection"] = at_middles(values["max_deflection"])
        if "dynamic_amplification" in values:
            out["midspan_dynamic_amplification"] = at_middles(values["dynamic_amplification"])
    if middles.size == out.sizes["span"]:
        out = out.assign_coords(midspan=("span", middles, {"units": "m"}))
    bounds = span_bounds(ds)
    if len(bounds) == out.sizes["span"]:
        start, end = (np.array(v) for v in zip(*bounds, strict=True))
        out = out.assign_coords(span_start=("span", start, {"units": "m"}),
                                span_end=("span", end, {"units": "m"}),
                                span_length=("span", end - start, {"units": "m"}))  # fmt: skip
    units = {"max_deflection": "m", "dynamic_amplification": "1", "max_deck_acceleration": "m/s^2",
             "midspan_max_deflection": "m", "midspan_dynamic_amplification": "1"}  # fmt: skip
    for name in out.data_vars:
        out[name].attrs["units"] = units[name]
    return out
