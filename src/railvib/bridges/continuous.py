"""Continuous multi-span beam: Euler–Bernoulli bending and optional torsion by finite elements.

Each span is cut into ``elements_per_span`` equal two-node elements. Vertical bending uses
Hermite cubics (nodal w, w'), element matrices by 4-point Gauss quadrature of
``K = ∫ EI N''ᵀN'' dx`` and the consistent mass ``M = ∫ μ NᵀN dx`` (e.g. Przemieniecki 1968,
*Theory of Matrix Structural Analysis*, §5 and §11). Torsion (when ``torsional_stiffness`` is
given) uses the same cubics for the twist θ with ``K = ∫ (GJ N'ᵀN' + EC_w N''ᵀN'') dx`` and
``M = ∫ I_p NᵀN dx``: with warping (EC_w > 0) θ' is continuous (warping continuity); without it
the slopes belong to each element (C⁰ cubics), so θ' may jump at a support that holds θ. Lateral
bending (when ``lateral_bending_stiffness`` EI_z is given) is a second bending field of the same
cubics, held laterally at every support that is not free (the bearings guide the deck
sideways; an elastic bearing's springs are vertical only), loaded by the lateral wheel–rail
forces of wheelsets that steer (docs/theory/lateral.md). Bending, lateral bending and torsion
are uncoupled (doubly symmetric section: centroid and shear centre on the track
axis). Modes are the generalised eigenpairs ``K φ = ω² M φ`` (``scipy.linalg.eigh``), which are
mass-normalised (φᵀMφ = 1); w, w', w'' and θ at any x are interpolated with the same shape
functions. The vertical displacement of a point at lateral offset y is ``w(x) + y θ(x)``.

Supports sit at the span ends: ``pinned`` (w held; twist held: a fork support, warping free),
``fixed`` (w and w' held; twist held, and θ' too when warping is modelled), ``free``, or an
:class:`ElasticBearing` (springs on w and w'; twist held unless a twist stiffness is given).
Eigenvalue error of cubic elements is O(h⁴) for bending (tested in
``tests/unit/test_continuous_beam.py``).
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass
from typing import Annotated, Any, Literal, NamedTuple

import numpy as np
from pydantic import Discriminator, Field, Tag, model_validator

from .._model import Model
from ..errors import FieldProblems
from ..units import quantity
from ._common import CutoffFrequency, Modes, SpanLength, check_truncation, retained
from .modal import ModalBridge, NodalShapes

_GAUSS_POINTS, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(4)
_GAUSS_POINTS, _GAUSS_WEIGHTS = (_GAUSS_POINTS + 1) / 2, _GAUSS_WEIGHTS / 2  # on [0, 1]


def hermite(xi: np.ndarray, h: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cubic Hermite functions N (value, slope at node 1; value, slope at node 2) of an element
    of length h at ξ = (x − x₁)/h, and their first and second x-derivatives, each (..., 4)."""
    xi, h = np.broadcast_arrays(np.asarray(xi, dtype=float), np.asarray(h, dtype=float))
    x2, x3 = xi**2, xi**3
    n = np.stack([1 - 3 * x2 + 2 * x3, h * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, h * (x3 - x2)], -1)
    d1 = np.stack([6 * (x2 - xi), h * (1 - 4 * xi + 3 * x2), 6 * (xi - x2), h * (3 * x2 - 2 * xi)],
                  -1) / h[..., None]  # fmt: skip
    d2 = np.stack([12 * xi - 6, h * (6 * xi - 4), 6 - 12 * xi, h * (6 * xi - 2)], -1)
    return n, d1, d2 / h[..., None] ** 2


