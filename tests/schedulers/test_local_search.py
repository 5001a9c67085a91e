"""The local search that runs before CP-SAT: verified, never worse, really better, frozen work kept."""

from __future__ import annotations

import dataclasses

import pytest
from hypothesis import given
from hypothesis import strategies as st

from fleet.bench.missions import generate
from fleet.model import Assignment, Mission, Robot, Schedule, Task
from fleet.model.mission import FrozenDict
from fleet.model.objective import evaluate
from fleet.schedulers import solve
from fleet.schedulers.auction import auction_schedule
from fleet.schedulers.base import SolveParams, penalised
from fleet.schedulers.greedy import list_schedule
from fleet.schedulers.local_search import applies, improve
from fleet.verify import verify
from tests.strategies import BOUNDED, missions

PARAMS = SolveParams(time_limit=1.0, threads=1)


def _value(m: Mission, assignments: list[Assignment]) -> float:
    return evaluate(m, Schedule.of(m.name, assignments))


@pytest.mark.parametrize("size", [(2, 8), (3, 10), (3, 15), (4, 20)])
@pytest.mark.parametrize("seed", [0, 1])
def test_improves_generated_missions_and_verifies(size: tuple[int, int], seed: int) -> None:
    m = generate(*size, seed=seed)
    start, _ = list_schedule(m, PARAMS)
    seen: list[float] = []
    got = improve(m, PARAMS, start, 2.0, lambda placed, value: seen.append(value))  # wall budget: ample under load
    assert got is not None, "greedy is never a local optimum on these missions"
    placed, value = got
    report = verify(m, Schedule.of(m.name, placed))
    assert report.ok, report.violations[:3]
    assert value == pytest.approx(_value(m, placed))
    assert value < _value(m, start) - 1e-6
    assert seen and seen == sorted(seen, reverse=True)  # each report improves on the last
    assert seen[-1] == pytest.approx(value)


def test_reaches_the_proven_optimum_of_a_small_mission() -> None:
    # gen-2x8-s0: greedy and the auction give 200.6 s; CBC and HiGHS prove 172.06 s optimal
    # (docs/benchmark-results.md). The search gets there from greedy's schedule.
    m = generate(2, 8, seed=0)
    start, _ = list_schedule(m, PARAMS)
    got = improve(m, PARAMS, start, 0.5)
    assert got is not None
    assert Schedule.of(m.name, got[0]).makespan == pytest.approx(172.064, abs=0.01)


def test_deadlines_and_single_server_points_hold() -> None:
    # Two robots, one inspection point that takes one robot at a time, and a deadline that only
    # the slow robot's schedule order can meet: every accepted move must keep both.
    robots = (Robot("fast", frozenset({"scan"}), 2.0, "a"), Robot("slow", frozenset({"scan"}), 1.0, "a"))
    tasks = (
        Task("t0", duration=10.0, requires=frozenset({"scan"}), location="b", uses=("poi",)),
        Task("t1", duration=10.0, requires=frozenset({"scan"}), location="b", uses=("poi",)),
        Task("t2", durations=FrozenDict({"fast": 5.0, "slow": 20.0}), requires=frozenset({"scan"}), location="a",
             after=("t0",), window=(0.0, 40.0)),
        Task("t3", duration=8.0, requires=frozenset({"scan"}), location="a", after=("t1",)),
    )
    m = Mission("dl", robots, tasks, locations=FrozenDict({"a": (0.0, 0.0), "b": (10.0, 0.0)}),
                resources=FrozenDict({"poi": 1}))
    start, _ = list_schedule(m, PARAMS)
    assert start
    got = improve(m, PARAMS, start, 0.2)
    best = got[0] if got is not None else start
    assert verify(m, Schedule.of(m.name, best)).ok
    assert _value(m, best) <= _value(m, start) + 1e-9


def test_travel_table_with_an_unused_place() -> None:
    # An explicit table need only cover the places in use; "store" is listed but never visited.
    robots = (Robot("a", frozenset({"scan"}), start="dock"), Robot("b", frozenset({"scan"}), start="dock"))
    tasks = tuple(Task(f"t{i}", duration=5.0 + i, requires=frozenset({"scan"}), location=("x", "y")[i % 2])
                  for i in range(6))
    table = {"dock": {"x": 4.0, "y": 9.0}, "x": {"y": 6.0}, "store": {"dock": 2.0}}
    m = Mission("table", robots, tasks, travel=FrozenDict({k: FrozenDict(v) for k, v in table.items()}))
    start, _ = list_schedule(m, PARAMS)
    got = improve(m, PARAMS, start, 0.1)
    best = got[0] if got is not None else start
    assert verify(m, Schedule.of(m.name, best)).ok
    assert _value(m, best) <= _value(m, start) + 1e-9


