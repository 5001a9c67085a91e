"""The built-in list scheduler: the earliest-finish rule, and each constraint family it must respect."""

from __future__ import annotations

import pytest
from hypothesis import given

from fleet.model import Assignment, Mission, Progress, Robot, Status, Task, evaluate, load_mission
from fleet.model.mission import FrozenDict
from fleet.schedulers import solve
from fleet.verify import verify
from tests.conftest import EXAMPLES
from tests.strategies import BOUNDED, missions


def _solve(m: Mission, **kw: object) -> dict[str, Assignment]:
    result = solve(m, solver="greedy", **kw)  # type: ignore[arg-type]
    assert result.status is Status.FEASIBLE, result.message
    assert verify(m, result).ok, verify(m, result).violations
    return {a.task: a for a in result.schedule.assignments}


def test_earliest_finish_rule_by_hand() -> None:
    # Two identical robots, durations 3, 2, 1: t3 on r1 [0,1], t2 on r2 [0,2], then t1 where it ends
    # first: r1 [1,4] (r2 would end at 5). Makespan 4.
    m = Mission("m", (Robot("r1"), Robot("r2")), (Task("t1", duration=3), Task("t2", duration=2), Task("t3", duration=1)))
    placed = _solve(m)
    assert {t: (a.robot, a.start, a.end) for t, a in placed.items()} == {
        "t3": ("r1", 0.0, 1.0), "t2": ("r2", 0.0, 2.0), "t1": ("r1", 1.0, 4.0)
    }


def test_result_is_complete() -> None:
    m = load_mission(EXAMPLES / "tidy_house.yaml")
    seen: list[Progress] = []
    result = solve(m, solver="greedy", callbacks=[seen.append])
    assert result.solver == "greedy" and result.feasible
    assert result.makespan == result.schedule.makespan
    assert result.objective == pytest.approx(evaluate(m, result.schedule))
    assert (result.lower_bound, result.gap, result.fallback_from) == (None, None, None)
    assert [(p.makespan, p.objective, p.solver) for p in seen] == [(result.makespan, result.objective, "greedy")]
    auto = solve(m, time_limit=5.0)  # the portfolio starts from greedy's schedule and keeps the better
    assert auto.objective is not None and auto.objective <= result.objective + 1e-9


def test_travel_from_start_and_between_tasks() -> None:
    m = Mission(
        "m",
        (Robot("r", speed=2.0, start="o"),),
        (Task("a", duration=1, location="p"), Task("b", duration=1, after=("a",)), Task("c", duration=1, location="q", after=("b",))),
        locations=FrozenDict({"o": (0.0, 0.0), "p": (6.0, 8.0), "q": (6.0, 0.0)}),
    )
    placed = _solve(m)
    assert (placed["a"].start, placed["a"].travel_from, placed["a"].travel_s) == (5.0, "o", 5.0)  # 10 m at 2 m/s
    assert (placed["b"].start, placed["b"].travel_s) == (6.0, 0.0)  # no location: no move
    assert (placed["c"].start, placed["c"].travel_from) == (11.0, "p")  # 8 m from p after b ends at 7


def test_window_release_is_respected() -> None:
    m = Mission("m", (Robot("r"),), (Task("late", duration=2, window=(50.0, 100.0)), Task("now", duration=2)))
    placed = _solve(m)
    assert placed["late"].start == 50.0 and placed["now"].start == 0.0


def test_impossible_deadline_is_reported_not_violated() -> None:
    m = Mission("m", (Robot("r"),), (Task("a", duration=10), Task("b", duration=10, after=("a",), window=(0.0, 15.0))))
    result = solve(m, solver="greedy")
    assert result.status is Status.UNKNOWN and not result.feasible
    assert result.schedule.assignments == () and result.objective is None
    assert result.message == "greedy cannot finish task 'b' by its deadline 15"


def test_team_task_members_share_start_and_end() -> None:
    m = Mission(
        "m",
        (Robot("a"), Robot("b"), Robot("c")),
        (Task("warm", duration=4, durations=FrozenDict({"a": 4.0})), Task("lift", duration=2, durations=FrozenDict({"c": 5.0}), team_size=3)),
    )
    result = solve(m, solver="greedy")
    assert verify(m, result).ok
    lift = [a for a in result.schedule.assignments if a.task == "lift"]
    assert sorted(a.robot for a in lift) == ["a", "b", "c"]
    assert {(a.start, a.end) for a in lift} == {(4.0, 9.0)}  # waits for a, lasts as long as c


def test_resource_capacity_two() -> None:
    m = Mission("m", tuple(Robot(f"r{i}") for i in range(3)), tuple(Task(f"t{i}", duration=5, uses=("bay",)) for i in range(3)),
                resources=FrozenDict({"bay": 2}))
    placed = _solve(m)
    assert sorted(a.start for a in placed.values()) == [0.0, 0.0, 5.0]


