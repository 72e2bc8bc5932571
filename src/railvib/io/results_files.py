"""Results files: netCDF-4 (h5netcdf engine) and CSV summaries. No pickle anywhere."""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import pandas as pd
    import xarray as xr

from ..errors import ModelError

CSV_FLOAT_FORMAT = "%.12g"  # the meaningful digits: 150, not 150.00000000000003


def check_output_dir(path: str | Path, option: str = "--out") -> Path:
    """Raise :class:`ModelError` unless ``path`` is, or can be made, a writable directory.

    Nothing is created; this runs before a simulation so that a typo in the output path does
    not lose the run (an existing file, a path under a file, a folder without write access).
    """
    path = Path(path)
    shown = f"{option} {str(path)!r}"
    if path.exists():
        if not path.is_dir():
            raise ModelError(f"{shown} is a file, not a directory; give a directory (it is "
                             "created if missing)", title="unusable output directory")  # fmt: skip
        if not os.access(path, os.W_OK | os.X_OK):
            raise ModelError(f"{shown}: the directory is not writable",
                             title="unusable output directory")  # fmt: skip
        return path
    parent = path.absolute().parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise ModelError(f"{shown} lies under {str(parent)!r}, which is a file, not a directory",
                         title="unusable output directory")  # fmt: skip
    if not os.access(parent, os.W_OK | os.X_OK):
        raise ModelError(f"{shown} cannot be created: {str(parent)!r} is not writable",
                         title="unusable output directory")  # fmt: skip
    return path


def write_table(frame: pd.DataFrame, path: str | Path) -> Path:
    """Write a table as CSV, floats with 12 significant digits (no round-off noise)."""
    path = Path(path)
    frame.to_csv(path, index=False, float_format=CSV_FLOAT_FORMAT)
    return path


def netcdf_ready(ds: xr.Dataset) -> xr.Dataset:
    """``ds`` with its string coordinates as text arrays (stored as variable-length text)."""
    out = ds.copy()
    for name in ("vehicle_dof", "wheel"):
        if name in out.coords:
            out = out.assign_coords({name: out[name].astype(str)})
    return out


def write_results(ds: xr.Dataset, path: str | Path) -> Path:
    """Write a results Dataset to netCDF (string coordinates stored as variable-length text).
    A run can stream into the file instead: ``railvib.simulate(scenario, path=...)``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    netcdf_ready(ds).to_netcdf(path, engine="h5netcdf")
    return path


def read_results(path: str | Path) -> xr.Dataset:
    import xarray as xr

    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return ds.load()
