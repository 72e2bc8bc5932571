"""Modes of the assembled track below a cut-off: ``K φ = λ M φ``, ``φᵀMφ = 1``, every λ ≤ λ_c
(docs/theory/track.md, "Reduction to modes").

The pencil is sparse (rails, sleepers and ballast link neighbours only; the deck's modal
coordinates link every deck-borne seat) and the modes below the cut-off are a large share of
the spectrum, so it is cut into independent pieces and each is solved by *spectrum slicing*:

1. with a :class:`~railvib.assembly.track_mirror.Mirror` (two identical rails), split the
   DOFs into the symmetric and antisymmetric subspaces (exact: the pencil is block diagonal
   in that basis); split each into the connected components of the pattern of K + M (the two
   rails on plain ground are two independent problems); solve a piece whose K and M are
   bitwise equal to an earlier one's (the second rail on the ground) once;
2. count the eigenvalues below a shift σ by Sylvester's law of inertia: with the sparse
   factorisation ``P (K − σM) Pᵀ = L D Lᵀ`` (SuperLU in symmetric mode without off-diagonal
   pivots, so the row and column permutations agree and U = D Lᵀ), the number of negative
   entries of D is the number of eigenvalues below σ (Parlett, *The Symmetric Eigenvalue
   Problem*, 1998, §3.3; Ericsson & Ruhe 1980, the Sturm check of shift-invert Lanczos);
3. bisect (0, λ_c] into slices of at most :data:`SLICE_MODES` eigenvalues by those counts;
4. narrow every slice (a, b] by bisection while its eigenvalues all lie in one half, then
   solve it by shift-invert Lanczos about its middle σ in standard form: with the banded
   Cholesky factor ``M = F Fᵀ`` (after reverse Cuthill–McKee) the pencil is
   ``C = F⁻¹ K F⁻ᵀ`` and ``(C − σ)⁻¹ = Fᵀ (K − σM)⁻¹ F`` (``scipy.sparse.linalg.eigsh``, no
   mass products in the Lanczos loop), φ = F⁻ᵀ y; keep the eigenpairs in (a, b] and check
   that there are exactly as many as the counts say; a slice that comes back short is solved
   again with spare Lanczos vectors, then split, so no mode is missed silently.

Pieces of at most :data:`DENSE_DOFS` DOFs go to the dense ``scipy.linalg.eigh`` (as fast
or faster there, measured in ``benchmarks/bench_track_reduction.py``; it is also the reference
the sparse path is tested against). Every mode is sign-fixed (its
largest-magnitude entry positive) so the basis is the same on every run.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import connected_components, reverse_cuthill_mckee

from .._blas import one_blas_thread
from ..errors import ModelError
from .track_mirror import Mirror

SLICE_MODES = 60
"""Most eigenvalues per spectrum slice: small slices keep each Lanczos run short (its cost grows
with the square of the Lanczos vectors kept)."""
DENSE_DOFS = 600
"""Pieces with at most this many DOFs are solved by the dense ``eigh``: one rail of ballasted
track at 1 kHz (half its spectrum wanted), one BLAS thread, CPU seconds dense / sliced: 0.03 /
0.06 at 310 DOFs, 0.14 / 0.14 at 610, 0.45 / 0.38 at 1012, 1.5 / 0.75 at 1510."""
RETRIES = 4
"""Attempts per slice (none, then 8 or more spare Lanczos vectors, doubled each time) before
it is split."""
NARROWING = 12
"""Most halvings of a slice whose eigenvalues all lie in one half (an isolated deck mode in
a wide gap) before it is solved."""
MAX_RESTARTS = 300
"""Implicit restarts of one Lanczos run before the attempt counts as failed."""


def dense_modes_below(stiffness, mass, limit: float) -> tuple[np.ndarray, np.ndarray]:
    """Eigenpairs λ ≤ ``limit`` of the pencil by the dense ``scipy.linalg.eigh`` (LAPACK
    ``dsygvx``): the reference of :func:`modes_below`."""
    k = stiffness.toarray() if sp.issparse(stiffness) else np.asarray(stiffness)
    m = mass.toarray() if sp.issparse(mass) else np.asarray(mass)
    try:
        return scipy.linalg.eigh(k, m, subset_by_value=(-np.inf, limit), driver="gvx")
    except np.linalg.LinAlgError as error:
        raise ModelError(f"track eigenproblem failed ({error}): is every part supported?") from None


class _Shift:
    """``K − σM = P L D Lᵀ Pᵀ`` for one shift σ: the solve ``(K − σM)⁻¹ x`` and the number of
    eigenvalues below σ (the negative entries of D)."""

    def __init__(self, stiffness: sp.csc_matrix, mass: sp.csc_matrix, sigma: float) -> None:
        self.sigma = sigma
        try:
            self.lu = spla.splu((stiffness - sigma * mass).tocsc(), permc_spec="MMD_AT_PLUS_A",
                                diag_pivot_thresh=0.0, options={"SymmetricMode": True})  # fmt: skip
        except RuntimeError as error:  # an exactly singular K − σM: σ is an eigenvalue
            raise _Singular from error
        if not np.array_equal(self.lu.perm_r, self.lu.perm_c):
            raise _Singular  # an off-diagonal pivot: the inertia is not read off U
        self.below = int(np.count_nonzero(self.lu.U.diagonal() < 0))


class _Singular(Exception):
    """K − σM has no LDLᵀ without off-diagonal pivots at this σ."""


def _shift(stiffness, mass, sigma: float, scale: float) -> _Shift:
    """The factorisation at σ, moved by a few ulps of ``scale`` if σ hits an eigenvalue."""
    for nudge in (0.0, 1e-9, -1e-9, 1e-7, -1e-7):
        try:
            return _Shift(stiffness, mass, sigma + nudge * scale)
        except _Singular:
            continue
    raise ModelError(f"track eigenproblem: K − σM cannot be factorised near σ = {sigma:.6g} s⁻²")


class _MassFactor:
    """``M = F Fᵀ`` with F = P L Pᵀ, L the banded Cholesky factor of M in reverse Cuthill–McKee
    order P (``scipy.linalg.cholesky_banded``, LAPACK dpbtrf)."""

    def __init__(self, mass: sp.csc_matrix) -> None:
        n = mass.shape[0]
        self.order = reverse_cuthill_mckee(sp.csr_matrix(mass), symmetric_mode=True)
        lower = sp.tril(sp.csr_matrix(mass)[self.order][:, self.order]).tocoo()
        band = np.zeros((int(np.max(lower.row - lower.col)) + 1, n))
        band[lower.row - lower.col, lower.col] = lower.data
        try:
            self.band = scipy.linalg.cholesky_banded(band, lower=True)
        except np.linalg.LinAlgError:
            raise ModelError("the track's mass matrix is not positive definite") from None
        offset, column = np.nonzero(self.band)
        factor = sp.csr_matrix((self.band[offset, column], (column + offset, column)),
                               shape=(n, n))  # fmt: skip
        back = np.empty(n, dtype=int)
        back[self.order] = np.arange(n)
        self.factor = factor[back][:, back].tocsr()
        self.transpose = self.factor.T.tocsr()

    def back_substitute(self, y: np.ndarray) -> np.ndarray:
        """F⁻ᵀ y (one banded triangular solve, LAPACK dtbtrs, for all columns)."""
        z, info = scipy.linalg.lapack.dtbtrs(self.band, y[self.order], uplo="L", trans="T")
        if info != 0:
            raise ModelError("the track's mass matrix is singular")
        out = np.empty_like(z)
        out[self.order] = z
        return out


def _slice_modes(stiffness, mass, factor: _MassFactor, a: _Shift, b: _Shift, scale: float,
                 start: np.ndarray):  # fmt: skip
    """The eigenpairs (λ, y) of C = F⁻¹KF⁻ᵀ in (a.σ, b.σ], or None if Lanczos did not return
    them all.

    The slice is first narrowed by bisection (at most :data:`NARROWING` halvings) while all its
    eigenvalues lie in one half, so that its middle σ sits among them; Lanczos about σ is then
    asked for exactly as many pairs as the slice holds, and with spare vectors (doubled on each
    retry) only if the nearest ones to σ were not all inside."""
    n, count = stiffness.shape[0], b.below - a.below
    centre = _shift(stiffness, mass, 0.5 * (a.sigma + b.sigma), scale)
    for _ in range(NARROWING):
        if centre.below == a.below:
            a = centre
        elif centre.below == b.below:
            b = centre
        else:
            break
        centre = _shift(stiffness, mass, 0.5 * (a.sigma + b.sigma), scale)
    solve, f, ft = centre.lu.solve, factor.factor, factor.transpose
    inverse = spla.LinearOperator((n, n), matvec=lambda y: ft @ solve(f @ y), dtype=float)
    pencil = spla.LinearOperator((n, n), matvec=lambda y: y, dtype=float)  # unused by mode 3
    spare = 0
    for _ in range(RETRIES):
        k = min(count + spare, n - 2)
        try:
            values, vectors = spla.eigsh(pencil, k=k, sigma=centre.sigma, which="LM",
                                         OPinv=inverse, v0=start, tol=0.0,
                                         maxiter=MAX_RESTARTS)  # fmt: skip
        except spla.ArpackNoConvergence:
            values, vectors = np.zeros(0), np.zeros((n, 0))
        inside = (values > a.sigma) & (values <= b.sigma)
        if np.count_nonzero(inside) == count:
            return values[inside], vectors[:, inside]
        spare = max(8, count // 2) if spare == 0 else 2 * spare
    return None


def _component_modes(stiffness, mass, limit: float, dense_dofs: int):
    """Eigenpairs λ ≤ ``limit`` of one piece: dense up to ``dense_dofs`` DOFs (and always for
    a piece too small for Lanczos to return a whole slice), else by spectrum slicing."""
    n = stiffness.shape[0]
    if n <= max(dense_dofs, 2 * SLICE_MODES):
        return dense_modes_below(stiffness, mass, limit)
    stiffness, mass = stiffness.tocsc(), mass.tocsc()
    low, high = _shift(stiffness, mass, 0.0, limit), _shift(stiffness, mass, limit, limit)
    if low.below:
        raise ModelError("the track has a rigid-body motion (an unsupported rail or sleeper) or a "
                         "negative stiffness")
    start = np.random.default_rng(0).standard_normal(n)  # the same Lanczos start every run
    factor = _MassFactor(mass)
    values, vectors, pending = [], [], [(low, high)]
    while pending:
        a, b = pending.pop()
        count = b.below - a.below
        if count == 0:
            continue
        found = (_slice_modes(stiffness, mass, factor, a, b, limit, start)
                 if count <= SLICE_MODES else None)  # fmt: skip
        if found is not None:
            values.append(found[0])
            vectors.append(found[1])
            continue
        if b.sigma - a.sigma <= 1e-12 * limit:
            raise ModelError(
                f"track eigenproblem: {count} eigenvalues in ({a.sigma:.9g}, {b.sigma:.9g}] s⁻² "
                "could not be resolved by shift-invert Lanczos"
            )
        middle = _shift(stiffness, mass, 0.5 * (a.sigma + b.sigma), limit)
        pending += [(a, middle), (middle, b)]
    if not values:
        return np.zeros(0), np.zeros((n, 0))
    return np.concatenate(values), factor.back_substitute(np.concatenate(vectors, axis=1))


def mode_count(stiffness, mass, limit: float, mirror: Mirror | None = None,
               antisymmetric: bool = True) -> int:  # fmt: skip
    """The number of eigenvalues λ ≤ ``limit`` (one LDLᵀ factorisation, Sylvester's law) of
    the pencil, or of the subspaces :func:`modes_below` solves with ``mirror`` and
    ``antisymmetric``."""
    halves = _halves(sp.csr_matrix(stiffness), sp.csr_matrix(mass), mirror, antisymmetric)
    return sum(_shift(k.tocsc(), m.tocsc(), limit, limit).below for _, k, m in halves)


def _halves(stiffness: sp.csr_matrix, mass: sp.csr_matrix, mirror: Mirror | None,
            antisymmetric: bool):  # fmt: skip
    """(B, Bᵀ K B, Bᵀ M B) of the mirror's symmetric and (with ``antisymmetric``)
    antisymmetric subspaces where it leaves K and M unchanged, else of all DOFs (B = I)."""
    n = stiffness.shape[0]
    bases = [sp.identity(n, format="csc")]
    if mirror is not None and mirror.leaves_unchanged(stiffness) and mirror.leaves_unchanged(mass):
        bases = [q for q in mirror.bases()[: 2 if antisymmetric else 1] if q.shape[1]]
    for basis in bases:
        yield basis, (basis.T @ stiffness @ basis).tocsr(), (basis.T @ mass @ basis).tocsr()


def _pieces(stiffness: sp.csr_matrix, mass: sp.csr_matrix, mirror: Mirror | None,
            antisymmetric: bool = True):  # fmt: skip
    """Independent sub-pencils (basis B, Bᵀ K B, Bᵀ M B) with orthonormal, disjoint columns B:
    the subspaces of :func:`_halves`, each split into connected components (step 1 of the
    module docstring)."""
    for basis, k, m in _halves(stiffness, mass, mirror, antisymmetric):
        n_parts, label = connected_components(abs(k) + abs(m), directed=False)
        for part in range(n_parts):
            dofs = np.flatnonzero(label == part)
            pick = np.ix_(dofs, dofs)
            yield basis[:, dofs], k[pick], m[pick]


def _fingerprint(k: sp.csr_matrix, m: sp.csr_matrix) -> bytes:
    """The exact content of a sub-pencil (CSR arrays, duplicates summed, indices sorted)."""
    parts = []
    for matrix in (k, m):
        matrix = matrix.copy()
        matrix.sum_duplicates()
        matrix.sort_indices()
        parts += [np.array(matrix.shape), matrix.indptr.astype(np.int64),
                  matrix.indices.astype(np.int64), matrix.data]  # fmt: skip
    return b"|".join(np.ascontiguousarray(p).tobytes() for p in parts)


def modes_below(stiffness, mass, limit: float, dense_dofs: int = DENSE_DOFS,
                mirror: Mirror | None = None, antisymmetric: bool = True):  # fmt: skip
    """Every eigenpair (λ, φ), λ ≤ ``limit``, of ``K φ = λ M φ`` (sparse, M positive definite):
    λ ascending, ``φᵀMφ = 1``, each φ with its largest-magnitude entry positive (module
    docstring; pieces of at most ``dense_dofs`` DOFs by the dense solver; ``mirror``: a
    symmetry of the pencil to split it by, used only where it holds). ``antisymmetric=False``
    leaves out the pairs of the mirror's antisymmetric subspace (where the mirror holds): the
    modes that loads on the mirror plane cannot excite."""
    stiffness, mass = sp.csr_matrix(stiffness), sp.csr_matrix(mass)
    solved: dict[bytes, tuple[np.ndarray, np.ndarray]] = {}
    values, vectors = [], []
    with one_blas_thread():  # thousands of small BLAS calls in the Lanczos steps (5–20× slower
        # with two threads on a loaded 2-core machine, benchmarks/bench_track_reduction.py)
        for basis, k, m in _pieces(stiffness, mass, mirror, antisymmetric):
            key = _fingerprint(k, m)
            if key not in solved:
                solved[key] = _component_modes(k, m, limit, dense_dofs)
            w, y = solved[key]
            values.append(w)
            vectors.append(basis @ y)
    values, vectors = np.concatenate(values), np.concatenate(vectors, axis=1)
    order = np.argsort(values, kind="stable")
    values, vectors = values[order], vectors[:, order]
    peak = vectors[np.argmax(np.abs(vectors), axis=0), np.arange(values.size)]
    return values, vectors * np.where(peak < 0, -1.0, 1.0)


__all__ = ["DENSE_DOFS", "SLICE_MODES", "dense_modes_below", "mode_count", "modes_below"]
