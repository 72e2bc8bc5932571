"""Mirror symmetry of a two-rail track: the left and right rails swapped (docs/theory/track.md,
"Reduction to modes").

Two identical rails on identical supports, over a deck each of whose modes is either symmetric
(φ_j(x, −y) = φ_j(x, y): bending) or antisymmetric (φ_j(x, −y) = −φ_j(x, y): torsion), form a
pencil that a signed permutation S leaves unchanged: ``S K Sᵀ = K``, ``S M Sᵀ = M``, where S
swaps every left DOF with its right partner and multiplies a deck coordinate by its parity
s_j = ±1. The eigenvectors then split exactly into the symmetric subspace (``S φ = φ``) and
the antisymmetric one (``S φ = −φ``), spanned by the orthonormal columns

    symmetric:      (e_i + e_j)/√2 for each pair (i, j),   e_d for a deck mode with s_d = +1,
    antisymmetric:  (e_i − e_j)/√2 for each pair (i, j),   e_d for a deck mode with s_d = −1,

and with ``Q = [Q₊ Q₋]`` orthogonal, ``QᵀKQ`` and ``QᵀMQ`` are block diagonal: two pencils of
half the size whose eigenpairs (y, λ) give those of the whole as (Q₊y, λ) and (Q₋y, λ)
(Parlett, *The Symmetric Eigenvalue Problem*, 1998, §1.3, invariant subspaces; the
symmetry-adapted bases of group theory, Bossavit 1986). The decomposition is used only after
``S K Sᵀ = K`` and ``S M Sᵀ = M`` are checked entry by entry to
:data:`SYMMETRY_TOLERANCE` of ``√(K_ii K_jj)``, so an asymmetric layout (a deck mode of mixed
parity, supports that differ by rail) is simply solved whole.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

SYMMETRY_TOLERANCE = 1e-12
"""Largest |S A Sᵀ − A|_ij / √(A_ii A_jj) for a mirror to be used (round-off of the sums that
cancel in a mixed-parity deck block)."""


@dataclass(frozen=True)
class Mirror:
    """A signed permutation of the DOFs: DOF i maps to ``partner[i]`` times ``sign[i]``
    (sign ±1 where ``partner[i] == i``, a deck coordinate; 1 for the DOFs of a pair)."""

    partner: np.ndarray
    sign: np.ndarray

    def matrix(self) -> sp.csr_matrix:
        """S with ``(S u)[partner[i]] = sign[i] u[i]``."""
        n = self.partner.size
        return sp.csr_matrix((self.sign, (self.partner, np.arange(n))), shape=(n, n))

    def leaves_unchanged(self, matrix) -> bool:
        """Whether ``S A Sᵀ = A`` to :data:`SYMMETRY_TOLERANCE` (relative to √(A_ii A_jj))."""
        a = sp.csr_matrix(matrix)
        s = self.matrix()
        difference = sp.coo_matrix(s @ a @ s.T - a)
        scale = np.sqrt(np.abs(a.diagonal()))
        bound = SYMMETRY_TOLERANCE * scale[difference.row] * scale[difference.col]
        return bool(np.all(np.abs(difference.data) <= bound))

    def bases(self) -> tuple[sp.csc_matrix, sp.csc_matrix]:
        """(Q₊, Q₋): orthonormal bases of the symmetric and antisymmetric subspaces, one column
        per pair (ordered by its first DOF) and per deck coordinate of that parity."""
        n = self.partner.size
        index = np.arange(n)
        first = np.flatnonzero(self.partner > index)
        own = np.flatnonzero(self.partner == index)
        h = np.sqrt(0.5)

        def basis(parity: float) -> sp.csc_matrix:
            alone = own[self.sign[own] == parity]
            columns = np.concatenate([first, alone])
            order = np.argsort(columns, kind="stable")
            k = np.empty(columns.size, dtype=int)
            k[order] = np.arange(columns.size)
            pairs = k[: first.size]
            rows = np.concatenate([first, self.partner[first], alone])
            cols = np.concatenate([pairs, pairs, k[first.size :]])
            data = np.concatenate([np.full(first.size, h), np.full(first.size, parity * h),
                                   np.ones(alone.size)])  # fmt: skip
            return sp.csc_matrix((data, (rows, cols)), shape=(n, columns.size))

        return basis(1.0), basis(-1.0)


__all__ = ["SYMMETRY_TOLERANCE", "Mirror"]
