"""fleet: free-form instructions to optimized, interpretable multi-robot schedules, run closed-loop.

The flat public API; data flows one way: language -> model -> schedulers -> execution.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from fleet.execution import load_scenario, run_mission
    from fleet.language import build_mission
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
    from fleet.pipeline import Plan, plan
    from fleet.schedulers import solve

# Eager: the submodule fleet.verify would otherwise shadow the function of the same name.
from fleet.errors import ExternalError, FleetError, InfeasibleError, InputError
from fleet.verify import Report, Violation, verify

#: where each public name lives; imported on first use, so `import fleet.model` (and `fleet solve`,
#: which needs neither the language front-end nor the execution layer) does not load them all
_HOME = {
    **dict.fromkeys(("load_scenario", "run_mission"), "fleet.execution"),
    "build_mission": "fleet.language",
    **dict.fromkeys(("Assignment", "Mission", "Objective", "Result", "Robot", "Schedule", "Status", "Task",
                     "load_mission", "load_result", "read_fjsp", "save_mission"), "fleet.model"),
    **dict.fromkeys(("Plan", "plan"), "fleet.pipeline"),
    "solve": "fleet.schedulers",
}


def __getattr__(name: str) -> Any:
    home = _HOME.get(name)
    if home is None:
        raise AttributeError(f"module 'fleet' has no attribute {name!r}")
    value = getattr(importlib.import_module(home), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_HOME})


__version__ = "0.1.0"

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
