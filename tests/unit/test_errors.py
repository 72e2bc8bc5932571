"""railvib's exceptions survive pickling, so that a case that fails in a process-pool or Dask
worker comes back as itself (with its problems, or its time, step and DOF). Before
``__reduce__``, a NumericalError could not be unpickled at all: the pool broke
(BrokenProcessPool, "terminated abruptly") and every pending case was lost; a ModelError came
back with its message nested under "invalid input"."""

from __future__ import annotations

import pickle

import pytest

from railvib.errors import FieldProblems, ModelError, NumericalError
from railvib.studies.executors import map_cases

ERRORS = [
    ModelError(["train[0].mass: must be > 0 kg (got -1)", "speed: required"],
               title="invalid Scenario"),  # fmt: skip
    ModelError("one problem"),
    FieldProblems([("flexible_length", "3 m is shorter than 10.4 m"), ("", "as a whole")]),
    NumericalError("non-finite state", time=0.25, step=500, dof="vehicle[0].body.bounce"),
    NumericalError("static equilibrium did not converge", time=0.0, step=0),
]


@pytest.mark.parametrize("error", ERRORS, ids=lambda e: type(e).__name__)
def test_an_error_pickles_to_itself(error):
    again = pickle.loads(pickle.dumps(error))  # noqa: S301 (our own bytes)
    assert type(again) is type(error)
    assert str(again) == str(error) and vars(again) == vars(error)


def _raise(index: int) -> int:
    if index:
        raise ERRORS[index - 1]
    return index


def test_a_process_pool_sends_each_error_back():
    assert list(map_cases(_raise, [0], "process", workers=1)) == [0]
    for index, error in enumerate(ERRORS, start=1):
        with pytest.raises(type(error)) as caught:
            list(map_cases(_raise, [index], "process", workers=1))
        assert str(caught.value) == str(error)
