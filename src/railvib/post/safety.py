"""Running safety of wheelsets that steer: derailment quotient, track shifting force, wheel
unloading, Nadal's limit — with the signal processing of EN 14363.

Quantities (per wheel, from the channels of ``railvib.record``; docs/theory/lateral.md):

* Y: the lateral force of the wheel on its rail, positive outward (the wheel pushing its rail
  towards the field side): Y = −s F_y with F_y the rail's force on the wheel (+y) and s = +1 for
  a left wheel, −1 for a right one; Q the vertical contact force (compression positive).
* Y/Q, the derailment quotient; ΣY = F_y,left + F_y,right of a wheelset, the track shifting
  force (its magnitude); ΔQ/Q0 = (Q0 − Q)/Q0, the wheel unloading against the static load Q0.

Processing (EN 14363:2016, §7.5–7.6; the assessment quantities table reproduced e.g. by GENSYS,
"Acceptance test according to UIC 518 and EN 14363"): each signal is low-pass filtered at 20 Hz
(4th-order Butterworth, forward–backward: no phase shift); (Y/Q)₂ₘ and (ΣY)₂ₘ are then averaged
over a sliding window of 2 m of track, sampled every 0.5 m; the estimated extremes are the
0.15 % and 99.85 % percentiles (F1, F2) of the processed signal, of which the larger magnitude is
assessed. Q is assessed by its 99.85 % percentile of the 20 Hz signal, the unloading by its
0.15 % percentile. Limits:

* (Y/Q)₂ₘ ≤ 0.8 (EN 14363 for curve radii ≥ 250 m);
* (ΣY)₂ₘ ≤ α (10 kN + P0/3), P0 the static axle load (Prud'homme's limit; α = 1, 0.85 for
  freight wagons);
* Nadal's flange-climbing limit (Y/Q)_Nadal = (tan γ − μ)/(1 + μ tan γ) for the flange angle γ
  and friction coefficient μ, reported beside it (70° and 0.36 give 1.20);
* ΔQ/Q0 ≤ 0.6 (a user limit, the value commonly used for wheel unloading).

A run shorter than the 2 m window, or sampled too coarsely for the 20 Hz filter, is refused
with the numbers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr

from ..channels import require
from ..errors import ModelError

FILTER_HZ = 20.0
WINDOW_M = 2.0
SAMPLING_M = 0.5
PERCENTILES = (0.15, 99.85)
YQ_LIMIT = 0.8
UNLOADING_LIMIT = 0.6


def nadal_limit(flange_angle: float, friction_coefficient: float) -> float:
    """Nadal's limit (tan γ − μ)/(1 + μ tan γ) for the flange angle γ (rad) and friction μ."""
    if not 0 < flange_angle < np.pi / 2:
        raise ModelError(f"flange_angle = {flange_angle!r} rad must lie in (0, π/2)")
    if not friction_coefficient >= 0:
        raise ModelError(f"friction_coefficient = {friction_coefficient!r} must be >= 0")
    t = np.tan(flange_angle)
    return float((t - friction_coefficient) / (1.0 + friction_coefficient * t))


def prudhomme_limit(axle_load: float, alpha: float = 1.0) -> float:
    """α (10 kN + P0/3) in N for the static axle load P0 (N)."""
    return float(alpha * (10e3 + axle_load / 3.0))


def low_pass(values: np.ndarray, time_step: float, cutoff: float = FILTER_HZ) -> np.ndarray:
    """4th-order Butterworth low-pass at ``cutoff`` (Hz), forward–backward, along axis 0."""
    from scipy.signal import butter, sosfiltfilt

    nyquist = 0.5 / time_step
    if cutoff >= nyquist:
        raise ModelError(f"the {cutoff:g} Hz filter needs samples faster than {2 * cutoff:g} Hz; "
                         f"the run has {1 / time_step:.6g} Hz")  # fmt: skip
    sos = butter(4, cutoff / nyquist, output="sos")
    padlen = min(values.shape[0] - 1, 3 * 2 * (sos.shape[0] + 1))
    return sosfiltfilt(sos, values, axis=0, padlen=padlen)


