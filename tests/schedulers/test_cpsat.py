"""CP-SAT back-end: exact constraint semantics on tiny missions, Kacem optima, bad input."""

from __future__ import annotations

import pytest

from fleet.cli import main
from fleet.errors import InputError
from fleet.model import FrozenDict, Mission, Objective, Robot, Task, read_fjsp
from fleet.model.schedule import Assignment, Result, Schedule, Status
from fleet.schedulers import solve
from fleet.verify import verify
from tests.conftest import DATA, KACEM

MAKESPAN = Objective(alpha=1.0, beta=0.0, lambda_=0.0)
CP = DATA / "cpsat"


def mission(tasks: list[Task], robots: list[Robot] | None = None, **kw: object) -> Mission:
    objective = kw.pop("objective", MAKESPAN)
    return Mission(
        name="t", robots=tuple(robots or [Robot("r1"), Robot("r2")]), tasks=tuple(tasks),
        objective=objective, **kw,  # type: ignore[arg-type]
    )


def travel_mission() -> Mission:
    # o=(0,0), p=(3,0), q=(3,4): o->p 3 s, p->q 4 s, o->q 5 s. Best: p at 3, q at 3 + 1 + 4 = 8.
    return mission(
        [Task("p", duration=1, location="p"), Task("q", duration=1, location="q")],
        [Robot("r1", start="o")],
        locations=FrozenDict({"o": (0.0, 0.0), "p": (3.0, 0.0), "q": (3.0, 4.0)}),
    )


def run(m: Mission, solver: str = "cpsat", **kw: object) -> Result:
    res = solve(m, solver=solver, time_limit=kw.pop("time_limit", 5.0), threads=2, **kw)  # type: ignore[arg-type]
    assert verify(m, res).ok, verify(m, res).violations
    return res


def starts(res: Result) -> dict[str, float]:
    return {a.task: a.start for a in res.schedule.assignments}


def robots_of(res: Result) -> dict[str, set[str]]:
    out: dict[str, set[str]] = {}
    for a in res.schedule.assignments:
        out.setdefault(a.task, set()).add(a.robot)
    return out


def test_precedence_fans_out_to_both_robots() -> None:
    m = mission([Task("a", duration=2), Task("b", duration=3, after=("a",)), Task("c", duration=1, after=("a",))])
    res = run(m)
    assert res.status is Status.OPTIMAL
    assert starts(res) == {"a": 0, "b": 2, "c": 2}
    assert res.makespan == 5 and res.lower_bound == 5 and res.gap == 0


def test_travel_from_start_and_between_tasks() -> None:
    res = run(travel_mission())
    assert starts(res) == pytest.approx({"p": 3.0, "q": 8.0})
    legs = {a.task: (a.travel_from, round(a.travel_s, 6)) for a in res.schedule.assignments}
    assert legs == {"p": ("o", 3.0), "q": ("p", 4.0)}


def test_explicit_travel_table_is_exact_and_proven() -> None:
    travel = FrozenDict({"o": FrozenDict({"p": 3.0, "q": 5.0}), "p": FrozenDict({"q": 4.0})})
    m = mission(
        [Task("p", duration=1, location="p"), Task("q", duration=1, location="q")], [Robot("r1", start="o")],
        travel=travel,
    )
    res = run(m)
    assert res.status is Status.OPTIMAL and starts(res) == {"p": 3, "q": 8}


def test_task_without_location_does_not_move_the_robot() -> None:
    # p at 3..4, then u (no place, 2 s), then q: the 4 s leg p->q still has to be covered by idle time.
    base = travel_mission()
    m = base.with_tasks(
        [Task("p", duration=1, location="p"), Task("u", duration=2, after=("p",)), Task("q", duration=1, location="q", after=("u",))]
    )
    res = run(m)
    assert starts(res)["q"] == pytest.approx(10.0)
    assert res.makespan == pytest.approx(11.0)


def test_release_and_deadline_windows() -> None:
    m = mission(
        [Task("a", duration=2), Task("b", duration=2, window=(0, 2)), Task("c", duration=1, window=(5, 10))],
        [Robot("r1")],
    )
    res = run(m)
    assert starts(res) == {"b": 0, "a": 2, "c": 5}


