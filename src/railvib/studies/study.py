"""Study definitions as data: factors, a design, and the cases they resolve to.

A :class:`Study` is a base scenario, ``factors`` (scenario field paths, as for
:func:`railvib.studies.with_field`, each with levels, a distribution or ``realisation``) and a
``design``:

* ``grid`` — every combination of the factors' levels (a ``realisation`` factor with
  ``count: n`` adds n independent irregularity seeds as one more axis);
* ``latin_hypercube`` — ``samples`` points of a scrambled Latin hypercube
  (:class:`scipy.stats.qmc.LatinHypercube`), mapped through each factor's inverse CDF;
* ``sobol`` — Saltelli's scheme for first- and total-order Sobol indices
  (``SALib.sample.sobol``, N = ``samples`` a power of 2, N (k + 2) cases for k factors);
* ``morris`` — ``samples`` Morris trajectories of ``morris_levels`` levels
  (``SALib.sample.morris``, ``samples`` (k + 1) cases; bounded factors only);
* ``monte_carlo`` — ``samples`` independent draws.

Randomness comes only from ``seed`` (DESIGN §4), through the spawn tree of
``SeedSequence(seed)`` (:func:`stream`): child 0 draws the design matrix (hypercube, Saltelli
or Morris); child 1 has one child per sample i, whose child 0 draws sample i's Monte Carlo
values and whose child 1 + j gives its seed of the j-th ``realisation`` factor (a 63-bit
integer from ``generate_state``); on a grid, child 2 has one child per realisation factor
whose children are its ``count`` seeds. A sample so depends on its index only, not on the
number of samples nor on the worker that runs it.
``speeds`` (optional) is a nested sweep: every sample runs at each of these speeds (the inner
axis; moving forces take the batched path of :mod:`railvib.studies.batched`).
"""

from __future__ import annotations

import hashlib
import itertools
import json
import re
from functools import cached_property
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Field, field_validator, model_validator

from .._model import Model
from ..errors import FieldProblems, ModelError
from ..scenario import Scenario, Speed
from .fields import with_field

RECORD_FORMAT = 1  # bump when a record's content changes: old records then no longer match
Value = int | float | str
_LEADING_NUMBER = re.compile(r"\s*[-+]?(\d|\.\d)")


def si_value(value: Value) -> Value:
    """A number in SI; a string that starts with a number, a quantity ("15 m", "200 km/h"), in
    SI base units; any other string (a catalogue train name) unchanged."""
    if not isinstance(value, str):
        return value
    if not _LEADING_NUMBER.match(value):
        return value
    from ..units import registry

    try:
        return float(registry().Quantity(value).to_base_units().magnitude)
    except Exception:  # noqa: BLE001 - pint raises several unrelated types for bad text
        raise ValueError(f"cannot read {value!r} as a quantity (a number, then a unit, e.g. "
                         "'15 m')") from None  # fmt: skip


def _number(value: Value, name: str) -> float:
    number = si_value(value)
    if isinstance(number, str):
        raise ValueError(f"{name}: cannot read {value!r} as a number or a quantity ('15 m')")
    return number


class Levels(Model):
    """Given values (SI numbers, quantity strings, or names such as catalogue trains)."""

    type: Literal["levels"] = "levels"
    values: list[Value] = Field(min_length=1, description="the levels")


class Uniform(Model):
    """Uniform on [low, high]."""

    type: Literal["uniform"] = "uniform"
    low: Value = Field(description="lower bound (SI number or quantity string)")
    high: Value = Field(description="upper bound (SI number or quantity string)")

    @model_validator(mode="after")
    def _ordered(self) -> Uniform:
        if _number(self.high, "high") <= _number(self.low, "low"):
            raise FieldProblems([("high", f"{self.high} must exceed low = {self.low}")])
        return self

    def ppf(self, u: np.ndarray) -> np.ndarray:
        low, high = _number(self.low, "low"), _number(self.high, "high")
        return low + (high - low) * u


