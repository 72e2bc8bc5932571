"""``railvib._unmanaged.unmanaged``: the step kernel's contracts as views without reference
counts (issue 17).

Reference: the tuple it was given. Compiled, the views must read and write the caller's
memory (a write through a view is seen in the original array, exactly), keep the scalars,
and leave the arrays' lives to the caller (after many compiled calls the NumPy arrays are
intact and their Python reference counts unchanged). In Python it is the identity. Anything
but a named tuple of arrays and scalars is refused at compile time.
"""

from __future__ import annotations

import sys
from typing import NamedTuple

import numpy as np
import pytest

from railvib import _jit
from railvib._unmanaged import unmanaged


class Pair(NamedTuple):
    values: np.ndarray
    scale: float
    flag: bool
    counts: np.ndarray


def _compiled(function):
    import numba

    _jit.register()
    return numba.njit(function)


def scaled_sum(pair, out):
    views = unmanaged(pair)
    total = 0.0
    for i in range(views.values.size):
        views.values[i] *= views.scale
        total += views.values[i]
    out[0] = total + views.counts.sum() + (1.0 if views.flag else 0.0)


def test_views_read_and_write_the_callers_arrays():
    pair = Pair(np.arange(5.0), 2.0, True, np.array([3, 4]))
    refs = [sys.getrefcount(pair.values), sys.getrefcount(pair.counts)]
    out = np.zeros(1)
    run = _compiled(scaled_sum)
    for _ in range(1000):
        pair.values[:] = np.arange(5.0)
        run(pair, out)
    np.testing.assert_array_equal(pair.values, 2.0 * np.arange(5.0))
    assert out[0] == 2.0 * 10.0 + 7.0 + 1.0
    assert [sys.getrefcount(pair.values), sys.getrefcount(pair.counts)] == refs


def test_python_path_is_the_identity():
    pair = Pair(np.ones(2), 1.0, False, np.zeros(1, dtype=np.int64))
    assert unmanaged(pair) is pair


def test_refuses_what_it_cannot_view():
    import numba

    def of_array(a):
        return unmanaged(a)

    class Listed(NamedTuple):
        items: list

    def of_list(t):
        return unmanaged(t)

    with pytest.raises(numba.core.errors.TypingError, match="a named tuple"):
        _compiled(of_array)(np.ones(3))
    with pytest.raises(numba.core.errors.TypingError, match="arrays and scalars only"):
        _compiled(of_list)(Listed(numba.typed.List([1.0])))
