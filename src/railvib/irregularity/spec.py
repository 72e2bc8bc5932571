"""Scenario field ``irregularity``: what the rails look like (validated, frozen).

Examples (scenario YAML)::

    irregularity: {psd: FRA-5, seed: 7}
    irregularity: {defects: [{type: cosine_dip, position: 12 m, length: 2 m, depth: 5 mm}]}
    irregularity:
      psd: German-low
      seed: 3
      components: [vertical, cross_level]
      wavelength_min: 2 m
      defects: [{type: step, position: 30 m, height: 2 mm, rail: left}]

:class:`Irregularity` builds what it describes over a range of x with :meth:`~Irregularity.rails`
(a :class:`~.profile.RailPair`) or :meth:`~Irregularity.vertical_profile`. The random part
(``psd``) is synthesised per component (``method``: ``fft``, or ``cosine_sum`` evaluated exactly
on the grid by a chirp-z transform), sampled every ``sample_spacing`` (default
wavelength_min/20) and interpolated by a cubic spline. The components come from independent
streams spawned from ``seed`` with ``SeedSequence(seed).spawn`` in the fixed order vertical,
alignment, cross_level, gauge, so adding a component leaves the others unchanged; the
realisation depends on the seed and on the range.
``scale`` multiplies the random part only (amplitudes; the PSD by scale²). Defects act on the
vertical profile of both rails (``rail: both``) or of one rail (``left``/``right``; that adds
half the defect to the track-axis vertical profile and ± the defect to the cross-level); with
``direction: lateral`` they shift the rails sideways instead (+y: the alignment, and ± the
gauge for one rail), e.g. a lateral kink for wheelsets that steer.
``profile_file`` adds measured rails from a rail-pair CSV (x, left_vertical, right_vertical,
left_lateral, right_lateral; m), which must cover the range asked for.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, field_validator, model_validator

from .._model import Model
from ..errors import FieldProblems, ModelError
from ..units import format_value, quantity
from .defects import (
    DEFAULT_STEP_LENGTH,
    CosineBump,
    CosineDip,
    DippedJoint,
    Ramp,
    SmoothStep,
    Step,
    Wedge,
    measured_profile,
)
from .profile import FlatProfile, RailPair, RailProfile, SumProfile, read_rail_pair_csv
from .psd import COMPONENTS, psd, psd_components, psd_names
from .synthesis import (
    DEFAULT_WAVELENGTH_MAX,
    DEFAULT_WAVELENGTH_MIN,
    POINTS_PER_SHORTEST_WAVELENGTH,
    CosineSumProfile,
    synthesize,
)

Component = Literal["vertical", "alignment", "cross_level", "gauge"]
Rail = Literal["both", "left", "right"]
_RAIL_FIELD = Field("both", description="rail(s) the defect is on: both, left or right")


class _DefectModel(Model):
    rail: Rail = _RAIL_FIELD
    direction: Literal["vertical", "lateral"] = Field(
        "vertical", description="vertical (height of the rail) or lateral (+y, to the left)"
    )

    def profile(self) -> RailProfile:  # pragma: no cover - every subclass overrides
        raise NotImplementedError


class StepDefect(_DefectModel):
    """Step of ``height`` at ``position``: a half-cosine ramp of ``length`` centred on it, or
    the exact step (kinematic input only) with ``length: 0``."""

    type: Literal["step"] = "step"
    position: quantity("m") = Field(description="centre of the step along the track")
    height: quantity("m") = Field(description="rise of the rail (negative: a drop)")
    length: quantity("m", ge=0) = Field(
        DEFAULT_STEP_LENGTH, description="ramp length; 0 = exact step (kinematic input only)"
    )

    def profile(self) -> RailProfile:
        if self.length == 0:
            return Step(self.position, self.height)
        return SmoothStep(self.position, self.height, self.length)


class RampDefect(_DefectModel):
    """Linear rise of ``height`` over ``length`` from ``position``, level after."""

    type: Literal["ramp"] = "ramp"
    position: quantity("m") = Field(description="start of the defect along the track")
    height: quantity("m") = Field(description="rise of the rail (negative: a drop)")
    length: quantity("m", gt=0) = Field(description="length of the ramp")

    def profile(self) -> RailProfile:
        return Ramp(self.position, self.height, self.length)


class WedgeDefect(_DefectModel):
    """Linear rise to ``height`` over ``rise_length`` from ``position``, then linear drop."""

    type: Literal["wedge"] = "wedge"
    position: quantity("m") = Field(description="start of the defect along the track")
    height: quantity("m") = Field(description="height at the peak (negative: a dip)")
    rise_length: quantity("m", gt=0) = Field(description="length of the linear rise")
    fall_length: quantity("m", gt=0) = Field(description="length of the linear drop after it")

    def profile(self) -> RailProfile:
        return Wedge(self.position, self.height, self.rise_length, self.fall_length)


class CosineDipDefect(_DefectModel):
    """r = −(depth/2)(1 − cos(2π(x − position)/length)) on [position, position + length]."""

    type: Literal["cosine_dip"] = "cosine_dip"
    position: quantity("m") = Field(description="start of the defect along the track")
    length: quantity("m", gt=0) = Field(description="wavelength of the dip")
    depth: quantity("m", gt=0) = Field(description="depth at the middle of the dip")

    def profile(self) -> RailProfile:
        return CosineDip(self.position, self.length, self.depth)


class CosineBumpDefect(_DefectModel):
    """r = (height/2)(1 − cos(2π(x − position)/length)) on [position, position + length]."""

    type: Literal["cosine_bump"] = "cosine_bump"
    position: quantity("m") = Field(description="start of the defect along the track")
    length: quantity("m", gt=0) = Field(description="wavelength of the bump")
    height: quantity("m", gt=0) = Field(description="height at the middle of the bump")

    def profile(self) -> RailProfile:
        return CosineBump(self.position, self.length, self.height)


class DippedJointDefect(_DefectModel):
    """Two ramps down to ``depth`` at the joint ``position``."""

    type: Literal["dipped_joint"] = "dipped_joint"
    position: quantity("m") = Field(description="position of the joint (the lowest point)")
    depth: quantity("m", gt=0) = Field(description="depth at the joint")
    length_before: quantity("m", gt=0) = Field(description="length of the ramp down before it")
    length_after: quantity("m", gt=0) = Field(description="length of the ramp up after it")

    def profile(self) -> RailProfile:
        return DippedJoint(self.position, self.depth, self.length_before, self.length_after)


class MeasuredDefect(_DefectModel):
    """A measured shape from a CSV file (``x`` and ``column``, m), shifted by ``offset``,
    zero outside the file's range."""

    type: Literal["measured"] = "measured"
    file: str = Field(description="CSV file with a column x (m) and the shape column (m)")
    column: str = Field("vertical", description="the column of the shape")
    offset: quantity("m") = Field(0.0, description="shift of the shape along the track")

    def profile(self) -> RailProfile:
        return measured_profile(self.file, self.column, offset=self.offset)