class Normal(Model):
    """Normal with ``mean`` and standard deviation ``std``."""

    type: Literal["normal"] = "normal"
    mean: Value = Field(description="mean (SI number or quantity string)")
    std: Value = Field(description="standard deviation (> 0)")

    @field_validator("std")
    @classmethod
    def _positive(cls, value: Value) -> Value:
        if _number(value, "std") <= 0:
            raise ValueError(f"std = {value} must be positive")
        return value

    def ppf(self, u: np.ndarray) -> np.ndarray:
        from scipy import stats  # on use: scipy.stats costs ~0.3 s of every sweep's start-up

        return stats.norm.ppf(u, _number(self.mean, "mean"), _number(self.std, "std"))


class LogNormal(Model):
    """Log-normal: ln X is normal with mean ln(``median``) and standard deviation ``log_std``."""

    type: Literal["lognormal"] = "lognormal"
    median: Value = Field(description="median (> 0; SI number or quantity string)")
    log_std: float = Field(gt=0, description="standard deviation of ln X")

    @field_validator("median")
    @classmethod
    def _positive(cls, value: Value) -> Value:
        if _number(value, "median") <= 0:
            raise ValueError(f"median = {value} must be positive")
        return value

    def ppf(self, u: np.ndarray) -> np.ndarray:
        from scipy import stats

        return stats.lognorm.ppf(u, self.log_std, scale=_number(self.median, "median"))


class Realisation(Model):
    """An independent seed per sample (e.g. ``irregularity.seed``), spawned from the study's
    root seed; on a grid, ``count`` seeds form one more axis."""

    type: Literal["realisation"] = "realisation"
    count: int | None = Field(None, gt=0, description="number of realisations (grid only)")


Distribution = Uniform | Normal | LogNormal
Factor = Annotated[Levels | Uniform | Normal | LogNormal | Realisation,
                   Field(discriminator="type")]  # fmt: skip
DesignName = Literal["grid", "latin_hypercube", "sobol", "morris", "monte_carlo"]


