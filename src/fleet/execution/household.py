"""Symbolic household state and the preconditions and effects of each skill on it.

One definition serves the simulator (execution), trace replay and the PARTNR-style evaluator
(benchmark), so that "what a skill does" cannot drift between them. Rules follow
docs/evaluation.md (the episode format): the agent must have the skill and be at the target; pick needs empty
hands; place needs the object in hand and, for `within`, open furniture; fill and clean of objects
need a faucet in the agent's room (for every class: we keep the rule simple rather than guess
which classes PARTNR washes under a tap); next_to needs the reference on the target furniture,
clean/fill/power fail on what does not afford the flag, and pour leaves the source filled, as in
PARTNR. A failed call changes nothing.
"""

from __future__ import annotations

import copy
import itertools
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from fleet.model.scene import Scene

#: Skills each agent type has (episode spec); an agent may list its own instead.
TYPE_SKILLS: Mapping[str, frozenset[str]] = {
    "robot": frozenset({"navigate", "explore", "pick", "place", "open", "close", "rearrange", "wait"}),
    "human": frozenset(
        {"navigate", "explore", "pick", "place", "open", "close", "rearrange", "wait",
         "clean", "fill", "pour", "power_on", "power_off"}
    ),
    "drone": frozenset({"navigate", "explore", "inspect_visual", "wait"}),
}

#: State flags whose absence means False (PARTNR's defaults: dirty, empty, off).
STATE_FLAGS = ("is_clean", "is_filled", "is_powered_on")


@dataclass
class Placement:
    relation: str  # "on" | "within" | "floor" | "held"
    target: str  # furniture id, room id (floor) or agent id (held)


@dataclass
class HouseholdState:
    """What is where now. Mutated only through `apply`; copy with `snapshot()`."""

    scene: Scene
    placement: dict[str, Placement] = field(default_factory=dict)
    object_states: dict[str, dict[str, bool]] = field(default_factory=dict)
    furniture_states: dict[str, dict[str, bool]] = field(default_factory=dict)
    is_open: dict[str, bool] = field(default_factory=dict)
    agent_at: dict[str, str] = field(default_factory=dict)  # agent -> room or furniture id
    holding: dict[str, str | None] = field(default_factory=dict)
    next_to: set[frozenset[str]] = field(default_factory=set)  # explicit adjacency from place(next_to=)

    @classmethod
    def initial(cls, scene: Scene, agents: Mapping[str, str] | Iterable[tuple[str, str]] = ()) -> HouseholdState:
        """The scene's starting state; `agents` maps agent id -> starting room or furniture."""
        st = cls(scene)
        for o in scene.objects:
            st.placement[o.id] = Placement(o.relation, o.target)
            st.object_states[o.id] = dict(o.states)
        for f in scene.furniture:
            st.furniture_states[f.id] = dict(f.states)
            if f.openable:
                st.is_open[f.id] = f.is_open
        for aid, where in dict(agents).items():
            st.agent_at[aid] = where
            st.holding[aid] = None
        return st

    def snapshot(self) -> HouseholdState:
        scene = self.scene
        self.scene = None  # type: ignore[assignment]  # the scene is immutable: share it, copy the rest
        try:
            dup = copy.deepcopy(self)
        finally:
            self.scene = scene
        dup.scene = scene
        return dup

    # -- where things are -----------------------------------------------------------------
    def place_of(self, entity: str) -> str:
        """The room or furniture an entity is at (a held object is where its holder is)."""
        if entity in self.placement:
            p = self.placement[entity]
            if p.relation == "held":
                return self.agent_at[p.target]
            return p.target
        if entity in self.agent_at:
            return self.agent_at[entity]
        return entity  # a room or a piece of furniture is its own place

    def inner_drive_m(self, targets: Sequence[str]) -> float:
        """Metres of the drives inside a task whose calls drive to `targets` in turn: from each
        target's place to the next one's (the first drive, into the task, is travel). Targets
        that are no place of the scene add nothing."""
        sc = self.scene
        places = [p for p in map(self.place_of, targets) if p in sc.room_index or p in sc.furniture_index]
        return sum(sc.distance(a, b) for a, b in itertools.pairwise(places))

    def room_of(self, entity: str) -> str:
        return self.scene.place_room(self.place_of(entity))

    def flag(self, entity: str, name: str) -> bool:
        states = self.object_states.get(entity) if entity in self.object_states else self.furniture_states.get(entity, {})
        return bool((states or {}).get(name, False))

    def has_flag(self, entity: str, name: str) -> bool:
        """Whether the entity affords that state at all (PARTNR raises for objects that do not)."""
        if entity in self.object_states:
            return name in self.object_states[entity]
        return name in self.furniture_states.get(entity, {})

    def are_next_to(self, a: str, b: str) -> bool:
        return frozenset((a, b)) in self.next_to

    def relation_of(self, obj: str) -> tuple[str, str] | None:
        """(relation, target) of an object: on/within furniture, floor of a room, held by an agent;
        None for what is not an object. With it the state is the evaluator's `EvalState` as is."""
        p = self.placement.get(obj)
        return None if p is None else (p.relation, p.target)

    def faucet_in_room(self, room: str) -> bool:
        return any(f.faucet and f.room == room for f in self.scene.furniture)


