"""record(states) -> xarray.Dataset with the named channels of DESIGN.md §5.

Channels (z up; a downward deflection is a negative ``bridge_displacement``):

* ``bridge_displacement``, ``bridge_velocity``, ``bridge_acceleration`` (time, station)
* ``bridge_static_displacement`` (time, station): the same train's static wheel loads at the
  same positions on the same modal model (the denominator of the dynamic amplification factor)
* ``vehicle_displacement``, ``vehicle_velocity``, ``vehicle_acceleration`` (time, vehicle_dof)
* ``contact_force`` (time, wheel), compression positive; ``wheel_position`` (time, wheel), m;
  ``wheel_irregularity`` (time, wheel), m: the rail profile r(x) under each wheel, z up (with
  a flexible-track window, its ground lowered by the wheel's sinking: docs/theory/track.md);
  ``contact_loss`` (time, wheel), bool: the contact force is ≤ 0 — with Hertz contact the wheel
  has left the rail, with rigid or linear contact it would have (attr ``contact_loss_steps``)
* ``bridge_twist`` (time, station), rad, and ``bridge_radial_displacement`` (time, station), m
  outward: for decks that twist (torsion) and decks with radial modes (curved beams)
* ``bridge_modal_acceleration`` (time, mode) and ``station_shape`` (station, mode), with the
  ``mode_frequency`` coordinate: for deck accelerations with a frequency cut-off (EN 1990 A2)
* ``bridge_modal_displacement``, ``bridge_modal_velocity`` (time, mode): the modal coordinates
  (mass-normalised) of the structure the wheels load (its energy), and ``deck_shape``
  (deck_x, mode), the shapes on a fine grid along the deck that includes the stations: the
  deck between the stations (railvib.post.passage_plots.deck_profile, the x–t map and the
  animation)
* attrs ``energy_scale`` (J) and ``energy_residual`` (the largest balance residual over the
  scale, :func:`railvib.post.energy.energy_balance`)
* ``element_force`` (time, element), N, tension positive, and ``element_deflection`` (time,
  element), m, of the vehicles' force elements (bump stops …), plus each law's own channels
  (``stop_engaged``); a coupled train's ``coupling_force`` (time, coupling), N, tension +
* the structure's own channels (:meth:`channels` of the system's ``structure``): rails, pads
  and sleepers with a track (railvib.track.TrackStructure.channels)
* wheelsets that steer (time, rail_link; the links are their wheels): ``wheel_lateral_shift``
  (m, the wheelset over that wheel's rail, +y), ``contact_force_lateral`` (N, the rail on the
  wheel along +y: creep, gravitational and flange forces), ``creep_force`` (N; + ``direction``:
  longitudinal, lateral), ``creep_moment`` (N m, spin), ``creepage`` (+ ``creepage_component``:
  longitudinal, lateral, spin in 1/m), ``flange_force`` (N) and ``flange_contact`` (bool)
* decks with lateral modes: ``bridge_lateral_displacement``, ``bridge_lateral_acceleration``
  (time, station), +y at the track axis
* with an alignment (time, wheel): ``track_curvature`` (1/m), ``cant_deficiency`` (m) and
  ``uncompensated_lateral_acceleration`` (m/s², exact form) at the wheels
"""

from __future__ import annotations

import warnings
from datetime import UTC, datetime
from functools import cache
from importlib.metadata import version
from pathlib import Path

import numpy as np
import xarray as xr

from ._blas import one_blas_thread
from .assembly import CoupledSystem
from .assembly.system import FORCE
from .errors import ModelError, NumericalError
from .laws import LAWS
from .post.energy import EnergyAccumulator, EnergyInputs, contact_weights
from .solvers import StateStream

__version__ = version("railvib")

CONVENTIONS = (
    "SI units; x along the track in the direction of travel, z up; bridge_displacement is "
    "up positive (deflection = -bridge_displacement); contact_force compression positive"
)


@cache
def library_versions() -> str:
    """Versions of railvib's main dependencies (read once per process)."""
    return ", ".join(
        f"{lib} {version(lib)}" for lib in ("numpy", "scipy", "xarray", "pydantic", "pint", "numba")
    )


