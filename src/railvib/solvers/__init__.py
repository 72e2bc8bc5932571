"""Time integration of the coupled system and closed-form reference solutions."""

from .effective_operator import EffectiveOperator
from .newmark import (
    RunGrid,
    State,
    StateBlock,
    StateStream,
    initial_state,
    integrate,
    run_grid,
    static_state,
)
from .time_step import (
    StepLimit,
    checked_time_step,
    default_time_step,
    highest_frequency,
    time_step_limits,
)
from .transform import PiecewiseLinear, PoleResidue, pole_residue, vehicle_response

__all__ = [
    "EffectiveOperator",
    "PiecewiseLinear",
    "PoleResidue",
    "RunGrid",
    "State",
    "StepLimit",
    "StateBlock",
    "StateStream",
    "checked_time_step",
    "default_time_step",
    "highest_frequency",
    "initial_state",
    "integrate",
    "pole_residue",
    "run_grid",
    "static_state",
    "time_step_limits",
    "vehicle_response",
]
