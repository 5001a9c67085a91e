"""Per-robot executors: turn one assigned subtask into a list of verified skill calls.

The deterministic agent derives the calls from the task's structured fields (location ->
navigate; a perception capability -> the matching inspect skill; otherwise a timed generic `work`
step), or takes the language front-end's calls for the task when it gave some. The LLM agent
(the paper's ConceptAgent role) runs a tool-use loop over an OpenAI-compatible endpoint: it may
call only the skills, each call is validated (schema, capability, preconditions on a trial copy of
the world) and rejected with the reason when invalid, and it must finish with a fixed JSON answer.
"""

from __future__ import annotations

import copy
import itertools
import json
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from fleet.errors import InputError
from fleet.execution.household import apply as household_apply
from fleet.execution.skills import (
    SKILLS,
    SkillCall,
    capable,
    check,
    nominal_duration,
    tool_definitions,
    validate_call,
    work_seconds,
)
from fleet.model.mission import Robot, Task

if TYPE_CHECKING:
    from fleet.execution.world import World

#: Which skill does the work of a task that requires this capability.
PERCEPTION = {"thermal_qa": "inspect_thermal", "inspect_thermal": "inspect_thermal",
              "visual_qa": "inspect_visual", "inspect_visual": "inspect_visual"}

#: The LLM agent's final answer must match this schema (strict-mode compatible).
FINAL_SCHEMA: dict[str, Any] = {
    "type": "object",
    "properties": {"status": {"type": "string", "enum": ["done", "cannot"]}, "summary": {"type": "string"}},
    "required": ["status", "summary"],
    "additionalProperties": False,
}


@dataclass
class AgentPlan:
    calls: list[SkillCall]
    invalid_calls: int = 0  # calls the agent proposed that were rejected
    rejected: list[str] = field(default_factory=list)
    fallback: str = ""  # why the deterministic derivation was used instead

    def to_dict(self) -> dict[str, Any]:
        return {"calls": [c.to_dict() for c in self.calls], "invalid_calls": self.invalid_calls,
                "rejected": self.rejected, "fallback": self.fallback}


class Agent(Protocol):
    name: str

    def plan(self, task: Task, robot: Robot, world: World, duration: float,
             actions: Sequence[Mapping[str, Any]] | None = None) -> AgentPlan: ...


def fit_durations(calls: list[SkillCall], robot: Robot, world: World, duration: float, task: str) -> list[SkillCall]:
    """Give every non-navigate call an explicit `seconds` so that the task, the drives between its
    calls included (a move's carry), takes its planned duration: the mission's duration is the
    contract, skill times only split what the drives leave (`work_seconds`)."""
    work = [i for i, c in enumerate(calls) if c.skill != "navigate"]
    if not work:
        return calls
    fixed = [max(nominal_duration(calls[i], robot, world), 0.0) for i in work]
    total = sum(fixed)
    pool = work_seconds(duration, _inner_drive_s(calls, robot, world, task), total)
    out = list(calls)
    for i, f in zip(work, fixed, strict=True):
        share = pool * (f / total if total > 0 else 1.0 / len(work))
        out[i] = SkillCall(calls[i].skill, {**calls[i].args, "seconds": round(share, 6)})
    return out


def _inner_drive_s(calls: list[SkillCall], robot: Robot, world: World, task: str) -> float:
    """Seconds of the drives between a task's calls (a move's carry). Measured once, when the task
    is first planned: later plans (after its fetch ran ahead, or a retry) start where it got to."""
    metres = world.drive_m.get(task)
    if metres is None:
        targets = [str(c.args.get("target")) for c in calls if c.skill == "navigate"]
        hh = world.household
        if hh is not None:
            metres = hh.inner_drive_m(targets)
        else:
            m = world.mission
            known = [t for t in targets if t in m.location_ids]
            metres = sum(m.distance(a, b) for a, b in itertools.pairwise(known))
        world.drive_m[task] = metres
    return metres / robot.speed


class DeterministicAgent:
    name = "deterministic"

    def plan(self, task: Task, robot: Robot, world: World, duration: float,
             actions: Sequence[Mapping[str, Any]] | None = None) -> AgentPlan:
        calls: list[SkillCall] = []
        given = [SkillCall.from_dict(a) for a in actions or ()]
        # Calls that begin with their own drive go there first (pick at A, then place at the
        # task's location B); otherwise the task is done at its location.
        if task.location is not None and not (given and given[0].skill == "navigate"):
            calls.append(SkillCall("navigate", {"target": task.location}))
        if given:
            calls.extend(given)
        else:
            calls.extend(derive_work(task, robot))
        again = world.tasks[task.id].attempts > 0 if task.id in world.tasks else False
        hh = world.household
        held = hh.holding.get(robot.id) if hh is not None else None
        if held is not None and any(c.skill == "pick" and c.args.get("object") == held for c in calls):
            # it fetched the object ahead (or before a cut-short start): the rest keeps its share
            return AgentPlan(resume(fit_durations(calls, robot, world, duration, task.id), robot, world))
        return AgentPlan(fit_durations(resume(calls, robot, world) if again else calls, robot, world, duration, task.id))


