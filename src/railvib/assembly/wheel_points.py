"""What the wheels see at an instant (:class:`WheelPoints`: positions, mode values, rail
profile, prescribed loads) and what the coupled residual evaluates on the way
(:class:`Kinematics`): the data :class:`~railvib.assembly.system.CoupledSystem` hands to the
kernels and gets back.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..contracts import StepInputs


@dataclass(frozen=True)
class WheelPoints:
    """Where the wheels are at one instant (or, with a leading time axis, at many): positions,
    mode values and rail profile there, and the prescribed modal loads."""

    time: np.ndarray  # () or (K,) the instants
    position: np.ndarray
    phi: np.ndarray  # (..., W, n), or (..., 0, 0) where the kernel evaluates the shapes
    slope: np.ndarray
    curvature: np.ndarray
    profile: np.ndarray
    profile_slope: np.ndarray
    profile_curvature: np.ndarray
    modal_load: np.ndarray
    lateral_shapes: np.ndarray  # (..., 3, W, n) lateral deck shapes, or (..., 3, 0, 0)
    lateral_profile: np.ndarray  # (..., 3, W) rail alignment y, y', y'' under the wheels
    track_curvature: np.ndarray  # (..., W) κ at the wheels
    vehicle_load: np.ndarray  # (..., n_v) prescribed vehicle loads (curves)

    def step_inputs(self) -> StepInputs:
        """The kernels' :class:`~railvib.contracts.StepInputs` (a leading step axis added to a
        single instant)."""
        single = self.position.ndim == 1
        shapes = np.stack([self.phi, self.slope, self.curvature], axis=-3)
        profile = np.stack([self.profile, self.profile_slope, self.profile_curvature], axis=-2)
        inputs = (np.asarray(self.time, dtype=float), shapes, profile, self.modal_load,
                  self.lateral_shapes, self.lateral_profile, self.track_curvature,
                  self.vehicle_load)  # fmt: skip
        if single:
            return StepInputs(*(a[None] for a in inputs))
        return StepInputs(*inputs)


@dataclass(frozen=True)
class Kinematics:
    """Everything the residual evaluates on the way: full vehicle motion and link forces."""

    wheel_position: np.ndarray
    vehicle_displacement: np.ndarray
    vehicle_velocity: np.ndarray
    vehicle_acceleration: np.ndarray
    contact_force: np.ndarray
    element_force: np.ndarray
    element_deflection: np.ndarray
    contact_gap: np.ndarray | None = None  # of contact-law wheels (single evaluations only)
    contact_rate: np.ndarray | None = None
    rail_force: np.ndarray | None = None  # (L, 3) of the tangential wheel–rail links
    rail_creepage: np.ndarray | None = None
    rail_shift: np.ndarray | None = None
    flange_force: np.ndarray | None = None
    law_state: np.ndarray | None = None  # (E, laws.STATE_WIDTH) the elements' law states here