class StudyCase(Model):
    """One case: a sample's factor values, its resolved scenario and its content key."""

    index: int = Field(description="position of the sample in the design")
    values: dict[str, Value] = Field(description="factor path → value (SI or a name)")
    scenario: Scenario
    speeds: list[float] | None = Field(description="nested speeds (m/s), or none")
    cutoff_frequency: float | None = Field(description="deck-acceleration cut-off (Hz)")

    @cached_property
    def key(self) -> str:
        """SHA-256 of the case's full content: resolved scenario, speeds, cut-off, format."""
        content = {"scenario": self.scenario.model_dump(mode="json"), "speeds": self.speeds,
                   "cutoff_frequency": self.cutoff_frequency, "format": RECORD_FORMAT}
        text = json.dumps(content, sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()


def _factor_shorthand(value: Any) -> Any:
    if isinstance(value, list):
        return {"type": "levels", "values": value}
    if value == "realisation":
        return {"type": "realisation"}
    return value


class FactorDesign(Model):
    """Factors and a design, without a scenario: the samples (module docstring)."""

    design: DesignName = Field(description="grid, latin_hypercube, sobol, morris or monte_carlo")
    factors: dict[str, Factor] = Field(min_length=1, description="field path → factor")
    samples: int | None = Field(None, gt=0, description="samples (sobol: N, morris: "
                                "trajectories); not with grid")  # fmt: skip
    seed: int | None = Field(None, ge=0, description="root seed of every random stream")
    morris_levels: int = Field(4, ge=2, description="grid levels of the Morris design")
    confidence: float = Field(0.95, gt=0, lt=1, description="level of every interval")

    @field_validator("factors", mode="before")
    @classmethod
    def _shorthands(cls, value: Any) -> Any:
        if isinstance(value, dict):
            return {name: _factor_shorthand(factor) for name, factor in value.items()}
        return value

    @model_validator(mode="after")
    def _consistent(self) -> FactorDesign:
        problems = self._problems()
        if problems:
            raise FieldProblems(problems)
        return self

    def _problems(self) -> list[tuple[str, str]]:
        """(field path, problem) pairs; none for a consistent design."""
        problems = []
        kinds = {name: factor.type for name, factor in self.factors.items()}
        if self.design == "grid":
            if self.samples is not None:
                problems.append(("samples", "a grid runs every combination of levels; remove it"))
            for name, kind in kinds.items():
                if kind not in ("levels", "realisation"):
                    problems.append((f"factors.{name}", f"a grid takes levels (a list) or a "
                                     f"realisation with count; got {kind}"))  # fmt: skip
                elif kind == "realisation" and self.factors[name].count is None:
                    problems.append((f"factors.{name}", "give count (realisations on the grid)"))
        else:
            if self.samples is None:
                problems.append(("samples", f"required with design {self.design}"))
            for name, kind in kinds.items():
                if kind == "levels":
                    problems.append((f"factors.{name}", f"design {self.design} samples "
                                     "distributions (uniform, normal, lognormal); levels are "
                                     "for the grid"))  # fmt: skip
                elif kind == "realisation" and self.factors[name].count is not None:
                    problems.append((f"factors.{name}", "count applies to the grid only (one "
                                     "realisation per sample here)"))  # fmt: skip
                elif kind == "realisation" and self.design in ("sobol", "morris"):
                    problems.append((f"factors.{name}", f"a realisation is not a scalar factor; "
                                     f"{self.design} indices need scalar factors (fix the seed "
                                     "in the scenario)"))  # fmt: skip
                elif kind != "uniform" and self.design == "morris":
                    problems.append((f"factors.{name}", f"Morris levels span the factor's range; "
                                     f"give a uniform (low, high), not {kind}"))  # fmt: skip
            if not any(k != "realisation" for k in kinds.values()) and self.design != (
                "monte_carlo"
            ):
                problems.append(("factors", f"design {self.design} needs a distribution factor"))
        needs_seed = self.design != "grid" or "realisation" in kinds.values()
        if needs_seed and self.seed is None:
            problems.append(("seed", f"required with design {self.design} or realisations "
                             "(randomness is explicit), e.g. seed: 1"))  # fmt: skip
        if self.design == "sobol" and self.samples and self.samples & (self.samples - 1):
            problems.append(("samples", f"Sobol sequences need a power of 2, got {self.samples}"))
        return problems

    # -- the design -------------------------------------------------------------------------
    @property
    def scalar_factors(self) -> list[str]:
        """Factors that take a value from a distribution (the columns of the unit matrix)."""
        return [n for n, f in self.factors.items() if f.type not in ("levels", "realisation")]

    def unit_samples(self) -> np.ndarray:
        """The design in the unit hypercube, one row per sample, one column per
        :attr:`scalar_factors` (empty for a grid)."""
        k = len(self.scalar_factors)
        if self.design == "grid":
            return np.empty((0, 0))
        seed = int(stream(self.seed, 0).generate_state(1)[0])
        problem = {"num_vars": k, "names": self.scalar_factors, "bounds": [[0.0, 1.0]] * k}
        if self.design == "latin_hypercube":
            from scipy import stats

            return stats.qmc.LatinHypercube(k, seed=np.random.default_rng(seed)).random(
                self.samples)
        if self.design == "sobol":
            from SALib.sample import sobol

            return sobol.sample(problem, self.samples, calc_second_order=False, seed=seed)
        if self.design == "morris":
            from SALib.sample import morris

            return morris.sample(problem, self.samples, num_levels=self.morris_levels,
                                 seed=seed)  # fmt: skip
        # monte_carlo: each sample its own draws
        draws = [np.random.default_rng(stream(self.seed, 1, i, 0)).random(k)
                 for i in range(self.samples)]  # fmt: skip
        return np.array(draws).reshape(self.samples, k)

    def sample_values(self) -> list[dict[str, Value]]:
        """Factor values of every sample, in design order (SI numbers, or names)."""
        if self.design == "grid":
            return self._grid_values()
        unit = self.unit_samples()
        columns = {n: self.factors[n].ppf(unit[:, j]) for j, n in enumerate(self.scalar_factors)}
        realisations = [n for n, f in self.factors.items() if f.type == "realisation"]
        out = []
        for i in range(len(unit)):
            values: dict[str, Value] = {}
            for name in self.factors:
                if name in columns:
                    values[name] = float(columns[name][i])
                else:
                    j = realisations.index(name)
                    values[name] = seed_of(stream(self.seed, 1, i, 1 + j))
            out.append(values)
        return out

    def _grid_values(self) -> list[dict[str, Value]]:
        axes = []
        for j, factor in enumerate(self.factors.values()):
            if factor.type == "levels":
                axes.append([si_value(v) for v in factor.values])
            else:
                axes.append([seed_of(stream(self.seed, 2, j, r)) for r in range(factor.count)])
        return [dict(zip(self.factors, combo, strict=True)) for combo in itertools.product(*axes)]

    def grid_shape(self) -> dict[str, int]:
        """Size of each factor axis of a grid (empty for sampled designs)."""
        if self.design != "grid":
            return {}
        return {n: len(f.values) if f.type == "levels" else f.count
                for n, f in self.factors.items()}  # fmt: skip


class Study(FactorDesign):
    """A study: a base scenario, factors and a design (module docstring)."""

    name: str = Field("study", description="name of the study (titles, files)")
    scenario: Scenario = Field(description="the base scenario every case starts from")
    speeds: list[Speed] | None = Field(None, min_length=1, description="nested speed sweep")
    cutoff_frequency: float | Literal["en1990"] | None = Field(
        "en1990", description="deck-acceleration cut-off: Hz, en1990 (A2.4.4.2.1) or none")
    response: Literal["max_deck_acceleration", "max_deflection", "dynamic_amplification",
                      "max_lateral_displacement", "max_lateral_acceleration"] = (
        Field("max_deck_acceleration", description="the quantity the statistics use "
              "(its maximum over stations and speeds)"))  # fmt: skip
    track: Literal["ballasted", "direct_fastening"] = Field(
        "ballasted", description="EN 1990 A2.4.4.2.1(4)P deck-acceleration limit")

    def _problems(self) -> list[tuple[str, str]]:
        problems = super()._problems()
        if "speed" in self.factors and self.speeds is not None:
            problems.append(("speeds", "speed is already a factor; remove one of them"))
        for name, factor in self.factors.items():
            for probe in _probes(factor):
                try:
                    with_field(self.scenario, name, probe)
                except ModelError as error:
                    problems += [(f"factors.{name}", p) for p in error.problems]
        return list(dict.fromkeys(problems))

    def cases(self) -> list[StudyCase]:
        """Every sample resolved to its scenario, in design order."""
        from .sweep import _cutoff, speeds_in_si

        speeds = speeds_in_si(self.speeds) if self.speeds is not None else None
        out = []
        for i, values in enumerate(self.sample_values()):
            scenario = self.scenario
            for name, value in values.items():
                scenario = with_field(scenario, name, value)
            cutoff = _cutoff(scenario, self.cutoff_frequency)
            out.append(StudyCase(index=i, values=values, scenario=scenario, speeds=speeds,
                                 cutoff_frequency=cutoff))  # fmt: skip
        return out


def _probes(factor) -> list[Value]:
    """Values whose setting checks a factor against its field: every level; a distribution's
    median and each parameter written with a unit (so that the scenario checks dimensions)."""
    if factor.type == "levels":
        return list(factor.values)
    if factor.type == "realisation":
        return [1]
    given = [v for v in factor.model_dump(exclude={"type"}).values() if isinstance(v, str)]
    return [float(factor.ppf(np.array(0.5))), *given]


def stream(seed: int, *path: int) -> np.random.SeedSequence:
    """The node of ``SeedSequence(seed)``'s spawn tree at ``path``: ``stream(s, 1, 4)`` is
    ``SeedSequence(s).spawn(2)[1].spawn(5)[4]`` (spawning sets ``spawn_key``; numpy docs,
    "Parallel random number generation")."""
    return np.random.SeedSequence(seed, spawn_key=path)


def seed_of(sequence: np.random.SeedSequence) -> int:
    """A 63-bit integer seed from a spawned stream (``SeedSequence.generate_state``; it fits
    the int64 coordinate of the results)."""
    return int(sequence.generate_state(1, np.uint64)[0] >> np.uint64(1))