Defect = Annotated[
    StepDefect
    | RampDefect
    | WedgeDefect
    | CosineDipDefect
    | CosineBumpDefect
    | DippedJointDefect
    | MeasuredDefect,
    Field(discriminator="type"),
]


class Irregularity(Model):
    """Rail irregularity of a scenario: a random profile from a PSD, discrete defects and/or a
    measured profile file (all optional; nothing given means smooth rails)."""

    psd: str | None = Field(None, description=f"PSD model, one of {', '.join(psd_names())}")
    seed: int | None = Field(None, ge=0, description="seed of the random profile (with psd)")
    wavelength_min: quantity("m", gt=0) = Field(
        DEFAULT_WAVELENGTH_MIN, description="shortest wavelength of the random profile"
    )
    wavelength_max: quantity("m", gt=0) = Field(
        DEFAULT_WAVELENGTH_MAX, description="longest wavelength of the random profile"
    )
    method: Literal["cosine_sum", "fft"] = Field(
        "fft", description="synthesis: inverse FFT on a grid, or the exact cosine sum"
    )
    components: tuple[Component, ...] = Field(
        ("vertical",), description="random components: vertical, alignment, cross_level, gauge"
    )
    scale: quantity("", ge=0) = Field(1.0, description="factor on the random amplitudes")
    sample_spacing: quantity("m", gt=0) | None = Field(
        None, description="grid of the sampled random profile; default wavelength_min/20"
    )
    terms: int | None = Field(None, gt=0, description="cosine_sum terms; default from range")
    defects: tuple[Defect, ...] = Field((), description="discrete defects added to the rails")
    profile_file: str | None = Field(None, description="rail-pair CSV added to the rails")

    @field_validator("psd")
    @classmethod
    def _known_psd(cls, value: str | None) -> str | None:
        if value is not None and value not in psd_names():
            raise ValueError(f"unknown PSD {value!r}; valid names: {', '.join(psd_names())}")
        return value

    @model_validator(mode="after")
    def _consistent(self) -> Irregularity:
        problems = []
        if self.wavelength_max <= self.wavelength_min:
            problems.append((
                "wavelength_max", f"{format_value(self.wavelength_max, 'm')} must exceed "
                f"wavelength_min = {format_value(self.wavelength_min, 'm')}"
            ))
        if self.psd is not None:
            if self.seed is None:
                problems.append(("seed", "required with psd (randomness is explicit), e.g. "
                                 "seed: 1"))  # fmt: skip
            available = psd_components(self.psd)
            for name in self.components:
                if name not in available:
                    problems.append((
                        "components", f"{self.psd} defines no {name!r} spectrum; it defines "
                        f"{', '.join(available)}"
                    ))
            if len(set(self.components)) != len(self.components):
                problems.append(("components", f"listed twice in {list(self.components)}"))
        else:
            default_components = type(self).model_fields["components"].default
            for name in ("seed", "components", "sample_spacing", "terms"):
                value = getattr(self, name)
                if value is not None and not (name == "components" and value == default_components):
                    problems.append((name, f"applies only with psd; give psd or remove {name}"))
        if self.sample_spacing is not None and self.sample_spacing > self.wavelength_min / 4:
            problems.append((
                "sample_spacing", f"{format_value(self.sample_spacing, 'm')} is too coarse for "
                f"wavelength_min = {format_value(self.wavelength_min, 'm')}; use at most "
                f"wavelength_min/4, preferably /{POINTS_PER_SHORTEST_WAVELENGTH}"
            ))
        if self.method == "fft" and self.terms is not None:
            problems.append(("terms", "applies to method cosine_sum only"))
        if problems:
            raise FieldProblems(problems)
        return self

    # -- building -----------------------------------------------------------------------------
    def _random_components(self, x_start: float, x_end: float) -> dict[str, RailProfile]:
        if self.psd is None:
            return {}
        streams = dict(
            zip(COMPONENTS, np.random.SeedSequence(self.seed).spawn(len(COMPONENTS)), strict=True)
        )
        out: dict[str, RailProfile] = {}
        for name in self.components:
            profile = synthesize(
                psd(self.psd, name),
                x_start,
                x_end,
                seed=streams[name],
                method=self.method,
                wavelength_min=self.wavelength_min,
                wavelength_max=self.wavelength_max,
                spacing=self.sample_spacing,
                terms=self.terms,
                scale=self.scale,
            )
            if isinstance(profile, CosineSumProfile):
                profile = profile.sampled(self.sample_spacing)  # czt: exact sum on the grid
            out[name] = profile
        return out

    def _file_pair(self, x_start: float, x_end: float) -> RailPair | None:
        if self.profile_file is None:
            return None
        if not Path(self.profile_file).is_file():
            raise ModelError(
                f"profile_file: {self.profile_file!r} does not exist (relative paths are taken "
                f"from the working directory {str(Path.cwd())!r})",
                title="invalid Irregularity",
            )
        pair = read_rail_pair_csv(self.profile_file)
        grid = pair.left_vertical
        if grid.x_start > x_start + 1e-9 or grid.x_end < x_end - 1e-9:
            raise ModelError(
                f"profile_file: {self.profile_file!r} covers x = "
                f"[{format_value(grid.x_start, 'm')}, {format_value(grid.x_end, 'm')}] but "
                f"the rails are needed on [{format_value(x_start, 'm')}, "
                f"{format_value(x_end, 'm')}]",
                title="invalid Irregularity",
            )
        return pair

    def rails(self, x_start: float, x_end: float) -> RailPair:
        """The rails this irregularity describes, valid on [x_start, x_end] (m)."""
        if not x_end > x_start:
            raise ModelError(
                f"x_end: {format_value(x_end, 'm')} must exceed x_start = "
                f"{format_value(x_start, 'm')}",
                title="invalid irregularity range",
            )
        parts: dict[str, list[tuple[RailProfile, float]]] = {c: [] for c in COMPONENTS}
        for name, profile in self._random_components(x_start, x_end).items():
            parts[name].append((profile, 1.0))
        for defect in self.defects:
            shape = defect.profile()
            mean, difference = (
                ("vertical", "cross_level") if defect.direction == "vertical"
                else ("alignment", "gauge")
            )  # fmt: skip
            if defect.rail == "both":
                parts[mean].append((shape, 1.0))
            else:
                parts[mean].append((shape, 0.5))
                parts[difference].append((shape, 1.0 if defect.rail == "left" else -1.0))
        measured = self._file_pair(x_start, x_end)
        if measured is not None:
            for name, profile in (
                ("vertical", measured.vertical()),
                ("cross_level", measured.cross_level()),
                ("alignment", measured.alignment()),
                ("gauge", measured.gauge()),
            ):
                parts[name].append((profile, 1.0))

        def total(terms: list[tuple[RailProfile, float]]) -> RailProfile:
            if not terms:
                return FlatProfile()
            if len(terms) == 1 and terms[0][1] == 1.0:
                return terms[0][0]
            return SumProfile([p for p, _ in terms], [w for _, w in terms])

        return RailPair.from_components(**{name: total(terms) for name, terms in parts.items()})

    def vertical_profile(self, x_start: float, x_end: float) -> RailProfile:
        """Track-axis vertical profile (mean of the rails), valid on [x_start, x_end] (m)."""
        return self.rails(x_start, x_end).vertical()