def provenance(stream: StateStream) -> dict[str, object]:
    """Global attributes: versions, scenario hash and text, solver diagnostics."""
    system = stream.system
    return {
        "title": "railvib simulation of a coupled system",
        "conventions": CONVENTIONS,
        "railvib_version": __version__,
        "created": datetime.now(UTC).isoformat(timespec="seconds"),
        "library_versions": library_versions(),
        "seed": "none",
        "solver_method": system.solver.method,
        "hht_alpha": stream.alpha,
        "time_step": stream.time_step,
        "n_steps": stream.n_steps,
        "n_modes": system.n_modes,
        "bridge_frequencies_hz": system.bridge.frequencies,
        "speed": system.speed,
        "bridge_span": system.bridge.length,
    } | dict(getattr(stream, "statistics", {})) | dict(system.provenance)


def bridge_channels(
    q: np.ndarray,
    qd: np.ndarray,
    qdd: np.ndarray,
    q_static: np.ndarray | None,
    station_shapes: np.ndarray,
    lead: tuple[str, ...] = ("time",),
) -> dict[str, tuple]:
    """The bridge data variables from modal histories whose last axis is the mode and whose
    leading axes are named ``lead`` (``("time",)`` for one run, ``("speed", "time")`` for a
    batched sweep); without ``q_static`` no ``bridge_static_displacement``."""
    at_stations = (*lead, "station")
    modal = (*lead, "mode")

    def stations(values: np.ndarray) -> np.ndarray:  # one 2-D product: fast for any lead dims
        lead = values.shape[:-1]
        flat = values.reshape(int(np.prod(lead)), values.shape[-1]) @ station_shapes.T
        return flat.reshape(lead + (station_shapes.shape[0],))

    return {
        "bridge_displacement": (at_stations, stations(q), {"units": "m"}),
        "bridge_velocity": (at_stations, stations(qd), {"units": "m/s"}),
        "bridge_acceleration": (at_stations, stations(qdd), {"units": "m/s^2"}),
        "bridge_modal_displacement": (modal, q, {"units": "m kg^0.5 (mass-normalised)"}),
        "bridge_modal_acceleration": (modal, qdd, {"units": "m/s^2 kg^0.5 (mass-normalised)"}),
        "station_shape": (("station", "mode"), station_shapes, {"units": "kg^-0.5"}),
    } | ({} if q_static is None else {
        "bridge_static_displacement": (at_stations, stations(q_static), {"units": "m"})})


def element_channels(system: CoupledSystem, force: np.ndarray,
                     deflection: np.ndarray) -> dict[str, tuple]:  # fmt: skip
    """``element_force``, ``element_deflection`` (time, element) and the channels each law
    declares (``railvib.laws``), False/NaN on elements whose law does not have them;
    ``coupling_force`` (time, coupling) of a coupled train."""
    if not system.element_names:
        return {}
    dims = ("time", "element")
    data = {"element_force": (dims, force, {"units": "N"}),
            "element_deflection": (dims, deflection, {"units": "m"})}  # fmt: skip
    for e, code in enumerate(system.element_law):
        law = LAWS[int(code)]
        for name, values in law.channels(force[:, e], deflection[:, e],
                                         system.element_parameters[e]).items():  # fmt: skip
            if name not in data:
                empty = np.zeros(force.shape, dtype=values.dtype)
                data[name] = (dims, empty if values.dtype == bool else empty + np.nan, {})
            data[name][1][:, e] = values
    couplings = coupling_names(system)
    if couplings:
        which = np.array([name.split(".")[0] for name in system.element_names])
        total = np.stack([force[:, which == c].sum(axis=1) for c in couplings], axis=1)
        data["coupling_force"] = (("time", "coupling"), total, {
            "units": "N", "description": "longitudinal force of each coupling (tension +)"})
    return data


LONGITUDINAL_DRIFT = 0.5
"""m: a longitudinal perturbation past which the constant-speed passage is warned about."""


def warn_longitudinal_drift(system: CoupledSystem, displacement: np.ndarray) -> None:
    """Warn when a vehicle's longitudinal motion (a perturbation of the constant-speed passage:
    the wheels stay at x = v t − d) grows past :data:`LONGITUDINAL_DRIFT`."""
    names = system.vehicle_dofs.names
    index = [i for i, name in enumerate(names) if name.endswith(".longitudinal")]
    if not index:
        return
    drift = np.abs(displacement[:, index]).max(axis=0)
    if drift.max() > LONGITUDINAL_DRIFT:
        worst = names[index[int(np.argmax(drift))]]
        warnings.warn(
            f"{worst} moves {drift.max():.3g} m from the constant-speed passage: the wheels "
            "stay where v t puts them, so the passage's timing ignores it (fine for coupler "
            "forces; shorten the run or use the speed change as a new scenario speed)",
            stacklevel=3)  # fmt: skip