def resume(calls: list[SkillCall], robot: Robot, world: World) -> list[SkillCall]:
    """A task started again (after a failure or an interruption) continues from the world as it
    is: what it already did is a fact. When an object it places is already where the place puts
    it and every state change before that place holds, the task goes on after that place (closing
    the fridge is all that is left); when the robot
    still holds the object it was to pick, it skips the fetch: every call up to the pick and the
    calls right after it at the object's place (closing the cabinet it came from), up to the next
    drive."""
    hh = world.household
    if hh is None:
        return calls
    for i in range(len(calls) - 1, -1, -1):
        if _done(calls[i], hh) and all(_done(c, hh) for c in calls[:i] if c.skill in STATE_EFFECTS):
            return calls[i + 1:]
    held = hh.holding.get(robot.id)
    if held is None:
        return calls
    for i, c in enumerate(calls):
        if c.skill == "pick" and c.args.get("object") == held:
            j = i + 1
            while j < len(calls) and calls[j].skill != "navigate":
                j += 1
            return calls[j:]
    return calls


#: Calls whose effect is an object's state, and the flag it leaves set.
STATE_EFFECTS = {"clean": ("is_clean", True), "fill": ("is_filled", True), "power_on": ("is_powered_on", True),
                 "power_off": ("is_powered_on", False)}


def _done(call: SkillCall, hh: Any) -> bool:
    """The world already shows the call's effect: a place whose object is where it puts it (not a
    placement next to something, which may need redoing), or a state change that holds."""
    obj, target = call.args.get("object"), call.args.get("target")
    if call.skill == "place" and isinstance(obj, str) and obj in hh.placement and not call.args.get("next_to"):
        p = hh.placement[obj]
        rel = "floor" if target in hh.scene.room_index else call.args.get("relation", "on")
        return (p.relation, p.target) == (rel, target)
    if call.skill in STATE_EFFECTS and isinstance(target, str):
        flag, value = STATE_EFFECTS[call.skill]
        return hh.flag(target, flag) is value
    return False


def derive_work(task: Task, robot: Robot) -> list[SkillCall]:
    """The work step(s) of a task from its required capabilities."""
    target = task.location or task.id
    skills = sorted({PERCEPTION[c] for c in task.requires if c in PERCEPTION})
    if skills:
        return [SkillCall(s, {"target": target}) for s in skills if capable(robot, s)] or [SkillCall("work", {})]
    return [SkillCall("work", {})]


SYSTEM_PROMPT = """You control one robot of a team. Carry out the subtask you are given by calling the
robot's skills (the tools), one call at a time, in order. Only the listed tools exist. Each call is
checked; a rejected call comes back with the reason and does nothing. When the subtask is complete,
or cannot be done, reply without a tool call with exactly this JSON and nothing else:
{"status": "done" | "cannot", "summary": "<one sentence>"}"""