def test_applies_unless_nothing_is_left_to_move() -> None:
    m = generate(4, 12, seed=1)
    start, _ = list_schedule(m, PARAMS)
    assert applies(m, PARAMS)
    assert applies(m, dataclasses.replace(PARAMS, initial_schedule=Schedule.of(m.name, start)))
    assert applies(m, dataclasses.replace(PARAMS, frozen={start[0].task: [start[0]]}))
    shared = next(t for t in m.tasks if len(m.eligible_robots(t.id)) >= 2)
    team = m.with_tasks([dataclasses.replace(t, team_size=2) if t is shared else t for t in m.tasks])
    assert applies(team, PARAMS)
    assert improve(team, PARAMS, start, 0.1) is None  # greedy's start gives the team task one robot
    assert improve(m, PARAMS, start[:-1], 0.1) is None  # a start without some task is not searched from
    everything = {a.task: [a] for a in start}
    assert not applies(m, dataclasses.replace(PARAMS, frozen=everything))  # nothing left to move


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_team_tasks_keep_a_full_crew_that_starts_together(seed: int) -> None:
    m = generate(5, 30, seed=seed, teams=0.2)
    assert any(t.team_size > 1 for t in m.tasks)
    start, _ = list_schedule(m, PARAMS)
    got = improve(m, dataclasses.replace(PARAMS, seed=seed), start, 0.3)
    assert got is not None
    placed, value = got
    assert verify(m, Schedule.of(m.name, placed)).ok
    assert value == pytest.approx(_value(m, placed)) and value < _value(m, start) - 1e-6
    by_task = Schedule.of(m.name, placed).by_task()
    for t in m.tasks:
        assert len({a.robot for a in by_task[t.id]}) == t.team_size


def _frozen_prefix(m: Mission, start: list[Assignment], k: int) -> dict[str, list[Assignment]]:
    """The k earliest-starting assignments, frozen as a replan at their end would freeze them."""
    first = sorted(start, key=lambda a: a.start)[:k]
    return {a.task: [a] for a in first}


def test_frozen_work_stays_as_given_and_the_rest_improves() -> None:
    m = generate(4, 20, seed=2)
    start, _ = auction_schedule(m, PARAMS)
    frozen = _frozen_prefix(m, start, 4)
    params = dataclasses.replace(PARAMS, frozen=frozen, release_time=max(a.end for f in frozen.values() for a in f))
    seeded, _ = list_schedule(m, params)
    got = improve(m, params, seeded, 0.3)
    assert got is not None
    placed, value = got
    assert verify(m, Schedule.of(m.name, placed)).ok
    by_task = {a.task: a for a in placed}
    for tid, (a,) in frozen.items():
        assert by_task[tid] == a
    assert all(a.start >= params.release_time - 1e-9 for a in placed if a.task not in frozen)
    assert value < _value(m, seeded) - 1e-6


def test_stability_keeps_robots_when_moving_costs_more_than_it_wins() -> None:
    m = generate(3, 15, seed=1)
    plan, _ = list_schedule(m, PARAMS)
    hint = Schedule.of(m.name, plan)
    robots = {a.task: a.robot for a in plan}
    sticky = dataclasses.replace(PARAMS, initial_schedule=hint, stability=10_000.0)
    got = improve(m, sticky, plan, 0.2)
    if got is not None:  # re-ordering alone may still win
        assert {a.task: a.robot for a in got[0]} == robots
        assert verify(m, Schedule.of(m.name, got[0])).ok
    loose = dataclasses.replace(PARAMS, initial_schedule=hint, stability=0.0)
    free = improve(m, loose, plan, 0.2)
    assert free is not None and {a.task: a.robot for a in free[0]} != robots


def test_zero_budget_returns_nothing() -> None:
    m = generate(3, 10, seed=0)
    start, _ = auction_schedule(m, PARAMS)
    assert improve(m, PARAMS, start, 0.0) is None


def test_cpsat_reports_the_local_search_and_keeps_it_as_warm_start() -> None:
    m = generate(3, 15, seed=0)
    seen = []
    res = solve(m, solver="cpsat", time_limit=1.0, threads=2, callbacks=[seen.append])
    assert verify(m, res).ok
    names = [p.solver for p in seen]
    assert "local-search" in names
    local = [p for p in seen if p.solver == "local-search"]
    assert res.objective is not None and res.objective <= local[-1].objective + 1e-6
    # A hinted (replanning-style) solve with a heavy stability term searches around the hint and
    # keeps every task on its robot.
    plan, _ = list_schedule(m, PARAMS)
    again = solve(m, solver="cpsat", time_limit=0.5, threads=2, initial_schedule=Schedule.of(m.name, plan),
                  stability=10_000.0)
    assert verify(m, again).ok
    assert {a.task: a.robot for a in again.schedule.assignments} == {a.task: a.robot for a in plan}


