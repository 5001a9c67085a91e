"""The whole method as two calls: `plan` (instruction -> mission -> schedule) and `run_mission`
(closed-loop execution, fleet.execution). Thin compositions of the layers, for scripts and notebooks."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from fleet.language import LLMConfig, Parsed, build_mission
from fleet.model import Mission, Result
from fleet.model.scene import Scene
from fleet.schedulers import solve, solver_name


@dataclass(frozen=True)
class Plan:
    """What `plan` returns: the front-end's reading of the instruction and the schedule."""

    parsed: Parsed
    result: Result

    @property
    def mission(self) -> Mission:
        return self.parsed.mission


def plan(
    instruction: str,
    team: Mission,
    world: Scene | None = None,
    *,
    frontend: str = "offline",
    llm: LLMConfig | None = None,
    allow_partial: bool = False,
    solver: str = "auto",
    time_limit: float = 10.0,
    **solve_options: Any,
) -> Plan:
    """Language front-end then scheduler: the parsed mission and its schedule. A partial reading is
    refused (`fleet.language.PartialReading`) unless `allow_partial`."""
    parsed = build_mission(instruction, team, world, frontend=frontend, llm=llm, allow_partial=allow_partial)
    return Plan(parsed, solve(parsed.mission, solver=solver_name(solver), time_limit=time_limit, **solve_options))
