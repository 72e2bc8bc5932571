"""Ride comfort from car-body accelerations: Sperling's Wz, EN 12299 N_MV, ISO 2631 weighted rms.

Frequency weightings (ISO 2631-1:1997 Annex A, ISO 2631-4:2001, EN 12299:2009; parameters as
tabulated in ISO 8041): ``W(s) = K H_h H_l H_t H_s`` with ω_i = 2π f_i and

* band limiting ``H_h = s² / (s² + ω1 s/Q1 + ω1²)``, ``H_l = ω2² / (s² + ω2 s/Q2 + ω2²)``;
* acceleration–velocity transition ``H_t = (1 + s/ω3) / (1 + s/(Q4 ω4) + s²/ω4²)``;
* upward step ``H_s = (s² + ω5 s/Q5 + ω5²) / (s² + ω6 s/Q6 + ω6²)``.

    weighting  f1   f2   f3    f4    Q4    f5    Q5    f6    Q6    K      use
    W_b        0.4  100  16    16    0.55  2.5   0.9   4     0.95  1.024  vertical (EN 12299)
    W_c        0.4  100  8     8     0.63  –     –     –     –     1      seat back (x)
    W_d        0.4  100  2     2     0.63  –     –     –     –     1      horizontal (x, y)
    W_k        0.4  100  12.5  12.5  0.63  2.37  0.91  3.35  0.91  1      vertical (ISO 2631-1)

Q1 = Q2 = 1/√2. Time series are weighted by the bilinear transform of W(s) (``scipy.signal``);
it warps frequencies near Nyquist, so sample at ten times the highest frequency of interest.

* Sperling (seed 000, Eqs. 49–50; Sperling 1941): for each line of the one-sided amplitude
  spectrum A_i (cm/s²) at f_i, ``Wz_i = 0.896 (A_i³ F(f_i) / f_i)^{1/10}`` and
  ``Wz = (Σ Wz_i¹⁰)^{1/10}``, with F(f) = 0.325 f² (0.5–5.9 Hz), 400/f² (5.9–20 Hz), 1 above
  (vertical) and 0.8 f² (0.5–5.4 Hz), 650/f² (5.4–26 Hz), 1 above (lateral). Eq. 50 of 000
  prints 0.325 without the f², which would make F jump from 0.325 to 11.5 at 5.9 Hz.
* EN 12299 mean comfort, standard method (floor): ``N_MV = 6 √(a_XP95² + a_YP95² + a_ZP95²)``,
  a_P95 the 95th percentile of the rms values of the W_d (x, y) and W_b (z) weighted floor
  accelerations over consecutive 5 s windows (a 5 min record gives 60 of them).
* ISO 2631-1: weighted rms ``a_w = √(mean a_W²)`` and the vector sum
  ``a_v = √(k_x² a_wx² + k_y² a_wy² + k_z² a_wz²)`` (W_d horizontal, W_k vertical by default).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..channels import require
from ..errors import ModelError

if TYPE_CHECKING:
    import xarray as xr


@dataclass(frozen=True)
class Weighting:
    """Parameters of a frequency weighting (Hz; ``inf`` where a stage is absent)."""

    f1: float
    f2: float
    f3: float
    f4: float
    q4: float
    f5: float = np.inf
    q5: float = 1.0
    f6: float = np.inf
    q6: float = 1.0
    gain: float = 1.0
    q1: float = 1 / np.sqrt(2)
    q2: float = 1 / np.sqrt(2)


WEIGHTINGS = {
    "Wb": Weighting(0.4, 100.0, 16.0, 16.0, 0.55, 2.5, 0.9, 4.0, 0.95, 1.024),
    "Wc": Weighting(0.4, 100.0, 8.0, 8.0, 0.63),
    "Wd": Weighting(0.4, 100.0, 2.0, 2.0, 0.63),
    "Wk": Weighting(0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91),
}


def _weighting(name: str) -> Weighting:
    if name not in WEIGHTINGS:
        raise ModelError(f"weighting {name!r} is unknown; valid: {', '.join(WEIGHTINGS)}")
    return WEIGHTINGS[name]


def floor_acceleration(
    ds: xr.Dataset, vehicle: int = 0, x: float = 0.0, y: float = 0.0
) -> xr.DataArray:
    """Vertical acceleration (m/s²) of the car-body point (x, y) from the body's geometric
    centre: ``z̈ + y·roll̈ − x·pitcḧ`` of ``vehicle_acceleration`` (DOFs a model lacks count as
    zero)."""
    import xarray as xr

    require(ds, ["vehicle_acceleration"], "the floor acceleration")
    acceleration = ds["vehicle_acceleration"]
    dofs = set(acceleration["vehicle_dof"].values.tolist())
    total = xr.zeros_like(acceleration.isel(vehicle_dof=0, drop=True))
    found = False
    for motion, lever in (("bounce", 1.0), ("roll", y), ("pitch", -x)):
        name = f"vehicle[{vehicle}].body.{motion}"
        if name in dofs:
            total = total + lever * acceleration.sel(vehicle_dof=name, drop=True)
            found = found or motion == "bounce"
    if not found:
        raise ModelError(f"vehicle[{vehicle}] has no body.bounce DOF in the results")
    return total.rename("floor_acceleration")


def _quadratic_roots(omega: float, q: float) -> np.ndarray:
    """Roots of s² + ω s/Q + ω²."""
    return np.roots([1.0, omega / q, omega**2])


def weighting_zpk(name: str) -> tuple[np.ndarray, np.ndarray, float]:
    """Zeros, poles and gain of the analogue weighting W(s) (rad/s)."""
    w = _weighting(name)
    om = {k: 2 * np.pi * getattr(w, k) for k in ("f1", "f2", "f3", "f4", "f5", "f6")}
    zeros = [0.0, 0.0]  # high pass
    poles = [*_quadratic_roots(om["f1"], w.q1), *_quadratic_roots(om["f2"], w.q2)]
    gain = w.gain * om["f2"] ** 2
    if np.isfinite(w.f4):  # (1 + s/ω3)/(1 + s/(Q4ω4) + s²/ω4²)
        zeros.append(-om["f3"])
        poles += list(_quadratic_roots(om["f4"], w.q4))
        gain *= om["f4"] ** 2 / om["f3"]
    if np.isfinite(w.f5):
        zeros += list(_quadratic_roots(om["f5"], w.q5))
        poles += list(_quadratic_roots(om["f6"], w.q6))
    return np.array(zeros, dtype=complex), np.array(poles, dtype=complex), float(gain)


def weighting_gain(name: str, frequency: np.ndarray) -> np.ndarray:
    """|W(j 2π f)| of the analogue weighting at ``frequency`` (Hz)."""
    import scipy.signal

    zeros, poles, gain = weighting_zpk(name)
    _, response = scipy.signal.freqs_zpk(zeros, poles, gain, 2 * np.pi * np.asarray(frequency))
    return np.abs(response)


def weighting_filter(name: str, sampling_frequency: float) -> np.ndarray:
    """Second-order sections of the digital weighting (bilinear transform of W(s))."""
    import scipy.signal

    if not sampling_frequency > 0:
        raise ModelError(f"sampling_frequency = {sampling_frequency!r} Hz must be > 0")
    zeros, poles, gain = weighting_zpk(name)
    z, p, k = scipy.signal.bilinear_zpk(zeros, poles, gain, sampling_frequency)
    return scipy.signal.zpk2sos(z, p, k)


def _samples(acceleration, sampling_frequency: float | None) -> tuple[np.ndarray, float]:
    """Values and sampling frequency of a series (a DataArray over ``time`` gives its own)."""
    import xarray as xr

    if isinstance(acceleration, xr.DataArray):
        times = np.asarray(acceleration["time"], dtype=float)
        steps = np.diff(times)
        if steps.size == 0 or np.ptp(steps) > 1e-6 * steps.mean():
            raise ModelError("the acceleration must be sampled at a constant time step")
        fs = 1.0 / steps.mean() if sampling_frequency is None else sampling_frequency
        return np.asarray(acceleration.transpose("time", ...), dtype=float), float(fs)
    if sampling_frequency is None:
        raise ModelError("sampling_frequency is required for a plain array")
    return np.asarray(acceleration, dtype=float), float(sampling_frequency)


def weighted(acceleration, name: str, sampling_frequency: float | None = None) -> np.ndarray:
    """The acceleration (time along axis 0) filtered by the weighting ``name``."""
    import scipy.signal

    values, fs = _samples(acceleration, sampling_frequency)
    return scipy.signal.sosfilt(weighting_filter(name, fs), values, axis=0)


def weighted_rms(acceleration, name: str, sampling_frequency: float | None = None) -> np.ndarray:
    """ISO 2631-1 weighted rms acceleration a_w (m/s²) over the whole record."""
    return np.sqrt(np.mean(weighted(acceleration, name, sampling_frequency) ** 2, axis=0))


def vibration_total_value(
    longitudinal,
    lateral,
    vertical,
    sampling_frequency: float | None = None,
    *,
    vertical_weighting: str = "Wk",
    factors: tuple[float, float, float] = (1.0, 1.0, 1.0),
) -> float:
    """ISO 2631-1 (8.2) vector sum a_v = √(Σ k_i² a_wi²): W_d on x, y, ``vertical_weighting``
    (W_k, or W_b for rail vehicles per ISO 2631-4) on z; ``factors`` k_x, k_y, k_z."""
    a = [
        weighted_rms(longitudinal, "Wd", sampling_frequency),
        weighted_rms(lateral, "Wd", sampling_frequency),
        weighted_rms(vertical, vertical_weighting, sampling_frequency),
    ]
    return float(np.sqrt(sum((k * ai) ** 2 for k, ai in zip(factors, a, strict=True))))


def window_rms(signal: np.ndarray, sampling_frequency: float, window: float = 5.0) -> np.ndarray:
    """rms over consecutive windows of ``window`` seconds (an incomplete last window is left
    out)."""
    n = int(round(window * sampling_frequency))
    count = signal.shape[0] // n if n > 0 else 0
    if count == 0:
        raise ModelError(
            f"the record ({signal.shape[0] / sampling_frequency:.6g} s) is shorter than one "
            f"{window:g} s window"
        )
    blocks = signal[: count * n].reshape(count, n, *signal.shape[1:])
    return np.sqrt(np.mean(blocks**2, axis=1))


def continuous_comfort(
    acceleration, name: str, sampling_frequency: float | None = None, window: float = 5.0
) -> np.ndarray:
    """EN 12299 continuous comfort C_C: rms of the weighted acceleration over consecutive
    ``window`` s windows (m/s²)."""
    values, fs = _samples(acceleration, sampling_frequency)
    return window_rms(weighted(values, name, fs), fs, window)


def mean_comfort(
    longitudinal, lateral, vertical, sampling_frequency: float | None = None, *, window=5.0
) -> float:
    """EN 12299 mean comfort index N_MV (standard method, floor accelerations in m/s²):
    ``6 √(a_XP95² + a_YP95² + a_ZP95²)`` with W_d on x, y and W_b on z (module docstring).
    Scale: < 1 very comfortable, 1–2 comfortable, 2–4 medium, 4–5 uncomfortable, > 5 very
    uncomfortable."""
    p95 = [
        np.percentile(continuous_comfort(a, w, sampling_frequency, window), 95)
        for a, w in ((longitudinal, "Wd"), (lateral, "Wd"), (vertical, "Wb"))
    ]
    return float(6.0 * np.sqrt(sum(p**2 for p in p95)))


def sperling_correction(frequency: np.ndarray, direction: str = "vertical") -> np.ndarray:
    """Sperling's frequency correction factor F(f) (module docstring; zero below 0.5 Hz)."""
    f = np.asarray(frequency, dtype=float)
    if direction == "vertical":
        knee, top, low, high = 5.9, 20.0, 0.325, 400.0
    elif direction == "lateral":
        knee, top, low, high = 5.4, 26.0, 0.8, 650.0
    else:
        raise ModelError(f"direction = {direction!r}; expected 'vertical' or 'lateral'")
    with np.errstate(divide="ignore"):
        value = np.where(f < knee, low * f**2, np.where(f < top, high / f**2, 1.0))
    return np.where(f >= 0.5, value, 0.0)