def coupling_names(system: CoupledSystem) -> list[str]:
    """``coupling[i]`` of the train's couplings (their elements are ``coupling[i].…``)."""
    names = {n.split(".")[0] for n in system.element_names if n.startswith("coupling[")}
    return sorted(names, key=lambda n: int(n[len("coupling["):-1]))


def bridge_coords(system: CoupledSystem) -> dict[str, tuple]:
    """Coordinates of the bridge channels: ``station`` (m), with ``station_span`` (1-based
    index of the span the station lies in) and ``station_name`` (``"span 1 midspan"``, …,
    :mod:`railvib.bridges.stations`) on the station dim; ``mode`` and ``mode_frequency``."""
    return {
        "station": ("station", system.stations, {"units": "m"}),
        "station_span": ("station", system.station_spans, {"description": "1-based span index"}),
        "station_name": ("station", system.station_names),
        "mode": ("mode", np.arange(1, system.n_modes + 1)),
        "mode_frequency": ("mode", system.bridge.frequencies, {"units": "Hz"}),
    }


def deck_shape_channels(system: CoupledSystem, points: int = 201) -> tuple[dict, dict]:
    """(data, coords): ``deck_shape`` (deck_x, mode), the deck displacement per unit modal
    coordinate on ``points`` evenly spaced x over the deck and at every station (the same
    ``station_shapes`` as the station channels), for runs that record stations."""
    if not len(system.stations):
        return {}, {}
    x0, x1 = system.bridge.extent
    grid = np.union1d(np.linspace(x0, x1, points), system.stations)
    shapes = system.structure.station_shapes(grid)
    return ({"deck_shape": (("deck_x", "mode"), shapes, {"units": "kg^-0.5"})},
            {"deck_x": ("deck_x", grid, {"units": "m"})})  # fmt: skip


def static_modal_displacement(
    system: CoupledSystem, positions: np.ndarray, loads: np.ndarray
) -> np.ndarray:
    """q_s = −Ω⁻² Σ_w φ(x_w) N_w: static modal response to wheel loads at ``positions``
    (array ``(time, wheels)``), same modes as the dynamic run
    (:meth:`CoupledSystem.wheel_contractions`)."""
    return static_of(system, system.wheel_contractions(positions, loads=loads)[2])


def static_of(system: CoupledSystem, load: np.ndarray) -> np.ndarray:
    """q_s = −Ω⁻² g of the modal load g = Σ_w φ(x_w) N_w (time, mode)."""
    return -load / system.bridge.circular_frequencies**2


def rail_channels(system: CoupledSystem, stacked) -> tuple[dict[str, tuple], dict[str, tuple]]:
    """(data, coords) of the wheelsets that steer (module docstring); ``stacked(name)`` is a
    block field over the whole run."""
    rail = system.rail
    if not rail.size:
        return {}, {}
    dims = ("time", "rail_link")
    force, creepage = stacked("rail_force"), stacked("rail_creepage")
    shift, flange = stacked("rail_shift"), stacked("flange_force")
    normal = np.maximum(stacked("contact_force")[:, rail.wheel], 0.0)
    creep_lateral = force[:, :, 1] + rail.side * flange + normal * rail.gravity * shift
    data = {
        "wheel_lateral_shift": (dims, shift, {"units": "m"}),
        "contact_force_lateral": (dims, force[:, :, 1], {"units": "N"}),
        "creep_force": ((*dims, "direction"), np.stack([force[:, :, 0], creep_lateral], -1),
                        {"units": "N"}),
        "creep_moment": (dims, force[:, :, 2], {"units": "N m"}),
        "creepage": ((*dims, "creepage_component"), creepage, {"units": "1, 1, 1/m"}),
        "flange_force": (dims, flange, {"units": "N"}),
        "flange_contact": (dims, flange > 0.0, {}),
    }
    coords = {
        "rail_link": ("rail_link", np.array(rail.names, dtype=str)),
        "direction": ("direction", np.array(["longitudinal", "lateral"])),
        "creepage_component": ("creepage_component", np.array(["longitudinal", "lateral", "spin"])),
    }
    return data, coords