@pytest.mark.parametrize(("capacity", "expected"), [(1, [0, 3, 6]), (2, [0, 0, 3])])
def test_resource_capacity(capacity: int, expected: list[float]) -> None:
    m = mission(
        [Task(x, duration=3, uses=("poi",)) for x in "abc"],
        [Robot("r1"), Robot("r2"), Robot("r3")],
        resources=FrozenDict({"poi": capacity}),
    )
    res = run(m)
    assert sorted(starts(res).values()) == expected


def test_team_task_lasts_as_long_as_its_slowest_member() -> None:
    m = mission(
        [Task("lift", durations=FrozenDict({"r1": 2.0, "r2": 4.0, "r3": 9.0}), team_size=2),
         Task("solo", duration=1, after=("lift",))],
        [Robot("r1"), Robot("r2"), Robot("r3")],
    )
    res = run(m)
    lift = [a for a in res.schedule.assignments if a.task == "lift"]
    assert {a.robot for a in lift} == {"r1", "r2"}
    assert {(a.start, a.end) for a in lift} == {(0, 4)}
    assert starts(res)["solo"] == 4 and res.status is Status.OPTIMAL


def test_per_robot_durations_pick_the_fast_robot() -> None:
    m = mission([Task("a", durations=FrozenDict({"r1": 5.0, "r2": 2.0})), Task("b", duration=1, after=("a",))])
    res = run(m)
    assert robots_of(res)["a"] == {"r2"} and starts(res)["b"] == 2 and res.makespan == 3


def test_frozen_assignment_is_kept_exactly() -> None:
    m = mission([Task("a", duration=2), Task("b", duration=3, after=("a",)), Task("c", duration=1)])
    frozen = [Assignment("a", "r1", 1.5, 3.5)]
    res = run(m, frozen=frozen)
    got = {a.task: a for a in res.schedule.assignments}
    assert (got["a"].robot, got["a"].start, got["a"].end) == ("r1", 1.5, 3.5)
    assert got["b"].start == 3.5 and got["c"].start == 0


def test_release_time_delays_unfrozen_work() -> None:
    m = mission([Task("a", duration=2), Task("b", duration=3, after=("a",))])
    res = run(m, release_time=4.0)
    assert starts(res) == {"a": 4, "b": 6}


def test_stability_keeps_tasks_on_their_old_robot() -> None:
    m = mission(
        [Task("a", durations=FrozenDict({"r1": 3.0, "r2": 2.0}))],
        objective=Objective(alpha=1.0, beta=0.0, lambda_=0.0),
    )
    old = Schedule.of("t", [Assignment("a", "r1", 0, 3)])
    assert robots_of(run(m, initial_schedule=old))["a"] == {"r2"}
    assert robots_of(run(m, initial_schedule=old, stability=10.0))["a"] == {"r1"}


def test_weighted_objective_counts_completion_and_cost() -> None:
    # Same makespan either way; beta * sum C_i prefers one robot finishing early over two finishing late.
    m = mission(
        [Task("a", duration=2), Task("b", duration=2), Task("c", duration=4)],
        objective=Objective(alpha=1.0, beta=0.5, lambda_=0.0),
    )
    res = run(m)
    assert res.makespan == 4 and res.objective == pytest.approx(4 + 0.5 * 8)


@pytest.mark.parametrize(("name", "best"), [("Kacem1", 11), ("Kacem2", 11), ("Kacem3", 7)])
def test_kacem_optimal_makespans(name: str, best: int) -> None:
    m = read_fjsp(KACEM / f"{name}.fjs")
    res = run(m, time_limit=10.0)
    assert res.makespan == best
    assert res.status is Status.OPTIMAL and res.lower_bound == best and res.gap == 0


def test_kacem4_reaches_the_optimum() -> None:
    # The optimum 11 is found at once and the bound 10 soon after; the proof takes CP-SAT seconds
    # more (docs/cpsat.md). A 10% gap limit ends the search at 11 over 10 however loaded the
    # machine is, and stopping there is not a proof.
    m = read_fjsp(KACEM / "Kacem4.fjs")
    res = run(m, time_limit=60.0, gap=0.1)
    assert res.makespan == 11
    assert res.lower_bound in (10, 11)
    assert res.status is (Status.OPTIMAL if res.lower_bound == 11 else Status.FEASIBLE), res.message