@BOUNDED
@given(missions(teams=False))
def test_random_missions_stay_verified_and_never_get_worse(m: Mission) -> None:
    start, _ = list_schedule(m, PARAMS)
    if not start:
        return
    got = improve(m, PARAMS, start, 0.05)
    if got is None:
        return
    assert verify(m, Schedule.of(m.name, got[0])).ok
    assert got[1] <= _value(m, start) + 1e-9


@BOUNDED
@given(missions(), st.integers(0, 3), st.sampled_from([0.0, 0.5, 50.0]))
def test_random_replans_keep_frozen_work_and_never_get_worse(m: Mission, k: int, stability: float) -> None:
    # Frozen: the k earliest assignments of greedy's plan (any team size); the rest must be single-robot.
    plan, _ = list_schedule(m, PARAMS)
    if not plan:
        return
    frozen: dict[str, list[Assignment]] = {}
    for a in sorted(plan, key=lambda a: (a.start, a.task)):
        if len(frozen) >= k and a.task not in frozen:
            break
        frozen.setdefault(a.task, []).append(a)
    m = m.with_tasks([t if t.id in frozen else dataclasses.replace(t, team_size=1) for t in m.tasks])
    params = dataclasses.replace(PARAMS, frozen=frozen, initial_schedule=Schedule.of(m.name, plan),
                                 stability=stability)
    start, _ = list_schedule(m, params)
    if not start or not applies(m, params):
        return
    got = improve(m, params, start, 0.05)
    if got is None:
        return
    placed = Schedule.of(m.name, got[0])
    assert verify(m, placed).ok
    assert {a for a in placed.assignments if a.task in frozen} == {a for f in frozen.values() for a in f}
    assert got[1] <= penalised(m, params, Schedule.of(m.name, start)) + 1e-9
    assert got[1] == pytest.approx(penalised(m, params, placed))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_resuming_a_decode_from_a_checkpoint_gives_the_full_decode(seed: int) -> None:
    # The search re-decodes a move only from the checkpoint before the first position it changes.
    import random

    from fleet.schedulers import local_search as ls

    m = generate(5, 60, seed=seed)
    params = dataclasses.replace(PARAMS, frozen=_frozen_prefix(m, list_schedule(m, PARAMS)[0], 5))
    start, _ = list_schedule(m, params)
    d = ls._data(m, params)
    index = {t: i for i, t in enumerate(d.ids)}
    rindex = {r: i for i, r in enumerate(d.robots)}
    robot = [0] * len(d.ids)
    first = {}
    for a in start:
        if a.task in index:
            robot[index[a.task]], first[index[a.task]] = rindex[a.robot], a.start
    order = sorted(range(len(d.ids)), key=lambda t: (first[t], t))
    checkpoints = ls._Checkpoints()
    ls._decode(d, order, robot, keep=checkpoints)
    search = ls._Search(d, random.Random(seed), lambda *_: None)
    rng = random.Random(seed)
    for _ in range(60):
        t = rng.randrange(len(order))
        r, i = rng.choice(search.moves(order, robot, t))
        cand_order, cand_robot = search.apply(order, robot, t, r, i)
        assert ls._decode(d, cand_order, cand_robot, resume=(min(i, order.index(t)), checkpoints)) == ls._decode(
            d, cand_order, cand_robot)


def test_large_descent_moves_the_longest_path_and_beats_the_auction() -> None:
    # 500 tasks: the descent of large missions (tasks on a longest path, ranked by insertion.py).
    m = generate(20, 500, 1, teams=0.05)
    start, why = auction_schedule(m, PARAMS)
    assert not why
    seen: list[float] = []
    got = improve(m, PARAMS, start, 3.0, lambda a, v: seen.append(v))
    assert got is not None
    found = Schedule.of(m.name, got[0])
    assert verify(m, found).ok
    assert got[1] == pytest.approx(evaluate(m, found))
    assert got[1] < _value(m, start) - 1e-6 and found.makespan < Schedule.of(m.name, start).makespan
    assert seen and seen[-1] == pytest.approx(got[1])  # the best is reported before the search returns
    assert {a.task for a in found.assignments} == {t.id for t in m.tasks}
