"""Statistics of a study's response: moments, percentiles, exceedance probabilities with
confidence intervals, Monte Carlo convergence, Sobol and Morris indices.

Formulas and sources (docs/studies.md):

* mean x̄, standard deviation s (n − 1 in the denominator), standard error s/√n; percentiles
  by linear interpolation of the order statistics (``numpy.percentile``, Hyndman & Fan type 7)
  with a percentile-bootstrap interval (``scipy.stats.bootstrap``; Efron & Tibshirani 1993);
* exceedance probability p = k/n of a limit (k samples above it) with the Wilson score
  interval (Wilson 1927; Brown, Cai & DasGupta 2001)
  (p̂ + z²/2n ± z √(p̂(1 − p̂)/n + z²/4n²)) / (1 + z²/n), z = Φ⁻¹((1 + confidence)/2),
  or a percentile bootstrap of p̂;
* convergence: the estimates and their intervals over the first m = 1 … n samples;
* Sobol first-order S_i = V[E(Y|X_i)]/V(Y) and total-order S_Ti = E[V(Y|X_~i)]/V(Y) by the
  Saltelli (2010) and Jansen (1999) estimators with bootstrap intervals
  (``SALib.analyze.sobol``);
* Morris (1991) elementary effects with μ* (Campolongo et al. 2007), σ and a bootstrap
  interval of μ* (``SALib.analyze.morris``), per unit of the normalised factor range.

The EN 1990 A2.4.4.2.1(4)P deck-acceleration limits are those of
:data:`railvib.post.eurocode.DECK_ACCELERATION_LIMITS`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr
from scipy import stats

from ..errors import ModelError
from ..post.eurocode import deck_acceleration_limit
from .study import Study

PERCENTILES = (5.0, 50.0, 95.0)


def sample_dims(ds: xr.Dataset | xr.DataArray, study: Study) -> list[str]:
    """The dims that index the samples: the factors of a grid, else ``sample``."""
    return list(study.factors) if study.design == "grid" else ["sample"]


def response_values(ds: xr.Dataset, study: Study, response: str | None = None) -> np.ndarray:
    """The study's response per sample (design order), its maximum over every other dim
    (stations, speeds): e.g. the peak deck acceleration of each sample."""
    name = response or study.response
    if name not in ds:
        raise ModelError(f"response {name!r} is not in the results; they hold "
                         f"{', '.join(map(str, ds.data_vars))}")  # fmt: skip
    da = ds[name]
    dims = sample_dims(ds, study)
    peak = da.max([d for d in da.dims if d not in dims], skipna=False)
    return peak.transpose(*dims).values.reshape(-1)


def z_value(confidence: float) -> float:
    """Φ⁻¹((1 + confidence)/2): 1.96 for 95 %."""
    return float(stats.norm.ppf(0.5 + confidence / 2))


def wilson_interval(k: np.ndarray | int, n: np.ndarray | int,
                    confidence: float = 0.95) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Wilson score interval of a binomial proportion k/n (module docstring)."""
    k, n = np.asarray(k, dtype=float), np.asarray(n, dtype=float)
    z = z_value(confidence)
    p = k / n
    centre = (p + z**2 / (2 * n)) / (1 + z**2 / n)
    half = z * np.sqrt(p * (1 - p) / n + z**2 / (4 * n**2)) / (1 + z**2 / n)
    return centre - half, centre + half


@dataclass(frozen=True)
class Exceedance:
    """P(Y > limit) estimated as k/n, with its interval at ``confidence``."""

    limit: float
    probability: float
    low: float
    high: float
    exceeding: int
    samples: int
    confidence: float
    method: str


def _finite(values: np.ndarray) -> np.ndarray:
    values = np.asarray(values, dtype=float).reshape(-1)
    finite = values[np.isfinite(values)]
    if finite.size == 0:
        raise ModelError("no finite response values (every case failed?)")
    return finite


def exceedance_probability(values: np.ndarray, limit: float, confidence: float = 0.95,
                           method: str = "wilson", seed: int = 0) -> Exceedance:  # fmt: skip
    """P(Y > limit) with a Wilson or percentile-bootstrap interval (failed cases, NaN, left
    out)."""
    values = _finite(values)
    n, k = values.size, int(np.sum(values > limit))
    if method == "wilson":
        low, high = wilson_interval(k, n, confidence)
    elif method == "bootstrap":
        above = (values > limit).astype(float)
        if k in (0, n):  # every resample is the same: the interval is the point
            low = high = k / n
        else:
            result = stats.bootstrap((above,), np.mean, confidence_level=confidence,
                                     method="percentile", rng=np.random.default_rng(seed))
            low, high = result.confidence_interval
    else:
        raise ModelError(f"method = {method!r}: use 'wilson' or 'bootstrap'")
    return Exceedance(limit, k / n, float(low), float(high), k, n, confidence, method)


