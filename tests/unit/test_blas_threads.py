"""``railvib._blas.one_blas_thread``: one BLAS thread inside, the setting before restored by
the last to leave, nested or from several threads at once (OpenBLAS's count is a property of
the process). Reference: threadpoolctl's report of the loaded BLAS libraries."""

from __future__ import annotations

import threading

import pytest
from threadpoolctl import threadpool_info, threadpool_limits

from railvib._blas import one_blas_thread


def blas_threads() -> set[int]:
    return {lib["num_threads"] for lib in threadpool_info() if lib["user_api"] == "blas"}


@pytest.fixture
def two_threads():
    if not blas_threads():
        pytest.skip("no BLAS library reported by threadpoolctl")
    with threadpool_limits(limits=2, user_api="blas"):
        yield


def test_one_thread_inside_and_the_setting_restored(two_threads):
    assert blas_threads() == {2}
    with one_blas_thread():
        assert blas_threads() == {1}
        with one_blas_thread():
            assert blas_threads() == {1}
        assert blas_threads() == {1}  # the outer block is still inside
    assert blas_threads() == {2}


def test_a_thread_that_leaves_first_does_not_restore_the_setting(two_threads):
    """The main thread enters, a worker enters and leaves while it is inside: still one
    thread; the setting comes back when the main thread leaves. (Only the first to enter sets
    the count: OpenBLAS here ignores a count set from a worker thread after the main thread
    has set one, so the test sets it from the main thread.)"""
    entered, leave = threading.Event(), threading.Event()

    def work():
        with one_blas_thread():
            entered.set()
            leave.wait()

    with one_blas_thread():
        worker = threading.Thread(target=work)
        worker.start()
        entered.wait()
        leave.set()
        worker.join()
        assert blas_threads() == {1}
    assert blas_threads() == {2}


def test_as_a_decorator_each_call_is_inside(two_threads):
    @one_blas_thread()
    def threads_inside():
        return blas_threads()

    assert threads_inside() == {1} and threads_inside() == {1}
    assert blas_threads() == {2}
