"""The front door: ``simulate(scenario) = record(integrate(assemble(scenario)))``."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from pathlib import Path

    import xarray as xr

    from .scenario import Scenario


def simulate(scenario: Scenario, path: str | Path | None = None) -> xr.Dataset:
    """Run a scenario and return its results as an ``xarray.Dataset`` (see railvib.results):
    the channels of ``output.channels`` (default: all) at every ``output.decimate``-th step.
    With ``path`` the results stream into that netCDF file as the run goes (memory does not
    grow with the run's length) and the Dataset is opened from it."""
    from .assembly import assemble
    from .results import record
    from .solvers import integrate

    output = scenario.output
    return record(integrate(assemble(scenario)), channels=output.channels,
                  decimate=output.decimate, path=path)  # fmt: skip
