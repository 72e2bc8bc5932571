"""Bridge models; each returns a :class:`ModalBridge` basis from ``modal_basis()``.

Every model has a ``type`` tag, a ``span`` (total deck length in m), ``span_bounds`` ((start,
end) of each span in m: one for a single-span beam), a ``damping_ratio`` and ``modal_basis()``;
:data:`Bridge` is their discriminated union on ``type``. :mod:`railvib.bridges.stations` names
positions by span.
"""

from typing import Annotated

from pydantic import Field

from ._common import SineModes
from .cable_stayed import Cables, CableStayedBridge, Tower
from .continuous import ContinuousBeam, ElasticBearing
from .curved import CurvedBeam
from .modal import ModalBridge, NodalShapes, SineShapes
from .plate import LevyPlate, OrthotropicRigidities, PlateDeck
from .sections import MonosymmetricISection, SectionProperties, section_from_geometry
from .simply_supported import SimplySupportedBeam
from .thin_walled import ThinWalledBeam

Bridge = Annotated[
    SimplySupportedBeam | ContinuousBeam | ThinWalledBeam | CurvedBeam | LevyPlate
    | CableStayedBridge,
    Field(discriminator="type"),
]

__all__ = [
    "Bridge",
    "CableStayedBridge",
    "Cables",
    "ContinuousBeam",
    "CurvedBeam",
    "ElasticBearing",
    "LevyPlate",
    "ModalBridge",
    "NodalShapes",
    "MonosymmetricISection",
    "OrthotropicRigidities",
    "PlateDeck",
    "SectionProperties",
    "SimplySupportedBeam",
    "SineModes",
    "SineShapes",
    "ThinWalledBeam",
    "Tower",
    "section_from_geometry",
]
