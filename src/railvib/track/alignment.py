"""Scenario field ``alignment``: the track in plan (tangents, clothoid transitions, circular
curves) and its cant, as functions of the chainage s (m).

Examples (scenario YAML)::

    alignment:
      segments:
        - {type: tangent, length: 100 m}
        - {type: transition, length: 150 m}
        - {type: curve, radius: 500 m, length: 500 m, cant: 80 mm, direction: left}
      rail_spacing: 1.5 m
      start: 0 m
      bridge_at: 250 m          # chainage of the bridge's x = 0
    alignment: [{type: tangent, length: 100 m}, {type: curve, radius: 800 m, length: 200 m,
                 direction: right, cant_angle: 4 deg}]     # a plain list: the segments

Sign conventions (docs/theory/track.md, "Alignment"): +y to the left of the direction of
travel; the curvature κ is positive in a left curve, negative in a right curve. A segment's
``cant`` (or ``cant_angle``) is positive when it raises the *outer* rail (the right rail in a
left curve, the left rail in a right curve). The functions of s return the *signed* cant
h(s) = z_right − z_left (height of the right rail over the left, so h has the sign of κ for
normal cant) and the cant angle φ(s) with sin φ = h/rail_spacing; the track's roll angle
about +x (right-handed, left side up) is −φ. Accelerations are along the track's +y (toward
the centre of a left curve).

A transition is a clothoid: κ and h run linearly from the end of the previous segment to the
start of the next, so it needs a segment on each side and two transitions may not follow each
other. Two other segments that meet with different curvature (or cant) are allowed; the jumps
are listed by :attr:`Alignment.curvature_jumps` and :attr:`Alignment.cant_jumps`.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Annotated, Any, Literal, NamedTuple

import numpy as np
from pydantic import Field, field_validator, model_validator

from .._model import Model
from ..errors import FieldProblems, ModelError
from ..units import GRAVITY, format_value, quantity

# -- segments ---------------------------------------------------------------------------------


class TangentSegment(Model):
    """A straight: κ = 0, no cant."""

    type: Literal["tangent"] = "tangent"
    length: quantity("m", gt=0) = Field(description="length along the track")


class TransitionSegment(Model):
    """A clothoid: curvature and cant linear in s from the previous segment's end values to
    the next segment's start values (the cant's linear run-out)."""

    type: Literal["transition"] = "transition"
    length: quantity("m", gt=0) = Field(description="length along the track")


class CurveSegment(Model):
    """A circular curve of constant curvature ±1/radius (+ left) and constant cant."""

    type: Literal["curve"] = "curve"
    radius: quantity("m", gt=0) = Field(description="radius of the track axis")
    direction: Literal["left", "right"] = Field(description="the way the track turns")
    length: quantity("m", gt=0) = Field(description="length along the track")
    cant: quantity("m") | None = Field(
        None,
        description="superelevation: height of the outer rail over the inner one (negative: "
        "adverse cant); or give cant_angle; default 0",
    )
    cant_angle: quantity("rad") | None = Field(
        None, description="cant as the angle of the rail plane, sin φ = cant/rail_spacing"
    )

    @field_validator("cant_angle")
    @classmethod
    def _below_right_angle(cls, value: float | None) -> float | None:
        if value is not None and not abs(value) < math.pi / 2:
            raise ValueError(
                f"{format_value(value, 'rad')} is not valid; |cant_angle| must be < π/2 "
                "(a real cant is a few degrees)"
            )
        return value

    @model_validator(mode="after")
    def _one_cant(self) -> CurveSegment:
        if self.cant is not None and self.cant_angle is not None:
            raise ValueError("give cant (m) or cant_angle (rad), not both")
        return self

    @property
    def curvature(self) -> float:
        """Signed curvature (1/m): +1/radius to the left, −1/radius to the right."""
        return (1.0 if self.direction == "left" else -1.0) / self.radius


Segment = Annotated[TangentSegment | TransitionSegment | CurveSegment, Field(discriminator="type")]


class Jump(NamedTuple):
    """A discontinuity at a segment boundary: chainage (m), value before and after."""

    chainage: float
    before: float
    after: float


# -- plain functions --------------------------------------------------------------------------


def _broadcast(*values: Any) -> list[np.ndarray]:
    return list(np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in values)))


def _result(values: np.ndarray) -> Any:
    """A float for scalar input, else the array."""
    return values[()] if values.ndim == 0 else values


def uncompensated_lateral_acceleration(
    speed, curvature, cant, rail_spacing: float, *, exact: bool = False
):
    """a_nc (m/s², along the track's +y) at ``speed`` (m/s) on a track of signed ``curvature``
    (1/m, + left) and signed ``cant`` h (m, right rail over left; sin φ = h/rail_spacing).

    Small-angle form (default; the one EN 13803 uses): a_nc = v²κ − g h/s_rail.
    ``exact=True``: a_nc = v²κ cos φ − g sin φ, the part of the centripetal acceleration in the
    rail plane that gravity does not balance. Vectorised (NumPy broadcasting)."""
    v, kappa, h = _broadcast(speed, curvature, cant)
    sin_phi = h / rail_spacing
    if exact:
        return _result(v**2 * kappa * np.sqrt(1.0 - sin_phi**2) - GRAVITY * sin_phi)
    return _result(v**2 * kappa - GRAVITY * sin_phi)


def cant_deficiency(speed, curvature, cant, rail_spacing: float):
    """h_d = s_rail v²κ/g − h (m, signed like κ for a deficiency): the cant that would
    balance ``speed`` minus the cant there is; a_nc = g h_d/s_rail (small-angle form)."""
    v, kappa, h = _broadcast(speed, curvature, cant)
    return _result(rail_spacing * v**2 * kappa / GRAVITY - h)


def equilibrium_speed(curvature, cant, rail_spacing: float, *, exact: bool = False):
    """The speed (m/s) with a_nc = 0: √(g h/(s_rail κ)), or √(g tan φ/κ) with ``exact``.
    NaN where there is none (κ = 0, or cant against the curve)."""
    kappa, h = _broadcast(curvature, cant)
    sin_phi = h / rail_spacing
    tilt = sin_phi / np.sqrt(1.0 - sin_phi**2) if exact else sin_phi
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(kappa != 0, GRAVITY * tilt / np.where(kappa != 0, kappa, 1.0), np.nan)
    return _result(np.where(ratio >= 0, np.sqrt(np.abs(ratio)), np.nan))


# -- the alignment ----------------------------------------------------------------------------

_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(16)
_MAX_PANEL_TURN = 1.0
"""Largest heading change (rad) over one 16-point Gauss–Legendre panel of a transition: the
quadrature of e^{iψ} is then exact to rounding (the error term ~ 1/32!)."""
_CHUNK = 1 << 14


class _Table(NamedTuple):
    """Per segment (arrays of length n): start chainage, length, curvature and cant at both
    ends, heading and plan position at the start."""

    start: np.ndarray
    length: np.ndarray
    kappa0: np.ndarray
    kappa1: np.ndarray
    cant0: np.ndarray
    cant1: np.ndarray
    heading: np.ndarray
    x: np.ndarray
    y: np.ndarray
    panels: np.ndarray


def _chord(t, heading0, kappa0, kappa1, length, panels) -> np.ndarray:
    """∫_0^t e^{iψ(τ)} dτ, ψ = heading0 + κ0 τ + (κ1 − κ0) τ²/(2 length): closed form for a
    constant curvature, Gauss–Legendre panels for a clothoid. ``t`` an array, the rest
    scalars."""
    t = np.asarray(t, dtype=float)
    if kappa1 == kappa0:
        half = 0.5 * kappa0 * t
        return t * np.exp(1j * (heading0 + half)) * np.sinc(half / np.pi)
    rate = (kappa1 - kappa0) / length
    out = np.empty(t.shape, dtype=complex)
    flat_t, flat_out = t.ravel(), out.reshape(-1)
    unit = (np.arange(panels)[:, None] + 0.5 * (_GAUSS_NODES[None, :] + 1.0)) / panels
    weights = np.broadcast_to(_GAUSS_WEIGHTS / (2.0 * panels), unit.shape).ravel()
    unit = unit.ravel()
    for first in range(0, flat_t.size, _CHUNK):
        chunk = flat_t[first : first + _CHUNK]
        tau = chunk[:, None] * unit[None, :]
        psi = heading0 + kappa0 * tau + 0.5 * rate * tau**2
        flat_out[first : first + _CHUNK] = chunk * (np.exp(1j * psi) @ weights)
    return out


def _signed_cant(seg: CurveSegment, rail_spacing: float) -> float:
    """Signed cant h (right rail over left) of a curve."""
    if seg.cant_angle is not None:
        magnitude = rail_spacing * math.sin(seg.cant_angle)
    else:
        magnitude = seg.cant or 0.0
    return magnitude if seg.direction == "left" else -magnitude


@lru_cache(maxsize=64)
def _table(segments: tuple, rail_spacing: float, start: float) -> _Table:
    n = len(segments)
    kappa, cant = np.zeros(n), np.zeros(n)
    for i, seg in enumerate(segments):
        if isinstance(seg, CurveSegment):
            kappa[i], cant[i] = seg.curvature, _signed_cant(seg, rail_spacing)
    kappa0, kappa1, cant0, cant1 = kappa.copy(), kappa.copy(), cant.copy(), cant.copy()
    for i, seg in enumerate(segments):
        if isinstance(seg, TransitionSegment):
            kappa0[i], kappa1[i] = kappa[i - 1], kappa[i + 1]
            cant0[i], cant1[i] = cant[i - 1], cant[i + 1]
    length = np.array([seg.length for seg in segments])
    starts = start + np.concatenate([[0.0], np.cumsum(length)[:-1]])
    turn = np.maximum(np.abs(kappa0), np.abs(kappa1)) * length
    panels = np.maximum(1, np.ceil(turn / _MAX_PANEL_TURN)).astype(int)
    heading, x, y = np.zeros(n), np.zeros(n), np.zeros(n)
    for i in range(n - 1):
        heading[i + 1] = heading[i] + 0.5 * (kappa0[i] + kappa1[i]) * length[i]
        step = _chord(length[i], heading[i], kappa0[i], kappa1[i], length[i], panels[i])
        x[i + 1], y[i + 1] = x[i] + step.real, y[i] + step.imag
    table = _Table(starts, length, kappa0, kappa1, cant0, cant1, heading, x, y, panels)
    for array in table:
        array.setflags(write=False)
    return table


class Alignment(Model):
    """The track's alignment: segments from chainage ``start`` on, the cant over
    ``rail_spacing``, and optionally the chainage ``bridge_at`` of the bridge's x = 0.

    Functions of the chainage s (m; vectorised, a float for a float) raise
    :class:`ModelError` for s outside [start, end]. At a segment boundary the derivatives
    (piecewise constant) take the value of the segment that starts there."""

    segments: tuple[Segment, ...] = Field(description="from the start on (at least one)")
    rail_spacing: quantity("m", gt=0) = Field(
        1.5, description="distance of the rails' centre lines, over which the cant is measured"
    )
    start: quantity("m") = Field(0.0, description="chainage of the first segment's start")
    bridge_at: quantity("m") | None = Field(
        None, description="chainage of the bridge's x = 0 (default: x is the chainage)"
    )

    @model_validator(mode="before")
    @classmethod
    def _plain_list(cls, data: Any) -> Any:
        """``alignment: [segments...]`` is the segments alone."""
        return {"segments": data} if isinstance(data, list | tuple) else data

    @classmethod
    def validate_input(cls, data: Any) -> Any:
        """``model_validate`` raising :class:`ModelError`; a plain list is the segments."""
        return super().validate_input(cls._plain_list(data))

    @model_validator(mode="after")
    def _consistent(self) -> Alignment:
        n = len(self.segments)
        if n == 0:
            raise FieldProblems([("segments", "at least one segment is required, e.g. "
                                  "[{type: tangent, length: 100 m}]")])  # fmt: skip
        problems = []
        for i, seg in enumerate(self.segments):
            if isinstance(seg, TransitionSegment):
                if i == 0 or i == n - 1:
                    problems.append((
                        f"segments[{i}]", "a transition runs from the previous segment to the "
                        "next one, so it needs a segment on each side (add a tangent or curve)"
                    ))
                elif isinstance(self.segments[i + 1], TransitionSegment):
                    problems.append((
                        f"segments[{i + 1}]", f"two transitions in a row (segments[{i}] and "
                        f"segments[{i + 1}]); join them into one or put a segment between"
                    ))
            if isinstance(seg, CurveSegment) and seg.cant is not None:
                if not abs(seg.cant) < self.rail_spacing:
                    problems.append((
                        f"segments[{i}].cant", f"{format_value(seg.cant, 'm')} is not valid; "
                        f"|cant| must be < rail_spacing = {format_value(self.rail_spacing, 'm')}"
                    ))
        if self.bridge_at is not None:
            end = self.start + sum(seg.length for seg in self.segments)
            if not self.start <= self.bridge_at <= end:
                problems.append((
                    "bridge_at", f"{format_value(self.bridge_at, 'm')} lies outside the alignment "
                    f"[{format_value(self.start, 'm')}, {format_value(end, 'm')}]"
                ))
        if problems:
            raise FieldProblems(problems)
        return self

    # -- layout -------------------------------------------------------------------------------
    @property
    def _table(self) -> _Table:
        """The per-segment table, cached on the fields it depends on (never on the instance:
        ``model_copy(update=...)`` copies an instance's cache along)."""
        return _table(self.segments, self.rail_spacing, self.start)

    @property
    def length(self) -> float:
        """Total length (m)."""
        return float(sum(seg.length for seg in self.segments))

    @property
    def end(self) -> float:
        """Chainage of the last segment's end (m)."""
        return self.start + self.length

    @property
    def segment_bounds(self) -> list[tuple[float, float]]:
        """(start, end) chainage of each segment (m)."""
        t = self._table
        return [(float(a), float(a + b)) for a, b in zip(t.start, t.length, strict=True)]

    def _jumps(self, first: np.ndarray, last: np.ndarray) -> tuple[Jump, ...]:
        t = self._table
        return tuple(
            Jump(float(t.start[i + 1]), float(last[i]), float(first[i + 1]))
            for i in range(len(self.segments) - 1)
            if last[i] != first[i + 1]
        )

    @property
    def curvature_jumps(self) -> tuple[Jump, ...]:
        """Boundaries where κ jumps (two segments meeting without a transition with different
        curvature, e.g. a tangent straight into a curve): (chainage, κ before, κ after) in m
        and 1/m. Allowed; a vehicle model sees a step in the lateral acceleration there."""
        return self._jumps(self._table.kappa0, self._table.kappa1)

    @property
    def cant_jumps(self) -> tuple[Jump, ...]:
        """Boundaries where the signed cant h jumps: (chainage, h before, h after) in m."""
        return self._jumps(self._table.cant0, self._table.cant1)

    def chainage(self, x):
        """The chainage (m) of the running coordinate ``x`` (m, from the bridge's x = 0):
        s = bridge_at + x, or s = x without ``bridge_at``."""
        offset = 0.0 if self.bridge_at is None else self.bridge_at
        return _result(np.asarray(x, dtype=float) + offset)

    # -- functions of the chainage --------------------------------------------------------------
    def _locate(self, s) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(s as a flat array, segment index, distance into the segment), checked in range."""
        s = np.asarray(s, dtype=float)
        flat = s.ravel()
        tol = 1e-12 * max(1.0, abs(self.start), abs(self.end))
        bad = ~((flat >= self.start - tol) & (flat <= self.end + tol))
        if bad.any():
            value = float(flat[np.argmax(bad)])
            raise ModelError(
                f"chainage {format_value(value, 'm')} (and {int(bad.sum()) - 1} more) lies "
                f"outside the alignment [{format_value(self.start, 'm')}, "
                f"{format_value(self.end, 'm')}]; extend the segments to cover it",
                title="chainage outside the alignment",
            )
        t = self._table
        index = np.clip(np.searchsorted(t.start, flat, side="right") - 1, 0, t.start.size - 1)
        local = np.clip(flat - t.start[index], 0.0, t.length[index])
        return s, index, local

    def _linear(self, s, first: np.ndarray, last: np.ndarray, derivative: bool = False):
        s, index, local = self._locate(s)
        t = self._table
        slope = (last[index] - first[index]) / t.length[index]
        values = slope if derivative else first[index] + slope * local
        return _result(values.reshape(s.shape))

    def curvature(self, s):
        """κ(s) (1/m, + in a left curve): 0, ±1/R, linear along transitions."""
        return self._linear(s, self._table.kappa0, self._table.kappa1)

    def curvature_derivative(self, s):
        """dκ/ds (1/m²): piecewise constant, nonzero on transitions only."""
        return self._linear(s, self._table.kappa0, self._table.kappa1, derivative=True)

    def cant(self, s):
        """Signed cant h(s) = z_right − z_left (m): linear run-out along transitions."""
        return self._linear(s, self._table.cant0, self._table.cant1)

    def cant_derivative(self, s):
        """dh/ds (–), piecewise constant."""
        return self._linear(s, self._table.cant0, self._table.cant1, derivative=True)

    def cant_angle(self, s):
        """φ(s) = arcsin(h/rail_spacing) (rad, + when the right rail is higher); the track's
        roll angle about +x is −φ."""
        return _result(np.arcsin(np.asarray(self.cant(s)) / self.rail_spacing))

    def cant_angle_derivative(self, s):
        """dφ/ds = (dh/ds)/(rail_spacing cos φ) (rad/m)."""
        sin_phi = np.asarray(self.cant(s)) / self.rail_spacing
        slope = np.asarray(self.cant_derivative(s))
        return _result(slope / (self.rail_spacing * np.sqrt(1.0 - sin_phi**2)))

    def heading(self, s):
        """ψ(s) = ∫κ ds (rad): the direction of travel, from the initial one, + to the left."""
        s, index, local = self._locate(s)
        t = self._table
        rate = (t.kappa1[index] - t.kappa0[index]) / t.length[index]
        values = t.heading[index] + t.kappa0[index] * local + 0.5 * rate * local**2
        return _result(values.reshape(s.shape))

    def plan_coordinates(self, s):
        """Plan position (X, Y) (m) of the track axis at chainage s: X along the initial
        direction of travel from the point at ``start``, Y to its left; X + iY = ∫e^{iψ} ds
        (exact for tangents and curves, Gauss–Legendre to rounding for clothoids)."""
        s, index, local = self._locate(s)
        t = self._table
        z = np.empty(local.shape, dtype=complex)
        for i in np.unique(index):
            where = index == i
            z[where] = (t.x[i] + 1j * t.y[i]) + _chord(
                local[where], t.heading[i], t.kappa0[i], t.kappa1[i], t.length[i], t.panels[i]
            )
        return _result(z.real.reshape(s.shape)), _result(z.imag.reshape(s.shape))

    def uncompensated_lateral_acceleration(self, s, speed, *, exact: bool = False):
        """a_nc (m/s², along +y) at chainage s and ``speed`` (m/s), see
        :func:`uncompensated_lateral_acceleration`."""
        return uncompensated_lateral_acceleration(speed, self.curvature(s), self.cant(s),
                                                  self.rail_spacing, exact=exact)  # fmt: skip

    def cant_deficiency(self, s, speed):
        """h_d (m) at chainage s and ``speed`` (m/s), see :func:`cant_deficiency`."""
        return cant_deficiency(speed, self.curvature(s), self.cant(s), self.rail_spacing)

    def equilibrium_speed(self, s, *, exact: bool = False):
        """Balancing speed (m/s) at chainage s, see :func:`equilibrium_speed`."""
        return equilibrium_speed(self.curvature(s), self.cant(s), self.rail_spacing,
                                 exact=exact)  # fmt: skip


__all__ = [
    "Alignment",
    "CurveSegment",
    "Jump",
    "Segment",
    "TangentSegment",
    "TransitionSegment",
    "cant_deficiency",
    "equilibrium_speed",
    "uncompensated_lateral_acceleration",
]
