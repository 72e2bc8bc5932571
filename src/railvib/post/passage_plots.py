"""Plots along the deck or the rail over time: deflection lines and surfaces, the x–t map of
the deck, the passage animation, mode shapes. Drawn through :mod:`railvib.post.plotting`'s
matplotlib (set up there, headless); each function returns a Figure."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from ..channels import require
from .plotting import _legend_outside, plt, run_title


def _rail_deflection(ds: xr.Dataset, variable: str) -> xr.DataArray:
    """−``variable`` in mm (deflection, downward positive) over (time, rail_station)."""
    if variable not in ds:
        raise KeyError(f"{variable!r} is not in the dataset (a run with a track records it)")
    return -1e3 * ds[variable]


def rail_deflection_along_track(ds: xr.Dataset, times, *, variable: str = "rail_displacement"):
    """Rail deflection (mm, down positive) along the rail stations at the recorded instants
    nearest ``times`` (s), one line each."""
    deflection = _rail_deflection(ds, variable)
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for t in np.atleast_1d(times):
        line = deflection.sel(time=t, method="nearest")
        ax.plot(ds.rail_station, line, label=f"t = {float(line.time):.3f} s")
    ax.set(xlabel="x along the track (m)", ylabel="rail deflection (mm, down positive)",
           title="Rail deflection along the track")  # fmt: skip
    ax.legend(fontsize="small")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def rail_deflection_surface(ds: xr.Dataset, *, variable: str = "rail_displacement",
                            max_times: int = 400):  # fmt: skip
    """Rail deflection (mm, down positive) as a surface over x (rail stations) and time, at
    most ``max_times`` instants (evenly thinned)."""
    deflection = _rail_deflection(ds, variable)
    stride = max(1, int(np.ceil(deflection.sizes["time"] / max_times)))
    deflection = deflection.isel(time=slice(None, None, stride))
    x, t = np.meshgrid(ds.rail_station.values, deflection.time.values)
    fig = plt.figure(figsize=(7, 5))
    ax = fig.add_subplot(projection="3d")
    ax.plot_surface(x, t, deflection.transpose("time", "rail_station").values, cmap="viridis",
                    linewidth=0, antialiased=False)  # fmt: skip
    ax.set(xlabel="x (m)", ylabel="time (s)", zlabel="deflection (mm)",
           title="Rail deflection w(x, t)")  # fmt: skip
    fig.tight_layout()
    return fig


# --- pictures of a passage: x–t map, animation, mode shapes (issue 16) ----------------------


MODAL = {"bridge_displacement": "bridge_modal_displacement",
         "bridge_acceleration": "bridge_modal_acceleration"}


def deck_profile(ds: xr.Dataset, variable: str = "bridge_displacement") -> xr.DataArray:
    """``variable`` (``bridge_displacement`` or ``bridge_acceleration``) over (time, x along
    the deck). Where the run recorded its modal coordinates and the mode shapes on a fine grid
    (``bridge_modal_displacement`` / ``bridge_modal_acceleration`` and ``deck_shape``), the
    deck between the stations is w(x, t) = Σ_j φ_j(x) q_j(t) on that grid, which contains the
    stations (there it is the recorded value); otherwise (older results, other channels) the
    recorded stations."""
    if not ds.sizes.get("station"):
        raise KeyError("the run recorded no deck stations (output.stations)")
    modal = MODAL.get(variable)
    if not (modal in ds and "deck_shape" in ds):
        require(ds, [variable], "the deck profile")
    if modal in ds and "deck_shape" in ds:
        field = xr.dot(ds[modal], ds.deck_shape, dim="mode").rename(deck_x="x")
        field.attrs = dict(ds[variable].attrs) if variable in ds else {}
        return field.transpose("time", "x")
    field = ds[variable].transpose("time", "station")
    return xr.DataArray(field.values, coords={"time": ds.time, "x": ds.station.values},
                        dims=("time", "x"), attrs=dict(field.attrs))  # fmt: skip


def _thinned(ds: xr.Dataset, count: int) -> np.ndarray:
    """Indices of at most ``count`` evenly spaced recorded instants."""
    return np.unique(np.linspace(0, ds.sizes["time"] - 1, max(2, count)).round().astype(int))


def deck_response_map(ds: xr.Dataset, *, variable: str = "bridge_displacement",
                      max_times: int = 600):  # fmt: skip
    """x–t map of the deck response (``bridge_displacement`` as deflection in mm, down
    positive, or ``bridge_acceleration`` in m/s²) along the deck (:func:`deck_profile`: a fine
    grid from the modal coordinates where recorded, else the stations), with the axles' paths
    x_k(t) drawn over it."""
    require(ds, ["wheel_position"], "the deck response map")
    field = deck_profile(ds, variable)
    scale, label = ((-1e3, "deflection (mm, down positive)") if variable == "bridge_displacement"
                    else (1.0, f"{variable} ({ds[variable].attrs.get('units', '')})"))  # fmt: skip
    keep = _thinned(ds, max_times)
    values = scale * field.isel(time=keep)
    fig, ax = plt.subplots(figsize=(8, 4.5), layout="constrained")
    limit = float(np.nanmax(np.abs(values))) or 1.0
    mesh = ax.pcolormesh(field.x.values, values.time.values, values.values, shading="nearest",
                         cmap="RdBu_r", vmin=-limit, vmax=limit)  # fmt: skip
    fig.colorbar(mesh, ax=ax, label=label)
    positions = ds.wheel_position.isel(time=keep)
    x0, x1 = float(field.x.min()), float(field.x.max())
    for wheel in ds.wheel.values:
        ax.plot(positions.sel(wheel=wheel), positions.time, color="k", lw=0.6, alpha=0.6)
    grid = "modal coordinates × mode shapes" if "deck_shape" in ds else "recorded stations"
    ax.set(xlim=(x0 - 0.5, x1 + 0.5), ylim=(float(values.time[0]), float(values.time[-1])),
           xlabel=f"x along the deck (m), {grid}", ylabel="time (s)",
           title=f"{variable} over x and t (lines: axles)")  # fmt: skip
    fig.suptitle(run_title(ds))
    return fig


def _passage_axes(ds: xr.Dataset):
    """(x, deflection over (time, x) in mm, ylabel) of the deck, or of the rail with a track."""
    if "rail_displacement" in ds and ds.sizes.get("rail_station", 0) >= 2:
        return (ds.rail_station.values, _rail_deflection(ds, "rail_displacement")
                .transpose("time", "rail_station").values, "rail deflection (mm, down positive)")
    if ds.sizes.get("station", 0) < 2:
        raise KeyError("an animation needs at least two recorded stations along the deck "
                       "(output.stations) or the rail (output.rail_stations)")
    deflection = -1e3 * deck_profile(ds)
    return deflection.x.values, deflection.values, "deck deflection (mm, down positive)"


def passage_animation(ds: xr.Dataset, *, frames: int = 60):
    """A matplotlib ``FuncAnimation`` of the passage: the deck deflection along the deck
    (:func:`deck_profile`; the rail's along the rail stations for a run with a track and two or
    more rail stations) with the axles as markers on the line, ``frames`` instants evenly
    spread over the run. Fewer than two stations raise ``KeyError``."""
    from matplotlib.animation import FuncAnimation

    require(ds, ["wheel_position"], "the passage animation")
    x, deflection, ylabel = _passage_axes(ds)
    keep = _thinned(ds, frames)
    times = ds.time.values[keep]
    positions = ds.wheel_position.values[keep]
    fig, ax = plt.subplots(figsize=(8, 3.5))  # fixed layout: re-laid out frames are slow
    limit = float(np.nanmax(np.abs(deflection))) or 1.0
    (line,) = ax.plot(x, deflection[keep[0]], "o-" if x.size < 12 else "-", color="C0")
    (axles,) = ax.plot([], [], "v", color="C3", markersize=8, label="axles")
    ax.set(xlim=(float(x.min()), float(x.max())), ylim=(1.15 * limit, -0.25 * limit),
           xlabel="x (m)", ylabel=ylabel)  # fmt: skip
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize="small")
    title = ax.set_title("")
    fig.suptitle(run_title(ds))
    fig.tight_layout()

    def draw(k):
        line.set_ydata(deflection[keep[k]])
        on = (positions[k] >= x.min()) & (positions[k] <= x.max())
        axles.set_data(positions[k][on], np.interp(positions[k][on], x, deflection[keep[k]]))
        title.set_text(f"t = {times[k]:.3f} s")
        return line, axles, title

    return FuncAnimation(fig, draw, frames=len(keep), blit=False)


def save_passage_animation(ds: xr.Dataset, path: str | Path, *, frames: int = 60,
                           fps: int = 15) -> Path:  # fmt: skip
    """Write :func:`passage_animation` as a GIF (Pillow) or, for a ``.mp4`` path, an MP4
    (needs ffmpeg on the PATH; refused with a clear error otherwise)."""
    from matplotlib import animation

    path = Path(path)
    if path.suffix.lower() == ".mp4":
        if not animation.writers.is_available("ffmpeg"):
            raise OSError(f"{path}: writing MP4 needs ffmpeg, which is not installed; "
                          "use a .gif path")  # fmt: skip
        writer = animation.FFMpegWriter(fps=fps)
    elif path.suffix.lower() == ".gif":
        writer = animation.PillowWriter(fps=fps)
    else:
        raise OSError(f"{path}: an animation is written as .gif or .mp4")
    movie = passage_animation(ds, frames=frames)
    movie.save(path, writer=writer, dpi=80)
    plt.close(movie._fig)
    return path


def mode_shapes(bridge, *, modes: int = 4, points: int = 201):
    """The first ``modes`` mode shapes of a bridge model (``railvib.bridges``) along the deck,
    mass-normalised, labelled with frequency and kind (vertical, torsional, …); twisting decks
    also show the twist θ_j(x)."""
    basis = bridge.modal_basis()
    labels = list(bridge.mode_labels())
    count = min(modes, basis.n_modes)
    x = np.linspace(0.0, basis.length, points)
    shapes = basis.displacement_shapes(x)
    twist = basis.twist_shapes(x) if getattr(basis, "twist_shapes", None) else None
    rows = 1 if twist is None else 2
    fig, axes = plt.subplots(rows, 1, figsize=(8, 2.6 * rows + 0.6), sharex=True, squeeze=False,
                             layout="constrained")  # fmt: skip
    for j in range(count):
        label = f"mode {j + 1}: {basis.frequencies[j]:.4g} Hz, {labels[j]}"
        axes[0, 0].plot(x, shapes[:, j], label=label)
        if twist is not None:
            axes[1, 0].plot(x, twist[:, j], label=label)
    axes[0, 0].set(ylabel="φ_j(x) (kg^-0.5)", title=f"{bridge.type}: vertical displacement")
    if twist is not None:
        axes[1, 0].set(ylabel="θ_j(x) (rad kg^-0.5)", title="twist")
    axes[-1, 0].set_xlabel("x along the deck (m)")
    for ax in axes[:, 0]:
        ax.grid(alpha=0.3)
        ax.axhline(0, color="k", lw=0.5)
    _legend_outside(axes[0, 0])
    return fig