def lateral_channels(system: CoupledSystem, q: np.ndarray, qdd: np.ndarray,
                     positions: np.ndarray) -> dict[str, tuple]:  # fmt: skip
    """Deck lateral displacement and acceleration at the stations, and the alignment's
    curvature, cant deficiency and uncompensated acceleration at the wheels."""
    data = {}
    lateral = system.bridge.lateral_shapes
    if lateral is not None:
        shapes = lateral(system.stations, np.zeros(system.stations.size))[0]
        dims = ("time", "station")
        data["bridge_lateral_displacement"] = (dims, q @ shapes.T, {"units": "m"})
        data["bridge_lateral_acceleration"] = (dims, qdd @ shapes.T, {"units": "m/s^2"})
    alignment = system.alignment
    if alignment is not None:
        s = alignment.chainage(positions)
        dims = ("time", "wheel")
        data["track_curvature"] = (dims, alignment.curvature(s), {"units": "1/m"})
        data["cant_deficiency"] = (dims, alignment.cant_deficiency(s, system.speed),
                                   {"units": "m"})  # fmt: skip
        data["uncompensated_lateral_acceleration"] = (
            dims, alignment.uncompensated_lateral_acceleration(s, system.speed, exact=True),
            {"units": "m/s^2", "description": "along +y (toward the centre of a left curve)"})
    return data


_NOT_APPLICABLE_NAN = {"sleeper_displacement", "sleeper_displacement_per_rail"}
"""Structure channels where NaN means "not applicable" (a rail seat without a sleeper)."""


def _check_finite(data: dict[str, tuple], times: np.ndarray, steps: np.ndarray,
                  system: CoupledSystem, skip: set[str]) -> None:  # fmt: skip
    """NumericalError at the first non-finite value of a (time, …) channel, naming the time,
    step and the DOF, wheel, station or element (docs/conventions.md, errors). Law channels
    (``skip``) and sleeper channels hold NaN by convention where they do not apply."""
    names = {"vehicle_dof": system.vehicle_dofs.names, "wheel": system.wheel_names,
             "element": system.element_names,
             "station": [f"station {x:.6g} m" for x in system.stations]}  # fmt: skip
    for channel, (dims, values, *_) in data.items():
        if channel in skip | _NOT_APPLICABLE_NAN or not dims or dims[0] != "time":
            continue
        values = np.asarray(values)
        if values.dtype.kind != "f" or np.isfinite(values).all():
            continue
        where = np.argwhere(~np.isfinite(values))[0]
        step = int(steps[where[0]])
        labels = [
            str(names[d][i]) if d in names and i < len(names[d]) else f"{d} {i}"
            for d, i in zip(dims[1:], where[1:], strict=False)
        ]
        label = ", ".join(labels) or None
        raise NumericalError(f"non-finite {channel} in the results",
                             time=float(times[where[0]]), step=step, dof=label)  # fmt: skip


BLOCK_FIELDS = ("displacement", "velocity", "acceleration", "vehicle_displacement",
                "vehicle_velocity", "vehicle_acceleration", "contact_force", "element_force",
                "element_deflection", "rail_force", "rail_creepage", "rail_shift", "flange_force",
                "wheel_position", "wheel_irregularity")  # fmt: skip
"""The :class:`~railvib.solvers.StateBlock` arrays the channels are made of."""


