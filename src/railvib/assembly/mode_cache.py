"""On-disk cache of reduced tracks, keyed by a content hash of the track + deck description.

A :class:`~railvib.track.TrackStructure` is a function of its
:class:`~railvib.track.structure.TrackLayout` alone (the assembly reads nothing else), so the
key is the SHA-256 of what the layout holds, taken *before* anything is assembled: the rail,
support and foundation models (their validated JSON), the rail lines and spacing, the mesh
nodes and hinges, the window's support ramps (``TrackLayout.ramps``; on pads they also show in
the seats' stiffened supports), every seat (rail, position, on the deck or not, which support),
the end conditions, the cut-off frequency, whether every load is on the track axis
(``axis_loads``), and of the deck its length, ω, ζ and its shapes at exactly the points the
track rests on (``deck_samples``: a deck's shapes are functions, so they enter by the values
the assembly reads), plus :data:`FORMAT` and the railvib version. The same
description (any scenario, any sweep, any run) hits the same file; a changed field cannot hit a
stale one. A hit skips the assembly and the eigen-solve: the file holds the sparse M, C, K, the
output maps and the sign-fixed modes, so the structure read back equals the one computed.

Files are ``<folder>/<key>.npz`` (uncompressed); they are written to a temporary file and
renamed (atomic on POSIX and Windows), and a file that cannot be read, or whose key or shapes
disagree, is recomputed and replaced. Folder: ``$RAILVIB_CACHE_DIR/track-modes`` (default
``$XDG_CACHE_HOME/railvib`` or ``~/.cache/railvib``). ``RAILVIB_TRACK_MODE_CACHE=0`` (or
``off``, ``false``, ``no``) turns the cache off.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
import zipfile
from pathlib import Path

import numpy as np
import scipy.sparse as sp

from ..track.structure import PhysicalModel, TrackLayout

FORMAT = b"railvib-track-structure-2"
"""Bumped whenever the stored structure would change for the same description (assembly,
solver, sign convention or file layout)."""
OFF = {"0", "off", "false", "no"}
MATRICES = ("mass", "damping", "stiffness", "pad_difference")


def cache_folder() -> Path | None:
    """The folder of cached track structures, or None when the cache is off."""
    if os.environ.get("RAILVIB_TRACK_MODE_CACHE", "").strip().lower() in OFF:
        return None
    root = os.environ.get("RAILVIB_CACHE_DIR")
    if not root:
        base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
        root = Path(base) / "railvib"
    return Path(root) / "track-modes"


def _version() -> bytes:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("railvib").encode()
    except PackageNotFoundError:  # a source tree on the path, not installed
        return b"source"


def structure_key(layout: TrackLayout, samples) -> str:
    """SHA-256 (hex) of the description of ``layout`` (module docstring); ``samples`` are its
    deck's shapes where the track rests on it (``railvib.assembly.track.deck_samples``)."""
    digest = hashlib.sha256(FORMAT + b"\0" + _version())

    def add(*parts) -> None:
        for part in parts:
            data = part.encode() if isinstance(part, str) else np.ascontiguousarray(part)
            digest.update(data if isinstance(data, bytes) else data.tobytes())
            digest.update(b"\0")

    supports: dict[int, int] = {}
    add(layout.rail.model_dump_json(),
        "" if layout.foundation is None else layout.foundation.model_dump_json())  # fmt: skip
    mesh = layout.mesh
    add(np.array([layout.lines, layout.pinned_ends, len(mesh.hinges), layout.axis_loads],
                 dtype=np.int64),
        np.array([layout.rail_spacing, layout.cutoff_frequency], dtype=np.float64),
        mesh.nodes.astype(np.float64), np.array(mesh.hinges, dtype=np.int64),
        np.array(layout.ramps, dtype=np.float64).ravel())  # fmt: skip
    seats = layout.seats
    for seat in seats:
        if id(seat.support) not in supports:
            supports[id(seat.support)] = len(supports)
            add(seat.support.model_dump_json())
    add(np.array([[s.rail, s.on_bridge, supports[id(s.support)]] for s in seats], np.int64),
        np.array([s.position for s in seats], dtype=np.float64))  # fmt: skip
    deck = layout.deck
    if deck is None:
        add("no deck")
    else:
        add(np.array([deck.length], dtype=np.float64),
            np.asarray(deck.circular_frequencies, dtype=np.float64),
            np.asarray(deck.damping_ratios, dtype=np.float64),
            samples.seat_shapes, *samples.gauss_on_deck, *samples.gauss_shapes)  # fmt: skip
    return digest.hexdigest()


