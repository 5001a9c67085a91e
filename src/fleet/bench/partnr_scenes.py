"""Episode scenes from PARTNR's `initial_state` samplers, and hand-written evaluations for them.

PARTNR's instruction templates (`benchmarks/data/partnr/instructions/*.json`) give, per task, a list
of samplers `{number, object_classes, furniture_names, allowed_regions, [object_states]}` that
say which objects start where in an HSSD house (PARTNR's dataset, facebookresearch/partnr-planner). We rebuild the part of
the house they mention symbolically:

- a room per allowed region (`laundryroom/mudroom_0` becomes `laundryroom_mudroom_0`); all rooms
  are connected (the HSSD floor plan is not public, so the scene has no `doors`);
- a piece of furniture per furniture name, in the sampler's region (with several regions, the
  i-th name goes to the i-th region, cycling); class and flags from its name (`table_5` is a
  table), using `houses.FURNITURE_KINDS`; `floor` means the region's floor;
- `number` objects per sampler, cycling through its classes and its furniture, named
  `<class>_<k>` in order (`c-clamp` becomes `c_clamp`); states from the class's affordances
  (dirty, empty, off by default) overridden by the sampler's `object_states`;
- "common sense" clutter samplers add that many distractors of fixed classes, on the furniture
  round-robin (they are not part of any goal);
- `initial_furniture_state` entries `{furniture_classes, object_states, [number]}` set furniture
  states (all of those classes, or the first `number`).

Instructions name furniture that no sampler mentions ("put it on the bedroom table"); an
annotation adds it (`furniture: {table_50: bedroom_2}`), as it adds rooms and a faucet where
the task needs one. The evaluation is written by hand in a compact line form (see
`parse_proposition`); temporal groups and ties by hand, dependencies and the terminal set are
attached by PARTNR's automatic rules (docs/evaluation.md, section 1).
"""

from __future__ import annotations

import itertools
import json
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from fleet.bench.episodes import AgentSpec, Budget, Episode
from fleet.bench.evaluation import (
    PLACEMENT_PREDICATES,
    STATE_PREDICATES,
    Constraint,
    Dependency,
    Evaluation,
    Proposition,
    categories_of,
)
from fleet.bench.houses import FURNITURE_KINDS, OBJECT_KINDS
from fleet.errors import InputError
from fleet.model.mission import FrozenDict
from fleet.model.scene import Furniture, Room, Scene, SceneObject

#: PARTNR classes beyond our generator's vocabulary, with the states a person would expect
EXTRA_AFFORDANCES: Mapping[str, tuple[str, ...]] = {
    "toy_fruits": ("is_clean",), "dumbbell": (), "hammer": ("is_clean",), "helmet": ("is_clean",),
    "plant_container": (), "sushi_mat": ("is_clean",), "casserole": ("is_clean",), "squeezer": ("is_clean",),
    "bath_towel": ("is_clean",), "hand_towel": ("is_clean",), "teapot": ("is_clean", "is_filled"),
    "can": (), "tray": ("is_clean",), "ladle": ("is_clean",), "folder": (), "pencil_case": (),
    "laptop_cover": (), "mouse_pad": (), "backpack": (), "cellphone": ("is_powered_on",),
    "clock": (), "toy_vehicle": ("is_clean",), "toy_food": ("is_clean",), "stuffed_toy": ("is_clean",),
    "apple": ("is_clean",), "tomato": ("is_clean",), "egg": (), "bread": (), "kettle": ("is_filled", "is_powered_on"),
    "dish": ("is_clean",), "ramekin": ("is_clean",), "potato": ("is_clean",), "soap_dish": ("is_clean",),
}

#: furniture classes whose objects start inside rather than on top
_INSIDE = frozenset({"cabinet", "fridge", "drawer", "wardrobe", "washer_dryer", "oven"})

#: openable furniture classes not in FURNITURE_KINDS, and other unknown classes by keyword
_CLASS_ALIASES = {"bedside_table": "table", "coffee_table": "table", "side_table": "table", "nightstand": "table",
                  "kitchen_island": "counter", "island": "counter", "stool": "chair", "armchair": "chair",
                  "sofa": "couch", "shelf": "shelves", "bookshelf": "shelves", "drawer": "chest_of_drawers",
                  "wardrobe": "cabinet", "dresser": "chest_of_drawers", "unknown": "table"}

