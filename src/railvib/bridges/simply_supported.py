"""Simply supported Euler–Bernoulli beam with closed-form modes.

Modes (Frýba 1999, *Vibration of Solids and Structures under Moving Loads*, §1.1):
``φ_j(x) = √(2/(μL)) sin(jπx/L)`` (mass-normalised), ``ω_j = (jπ/L)² √(EI/μ)``. With a
``lateral_bending_stiffness`` EI_z the beam also bends laterally (fork supports): the same shapes
for the lateral displacement with ``ω_j = (jπ/L)² √(EI_z/μ)``, loaded by the lateral wheel–rail
forces of wheelsets that steer (docs/theory/lateral.md); the retained modes are the lowest of
both families.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from .._model import Model
from ..errors import FieldProblems
from ..units import quantity
from ._common import SineModes, SpanLength, check_truncation, retained_wave_numbers
from .modal import ModalBridge, SineShapes


class SimplySupportedBeam(Model):
    """Single-span simply supported beam, vertical bending, modal damping.

    Give either ``modes`` (number of retained modes) or ``cutoff_frequency`` (keep every mode
    with f_j ≤ cut-off), not both.
    """

    type: Literal["simply_supported_beam"] = "simply_supported_beam"
    span: SpanLength = Field(description="span L between the supports")
    bending_stiffness: quantity("N*m**2", gt=0) = Field(description="EI")
    lateral_bending_stiffness: quantity("N*m**2", gt=0) | None = Field(
        None, description="EI_z: the beam also bends laterally (none: vertical modes only)"
    )
    mass_per_length: quantity("kg/m", gt=0) = Field(description="μ, including track")
    damping_ratio: quantity("", ge=0, le=1) = Field(0.0, description="modal damping ζ, all modes")
    modes: int | None = Field(None, ge=1, le=2000, description="number of retained modes")
    cutoff_frequency: quantity("Hz", gt=0) | None = Field(
        None, description="retain all modes up to this frequency"
    )

    @model_validator(mode="after")
    def _one_truncation_rule(self) -> SimplySupportedBeam:
        check_truncation(self.modes, self.cutoff_frequency)
        if self.cutoff_frequency is not None and self.cutoff_frequency < self.frequency(1):
            raise FieldProblems([("cutoff_frequency", (
                f"{self.cutoff_frequency:.6g} Hz is below the first natural frequency "
                f"{self.frequency(1):.6g} Hz; it must be at least that"
            ))])  # fmt: skip
        return self

    def frequency(self, j: int | np.ndarray) -> np.ndarray:
        """Natural frequency of mode j (Hz): f_j = (j²π / 2L²) √(EI/μ)."""
        j = np.asarray(j, dtype=float)
        return (
            j**2
            * np.pi
            / (2 * self.span**2)
            * np.sqrt(self.bending_stiffness / self.mass_per_length)
        )

    @property
    def span_bounds(self) -> list[tuple[float, float]]:
        """One span, (0, span) in m."""
        return [(0.0, float(self.span))]

    def _family_frequencies(self, n: np.ndarray) -> np.ndarray:
        """Frequencies (Hz) of the vertical and lateral families at half-wave numbers n."""
        lateral = self.frequency(n) * np.sqrt(self.lateral_bending_stiffness
                                              / self.bending_stiffness)  # fmt: skip
        return np.vstack([self.frequency(n), lateral])

    def _retained(self) -> tuple[np.ndarray, np.ndarray]:
        return retained_wave_numbers(self._family_frequencies, self.modes, self.cutoff_frequency)

    @property
    def n_modes(self) -> int:
        if self.lateral_bending_stiffness is not None:
            return int(self._retained()[0].size)
        if self.modes is not None:
            return self.modes
        return int(np.floor(np.sqrt(self.cutoff_frequency / self.frequency(1)) + 1e-12))

    def mode_labels(self) -> list[str]:
        """Kind of each retained mode, in the order of :meth:`modal_basis`: ``vertical`` or
        ``lateral``."""
        if self.lateral_bending_stiffness is None:
            return ["vertical"] * self.n_modes
        return ["vertical" if f == 0 else "lateral" for f in self._retained()[0]]

    def _with_lateral_modes(self) -> ModalBridge:
        family, n = self._retained()
        frequencies = self._family_frequencies(n)[family, np.arange(n.size)]
        amplitude = np.sqrt(2.0 / (self.mass_per_length * self.span))
        return SineModes(
            length=self.span, wave_numbers=n * np.pi / self.span,
            circular_frequencies=2 * np.pi * frequencies,
            damping_ratios=np.full(n.size, self.damping_ratio),
            vertical=np.where(family == 0, amplitude, 0.0), twist=np.zeros(n.size),
            lateral=np.where(family == 1, amplitude, 0.0),
        ).modal_bridge()  # fmt: skip

    def modal_basis(self) -> ModalBridge:
        if self.lateral_bending_stiffness is not None:
            return self._with_lateral_modes()
        L, mu = self.span, self.mass_per_length
        j = np.arange(1, self.n_modes + 1, dtype=float)
        k = j * np.pi / L
        amplitude = np.sqrt(2.0 / (mu * L))

        def weight(x: np.ndarray) -> np.ndarray:  # the amplitude on the deck, zero off it
            return np.where((x >= 0.0) & (x <= L), amplitude, 0.0)

        def values(x: np.ndarray, y: np.ndarray | None = None):  # no torsion: y plays no part
            x = np.asarray(x, dtype=float)[:, None]
            return weight(x) * np.sin(k * x)

        def shapes(x: np.ndarray, y: np.ndarray | None = None):
            x = np.asarray(x, dtype=float)[:, None]
            kx = k * x
            phi = weight(x) * np.sin(kx)
            return phi, (weight(x) * k) * np.cos(kx), -(k**2) * phi

        return ModalBridge(
            length=L,
            circular_frequencies=2 * np.pi * self.frequency(j),
            damping_ratios=np.full(j.size, self.damping_ratio),
            shapes=shapes,
            values=values,
            sine=SineShapes(L, k, np.full(j.size, amplitude), np.zeros(j.size)),
        )
