"""Studies: sweeps over speed, trains and scenario fields, and studies at scale (designs,
executors, a resumable store, statistics): maps of simulate."""

from .batched import batch_obstacle, batched_speed_summary, is_batchable
from .coupled_batch import coupled_batch_obstacle, coupled_speed_summary
from .fields import with_field
from .runner import StudyRun, assemble, run_study
from .specs import expand_trains, parse_vary
from .store import MemoryStore, StudyStore
from .study import FactorDesign, Study, StudyCase
from .sweep import Case, case_summary, cases, run_case, sweep

__all__ = [
    "Case",
    "FactorDesign",
    "MemoryStore",
    "Study",
    "StudyCase",
    "StudyRun",
    "StudyStore",
    "assemble",
    "batch_obstacle",
    "batched_speed_summary",
    "case_summary",
    "coupled_batch_obstacle",
    "coupled_speed_summary",
    "cases",
    "expand_trains",
    "is_batchable",
    "parse_vary",
    "run_case",
    "run_study",
    "sweep",
    "with_field",
]
