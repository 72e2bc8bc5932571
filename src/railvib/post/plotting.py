"""Plots of results (the only module that imports matplotlib). Each function takes a Dataset
and returns a Figure; nothing here computes a metric."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

from ..channels import PLOT_CHANNELS, require  # noqa: E402
from .eurocode import DECK_ACCELERATION_LIMITS  # noqa: E402
from .metrics import deck_acceleration, deck_acceleration_cutoff, midspans  # noqa: E402

_CUTOFF_NOTE = "EN 1990 A2 cut-off"
_LIMIT_STYLES = {"ballasted": ("tab:red", "--"), "direct_fastening": ("tab:purple", "-.")}
TRANSLATIONS = ("bounce", "lateral", "longitudinal")
ROTATIONS = ("roll", "pitch", "yaw")


def _midspans(ds: xr.Dataset) -> list[tuple[str, float]]:
    """(label, x) of the midspan of every span: ``x = 12.5 m`` on a single span,
    ``span 1, x = 10 m`` … on several."""
    middles = midspans(ds)
    if len(middles) == 1:
        return [(f"x = {middles[0]:g} m", middles[0])]
    return [(f"span {k}, x = {x:g} m", x) for k, x in enumerate(middles, start=1)]


def _scenario(ds: xr.Dataset) -> dict:
    text = ds.attrs.get("scenario_json")
    return json.loads(text) if text else {}


def _catalogue_name(train: list[dict]) -> str | None:
    """The catalogue train whose axles (distances behind the first, loads) these moving
    forces are, or None."""
    if not train or any(v.get("type") != "moving_force" for v in train):
        return None
    from ..vehicles.catalogue import axle_loads, train_names

    x = np.array([float(v["position"]) for v in train])
    load = np.array([float(v["load"]) for v in train])
    for name in train_names():
        positions, loads = axle_loads(name)
        if (positions.size == x.size and np.allclose(x - x[0], positions, rtol=0, atol=1e-9)
                and np.allclose(load, loads, rtol=1e-12, atol=0)):  # fmt: skip
            return name
    return None


def train_label(ds: xr.Dataset) -> str:
    """The train of a run for titles: the ``train`` attr, else the catalogue name its moving
    forces match (``HSLM-A1``), else the first vehicle's type (``3 × coach_3d``,
    ``sprung_mass + 2 more``)."""
    if ds.attrs.get("train"):
        return str(ds.attrs["train"])
    train = _scenario(ds).get("train") or []
    name = _catalogue_name(train)
    if name or not train:
        return name or "train"
    kinds = [str(v.get("type", "vehicle")) for v in train]
    if len(kinds) == 1:
        return kinds[0]
    if len(set(kinds)) == 1:
        return f"{len(kinds)} × {kinds[0]}"
    return f"{kinds[0]} + {len(kinds) - 1} more"


def _speed_label(speed: float) -> str:
    return f"{3.6 * speed:.4g} km/h ({speed:.4g} m/s)"


def run_title(ds: xr.Dataset) -> str:
    """``scenario — train at 300 km/h (83.33 m/s)`` from the run's attrs."""
    scenario = _scenario(ds)
    name = scenario.get("name") or str(ds.attrs.get("title", "run"))
    speed = ds.attrs.get("speed", scenario.get("speed"))
    at = f" at {_speed_label(float(speed))}" if speed is not None else ""
    return f"{name} — {train_label(ds)}{at}"


def _legend_outside(ax, **kwargs):
    """A legend to the right of the axes (never over the data)."""
    kwargs.setdefault("fontsize", "small")
    return ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, **kwargs)


def midspan_deflection(ds: xr.Dataset):
    """Dynamic and static deflection at the midspan of every span."""
    require(ds, PLOT_CHANNELS["midspan_deflection"], "the midspan deflection plot")
    fig, ax = plt.subplots(figsize=(9, 4), layout="constrained")
    lines = _midspans(ds)
    for i, (label, x) in enumerate(lines):
        at = ds.sel(station=x)
        name = "" if len(lines) == 1 else f" {label}"
        ax.plot(ds.time, -1e3 * at.bridge_displacement, color=f"C{i}", label=f"dynamic{name}")
        if "bridge_static_displacement" in ds:
            ax.plot(ds.time, -1e3 * at.bridge_static_displacement, "--", color=f"C{i}",
                    label=f"static{name}")  # fmt: skip
    where = f"Deflection at {lines[0][0]}" if len(lines) == 1 else "Deflection at midspans"
    ax.set(xlabel="time (s)", ylabel="deflection (mm, down positive)", title=where)
    fig.suptitle(run_title(ds))
    _legend_outside(ax)
    ax.grid(alpha=0.3)
    return fig