@dataclass(frozen=True)
class Outcome:
    ok: bool
    reason: str = ""

    def __bool__(self) -> bool:
        return self.ok


OK = Outcome(True)


def _fail(reason: str) -> Outcome:
    return Outcome(False, reason)


def _near(st: HouseholdState, agent: str, entity: str) -> bool:
    """The agent stands where the entity is (holding it counts)."""
    if st.placement.get(entity) == Placement("held", agent):
        return True
    here = st.agent_at[agent]
    there = st.place_of(entity)
    if there == here:
        return True
    # On the floor of a room, or the room itself: being anywhere in that room is enough.
    return there in st.scene.room_index and st.scene.place_room(here) == there


def apply(
    st: HouseholdState, agent: str, skill: str, args: Mapping[str, Any], skills: frozenset[str] | None = None
) -> Outcome:
    """Apply one skill call in place if its preconditions hold; otherwise change nothing."""
    if agent not in st.agent_at:
        return _fail(f"unknown agent {agent!r}")
    if skills is not None and skill not in skills:
        return _fail(f"agent {agent!r} has no skill {skill!r}")
    handler = _HANDLERS.get(skill)
    if handler is None:
        return _fail(f"unknown skill {skill!r}")
    try:
        return handler(st, agent, args)
    except KeyError as exc:
        return _fail(f"{skill}: missing or unknown argument {exc}")


def _known(st: HouseholdState, entity: Any) -> bool:
    return isinstance(entity, str) and (
        entity in st.placement or entity in st.scene.furniture_index or entity in st.scene.room_index
    )


def _navigate(st: HouseholdState, agent: str, args: Mapping[str, Any]) -> Outcome:
    target = args["target"]
    if not _known(st, target):
        return _fail(f"navigate: unknown target {target!r}")
    st.agent_at[agent] = st.place_of(target)
    return OK


def _explore(st: HouseholdState, agent: str, args: Mapping[str, Any]) -> Outcome:
    room = args["room"]
    if room not in st.scene.room_index:
        return _fail(f"explore: unknown room {room!r}")
    st.agent_at[agent] = room
    return OK


def _pick(st: HouseholdState, agent: str, args: Mapping[str, Any]) -> Outcome:
    obj = args["object"]
    if obj not in st.placement:
        return _fail(f"pick: unknown object {obj!r}")
    if st.holding.get(agent):
        return _fail(f"pick: {agent} already holds {st.holding[agent]!r}")
    p = st.placement[obj]
    if p.relation == "held":
        return _fail(f"pick: {obj!r} is held by {p.target!r}")
    if not _near(st, agent, obj):
        return _fail(f"pick: {agent} is not at {st.place_of(obj)!r} where {obj!r} is")
    if p.relation == "within" and not st.is_open.get(p.target, True):
        return _fail(f"pick: {p.target!r} is closed")
    st.placement[obj] = Placement("held", agent)
    st.holding[agent] = obj
    st.next_to = {pair for pair in st.next_to if obj not in pair}
    return OK


def _place(st: HouseholdState, agent: str, args: Mapping[str, Any]) -> Outcome:
    obj, relation, target = args["object"], args.get("relation", "on"), args["target"]
    ref = args.get("next_to")
    if st.holding.get(agent) != obj:
        return _fail(f"place: {agent} does not hold {obj!r}")
    if relation not in ("on", "within"):
        return _fail(f"place: relation must be 'on' or 'within', got {relation!r}")
    if target in st.scene.room_index:
        if relation != "on":
            return _fail("place: a room's floor takes relation 'on'")
        if st.scene.place_room(st.agent_at[agent]) != target:
            return _fail(f"place: {agent} is not in {target!r}")
        new = Placement("floor", target)
    elif target in st.scene.furniture_index:
        if st.agent_at[agent] != target:
            return _fail(f"place: {agent} is not at {target!r}")
        if relation == "within":
            furn = st.scene.furniture_index[target]
            if furn.openable and not st.is_open.get(target, False):
                return _fail(f"place: {target!r} is closed")
        new = Placement(relation, target)
    else:
        return _fail(f"place: unknown target {target!r}")
    if ref is not None:
        if not _known(st, ref) or ref == obj:
            return _fail(f"place: unknown next_to reference {ref!r}")
        # PARTNR: an object reference must already be on the target furniture (or, for a floor
        # placement, in that room); a furniture reference must be in the same room
        if ref not in st.placement:
            if st.scene.place_room(ref) != st.scene.place_room(st.agent_at[agent]):
                return _fail(f"place: {ref!r} is not in the same room")
        elif new.relation == "floor":
            if st.room_of(ref) != target:
                return _fail(f"place: {ref!r} is not in {target!r}")
        elif st.placement[ref].relation not in ("on", "within") or st.placement[ref].target != target:
            return _fail(f"place: {ref!r} is not on {target!r}")
    st.placement[obj] = new
    st.holding[agent] = None
    if ref is not None:
        st.next_to.add(frozenset((obj, ref)))
    return OK


