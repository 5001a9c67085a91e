"""Reading and writing missions (YAML or JSON) with messages that name the file, field and id."""

from __future__ import annotations

import json
import re
import reprlib
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from fleet.errors import InputError
from fleet.model.mission import FrozenDict, Mission, Objective, Robot, Task
from fleet.model.schema import MISSION_FORMAT, MissionSpec
from fleet.text import lone_surrogate, printable

#: Deepest nesting of lists and mappings a document may have: missions need five levels, and
#: the parsers, the validator and error messages all recurse.
MAX_DEPTH = 64
#: Python refuses to read integers longer than this (a guard against slow conversions).
MAX_DIGITS = 4300

#: YAML 1.1 reads `1:30` as the base-60 number 90; fleet reads it as text, which no number
#: field accepts, so a clock time cannot silently become seconds.
SEXAGESIMAL = re.compile(r"^[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+(?:\.[0-9_]*)?$")


class _UniqueKeyLoader(yaml.SafeLoader):
    """PyYAML keeps the last of two equal keys silently; a mission must not lose data that way."""


# Our own copy of the implicit resolvers, without the base-60 forms of int and float.
_UniqueKeyLoader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in rules if tag not in ("tag:yaml.org,2002:int", "tag:yaml.org,2002:float")]
    for first, rules in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_UniqueKeyLoader.add_implicit_resolver(
    "tag:yaml.org,2002:int",
    re.compile(r"""^(?:[-+]?0b[0-1_]+|[-+]?0[0-7_]+|[-+]?(?:0|[1-9][0-9_]*)|[-+]?0x[0-9a-fA-F_]+)$""", re.X),
    list("-+0123456789"),
)
_UniqueKeyLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+][0-9]+)?|\.[0-9][0-9_]*(?:[eE][-+][0-9]+)?
                   |[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."),
)


def _construct_mapping(loader: _UniqueKeyLoader, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
    seen: set[Any] = set()
    for key_node, _ in node.value:
        if not isinstance(key_node, yaml.ScalarNode):
            raise yaml.constructor.ConstructorError(
                None, None, f"a key must be a plain value, not a {key_node.id}{_owner(node)}", key_node.start_mark
            )
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r}{_owner(node)}", key_node.start_mark
            )
        seen.add(key)
    return loader.construct_mapping(node, deep=deep)


def _construct_int(loader: _UniqueKeyLoader, node: yaml.ScalarNode) -> int:
    digits = sum(c.isdigit() for c in str(node.value))
    if digits > MAX_DIGITS:
        raise yaml.constructor.ConstructorError(
            None, None, f"an integer of {digits} digits (at most {MAX_DIGITS} are read)", node.start_mark
        )
    return int(loader.construct_yaml_int(node))


def _owner(node: yaml.MappingNode) -> str:
    """' in the item with id X' when the mapping holding a duplicate key is a robot or task."""
    for key_node, value_node in node.value:
        if getattr(key_node, "value", None) == "id" and isinstance(value_node, yaml.ScalarNode):
            return f" in the item with id {value_node.value!r}"
    return ""


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_UniqueKeyLoader.add_constructor("tag:yaml.org,2002:int", _construct_int)