def percentile_interval(values: np.ndarray, q: float, confidence: float = 0.95,
                        seed: int = 0) -> tuple[float, float]:  # fmt: skip
    """Percentile-bootstrap interval of the q-th percentile."""
    values = _finite(values)
    if np.ptp(values) == 0:
        return float(values[0]), float(values[0])
    result = stats.bootstrap((values,), lambda x, axis: np.percentile(x, q, axis=axis),
                             confidence_level=confidence, method="percentile",
                             rng=np.random.default_rng(seed))  # fmt: skip
    return tuple(float(v) for v in result.confidence_interval)


def describe(values: np.ndarray, confidence: float = 0.95,
             percentiles: tuple[float, ...] = PERCENTILES) -> pd.DataFrame:  # fmt: skip
    """Table (statistic, value, low, high) of n, mean, std and percentiles with intervals
    (the mean's from the t distribution, the percentiles' by bootstrap)."""
    values = _finite(values)
    n, mean = values.size, float(values.mean())
    std = float(values.std(ddof=1)) if n > 1 else float("nan")
    half = stats.t.ppf(0.5 + confidence / 2, n - 1) * std / np.sqrt(n) if n > 1 else np.nan
    rows = [("samples", float(n), np.nan, np.nan), ("mean", mean, mean - half, mean + half),
            ("std", std, np.nan, np.nan)]  # fmt: skip
    for q in percentiles:
        low, high = percentile_interval(values, q, confidence) if n > 1 else (np.nan, np.nan)
        rows.append((f"p{q:g}", float(np.percentile(values, q)), low, high))
    return pd.DataFrame(rows, columns=["statistic", "value", "low", "high"])


def convergence(values: np.ndarray, limit: float | None = None,
                confidence: float = 0.95) -> xr.Dataset:  # fmt: skip
    """Running estimates over the first m = 1 … n samples (dim ``samples``): the mean with
    its normal interval x̄ ± z s/√m and, with ``limit``, the exceedance probability with its
    Wilson interval."""
    values = _finite(values)
    m = np.arange(1, values.size + 1)
    mean = np.cumsum(values) / m
    square = np.cumsum(values**2) / m
    std = np.sqrt(np.maximum(square - mean**2, 0.0) * m / np.maximum(m - 1, 1))
    half = z_value(confidence) * std / np.sqrt(m)
    out = xr.Dataset({"mean": ("samples", mean), "mean_low": ("samples", mean - half),
                      "mean_high": ("samples", mean + half)},
                     coords={"samples": m})  # fmt: skip
    if limit is not None:
        k = np.cumsum(values > limit)
        low, high = wilson_interval(k, m, confidence)
        out["exceedance"] = ("samples", k / m)
        out["exceedance_low"], out["exceedance_high"] = ("samples", low), ("samples", high)
        out.attrs["limit"] = limit
    out.attrs["confidence"] = confidence
    return out


def _problem(study: Study) -> dict:
    k = len(study.scalar_factors)
    return {"num_vars": k, "names": study.scalar_factors, "bounds": [[0.0, 1.0]] * k}


def _all_finite(values: np.ndarray, what: str) -> np.ndarray:
    values = np.asarray(values, dtype=float).reshape(-1)
    if not np.all(np.isfinite(values)):
        raise ModelError(f"{what} need every case: {int(np.sum(~np.isfinite(values)))} of "
                         f"{values.size} failed (see the 'error' variable; rerun with "
                         "--resume to retry them)")  # fmt: skip
    return values


def sobol_indices(study: Study, values: np.ndarray, seed: int = 0) -> pd.DataFrame:
    """First- and total-order Sobol indices of the factors (``design: sobol``) with bootstrap
    intervals at ``study.confidence`` (columns S1, S1_conf, ST, ST_conf: half-widths); the
    bootstrap resamples are drawn from ``seed`` alone, so a call is reproducible."""
    if study.design != "sobol":
        raise ModelError(f"Sobol indices need design: sobol, not {study.design}")
    from SALib.analyze import sobol

    values = _all_finite(values, "Sobol indices")
    # SALib reads a falsy seed (0) as "unseeded" and resamples from the global NumPy stream;
    # a Generator is always truthy and is used as given, so every seed is reproducible.
    result = sobol.analyze(_problem(study), values, calc_second_order=False,
                           conf_level=study.confidence,
                           seed=np.random.default_rng(seed))  # fmt: skip
    frame = result.to_df()[0].join(result.to_df()[1])
    return frame.rename_axis("factor").reset_index()


def morris_indices(study: Study, values: np.ndarray, seed: int = 0) -> pd.DataFrame:
    """Morris screening (``design: morris``): μ, μ*, σ and μ*'s bootstrap half-width, per
    unit of each factor's normalised range."""
    if study.design != "morris":
        raise ModelError(f"Morris indices need design: morris, not {study.design}")
    from SALib.analyze import morris

    values = _all_finite(values, "Morris indices")
    result = morris.analyze(_problem(study), study.unit_samples(), values,
                            conf_level=study.confidence, num_levels=study.morris_levels,
                            seed=seed)  # fmt: skip
    frame = result.to_df()
    return frame.rename_axis("factor").reset_index()


def study_limit(study: Study) -> float | None:
    """The EN 1990 deck-acceleration limit when the response is the deck acceleration."""
    if study.response != "max_deck_acceleration":
        return None
    return deck_acceleration_limit(study.track)
