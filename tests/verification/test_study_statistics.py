"""Study statistics against closed forms (issue 15 acceptance).

* Sobol indices of the Ishigami function Y = sin x1 + a sin² x2 + b x3⁴ sin x1 (a = 7,
  b = 0.1, x_i ~ U(−π, π)): V = a²/8 + bπ⁴/5 + b²π⁸/18 + 1/2, V1 = (1 + bπ⁴/5)²/2,
  V2 = a²/8, V3 = 0, V13 = 8b²π⁸/225 (Ishigami & Homma 1990; Saltelli et al. 2008, Global
  Sensitivity Analysis: The Primer, §4.9). Every first- and total-order estimate from a
  Saltelli design of N = 1024 must lie within its own 95 % bootstrap interval of the closed
  form (observed: at most 0.18 of the half-width over 200 bootstrap streams). The intervals
  must also be informative: every half-width below 0.15. The half-widths are themselves
  bootstrap estimates of the resampling stream: over seeds 0–199 the largest, x1's ST,
  ranged 0.070–0.102. A bound of 0.1 failed once in CI (0.1009) while seed 0 still drew
  from the global stream (fixed: see the next test); 0.15 is 1.5× the largest seen, and an
  interval that narrow still tells x3's S1 = 0 from x1's 0.31.
* Morris μ* of a linear function equals its coefficients exactly and σ = 0 (each elementary
  effect of Y = Σ c_i u_i is c_i; Morris 1991).
* Exceedance: P(Z > 1.6449) = 0.05 for a standard normal lies within the Wilson and bootstrap
  intervals of 4000 draws; the Wilson interval of k = 0 has the closed-form upper end
  z²/(n + z²) (Brown, Cai & DasGupta 2001, eq. 4 with p̂ = 0); over 4000 replicates of n = 200
  at p = 0.1, the 95 % Wilson interval covers p in 93–97 % of them (its coverage at these n, p
  is 0.95 ± 0.01 in Brown et al. Fig. 4; the binomial sampling error of the count is 0.35 %).
* Convergence: the running mean at m = n is the sample mean, and its interval narrows as 1/√m.
"""

from __future__ import annotations

import numpy as np
import pytest

from railvib.studies import FactorDesign
from railvib.studies.statistics import (
    convergence,
    exceedance_probability,
    morris_indices,
    sobol_indices,
    wilson_interval,
    z_value,
)

A, B = 7.0, 0.1


def ishigami(x: np.ndarray) -> np.ndarray:
    return np.sin(x[:, 0]) + A * np.sin(x[:, 1]) ** 2 + B * x[:, 2] ** 4 * np.sin(x[:, 0])


def test_sobol_indices_of_the_ishigami_function_match_the_closed_form():
    factors = {f"x{i}": {"type": "uniform", "low": -np.pi, "high": np.pi} for i in (1, 2, 3)}
    design = FactorDesign(design="sobol", samples=1024, seed=1, factors=factors)
    x = np.array([[v[f"x{i}"] for i in (1, 2, 3)] for v in design.sample_values()])
    table = sobol_indices(design, ishigami(x))
    pi = np.pi
    v = A**2 / 8 + B * pi**4 / 5 + B**2 * pi**8 / 18 + 0.5
    v1, v2, v13 = 0.5 * (1 + B * pi**4 / 5) ** 2, A**2 / 8, 8 * B**2 * pi**8 / 225
    first = np.array([v1, v2, 0.0]) / v
    total = np.array([v1 + v13, v2, v13]) / v
    assert list(table.factor) == ["x1", "x2", "x3"]
    assert np.all(np.abs(table.S1 - first) <= table.S1_conf), table
    assert np.all(np.abs(table.ST - total) <= table.ST_conf), table
    assert np.all(table.S1_conf < 0.15) and np.all(table.ST_conf < 0.15)  # informative


def test_sobol_intervals_come_from_the_seed_alone():
    """SALib reads seed 0 as "unseeded" and would resample from the global NumPy stream, which
    made the intervals depend on what ran before (a CI failure): the global stream must not
    matter, and the seed must."""
    factors = {f"x{i}": {"type": "uniform", "low": -np.pi, "high": np.pi} for i in (1, 2, 3)}
    design = FactorDesign(design="sobol", samples=256, seed=1, factors=factors)
    x = np.array([[v[f"x{i}"] for i in (1, 2, 3)] for v in design.sample_values()])
    y = ishigami(x)
    np.random.seed(11)  # noqa: NPY002 (the legacy global stream SALib fell back to)
    first = sobol_indices(design, y, seed=0)
    np.random.seed(12)  # noqa: NPY002
    again = sobol_indices(design, y, seed=0)
    other = sobol_indices(design, y, seed=1)
    assert first.equals(again)
    assert not np.array_equal(first.ST_conf, other.ST_conf)
    assert np.array_equal(first.ST, other.ST)  # the estimates do not resample


def test_morris_screening_of_a_linear_function():
    factors = {n: {"type": "uniform", "low": 0.0, "high": 1.0} for n in ("a", "b", "c")}
    design = FactorDesign(design="morris", samples=20, seed=3, factors=factors)
    u = design.unit_samples()
    table = morris_indices(design, 3.0 * u[:, 0] - 1.0 * u[:, 1])
    np.testing.assert_allclose(table.mu_star, [3.0, 1.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(table.sigma, 0.0, atol=1e-12)


def test_exceedance_probability_of_a_known_distribution_lies_in_its_interval():
    values = np.random.default_rng(11).standard_normal(4000)
    for method in ("wilson", "bootstrap"):
        e = exceedance_probability(values, 1.6449, method=method)
        assert e.low <= 0.05 <= e.high, e
        assert e.high - e.low < 0.02
    n, z = 20, z_value(0.95)
    low, high = wilson_interval(0, n)
    assert low == pytest.approx(0.0, abs=1e-15) and high == pytest.approx(z**2 / (n + z**2))


def test_the_wilson_interval_covers_at_its_level():
    rng = np.random.default_rng(5)
    n, p = 200, 0.1
    k = rng.binomial(n, p, size=4000)
    low, high = wilson_interval(k, n)
    coverage = np.mean((low <= p) & (p <= high))
    assert 0.93 <= coverage <= 0.97, coverage


def test_convergence_of_the_running_mean():
    values = np.random.default_rng(2).normal(3.0, 0.5, 400)
    running = convergence(values, limit=3.5)
    assert float(running["mean"][-1]) == pytest.approx(values.mean(), rel=1e-12)
    width = (running.mean_high - running.mean_low).values
    assert width[399] / width[99] == pytest.approx(0.5, rel=0.15)  # ∝ 1/√m
    assert float(running.exceedance[-1]) == np.mean(values > 3.5)