def _cutoff_of(ds: xr.Dataset, cutoff_frequency) -> tuple[float | None, str]:
    """The cut-off (Hz, or None for every mode) and how the title states it."""
    if "mode_frequency" not in ds.coords or "bridge_modal_acceleration" not in ds:
        return None, "all modes (no modal channels recorded)"
    frequencies = ds.mode_frequency.values
    if cutoff_frequency == "en1990":
        if frequencies.size < 3:  # max(30, 1.5 f1, f3) ≥ f3 > f2: every mode is below it
            return None, f"all {frequencies.size} modes (below the {_CUTOFF_NOTE})"
        cutoff = deck_acceleration_cutoff(ds)
        note = f" ({_CUTOFF_NOTE})"
    elif cutoff_frequency is None:
        return None, f"all {frequencies.size} modes (≤ {frequencies.max():.4g} Hz)"
    else:
        cutoff, note = float(cutoff_frequency), ""
    kept = int(np.sum(frequencies <= cutoff))
    return cutoff, f"modes ≤ {cutoff:.4g} Hz{note}: {kept} of {frequencies.size} modes"


def midspan_acceleration(ds: xr.Dataset, *, cutoff_frequency: float | str | None = "en1990",
                         raw: bool = False, limits: bool = True):  # fmt: skip
    """Vertical deck acceleration at the midspan of every span, from the modes up to
    ``cutoff_frequency`` (Hz; ``"en1990"``: EN 1990 A2.4.4.2.1's max(30 Hz, 1.5 f1, f3),
    :func:`railvib.post.metrics.deck_acceleration_cutoff`; None: every mode) by the modal
    truncation of :func:`railvib.post.metrics.deck_acceleration`. ``raw`` adds the signal of
    every mode as a thin grey line; ``limits`` draws the EN 1990 A2.4.4.2.1(4)P limits
    ±3.5 m/s² (ballasted) and ±5 m/s² (direct fastening)."""
    cutoff, stated = _cutoff_of(ds, cutoff_frequency)
    filtered = deck_acceleration(ds, cutoff)
    fig, ax = plt.subplots(figsize=(9, 4.8), layout="constrained")
    lines = _midspans(ds)
    top = 0.0
    for i, (label, x) in enumerate(lines):
        if raw and cutoff is not None:
            signal = ds.bridge_acceleration.sel(station=x)
            ax.plot(ds.time, signal, color="0.6", lw=0.5, zorder=1,
                    label="all modes (raw)" if i == 0 else "_nolegend_")  # fmt: skip
            top = max(top, float(abs(signal).max()))
        at = filtered.sel(station=x)
        peak = float(abs(at).max())
        ax.plot(ds.time, at, color=f"C{i}", lw=1.0, zorder=2,
                label=f"{label}, peak {peak:.3g} m/s²")  # fmt: skip
        top = max(top, peak)
    if limits:
        for track, value in DECK_ACCELERATION_LIMITS.items():
            color, style = _LIMIT_STYLES[track]
            label = f"±{value:g} m/s² {track.replace('_', ' ')} (EN 1990 A2.4.4.2.1)"
            for sign in (1, -1):
                ax.axhline(sign * value, color=color, ls=style, lw=1.0, zorder=3,
                           label=label if sign > 0 else "_nolegend_")  # fmt: skip
            top = max(top, value)
    ax.set_ylim(-1.12 * top or -1.0, 1.12 * top or 1.0)
    where = f"at {lines[0][0]}" if len(lines) == 1 else "at midspans"
    ax.set(xlabel="time (s)", ylabel="vertical acceleration (m/s²)",
           title=f"Deck acceleration {where}: {stated}")  # fmt: skip
    fig.suptitle(run_title(ds))
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, fontsize="small")
    ax.grid(alpha=0.3)
    return fig


