"""The disk cache of reduced tracks (railvib.assembly.mode_cache), keyed by the track + deck
description before assembly.

Checks: the key is equal for equal descriptions built from new objects and differs when any
describing field changes (rail, pads, sleepers, the support on the deck, spacing, mesh, joints,
ends, extent, cut-off, the deck's frequencies, damping and shapes); a hit returns the computed
structure bitwise (modes, ω, ζ, the sparse M, C, K and output maps) without assembling or
solving; a corrupt file or one stored under another key is recomputed and replaced;
``RAILVIB_TRACK_MODE_CACHE=off`` writes nothing.
"""

from __future__ import annotations

import numpy as np
import pytest

from railvib.assembly import mode_cache, track_structure
from railvib.assembly import track as track_assembly
from railvib.bridges import SimplySupportedBeam
from railvib.track import Rail, RailPads, RailsOnPads, Sleepers, Support

PADS = RailPads(stiffness=120e6, damping=50e3)
BALLAST = Sleepers(mass=150.0, ballast_stiffness=100e6, ballast_damping=80e3)


def track(**changes) -> RailsOnPads:
    data = dict(support=Support(pads=PADS, sleepers=BALLAST), cutoff_frequency=300.0)
    return RailsOnPads(**(data | changes))


def deck(**changes) -> SimplySupportedBeam:
    data = dict(span=6.0, modes=3, bending_stiffness=8e9, mass_per_length=5e3)
    return SimplySupportedBeam(**(data | changes))


def key(track_model, bridge=None, start: float = -3.0, end: float = 9.0) -> str:
    layout = track_model.layout(None if bridge is None else bridge.modal_basis(), start, end)
    return mode_cache.structure_key(layout, track_assembly.deck_samples(layout))


CHANGES = {
    "rail": dict(track=dict(rail=Rail(bending_stiffness=6.4e6))),
    "pads": dict(track=dict(support=Support(pads=RailPads(stiffness=121e6, damping=50e3),
                                            sleepers=BALLAST))),  # fmt: skip
    "sleepers": dict(track=dict(support=Support(pads=PADS, sleepers=Sleepers(
        mass=151.0, ballast_stiffness=100e6, ballast_damping=80e3)))),
    "bridge support": dict(track=dict(bridge_support=Support(pads=PADS))),
    "rail spacing": dict(track=dict(rail_spacing=1.435)),
    "one rail": dict(track=dict(rails=1)),
    "elements per bay": dict(track=dict(elements_per_bay=3)),
    "joints": dict(track=dict(joints="hinged")),
    "ends": dict(track=dict(ends="pinned")),
    "cut-off": dict(track=dict(cutoff_frequency=301.0)),
    "sleeper spacing": dict(track=dict(sleeper_spacing=0.65)),
    "extent": dict(end=9.6),
    "deck stiffness (frequencies)": dict(deck=dict(bending_stiffness=8.1e9)),
    "deck damping": dict(deck=dict(damping_ratio=0.03)),
    "deck mass (shapes)": dict(deck=dict(mass_per_length=5.1e3, bending_stiffness=8.16e9)),
    "deck modes": dict(deck=dict(modes=4)),
}


def test_equal_descriptions_give_equal_keys():
    assert key(track(), deck()) == key(track(), deck())
    assert key(track()) == key(track()) != key(track(), deck())


@pytest.mark.parametrize("change", list(CHANGES), ids=list(CHANGES))
def test_every_describing_field_changes_the_key(change):
    spec = CHANGES[change]
    changed = key(track(**spec.get("track", {})), deck(**spec.get("deck", {})),
                  end=spec.get("end", 9.0))  # fmt: skip
    assert changed != key(track(), deck())


def _same(a, b) -> bool:
    matrices = ("mass", "damping", "stiffness", "pad_difference")
    return (np.array_equal(a.modes, b.modes)
            and np.array_equal(a.circular_frequencies, b.circular_frequencies)
            and np.array_equal(a.damping_ratios, b.damping_ratios)
            and all((getattr(a.physical, n) != getattr(b.physical, n)).nnz == 0 for n in matrices)
            and np.array_equal(a.physical.free, b.physical.free)
            and np.array_equal(a.physical.sleeper_dof, b.physical.sleeper_dof)
            and a.physical.deck_offset == b.physical.deck_offset)  # fmt: skip


def test_a_hit_returns_the_computed_structure_without_assembling(tmp_path, monkeypatch):
    monkeypatch.setenv("RAILVIB_CACHE_DIR", str(tmp_path))
    computed = track_structure(track(), deck().modal_basis(), -3.0, 9.0)
    (stored,) = (tmp_path / "track-modes").glob("*.npz")
    assert stored.stem == key(track(), deck())

    def refuse(*_):
        raise AssertionError("assembled or solved on a cache hit")

    monkeypatch.setattr(track_assembly, "assemble_track_layout", refuse)
    monkeypatch.setattr(track_assembly, "modes_below", refuse)
    read = track_structure(track(), deck().modal_basis(), -3.0, 9.0)
    assert _same(read, computed)
    assert read.bridge_length == computed.bridge_length == 6.0


def test_corrupt_or_mismatched_files_are_recomputed(tmp_path, monkeypatch):
    monkeypatch.setenv("RAILVIB_CACHE_DIR", str(tmp_path))
    folder = tmp_path / "track-modes"
    computed = track_structure(track(), None, 0.0, 6.0)
    (stored,) = folder.glob("*.npz")
    stored.write_bytes(b"not a zip file")
    assert _same(track_structure(track(), None, 0.0, 6.0), computed)
    other = track_structure(track(cutoff_frequency=400.0), None, 0.0, 6.0)
    (second,) = set(folder.glob("*.npz")) - {stored}
    stored.write_bytes(second.read_bytes())  # another description's file under this key
    again = track_structure(track(), None, 0.0, 6.0)
    assert _same(again, computed) and not _same(again, other)
    assert mode_cache.read(stored.stem, again.layout) is not None  # replaced by a good file
    assert not list(folder.glob("*.tmp"))


def test_cache_can_be_turned_off(tmp_path, monkeypatch):
    monkeypatch.setenv("RAILVIB_CACHE_DIR", str(tmp_path))
    monkeypatch.setenv("RAILVIB_TRACK_MODE_CACHE", "off")
    assert mode_cache.cache_folder() is None
    structure = track_structure(track(), None, 0.0, 6.0)
    assert structure.n_modes > 0 and not (tmp_path / "track-modes").exists()
