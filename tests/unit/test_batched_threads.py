"""Batched moving-force sweeps on threads give the same bits as serial ones.

Every speed is advanced alone, from rest, by the same compiled kernel (released from the GIL:
``nogil``), whichever chunk of speeds a thread takes, so the summaries of any number of
threads and any chunking must be identical (``xarray.testing.assert_identical``, no
tolerance), for the in-kernel sine forcing and for the numpy forcing, within one case
(``threads``) and over the cases of a sweep (``executor="threads"``, and the default
``"auto"``).
"""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from conftest import scenario
from railvib.studies import batched_speed_summary, sweep
from railvib.studies.batched import speed_chunks

BRIDGE = {"type": "simply_supported_beam", "span": 20.0, "bending_stiffness": 8e9,
          "mass_per_length": 15e3, "damping_ratio": 0.01, "modes": 3}  # fmt: skip
TRAIN = [{"type": "moving_force", "load": 170e3, "position": d} for d in (0.0, 2.5, 18.0, 20.5)]
SPEEDS = [30.0, 41.0, 55.0, 62.5, 77.0, 90.0, 104.0]


def moving_forces():
    return scenario(TRAIN, 50.0, bridge=BRIDGE, solver={"after_exit": 0.3})


@pytest.mark.parametrize("closed_form", [True, False])
def test_any_number_of_threads_gives_identical_results(closed_form):
    model = moving_forces()
    serial = batched_speed_summary(model, SPEEDS, closed_form=closed_form)
    for threads in (2, 3, 8):
        threaded = batched_speed_summary(model, SPEEDS, closed_form=closed_form,
                                         threads=threads)  # fmt: skip
        xr.testing.assert_identical(serial, threaded)


@pytest.mark.parametrize("executor", ["auto", "threads"])
def test_sweep_on_threads_equals_serial_over_cases_and_over_speeds(executor):
    """The default ``auto`` (the speeds of each case on threads) and ``threads`` (also over
    the cases) against ``serial``."""
    model = moving_forces()
    vary = {"speed": SPEEDS, "bridge.damping_ratio": [0.01, 0.03]}
    xr.testing.assert_identical(sweep(model, vary, executor="serial"),
                                sweep(model, vary, executor=executor, workers=2))  # fmt: skip
    one_case = {"speed": SPEEDS}  # one case: its speeds in chunks on the threads
    xr.testing.assert_identical(sweep(model, one_case, executor="serial"),
                                sweep(model, one_case, executor=executor, workers=2))  # fmt: skip


@pytest.mark.parametrize("count", [1, 2, 5, 7, 50])
def test_speed_chunks_take_every_speed_once_longest_first(count):
    lengths = np.array([40, 10, 30, 30, 20, 50, 10])
    chunks = speed_chunks(lengths, count)
    assert len(chunks) == min(count, lengths.size)
    flat = np.concatenate(chunks)
    np.testing.assert_array_equal(np.sort(flat), np.arange(lengths.size))
    assert np.all(np.diff(lengths[flat]) <= 0)