def _vehicle_part(dof: str) -> tuple[int, str]:
    """(order, row title) of a vehicle DOF: car bodies first (the comfort channels), then
    bolsters, bogies, wheelsets and wheels."""
    path = dof.split(".", 1)[-1] if dof.startswith("vehicle[") else dof
    part = path.split(".", 1)[0]
    if part.startswith("body"):
        return 0, "car body (comfort channels)"
    if part.startswith("bolster"):
        return 1, "bolsters"
    if part.startswith("bogie"):
        return 2, "bogies"
    if part.startswith("wheel"):
        return 3, "wheelsets / wheels"
    return 4, "other"


def is_rotation(dof: str) -> bool:
    """A DOF whose name ends in roll, pitch or yaw (rad, rad/s²); the others (bounce, lateral,
    longitudinal) are translations (m, m/s²)."""
    return str(dof).rsplit(".", 1)[-1] in ROTATIONS


def _dof_order(dof: str) -> tuple[int, int]:
    """Vehicle by vehicle (``vehicle[k]``), bounce, lateral, longitudinal, roll, pitch, yaw."""
    head, motion = dof.split(".", 1)[0], dof.rsplit(".", 1)[-1]
    vehicle = int(head[8:-1]) if head.startswith("vehicle[") and head[8:-1].isdigit() else -1
    motions = TRANSLATIONS + ROTATIONS
    return vehicle, motions.index(motion) if motion in motions else len(motions)


MANY_DOFS = 40
"""Above this many vehicle DOFs in a train, ``vehicle_acceleration`` draws the head vehicle."""


def vehicle_acceleration(ds: xr.Dataset):
    """Vehicle accelerations: translations (m/s²) on the left, rotations (rad/s²) on the right,
    one row per part: car bodies first (body.bounce, body.lateral … used for comfort), then
    bolsters, bogies, wheelsets; a train of more than :data:`MANY_DOFS` DOFs shows its head
    vehicle (the title says so)."""
    require(ds, PLOT_CHANNELS["vehicle_acceleration"], "the vehicle acceleration plot")
    dofs = [str(d) for d in ds.vehicle_dof.values]
    vehicles = list(dict.fromkeys(d.split(".", 1)[0] for d in dofs))
    note = ""
    if len(vehicles) > 1 and len(dofs) > MANY_DOFS:  # a long train: the head vehicle only
        dofs = [d for d in dofs if d.split(".", 1)[0] == vehicles[0]]
        note = f" of {vehicles[0]} ({len(vehicles) - 1} more vehicles in the results)"
    one_vehicle = len({d.split(".", 1)[0] for d in dofs}) == 1
    rows: dict[tuple[int, str], dict[bool, list[str]]] = {}
    for dof in dofs:
        rows.setdefault(_vehicle_part(dof), {False: [], True: []})[is_rotation(dof)].append(dof)
    rows = dict(sorted(rows.items()))
    columns = 2 if any(group[True] for group in rows.values()) else 1
    fig, axes = plt.subplots(len(rows), columns, figsize=(6.5 * columns, 2.4 * len(rows) + 0.8),
                             sharex=True, squeeze=False, layout="constrained")  # fmt: skip
    for r, ((_, part), group) in enumerate(rows.items()):
        for c, rotation in enumerate((False, True)[:columns]):
            ax = axes[r, c]
            chosen = sorted(group[rotation], key=_dof_order)
            if not chosen:
                ax.set_axis_off()
                ax.text(0.5, 0.5, f"{part}: no {'rotations' if rotation else 'translations'}",
                        transform=ax.transAxes, ha="center", va="center", color="0.5")  # fmt: skip
                continue
            for dof in chosen:
                label = dof.split(".", 1)[1] if one_vehicle else dof
                ax.plot(ds.time, ds.vehicle_acceleration.sel(vehicle_dof=dof), lw=0.8,
                        label=label)  # fmt: skip
            kind = "rotation (rad/s²)" if rotation else "translation (m/s²)"
            ax.set(ylabel=kind, title=f"{part}: {'rotations' if rotation else 'translations'}")
            ax.legend(fontsize="x-small", loc="upper left", bbox_to_anchor=(1.0, 1.0),
                      borderaxespad=0.2)  # fmt: skip
            ax.grid(alpha=0.3)
    for column in axes.T:  # time labels under the lowest drawn axes of each column
        lowest = [ax for ax in column if ax.axison][-1]
        lowest.xaxis.set_tick_params(labelbottom=True)
        lowest.set_xlabel("time (s)")
    fig.suptitle(f"{run_title(ds)}\nVehicle accelerations{note}")
    return fig


