"""Plots of a coupled train and of its running behaviour: coupling forces, derailment quotients,
car-body accelerations with their Sperling index (``railvib.post.plotting`` style: one figure a
function, a run's Dataset in)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from ..channels import PLOT_CHANNELS, require
from .comfort import sperling_index
from .plotting import _legend_outside, run_title
from .safety import low_pass, sliding_mean


def coupling_forces(ds: xr.Dataset):
    """The longitudinal force of each coupling (kN, tension +) against time, and the part its
    buffers carry (compression, dashed)."""
    require(ds, PLOT_CHANNELS["coupling_forces"], "the coupling forces plot")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6), sharex=True, layout="constrained")
    elements = [str(e) for e in ds.element.values]
    for i, name in enumerate(str(c) for c in ds.coupling.values):
        colour = f"C{i % 10}"
        top.plot(ds.time, 1e-3 * ds.coupling_force.sel(coupling=name), color=colour, label=name)
        buffers = [e for e in elements if e.startswith(f"{name}.buffer")]
        hooks = [e for e in elements if e.startswith(f"{name}.draft_gear")]
        if buffers:
            bottom.plot(ds.time, 1e-3 * ds.element_force.sel(element=buffers).sum("element"),
                        color=colour, ls="--", label=f"{name} buffers")  # fmt: skip
        if hooks:
            bottom.plot(ds.time, 1e-3 * ds.element_force.sel(element=hooks).sum("element"),
                        color=colour, label=f"{name} draft gear")  # fmt: skip
    top.set(ylabel="coupling force (kN, tension +)", title="Couplings between the vehicles")
    bottom.set(xlabel="time (s)", ylabel="hook and buffers (kN)")
    for ax in (top, bottom):
        ax.axhline(0.0, color="0.3", lw=0.8)
        ax.grid(alpha=0.3)
    _legend_outside(top)
    _legend_outside(bottom, fontsize="x-small")
    fig.suptitle(run_title(ds))
    return fig


MANY_WHEELS = 8
"""Above this many wheels that steer, ``derailment_quotients`` draws each vehicle's leading
wheelset (the safety table has them all)."""


def derailment_quotients(ds: xr.Dataset):
    """Y/Q of every wheel of wheelsets that steer against the wheel's position: the 20 Hz
    signal (thin) and its 2 m sliding mean (EN 14363, ``railvib.post.safety``; thick); above
    :data:`MANY_WHEELS` wheels, each vehicle's leading wheelset."""
    require(ds, PLOT_CHANNELS["derailment_quotients"], "the derailment quotients plot")
    fig, ax = plt.subplots(figsize=(9, 4.5), layout="constrained")
    wheel = {str(n): i for i, n in enumerate(ds.wheel.values)}
    step = float(np.median(np.diff(ds.time.values)))
    links = [str(n) for n in ds.rail_link.values]
    title = "Derailment quotients: 20 Hz signal and 2 m sliding mean"
    if len(links) > MANY_WHEELS:  # a train: the leading wheelset of each vehicle
        leading = {}
        for link in links:
            leading.setdefault(link.split(".wheelset")[0], link.rsplit(".", 1)[0])
        links = [n for n in links if n.rsplit(".", 1)[0] in leading.values()]
        title += ", leading wheelsets"
    for i, link in enumerate(links):
        side = 1.0 if link.endswith("left") else -1.0
        q = ds.contact_force.values[:, wheel[link]]
        y = -side * ds.contact_force_lateral.sel(rail_link=link).values
        x = ds.wheel_position.values[:, wheel[link]]
        ratio = low_pass(y / np.where(q > 0, q, np.nan), step)
        mean = sliding_mean(ratio[:, None], x - x[0])[:, 0]
        label = link.removeprefix("vehicle[0].")
        ax.plot(x, ratio, color=f"C{i % 10}", lw=0.4, alpha=0.5)
        ax.plot(x[0] + np.arange(mean.size) * 0.5 + 1.0, mean, color=f"C{i % 10}", lw=1.4,
                label=label)  # fmt: skip
    ax.set(xlabel="wheel position along the track (m)", ylabel="Y/Q (outward +)", title=title)
    ax.grid(alpha=0.3)
    _legend_outside(ax, fontsize="x-small")
    fig.suptitle(run_title(ds))
    return fig


def car_body_comfort(ds: xr.Dataset):
    """Vertical and lateral accelerations of every car body with their Sperling index Wz
    (``railvib.post.comfort.sperling_index``) in the legend."""
    require(ds, PLOT_CHANNELS["car_body_comfort"], "the car body comfort plot")
    dofs = [str(d) for d in ds.vehicle_dof.values]
    directions = [(m, d) for m, d in (("bounce", "vertical"), ("lateral", "lateral"))
                  if any(x.endswith(f"body.{m}") for x in dofs)]  # fmt: skip
    fig, axes = plt.subplots(len(directions), 1, figsize=(9, 3 * len(directions) + 0.5),
                             sharex=True, squeeze=False, layout="constrained")  # fmt: skip
    for ax, (motion, direction) in zip(axes[:, 0], directions, strict=True):
        for i, dof in enumerate(x for x in dofs if x.endswith(f"body.{motion}")):
            a = ds.vehicle_acceleration.sel(vehicle_dof=dof)
            wz = sperling_index(a.values, 1.0 / float(np.median(np.diff(ds.time.values))),
                                direction)  # fmt: skip
            ax.plot(ds.time, a, lw=0.7, color=f"C{i % 10}",
                    label=f"{dof.split('.', 1)[0]}: Wz {wz:.2f}")  # fmt: skip
        ax.set(ylabel=f"{direction} (m/s²)", title=f"Car bodies, {direction}")
        ax.grid(alpha=0.3)
        _legend_outside(ax, fontsize="x-small")
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle(run_title(ds))
    return fig
