"""Where :func:`railvib.record` puts a run's samples as they stream: preallocated arrays
(:class:`MemorySink`) or a netCDF-4 file written in chunks along ``time``
(:class:`FileSink`, h5netcdf, the same format as :func:`railvib.io.write_results`).

Both start from a *template*: a Dataset with every variable, coordinate and dimension of the
result, its time-dependent variables holding the first recorded samples. The run then writes
its samples in time order (:meth:`write`); :meth:`finish` sets the global attributes and returns
the Dataset (for a file, opened lazily from it: the samples stay on disk).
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


def _timed(template: xr.Dataset) -> list[str]:
    """Variables and coordinates of ``template`` whose first dimension is ``time``."""
    return [name for name, v in template.variables.items() if v.dims[:1] == ("time",)]


class MemorySink:
    """The result as arrays of the full length, filled in place."""

    def __init__(self, template: xr.Dataset, n_time: int) -> None:
        self.template, self.timed = template, _timed(template)
        self.arrays = {name: np.empty((n_time,) + template[name].shape[1:],
                                      dtype=template[name].dtype)
                       for name in self.timed}  # fmt: skip

    def write(self, start: int, rows: dict[str, np.ndarray]) -> None:
        """Samples ``start …`` of every time-dependent variable."""
        for name, values in rows.items():
            self.arrays[name][start : start + len(values)] = values

    def finish(self, attrs: dict) -> xr.Dataset:
        import xarray as xr

        def full(name: str, v: xr.Variable) -> tuple:
            return (v.dims, self.arrays.get(name, v.values), v.attrs)

        data = {name: full(name, v) for name, v in self.template.data_vars.items()}
        coords = {name: full(name, v.variable) for name, v in self.template.coords.items()}
        return xr.Dataset(data, coords=coords, attrs=attrs)

    def abort(self) -> None:
        self.arrays = {}


class FileSink:
    """The result as a netCDF-4 file: xarray writes the template's layout (no samples, time
    unlimited, chunked along time); the samples go in chunk by chunk through h5netcdf,
    encoded by xarray's CF encoder (booleans as int8 …). A failed run leaves no file."""

    def __init__(self, path: str | Path, template: xr.Dataset, n_time: int) -> None:
        import h5netcdf

        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.timed = timed = _timed(template)
        row_bytes = sum(template[n].dtype.itemsize * int(np.prod(template[n].shape[1:]))
                        for n in timed)  # fmt: skip
        self.rows = int(max(1, min(n_time, BUFFER_SAMPLES, BUFFER_BYTES // max(row_bytes, 1))))
        encoding = {n: {"chunksizes": (self.rows, *(max(1, d) for d in template[n].shape[1:]))}
                    for n in timed}  # fmt: skip
        layout = netcdf_ready(template.isel(time=slice(0, 0)))
        layout.to_netcdf(self.path, engine="h5netcdf", unlimited_dims=["time"],
                         encoding=encoding)  # fmt: skip
        self.file = h5netcdf.File(self.path, "a")
        self.file.resize_dimension("time", n_time)
        self.dims = {n: template[n].dims for n in timed}
        self.buffer = {n: np.empty((self.rows,) + template[n].shape[1:], template[n].dtype)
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