def midspan_lateral(ds: xr.Dataset):
    """Lateral displacement (mm) and acceleration (m/s²) of the deck at the midspan of every
    span, +y to the left (decks with lateral modes)."""
    require(ds, PLOT_CHANNELS["midspan_lateral"], "the midspan lateral plot")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6), sharex=True, layout="constrained")
    for i, (label, x) in enumerate(_midspans(ds)):
        at = ds.sel(station=x)
        top.plot(ds.time, 1e3 * at.bridge_lateral_displacement, color=f"C{i}", label=label)
        bottom.plot(ds.time, at.bridge_lateral_acceleration, color=f"C{i}", label=label)
    top.set(ylabel="lateral displacement (mm, +left)", title="Deck lateral response")
    bottom.set(xlabel="time (s)", ylabel="lateral acceleration (m/s²)")
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
    _legend_outside(top)
    fig.suptitle(run_title(ds))
    return fig


def wheelset_lateral(ds: xr.Dataset):
    """Lateral shift of each wheelset over its rails (mm; the mean of its two wheels' links),
    the lateral force of the rails on it (kN) and the flange contacts, against position."""
    require(ds, PLOT_CHANNELS["wheelset_lateral"], "the wheelset lateral plot")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6), sharex=True, layout="constrained")
    links = [str(n) for n in ds.rail_link.values]
    wheelsets = list(dict.fromkeys(n.rsplit(".", 1)[0] for n in links))
    wheel = {str(n): i for i, n in enumerate(ds.wheel.values)}
    for i, name in enumerate(wheelsets):
        mine = [n for n in links if n.rsplit(".", 1)[0] == name]
        x = ds.wheel_position.isel(wheel=wheel[mine[0]])
        shift = ds.wheel_lateral_shift.sel(rail_link=mine).mean("rail_link")
        force = ds.contact_force_lateral.sel(rail_link=mine).sum("rail_link")
        label = name.removeprefix("vehicle[0].")
        top.plot(x, 1e3 * shift, color=f"C{i % 10}", label=label)
        bottom.plot(x, 1e-3 * force, color=f"C{i % 10}", label=label)
        touching = ds.flange_contact.sel(rail_link=mine).any("rail_link")
        if bool(touching.any()):
            bottom.plot(x.where(touching), 1e-3 * force.where(touching), ".", ms=2,
                        color=f"C{i % 10}")  # fmt: skip
    top.set(ylabel="lateral shift over the rails (mm)", title="Wheelsets (dots: flange contact)")
    bottom.set(xlabel="position of the wheelset along the track (m)",
               ylabel="lateral rail force (kN, +left)")  # fmt: skip
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
    _legend_outside(top)
    fig.suptitle(run_title(ds))
    return fig


def stability_diagram(result, title: str = ""):
    """Least damping ratio of the oscillatory modes and the largest real part of the
    eigenvalues against speed (:class:`railvib.stability.CriticalSpeed`), the critical speed
    marked."""
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True, layout="constrained")
    speeds = 3.6 * result.speeds
    top.plot(speeds, result.least_damping_ratio, color="C0")
    bottom.plot(speeds, result.largest_real_part, color="C1")
    for ax in (top, bottom):
        ax.axhline(0.0, color="0.3", lw=0.8)
        ax.axvline(3.6 * result.speed, color="C3", ls="--",
                   label=f"critical {3.6 * result.speed:.1f} km/h, {result.frequency:.2f} Hz")
        ax.grid(alpha=0.3)
    top.set(ylabel="least damping ratio ζ", title=title or "Linear stability (rigid track)")
    bottom.set(xlabel="speed (km/h)", ylabel="largest Re λ (1/s)")
    _legend_outside(top)
    return fig


