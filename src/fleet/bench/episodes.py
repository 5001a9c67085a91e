"""Benchmark episodes in the `fleet-episode/1` format (docs/evaluation.md, section 3): reader and writer.

A suite is JSON Lines (one episode per line) or a JSON file `{"episodes": [...]}`; a file holding
one episode object is read as a suite of one. Every rejection is an InputError naming the file
(and line), the field and the episode id.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fleet.bench.evaluation import (
    CONSTRAINT_TYPES,
    MODES,
    PREDICATE_ARGS,
    RELATIONS,
    STATE_PREDICATES,
    Constraint,
    Dependency,
    Evaluation,
    Proposition,
    categories_of,
)
from fleet.errors import InputError
from fleet.execution.household import SKILLS, TYPE_SKILLS
from fleet.model.io import read_text
from fleet.model.scene import Scene, scene_from_dict

FORMAT = "fleet-episode/1"
CATEGORIES = ("constraint_free", "spatial", "temporal", "heterogeneous")
TOP_KEYS = ("format", "episode_id", "categories", "instruction", "scene", "agents", "evaluation", "budget")
REQUIRED = ("format", "episode_id", "instruction", "scene", "agents", "evaluation")
DEFAULT_BUDGET = {"max_sim_time_s": 1800.0, "max_actions_per_agent": 60}


@dataclass(frozen=True)
class AgentSpec:
    id: str
    type: str
    start: str
    skills: tuple[str, ...] | None = None  # explicit list replaces the type's

    @property
    def skill_set(self) -> frozenset[str]:
        return frozenset(self.skills) if self.skills is not None else TYPE_SKILLS[self.type]

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"id": self.id, "type": self.type, "start": self.start}
        if self.skills is not None:
            out["skills"] = list(self.skills)
        return out


@dataclass(frozen=True)
class Budget:
    max_sim_time_s: float = 1800.0
    max_actions_per_agent: int = 60


@dataclass(frozen=True)
class Episode:
    episode_id: str
    instruction: str
    scene: Scene
    agents: tuple[AgentSpec, ...]
    evaluation: Evaluation
    categories: tuple[str, ...] = ()
    budget: Budget = Budget()
    extras: Mapping[str, Any] = field(default_factory=dict)  # the x_ keys, kept verbatim
    source: str | None = field(default=None, compare=False)

    @property
    def agent_index(self) -> Mapping[str, AgentSpec]:
        return {a.id: a for a in self.agents}

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "format": FORMAT,
            "episode_id": self.episode_id,
            "categories": list(self.categories),
            "instruction": self.instruction,
            "scene": self.scene.to_dict(),
            "agents": [a.to_dict() for a in self.agents],
            "evaluation": self.evaluation.to_dict(),
            "budget": {"max_sim_time_s": self.budget.max_sim_time_s,
                       "max_actions_per_agent": self.budget.max_actions_per_agent},
        }
        out.update(self.extras)
        return out


# -- reading ----------------------------------------------------------------------------------


class _Ctx:
    def __init__(self, source: str | None, eid: str) -> None:
        self.source = source
        self.eid = eid

    def err(self, fld: str, message: str) -> InputError:
        return InputError(f"episode {self.eid!r}: {message}", source=self.source, field=fld)


def _is_int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _is_num(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def episode_from_dict(data: Any, source: str | None = None) -> Episode:
    if not isinstance(data, dict):
        raise InputError(f"an episode must be a JSON object, got {type(data).__name__}", source=source)
    eid_raw = data.get("episode_id")
    eid = eid_raw if isinstance(eid_raw, str) and eid_raw else "?"
    ctx = _Ctx(source, eid)
    for key in data:
        if key not in TOP_KEYS and not (isinstance(key, str) and key.startswith("x_")):
            raise ctx.err(str(key), "unknown top-level field (extensions must start with 'x_')")
    for key in REQUIRED:
        if key not in data:
            raise ctx.err(key, "required field is missing")
    if data["format"] != FORMAT:
        raise ctx.err("format", f"expected {FORMAT!r}, got {data['format']!r}")
    if not isinstance(eid_raw, str) or not eid_raw:
        raise ctx.err("episode_id", f"must be a non-empty string, got {eid_raw!r}")
    if not isinstance(data["instruction"], str) or not data["instruction"].strip():
        raise ctx.err("instruction", "must be a non-empty string")
    try:
        scene = scene_from_dict(data["scene"], source=None, where="scene")
    except InputError as exc:
        raise ctx.err(exc.field or "scene", _bare(exc)) from None
    agents = _agents(ctx, data["agents"], scene)
    evaluation = _evaluation(ctx, data["evaluation"], scene)
    if "categories" in data:
        cats = data["categories"]
        if not isinstance(cats, list) or not all(isinstance(c, str) for c in cats):
            raise ctx.err("categories", "must be a list of strings")
        for i, c in enumerate(cats):
            if c not in CATEGORIES:
                raise ctx.err(f"categories[{i}]", f"unknown category {c!r}; known: {', '.join(CATEGORIES)}")
        categories = tuple(cats)
    else:
        categories = tuple(categories_of(evaluation))
    budget = _budget(ctx, data.get("budget", {}))
    extras = {k: v for k, v in data.items() if k.startswith("x_")}
    return Episode(eid, data["instruction"], scene, agents, evaluation, categories, budget, extras, source)


def _bare(exc: InputError) -> str:
    text = str(exc)
    if exc.field and text.startswith(f"{exc.field}: "):
        return text[len(exc.field) + 2 :]
    return text


def _agents(ctx: _Ctx, raw: Any, scene: Scene) -> tuple[AgentSpec, ...]:
    if not isinstance(raw, list) or not raw:
        raise ctx.err("agents", "must be a non-empty list")
    out: list[AgentSpec] = []
    seen: set[str] = set()
    for i, a in enumerate(raw):
        where = f"agents[{i}]"
        if not isinstance(a, dict):
            raise ctx.err(where, "each agent must be an object")
        extra = set(a) - {"id", "type", "start", "skills"}
        if extra:
            raise ctx.err(f"{where}.{sorted(extra)[0]}", "unknown field")
        aid = a.get("id")
        if not isinstance(aid, str) or not aid:
            raise ctx.err(f"{where}.id", f"must be a non-empty string, got {aid!r}")
        where = f"agents[{aid}]"
        if aid in seen:
            raise ctx.err(f"{where}.id", "duplicate agent id")
        seen.add(aid)
        if a.get("type") not in TYPE_SKILLS:
            raise ctx.err(f"{where}.type", f"unknown agent type {a.get('type')!r}; known: {', '.join(TYPE_SKILLS)}")
        start = a.get("start")
        if not isinstance(start, str) or (start not in scene.room_index and start not in scene.furniture_index):
            raise ctx.err(f"{where}.start", f"must be a room or furniture id of the scene, got {start!r}")
        skills = None
        if "skills" in a:
            sk = a["skills"]
            if not isinstance(sk, list) or not all(isinstance(s, str) for s in sk):
                raise ctx.err(f"{where}.skills", "must be a list of skill names")
            for s in sk:
                if s not in SKILLS:
                    raise ctx.err(f"{where}.skills", f"unknown skill {s!r}; known: {', '.join(SKILLS)}")
            skills = tuple(sk)
        out.append(AgentSpec(aid, a["type"], start, skills))
    return tuple(out)


def _budget(ctx: _Ctx, raw: Any) -> Budget:
    if not isinstance(raw, dict):
        raise ctx.err("budget", "must be an object")
    extra = set(raw) - set(DEFAULT_BUDGET)
    if extra:
        raise ctx.err(f"budget.{sorted(extra)[0]}", "unknown field")
    t = raw.get("max_sim_time_s", DEFAULT_BUDGET["max_sim_time_s"])
    if not _is_num(t) or t <= 0:
        raise ctx.err("budget.max_sim_time_s", f"must be a positive number, got {t!r}")
    n = raw.get("max_actions_per_agent", DEFAULT_BUDGET["max_actions_per_agent"])
    if not _is_int(n) or n <= 0:
        raise ctx.err("budget.max_actions_per_agent", f"must be a positive integer, got {n!r}")
    return Budget(float(t), int(n))


_HANDLE_KIND = {
    "object_handles": "object",
    "receptacle_handles": "furniture",
    "room_ids": "room",
    "entity_handles_a": "entity",
    "entity_handles_b": "entity",
}


def _handles(ctx: _Ctx, where: str, value: Any, kind: str, scene: Scene) -> list[str]:
    if not isinstance(value, list) or not value or not all(isinstance(h, str) for h in value):
        raise ctx.err(where, f"must be a non-empty list of handles, got {value!r}")
    for h in value:
        ok = {
            "object": h in scene.object_index,
            "furniture": h in scene.furniture_index,
            "room": h in scene.room_index,
            "entity": h in scene.object_index or h in scene.furniture_index,
            "stateful": h in scene.object_index or h in scene.furniture_index,
        }[kind]
        if not ok:
            noun = {"entity": "object or furniture", "stateful": "object or furniture"}.get(kind, kind)
            raise ctx.err(where, f"unknown {noun} handle {h!r}")
    return list(value)


def _proposition(ctx: _Ctx, i: int, raw: Any, scene: Scene) -> Proposition:
    where = f"evaluation.propositions[{i}]"
    if not isinstance(raw, dict) or set(raw) != {"function_name", "args"}:
        raise ctx.err(where, "must be an object with exactly 'function_name' and 'args'")
    name = raw["function_name"]
    if name not in PREDICATE_ARGS:
        raise ctx.err(f"{where}.function_name", f"unknown predicate {name!r}; known: {', '.join(PREDICATE_ARGS)}")
    args = raw["args"]
    if not isinstance(args, dict):
        raise ctx.err(f"{where}.args", "must be an object")
    allowed = PREDICATE_ARGS[name]
    for k in args:
        if k not in allowed:
            raise ctx.err(f"{where}.args.{k}", f"not an argument of {name}; allowed: {', '.join(allowed)}")
    out: dict[str, Any] = {}
    for k in allowed:
        if k in ("number", "l2_threshold") or k.startswith("is_same"):
            continue
        if k not in args:
            raise ctx.err(f"{where}.args.{k}", "required argument is missing")
        if k == "*args":
            groups = args[k]
            if not isinstance(groups, list) or not groups:
                raise ctx.err(f"{where}.args.*args", "must be a non-empty list of handle lists")
            out[k] = [_handles(ctx, f"{where}.args.*args[{g}]", grp, "entity", scene) for g, grp in enumerate(groups)]
        else:
            kind = "stateful" if name in STATE_PREDICATES else _HANDLE_KIND[k]
            out[k] = _handles(ctx, f"{where}.args.{k}", args[k], kind, scene)
    number = args.get("number", 1)
    if name == "is_clustered" and isinstance(number, list):
        if len(number) != len(out["*args"]) or not all(_is_int(n) and n >= 1 for n in number):
            raise ctx.err(f"{where}.args.number", "must list one positive integer per *args group")
    elif not _is_int(number) or number < 1:
        raise ctx.err(f"{where}.args.number", f"must be a positive integer, got {number!r}")
    out["number"] = number
    for k in allowed:
        if k.startswith("is_same") and k in args:
            if not isinstance(args[k], bool):
                raise ctx.err(f"{where}.args.{k}", f"must be true or false, got {args[k]!r}")
            out[k] = args[k]
    if "l2_threshold" in args:
        if not _is_num(args["l2_threshold"]) or args["l2_threshold"] <= 0:
            raise ctx.err(f"{where}.args.l2_threshold", "must be a positive number")
        out["l2_threshold"] = args["l2_threshold"]
    if name in STATE_PREDICATES:
        flag = STATE_PREDICATES[name][0]
        for h in out["object_handles"]:
            states = scene.object_index[h].states if h in scene.object_index else scene.furniture_index[h].states
            if flag not in states:
                raise ctx.err(f"{where}.args.object_handles",
                              f"{h!r} does not afford {flag} (list it in the scene's states)")
    if isinstance(number, int) and name not in ("is_clustered",):
        first = out[allowed[0]]
        if number > len(first):
            raise ctx.err(f"{where}.args.number", f"needs {number} distinct handles but {allowed[0]} lists {len(first)}")
    return Proposition(name, out)


def _indices(ctx: _Ctx, where: str, value: Any, n: int, *, allow_empty: bool = False) -> tuple[int, ...]:
    if not isinstance(value, list) or (not value and not allow_empty):
        raise ctx.err(where, f"must be a{'' if allow_empty else ' non-empty'} list of proposition indices")
    for v in value:
        if not _is_int(v) or not 0 <= v < n:
            raise ctx.err(where, f"proposition index {v!r} out of range (there are {n} propositions)")
    return tuple(value)


def _evaluation(ctx: _Ctx, raw: Any, scene: Scene) -> Evaluation:
    if not isinstance(raw, dict):
        raise ctx.err("evaluation", "must be an object")
    extra = set(raw) - {"propositions", "dependencies", "constraints"}
    if extra:
        raise ctx.err(f"evaluation.{sorted(extra)[0]}", "unknown field")
    props_raw = raw.get("propositions")
    if not isinstance(props_raw, list) or not props_raw:
        raise ctx.err("evaluation.propositions", "must be a non-empty list")
    props = tuple(_proposition(ctx, i, p, scene) for i, p in enumerate(props_raw))
    n = len(props)
    deps: list[Dependency] = []
    deps_raw = raw.get("dependencies", [])
    if not isinstance(deps_raw, list):
        raise ctx.err("evaluation.dependencies", "must be a list")
    for i, d in enumerate(deps_raw):
        where = f"evaluation.dependencies[{i}]"
        keys = {"proposition_indices", "depends_on", "relation_type", "dependency_mode"}
        if not isinstance(d, dict):
            raise ctx.err(where, "must be an object")
        if set(d) - keys:
            raise ctx.err(f"{where}.{sorted(set(d) - keys)[0]}", "unknown field")
        for k in ("proposition_indices", "depends_on", "relation_type"):
            if k not in d:
                raise ctx.err(f"{where}.{k}", "required field is missing")
        if d["relation_type"] not in RELATIONS:
            raise ctx.err(f"{where}.relation_type", f"unknown relation {d['relation_type']!r}; known: {', '.join(RELATIONS)}")
        mode = d.get("dependency_mode", "all")
        if mode not in MODES:
            raise ctx.err(f"{where}.dependency_mode", f"must be 'all' or 'any', got {mode!r}")
        deps.append(Dependency(_indices(ctx, f"{where}.proposition_indices", d["proposition_indices"], n),
                               _indices(ctx, f"{where}.depends_on", d["depends_on"], n),
                               d["relation_type"], mode))
    cons: list[Constraint] = []
    cons_raw = raw.get("constraints", [])
    if not isinstance(cons_raw, list):
        raise ctx.err("evaluation.constraints", "must be a list")
    for i, c in enumerate(cons_raw):
        cons.append(_constraint(ctx, i, c, props))
    return Evaluation(props, tuple(deps), tuple(cons))


def _constraint(ctx: _Ctx, i: int, raw: Any, props: Sequence[Proposition]) -> Constraint:
    where = f"evaluation.constraints[{i}]"
    n = len(props)
    if not isinstance(raw, dict) or set(raw) != {"type", "args"}:
        raise ctx.err(where, "must be an object with exactly 'type' and 'args'")
    ctype, args = raw["type"], raw["args"]
    if ctype not in CONSTRAINT_TYPES:
        raise ctx.err(f"{where}.type", f"unknown constraint type {ctype!r}; known: {', '.join(CONSTRAINT_TYPES)}")
    if not isinstance(args, dict):
        raise ctx.err(f"{where}.args", "must be an object")
    allowed = {"n_propositions"} | (
        {"dag_edges"} if ctype == "TemporalConstraint"
        else {"proposition_indices", "arg_names"} if ctype in ("SameArgConstraint", "DifferentArgConstraint")
        else {"proposition_indices"}
    )
    for k in args:
        if k not in allowed:
            raise ctx.err(f"{where}.args.{k}", f"not an argument of {ctype}")
    if "n_propositions" in args and args["n_propositions"] != n:
        raise ctx.err(f"{where}.args.n_propositions", f"is {args['n_propositions']!r} but there are {n} propositions")
    if ctype == "TemporalConstraint":
        edges_raw = args.get("dag_edges")
        if not isinstance(edges_raw, list):
            raise ctx.err(f"{where}.args.dag_edges", "must be a list of [from, to] index pairs")
        edges: list[tuple[int, int]] = []
        for k, e in enumerate(edges_raw):
            if not isinstance(e, list) or len(e) != 2:
                raise ctx.err(f"{where}.args.dag_edges[{k}]", f"must be a [from, to] pair, got {e!r}")
            a, b = _indices(ctx, f"{where}.args.dag_edges[{k}]", e, n)
            if a == b:
                raise ctx.err(f"{where}.args.dag_edges[{k}]", f"self-loop on proposition {a}")
            edges.append((a, b))
        if _has_cycle(edges):
            raise ctx.err(f"{where}.args.dag_edges", "the temporal edges contain a cycle")
        return Constraint(ctype, dag_edges=tuple(edges), n_propositions=n)
    if "proposition_indices" not in args:
        raise ctx.err(f"{where}.args.proposition_indices", "required argument is missing")
    idx = _indices(ctx, f"{where}.args.proposition_indices", args["proposition_indices"], n)
    names: tuple[str, ...] = ()
    if ctype in ("SameArgConstraint", "DifferentArgConstraint"):
        raw_names = args.get("arg_names")
        if not isinstance(raw_names, list) or len(raw_names) != len(idx):
            raise ctx.err(f"{where}.args.arg_names", "must list one argument name per proposition index")
        for p, name in zip(idx, raw_names, strict=True):
            fn = props[p].function_name
            ok = isinstance(name, str) and (
                (name in PREDICATE_ARGS[fn] and name not in ("number", "l2_threshold") and not name.startswith("is_same"))
                or (fn == "is_clustered" and name.startswith("*args_") and name[6:].isdigit()
                    and int(name[6:]) < len(props[p].args["*args"]))
            )
            if not ok:
                raise ctx.err(f"{where}.args.arg_names", f"{name!r} is not a handle argument of proposition {p} ({fn})")
        names = tuple(raw_names)
    return Constraint(ctype, proposition_indices=idx, arg_names=names, n_propositions=n)


def _has_cycle(edges: Iterable[tuple[int, int]]) -> bool:
    import networkx as nx

    g = nx.DiGraph()
    g.add_edges_from(edges)
    return not nx.is_directed_acyclic_graph(g)


# -- suites -----------------------------------------------------------------------------------


def parse_suite(text: str, source: str) -> list[Episode]:
    """Episodes from a JSON Lines text, a `{"episodes": [...]}` document or a single episode."""
    stripped = text.strip()
    if not stripped:
        raise InputError("no episodes in the file", source=source)
    try:
        whole = json.loads(stripped)
    except json.JSONDecodeError:
        whole = None
    if isinstance(whole, dict) and "episodes" in whole and "format" not in whole:
        extra = set(whole) - {"episodes"}
        if extra:
            raise InputError("unknown field next to 'episodes'", source=source, field=sorted(extra)[0])
        if not isinstance(whole["episodes"], list):
            raise InputError("must be a list of episodes", source=source, field="episodes")
        items = [(f"{source}: episodes[{i}]", e) for i, e in enumerate(whole["episodes"])]
    elif isinstance(whole, dict) and "\n" in stripped and not _one_per_line(stripped):
        items = [(source, whole)]
    else:
        items = []
        for lineno, line in enumerate(text.splitlines(), 1):
            if not line.strip():
                continue
            try:
                items.append((f"{source}:{lineno}", json.loads(line)))
            except json.JSONDecodeError as exc:
                raise InputError(f"malformed JSON at column {exc.colno}: {exc.msg}", source=f"{source}:{lineno}") from None
    episodes = [episode_from_dict(d, src) for src, d in items]
    seen: dict[str, str] = {}
    for ep in episodes:
        if ep.episode_id in seen:
            raise InputError(f"duplicate episode id {ep.episode_id!r} (first in {seen[ep.episode_id]})",
                             source=ep.source, field="episode_id")
        seen[ep.episode_id] = ep.source or source
    if not episodes:
        raise InputError("no episodes in the file", source=source)
    return episodes


def _one_per_line(text: str) -> bool:
    lines = [ln for ln in text.splitlines() if ln.strip()]
    try:
        return all(isinstance(json.loads(ln), dict) for ln in lines)
    except json.JSONDecodeError:
        return False


def load_suite(path: str | Path) -> list[Episode]:
    return parse_suite(read_text(path), str(path))


def load_episode(path: str | Path, episode_id: str | None = None) -> Episode:
    """One episode from a file; a suite of several needs `episode_id`."""
    episodes = load_suite(path)
    if episode_id is not None:
        for ep in episodes:
            if ep.episode_id == episode_id:
                return ep
        raise InputError(f"no episode {episode_id!r} in the suite", source=str(path), field="episode_id")
    if len(episodes) != 1:
        raise InputError(f"the suite holds {len(episodes)} episodes; choose one by id", source=str(path))
    return episodes[0]


def dump_episode(ep: Episode) -> str:
    return json.dumps(ep.to_dict(), separators=(",", ":"))


def save_suite(path: str | Path, episodes: Iterable[Episode]) -> Path:
    """JSON Lines for `.jsonl`, otherwise a `{"episodes": [...]}` document."""
    p = Path(path)
    eps = list(episodes)
    if p.suffix == ".jsonl":
        p.write_text("".join(dump_episode(e) + "\n" for e in eps), encoding="utf-8")
    else:
        p.write_text(json.dumps({"episodes": [e.to_dict() for e in eps]}, indent=1) + "\n", encoding="utf-8")
    return p