def sliding_mean(values: np.ndarray, distance: np.ndarray, window: float = WINDOW_M,
                 sampling: float = SAMPLING_M) -> np.ndarray:  # fmt: skip
    """Mean over ``window`` metres of track (``distance`` increasing, axis 0), evaluated every
    ``sampling`` metres from the first full window on (trapezoidal mean of the samples)."""
    distance = np.asarray(distance, dtype=float)
    if distance[-1] - distance[0] < window:
        raise ModelError(f"the run covers {distance[-1] - distance[0]:.3g} m of track; the "
                         f"EN 14363 sliding mean needs at least {window:g} m")  # fmt: skip
    ends = np.arange(distance[0] + window, distance[-1] + 1e-9, sampling)
    steps = 0.5 * (values[1:] + values[:-1]) * np.diff(distance)[:, None]
    cumulative = np.concatenate([np.zeros((1, values.shape[1])), np.cumsum(steps, axis=0)])
    out = np.empty((ends.size, values.shape[1]))
    for j in range(values.shape[1]):
        out[:, j] = (np.interp(ends, distance, cumulative[:, j])
                     - np.interp(ends - window, distance, cumulative[:, j])) / window
    return out


def extreme(values: np.ndarray) -> np.ndarray:
    """The larger magnitude of the 0.15 % and 99.85 % percentiles along axis 0."""
    low, high = np.percentile(values, PERCENTILES, axis=0)
    return np.where(np.abs(high) >= np.abs(low), high, low)


@dataclass(frozen=True)
class SafetyLimits:
    """The limits assessed (defaults of the module docstring)."""

    derailment_quotient: float = YQ_LIMIT
    unloading: float = UNLOADING_LIMIT
    prudhomme_alpha: float = 1.0
    flange_angle: float = np.radians(70.0)
    friction_coefficient: float = 0.36


def processed_signals(ds: xr.Dataset) -> xr.Dataset:
    """The EN 14363 processed signals of a run with wheelsets that steer (module docstring):
    ``derailment_quotient`` (Y/Q)₂ₘ (sample, rail_link) and ``track_shifting_force`` (ΣY)₂ₘ
    (sample, wheelset), one sample every 0.5 m of track; the 20 Hz ``vertical_force`` Q
    (time, rail_link), the static load ``static_load`` Q0 (rail_link) and ``axle_load`` P0
    (wheelset)."""
    if "rail_link" not in ds.dims:
        raise ModelError("running safety needs wheelsets that steer (lateral wheel–rail forces); "
                         "this run has none")  # fmt: skip
    require(ds, ["contact_force_lateral", "contact_force", "wheel_position"], "running safety")
    links = [str(n) for n in ds.rail_link.values]
    wheel_index = {str(n): i for i, n in enumerate(ds.wheel.values)}
    columns = [wheel_index[n] for n in links]
    time = ds.time.values
    step = float(np.median(np.diff(time)))
    side = np.array([1.0 if n.endswith("left") else -1.0 for n in links])
    lateral = ds.contact_force_lateral.values
    q = ds.contact_force.values[:, columns]
    q0 = q[0] if not np.any(q[0] <= 0) else np.abs(q).mean(axis=0)
    y = -side * lateral
    distance = ds.wheel_position.values[:, columns[0]] - ds.wheel_position.values[0, columns[0]]
    yq = sliding_mean(low_pass(y / np.where(q > 0, q, np.nan), step), distance)
    wheelsets = [w for w in dict.fromkeys(n.rsplit(".", 1)[0] for n in links)
                 if f"{w}.left" in links and f"{w}.right" in links]  # fmt: skip
    pairs = [(links.index(f"{w}.left"), links.index(f"{w}.right")) for w in wheelsets]
    total = np.stack([lateral[:, a] + lateral[:, b] for a, b in pairs], axis=1)
    shift = sliding_mean(low_pass(total, step), distance)
    return xr.Dataset(
        {
            "derailment_quotient": (("sample", "rail_link"), yq),
            "track_shifting_force": (("sample", "wheelset"), shift, {"units": "N"}),
            "vertical_force": (("time", "rail_link"), low_pass(q, step), {"units": "N"}),
            "static_load": ("rail_link", q0, {"units": "N"}),
            "axle_load": ("wheelset", [q0[a] + q0[b] for a, b in pairs], {"units": "N"}),
        },
        coords={"rail_link": links, "wheelset": wheelsets, "time": time},
    )