def save_standard_plots(ds: xr.Dataset, directory: str | Path, prefix: str = "") -> list[Path]:
    """Write the run's standard PNG plots into ``directory`` (file names start with
    ``prefix``); return their paths. Coupled trains add their coupling forces, wheelsets that
    steer their derailment quotients, and both the car bodies' comfort
    (:mod:`railvib.post.train_plots`). A plot whose channels (:data:`PLOT_CHANNELS`) the run
    did not record is left out."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    paths = []
    makers = []
    if ds.sizes.get("station"):
        makers += [
            ("midspan_deflection", midspan_deflection),
            ("midspan_acceleration", midspan_acceleration),
        ]
    if ds.sizes.get("vehicle_dof"):
        makers.append(("vehicle_acceleration", vehicle_acceleration))
    if "bridge_lateral_displacement" in ds and ds.sizes.get("station"):
        makers.append(("midspan_lateral", midspan_lateral))
    if "wheel_lateral_shift" in ds:
        makers.append(("wheelset_lateral", wheelset_lateral))
    from .train_plots import car_body_comfort, coupling_forces, derailment_quotients

    if "coupling_force" in ds:
        makers.append(("coupling_forces", coupling_forces))
    if "contact_force_lateral" in ds:
        makers.append(("derailment_quotients", derailment_quotients))
    bodies = [str(d) for d in ds.vehicle_dof.values] if "vehicle_dof" in ds.coords else []
    if ("coupling_force" in ds or "contact_force_lateral" in ds) and any(
            d.endswith(("body.bounce", "body.lateral")) for d in bodies):
        makers.append(("car_body_comfort", car_body_comfort))  # trains and lateral runs
    for name, make in makers:
        if not all(channel in ds for channel in PLOT_CHANNELS[name]):
            continue  # a run recorded with output.channels: the plot's channels are not there
        fig = make(ds)
        path = directory / f"{prefix}{name}.png"
        fig.savefig(path, dpi=120)
        plt.close(fig)
        paths.append(path)
    return paths


def irregularity_profile(profile_or_pair, x):
    """Rail irregularity along the track (mm): a profile, or the four rails of a RailPair
    (vertical and lateral panels) sampled at ``x`` (m)."""

    from ..irregularity import RailPair

    x = np.asarray(x, dtype=float)
    if isinstance(profile_or_pair, RailPair):
        rails = profile_or_pair.sample(x)
        fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
        for ax, kind, axis in ((top, "vertical", "z up"), (bottom, "lateral", "y left")):
            for side in ("left", "right"):
                ax.plot(x, 1e3 * rails[f"{side}_{kind}"], lw=0.8, label=f"{side} rail")
            ax.set(ylabel=f"{kind} (mm, {axis})")
            ax.legend(fontsize="small")
            ax.grid(alpha=0.3)
        bottom.set(xlabel="x along the track (m)")
        top.set(title="Rail irregularity")
    else:
        fig, ax = plt.subplots(figsize=(8, 3))
        ax.plot(x, 1e3 * profile_or_pair.at(x), lw=0.8)
        ax.set(xlabel="x along the track (m)", ylabel="profile (mm)", title="Rail irregularity")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def irregularity_psd(
    profile,
    psd_function,
    *,
    x_start: float,
    x_end: float,
    spacing: float,
    segment_length: float | None = None,
    band: tuple[float, float] | None = None,
):
    """Welch estimate (scipy.signal.welch) of a profile's one-sided PSD against the target
    ``psd_function`` S(Ω), both in m²/(rad/m) over Ω in rad/m; ``band`` (rad/m) is shaded."""
    from ..irregularity import estimate_psd

    omega, sample = estimate_psd(profile, x_start, x_end, spacing, segment_length=segment_length)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.loglog(omega, sample, lw=0.8, label="sample (Welch)")
    ax.loglog(omega, psd_function(omega), "k--", lw=1.2, label="target")
    if band is not None:
        ax.axvspan(*band, color="0.9", zorder=0, label="synthesis band")
    ax.set(
        xlabel="spatial frequency Ω (rad/m)",
        ylabel="one-sided PSD (m²/(rad/m))",
        title="Irregularity PSD",
    )
    ax.legend(fontsize="small")
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    return fig


def speed_envelope(
    summary: xr.Dataset, quantity: str, *, scale: float = 1.0, ylabel: str = "",
    limit: float | None = None, resonances=None, title: str | None = None,
    limit_label: str | None = None, resonance_train: str | None = None,
):  # fmt: skip
    """``quantity`` of a sweep summary against speed (km/h): one line per train (the worst over
    stations and varied fields), the envelope over trains, an optional limit line and the
    resonance speeds ``resonances`` (m/s; v_i = f1·D/i for i = 1, 2, 3 … in order), each a
    dotted vertical line labelled with its order and speed (``resonance_train``: whose D)."""
    fig, ax = plt.subplots(figsize=(9, 4.5), layout="constrained")
    da = summary[quantity]
    per_train = da.max([d for d in da.dims if d not in ("speed", "train")]) * scale
    km_h = summary.speed * 3.6
    if "train" in per_train.dims:
        for train in per_train.train.values:
            ax.plot(km_h, per_train.sel(train=train), lw=0.8, alpha=0.7, label=str(train))
        ax.plot(km_h, per_train.max("train"), "k", lw=2, label="envelope")
    else:
        ax.plot(km_h, per_train, "k", lw=1.5, label=_scenario(summary).get("name", quantity))
    if limit is not None:
        ax.axhline(limit * scale, color="tab:red", ls="--",
                   label=limit_label or f"limit {limit * scale:g}")  # fmt: skip
    speeds = [] if resonances is None else np.atleast_1d(np.asarray(resonances, dtype=float))
    ticks, labels = [], []
    legend = "resonance speeds f1·D/i" + (f" ({resonance_train})" if resonance_train else "")
    for order, v in enumerate(speeds, start=1):
        if not float(km_h.min()) <= 3.6 * v <= float(km_h.max()):
            continue
        ax.axvline(3.6 * v, color="0.45", ls=":", lw=1.2, zorder=0,
                   label="_nolegend_" if ticks else legend)  # fmt: skip
        ticks.append(3.6 * v)
        labels.append(f"f1·D/{order}\n{3.6 * v:.0f} km/h\n{v:.1f} m/s")
    if ticks:  # labelled above the frame: the response peaks at these speeds
        top = ax.secondary_xaxis("top")
        top.set_xticks(ticks, labels, fontsize="small", color="0.3")
        top.tick_params(length=3, color="0.45")
    ax.set(xlabel="speed (km/h)", ylabel=ylabel)
    if title:
        ax.set_title(title)
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[1]:
        _legend_outside(ax)
    return fig


def save_sweep_plots(
    summary: xr.Dataset, directory: str | Path, *, limit: float | None = None,
    resonances=None, resonance_train: str | None = None,
) -> list[Path]:  # fmt: skip
    """Envelopes of peak deck acceleration (with the limit and the resonance speeds
    v_i = f1·D/i, i = 1, 2, 3 …, in m/s, of the train ``resonance_train``) and of the largest
    deflection (worst station of every span) against speed; return the PNG paths."""
    directory = Path(directory)
    name = _scenario(summary).get("name")
    of = f" — {name}" if name else ""
    figures = {
        "envelope_deck_acceleration": speed_envelope(
            summary, "max_deck_acceleration", ylabel="peak deck acceleration (m/s²)",
            limit=limit, resonances=resonances, resonance_train=resonance_train,
            title=f"Peak deck acceleration{of}",
            limit_label=None if limit is None else f"limit {limit:g} m/s² (EN 1990 A2.4.4.2.1)",
        ),
        "envelope_deflection": speed_envelope(
            summary, "max_deflection", scale=1e3, ylabel="max deflection (mm, down positive)",
            resonances=resonances, resonance_train=resonance_train,
            title=f"Largest deflection{of}",
        ),
    }  # fmt: skip
    paths = []
    for name, fig in figures.items():
        path = directory / f"{name}.png"
        fig.savefig(path, dpi=120)
        plt.close(fig)
        paths.append(path)
    return paths
