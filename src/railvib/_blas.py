"""One BLAS thread while railvib runs its many small matrix products (process-wide).

The recorder's per-block products (vehicle matrices of a few dozen DOFs against a block of
samples, modes against a few stations) and the track reduction's Lanczos steps are small: a
second BLAS thread only waits for the first, and on a machine whose cores are busy (other
jobs, a process pool of runs) waiting for a descheduled partner thread makes them 2–20×
slower (measured: the 4-car train–track–bridge recording 1.7 s with one thread against 3.7 s
with two on a loaded 2-core machine; docs/performance.md). OpenBLAS's thread count is a
property of the process, so :func:`one_blas_thread` counts the threads inside it: the first
to enter sets one thread, the last to leave restores what was set before.
"""

from __future__ import annotations

import threading
from collections.abc import Iterator
from contextlib import contextmanager
from functools import cache

_lock = threading.Lock()
_inside = 0
_limit = None


@cache
def _controller():
    """The BLAS libraries loaded (threadpoolctl's controller: found once, ~1 ms)."""
    from threadpoolctl import ThreadpoolController

    return ThreadpoolController()


@contextmanager
def one_blas_thread() -> Iterator[None]:
    """BLAS on one thread inside the block, or the call of a function it decorates
    (re-entrant, and safe across threads)."""
    global _inside, _limit
    with _lock:
        if _inside == 0:
            _limit = _controller().limit(limits=1, user_api="blas")
        _inside += 1
    try:
        yield
    finally:
        with _lock:
            _inside -= 1
            if _inside == 0:
                _limit.restore_original_limits()
                _limit = None