def element_matrices(h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """∫NᵀN, ∫N'ᵀN' and ∫N''ᵀN'' over an element of length h (4-point Gauss: exact)."""
    n, d1, d2 = hermite(_GAUSS_POINTS, np.full(_GAUSS_POINTS.size, h))
    w = _GAUSS_WEIGHTS * h
    return tuple(np.einsum("g,ga,gb->ab", w, f, f) for f in (n, d1, d2))


class ElasticBearing(Model):
    """A support on springs: vertical, rotational (bending, about y) and optionally twist."""

    type: Literal["elastic_bearing"] = "elastic_bearing"
    vertical_stiffness: quantity("N/m", gt=0) = Field(description="vertical spring of the bearing")
    rotational_stiffness: quantity("N*m", ge=0) = Field(0.0, description="N m/rad about y")
    twist_stiffness: quantity("N*m", gt=0) | None = Field(
        None, description="N m/rad about x; none: twist held (fork support)"
    )


def _support_kind(value: Any) -> str:
    """Which kind of support a value is (one error message, not one per kind)."""
    return "elastic_bearing" if isinstance(value, dict | ElasticBearing) else "support"


Support = Annotated[
    Annotated[Literal["pinned", "fixed", "free"], Tag("support")]
    | Annotated[ElasticBearing, Tag("elastic_bearing")],
    Discriminator(_support_kind),
]

_SOLVED: OrderedDict[str, tuple] = OrderedDict()
_SOLVED_SIZE = 16


@dataclass(frozen=True)
class _Field:
    """One FE field on the mesh: its DOF map, matrices, held DOFs and modes."""

    element_dofs: np.ndarray  # (n_elements, 4) global DOF of each element's w, w', w, w'
    stiffness: np.ndarray
    mass: np.ndarray
    held: np.ndarray  # held DOF indices

    def eigen(self) -> tuple[np.ndarray, np.ndarray]:
        """ω² and mass-normalised modes (full DOF vectors, columns)."""
        import scipy.linalg

        free = np.setdiff1d(np.arange(self.stiffness.shape[0]), self.held)
        lam, vec = scipy.linalg.eigh(self.stiffness[np.ix_(free, free)],
                                     self.mass[np.ix_(free, free)])  # fmt: skip
        full = np.zeros((self.stiffness.shape[0], lam.size))
        full[free] = vec
        sign = np.sign(full[np.argmax(np.abs(full), axis=0), np.arange(lam.size)])
        return np.maximum(lam, 0.0), full * sign  # deterministic sign: largest entry positive


class _Solution(NamedTuple):
    """The FE fields of a continuous beam and their eigenpairs (ω², modes)."""

    bending: _Field
    torsion: _Field | None
    lateral: _Field | None
    lam_b: np.ndarray
    vec_b: np.ndarray
    lam_t: np.ndarray
    vec_t: np.ndarray
    lam_l: np.ndarray
    vec_l: np.ndarray


class ContinuousBeam(Model):
    """Continuous beam over any number of spans, modes from a beam finite-element model.

    ``supports`` lists len(spans) + 1 supports from the entry end (default: all pinned).
    Torsion is modelled when ``torsional_stiffness`` (GJ, St Venant) and ``polar_mass_moment``
    (I_p, mass moment of inertia per length about the beam axis) are given; ``warping_stiffness``
    (E C_w) adds warping. Give ``modes`` or ``cutoff_frequency``.
    """

    type: Literal["continuous_beam"] = "continuous_beam"
    spans: list[SpanLength] = Field(
        min_length=1, max_length=200, description="span lengths from the entry end"
    )
    supports: list[Support] | None = Field(
        None, description="len(spans) + 1 supports: pinned, fixed, free or an elastic bearing"
    )
    bending_stiffness: quantity("N*m**2", gt=0) = Field(description="EI (vertical bending)")
    mass_per_length: quantity("kg/m", gt=0) = Field(description="μ, including track")
    lateral_bending_stiffness: quantity("N*m**2", gt=0) | None = Field(
        None, description="EI_z: the deck also bends laterally (none: no lateral modes)"
    )
    torsional_stiffness: quantity("N*m**2", gt=0) | None = Field(None, description="GJ")
    warping_stiffness: quantity("N*m**4", ge=0) = Field(0.0, description="E C_w")
    polar_mass_moment: quantity("kg*m", gt=0) | None = Field(
        None, description="I_p: mass moment of inertia per length about the beam axis (kg m²/m)"
    )
    damping_ratio: quantity("", ge=0, le=1) = Field(0.0, description="modal damping ζ, all modes")
    modes: Modes = None
    cutoff_frequency: CutoffFrequency = None
    elements_per_span: int = Field(20, ge=1, le=1000, description="finite elements per span")

    @model_validator(mode="after")
    def _consistent(self) -> ContinuousBeam:
        check_truncation(self.modes, self.cutoff_frequency)
        problems = []
        if self.supports is not None and len(self.supports) != len(self.spans) + 1:
            problems.append(("supports", f"{len(self.supports)} given for {len(self.spans)} "
                             f"spans; give len(spans) + 1 = {len(self.spans) + 1}"))  # fmt: skip
        if (self.torsional_stiffness is None) != (self.polar_mass_moment is None):
            problems.append(("", "torsion needs both torsional_stiffness and "
                             "polar_mass_moment (or neither, for bending only)"))  # fmt: skip
        if self.warping_stiffness > 0 and self.torsional_stiffness is None:
            problems.append(("warping_stiffness", "needs torsional_stiffness and "
                             "polar_mass_moment"))  # fmt: skip
        if problems:
            raise FieldProblems(problems)
        problems = self._mechanisms()
        if problems:
            raise FieldProblems(problems)
        retained(self._all_frequencies(), self.modes, self.cutoff_frequency)
        return self

    # -- geometry -----------------------------------------------------------------------
    @property
    def span(self) -> float:
        """Total length of the deck (m)."""
        return float(sum(self.spans))

    @property
    def span_bounds(self) -> list[tuple[float, float]]:
        """(start, end) of each span in m from the entry support."""
        ends = self.support_positions
        return [(float(a), float(b)) for a, b in zip(ends[:-1], ends[1:], strict=True)]

    @property
    def support_list(self) -> list[Support]:
        return self.supports or ["pinned"] * (len(self.spans) + 1)

    @property
    def support_positions(self) -> np.ndarray:
        return np.concatenate([[0.0], np.cumsum(self.spans)])

    @property
    def node_positions(self) -> np.ndarray:
        per = self.elements_per_span
        inner = [a + (b - a) * np.arange(per) / per
                 for a, b in zip(self.support_positions[:-1], self.support_positions[1:],
                                 strict=True)]  # fmt: skip
        return np.concatenate([*inner, [self.span]])

    @property
    def has_torsion(self) -> bool:
        return self.torsional_stiffness is not None

    def _mechanisms(self) -> list[tuple[str, str]]:
        """Rigid-body motions the supports leave free (w = a + b x; θ = c), at ``supports``."""
        rows, twist_held = [], False
        for x, support in zip(self.support_positions, self.support_list, strict=True):
            if support != "free":
                rows.append([1.0, x])
            if support == "fixed" or (isinstance(support, ElasticBearing)
                                      and support.rotational_stiffness > 0):  # fmt: skip
                rows.append([0.0, 1.0])
            twist_held |= support != "free"
        problems = []
        if not rows or np.linalg.matrix_rank(np.array(rows)) < 2:
            problems.append(("supports", (
                "leave the deck free to move as a rigid body (it needs two vertical "
                "restraints, or one fixed end); got "
                f"{[s if isinstance(s, str) else s.type for s in self.support_list]}"
            )))  # fmt: skip
        if self.has_torsion and not twist_held:
            problems.append(("supports", "none restrains the twist; make at least one "
                             "pinned, fixed or an elastic bearing"))  # fmt: skip
        return problems

    # -- finite elements ----------------------------------------------------------------
    def _lateral_field(self) -> _Field | None:
        """Lateral bending: the bending field with EI_z, held at every support but a free one
        (and its slope at a fixed one)."""
        if self.lateral_bending_stiffness is None:
            return None
        nodes = self.node_positions
        n_el = nodes.size - 1
        shared = np.stack([2 * np.arange(n_el) + i for i in range(4)], axis=1)
        k, m = np.zeros((2 * nodes.size,) * 2), np.zeros((2 * nodes.size,) * 2)
        for e, h in enumerate(np.diff(nodes)):
            m_e, _, k2_e = element_matrices(float(h))
            idx = np.ix_(shared[e], shared[e])
            k[idx] += self.lateral_bending_stiffness * k2_e
            m[idx] += self.mass_per_length * m_e
        held = []
        support_nodes = np.arange(len(self.spans) + 1) * self.elements_per_span
        for node, support in zip(support_nodes, self.support_list, strict=True):
            if support != "free":
                held.append(2 * node)
            if support == "fixed":
                held.append(2 * node + 1)
        return _Field(shared, k, m, np.array(held, dtype=int))

    def _fields(self) -> tuple[_Field, _Field | None]:
        nodes = self.node_positions
        h = np.diff(nodes)
        n_el, n_nodes = h.size, nodes.size
        support_nodes = np.arange(len(self.spans) + 1) * self.elements_per_span
        shared = np.stack([2 * np.arange(n_el) + i for i in range(4)], axis=1)
        unit = [element_matrices(float(he)) for he in h]

        def assemble(dofs, size, k1, k2, m):
            stiffness, mass = np.zeros((size, size)), np.zeros((size, size))
            for e, (m_e, k1_e, k2_e) in enumerate(unit):
                idx = np.ix_(dofs[e], dofs[e])
                stiffness[idx] += k1 * k1_e + k2 * k2_e
                mass[idx] += m * m_e
            return stiffness, mass

        k, m = assemble(shared, 2 * n_nodes, 0.0, self.bending_stiffness, self.mass_per_length)
        held = []
        for node, support in zip(support_nodes, self.support_list, strict=True):
            if support in ("pinned", "fixed"):
                held.append(2 * node)
            if support == "fixed":
                held.append(2 * node + 1)
            if isinstance(support, ElasticBearing):
                k[2 * node, 2 * node] += support.vertical_stiffness
                k[2 * node + 1, 2 * node + 1] += support.rotational_stiffness
        bending = _Field(shared, k, m, np.array(held, dtype=int))
        if not self.has_torsion:
            return bending, None

        warping = self.warping_stiffness > 0
        if warping:  # C¹: θ' shared at the nodes (warping continuity)
            dofs, size, value = shared, 2 * n_nodes, 2 * support_nodes
        else:  # C⁰: node values shared, slopes per element end
            ends = n_nodes + 2 * np.arange(n_el)
            dofs = np.stack([np.arange(n_el), ends, np.arange(1, n_el + 1), ends + 1], axis=1)
            size, value = n_nodes + 2 * n_el, support_nodes
        k, m = assemble(dofs, size, self.torsional_stiffness, self.warping_stiffness,
                        self.polar_mass_moment)  # fmt: skip
        held = []
        for node, support in zip(value, self.support_list, strict=True):
            if isinstance(support, ElasticBearing) and support.twist_stiffness is not None:
                k[node, node] += support.twist_stiffness
            elif support != "free":
                held.append(node)
            if support == "fixed" and warping:
                held.append(node + 1)
        return bending, _Field(dofs, k, m, np.array(held, dtype=int))

    def _eigen(self):
        """FE fields and their eigenpairs, solved once per distinct model (bounded cache: the
        validator, ``modal_basis`` and every run of a sweep share one solve)."""
        key = self.model_dump_json(exclude={"damping_ratio", "modes", "cutoff_frequency"})
        if key not in _SOLVED:
            bending, torsion = self._fields()
            lateral = self._lateral_field()
            lam_b, vec_b = bending.eigen()
            lam_t, vec_t = torsion.eigen() if torsion else (np.zeros(0), np.zeros((0, 0)))
            lam_l, vec_l = lateral.eigen() if lateral else (np.zeros(0), np.zeros((0, 0)))
            for array in (lam_b, vec_b, lam_t, vec_t, lam_l, vec_l):
                array.flags.writeable = False
            _SOLVED[key] = _Solution(bending, torsion, lateral, lam_b, vec_b, lam_t, vec_t,
                                     lam_l, vec_l)
            while len(_SOLVED) > _SOLVED_SIZE:
                _SOLVED.popitem(last=False)
        return _SOLVED[key]

    def _all_frequencies(self) -> np.ndarray:
        solved = self._eigen()
        return np.sqrt(np.concatenate([solved.lam_b, solved.lam_t, solved.lam_l])) / (2 * np.pi)

    def mode_labels(self) -> list[str]:
        """Kind of each retained mode, in the order of :meth:`modal_basis`: ``vertical``
        (bending field), ``torsional`` (twist field) or ``lateral`` (lateral bending)."""
        solved = self._eigen()
        lam_b, lam_t = solved.lam_b, solved.lam_t
        keep = retained(self._all_frequencies(), self.modes, self.cutoff_frequency)
        return ["vertical" if j < lam_b.size else
                "torsional" if j < lam_b.size + lam_t.size else "lateral" for j in keep]

    def modal_basis(self) -> ModalBridge:
        bending, torsion, lateral, lam_b, vec_b, lam_t, vec_t, lam_l, vec_l = self._eigen()
        omega = np.sqrt(np.concatenate([lam_b, lam_t, lam_l]))
        keep = retained(omega / (2 * np.pi), self.modes, self.cutoff_frequency)
        is_bending = keep < lam_b.size
        is_lateral = keep >= lam_b.size + lam_t.size
        w_modes = np.zeros((vec_b.shape[0], keep.size))
        w_modes[:, is_bending] = vec_b[:, keep[is_bending]]
        nodes = self.node_positions
        length = self.span

        def locate(x):
            x = np.asarray(x, dtype=float)
            e = np.clip(np.searchsorted(nodes, x, side="right") - 1, 0, nodes.size - 2)
            h = nodes[e + 1] - nodes[e]
            on = ((x >= 0.0) & (x <= length))[:, None]
            return e, (x - nodes[e]) / h, h, on

        def interpolate(functions, e, modes, dofs, on):
            return [np.where(on, np.einsum("na,nam->nm", f, modes[dofs[e]]), 0.0)
                    for f in functions]  # fmt: skip

        if torsion is not None:
            t_modes = np.zeros((vec_t.shape[0], keep.size))
            twisting = ~is_bending & ~is_lateral
            t_modes[:, twisting] = vec_t[:, keep[twisting] - lam_b.size]
        if lateral is not None:
            l_modes = np.zeros((vec_l.shape[0], keep.size))
            l_modes[:, is_lateral] = vec_l[:, keep[is_lateral] - lam_b.size - lam_t.size]

        def lateral_shapes(x, y=None):
            e, xi, h, on = locate(x)
            return tuple(interpolate(hermite(xi, h), e, l_modes, lateral.element_dofs, on))

        def shapes(x, y=None):
            e, xi, h, on = locate(x)
            functions = hermite(xi, h)
            w = interpolate(functions, e, w_modes, bending.element_dofs, on)
            if torsion is None or y is None:
                return tuple(w)
            theta = interpolate(functions, e, t_modes, torsion.element_dofs, on)
            y = np.asarray(y, dtype=float).reshape(-1, 1)
            return tuple(a + y * b for a, b in zip(w, theta, strict=True))

        def values(x, y=None):
            e, xi, h, on = locate(x)
            n = hermite(xi, h)[:1]
            w = interpolate(n, e, w_modes, bending.element_dofs, on)[0]
            if torsion is None or y is None:
                return w
            theta = interpolate(n, e, t_modes, torsion.element_dofs, on)[0]
            return w + np.asarray(y, dtype=float).reshape(-1, 1) * theta

        def twist(x):
            e, xi, h, on = locate(x)
            return interpolate(hermite(xi, h)[:1], e, t_modes, torsion.element_dofs, on)[0]

        return ModalBridge(
            length=length,
            circular_frequencies=omega[keep],
            damping_ratios=np.full(keep.size, self.damping_ratio),
            shapes=shapes,
            values=values,
            nodal=_nodal_shapes(length, nodes, bending, w_modes,
                                None if torsion is None else (torsion, t_modes)),
            twist_shapes=None if torsion is None else twist,
            lateral_shapes=None if lateral is None else lateral_shapes,
        )


def _nodal_shapes(length: float, nodes: np.ndarray, bending, w_modes: np.ndarray,
                  torsion) -> NodalShapes:  # fmt: skip
    """The vertical shapes w + y θ as :class:`~railvib.bridges.NodalShapes`: the bending line
    (weight 1) and, with ``torsion`` = (its DOF map, its modes), the torsion line (weight y)."""
    lines = [(bending, w_modes)] + ([] if torsion is None else [torsion])
    rows = max(modes.shape[0] for _, modes in lines)
    values = np.zeros((len(lines), rows, w_modes.shape[1]))
    for line, (_, modes) in enumerate(lines):
        values[line, : modes.shape[0]] = modes

    def weights(y: np.ndarray) -> np.ndarray:
        y = np.asarray(y, dtype=float).reshape(-1)
        return np.column_stack([np.ones(y.size), y][: len(lines)])

    return NodalShapes(extent=(0.0, length), nodes=nodes,
                       element_dofs=np.stack([np.asarray(d.element_dofs) for d, _ in lines]),
                       values=values, line_weights=weights)  # fmt: skip