class LLMAgent:
    """Tool-use loop over any OpenAI-compatible Chat Completions endpoint."""

    name = "llm"

    def __init__(self, base_url: str, model: str, api_key: str = "none", max_steps: int = 12, timeout: float = 30.0) -> None:
        import openai

        self.model = model
        self.max_steps = max_steps
        self.client = openai.OpenAI(base_url=base_url, api_key=api_key or "none", timeout=timeout, max_retries=1)

    @classmethod
    def from_env(cls, base_url: str | None = None, model: str | None = None, api_key: str | None = None) -> LLMAgent:
        base_url = base_url or os.environ.get("FLEET_LLM_BASE_URL")
        model = model or os.environ.get("FLEET_LLM_MODEL")
        api_key = api_key or os.environ.get("FLEET_LLM_API_KEY", "none")
        if not base_url:
            raise InputError("--agent llm needs an endpoint: set FLEET_LLM_BASE_URL", field="agent")
        if not model:
            raise InputError("--agent llm needs a model: set FLEET_LLM_MODEL", field="agent")
        return cls(base_url, model, api_key)

    def plan(self, task: Task, robot: Robot, world: World, duration: float,
             actions: Sequence[Mapping[str, Any]] | None = None) -> AgentPlan:
        import openai

        allowed = frozenset(s for s in SKILLS if capable(robot, s))
        trial = _trial(world, robot.id)
        brief = {
            "robot": {"id": robot.id, "capabilities": sorted(robot.capabilities), "at": world.robots[robot.id].location},
            "subtask": {"id": task.id, "description": task.description, "location": task.location,
                        "requires": sorted(task.requires), "duration_s": duration},
            "suggested_calls": list(actions or []),
        }
        messages: list[dict[str, Any]] = [
            {"role": "system", "content": SYSTEM_PROMPT},
            {"role": "user", "content": json.dumps(brief)},
        ]
        accepted: list[SkillCall] = []
        out = AgentPlan([])
        try:
            for _ in range(self.max_steps):
                resp = self.client.chat.completions.create(  # type: ignore[call-overload]
                    model=self.model, messages=messages, tools=tool_definitions(allowed), tool_choice="auto", temperature=0,
                )
                msg = resp.choices[0].message
                tool_calls = list(msg.tool_calls or [])
                if not tool_calls:
                    answer, why = _final_answer(msg.content)
                    if why:
                        out.invalid_calls += 1
                        out.rejected.append(why)
                        messages.append({"role": "assistant", "content": msg.content or ""})
                        messages.append({"role": "user", "content": f"Invalid final answer: {why}. Reply with the JSON only."})
                        continue
                    if answer["status"] == "cannot" or not accepted:
                        out.fallback = f"agent answered {answer['status']!r} with {len(accepted)} accepted call(s)"
                    break
                messages.append({"role": "assistant", "content": msg.content or "", "tool_calls": [
                    {"id": tc.id, "type": "function", "function": {"name": tc.function.name, "arguments": tc.function.arguments}}
                    for tc in tool_calls
                ]})
                for tc in tool_calls:
                    reason = self._accept(tc.function.name, tc.function.arguments, allowed, robot, trial, accepted)
                    if reason:
                        out.invalid_calls += 1
                        out.rejected.append(f"{tc.function.name}: {reason}")
                    messages.append({"role": "tool", "tool_call_id": tc.id,
                                     "content": json.dumps({"ok": not reason, **({"error": reason} if reason else {})})})
            else:
                out.fallback = f"no final answer after {self.max_steps} steps"
        except openai.OpenAIError as exc:
            out.fallback = f"endpoint failed: {type(exc).__name__}: {exc}"
        if out.fallback and not accepted:
            out.calls = DeterministicAgent().plan(task, robot, world, duration, actions).calls
            return out
        out.calls = fit_durations(_with_travel(task, accepted), robot, world, duration, task.id)
        return out

    def _accept(self, name: str, raw_args: str, allowed: frozenset[str], robot: Robot, trial: World,
                accepted: list[SkillCall]) -> str:
        if name not in allowed:
            return f"not a skill of {robot.id}" if name in SKILLS else "no such skill"
        try:
            args = json.loads(raw_args or "{}")
        except json.JSONDecodeError as exc:
            return f"arguments are not JSON: {exc.msg}"
        call = SkillCall(name, args if isinstance(args, dict) else {})
        why = validate_call({"skill": name, "args": args})
        if why:
            return why
        outcome = check(call, robot, trial)
        if not outcome:
            return outcome.reason
        _advance_trial(trial, robot.id, call)
        accepted.append(call)
        return ""


def _final_answer(content: str | None) -> tuple[dict[str, Any], str]:
    text = (content or "").strip()
    try:
        data = json.loads(text)
    except json.JSONDecodeError:
        return {}, "not JSON"
    if not isinstance(data, dict) or set(data) != {"status", "summary"}:
        return {}, "needs exactly the keys status and summary"
    if data["status"] not in ("done", "cannot") or not isinstance(data["summary"], str):
        return {}, "status must be 'done' or 'cannot' and summary a string"
    return data, ""


def _with_travel(task: Task, calls: list[SkillCall]) -> list[SkillCall]:
    """The coordinator drives to the task's location first; keep that leg at the front."""
    if task.location is None:
        return calls
    lead = SkillCall("navigate", {"target": task.location})
    if calls and calls[0] == lead:
        return calls
    return [lead, *calls]


def _trial(world: World, robot: str) -> World:
    """A copy of the world on which the agent's proposed calls are tried out."""
    trial = copy.copy(world)
    trial.robots = dict(world.robots)
    trial.robots[robot] = copy.copy(world.robots[robot])
    trial.household = None if world.household is None else world.household.snapshot()
    return trial


def _advance_trial(trial: World, robot: str, call: SkillCall) -> None:
    rs = trial.robots[robot]
    if call.skill == "navigate" and call.args["target"] in trial.mission.location_ids:
        rs.location = call.args["target"]
        rs.xy = trial.xy_of(rs.location)
    if trial.household is not None and call.skill not in ("work", "wait"):
        target = call.args.get("target")
        if call.skill != "navigate" or target in trial.household.scene.room_index or \
                target in trial.household.scene.furniture_index or target in trial.household.scene.object_index:
            household_apply(trial.household, robot, call.skill, call.args)


def make_agent(kind: str) -> Agent:
    if kind == "deterministic":
        return DeterministicAgent()
    if kind == "llm":
        return LLMAgent.from_env()
    raise InputError(f"unknown agent {kind!r}; choose deterministic or llm", field="agent")
