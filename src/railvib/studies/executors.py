"""Executors: the same map over cases, run serially, on a process pool or on a Dask cluster.

``map_cases`` keeps the order of its items (sweeps). ``map_completed`` yields each item with
its result as it completes, in any order (studies key their results by content, so the order
cannot matter): ``serial``; ``threads`` (sweeps only: :class:`concurrent.futures.
ThreadPoolExecutor`, which pays where the work releases the GIL, as the batched coupled-sweep
kernel does); ``process`` (:class:`concurrent.futures.ProcessPoolExecutor`);
``dask`` (``distributed``: the scheduler at ``scheduler``, e.g. ``tcp://host:8786`` or one
started by ``dask-jobqueue``, or else a :class:`distributed.LocalCluster` of ``workers``
single-threaded worker processes). A task that raises, or whose worker dies past Dask's
retries (``distributed.scheduler.allowed-failures``), yields the exception as its result.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor, as_completed
from contextlib import contextmanager
from typing import Literal, TypeVar

from ..errors import ModelError

T = TypeVar("T")
R = TypeVar("R")
ExecutorName = Literal["serial", "threads", "process"]
SweepExecutor = Literal["auto", "serial", "threads", "process"]
StudyExecutor = Literal["serial", "process", "dask"]
EXECUTORS = ("serial", "process", "dask")


def check_executor(executor: str) -> None:
    """ModelError unless ``executor`` is one a sweep knows (:func:`map_cases`'s, or ``auto``:
    :func:`railvib.studies.sweep`)."""
    if executor not in ("auto", "serial", "threads", "process"):
        raise ModelError(f"executor = {executor!r} is not known; use 'auto', 'serial', "
                         "'threads' or 'process'")  # fmt: skip


def map_cases(
    func: Callable[[T], R], items: Iterable[T], executor: ExecutorName = "serial",
    workers: int | None = None,
) -> Iterator[R]:  # fmt: skip
    """``func`` over ``items`` in order; ``threads`` and ``process`` use a pool of ``workers``
    threads or processes."""
    if executor == "serial":
        yield from map(func, items)
    elif executor == "threads":
        with ThreadPoolExecutor(max_workers=workers) as pool:
            yield from pool.map(func, items)
    elif executor == "process":
        with ProcessPoolExecutor(max_workers=workers) as pool:
            yield from pool.map(func, items)
    else:
        check_executor(executor)


@contextmanager
def dask_client(scheduler: str | None = None, workers: int | None = None):
    """A ``distributed.Client`` of the scheduler at ``scheduler``, or of a LocalCluster of
    ``workers`` single-threaded processes (closed on exit)."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise ModelError("executor = 'dask' needs the distributed package: pip install "
                         "'railvib[study]'") from None  # fmt: skip
    if scheduler is not None:
        with Client(scheduler) as client:
            yield client
        return
    with (LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                       processes=True, dashboard_address=None) as cluster,
          Client(cluster) as client):  # fmt: skip
        yield client


def map_completed(
    func: Callable[[T], R], items: Iterable[T], executor: StudyExecutor = "serial",
    workers: int | None = None, scheduler: str | None = None,
) -> Iterator[tuple[T, R | BaseException]]:  # fmt: skip
    """(item, ``func(item)``) as each completes; an exception raised by the task (or a lost
    worker) is yielded in place of the result."""
    items = list(items)
    if executor not in EXECUTORS:
        raise ModelError(f"executor = {executor!r} is not known; use one of "
                         f"{', '.join(EXECUTORS)}")  # fmt: skip
    if scheduler is not None and executor != "dask":
        raise ModelError(f"a scheduler address ({scheduler}) needs executor = 'dask'")
    if executor == "serial":
        for item in items:
            try:
                yield item, func(item)
            except Exception as error:  # noqa: BLE001 - reported as the task's result
                yield item, error
    elif executor == "process":
        with ProcessPoolExecutor(max_workers=workers) as pool:
            futures = {pool.submit(func, item): item for item in items}
            for future in as_completed(futures):
                yield futures[future], future.exception() or future.result()
    else:
        from distributed import as_completed as dask_completed

        with dask_client(scheduler, workers) as client:
            futures = client.map(func, items, pure=False)
            owner = {future.key: item for future, item in zip(futures, items, strict=True)}
            for future in dask_completed(futures):
                error = future.exception()
                yield owner[future.key], error if error is not None else future.result()
                future.release()