def _open_close(value: bool) -> Any:
    def handler(st: HouseholdState, agent: str, args: Mapping[str, Any]) -> Outcome:
        target = args["target"]
        name = "open" if value else "close"
        furn = st.scene.furniture_index.get(target)
        if furn is None or not furn.openable:
            return _fail(f"{name}: {target!r} is not openable furniture")
        if st.agent_at[agent] != target:
            return _fail(f"{name}: {agent} is not at {target!r}")
        st.is_open[target] = value
        return OK

    return handler


def _set_state(skill: str, flag: str, value: bool, needs_faucet: bool) -> Any:
    def handler(st: HouseholdState, agent: str, args: Mapping[str, Any]) -> Outcome:
        target = args.get("target", args.get("object"))
        if target is None:
            raise KeyError("target")
        is_object = target in st.placement
        if not is_object and target not in st.scene.furniture_index:
            return _fail(f"{skill}: unknown target {target!r}")
        if not _near(st, agent, target):
            return _fail(f"{skill}: {agent} is not at {st.place_of(target)!r} where {target!r} is")
        if needs_faucet and is_object and not st.faucet_in_room(st.scene.place_room(st.agent_at[agent])):
            return _fail(f"{skill}: no faucet in {st.scene.place_room(st.agent_at[agent])!r}")
        if not st.has_flag(target, flag):  # PARTNR's Clean/Fill/Power fail on what does not afford them
            return _fail(f"{skill}: {target!r} does not afford {flag}")
        states = st.object_states[target] if is_object else st.furniture_states[target]
        states[flag] = value
        return OK

    return handler


def _pour(st: HouseholdState, agent: str, args: Mapping[str, Any]) -> Outcome:
    obj, target = args["object"], args["target"]
    if st.holding.get(agent) != obj:
        return _fail(f"pour: {agent} does not hold {obj!r}")
    if not st.flag(obj, "is_filled"):
        return _fail(f"pour: {obj!r} is empty")
    if target not in st.placement or not _near(st, agent, target):
        return _fail(f"pour: {agent} is not at {target!r}")
    if not st.has_flag(target, "is_filled"):
        return _fail(f"pour: {target!r} cannot be filled")
    st.object_states[target]["is_filled"] = True  # PARTNR leaves the source filled
    return OK


def _inspect(skill: str) -> Any:
    def handler(st: HouseholdState, agent: str, args: Mapping[str, Any]) -> Outcome:
        target = args["target"]
        if not _known(st, target):
            return _fail(f"{skill}: unknown target {target!r}")
        if st.scene.place_room(st.agent_at[agent]) != st.room_of(target):
            return _fail(f"{skill}: {agent} is not in the room of {target!r}")
        return OK

    return handler


def _wait(st: HouseholdState, agent: str, args: Mapping[str, Any]) -> Outcome:
    seconds = args.get("seconds", 0)
    if not isinstance(seconds, int | float) or seconds < 0:
        return _fail(f"wait: seconds must be >= 0, got {seconds!r}")
    return OK


def _rearrange(st: HouseholdState, agent: str, args: Mapping[str, Any]) -> Outcome:
    """PARTNR's Rearrange: navigate, pick, navigate, place, as one call; all or nothing."""
    trial = st.snapshot()
    obj = args["object"]
    for skill, a in (
        ("navigate", {"target": obj}),
        ("pick", {"object": obj}),
        ("navigate", {"target": args["target"]}),
        ("place", {"object": obj, "relation": args.get("relation", "on"), "target": args["target"],
                   "next_to": args.get("next_to")}),
    ):
        out = _HANDLERS[skill](trial, agent, a)
        if not out:
            return _fail(f"rearrange: {out.reason}")
    st.__dict__.update(trial.__dict__)
    return OK


_HANDLERS: dict[str, Any] = {
    "navigate": _navigate,
    "explore": _explore,
    "pick": _pick,
    "place": _place,
    "open": _open_close(True),
    "close": _open_close(False),
    "clean": _set_state("clean", "is_clean", True, needs_faucet=True),
    "fill": _set_state("fill", "is_filled", True, needs_faucet=True),
    "power_on": _set_state("power_on", "is_powered_on", True, needs_faucet=False),
    "power_off": _set_state("power_off", "is_powered_on", False, needs_faucet=False),
    "pour": _pour,
    "inspect_visual": _inspect("inspect_visual"),
    "inspect_thermal": _inspect("inspect_thermal"),
    "wait": _wait,
    "rearrange": _rearrange,
}

SKILLS = tuple(_HANDLERS)