def _load(path: Path, key: str) -> dict[str, np.ndarray] | None:
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {name: data[name] for name in data.files}
    except (OSError, KeyError, ValueError, EOFError, zipfile.BadZipFile):
        return None
    return arrays if "key" in arrays and str(arrays["key"]) == key else None


def _matrix(arrays: dict[str, np.ndarray], name: str) -> sp.csr_matrix:
    shape = tuple(int(v) for v in arrays[f"{name}_shape"])
    return sp.csr_matrix((arrays[f"{name}_data"], arrays[f"{name}_indices"],
                          arrays[f"{name}_indptr"]), shape=shape)  # fmt: skip


def read(key: str, layout: TrackLayout, physical: PhysicalModel | None = None):
    """(physical model, ω, ζ, modes) stored under ``key``, or None (no cache, no file, or a
    file that is unreadable or does not fit). The physical model is rebuilt from the file
    unless ``physical`` is given."""
    folder = cache_folder()
    path = None if folder is None else folder / f"{key}.npz"
    arrays = _load(path, key) if path is not None and path.exists() else None
    if arrays is None:
        return None
    try:
        if physical is None:
            matrices = {name: _matrix(arrays, name) for name in MATRICES}
            physical = PhysicalModel(
                layout=layout, free=arrays["free"], n_dofs=int(arrays["n_dofs"]),
                deck_offset=int(arrays["deck_offset"]), sleeper_dof=arrays["sleeper_dof"],
                pad_stiffness=arrays["pad_stiffness"], pad_damping=arrays["pad_damping"],
                **matrices,
            )  # fmt: skip
        omega, zeta, modes = arrays["omega"], arrays["zeta"], arrays["modes"]
    except (KeyError, ValueError, TypeError):
        return None
    n = physical.stiffness.shape[0]
    fits = (omega.ndim == 1 and zeta.shape == omega.shape and physical.free.size == n
            and modes.shape == (physical.n_dofs, omega.size) and np.all(np.isfinite(omega))
            and np.all(omega > 0))  # fmt: skip
    return (physical, omega, zeta, modes) if fits else None


def write(key: str, physical: PhysicalModel, omega, zeta, modes) -> None:
    """Store the structure under ``key`` atomically (temporary file, then rename); no cache,
    a read-only or a full disk is skipped."""
    folder = cache_folder()
    if folder is None:
        return
    arrays = {"key": np.array(key), "omega": omega, "zeta": zeta, "modes": modes,
              "free": physical.free, "n_dofs": np.array(physical.n_dofs),
              "deck_offset": np.array(physical.deck_offset),
              "sleeper_dof": physical.sleeper_dof, "pad_stiffness": physical.pad_stiffness,
              "pad_damping": physical.pad_damping}  # fmt: skip
    for name in MATRICES:
        matrix = sp.csr_matrix(getattr(physical, name))
        arrays |= {f"{name}_data": matrix.data, f"{name}_indices": matrix.indices,
                   f"{name}_indptr": matrix.indptr,
                   f"{name}_shape": np.array(matrix.shape)}  # fmt: skip
    try:
        folder.mkdir(parents=True, exist_ok=True)
        handle, temporary = tempfile.mkstemp(dir=folder, suffix=".tmp")
    except OSError:
        return
    try:
        with os.fdopen(handle, "wb") as file:
            np.savez(file, **arrays)
        os.replace(temporary, folder / f"{key}.npz")
    except OSError:
        Path(temporary).unlink(missing_ok=True)


__all__ = ["FORMAT", "cache_folder", "read", "structure_key", "write"]
