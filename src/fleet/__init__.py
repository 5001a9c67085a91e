"""fleet: free-form instructions to optimized, interpretable multi-robot schedules, run closed-loop.

The flat public API; data flows one way: language -> model -> schedulers -> execution. The
language, pipeline and execution names are imported on first use, so that `fleet solve` does not
load those layers (0.3-0.8 s of its time limit).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from fleet.errors import ExternalError, FleetError, InfeasibleError, InputError
from fleet.model import (
    Assignment,
    Mission,
    Objective,
    Result,
    Robot,
    Schedule,
    Status,
    Task,
    load_mission,
    load_result,
    read_fjsp,
    save_mission,
)
from fleet.schedulers import solve
from fleet.verify import Report, Violation, verify

if TYPE_CHECKING:
    from fleet.execution import load_scenario, run_mission
    from fleet.language import build_mission
    from fleet.pipeline import Plan, plan

__version__ = "0.1.0"

#: the names imported on first use, and the module that holds each
_LAZY = {"load_scenario": "fleet.execution", "run_mission": "fleet.execution", "build_mission": "fleet.language",
         "Plan": "fleet.pipeline", "plan": "fleet.pipeline"}

__all__ = [
    "Assignment",
    "ExternalError",
    "FleetError",
    "InfeasibleError",
    "InputError",
    "Mission",
    "Objective",
    "Plan",
    "Report",
    "Result",
    "Robot",
    "Schedule",
    "Status",
    "Task",
    "Violation",
    "build_mission",
    "load_mission",
    "load_result",
    "load_scenario",
    "plan",
    "read_fjsp",
    "run_mission",
    "save_mission",
    "solve",
    "verify",
]


def __getattr__(name: str) -> Any:
    home = _LAZY.get(name)
    if home is None:
        raise AttributeError(f"module 'fleet' has no attribute {name!r}")
    value = getattr(importlib.import_module(home), name)
    globals()[name] = value
    return value
