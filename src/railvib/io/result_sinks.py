"""Where :func:`railvib.record` puts a run's samples as they stream: preallocated arrays
(:class:`MemorySink`) or a netCDF-4 file written in chunks along ``time``
(:class:`FileSink`, h5netcdf, the same format as :func:`railvib.io.write_results`).

Both start from a *layout*: the result's variables as ``{name: (dims, values, attrs)}``, the
time-dependent ones (first dimension ``time``) holding the first recorded samples (their
dtype and trailing shape), its coordinates but ``time`` likewise, and the times to be
recorded. The run then writes its samples in time order (:meth:`write`); :meth:`finish` sets
the global attributes and returns the Dataset (for a file, opened lazily from it: the samples
stay on disk).
"""

from __future__ import annotations

import contextlib
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .results_files import netcdf_ready

if TYPE_CHECKING:
    import xarray as xr

BUFFER_BYTES = 16 * 2**20
"""Bytes of samples a file sink gathers before writing them (one chunk of every variable)."""
BUFFER_SAMPLES = 4096
"""Samples a file sink gathers at most (the chunk length along time)."""


def _timed(data: dict[str, tuple]) -> list[str]:
    """The variables of a layout whose first dimension is ``time``."""
    return [name for name, v in data.items() if v[0][:1] == ("time",)]


def _dataset(data: dict[str, tuple], coords: dict[str, tuple], times: np.ndarray,
             length: int | None = None) -> xr.Dataset:  # fmt: skip
    """The Dataset of a layout with ``times`` and its time-dependent variables' first
    ``length`` samples (all the layout holds without ``length``)."""
    import xarray as xr

    cut = slice(None) if length is None else slice(0, length)
    data = {name: (v[0], v[1][cut], *v[2:]) if v[0][:1] == ("time",) else v
            for name, v in data.items()}  # fmt: skip
    return xr.Dataset(data, coords=coords | {"time": ("time", times[cut], {"units": "s"})})


class MemorySink:
    """The result as a Dataset of full-length arrays made once and filled in place."""

    def __init__(self, data: dict[str, tuple], coords: dict[str, tuple],
                 times: np.ndarray) -> None:  # fmt: skip
        self.timed = _timed(data)
        self.arrays = {}
        for name in self.timed:
            first = np.asarray(data[name][1])
            self.arrays[name] = np.empty((times.size,) + first.shape[1:], dtype=first.dtype)
        full = {name: (v[0], self.arrays[name], *v[2:]) if name in self.arrays else v
                for name, v in data.items()}  # fmt: skip
        self.dataset = _dataset(full, coords, times)

    def write(self, start: int, rows: dict[str, np.ndarray]) -> None:
        """Samples ``start …`` of every time-dependent variable (the times are known)."""
        for name, values in rows.items():
            if name in self.arrays:
                self.arrays[name][start : start + len(values)] = values

    def finish(self, attrs: dict) -> xr.Dataset:
        self.dataset.attrs = attrs
        return self.dataset

    def abort(self) -> None:
        self.arrays = {}


class FileSink:
    """The result as a netCDF-4 file: xarray writes the layout (no samples, time
    unlimited, chunked along time); the samples go in chunk by chunk through h5netcdf,
    encoded by xarray's CF encoder (booleans as int8 …). A failed run leaves no file."""

    def __init__(self, path: str | Path, data: dict[str, tuple], coords: dict[str, tuple],
                 times: np.ndarray) -> None:  # fmt: skip
        import h5netcdf

        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        layout = _dataset(data, coords, times, length=0)  # no samples
        variables = layout.variables
        self.timed = timed = [n for n, v in variables.items() if v.dims[:1] == ("time",)]
        n_time = times.size
        row_bytes = sum(variables[n].dtype.itemsize * int(np.prod(variables[n].shape[1:]))
                        for n in timed)  # fmt: skip
        self.rows = int(max(1, min(n_time, BUFFER_SAMPLES, BUFFER_BYTES // max(row_bytes, 1))))
        encoding = {n: {"chunksizes": (self.rows, *(max(1, d) for d in variables[n].shape[1:]))}
                    for n in timed}  # fmt: skip
        netcdf_ready(layout).to_netcdf(self.path, engine="h5netcdf", unlimited_dims=["time"],
                                       encoding=encoding)  # fmt: skip
        self.file = h5netcdf.File(self.path, "a")
        self.file.resize_dimension("time", n_time)
        self.dims = {n: variables[n].dims for n in timed}
        self.buffer = {n: np.empty((self.rows,) + variables[n].shape[1:], variables[n].dtype)
                       for n in timed}  # fmt: skip
        self.start, self.held = 0, 0  # first sample in the buffer, samples held

    def write(self, start: int, rows: dict[str, np.ndarray]) -> None:
        """Samples ``start …`` (the next ones) of every time-dependent variable."""
        count = len(rows["time"])
        done = 0
        while done < count:
            take = min(count - done, self.rows - self.held)
            for name, values in rows.items():
                self.buffer[name][self.held : self.held + take] = values[done : done + take]
            self.held += take
            done += take
            if self.held == self.rows:
                self._flush()

    def _flush(self) -> None:
        import xarray as xr

        if not self.held:
            return
        part = slice(self.start, self.start + self.held)
        for name, values in self.buffer.items():
            encoded = xr.conventions.encode_cf_variable(
                xr.Variable(self.dims[name], values[: self.held]))
            self.file.variables[name][part] = encoded.values
        self.start += self.held
        self.held = 0

    def finish(self, attrs: dict) -> xr.Dataset:
        import xarray as xr

        self._flush()
        for key, value in attrs.items():
            self.file.attrs[key] = value
        self.file.close()
        return xr.open_dataset(self.path, engine="h5netcdf")

    def abort(self) -> None:
        with contextlib.suppress(Exception):
            self.file.close()
        self.path.unlink(missing_ok=True)