def test_a_search_stopped_at_the_gap_limit_is_not_called_optimal() -> None:
    # CP-SAT says OPTIMAL when it stops at relative_gap_limit; Kacem 4's optimum is 11, so a larger
    # lower bound, or "optimal" above 11, would be a false proof.
    m = read_fjsp(KACEM / "Kacem4.fjs")
    res = run(m, time_limit=30.0, gap=0.5)
    assert res.lower_bound is not None and res.lower_bound <= 11
    assert res.status is Status.FEASIBLE or res.makespan == 11


def test_infeasible_deadline_is_blamed_on_windows() -> None:
    from fleet.model import load_mission

    m = load_mission(CP / "deadline_conflict.yaml")
    res = solve(m, solver="cpsat", time_limit=5.0, threads=2)
    assert res.status is Status.INFEASIBLE and not res.schedule.assignments
    assert "window" in res.message and "'b'" in res.message


def test_infeasible_resource_is_found_by_relaxation() -> None:
    # Two 3 s tasks share a single-server resource but both must end by t = 4.
    m = mission(
        [Task(x, duration=3, uses=("poi",), window=(0, 4)) for x in "ab"],
        resources=FrozenDict({"poi": 1}),
    )
    res = solve(m, solver="cpsat", time_limit=5.0, threads=2)
    assert res.status is Status.INFEASIBLE
    assert res.message.startswith("infeasible: ") and "resource" in res.message, res.message


BAD = [
    (dict(time_limit=0.0), "time_limit"),
    (dict(time_limit=-1.0), "time_limit"),
    (dict(gap=1.0), "gap"),
    (dict(gap=-0.1), "gap"),
    (dict(threads=0), "threads"),
    (dict(solver="cplex"), "solver"),
    (dict(initial_schedule=Schedule.of("t", [Assignment("zz", "r1", 0, 1)])), "initial_schedule"),
    # A hint's times are only an order (replanning hands over stale ones), but who does what must hold.
    (dict(initial_schedule=Schedule.of("t", [Assignment("a", "r1", 0, 2), Assignment("a", "r2", 0, 2)])),
     "initial_schedule"),
    (dict(frozen=[Assignment("zz", "r1", 0, 1)]), "frozen"),
    (dict(frozen=[Assignment("a", "r1", 0, 2), Assignment("b", "r1", 1, 4)]), "frozen"),  # b before a ends
    (dict(frozen=[Assignment("a", "r1", 0, 5)]), "frozen"),  # wrong duration
]


@pytest.mark.parametrize(("kw", "field"), BAD)
def test_bad_params_are_input_errors(kw: dict[str, object], field: str) -> None:
    from fleet.model import load_mission

    m = load_mission(CP / "two_robots.yaml")
    args: dict[str, object] = {"solver": "cpsat", "time_limit": 2.0, **kw}
    with pytest.raises(InputError) as exc:
        solve(m, **args)  # type: ignore[arg-type]
    assert exc.value.field == field


@pytest.mark.parametrize(
    "flags", [["--time-limit", "0"], ["--gap", "1.5"], ["--threads", "0"], ["--solver", "nope"]]
)
def test_cli_rejects_bad_caps_with_exit_2(flags: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    rc = main(["solve", str(CP / "two_robots.yaml"), "--solver", "cpsat", *flags])
    assert rc == 2
    assert "error:" in capsys.readouterr().err


def test_cli_solves_with_cpsat(capsys: pytest.CaptureFixture[str]) -> None:
    import json

    rc = main(["solve", str(CP / "two_robots.yaml"), "--solver", "cpsat", "--json", "--threads", "2"])
    assert rc == 0
    data = json.loads(capsys.readouterr().out)
    assert data["status"] == "optimal" and data["makespan"] == 5


def test_infeasible_only_on_an_inexact_grid_is_not_reported_infeasible() -> None:
    """Durations rounded up onto the grid leave no room before a deadline that the mission itself
    meets (the MILP finds a valid schedule): CP-SAT must not call the mission infeasible."""
    from fleet.model import load_mission

    m = load_mission(CP / "infeasible_only_on_the_grid.json")
    proof = solve(m, solver="milp-highs", time_limit=5.0)
    assert proof.feasible and verify(m, proof.schedule).ok
    for solver in ("cpsat", "auto"):
        r = solve(m, solver=solver, time_limit=5.0)
        assert r.status != Status.INFEASIBLE, (solver, r.message)
        assert not r.feasible or verify(m, r.schedule).ok
