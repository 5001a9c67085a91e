"""The LLM prompts: fixed templates (prompts/*.txt) with fixed few-shot examples (prompts/examples.json).

The paper uses few-shot prompts for both decomposition and fitness grading. The examples are
built from its two hardware trials (cross-modal points of interest, the leap-frog advance) and
from PARTNR-style households; each carries its team, so tests can check that every answer is a
valid reply for it (tests/language/test_fewshot.py).
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from functools import cache
from importlib import resources
from typing import Any


def _read(name: str) -> str:
    return resources.files("fleet.language").joinpath("prompts", name).read_text(encoding="utf-8")


@cache
def examples() -> dict[str, list[dict[str, Any]]]:
    """{"decomposition": [...], "fitness": [...]}, as shipped."""
    data: dict[str, list[dict[str, Any]]] = json.loads(_read("examples.json"))
    return data


def team_line(robots: list[dict[str, Any]]) -> str:
    return "; ".join(f"{r['id']} ({', '.join(sorted(r['capabilities']))})" for r in robots)


def robots_line(robots: list[dict[str, Any]]) -> str:
    return "; ".join(f"{r['id']}: {json.dumps(r['profile'])} ({', '.join(sorted(r['capabilities']))})" for r in robots)


def tasks_line(tasks: list[dict[str, Any]]) -> str:
    return "; ".join(f"{t['id']} {json.dumps(t['description'])} requires {', '.join(t['capabilities']) or 'nothing'}"
                     for t in tasks)


def _answer(answer: dict[str, Any], key: str) -> str:
    """The example's answer as the model should write it: one item a line."""
    rows = ",\n  ".join(json.dumps(item) for item in answer[key])
    return f'{{"{key}": [\n  {rows}\n]}}'


def decomposition_prompt(*, team: str, locations: list[str], capabilities: list[str], instruction: str,
                         descriptions: Mapping[str, str] | None = None) -> str:
    """The prompt; a location the team describes is listed with what stands there, "poi_2 (a bucket of
    ice)", so an instruction may name it that way."""
    said = descriptions or {}
    places = ", ".join(f"{loc} ({' '.join(said[loc].split())})" if loc in said else loc for loc in locations)
    shots = "\n\n".join(
        f"Example {k}\nTeam: {team_line(ex['team'])}\nLocations: {', '.join(ex['locations'])}\n"
        f"Instruction: {ex['instruction']}\nAnswer:\n{_answer(ex['answer'], 'tasks')}"
        for k, ex in enumerate(examples()["decomposition"], 1))
    return _read("decomposition.txt").format(examples=shots, team=team, locations=places,
                                             capabilities=", ".join(capabilities), instruction=instruction)


def fitness_prompt(*, robots: str, tasks: str, instruction: str) -> str:
    shots = "\n\n".join(
        f"Example {k}\nRobots: {robots_line(ex['robots'])}\nTasks: {tasks_line(ex['tasks'])}\n"
        f"Instruction: {ex['instruction']}\nAnswer:\n{_answer(ex['answer'], 'scores')}"
        for k, ex in enumerate(examples()["fitness"], 1))
    return _read("fitness.txt").format(examples=shots, robots=robots, tasks=tasks, instruction=instruction)
