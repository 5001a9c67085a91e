"""Golden tests for fleet.bench.evaluation: every rule of docs/evaluation.md section 1.

The cases port what PARTNR's own test_evaluation.py checks (dependency tables, constraint
tables, unroll expectations, percent complete) plus the quirks, in our own words. States are a
tiny hand-made `EvalState` so each expectation can be read off the test.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

import pytest

from fleet.bench.evaluation import (
    NO_QUIRKS,
    Constraint,
    Dependency,
    Evaluation,
    HouseholdView,
    Proposition,
    PropositionResult,
    Quirks,
    Tracker,
    categories_of,
    check_constraint,
    dependency_holds,
    evaluate_proposition,
    relation_holds,
    unroll,
)
from fleet.execution.household import HouseholdState, apply
from fleet.model.scene import scene_from_dict


class FakeState:
    """relations: obj -> (relation, target); rooms: entity -> room; near: adjacent pairs;
    flags: entity -> {flag: value} (the keys are what it affords)."""

    def __init__(
        self,
        relations: Mapping[str, tuple[str, str]] | None = None,
        rooms: Mapping[str, str] | None = None,
        near: Iterable[tuple[str, str]] = (),
        flags: Mapping[str, Mapping[str, bool]] | None = None,
    ) -> None:
        self.relations = dict(relations or {})
        self.rooms = dict(rooms or {})
        self.near = {frozenset(p) for p in near}
        self.flags = {k: dict(v) for k, v in (flags or {}).items()}

    def relation_of(self, obj: str) -> tuple[str, str] | None:
        return self.relations.get(obj)

    def room_of(self, entity: str) -> str | None:
        return self.rooms.get(entity)

    def are_next_to(self, a: str, b: str) -> bool:
        return frozenset((a, b)) in self.near

    def flag(self, entity: str, name: str) -> bool:
        return self.flags.get(entity, {}).get(name, False)

    def has_flag(self, entity: str, name: str) -> bool:
        return name in self.flags.get(entity, {})


def P(name: str, **args: Any) -> Proposition:
    return Proposition(name, args)


def on_top(objs: list[str], recs: list[str], number: int = 1, same: bool = False) -> Proposition:
    return P("is_on_top", object_handles=objs, receptacle_handles=recs, number=number, is_same_receptacle=same)


def sat(state: FakeState, prop: Proposition, quirks: Quirks = NO_QUIRKS) -> bool:
    return evaluate_proposition(state, prop, quirks).is_satisfied


# -- predicates -------------------------------------------------------------------------------


def test_on_top_and_inside_distinguish_the_relation() -> None:
    s = FakeState({"cup": ("on", "table"), "fork": ("within", "drawer")})
    assert sat(s, on_top(["cup"], ["table"]))
    assert not sat(s, on_top(["fork"], ["drawer"]))
    assert sat(s, P("is_inside", object_handles=["fork"], receptacle_handles=["drawer"]))
    assert not sat(s, P("is_inside", object_handles=["cup"], receptacle_handles=["table"]))
    assert not sat(s, on_top(["cup"], ["shelf"]))


def test_in_room_on_floor_and_a_held_object_is_in_its_holders_room() -> None:
    s = FakeState({"ball": ("floor", "hall"), "cup": ("held", "agent_0")}, rooms={"ball": "hall", "cup": "kitchen"})
    assert sat(s, P("is_in_room", object_handles=["cup"], room_ids=["kitchen"]))
    assert not sat(s, P("is_in_room", object_handles=["cup"], room_ids=["hall"]))
    assert sat(s, P("is_on_floor", object_handles=["ball"]))
    assert not sat(s, P("is_on_floor", object_handles=["cup"]))


def test_household_view_reports_held_objects_in_the_holders_room() -> None:
    scene = scene_from_dict({
        "rooms": [{"id": "kitchen_0", "xy": [0, 0]}, {"id": "hall_0", "xy": [5, 0]}],
        "furniture": [{"id": "table_0", "class": "table", "room": "kitchen_0"}],
        "objects": [{"id": "cup_0", "class": "cup", "on": "table_0"}],
    })
    st = HouseholdState.initial(scene, {"a": "table_0"})
    prop = P("is_in_room", object_handles=["cup_0"], room_ids=["hall_0"])
    assert apply(st, "a", "pick", {"object": "cup_0"})
    assert not sat(HouseholdView(st), prop)  # type: ignore[arg-type]
    assert apply(st, "a", "navigate", {"target": "hall_0"})
    assert sat(HouseholdView(st), prop)  # type: ignore[arg-type]
    assert not sat(HouseholdView(st), on_top(["cup_0"], ["table_0"]))  # type: ignore[arg-type]


def test_next_to_is_symmetric_and_b_may_be_furniture() -> None:
    s = FakeState(near=[("phone", "bedside_table"), ("book", "lamp")])
    assert sat(s, P("is_next_to", entity_handles_a=["lamp"], entity_handles_b=["book"]))
    assert sat(s, P("is_next_to", entity_handles_a=["phone"], entity_handles_b=["bedside_table"]))
    assert not sat(s, P("is_next_to", entity_handles_a=["phone"], entity_handles_b=["lamp"]))


def test_clustered_needs_one_component_with_n_i_of_each_group() -> None:
    groups = [["toy_1", "toy_2"], ["book_1", "book_2", "book_3"], ["hat_1"]]
    clustered = P("is_clustered", **{"*args": groups, "number": [1, 2, 1]})
    chain = FakeState(near=[("toy_1", "book_1"), ("book_1", "book_2"), ("book_2", "hat_1")])
    r = evaluate_proposition(chain, clustered)
    assert r.is_satisfied
    assert r.info["*args"] == (["toy_1"], ["book_1", "book_2"], ["hat_1"])
    # the hat is adjacent to a book, but in a different component from the second book
    split = FakeState(near=[("toy_1", "book_1"), ("book_1", "book_2"), ("book_3", "hat_1")])
    assert not sat(split, clustered)
    assert not sat(FakeState(), P("is_clustered", **{"*args": [["a", "b"]], "number": [2]}))
    assert sat(FakeState(near=[("a", "b")]), P("is_clustered", **{"*args": [["a", "b"]], "number": [2]}))


@pytest.mark.parametrize(("name", "flag", "value", "expected"), [
    ("is_clean", "is_clean", True, True), ("is_dirty", "is_clean", True, False),
    ("is_clean", "is_clean", False, False), ("is_dirty", "is_clean", False, True),
    ("is_filled", "is_filled", True, True), ("is_empty", "is_filled", True, False),
    ("is_empty", "is_filled", False, True), ("is_filled", "is_filled", False, False),
    ("is_powered_on", "is_powered_on", True, True), ("is_powered_off", "is_powered_on", True, False),
    ("is_powered_off", "is_powered_on", False, True), ("is_powered_on", "is_powered_on", False, False),
])
def test_object_state_predicates_and_their_negations(name: str, flag: str, value: bool, expected: bool) -> None:
    assert sat(FakeState(flags={"x": {flag: value}}), P(name, object_handles=["x"])) is expected


def test_an_entity_that_does_not_afford_a_state_never_satisfies_it() -> None:
    s = FakeState(flags={"cup": {"is_clean": False}})
    assert sat(s, P("is_dirty", object_handles=["cup"]))
    assert not sat(s, P("is_empty", object_handles=["cup"]))  # cups here do not afford filling
    assert not sat(s, P("is_powered_off", object_handles=["cup"]))


def test_handle_lists_mean_any_of_and_info_names_the_satisfying_pair() -> None:
    s = FakeState({"fork_2": ("on", "table_b")})
    r = evaluate_proposition(s, on_top(["fork_1", "fork_2"], ["table_a", "table_b"]))
    assert r.is_satisfied
    assert dict(r.info) == {"object_handles": "fork_2", "receptacle_handles": "table_b"}
    assert not sat(FakeState({"fork_2": ("on", "shelf")}), on_top(["fork_1", "fork_2"], ["table_a", "table_b"]))


def test_number_counts_distinct_objects_across_receptacles() -> None:
    prop = on_top(["f1", "f2", "f3"], ["t1", "t2"], number=2)
    assert not sat(FakeState({"f1": ("on", "t1")}), prop)
    r = evaluate_proposition(FakeState({"f1": ("on", "t1"), "f3": ("on", "t2")}), prop)
    assert r.is_satisfied and r.info["object_handles"] == "f3"  # the pair that reached the count


def test_is_same_receptacle_needs_number_objects_on_one_receptacle() -> None:
    prop = on_top(["f1", "f2", "f3"], ["t1", "t2"], number=2, same=True)
    assert not sat(FakeState({"f1": ("on", "t1"), "f3": ("on", "t2")}), prop)
    r = evaluate_proposition(FakeState({"f1": ("on", "t2"), "f3": ("on", "t2")}), prop)
    assert r.is_satisfied and r.info["receptacle_handles"] == "t2"
    same_room = P("is_in_room", object_handles=["a", "b"], room_ids=["r1", "r2"], number=2, is_same_room=True)
    assert not sat(FakeState(rooms={"a": "r1", "b": "r2"}), same_room)
    assert sat(FakeState(rooms={"a": "r2", "b": "r2"}), same_room)
    same_b = P("is_next_to", entity_handles_a=["a", "b"], entity_handles_b=["c", "d"], number=2, is_same_b=True)
    assert not sat(FakeState(near=[("a", "c"), ("b", "d")]), same_b)
    assert sat(FakeState(near=[("a", "d"), ("b", "d")]), same_b)


def test_quirk_1_last_pair_decides_when_the_count_is_not_reached() -> None:
    prop = on_top(["x", "y"], ["t"], number=2)
    last_only = FakeState({"y": ("on", "t")})
    first_only = FakeState({"x": ("on", "t")})
    assert not sat(last_only, prop)
    assert not sat(first_only, prop)
    quirky = Quirks(last_pair=True)
    assert sat(last_only, prop, quirky)  # only one of two placed, yet satisfied: the bug
    assert not sat(first_only, prop, quirky)  # list order decides
    assert sat(FakeState(flags={"b": {"is_clean": True}, "a": {"is_clean": False}}),
               P("is_clean", object_handles=["a", "b"], number=2), quirky)


# -- unrolling --------------------------------------------------------------------------------


def test_unroll_appends_copies_and_updates_every_constraint() -> None:
    ev = Evaluation(
        (on_top(["p0"], ["t"]), on_top(["a", "b", "c"], ["t"], number=3), on_top(["q"], ["s"])),
        (Dependency((1,), (0,), "after_satisfied", "any"),),
        (
            Constraint("TemporalConstraint", dag_edges=((0, 1), (1, 2)), n_propositions=3),
            Constraint("SameArgConstraint", proposition_indices=(1, 2), arg_names=("receptacle_handles", "receptacle_handles")),
            Constraint("DifferentArgConstraint", proposition_indices=(0, 1), arg_names=("object_handles", "object_handles")),
            Constraint("TerminalSatisfactionConstraint", proposition_indices=(0, 1, 2)),
        ),
    )
    u = unroll(ev)
    assert [p.args["number"] for p in u.propositions] == [1, 3, 1, 1, 2]
    assert u.propositions[3].args["object_handles"] == ["a", "b", "c"]
    temporal, same, different, terminal, different_copy_1, different_copy_2 = u.constraints
    assert set(temporal.dag_edges) == {(0, 1), (1, 2), (3, 2), (0, 3), (4, 2), (0, 4)}
    assert same.proposition_indices == (1, 2, 3, 4)
    assert same.arg_names == ("receptacle_handles",) * 4
    assert different.proposition_indices == (0, 1)
    assert different_copy_1.proposition_indices == (0, 3)
    assert different_copy_2.proposition_indices == (0, 4)
    assert terminal.proposition_indices == (0, 1, 2, 3, 4)
    assert all(c.n_propositions == 5 for c in u.constraints)
    assert u.dependencies[0].proposition_indices == (1, 3, 4)
    quirky = unroll(ev, Quirks(unroll_dependency_counter=True))
    assert quirky.dependencies[0].proposition_indices == (1, 1, 2)  # loop counters, not indices


def test_list_valued_number_is_not_unrolled() -> None:
    ev = Evaluation((P("is_clustered", **{"*args": [["a", "b"], ["c"]], "number": [2, 1]}),))
    assert len(unroll(ev).propositions) == 1


def test_unrolled_copies_give_partial_credit() -> None:
    t = Tracker(Evaluation((on_top(["a", "b", "c"], ["t"], number=3),)))
    t.update(FakeState({"a": ("on", "t"), "b": ("on", "t")}))
    assert t.percent_complete == pytest.approx(2 / 3)
    assert not t.success


# -- dependencies -----------------------------------------------------------------------------


def hist(*values: bool) -> list[tuple[PropositionResult, ...]]:
    return [(PropositionResult(v),) for v in values]


@pytest.mark.parametrize(("relation", "history", "expected"), [
    ("while_satisfied", [], False), ("while_satisfied", [True], True), ("while_satisfied", [True, False], False),
    ("while_satisfied", [False, True], True),
    ("after_satisfied", [], False), ("after_satisfied", [False], False), ("after_satisfied", [True, False], True),
    ("after_unsatisfied", [], False), ("after_unsatisfied", [True], False), ("after_unsatisfied", [False, True], False),
    ("after_unsatisfied", [True, False], True), ("after_unsatisfied", [True, False, True], True),
    ("before_satisfied", [], True), ("before_satisfied", [False, False], True), ("before_satisfied", [False, True], False),
])
def test_dependency_relations(relation: str, history: list[bool], expected: bool) -> None:
    assert relation_holds(relation, hist(*history), 0) is expected


def test_dependency_modes_all_and_any() -> None:
    history = [(PropositionResult(True), PropositionResult(False), PropositionResult(False))]
    assert dependency_holds(Dependency((2,), (0, 1), "after_satisfied", "any"), history)
    assert not dependency_holds(Dependency((2,), (0, 1), "after_satisfied", "all"), history)
    both = [(PropositionResult(True), PropositionResult(True), PropositionResult(False))]
    assert dependency_holds(Dependency((2,), (0, 1), "after_satisfied", "all"), both)


def test_dependency_is_checked_on_the_history_before_the_current_step() -> None:
    # next_to(a, b) is only queried while a is on the table (auto-dependency (a) of PARTNR).
    ev = Evaluation(
        (on_top(["a"], ["t"]), P("is_next_to", entity_handles_a=["a"], entity_handles_b=["b"])),
        (Dependency((1,), (0,), "while_satisfied", "any"),),
    )
    t = Tracker(ev)
    t.update(FakeState())
    done = FakeState({"a": ("on", "t")}, near=[("a", "b")])
    step = t.update(done)  # a lands on the table next to b in the same step
    assert step.results[0].is_satisfied
    assert not step.results[1].is_satisfied  # not evaluated: the previous state did not have a on t
    assert step.results[1].info == {"entity_handles_a": "", "entity_handles_b": ""}
    assert t.update(done).results[1].is_satisfied
    assert t.satisfied_at == [1, 2]
    # once a leaves the table, next_to is no longer queried
    t.update(FakeState(near=[("a", "b")]))
    assert not t.update(FakeState(near=[("a", "b")])).results[1].is_satisfied


def test_after_satisfied_dependency_gates_a_multi_step_move() -> None:
    # move the plant to the coffee table, then to the shelves; the shelf step counts only afterwards
    ev = Evaluation(
        (on_top(["plant"], ["coffee_table"]), on_top(["plant"], ["shelves"])),
        (Dependency((1,), (0,), "after_satisfied", "any"),),
        (Constraint("TemporalConstraint", dag_edges=((0, 1),)),
         Constraint("TerminalSatisfactionConstraint", proposition_indices=(1,))),
    )
    direct = Tracker(ev)
    direct.update(FakeState())
    direct.update(FakeState({"plant": ("on", "shelves")}))
    assert direct.satisfied_at == [-1, -1]
    t = Tracker(ev)
    for rel in ({}, {"plant": ("on", "coffee_table")}, {"plant": ("held", "h")}, {"plant": ("on", "shelves")}):
        t.update(FakeState(rel))
    assert t.satisfied_at == [1, 3]
    assert t.success  # proposition 0 is not terminal, so leaving the coffee table is fine


def test_before_satisfied_dependency() -> None:
    ev = Evaluation((on_top(["a"], ["t"]), on_top(["b"], ["t"])), (Dependency((1,), (0,), "before_satisfied"),))
    t = Tracker(ev)
    t.update(FakeState())
    t.update(FakeState({"a": ("on", "t")}))
    t.update(FakeState({"a": ("on", "t"), "b": ("on", "t")}))
    assert t.satisfied_at == [1, -1]


def test_after_unsatisfied_dependency() -> None:
    ev = Evaluation((on_top(["a"], ["t"]), on_top(["b"], ["t"])), (Dependency((1,), (0,), "after_unsatisfied"),))
    t = Tracker(ev)
    for rel in ({"b": ("on", "t")}, {"a": ("on", "t"), "b": ("on", "t")}, {"b": ("on", "t")}, {"b": ("on", "t")}):
        t.update(FakeState(rel))
    assert t.satisfied_at == [1, 3]


# -- constraints ------------------------------------------------------------------------------


def results(*vals: bool, info: Mapping[str, Any] | None = None) -> tuple[PropositionResult, ...]:
    return tuple(PropositionResult(v, info or {}) for v in vals)


@pytest.mark.parametrize(("satisfied_at", "expected"), [
    ([1, 2, 3], [True, True, True]),
    ([1, 1, 3], [True, False, True]),  # strict: same step as the ancestor is out of order
    ([2, 1, 3], [True, False, True]),
    ([1, 2, 2], [True, True, False]),
    ([-1, 2, 3], [True, False, False]),  # an ancestor never satisfied invalidates all descendants
    ([3, 1, 2], [True, False, False]),  # 2's ancestors are 0 and 1 (transitively)
    ([1, -1, 2], [True, False, False]),  # unsatisfied itself fails too; it is incomplete anyway
])
def test_temporal_constraint(satisfied_at: list[int], expected: list[bool]) -> None:
    c = Constraint("TemporalConstraint", dag_edges=((0, 1), (1, 2)))
    assert check_constraint(c, [], satisfied_at) == expected


def test_temporal_nodes_outside_the_dag_are_unconstrained() -> None:
    c = Constraint("TemporalConstraint", dag_edges=((0, 1),))
    assert check_constraint(c, [], [5, 6, 0]) == [True, True, True]
    fan = Constraint("TemporalConstraint", dag_edges=((0, 2), (1, 2)))
    assert check_constraint(fan, [], [1, 4, 3]) == [True, True, False]
    assert check_constraint(fan, [], [1, 2, 3]) == [True, True, True]


def test_terminal_satisfaction_constraint() -> None:
    c = Constraint("TerminalSatisfactionConstraint", proposition_indices=(0, 1))
    states = [results(False, False, False), results(True, True, True), results(True, False, False)]
    assert check_constraint(c, states, [1, 1, 1]) == [True, False, True]  # 2 is not listed
    assert check_constraint(c, states, [1, -1, -1]) == [True, True, True]  # never satisfied: not invalidated


def tie_states(values: list[str | None], times: list[int]) -> tuple[list[tuple[PropositionResult, ...]], list[int]]:
    """A state sequence where proposition i is first satisfied at times[i] on receptacle values[i]."""
    n_steps = max(times) + 1
    states = []
    for k in range(n_steps):
        states.append(tuple(
            PropositionResult(True, {"receptacle_handles": v}) if t != -1 and t <= k and v is not None
            else PropositionResult(False, {"receptacle_handles": ""})
            for v, t in zip(values, times, strict=True)
        ))
    return states, times


def same(idx: tuple[int, ...]) -> Constraint:
    return Constraint("SameArgConstraint", proposition_indices=idx, arg_names=("receptacle_handles",) * len(idx))


def different(idx: tuple[int, ...]) -> Constraint:
    return Constraint("DifferentArgConstraint", proposition_indices=idx, arg_names=("receptacle_handles",) * len(idx))


def test_same_arg_constraint_the_first_satisfied_sets_the_reference() -> None:
    states, at = tie_states(["table_1", "table_1", "table_2"], [1, 2, 3])
    assert check_constraint(same((0, 1, 2)), states, at) == [True, True, False]
    # ordering is by satisfaction time, not list order: proposition 2 came first here
    states, at = tie_states(["table_1", "table_1", "table_2"], [2, 3, 1])
    assert check_constraint(same((0, 1, 2)), states, at) == [False, False, True]
    # an unsatisfied proposition takes no part
    states, at = tie_states(["table_1", None, "table_1"], [1, -1, 2])
    assert check_constraint(same((0, 1, 2)), states, at) == [True, True, True]


def test_different_arg_constraint() -> None:
    states, at = tie_states(["table_1", "table_2", "table_1"], [1, 2, 3])
    assert check_constraint(different((0, 1, 2)), states, at) == [True, True, False]
    states, at = tie_states(["table_1", "table_2", "table_3"], [1, 2, 3])
    assert check_constraint(different((0, 1, 2)), states, at) == [True, True, True]


def test_quirk_2_strings_compared_as_character_sets() -> None:
    states, at = tie_states(["table_1", "table_2"], [1, 2])
    assert check_constraint(same((0, 1)), states, at) == [True, False]
    assert check_constraint(different((0, 1)), states, at) == [True, True]
    quirky = Quirks(string_as_set=True)
    assert check_constraint(same((0, 1)), states, at, quirky) == [True, True]  # share letters: "match"
    assert check_constraint(different((0, 1)), states, at, quirky) == [True, False]
    states, at = tie_states(["xval", "diff"], [1, 2])  # no common character: the upstream test's case
    assert check_constraint(different((0, 1)), states, at, quirky) == [True, True]


def test_same_arg_on_a_cluster_group() -> None:
    states = [
        (PropositionResult(False, {"*args": ""}), PropositionResult(False, {"*args": ""})),
        (PropositionResult(True, {"*args": (["a"], ["t1"])}), PropositionResult(False, {"*args": ""})),
        (PropositionResult(True, {"*args": (["a"], ["t1"])}), PropositionResult(True, {"*args": (["b"], ["t1"])})),
    ]
    c = Constraint("SameArgConstraint", proposition_indices=(0, 1), arg_names=("*args_1", "*args_1"))
    assert check_constraint(c, states, [1, 2]) == [True, True]
    d = Constraint("DifferentArgConstraint", proposition_indices=(0, 1), arg_names=("*args_0", "*args_0"))
    assert check_constraint(d, states, [1, 2]) == [True, True]


# -- percent complete and success -------------------------------------------------------------


def test_percent_complete_counts_ever_satisfied_and_valid() -> None:
    ev = Evaluation(
        tuple(on_top([o], ["t"]) for o in ("a", "b", "c", "d")),
        (),
        (Constraint("TemporalConstraint", dag_edges=((0, 1),)),
         Constraint("TerminalSatisfactionConstraint", proposition_indices=(0, 1, 2, 3))),
    )
    t = Tracker(ev)
    t.update(FakeState())
    t.update(FakeState({"a": ("on", "t"), "b": ("on", "t"), "c": ("on", "t")}))  # b with a: out of order
    assert t.percent_complete == pytest.approx(2 / 4)
    t.update(FakeState({"a": ("on", "t"), "b": ("on", "t")}))  # c undone: terminal invalidates it
    assert t.percent_complete == pytest.approx(1 / 4)
    assert t.invalidated_by(1) == ["TemporalConstraint"]
    assert t.invalidated_by(2) == ["TerminalSatisfactionConstraint"]
    assert t.invalidated_by(3) == []
    assert not t.success


def test_satisfied_without_terminal_constraint_stays_complete() -> None:
    t = Tracker(Evaluation((on_top(["a"], ["t"]),)))
    t.update(FakeState({"a": ("on", "t")}))
    t.update(FakeState())
    assert t.percent_complete == 1.0 and t.success  # ever satisfied is enough without the terminal check


def test_success_and_empty_evaluation() -> None:
    t = Tracker(Evaluation((on_top(["a"], ["t"]), on_top(["b"], ["t"]))))
    t.update(FakeState())
    assert (t.percent_complete, t.success) == (0.0, False)
    t.update(FakeState({"a": ("on", "t"), "b": ("on", "t")}))
    assert (t.percent_complete, t.success) == (1.0, True)
    empty = Tracker(Evaluation(()))
    empty.update(FakeState())
    assert (empty.percent_complete, empty.success) == (0.0, False)


def test_satisfied_in_the_initial_state_is_recorded_at_step_zero() -> None:
    t = Tracker(Evaluation((on_top(["a"], ["t"]),)))
    t.update(FakeState({"a": ("on", "t")}), 0.0, "initial")
    assert t.satisfied_at == [0] and t.first_satisfied_time(0) == 0.0


def test_categories_follow_partnr_task_types() -> None:
    free = Evaluation((on_top(["a"], ["t"]),), (), (Constraint("TemporalConstraint", dag_edges=()),))
    assert categories_of(free) == ["constraint_free"]
    both = Evaluation(
        (on_top(["a"], ["t"]), P("is_next_to", entity_handles_a=["a"], entity_handles_b=["b"]), P("is_clean", object_handles=["a"])),
        (), (Constraint("TemporalConstraint", dag_edges=((0, 2),)),),
    )
    assert categories_of(both) == ["spatial", "temporal", "heterogeneous"]


def test_quirks_by_name() -> None:
    assert Quirks.of(["last-pair", "string_as_set"]) == Quirks(last_pair=True, string_as_set=True)
    with pytest.raises(ValueError, match="unknown quirk"):
        Quirks.of(["nope"])


def test_household_view_next_to_is_made_by_place_and_cleared_by_pick() -> None:
    scene = scene_from_dict({
        "rooms": [{"id": "kitchen_0", "xy": [0, 0]}],
        "furniture": [{"id": "table_0", "class": "table", "room": "kitchen_0"},
                      {"id": "cabinet_0", "class": "cabinet", "room": "kitchen_0", "openable": True},
                      {"id": "sink_0", "class": "sink", "room": "kitchen_0", "faucet": True, "states": {"is_clean": False}}],
        "objects": [{"id": "cup_0", "class": "cup", "on": "table_0", "states": {"is_clean": False}},
                    {"id": "jug_0", "class": "jug", "within": "cabinet_0"}],
    })
    st = HouseholdState.initial(scene, {"h": "table_0"})
    view = HouseholdView(st)
    near = P("is_next_to", entity_handles_a=["cup_0"], entity_handles_b=["sink_0"])
    assert apply(st, "h", "pick", {"object": "cup_0"})
    assert apply(st, "h", "navigate", {"target": "sink_0"})
    assert apply(st, "h", "place", {"object": "cup_0", "relation": "on", "target": "sink_0"})
    assert not sat(view, near)  # type: ignore[arg-type]  # on it is not next to it
    assert apply(st, "h", "pick", {"object": "cup_0"})
    assert apply(st, "h", "navigate", {"target": "table_0"})
    assert apply(st, "h", "place", {"object": "cup_0", "relation": "on", "target": "table_0", "next_to": "sink_0"})
    assert sat(view, near)  # type: ignore[arg-type]
    assert sat(view, P("is_next_to", entity_handles_a=["sink_0"], entity_handles_b=["cup_0"]))  # type: ignore[arg-type]
    assert apply(st, "h", "pick", {"object": "cup_0"})
    assert not sat(view, near)  # type: ignore[arg-type]
    # state flags and affordances come through the view; the jug affords nothing
    assert sat(view, P("is_dirty", object_handles=["cup_0"]))  # type: ignore[arg-type]
    assert not sat(view, P("is_dirty", object_handles=["jug_0"]))  # type: ignore[arg-type]
    assert sat(view, P("is_dirty", object_handles=["sink_0"]))  # type: ignore[arg-type]
    assert view.relation_of("jug_0") == ("within", "cabinet_0") and view.relation_of("sink_0") is None