def running_safety(ds: xr.Dataset, limits: SafetyLimits = SafetyLimits()) -> xr.Dataset:
    """Y/Q, ΣY and ΔQ/Q0 of every wheel and wheelset of a run with wheelsets that steer, processed
    as EN 14363 (module docstring), with their limits and pass flags. Dims ``rail_link`` (wheels)
    and ``wheelset``."""
    signals = processed_signals(ds)
    q0, q_filtered = signals.static_load.values, signals.vertical_force.values
    unloading = (q0 - np.percentile(q_filtered, PERCENTILES[0], axis=0)) / q0
    nadal = nadal_limit(limits.flange_angle, limits.friction_coefficient)
    sum_limit = np.array([prudhomme_limit(p, limits.prudhomme_alpha)
                          for p in signals.axle_load.values])  # fmt: skip
    yq_max = extreme(signals.derailment_quotient.values)
    sum_max = extreme(signals.track_shifting_force.values)
    return xr.Dataset(
        {
            "derailment_quotient": ("rail_link", yq_max, {"description": "(Y/Q)2m, F1/F2"}),
            "derailment_quotient_limit": ((), limits.derailment_quotient),
            "nadal_limit": ((), nadal),
            "derailment_quotient_ok": ("rail_link", np.abs(yq_max) <= limits.derailment_quotient),
            "vertical_force_max": ("rail_link", np.percentile(q_filtered, PERCENTILES[1], axis=0),
                                   {"units": "N"}),
            "wheel_unloading": ("rail_link", unloading, {"description": "ΔQ/Q0, 0.15 %"}),
            "wheel_unloading_ok": ("rail_link", unloading <= limits.unloading),
            "track_shifting_force": ("wheelset", sum_max, {"units": "N"}),
            "track_shifting_force_limit": ("wheelset", sum_limit, {"units": "N"}),
            "track_shifting_force_ok": ("wheelset", np.abs(sum_max) <= sum_limit),
        },
        coords={"rail_link": signals.rail_link.values, "wheelset": signals.wheelset.values},
        attrs={"method": "EN 14363: 20 Hz low-pass, 2 m sliding mean every 0.5 m, "
                         "0.15/99.85 % percentiles"},
    )  # fmt: skip


def safety_table(ds: xr.Dataset, limits: SafetyLimits = SafetyLimits()) -> pd.DataFrame:
    """:func:`running_safety` as rows: quantity, where, value, limit, ok."""
    result = running_safety(ds, limits)
    rows = []
    for link in result.rail_link.values:
        at = result.sel(rail_link=link)
        rows.append(("(Y/Q)2m", str(link), float(at.derailment_quotient),
                     limits.derailment_quotient, bool(at.derailment_quotient_ok)))
        rows.append(("ΔQ/Q0", str(link), float(at.wheel_unloading), limits.unloading,
                     bool(at.wheel_unloading_ok)))  # fmt: skip
    for wheelset in result.wheelset.values:
        at = result.sel(wheelset=wheelset)
        rows.append(("(ΣY)2m N", str(wheelset), float(at.track_shifting_force),
                     float(at.track_shifting_force_limit), bool(at.track_shifting_force_ok)))
    return pd.DataFrame(rows, columns=["quantity", "where", "value", "limit", "ok"])