def sperling_index(
    acceleration,
    sampling_frequency: float | None = None,
    direction: str = "vertical",
    *,
    frequency_range: tuple[float, float] = (0.5, 30.0),
) -> float:
    """Sperling's ride index Wz of a car-body acceleration (m/s²) by the spectral method of
    seed 000: the one-sided amplitude spectrum of the whole (mean-removed) record, each line in
    ``frequency_range`` (Hz) weighted by F(f) and combined as ``(Σ Wz_i¹⁰)^{1/10}``.
    Wz: 1 very good, 2 good, 3 satisfactory (the limit for passengers), 4 acceptable."""
    values, fs = _samples(acceleration, sampling_frequency)
    if values.ndim != 1:
        raise ModelError("sperling_index takes one acceleration channel")
    n = values.size
    spectrum = np.fft.rfft(values - values.mean())
    frequency = np.fft.rfftfreq(n, 1.0 / fs)
    amplitude = 2 * np.abs(spectrum) / n
    if n % 2 == 0:
        amplitude[-1] /= 2  # the Nyquist line is not doubled
    lo, hi = frequency_range
    band = (frequency >= lo) & (frequency <= hi) & (frequency > 0)
    a_cm = 100.0 * amplitude[band]  # Sperling's formula takes cm/s²
    f = frequency[band]
    total = np.sum(a_cm**3 * sperling_correction(f, direction) / f)
    return float(0.896 * total**0.1)
