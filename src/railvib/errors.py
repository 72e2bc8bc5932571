"""Exceptions raised by railvib.

``ModelError`` is bad input (raised before any solving starts, listing every problem found);
``NumericalError`` is numerical trouble during a run (with the time, step and DOF where it
happened). Both derive from :class:`RailvibError`, so a caller can catch everything railvib
raises on purpose with one ``except``.
"""

from __future__ import annotations

from functools import partial


class RailvibError(Exception):
    """Base class of all errors raised on purpose by railvib."""


class ModelError(RailvibError, ValueError):
    """Invalid input: each entry of ``problems`` names the field, the value with its unit,
    why it is wrong and what would be valid."""

    def __init__(self, problems: list[str] | str, *, title: str = "invalid input") -> None:
        self.problems = [problems] if isinstance(problems, str) else list(problems)
        self.title = title
        lines = "\n".join(f"  - {p}" for p in self.problems)
        super().__init__(f"{title}:\n{lines}")

    def __reduce__(self):
        """Rebuilt from its problems and title (a process pool or Dask worker sends it back)."""
        return partial(type(self), title=self.title), (self.problems,)


class FieldProblems(ModelError):
    """What a model's own validator finds wrong, each problem as ``(path, text)``: ``path``
    relative to that model ("" for the model as a whole). Validation puts the enclosing
    model's path in front, so each problem names its full field path on a line of its own."""

    def __init__(self, problems: list[tuple[str, str]]) -> None:
        self.fields = list(problems)
        super().__init__([f"{path}: {text}" if path else text for path, text in self.fields])

    def __reduce__(self):
        return type(self), (self.fields,)


class NumericalError(RailvibError, RuntimeError):
    """Numerical failure during time integration (non-finite state, divergence)."""

    def __init__(self, message: str, *, time: float, step: int, dof: str | None = None) -> None:
        self.message = message
        self.time = time
        self.step = step
        self.dof = dof
        where = f"at t = {time:.6g} s (step {step}" + (f", DOF {dof})" if dof else ")")
        super().__init__(f"{message} {where}")

    def __reduce__(self):
        """Rebuilt with its time, step and DOF (a process pool or Dask worker sends it back:
        without this the pool cannot unpickle it and breaks)."""
        return partial(type(self), time=self.time, step=self.step, dof=self.dof), (self.message,)


class RailvibWarning(UserWarning):
    """Something the user should know that does not stop the run (e.g. a slower path taken)."""