_CLUTTER = ("book", "vase", "candle", "cushion", "basket", "toy_bee", "hat", "keychain", "watch", "spatula")


def _sid(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_]+", "_", text).strip("_")


def _cls_of(furniture_name: str) -> str:
    head, _, tail = furniture_name.rpartition("_")
    return head if head and tail.isdigit() else furniture_name


def furniture_kind(cls: str) -> tuple[bool, bool, tuple[str, ...]]:
    """(openable, faucet, state flags) for a furniture class."""
    base = _CLASS_ALIASES.get(cls, cls)
    return FURNITURE_KINDS.get(base, (False, False, ("is_clean",)))


def object_affordances(cls: str) -> tuple[str, ...]:
    return OBJECT_KINDS.get(cls, EXTRA_AFFORDANCES.get(cls, ()))


def load_templates(path: str | Path) -> list[dict[str, Any]]:
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as exc:
        raise InputError(f"cannot read PARTNR templates: {exc}", source=str(p)) from None
    if not isinstance(data, list):
        raise InputError("expected a list of {instruction, initial_state, ...}", source=str(p))
    return data


def scene_from_initial_state(
    entry: Mapping[str, Any],
    *,
    rooms: Sequence[str] = (),
    furniture: Mapping[str, str] | None = None,
    faucets: Sequence[str] = (),
    states: Mapping[str, Mapping[str, bool]] | None = None,
) -> Scene:
    """The symbolic scene of one PARTNR template entry, plus annotated rooms and furniture.
    `faucets` lists furniture ids (existing or added) that have a faucet; `states` overrides
    object or furniture state flags (adding the flag if the class lacked it)."""
    source = f"episode {entry.get('episode_id')!r}"
    room_ids: list[str] = []
    furn_room: dict[str, str] = {}
    for s in entry.get("initial_state", []):
        regions = [_sid(r) for r in s.get("allowed_regions", [])]
        for r in regions:
            if r not in room_ids:
                room_ids.append(r)
        for i, name in enumerate(s.get("furniture_names", [])):
            if name != "floor" and regions and name not in furn_room:
                furn_room[_sid(name)] = regions[i % len(regions)]
    for r in rooms:
        if r not in room_ids:
            room_ids.append(r)
    for fid, room in (furniture or {}).items():
        if room not in room_ids:
            room_ids.append(room)
        if fid in furn_room and furn_room[fid] != room:
            raise InputError(f"furniture {fid!r} is in {furn_room[fid]!r} by the samplers, not {room!r}", source=source)
        furn_room[fid] = room
    if not room_ids:
        raise InputError("no rooms: the samplers name no regions", source=source)
    overrides = {k: dict(v) for k, v in (states or {}).items()}
    furn_list: list[Furniture] = []
    for fid, room in furn_room.items():
        cls = _cls_of(fid)
        openable, faucet, flags = furniture_kind(cls)
        fstates = {f: False for f in flags if f == "is_clean"} | {f: False for f in flags if f != "is_clean"}
        fstates.update(overrides.pop(fid, {}))
        furn_list.append(Furniture(fid, cls, room, faucet or fid in faucets, openable, False, FrozenDict(fstates)))
    furn_list = _furniture_states(furn_list, entry.get("initial_furniture_state") or [])
    furn_by_id = {f.id: f for f in furn_list}
    objects: list[SceneObject] = []
    counters: dict[str, int] = {}
    clutter: list[int] = []
    excluded: set[str] = set()
    for s in entry.get("initial_state", []):
        if s.get("name") == "common sense" or "object_classes" not in s:
            clutter.append(int(s.get("number", 0)))
            excluded |= {_sid(c) for c in s.get("excluded_object_classes", [])}
            continue
        classes = [_sid(c) for c in s["object_classes"]]
        names = [_sid(n) for n in s.get("furniture_names", [])] or ["floor"]
        regions = [_sid(r) for r in s.get("allowed_regions", [])]
        for k in range(int(s["number"])):
            cls = classes[k % len(classes)]
            where = names[k % len(names)]
            oid = f"{cls}_{counters.get(cls, 0)}"
            counters[cls] = counters.get(cls, 0) + 1
            ostates = dict.fromkeys(object_affordances(cls), False)
            ostates.update({str(f): bool(v) for f, v in (s.get("object_states") or {}).items()})
            ostates.update(overrides.pop(oid, {}))
            if where == "floor":
                objects.append(SceneObject(oid, cls, "floor", regions[0] if regions else room_ids[0], FrozenDict(ostates)))
            else:
                rel = "within" if furn_by_id[where].cls in _INSIDE else "on"
                objects.append(SceneObject(oid, cls, rel, where, FrozenDict(ostates)))
    if clutter and furn_list:
        pool = [c for c in _CLUTTER if c not in excluded and c not in counters]
        holders = [f for f in furn_list if f.cls not in _INSIDE]
        for k in range(sum(clutter)):
            cls = pool[k % len(pool)]
            oid = f"{cls}_{counters.get(cls, 0)}"
            counters[cls] = counters.get(cls, 0) + 1
            holder = holders[k % len(holders)] if holders else furn_list[k % len(furn_list)]
            rel = "within" if holder.cls in _INSIDE else "on"
            objects.append(SceneObject(oid, cls, rel, holder.id, FrozenDict(dict.fromkeys(object_affordances(cls), False))))
    if overrides:
        raise InputError(f"states given for unknown entities: {', '.join(sorted(overrides))}", source=source)
    rooms_out = tuple(Room(r, (float(6 * (i % 3)), float(6 * (i // 3)))) for i, r in enumerate(room_ids))
    return Scene(rooms_out, tuple(furn_list), tuple(objects), None)


def _furniture_states(furniture: list[Furniture], specs: Sequence[Mapping[str, Any]]) -> list[Furniture]:
    """PARTNR's `initial_furniture_state`: `{furniture_classes, object_states, [number]}` sets
    those states on all furniture of the classes (or on the first `number` of them)."""
    out = list(furniture)
    for spec in specs:
        classes = {_CLASS_ALIASES.get(c, c) for c in spec.get("furniture_classes", [])}
        hits = [i for i, f in enumerate(out) if _CLASS_ALIASES.get(f.cls, f.cls) in classes]
        if "number" in spec:
            hits = hits[: int(spec["number"])]
        for i in hits:
            f = out[i]
            states = {**f.states, **{str(k): bool(v) for k, v in (spec.get("object_states") or {}).items()}}
            out[i] = Furniture(f.id, f.cls, f.room, f.faucet, f.openable, f.is_open, FrozenDict(states))
    return out


# -- compact evaluation lines -------------------------------------------------------------------

_SHORT = {
    "on": "is_on_top", "inside": "is_inside", "room": "is_in_room", "floor": "is_on_floor", "next": "is_next_to",
    "clean": "is_clean", "dirty": "is_dirty", "filled": "is_filled", "empty": "is_empty",
    "powered_on": "is_powered_on", "powered_off": "is_powered_off", "cluster": "is_clustered",
}
_LINE = re.compile(r"^(?P<pred>[a-z_]+)(?:\*(?P<n>\d+))?(?P<same>!same)?\s*:\s*(?P<a>[^|]+?)\s*(?:\|\s*(?P<b>.+?))?\s*$")


def parse_proposition(line: str) -> Proposition:
    """`on: cup_0 cup_1 | table_5 table_6` = is_on_top(any of the cups, any of the tables);
    `on*2: ...` sets number 2; `on*2!same: ...` adds is_same_receptacle (is_same_room, is_same_b);
    `room: x | kitchen_0`, `floor: x`, `next: a | b`, `clean: x` and the other state names."""
    m = _LINE.match(line.strip())
    if not m or m["pred"] not in _SHORT:
        raise ValueError(f"cannot read proposition line {line!r}")
    name = _SHORT[m["pred"]]
    if name == "is_clustered":  # `cluster: a | b c | d`: one group per bar, one of each needed
        groups = [g.split() for g in line.split(":", 1)[1].split("|")]
        if len(groups) < 2 or not all(groups):
            raise ValueError(f"{line!r}: cluster needs at least two non-empty groups")
        return Proposition(name, {"*args": groups, "number": [1] * len(groups), "l2_threshold": 0.5})
    a = m["a"].split()
    b = m["b"].split() if m["b"] else []
    n = int(m["n"] or 1)
    same = bool(m["same"])
    if name in ("is_on_top", "is_inside"):
        args: dict[str, Any] = {"object_handles": a, "receptacle_handles": b, "number": n, "is_same_receptacle": same}
    elif name == "is_in_room":
        args = {"object_handles": a, "room_ids": b, "number": n, "is_same_room": same}
    elif name == "is_next_to":
        args = {"entity_handles_a": a, "entity_handles_b": b, "number": n, "is_same_b": same, "l2_threshold": 0.5}
    else:
        if b:
            raise ValueError(f"{line!r}: {name} takes one handle list")
        args = {"object_handles": a, "number": n}
    if name in ("is_on_top", "is_inside", "is_in_room", "is_next_to") and not b:
        raise ValueError(f"{line!r}: {name} needs 'a | b'")
    return Proposition(name, args)


def _entities(p: Proposition) -> set[str]:
    if p.function_name == "is_clustered":
        return {h for g in p.args["*args"] for h in g}
    return {h for k, v in p.args.items() if k.endswith(("handles", "handles_a", "handles_b")) for h in v}


def _objects(p: Proposition) -> set[str]:
    return set(p.args.get("object_handles", p.args.get("entity_handles_a", [])))


def evaluation_from_lines(
    lines: Sequence[str],
    groups: Sequence[Sequence[int]] | None = None,
    same: Sequence[Sequence[int]] = (),
    different: Sequence[Sequence[int]] = (),
) -> Evaluation:
    """Propositions from compact lines, temporal groups (default: one group), ties; then PARTNR's
    automatic dependencies (a)-(d) and the terminal set (docs/evaluation.md, section 1)."""
    props = [parse_proposition(x) for x in lines]
    n = len(props)
    groups = [list(g) for g in (groups or [list(range(n))])]
    flat = sorted(i for g in groups for i in g)
    if flat != list(range(n)):
        raise ValueError(f"temporal groups must cover each proposition once, got {groups}")
    group_of = {i: k for k, g in enumerate(groups) for i in g}
    deps: list[Dependency] = []
    after_deps: list[int] = []
    for i, p in enumerate(props):
        g = group_of[i]
        if p.function_name in ("is_next_to", "is_clustered"):  # (a) while its placements hold
            guards = tuple(j for j in range(n) if group_of[j] == g and props[j].function_name in PLACEMENT_PREDICATES
                           and props[j].function_name != "is_on_floor" and _objects(props[j]) & _entities(p))
            if guards:
                deps.append(Dependency((i,), guards, "while_satisfied", "any"))
        elif p.function_name in PLACEMENT_PREDICATES:
            if p.function_name == "is_on_floor":  # (c) the floor of the room it must be in
                rooms = tuple(j for j in range(n) if group_of[j] == g and props[j].function_name == "is_in_room"
                              and _objects(props[j]) & _objects(p))
                if rooms:
                    deps.append(Dependency((i,), rooms, "while_satisfied", "any"))
            earlier = [j for j in range(n) if group_of[j] < g and props[j].function_name in PLACEMENT_PREDICATES
                       and _objects(props[j]) & _objects(p)]
            if earlier:  # (b) a later step of a multi-step move
                last_group = max(group_of[j] for j in earlier)
                dep_on = tuple(j for j in earlier if group_of[j] == last_group)
                deps.append(Dependency((i,), dep_on, "after_satisfied", "any"))
                after_deps.extend(dep_on)
        elif p.function_name in STATE_PREDICATES:  # (d) after its earlier negation
            neg = {"is_clean": "is_dirty", "is_dirty": "is_clean", "is_filled": "is_empty", "is_empty": "is_filled",
                   "is_powered_on": "is_powered_off", "is_powered_off": "is_powered_on"}[p.function_name]
            earlier = [j for j in range(n) if group_of[j] < g and props[j].function_name == neg
                       and _objects(props[j]) & _objects(p)]
            if earlier:
                deps.append(Dependency((i,), tuple(earlier), "after_satisfied", "any"))
                after_deps.extend(earlier)
    removed = set(after_deps)
    for d in deps:  # anything tied by while_satisfied to a removed proposition goes too
        if d.relation_type == "while_satisfied" and set(d.depends_on) & removed:
            removed.update(d.proposition_indices)
    edges = [(a, b) for ga, gb in itertools.pairwise(groups) for a in ga for b in gb]
    constraints = [Constraint("TemporalConstraint", dag_edges=tuple(edges), n_propositions=n)]
    for kind, ties in (("SameArgConstraint", same), ("DifferentArgConstraint", different)):
        for tie in ties:
            names = tuple(_tie_arg(props[i]) for i in tie)
            constraints.append(Constraint(kind, proposition_indices=tuple(tie), arg_names=names, n_propositions=n))
    constraints.append(Constraint("TerminalSatisfactionConstraint",
                                  proposition_indices=tuple(i for i in range(n) if i not in removed), n_propositions=n))
    return Evaluation(tuple(props), tuple(deps), tuple(constraints))


def _tie_arg(p: Proposition) -> str:
    return {"is_on_top": "receptacle_handles", "is_inside": "receptacle_handles", "is_in_room": "room_ids",
            "is_next_to": "entity_handles_b"}.get(p.function_name, "object_handles")


# -- annotations --------------------------------------------------------------------------------

ANNOTATION_KEYS = frozenset({"id", "file", "episode", "category", "rooms", "furniture", "faucets", "states",
                             "props", "groups", "same", "different", "note", "agents"})


def episode_from_annotation(ann: Mapping[str, Any], templates: Mapping[str, list[dict[str, Any]]],
                            source: str = "annotations") -> Episode:
    """One development episode: PARTNR's instruction and samplers, our hand-written evaluation."""
    aid = ann.get("id", "?")
    where = f"{source}: {aid}"
    extra = set(ann) - ANNOTATION_KEYS
    if extra:
        raise InputError(f"unknown annotation key {sorted(extra)[0]!r}", source=where)
    entries = [e for e in templates[ann["file"]] if str(e["episode_id"]) == str(ann["episode"])]
    if len(entries) != 1:
        raise InputError(f"no PARTNR entry {ann['episode']!r} in {ann['file']}", source=where)
    entry = entries[0]
    scene = scene_from_initial_state(entry, rooms=ann.get("rooms", ()), furniture=ann.get("furniture"),
                                     faucets=ann.get("faucets", ()), states=ann.get("states"))
    try:
        evaluation = evaluation_from_lines(ann["props"], ann.get("groups"), ann.get("same", ()), ann.get("different", ()))
    except ValueError as exc:
        raise InputError(str(exc), source=where, field="props") from None
    start = scene.rooms[0].id
    agents = tuple(AgentSpec(f"agent_{i}", t, start) for i, t in enumerate(ann.get("agents", ("robot", "human"))))
    ep = Episode(
        episode_id=str(aid),
        instruction=" ".join(entry["instruction"].split()),
        scene=scene,
        agents=agents,
        evaluation=evaluation,
        categories=tuple(categories_of(evaluation)),
        budget=Budget(1800.0, 60),
        extras={"x_partnr": {"file": ann["file"], "episode_id": entry["episode_id"], "scene_id": entry.get("scene_id"),
                             "category": ann["category"], **({"note": ann["note"]} if ann.get("note") else {})}},
    )
    if ann["category"] not in ep.categories:
        raise InputError(f"annotated as {ann['category']} but the evaluation makes it {list(ep.categories)}",
                         source=where, field="category")
    # through the reader, so every handle and index is checked the same way as a file's
    from fleet.bench.episodes import episode_from_dict

    return episode_from_dict(ep.to_dict(), source=where)