def block_channels(system: CoupledSystem, block: dict[str, np.ndarray], station_shapes,
                   q_static: np.ndarray | None) -> tuple[dict, set[str]]:  # fmt: skip
    """(channels, law channels) of consecutive samples ``block`` (:data:`BLOCK_FIELDS`, leading
    time axis): every channel of the module docstring the system has but ``deck_shape``;
    ``bridge_static_displacement`` only with ``q_static`` (the static modal response to the
    wheel loads of the first sample, :func:`static_modal_displacement`: the train starts at
    rest off the deck)."""
    structure, n = system.structure, system.n_modes
    q, qd, qdd = (block[name][:, :n] for name in ("displacement", "velocity", "acceleration"))
    force, positions = block["contact_force"], block["wheel_position"]
    time_dof, time_wheel = ("time", "vehicle_dof"), ("time", "wheel")
    data = bridge_channels(q, qd, qdd, q_static, station_shapes) | {
        "bridge_modal_velocity": (("time", "mode"), qd,
                                  {"units": "m/s kg^0.5 (mass-normalised)"}),
        "vehicle_displacement": (time_dof, block["vehicle_displacement"], {"units": "m or rad"}),
        "vehicle_velocity": (time_dof, block["vehicle_velocity"], {"units": "m/s or rad/s"}),
        "vehicle_acceleration": (time_dof, block["vehicle_acceleration"],
                                 {"units": "m/s^2 or rad/s^2"}),
        "contact_force": (time_wheel, force, {"units": "N"}),
        "wheel_position": (time_wheel, positions, {"units": "m"}),
        "wheel_irregularity": (time_wheel, block["wheel_irregularity"], {"units": "m"}),
        "contact_loss": (time_wheel, contact_loss(system, force),
                         {"description": "the wheel has left (Hertz) or would leave the rail"}),
    }  # fmt: skip
    elements = element_channels(system, block["element_force"], block["element_deflection"])
    data |= elements
    data |= structure.channels(q, qd, system.stations, system.rail_stations)
    data |= rail_channels(system, block.__getitem__)[0] | lateral_channels(system, q, qdd,
                                                                           positions)
    return data, set(elements) - {"element_force", "element_deflection"}


def contact_loss(system: CoupledSystem, force: np.ndarray) -> np.ndarray:
    """(time, wheel) bool: a wheel with a DOF whose contact force is ≤ 0."""
    return (force <= 0.0) & (system.wheel_kind != FORCE)[None, :]


def run_coords(system: CoupledSystem, deck: dict[str, tuple] | None = None) -> dict[str, tuple]:
    """The coordinates of a run's channels but ``time`` (``deck``: the coordinates of
    :func:`deck_shape_channels`, when at hand)."""
    coords = bridge_coords(system) | {
        "vehicle_dof": ("vehicle_dof", np.array(system.vehicle_dofs.names, dtype=str)),
        "wheel": ("wheel", np.array(system.wheel_names, dtype=str)),
    }
    if system.element_names:
        coords["element"] = ("element", np.array(system.element_names, dtype=str))
    couplings = coupling_names(system)
    if couplings:
        coords["coupling"] = ("coupling", np.array(couplings, dtype=str))
    deck = deck_shape_channels(system)[1] if deck is None else deck
    return (coords | system.structure.coords(system.rail_stations)
            | rail_channels(system, _no_samples(system))[1] | deck)


def _no_samples(system: CoupledSystem):
    """A ``stacked`` for :func:`rail_channels` with no samples (only its coordinates count)."""
    links = system.rail.size
    shapes = {"rail_force": (0, links, 3), "rail_creepage": (0, links, 3),
              "rail_shift": (0, links), "flange_force": (0, links),
              "contact_force": (0, len(system.wheel_names))}  # fmt: skip
    return lambda name: np.zeros(shapes[name])


def _selected(data: dict[str, tuple], channels: list[str] | None) -> dict[str, tuple]:
    """The time channels of ``channels`` (all without it) and the time-independent variables
    (the shapes, last dimension ``mode``) whose last dimension one of them has, or named."""
    timed = {k: v for k, v in data.items() if v[0][:1] == ("time",)
             and (channels is None or k in channels)}  # fmt: skip
    dims = {d for v in timed.values() for d in v[0][1:]}
    fixed = {k: v for k, v in data.items() if v[0][:1] != ("time",)
             and (channels is None or k in channels or v[0][-1] in dims)}  # fmt: skip
    return timed | fixed


def _layout(system: CoupledSystem, data: dict[str, tuple],
            channels: list[str] | None) -> tuple[dict[str, tuple], dict[str, tuple]]:  # fmt: skip
    """(data, coords): the result's layout (:mod:`railvib.io.result_sinks`) from the first
    recorded samples' channels ``data``, with the coordinates of the recorded dimensions but
    ``time``; a name of ``channels`` the run does not have raises :class:`ModelError` listing
    the ones it has."""
    deck, deck_coords = deck_shape_channels(system)
    data = data | deck
    absent = [name for name in channels or () if name not in data]
    if absent:
        raise ModelError(f"output.channels: {', '.join(map(repr, absent))} not recorded by this "
                         f"run's model; it has: {', '.join(data)}",
                         title="unknown channel")  # fmt: skip
    data = _selected(data, channels)
    dims = {d for v in data.values() for d in v[0]}
    coords = {k: v for k, v in run_coords(system, deck_coords).items() if v[0] in dims}
    return data, coords


