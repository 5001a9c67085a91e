"""An LLM as the decentralized agent's planner (`decentralized` with `--frontend llm`).

PARTNR's decentralized baseline is one LLM planner per agent that decides, at every step, what to
do next from the instruction and what the agent has observed. With an endpoint configured, each
pick of a decentralized agent's next subtask is such a decision: the model sees the instruction,
its own skills (not the other agent's), the subtask list with what it believes done, and the
objects it knows, and answers one JSON object `{"choice": ID | "wait" | "done"}`. The loop in
`baselines.py` then executes the chosen subtask's skill calls, as it does for the rule-based
picker; a choice whose predecessors are not done, or that needs a skill the agent lacks, is the
model's mistake and plays out as such. An answer that is not one of the allowed choices is asked
again once, quoting the error; after that the step is lost ("wait"), as a malformed action is in
PARTNR.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

SCHEMA: dict[str, Any] = {
    "type": "object",
    "properties": {"choice": {"type": "string"}, "why": {"type": "string"}},
    "required": ["choice", "why"],
    "additionalProperties": False,
}

SYSTEM = (
    "You are the planner of one agent in a household with another agent. You cannot talk to the "
    "other agent and do not know its skills. At each step choose the next subtask for YOUR agent "
    "from the list, or 'wait' to look again later, or 'done' when nothing is left for you. Respect "
    "the instruction's order: a subtask listed after others should wait until they are done. "
    "Never choose a subtask that needs a skill you do not have."
)


@dataclass(frozen=True)
class PickView:
    """What the agent knows when it picks (its own view, partial)."""

    instruction: str
    agent: str
    skills: Sequence[str]
    tasks: Sequence[Mapping[str, Any]]  # {"id", "description", "needs", "after", "believed_done"}
    known_objects: Sequence[str]
    time_s: float


class LLMPicker:
    """Callable picker backed by `fleet.language.llm.LLMClient` (any OpenAI-compatible endpoint)."""

    def __init__(self, config: Any) -> None:
        from fleet.language.llm import LLMClient

        self.client = LLMClient(config)
        self.calls = 0
        self.invalid = 0

    def __call__(self, view: PickView) -> str:
        allowed = [t["id"] for t in view.tasks if not t["believed_done"]]
        messages = [{"role": "system", "content": SYSTEM}, {"role": "user", "content": prompt(view)}]
        for attempt in range(2):
            self.calls += 1
            text, parsed = self.client.complete_json(messages, "fleet_next_subtask", SCHEMA)
            problem = check(parsed, allowed)
            if problem is None:
                return str(parsed["choice"])
            self.invalid += 1
            if attempt == 0:
                messages += [{"role": "assistant", "content": text},
                             {"role": "user", "content": f"That answer cannot be used: {problem}. Answer again."}]
        return "wait"


def prompt(view: PickView) -> str:
    lines = [
        f"Instruction: {view.instruction}",
        f"You are agent {view.agent!r}; your skills: {', '.join(sorted(view.skills))}.",
        f"Time: {view.time_s:.0f} s. Objects you have seen: {', '.join(sorted(view.known_objects)) or 'none yet'}.",
        "Subtasks (id | what | needs | after | you believe it done):",
    ]
    for t in view.tasks:
        after = ", ".join(t["after"]) or "-"
        needs = ", ".join(t["needs"]) or "-"
        lines.append(f"- {t['id']} | {t['description']} | {needs} | {after} | {'yes' if t['believed_done'] else 'no'}")
    lines.append('Reply {"choice": "<subtask id>" or "wait" or "done", "why": "<a few words>"}.')
    return "\n".join(lines)


def check(parsed: Any, allowed: Sequence[str]) -> str | None:
    """None when the answer is usable, else what is wrong with it."""
    if isinstance(parsed, Exception):
        return f"no JSON object ({parsed})"
    if not isinstance(parsed, dict) or not isinstance(parsed.get("choice"), str):
        return 'expected {"choice": "..."}'
    choice = parsed["choice"]
    if choice in ("wait", "done") or choice in allowed:
        return None
    return f"{json.dumps(choice)} is not one of {json.dumps([*allowed, 'wait', 'done'])}"


__all__ = ["SCHEMA", "LLMPicker", "PickView", "check", "prompt"]
