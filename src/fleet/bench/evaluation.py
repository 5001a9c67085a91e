"""PARTNR's evaluation semantics on a symbolic state (docs/evaluation.md, section 1).

An episode's goal is a list of propositions (predicates over handles), dependencies that decide
whether a proposition is queried at a step, and constraints that can invalidate a proposition
that was satisfied. A `Tracker` records, after every completed skill, the result of every
proposition; `percent_complete` is the share of propositions that were ever satisfied and not
invalidated, `success` means all of them.

Three behaviours of PARTNR's released code are bugs (section 2 calls them quirks 1-3). The
correct behaviour is the default; `Quirks` switches each one back on for bug-compatible runs.
The state is read through the small `EvalState` protocol, so the evaluator does not depend on how
the simulator stores things; `HouseholdView` adapts `fleet.execution.household.HouseholdState`.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any, Protocol

import networkx as nx

# -- vocabulary -------------------------------------------------------------------------------

#: predicate -> its argument names, in PARTNR's order (eval_predicates.json).
PREDICATE_ARGS: Mapping[str, tuple[str, ...]] = {
    "is_on_top": ("object_handles", "receptacle_handles", "number", "is_same_receptacle"),
    "is_inside": ("object_handles", "receptacle_handles", "number", "is_same_receptacle"),
    "is_in_room": ("object_handles", "room_ids", "number", "is_same_room"),
    "is_on_floor": ("object_handles", "number"),
    "is_next_to": ("entity_handles_a", "entity_handles_b", "number", "is_same_b", "l2_threshold"),
    "is_clustered": ("*args", "number", "l2_threshold"),
    "is_clean": ("object_handles", "number"),
    "is_dirty": ("object_handles", "number"),
    "is_filled": ("object_handles", "number"),
    "is_empty": ("object_handles", "number"),
    "is_powered_on": ("object_handles", "number"),
    "is_powered_off": ("object_handles", "number"),
}

#: object-state predicate -> (stored flag, value that satisfies it). Unlisted flags are False.
STATE_PREDICATES: Mapping[str, tuple[str, bool]] = {
    "is_clean": ("is_clean", True),
    "is_dirty": ("is_clean", False),
    "is_filled": ("is_filled", True),
    "is_empty": ("is_filled", False),
    "is_powered_on": ("is_powered_on", True),
    "is_powered_off": ("is_powered_on", False),
}

PLACEMENT_PREDICATES = frozenset({"is_on_top", "is_inside", "is_in_room", "is_on_floor"})
SPATIAL_PREDICATES = frozenset({"is_next_to", "is_clustered"})

#: The info keys a predicate reports (the handles that satisfied it); constraints compare these.
INFO_KEYS: Mapping[str, tuple[str, ...]] = {
    name: tuple(a for a in args if a.endswith("handles") or a.endswith("_ids") or a.endswith("handles_a")
                or a.endswith("handles_b") or a == "*args")
    for name, args in PREDICATE_ARGS.items()
}

RELATIONS = ("while_satisfied", "after_satisfied", "after_unsatisfied", "before_satisfied")
MODES = ("all", "any")
CONSTRAINT_TYPES = (
    "TemporalConstraint",
    "SameArgConstraint",
    "DifferentArgConstraint",
    "TerminalSatisfactionConstraint",
)


@dataclass(frozen=True)
class Quirks:
    """PARTNR code behaviours that are off by default (partnr.md 2.1, 2.3, 2.4)."""

    #: Quirk 1: when fewer than `number` pairs are satisfied, return the last evaluated pair's result.
    last_pair: bool = False
    #: Quirk 2: SameArg/DifferentArg compare any iterable as a set, so strings sharing a character match.
    string_as_set: bool = False
    #: Quirk 3: unrolling `number` appends the copy's loop counter, not its index, to dependencies.
    unroll_dependency_counter: bool = False

    NAMES = ("last_pair", "string_as_set", "unroll_dependency_counter")

    @classmethod
    def of(cls, names: Iterable[str]) -> Quirks:
        """Build from quirk names (`last-pair` and `last_pair` both work); unknown names raise."""
        on = {}
        for n in names:
            key = n.replace("-", "_")
            if key not in cls.NAMES:
                raise ValueError(f"unknown quirk {n!r}; known: {', '.join(cls.NAMES)}")
            on[key] = True
        return cls(**on)


#: The default: PARTNR's intended semantics, every quirk off.
NO_QUIRKS = Quirks()


# -- data -------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Proposition:
    function_name: str
    args: Mapping[str, Any]

    def to_dict(self) -> dict[str, Any]:
        return {"function_name": self.function_name, "args": _plain(self.args)}


@dataclass(frozen=True)
class Dependency:
    proposition_indices: tuple[int, ...]
    depends_on: tuple[int, ...]
    relation_type: str
    dependency_mode: str = "all"

    def to_dict(self) -> dict[str, Any]:
        return {
            "proposition_indices": list(self.proposition_indices),
            "depends_on": list(self.depends_on),
            "relation_type": self.relation_type,
            "dependency_mode": self.dependency_mode,
        }


@dataclass(frozen=True)
class Constraint:
    type: str
    proposition_indices: tuple[int, ...] = ()
    dag_edges: tuple[tuple[int, int], ...] = ()
    arg_names: tuple[str, ...] = ()
    n_propositions: int | None = None

    def to_dict(self) -> dict[str, Any]:
        args: dict[str, Any] = {}
        if self.type == "TemporalConstraint":
            args["dag_edges"] = [list(e) for e in self.dag_edges]
        else:
            args["proposition_indices"] = list(self.proposition_indices)
        if self.type in ("SameArgConstraint", "DifferentArgConstraint"):
            args["arg_names"] = list(self.arg_names)
        if self.n_propositions is not None:
            args["n_propositions"] = self.n_propositions
        return {"type": self.type, "args": args}


@dataclass(frozen=True)
class Evaluation:
    propositions: tuple[Proposition, ...]
    dependencies: tuple[Dependency, ...] = ()
    constraints: tuple[Constraint, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        return {
            "propositions": [p.to_dict() for p in self.propositions],
            "dependencies": [d.to_dict() for d in self.dependencies],
            "constraints": [c.to_dict() for c in self.constraints],
        }

    @property
    def temporal_edges(self) -> tuple[tuple[int, int], ...]:
        return tuple(e for c in self.constraints if c.type == "TemporalConstraint" for e in c.dag_edges)


def _plain(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    return value


@dataclass(frozen=True)
class PropositionResult:
    is_satisfied: bool
    info: Mapping[str, Any] = field(default_factory=dict)


# -- the state the evaluator reads ------------------------------------------------------------


class EvalState(Protocol):
    """What the evaluator needs to know about a world state."""

    def relation_of(self, obj: str) -> tuple[str, str] | None:
        """("on"|"within", furniture), ("floor", room), ("held", agent), or None if not an object."""

    def room_of(self, entity: str) -> str | None:
        """The room an object (a held one: its holder's), furniture or room is in."""

    def are_next_to(self, a: str, b: str) -> bool: ...

    def flag(self, entity: str, name: str) -> bool:
        """A state flag's value; unlisted flags are False."""

    def has_flag(self, entity: str, name: str) -> bool:
        """Whether the entity affords that state at all."""


class HouseholdView:
    """`EvalState` over `fleet.execution.household.HouseholdState`."""

    def __init__(self, state: Any) -> None:
        self.state = state

    def relation_of(self, obj: str) -> tuple[str, str] | None:
        p = self.state.placement.get(obj)
        return None if p is None else (p.relation, p.target)

    def room_of(self, entity: str) -> str | None:
        try:
            return str(self.state.room_of(entity))
        except KeyError:
            return None

    def are_next_to(self, a: str, b: str) -> bool:
        return bool(self.state.are_next_to(a, b))

    def flag(self, entity: str, name: str) -> bool:
        return bool(self.state.flag(entity, name))

    def has_flag(self, entity: str, name: str) -> bool:
        return bool(self.state.has_flag(entity, name))


# -- predicates -------------------------------------------------------------------------------


def _empty_info(name: str) -> dict[str, Any]:
    return {k: "" for k in INFO_KEYS[name]}


def _count_pairs(
    pairs: Iterable[tuple[str, str | None]],
    test: Any,
    number: int,
    same_b: bool,
    keys: tuple[str, ...],
    quirks: Quirks,
    name: str,
) -> PropositionResult:
    """PARTNR's set predicate: pairs in list order; `number` distinct a's must hold (per b when
    `same_b`); the first pair that reaches the count is the result, with single-handle info."""
    seen: dict[str | None, set[str]] = {}
    last: PropositionResult | None = None
    for a, b in pairs:
        ok = bool(test(a, b))
        info = {keys[0]: a} if b is None else {keys[0]: a, keys[1]: b}
        last = PropositionResult(ok, info)
        if not ok:
            continue
        group = seen.setdefault(b if same_b else None, set())
        group.add(a)
        if len(group) >= number:
            return last
    if quirks.last_pair and last is not None:
        return last  # quirk 1: the last pair's verdict, whatever the count
    return PropositionResult(False, _empty_info(name))


def evaluate_proposition(state: EvalState, prop: Proposition, quirks: Quirks = NO_QUIRKS) -> PropositionResult:
    name, args = prop.function_name, prop.args
    number = args.get("number", 1)
    if name == "is_clustered":
        return _clustered(state, args)
    if name in ("is_on_top", "is_inside"):
        want = "on" if name == "is_on_top" else "within"

        def placed(a: str, b: str | None) -> bool:
            return state.relation_of(a) == (want, b)

        pairs = [(a, b) for a in args["object_handles"] for b in args["receptacle_handles"]]
        return _count_pairs(pairs, placed, number, bool(args.get("is_same_receptacle", False)),
                            ("object_handles", "receptacle_handles"), quirks, name)
    if name == "is_in_room":
        def in_room(a: str, b: str | None) -> bool:
            return state.room_of(a) == b

        pairs = [(a, b) for a in args["object_handles"] for b in args["room_ids"]]
        return _count_pairs(pairs, in_room, number, bool(args.get("is_same_room", False)),
                            ("object_handles", "room_ids"), quirks, name)
    if name == "is_next_to":
        def near(a: str, b: str | None) -> bool:
            return b is not None and a != b and state.are_next_to(a, b)

        pairs = [(a, b) for a in args["entity_handles_a"] for b in args["entity_handles_b"]]
        return _count_pairs(pairs, near, number, bool(args.get("is_same_b", False)),
                            ("entity_handles_a", "entity_handles_b"), quirks, name)
    if name == "is_on_floor":
        def on_floor(a: str, _b: str | None) -> bool:
            rel = state.relation_of(a)
            return rel is not None and rel[0] == "floor"

        return _count_pairs([(a, None) for a in args["object_handles"]], on_floor, number, False,
                            ("object_handles",), quirks, name)
    if name in STATE_PREDICATES:
        flag, value = STATE_PREDICATES[name]

        def has_state(a: str, _b: str | None) -> bool:
            # PARTNR raises for an entity that does not afford the state; the reader rejects those
            # episodes, and here such an entity simply never satisfies it.
            return state.has_flag(a, flag) and state.flag(a, flag) == value

        return _count_pairs([(a, None) for a in args["object_handles"]], has_state, number, False,
                            ("object_handles",), quirks, name)
    raise ValueError(f"unknown predicate {name!r}")


def _clustered(state: EvalState, args: Mapping[str, Any]) -> PropositionResult:
    """Some connected component of the next-to graph over all listed handles holds at least n_i
    handles of every group i."""
    groups: list[list[str]] = [list(g) for g in args["*args"]]
    number = args.get("number", 1)
    needs = list(number) if isinstance(number, list | tuple) else [number] * len(groups)
    handles = list(dict.fromkeys(h for g in groups for h in g))
    graph = nx.Graph()
    graph.add_nodes_from(handles)
    for i, a in enumerate(handles):
        for b in handles[i + 1 :]:
            if state.are_next_to(a, b):
                graph.add_edge(a, b)
    for comp in nx.connected_components(graph):
        members = [[h for h in g if h in comp] for g in groups]
        if all(len(m) >= n for m, n in zip(members, needs, strict=True)):
            return PropositionResult(True, {"*args": tuple(members)})
    return PropositionResult(False, {"*args": ""})


# -- unrolling `number` -----------------------------------------------------------------------


def unroll(ev: Evaluation, quirks: Quirks = NO_QUIRKS) -> Evaluation:
    """A proposition with integer number n keeps its index; copies with number 1..n-1 go at the
    end, so partial progress counts. Constraints and dependencies follow the copies (2.4)."""
    props = list(ev.propositions)
    deps = [list(d.proposition_indices) for d in ev.dependencies]
    temporal: dict[int, list[tuple[int, int]]] = {}
    listed: dict[int, tuple[list[int], list[str]]] = {}
    extra_different: list[Constraint] = []
    for ci, c in enumerate(ev.constraints):
        if c.type == "TemporalConstraint":
            temporal[ci] = list(c.dag_edges)
        else:
            listed[ci] = (list(c.proposition_indices), list(c.arg_names))
    for i, prop in enumerate(ev.propositions):
        n = prop.args.get("number", 1)
        if isinstance(n, bool) or not isinstance(n, int) or n <= 1:
            continue  # list-valued numbers (is_clustered) are not unrolled
        for k in range(1, n):
            new = len(props)
            props.append(replace(prop, args={**prop.args, "number": k}))
            for edges in temporal.values():
                edges.extend([(new, b) for a, b in list(edges) if a == i] + [(a, new) for a, b in list(edges) if b == i])
            for ci, (idx, names) in listed.items():
                c = ev.constraints[ci]
                if i not in idx:
                    continue
                if c.type == "DifferentArgConstraint":
                    swapped = [new if j == i else j for j in c.proposition_indices]
                    extra_different.append(replace(c, proposition_indices=tuple(swapped)))
                else:
                    idx.append(new)
                    if c.type == "SameArgConstraint":
                        names.append(c.arg_names[c.proposition_indices.index(i)])
            for d, dep in enumerate(ev.dependencies):
                if i in dep.proposition_indices:
                    deps[d].append(k if quirks.unroll_dependency_counter else new)
    n_props = len(props)
    constraints: list[Constraint] = []
    for ci, c in enumerate(ev.constraints):
        if ci in temporal:
            constraints.append(replace(c, dag_edges=tuple(temporal[ci]), n_propositions=n_props))
        else:
            idx, names = listed[ci]
            constraints.append(replace(c, proposition_indices=tuple(idx), arg_names=tuple(names), n_propositions=n_props))
    constraints.extend(replace(c, n_propositions=n_props) for c in extra_different)
    dependencies = tuple(replace(d, proposition_indices=tuple(deps[j])) for j, d in enumerate(ev.dependencies))
    return Evaluation(tuple(props), dependencies, tuple(constraints))


# -- dependencies -----------------------------------------------------------------------------

State = Sequence[PropositionResult]


def relation_holds(relation: str, history: Sequence[State], index: int) -> bool:
    """One dependency relation on the recorded history (steps before the current one)."""
    seq = [s[index].is_satisfied for s in history]
    if relation == "while_satisfied":
        return bool(seq) and seq[-1]
    if relation == "after_satisfied":
        return any(seq)
    if relation == "after_unsatisfied":
        return any(a and not b for a, b in itertools.pairwise(seq))
    if relation == "before_satisfied":
        return not any(seq)
    raise ValueError(f"unknown relation {relation!r}")


def dependency_holds(dep: Dependency, history: Sequence[State]) -> bool:
    checks = (relation_holds(dep.relation_type, history, j) for j in dep.depends_on)
    return all(checks) if dep.dependency_mode == "all" else any(checks)


# -- constraints ------------------------------------------------------------------------------


def _values_match(a: Any, b: Any, quirks: Quirks) -> bool:
    if quirks.string_as_set:
        # quirk 2: any iterable, strings included, is compared as a set of its elements
        if isinstance(a, Iterable) and isinstance(b, Iterable):
            return bool(set(a) & set(b))
        return bool(a == b)
    if isinstance(a, str) or isinstance(b, str):
        return bool(a == b)
    if isinstance(a, Iterable) and isinstance(b, Iterable):
        return bool(set(a) & set(b))
    return bool(a == b)


def _arg_value(info: Mapping[str, Any], arg_name: str) -> Any:
    if arg_name.startswith("*args_"):
        groups = info.get("*args") or ()
        k = int(arg_name.removeprefix("*args_"))
        return groups[k] if k < len(groups) else ()
    return info.get(arg_name, "")


@functools.lru_cache(maxsize=4096)
def _ancestors(edges: tuple[tuple[int, int], ...], n: int) -> tuple[frozenset[int], ...]:
    """Every node's ancestors in the temporal DAG (computed once per distinct DAG)."""
    graph = nx.DiGraph()
    graph.add_nodes_from(range(n))
    graph.add_edges_from(edges)
    return tuple(frozenset(nx.ancestors(graph, p)) for p in range(n))


def check_constraint(
    c: Constraint, states: Sequence[State], satisfied_at: Sequence[int], quirks: Quirks = NO_QUIRKS
) -> list[bool]:
    """One boolean per proposition: False means this constraint invalidates it."""
    n = len(satisfied_at)
    ok = [True] * n
    if c.type == "TemporalConstraint":
        ancestors = _ancestors(tuple(c.dag_edges), n)
        for p in range(n):
            anc = ancestors[p]
            if not anc:
                continue
            times = [satisfied_at[a] for a in anc]
            # strict: a proposition satisfied in the same step as its ancestor is out of order
            ok[p] = all(t != -1 for t in times) and satisfied_at[p] > max(times)
        return ok
    if c.type == "TerminalSatisfactionConstraint":
        last = states[-1] if states else None
        for p in c.proposition_indices:
            if satisfied_at[p] != -1 and (last is None or not last[p].is_satisfied):
                ok[p] = False
        return ok
    if c.type in ("SameArgConstraint", "DifferentArgConstraint"):
        pairs = [(p, a) for p, a in zip(c.proposition_indices, c.arg_names, strict=True) if satisfied_at[p] != -1]
        pairs.sort(key=lambda pa: satisfied_at[pa[0]])  # stable: list order breaks ties
        seen: list[Any] = []
        for p, arg in pairs:
            value = _arg_value(states[satisfied_at[p]][p].info, arg)
            if seen:
                if c.type == "SameArgConstraint":
                    ok[p] = _values_match(seen[0], value, quirks)
                else:
                    ok[p] = not any(_values_match(v, value, quirks) for v in seen)
            seen.append(value)
        return ok
    raise ValueError(f"unknown constraint type {c.type!r}")


# -- per-step tracking ------------------------------------------------------------------------


@dataclass(frozen=True)
class Step:
    """One recorded state: after the initial state or after a completed skill."""

    t: float
    label: str
    results: tuple[PropositionResult, ...]


class Tracker:
    """Evaluates after every completed skill; `update` appends one state (measures.py loop)."""

    def __init__(self, evaluation: Evaluation, quirks: Quirks = NO_QUIRKS) -> None:
        self.original = evaluation
        self.quirks = quirks
        self.evaluation = unroll(evaluation, quirks)
        n = len(self.evaluation.propositions)
        self.satisfied_at: list[int] = [-1] * n
        self.steps: list[Step] = []
        self.matrix: list[list[bool]] = [[True] * n for _ in self.evaluation.constraints]

    @property
    def n(self) -> int:
        return len(self.evaluation.propositions)

    @property
    def states(self) -> list[tuple[PropositionResult, ...]]:
        return [s.results for s in self.steps]

    def to_evaluate(self) -> set[int]:
        """Propositions whose dependencies hold on the history recorded so far."""
        history = self.states
        skip: set[int] = set()
        for dep in self.evaluation.dependencies:
            if not dependency_holds(dep, history):
                skip.update(dep.proposition_indices)
        return set(range(self.n)) - skip

    def update(self, state: EvalState, t: float = 0.0, label: str = "") -> Step:
        active = self.to_evaluate()
        results: list[PropositionResult] = []
        index = len(self.steps)
        for i, prop in enumerate(self.evaluation.propositions):
            if i not in active:
                results.append(PropositionResult(False, _empty_info(prop.function_name)))
                continue
            r = evaluate_proposition(state, prop, self.quirks)
            results.append(r)
            if r.is_satisfied and self.satisfied_at[i] == -1:
                self.satisfied_at[i] = index  # first satisfaction is latched
        step = Step(t, label, tuple(results))
        self.steps.append(step)
        self.matrix = [check_constraint(c, self.states, self.satisfied_at, self.quirks) for c in self.evaluation.constraints]
        return step

    def valid(self, i: int) -> bool:
        return self.satisfied_at[i] != -1 and all(row[i] for row in self.matrix)

    @property
    def percent_complete(self) -> float:
        if self.n == 0:
            return 0.0
        return sum(self.valid(i) for i in range(self.n)) / self.n

    @property
    def success(self) -> bool:
        return self.n > 0 and all(self.valid(i) for i in range(self.n))

    def invalidated_by(self, i: int) -> list[str]:
        """The constraints that invalidate a satisfied proposition (type names, in order)."""
        if self.satisfied_at[i] == -1:
            return []
        return [c.type for c, row in zip(self.evaluation.constraints, self.matrix, strict=True) if not row[i]]

    def first_satisfied_time(self, i: int) -> float | None:
        k = self.satisfied_at[i]
        return None if k == -1 else self.steps[k].t

    def undone_at(self, i: int) -> Step | None:
        """The last step at which a proposition went from satisfied to unsatisfied, if any."""
        found: Step | None = None
        for prev, cur in itertools.pairwise(self.steps):
            if prev.results[i].is_satisfied and not cur.results[i].is_satisfied:
                found = cur
        return found

    def report(self) -> Iterator[dict[str, Any]]:
        for i, prop in enumerate(self.evaluation.propositions):
            undone = self.undone_at(i)
            inv = self.invalidated_by(i)
            yield {
                "index": i,
                "function_name": prop.function_name,
                "args": _plain(prop.args),
                "first_satisfied_at": self.first_satisfied_time(i),
                "first_satisfied_step": None if self.satisfied_at[i] == -1 else self.satisfied_at[i],
                "satisfied_now": bool(self.steps and self.steps[-1].results[i].is_satisfied),
                "invalidated_by": inv[0] if inv else None,
                "invalidated_by_all": inv,
                "undone_by": None if undone is None else undone.label,
                "undone_at": None if undone is None else undone.t,
                "valid": self.valid(i),
            }


def categories_of(ev: Evaluation) -> list[str]:
    """PARTNR's task types from the evaluation alone (PARTNR's task categories, docs/evaluation.md). `heterogeneous` here
    means an object-state proposition; the episode reader can refine it by agent skills."""
    names = {p.function_name for p in ev.propositions}
    out = []
    spatial = bool(names & SPATIAL_PREDICATES)
    temporal = bool(ev.temporal_edges)
    hetero = bool(names & set(STATE_PREDICATES))
    if not (spatial or temporal or hetero):
        out.append("constraint_free")
    if spatial:
        out.append("spatial")
    if temporal:
        out.append("temporal")
    if hetero:
        out.append("heterogeneous")
    return out