def test_many_resources_settle_on_a_common_free_slot() -> None:
    # Frozen work keeps A busy on [2i, 2i+1] and B on [2i+1, 2i+2]: a task needing both fits only
    # after all of it, at 20. (A bounded settling loop used to stop half way, inside a busy slot.)
    n = 10
    frozen = [Assignment(f"a{i}", "ra", 2 * i, 2 * i + 1) for i in range(n)]
    frozen += [Assignment(f"b{i}", "rb", 2 * i + 1, 2 * i + 2) for i in range(n)]
    tasks = [Task(f"a{i}", durations=FrozenDict({"ra": 1.0}), uses=("A",)) for i in range(n)]
    tasks += [Task(f"b{i}", durations=FrozenDict({"rb": 1.0}), uses=("B",)) for i in range(n)]
    tasks.append(Task("both", durations=FrozenDict({"rc": 0.5}), uses=("A", "B")))
    m = Mission("m", (Robot("ra"), Robot("rb"), Robot("rc")), tuple(tasks), resources=FrozenDict({"A": 1, "B": 1}))
    placed = _solve(m, frozen=frozen)
    assert (placed["both"].start, placed["both"].end) == (20.0, 20.5)
    assert all(placed[a.task] == a for a in frozen)  # frozen work is kept as is


def test_release_time_and_frozen_work() -> None:
    m = load_mission(EXAMPLES / "cross_modal_pois.yaml")
    first = solve(m, solver="greedy")
    done = [a for a in first.schedule.assignments if a.task == "thermal_poi_1"]
    again = solve(m, solver="greedy", frozen=done, release_time=60.0)
    assert verify(m, again).ok
    for a in again.schedule.assignments:
        if a.task == "thermal_poi_1":
            assert a == done[0]
        else:
            assert a.start >= 60.0


@pytest.mark.parametrize("name", ["cross_modal_pois.yaml", "leapfrog.yaml", "tidy_house.yaml"])
def test_examples_schedule_and_verify(name: str) -> None:
    m = load_mission(EXAMPLES / name)
    placed = _solve(m)
    assert set(placed) == set(m.task_ids)
    if name == "leapfrog.yaml":
        # The chain alternates robots; a robot walks its next 3 m (3 s) while the other holds, so
        # after spot_a's first walk the eight 4 s segments run back to back: 3 + 8 x 4.
        assert max(a.end for a in placed.values()) == pytest.approx(35.0)
        assert [placed[f"advance_{r}_{i}"].start for i in (1, 2) for r in "ab"] == [3.0, 7.0, 11.0, 15.0]


def _reference(m: Mission) -> list[tuple[str, str, float, float]]:
    """The earliest-finish rule by brute force: every ready (task, robot) pair evaluated exactly at
    every step, ties by topological position. Single-robot tasks only."""
    from fleet.schedulers.timeline import ResourceTimeline

    order = {tid: i for i, tid in enumerate(m.topological_order)}
    free = {r.id: 0.0 for r in m.robots}
    here = {r.id: r.start for r in m.robots}
    lines = {res: ResourceTimeline(cap) for res, cap in m.resources.items()}
    end: dict[str, float] = {}
    out = []
    dropped: set[tuple[str, str]] = set()
    while len(end) < len(m.tasks):
        pairs = []
        for t in m.tasks:
            if t.id in end or any(p not in end for p in t.after):
                continue
            base = max([0.0, *(end[p] for p in t.after), *([t.window[0]] if t.window else [])])
            for r in m.eligible_robots(t.id):
                if (t.id, r) in dropped:
                    continue
                d = m.duration(t.id, r)
                s = max(base, free[r] + (m.travel_time(r, here[r], t.location) if t.location else 0.0))
                while t.uses:
                    nxt = s
                    for res in t.uses:
                        nxt = lines[res].earliest(nxt, d)
                    if nxt == s:
                        break
                    s = nxt
                pairs.append((s + d, order[t.id], t.id, r, s))
        f, _, tid, rid, s = min(pairs)
        task = m.task(tid)
        if task.window is not None and f > task.window[1] + 1e-9:
            dropped.add((tid, rid))
            continue
        end[tid] = f
        free[rid] = f
        if task.location is not None:
            here[rid] = task.location
        for res in task.uses:
            lines[res].add(s, f)
        out.append((tid, rid, s, f))
    return out


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("size", [(4, 90), (8, 160)])
def test_many_ready_tasks_give_the_brute_force_schedule(size: tuple[int, int], seed: int) -> None:
    # Hundreds of ready candidates per robot take the vectorised path and the exact evaluation of
    # resource tasks in bound order; the schedule must be the pairwise rule's, placement by placement.
    from fleet.bench.missions import generate
    from fleet.schedulers.base import SolveParams
    from fleet.schedulers.greedy import list_schedule

    m = generate(*size, seed, teams=0.0)
    placed, why = list_schedule(m, SolveParams())
    assert why == ""
    got = [(a.task, a.robot, a.start, a.end) for a in placed]
    want = _reference(m)
    assert [g[:2] for g in got] == [w[:2] for w in want]
    assert all(abs(g[2] - w[2]) < 1e-9 and abs(g[3] - w[3]) < 1e-9 for g, w in zip(got, want, strict=True))
    assert verify(m, solve(m, solver="greedy")).ok


@BOUNDED
@given(missions(max_robots=4, max_tasks=8, teams=False))
def test_random_single_robot_missions_give_the_brute_force_schedule(m: Mission) -> None:
    from fleet.schedulers.base import SolveParams
    from fleet.schedulers.greedy import list_schedule

    placed, why = list_schedule(m, SolveParams())
    assert why == ""
    assert [(a.task, a.robot) for a in placed] == [(t, r) for t, r, _, _ in _reference(m)]