def wheel_terms(system: CoupledSystem, block, static_loads: np.ndarray | None):
    """(on_modes, q_static, height) of a :class:`~railvib.solvers.StateBlock` from one
    evaluation of the mode values at its wheels (:meth:`CoupledSystem.wheel_contractions`):
    the energy balance's :attr:`~railvib.post.energy.EnergyInputs.on_modes` and ``height``,
    and the static modal response to ``static_loads`` (None without them)."""
    height, on_modes, static = system.wheel_contractions(
        block.wheel_position, q=block.displacement[:, : system.n_modes],
        weights=contact_weights(system, block.contact_force), loads=static_loads)  # fmt: skip
    return on_modes, None if static is None else static_of(system, static), height


@one_blas_thread()  # small products per block (railvib._blas)
def record(stream: StateStream, channels: list[str] | None = None, decimate: int = 1,
           path: str | Path | None = None) -> xr.Dataset:  # fmt: skip
    """Collect the states of a run into a Dataset of named channels, one block of states at a
    time: the working set is a block and a fixed budget of mode shapes, whatever the run's
    length. ``channels`` records those channels only (default: all the model has, module
    docstring); ``decimate`` keeps every k-th step (steps 0, k, 2k …; peaks of a decimated
    history are those of its samples). With ``path`` the samples stream into that netCDF file
    and the Dataset returned is opened from it (lazily); else it holds them in memory.

    The energy balance (attrs ``energy_scale``, ``energy_residual``), the contact-loss count
    (``contact_loss_steps``) and the longitudinal-drift warning use every step, whatever is
    recorded."""
    from .io.result_sinks import FileSink, MemorySink

    if int(decimate) != decimate or decimate < 1:
        raise ModelError(f"output.decimate = {decimate!r}; expected an integer ≥ 1")
    system, decimate = stream.system, int(decimate)
    station_shapes = system.structure.station_shapes(system.stations)
    wants_static = channels is None or "bridge_static_displacement" in channels
    energy, sink, loads = EnergyAccumulator(system), None, None
    losses, drift = 0, np.zeros(len(system.vehicle_dofs))
    times = stream.times[::decimate]
    written = 0
    try:
        for block in stream.blocks():
            if loads is None:
                loads = block.contact_force[0].copy()
            on_modes, static, height = wheel_terms(system, block, loads if wants_static else None)
            energy.add(EnergyInputs.of_block(block, system.n_modes, on_modes, height))
            losses += int(contact_loss(system, block.contact_force).sum())
            drift = np.maximum(drift, np.abs(block.vehicle_displacement).max(axis=0))
            steps = block.first_step + np.arange(block.time.size)
            fields = {name: getattr(block, name) for name in BLOCK_FIELDS}
            data, laws = block_channels(system, fields, station_shapes, static)
            _check_finite(data, block.time, steps, system, skip=laws)
            rows = np.flatnonzero(steps % decimate == 0)  # of the whole block's channels: the
            if rows.size < steps.size:  # same arithmetic as an undecimated run, same samples
                data = {k: (v[0], v[1][rows], *v[2:]) if v[0][:1] == ("time",) else v
                        for k, v in data.items()}  # fmt: skip
            if sink is None and rows.size:
                layout = _layout(system, data, channels)
                sink = (MemorySink(*layout, times) if path is None
                        else FileSink(path, *layout, times))  # fmt: skip
            if rows.size:
                timed = [name for name in sink.timed if name != "time"]
                sink.write(written, {"time": block.time[rows]} | {k: data[k][1] for k in timed})
                written += rows.size
            del block, fields, data, on_modes, static, height  # not held while the next
            # block is stepped
        warn_longitudinal_drift(system, drift[None])
        energy.finish()
        attrs = provenance(stream) | {
            "contact_loss_steps": losses, "decimate": decimate,
            "energy_scale": energy.scale, "energy_residual": energy.residual_relative}
        return sink.finish(attrs)
    except BaseException:
        if sink is not None:
            sink.abort()
        raise
