"""The LLM back-end: decomposition and fitness prompts, validation, re-asks, mission assembly.

Whatever the model gets wrong is the model's fault, not the user's: a reply that fails the schema,
the meaning checks or the mission's own rules (fleet.model.validate) is sent back with every
error for another try, and after the last re-ask the ExternalError (exit 3) names the reply.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from pydantic import BaseModel, ValidationError

from fleet.errors import InputError
from fleet.language.assemble import locations_for
from fleet.language.fewshot import decomposition_prompt, fitness_prompt, robots_line, tasks_line, team_line
from fleet.language.fitness import mask_and_normalize
from fleet.language.llm import InvalidReply, LLMClient, LLMConfig, one_line
from fleet.language.llm_grounding import ground_actions
from fleet.language.parsed import Parsed, mission_from_graph, mission_name
from fleet.language.skills import MIN_DURATION_S, canonical, spell
from fleet.language.spec import SCHEMAS, FitnessReply, TaskGraph, check_fitness, check_task_graph, team_schema
from fleet.model import FrozenDict, Mission
from fleet.model.scene import Scene


def clean_text(data: Any) -> Any:
    """The reply's strings with lone surrogates ("\\udce9" in JSON) replaced, so nothing
    downstream (YAML, SVG, a terminal) fails to encode them."""
    if isinstance(data, str):
        return data.encode("utf-8", "replace").decode("utf-8")
    if isinstance(data, list):
        return [clean_text(v) for v in data]
    if isinstance(data, dict):
        return {clean_text(k): clean_text(v) for k, v in data.items()}
    return data


def _schema_errors(exc: ValidationError, data: Any) -> list[str]:
    out = []
    for e in exc.errors():
        loc = e["loc"]
        where = ".".join(str(p) for p in loc)
        if len(loc) >= 2 and isinstance(loc[1], int) and isinstance(data, dict):
            items = data.get(str(loc[0]))
            item = items[loc[1]] if isinstance(items, list) and loc[1] < len(items) else None
            name = item.get("id") or item.get("task") if isinstance(item, dict) else None
            where = f"{loc[0]}[{loc[1]}]" + (f" ({one_line(name, 60)})" if isinstance(name, str) else "") \
                + "".join(f".{p}" for p in loc[2:])
        out.append(f"{where}: {e['msg']}")
    return out


def _ask(client: LLMClient, kind: str, text: str, schema: dict[str, Any],
         checker: Callable[[Any], list[str]], reasks: int) -> BaseModel:
    name, model = SCHEMAS[kind]
    messages: list[dict[str, str]] = [{"role": "user", "content": text}]
    errors: list[str] = []
    for _ in range(reasks + 1):
        content, data = client.complete_json(messages, name, schema)
        if isinstance(data, Exception):
            errors = [f"the reply is not a JSON object: {data}"]
        else:
            data = clean_text(data)
            try:
                parsed = model.model_validate(data)
                errors = checker(parsed)
            except ValidationError as exc:
                errors = _schema_errors(exc, data)
            if not errors:
                return parsed
        messages = [*messages, {"role": "assistant", "content": content},
                    {"role": "user", "content": "Your reply has these errors:\n" + "\n".join(f"- {e}" for e in errors[:20])
                     + "\nReturn the corrected JSON object only."}]
    shown = "; ".join(errors[:3]) + (f" (and {len(errors) - 3} more)" if len(errors) > 3 else "")
    raise InvalidReply(one_line(f"the LLM's {name} reply is still invalid after {reasks} re-ask(s): {shown}", 500))


def _task_rows(graph: TaskGraph, team: Mission, warnings: list[str]) -> list[dict[str, Any]]:
    tasks: list[dict[str, Any]] = []
    for t in graph.tasks:
        d = t.duration
        if d < MIN_DURATION_S:
            warnings.append(f"task {t.id!r}: duration {d:g} clamped to {MIN_DURATION_S:g} s")
            d = MIN_DURATION_S
        # canonical names the LLM used -> the team's own spelling
        tasks.append({**t.model_dump(), "duration": d,
                      "capabilities": sorted({spell(canonical(c), team) for c in t.capabilities})})
    return tasks


def build_with_llm(instruction: str, team: Mission, world: Scene | None, config: LLMConfig) -> Parsed:
    client = LLMClient(config)
    locs = list(locations_for(team, world, {}))
    caps = sorted({c for r in team.robots for c in r.capabilities})
    resources = sorted(set(team.resources) | set(locs))
    robots = [{"id": r.id, "capabilities": sorted(r.capabilities), "profile": r.profile} for r in team.robots]
    text = decomposition_prompt(team=team_line(robots), locations=locs, capabilities=caps, instruction=instruction,
                                descriptions=team.descriptions)
    built: dict[str, Any] = {}

    def check_graph(g: TaskGraph) -> list[str]:
        errors = check_task_graph(g, caps, locs, resources, robots=[r.capabilities for r in team.robots])
        if errors:
            return errors
        warnings: list[str] = []
        tasks = _task_rows(g, team, warnings)
        try:  # the mission's own rules, as the model's errors (the team file is not at fault)
            built["mission"] = mission_from_graph(tasks, team, world, name=mission_name(instruction), warnings=warnings)
        except InputError as exc:
            return [f"{exc.field}: {exc.bare}" if exc.field else exc.bare]
        built["tasks"], built["warnings"] = tasks, warnings
        return []

    schema = team_schema("decomposition", capabilities=caps, locations=locs, resources=resources)
    _ask(client, "decomposition", text, schema, check_graph, config.reasks)
    m: Mission = built["mission"]
    tasks: list[dict[str, Any]] = built["tasks"]
    warnings: list[str] = built["warnings"]
    ftext = fitness_prompt(robots=robots_line(robots), tasks=tasks_line(tasks), instruction=instruction)
    fschema = team_schema("fitness", robots=m.robot_ids, tasks=m.task_ids)
    reply = _ask(client, "fitness", ftext, fschema, lambda f: check_fitness(f, m.robot_ids, m.task_ids), config.reasks)
    assert isinstance(reply, FitnessReply)
    raw: dict[str, dict[str, float]] = {}
    for s in reply.scores:
        raw.setdefault(s.robot, {})[s.task] = s.score
    fit = mask_and_normalize(raw, m, warnings)
    m = m.replace(fitness=FrozenDict({r: FrozenDict(row) for r, row in fit.items()}))
    actions = _actions(tasks)
    if world is not None:
        actions.update(ground_actions(tasks, team, world, warnings))
    return Parsed(m, (), tuple(warnings), client.usage.to_dict(), tuple(tasks), actions)


def _actions(tasks: list[dict[str, Any]]) -> dict[str, list[dict[str, Any]]]:
    """Skill calls that follow from an LLM task alone: going somewhere and inspecting it. Tasks on
    objects (moves, state changes) need object ids the graph does not carry, so they get none."""
    out: dict[str, list[dict[str, Any]]] = {}
    for t in tasks:
        skills = {canonical(c) for c in t["capabilities"]}
        loc = t["location"]
        if loc is None:
            continue
        inspect = [k for k in ("inspect_visual", "inspect_thermal") if k in skills]
        if inspect:
            out[t["id"]] = [{"skill": "navigate", "args": {"target": loc}}] + [{"skill": k, "args": {"target": loc}} for k in inspect]
        elif skills <= {"navigate"}:
            out[t["id"]] = [{"skill": "navigate", "args": {"target": loc}}]
    return out
