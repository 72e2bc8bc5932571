"""Assembly: scenario → CoupledSystem; track layout → physical model → modal track structure;
fixed links between points (``links``)."""

from .build import assemble
from .dofmap import DofMap
from .system import CoupledSystem
from .track import (
    assemble_track_layout,
    modal_track_structure,
    physical_track_model,
    track_structure,
)
from .wheel_points import Kinematics, WheelPoints

__all__ = [
    "CoupledSystem",
    "DofMap",
    "Kinematics",
    "WheelPoints",
    "assemble",
    "assemble_track_layout",
    "modal_track_structure",
    "physical_track_model",
    "track_structure",
]