def _unique_pairs(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    """json.loads keeps the last of two equal keys silently; refuse them as the YAML loader does."""
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            owner = dict(pairs).get("id")
            raise _DuplicateKey(key, owner if isinstance(owner, str) else None)
        out[key] = value
    return out


class _DuplicateKey(ValueError):
    def __init__(self, key: str, owner: str | None) -> None:
        super().__init__(key)
        self.key = key
        self.owner = owner


class _LongInt(ValueError):
    pass


def _json_int(text: str) -> int:
    if len(text.lstrip("-")) > MAX_DIGITS:
        raise _LongInt(f"an integer of {len(text.lstrip('-'))} digits (at most {MAX_DIGITS} are read)")
    return int(text)


def parse_text(text: str, source: str, *, json_only: bool = False) -> Any:
    """Parse YAML or JSON text (JSON is YAML, but JSON files get JSON's own error messages).

    Besides the syntax, a document must nest at most MAX_DEPTH levels deep and hold only valid
    Unicode text (no lone surrogates, which JSON's \\u escapes can spell)."""
    if json_only or source.endswith(".json"):
        try:
            data = json.loads(text, object_pairs_hook=_unique_pairs, parse_int=_json_int)
        except json.JSONDecodeError as exc:
            raise InputError(f"malformed JSON at line {exc.lineno}, column {exc.colno}: {exc.msg}", source=source) from None
        except _DuplicateKey as exc:
            where = f" in the item with id {exc.owner!r}" if exc.owner else ""
            raise InputError(f"malformed JSON: duplicate key {exc.key!r}{where}", source=source) from None
        except _LongInt as exc:
            raise InputError(f"malformed JSON: {exc}", source=source) from None
        except RecursionError:
            raise InputError(f"malformed JSON: nested more than {MAX_DEPTH} levels deep", source=source) from None
    else:
        try:
            data = yaml.load(text, Loader=_UniqueKeyLoader)
        except yaml.YAMLError as exc:
            mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
            where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
            problem = getattr(exc, "problem", None) or str(exc)
            raise InputError(f"malformed YAML{where}: {_one_line(problem)}", source=source) from None
        except RecursionError:
            raise InputError(f"malformed YAML: nested more than {MAX_DEPTH} levels deep", source=source) from None
    check_tree(data, source)
    return data


def check_tree(data: Any, source: str | None) -> None:
    """Refuse documents nested deeper than MAX_DEPTH and strings that are not valid Unicode (a
    lone surrogate cannot be printed or written as UTF-8). Iterative, so depth costs no stack; a
    node YAML aliases from many places is walked again only when it is reached deeper, so an
    alias bomb costs no more than its text."""
    reached: dict[int, int] = {}  # id of a list or mapping -> deepest depth it was walked at
    stack: list[tuple[Any, int, tuple[str, ...]]] = [(data, 0, ())]
    while stack:
        node, depth, path = stack.pop()
        if depth > MAX_DEPTH:
            raise InputError(f"nested more than {MAX_DEPTH} levels deep", source=source, field=_path(path))
        if isinstance(node, str):
            bad = lone_surrogate(node)
            if bad is not None:
                raise InputError(f"text is not valid Unicode: a lone surrogate {node[bad]!r} at character {bad}",
                                 source=source, field=_path(path))
            continue
        if not isinstance(node, dict | list) or reached.get(id(node), -1) >= depth:
            continue
        reached[id(node)] = depth
        if isinstance(node, dict):
            for k, v in node.items():
                if isinstance(k, str) and lone_surrogate(k) is not None:
                    raise InputError(f"key {k!r} is not valid Unicode (a lone surrogate)", source=source,
                                     field=_path(path))
                stack.append((v, depth + 1, (*path, str(k))))
        else:
            for i, v in enumerate(node):
                label = v.get("id") if isinstance(v, dict) and isinstance(v.get("id"), str) and \
                    lone_surrogate(v["id"]) is None else i
                stack.append((v, depth + 1, (*path[:-1], f"{path[-1] if path else ''}[{label}]")))


def _path(path: tuple[str, ...]) -> str:
    return ".".join(p if len(p) <= 40 else p[:37] + "..." for p in path) or "document"


_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxlist, _REPR.maxdict, _REPR.maxstring, _REPR.maxother, _REPR.maxlong = 3, 4, 4, 60, 60, 40


def _short_repr(value: Any) -> str:
    """The offending value, cut short: it may be a huge (aliased) structure or a long text."""
    return _REPR.repr(value)


def sexagesimal_hint(value: Any) -> str:
    """For a number written like a clock time: what YAML 1.1 would have made of it."""
    if isinstance(value, str) and SEXAGESIMAL.match(value.strip()):
        return f" (fleet reads {value!r} as text, not as a base-60 number: write the seconds)"
    return ""


def _one_line(text: str, limit: int = 160) -> str:
    """Error messages are one line: collapse whitespace and cut long echoes of the input."""
    flat = " ".join(str(text).split())
    return flat if len(flat) <= limit else flat[: limit - 3] + "..."


def read_text(path: str | Path) -> str:
    """A file's UTF-8 text, or an InputError naming the file (missing, a directory, unreadable, not UTF-8)."""
    p = Path(path)
    if not p.exists():
        raise InputError("no such file", source=str(path))
    if p.is_dir():
        raise InputError("is a directory, expected a file", source=str(path))
    try:
        return p.read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError(f"cannot read: {exc.strerror or exc}", source=str(path)) from None
    except UnicodeDecodeError as exc:
        raise InputError(f"cannot read: not UTF-8 text (byte {exc.start})", source=str(path)) from None


def read_document(path: str | Path) -> Any:
    return parse_text(read_text(path), str(path))


def describe_validation_error(exc: ValidationError, data: Any) -> str:
    """Turn pydantic's first error into `field: message`, naming list items by their id."""
    err = exc.errors()[0]
    parts: list[str] = []
    node = data
    bad_key = False
    for loc in err["loc"]:
        if loc == "[key]":  # pydantic's marker for a mapping key that failed validation
            bad_key = True
            continue
        if isinstance(loc, int) and isinstance(node, list):
            item = node[loc] if loc < len(node) else None
            ident = item.get("id") if isinstance(item, dict) else None
            if ident is None and isinstance(item, dict):
                ident = item.get("task")
            parts[-1:] = [f"{parts[-1] if parts else ''}[{ident if ident is not None else loc}]"]
            node = item
        else:
            parts.append(str(loc))
            node = node.get(loc) if isinstance(node, dict) else None
    if bad_key and parts:
        key = parts.pop()
        field = ".".join(parts) or "document"
        return f"{field}: key {key!r} must be a string"
    field = ".".join(parts) or "document"
    msg = err["msg"]
    if err["type"] == "extra_forbidden":
        msg = "unknown field"
    elif err["type"] == "missing":
        msg = "required field is missing"
    elif "input" in err:
        msg = f"{msg} (got {_short_repr(err['input'])}){sexagesimal_hint(err['input'])}"
    return _one_line(f"{field}: {msg}")


def mission_from_dict(data: Any, source: str | None = None) -> Mission:
    if data is None:
        raise InputError("the document is empty, expected a fleet-mission/1 mapping", source=source)
    if not isinstance(data, dict):
        raise InputError(f"expected a mapping at the top level, got {type(data).__name__}", source=source)
    fmt = data.get("format", MISSION_FORMAT)
    if fmt != MISSION_FORMAT:
        raise InputError(f"unsupported format {fmt!r}, expected {MISSION_FORMAT!r}", source=source, field="format")
    try:
        spec = MissionSpec.model_validate(data)
    except ValidationError as exc:
        raise InputError(describe_validation_error(exc, data), source=source) from None
    return mission_from_spec(spec, source)


def mission_from_spec(spec: MissionSpec, source: str | None = None) -> Mission:
    robots = tuple(
        Robot(r.id, frozenset(r.capabilities), r.speed, r.start, r.profile,
              None if r.vda5050 is None else r.vda5050.model_dump(exclude_none=True)) for r in spec.robots
    )
    tasks = tuple(
        Task(
            id=t.id,
            description=t.description,
            duration=t.duration,
            durations=FrozenDict(t.durations),
            requires=frozenset(t.requires),
            location=t.location,
            after=tuple(t.after),
            window=None if t.window is None else (float(t.window[0]), float(t.window[1])),
            uses=tuple(t.uses),
            team_size=t.team_size,
        )
        for t in spec.tasks
    )
    o = spec.objective
    return Mission(
        name=spec.name,
        robots=robots,
        tasks=tasks,
        locations=FrozenDict({k: (float(v[0]), float(v[1])) for k, v in spec.locations.items()}),
        travel=None if spec.travel is None else FrozenDict({k: FrozenDict(v) for k, v in spec.travel.items()}),
        resources=FrozenDict({k: 1 if v is None else v for k, v in spec.resources.items()}),
        descriptions=FrozenDict(spec.descriptions),
        fitness=None if spec.fitness is None else FrozenDict({k: FrozenDict(v) for k, v in spec.fitness.items()}),
        objective=Objective(o.alpha, o.beta, o.lambda_, o.gamma, o.tau),
        source=source,
    )


def load_mission(path: str | Path) -> Mission:
    """Load a `fleet-mission/1` file (YAML or JSON); every rule of the spec is checked."""
    return mission_from_dict(read_document(path), source=str(path))


def load_team(path: str | Path) -> Mission:
    """A team file is a mission without tasks: robots, locations and resources."""
    m = load_mission(path)
    if m.tasks:
        raise InputError("a team file must not define tasks", source=str(path), field="tasks")
    return m


def mission_to_dict(m: Mission) -> dict[str, Any]:
    out: dict[str, Any] = {"format": MISSION_FORMAT, "name": m.name, "robots": []}
    for r in m.robots:
        rd: dict[str, Any] = {"id": r.id, "capabilities": sorted(r.capabilities), "speed": r.speed}
        if r.start is not None:
            rd["start"] = r.start
        if r.profile:
            rd["profile"] = printable(r.profile)
        if r.vda5050 is not None:
            rd["vda5050"] = json.loads(json.dumps(r.vda5050))
        out["robots"].append(rd)
    if m.locations:
        out["locations"] = {k: [v[0], v[1]] for k, v in m.locations.items()}
    if m.travel is not None:
        out["travel"] = {k: dict(v) for k, v in m.travel.items()}
    if m.resources:
        out["resources"] = dict(m.resources)
    if m.descriptions:
        out["descriptions"] = {k: printable(v) for k, v in m.descriptions.items()}
    out["tasks"] = []
    for t in m.tasks:
        td: dict[str, Any] = {"id": t.id}
        if t.description:
            td["description"] = printable(t.description)
        if t.duration is not None:
            td["duration"] = t.duration
        if t.durations:
            td["durations"] = dict(t.durations)
        if t.requires:
            td["requires"] = sorted(t.requires)
        if t.location is not None:
            td["location"] = t.location
        if t.after:
            td["after"] = list(t.after)
        if t.window is not None:
            td["window"] = list(t.window)
        if t.uses:
            td["uses"] = list(t.uses)
        if t.team_size != 1:
            td["team_size"] = t.team_size
        out["tasks"].append(td)
    if m.fitness is not None:
        out["fitness"] = {k: dict(v) for k, v in m.fitness.items()}
    o = m.objective
    out["objective"] = {"alpha": o.alpha, "beta": o.beta, "lambda": o.lambda_, "gamma": o.gamma, "tau": o.tau}
    return out


def dump_mission(m: Mission, fmt: str = "yaml") -> str:
    data = mission_to_dict(m)
    if fmt == "json":
        return json.dumps(data, indent=2) + "\n"
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)


def save_mission(m: Mission, path: str | Path) -> None:
    p = Path(path)
    p.write_text(dump_mission(m, "json" if p.suffix == ".json" else "yaml"), encoding="utf-8")


def mission_json_schema() -> dict[str, Any]:
    schema = MissionSpec.model_json_schema(by_alias=True)
    schema["$id"] = "https://fleet.invalid/schemas/fleet-mission-1.json"
    schema["title"] = "fleet-mission/1"
    return schema
