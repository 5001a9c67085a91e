"""The paper's MILP on CBC (milp) and HiGHS (milp-highs): optima, limits, fallback, statuses, travel variants."""

from __future__ import annotations

import dataclasses
import itertools

import pulp
import pytest

from fleet.bench.missions import generate
from fleet.errors import UnsupportedFeature
from fleet.model import read_fjsp
from fleet.model.mission import FrozenDict, Mission, Objective, Robot, Task
from fleet.model.schedule import Assignment, Progress, Schedule, Status
from fleet.schedulers import solve
from fleet.schedulers.base import Clock, SolveParams
from fleet.schedulers.greedy import list_schedule
from fleet.schedulers.milp.cbc import MilpScheduler, solve_cbc
from fleet.schedulers.milp.driver import _warm_stands
from fleet.schedulers.milp.formulation import build, estimate_size, horizon
from fleet.schedulers.milp.highs import HighsMilpScheduler
from fleet.verify import verify
from tests.conftest import DATA

MILPS = ["milp", "milp-highs"]
MILP_DATA = DATA / "milp"


@pytest.mark.parametrize("solver", MILPS)
def test_kacem1_proven_optimal(solver: str) -> None:
    m = read_fjsp(MILP_DATA / "Kacem1.fjs")
    res = solve(m, solver=solver, time_limit=20.0, threads=1)
    assert verify(m, res).ok
    assert res.status is Status.OPTIMAL
    assert res.makespan == 11.0
    assert res.lower_bound == 11.0 and res.gap == 0.0
    assert res.fallback_from is None


def test_kacem3_proven_optimal_on_highs() -> None:
    # CBC does not prove Kacem 3 within 20 s (it stops at 9 with bound 7); HiGHS does in about 4 s
    # of CPU. The generous cap only matters on a loaded machine: the solve stops at the proof.
    m = read_fjsp(MILP_DATA / "Kacem3.fjs")
    res = solve(m, solver="milp-highs", time_limit=120.0, threads=1)
    assert verify(m, res).ok
    assert (res.status, res.makespan, res.lower_bound) == (Status.OPTIMAL, 7.0, 7.0)


def test_big_m_is_the_papers_sum_of_largest_durations() -> None:
    m = read_fjsp(MILP_DATA / "Kacem1.fjs")
    # 12 operations; the largest duration of each, read from the file by hand.
    expected = sum(max(t.durations.values()) for t in m.tasks)
    assert horizon(m, SolveParams(), "duration", None) == expected
    res = solve(m, solver="milp-highs", time_limit=10.0)
    assert res.extra["milp"]["big_m"] == expected


def test_size_estimate_counts_the_binaries_exactly() -> None:
    m = generate(3, 12, seed=2)
    f = build(m, SolveParams())
    assert estimate_size(m).binaries == sum(f.integer)
    assert len(f.y) == sum(n * (n - 1) // 2 for n in (sum(m.is_eligible(r, t) for t in m.task_ids) for r in m.robot_ids))


@pytest.mark.parametrize("solver", MILPS)
def test_model_too_large_for_the_cap_falls_back_to_the_auction(solver: str) -> None:
    m = generate(20, 100, seed=0)
    res = solve(m, solver=solver, time_limit=1.0)
    assert res.solver == "auction" and res.fallback_from == solver
    assert "big-M model would have" in res.message and "auction ran instead" in res.message
    assert res.status is Status.FEASIBLE and verify(m, res).ok
    assert res.runtime_s < 1.0 + 0.5  # the cap is a promise; the margin absorbs a loaded 2-core machine


@pytest.mark.parametrize("cls", [MilpScheduler, HighsMilpScheduler])
def test_timeout_without_incumbent_falls_back_to_the_auction(cls: type) -> None:
    # A cold start (no warm start) on a medium mission: neither solver finds an incumbent in 1.2 s.
    m = generate(8, 50, seed=0)
    res = cls(warm_start=False).solve(m, SolveParams(time_limit=1.2, threads=1))
    assert res.solver == "auction" and res.fallback_from == cls.name
    # Which runs out depends on the machine's load: building the model (its share of the cap) or the search.
    assert (f"{cls.name}: no incumbent within the 1.2 s cap" in res.message
            or f"{cls.name}: building the MILP took more than" in res.message), res.message
    assert res.status is Status.FEASIBLE and verify(m, res).ok
    assert res.runtime_s < 1.2 + 1.0  # the cap is a promise; the margin absorbs a loaded 2-core machine


def test_cbc_time_limit_with_incumbent_is_feasible_not_optimal() -> None:
    # PuLP says "Optimal" for a CBC run stopped by the time limit (coin-or/pulp#711); sol_status says
    # integer-feasible, and that is what the Result must report.
    m = generate(5, 30, seed=0)
    params = SolveParams(time_limit=1.5, threads=1)
    clock = Clock(params.time_limit)
    placed, _ = list_schedule(m, params)
    f = build(m, params, "duration", Schedule.of(m.name, placed), clock)
    raw = solve_cbc(f, params, clock, None, lambda t, o: None)
    assert raw.values is not None and not raw.optimal
    assert "Stopped on time limit" in raw.message
    assert raw.bound is not None and raw.objective is not None and raw.bound < raw.objective

    res = MilpScheduler().solve(m, params)
    assert res.status is Status.FEASIBLE and res.fallback_from is None
    assert "not proven optimal" in res.message
    assert res.lower_bound is not None and res.lower_bound < res.makespan
    assert verify(m, res).ok


def test_pulp_status_optimal_is_not_trusted(monkeypatch: pytest.MonkeyPatch) -> None:
    # The pulp#711 situation itself: status Optimal with sol_status integer-feasible.
    seen = {}
    real = pulp.LpProblem.solve

    def spy(self: pulp.LpProblem, solver: object = None, **kw: object) -> int:
        out = real(self, solver, **kw)
        seen["status"], seen["sol_status"] = self.status, self.sol_status
        return out

    monkeypatch.setattr(pulp.LpProblem, "solve", spy)
    m = generate(5, 30, seed=0)
    res = solve(m, solver="milp", time_limit=1.5, threads=1)
    assert seen == {"status": pulp.LpStatusOptimal, "sol_status": pulp.LpSolutionIntegerFeasible}
    assert res.status is Status.FEASIBLE


@pytest.mark.parametrize("solver", MILPS)
def test_infeasible_windows_report_infeasible(solver: str) -> None:
    m = Mission("tight", (Robot("r1"),), (Task("a", duration=3.0, window=(0.0, 4.0)), Task("b", duration=3.0, window=(0.0, 4.0))))
    res = solve(m, solver=solver, time_limit=5.0)
    assert res.status is Status.INFEASIBLE
    assert "infeasible" in res.message and "jointly: time windows" in res.message
    assert not res.schedule.assignments
    # a deadline that the precedence chain alone rules out is named with its task
    m = Mission("chain", (Robot("r1"), Robot("r2")),
                (Task("a", duration=3.0), Task("b", duration=3.0, after=("a",), window=(0.0, 5.0))))
    res = solve(m, solver=solver, time_limit=5.0)
    assert res.status is Status.INFEASIBLE
    assert "task 'b' cannot end by 5 even alone after its predecessors (earliest end 6)" in res.message


def _travel_mission(tau: float) -> Mission:
    return Mission(
        "two-depots",
        (Robot("r1", start="west"), Robot("r2", start="east")),
        (Task("a", duration=1.0, location="A"), Task("b", duration=1.0, location="B"),
         Task("c", duration=1.0, location="A", after=("a",)), Task("d", duration=1.0, location="B", after=("b",))),
        locations=FrozenDict({"west": (0.0, 0.0), "east": (10.0, 0.0), "A": (1.0, 0.0), "B": (9.0, 0.0)}),
        objective=Objective(tau=tau),
    )


@pytest.mark.parametrize("cls", [MilpScheduler, HighsMilpScheduler])
def test_travel_variants(cls: type) -> None:
    # duration variant (default): legs are in the timing, so the nearest robot takes each pair.
    m = _travel_mission(tau=0.0)
    res = cls().solve(m, SolveParams(time_limit=10.0))
    assert res.extra["milp"]["travel"] == "duration"
    assert verify(m, res).ok and res.status is Status.OPTIMAL
    assert res.schedule.robot_of() == {"a": "r1", "c": "r1", "b": "r2", "d": "r2"}
    assert res.makespan == 3.0
    # cost variant: travel only through tau * travel_ij in c_ij; timing ignores it and the forward
    # pass adds the legs back, so the model's C_max understates the exact makespan.
    m = _travel_mission(tau=0.5)
    res = cls(travel="cost").solve(m, SolveParams(time_limit=10.0))
    assert verify(m, res).ok
    assert res.schedule.robot_of() == {"a": "r1", "c": "r1", "b": "r2", "d": "r2"}
    assert res.makespan == 3.0
    starts = {a.task: a.start for a in res.schedule.assignments}
    assert starts == {"a": 1.0, "b": 1.0, "c": 2.0, "d": 2.0}


def test_unknown_travel_variant_is_refused() -> None:
    with pytest.raises(ValueError, match="travel"):
        MilpScheduler(travel="teleport")  # type: ignore[arg-type]


@pytest.mark.parametrize("solver", MILPS)
def test_warm_start_from_initial_schedule_is_the_first_incumbent(solver: str) -> None:
    m = generate(3, 10, seed=3)
    greedy = solve(m, solver="greedy")
    seen: list[Progress] = []
    res = solve(m, solver=solver, time_limit=10.0, initial_schedule=greedy.schedule, callbacks=[seen.append])
    assert seen and seen[0].makespan == greedy.makespan
    assert res.history[0].makespan == greedy.makespan
    assert res.makespan is not None and res.makespan <= greedy.makespan + 1e-6
    assert verify(m, res).ok
    # each reported incumbent improves the MILP objective
    objs = [p.objective for p in seen[1:]]
    assert all(b < a for a, b in itertools.pairwise(objs))


@pytest.mark.parametrize("solver", MILPS)
def test_team_task_raises_unsupported_feature_naming_it(solver: str) -> None:
    m = Mission("team", (Robot("r1"), Robot("r2")), (Task("lift", duration=2.0, team_size=2),))
    with pytest.raises(UnsupportedFeature, match=r"team_size 2.*lift|lift.*team_size 2"):
        solve(m, solver=solver)


@pytest.mark.parametrize("solver", MILPS)
def test_resource_with_capacity_above_its_users_is_accepted(solver: str) -> None:
    # capacity 2 with 2 users never binds, so the MILP can represent it exactly
    m = Mission("dock", (Robot("r1"), Robot("r2")),
                (Task("a", duration=2.0, uses=("dock",)), Task("b", duration=3.0, uses=("dock",))),
                resources=FrozenDict({"dock": 2}))
    res = solve(m, solver=solver, time_limit=5.0)
    assert verify(m, res).ok and res.makespan == 3.0


def test_generated_medium_mission_verifies_on_both() -> None:
    # seeded with the greedy schedule (opt-in) so a 1 s cap still ends on the MILP's own incumbent
    m = generate(4, 20, seed=5)
    for cls in (MilpScheduler, HighsMilpScheduler):
        res = cls(warm_start="greedy").solve(m, dataclasses.replace(SolveParams(), time_limit=1.0, threads=1))
        assert res.feasible and verify(m, res).ok, res.message
        assert res.makespan is not None and res.lower_bound is not None and res.lower_bound <= res.makespan
        assert res.fallback_from is None


def test_cold_start_without_incumbent_falls_back_to_the_auction() -> None:
    # the paper's rule: a first solve starts cold; no incumbent at the cap -> the auction, said so
    m = generate(5, 30, seed=1)
    res = HighsMilpScheduler().solve(m, dataclasses.replace(SolveParams(), time_limit=0.2, threads=1))
    assert verify(m, res).ok
    assert res.fallback_from == "milp-highs" and res.solver == "auction" and "auction" in res.message
    # the opt-in greedy seed is an incumbent from the start: HiGHS improves on it, or it stands
    seeded = HighsMilpScheduler(warm_start="greedy").solve(m, dataclasses.replace(SolveParams(), time_limit=0.2, threads=1))
    assert verify(m, seeded).ok and seeded.fallback_from is None and seeded.solver == "milp-highs"
    if seeded.extra["milp"].get("warm_start_kept"):
        assert "the warm start, found no better, is returned" in seeded.message


def test_a_warm_start_stands_only_if_it_still_holds_once_timed_exactly() -> None:
    m = generate(5, 30, seed=1)
    placed, _ = list_schedule(m, SolveParams())
    warm = Schedule.of(m.name, placed)
    clock = Clock.of(SolveParams())
    kept = _warm_stands("milp-highs", m, SolveParams(), clock, warm, "milp-highs: no incumbent", [])
    assert kept is not None and verify(m, kept).ok and kept.makespan <= warm.makespan + 1e-9
    # a deadline the warm plan misses once timed: nothing stands, so the caller falls back
    first = min(warm.assignments, key=lambda a: a.end)
    late = m.with_tasks(dataclasses.replace(t, window=(0.0, first.end / 2)) if t.id == first.task else t for t in m.tasks)
    assert _warm_stands("milp-highs", late, SolveParams(), clock, warm, "x", []) is None


@pytest.mark.parametrize("solver", MILPS)
@pytest.mark.parametrize(
    ("name", "field", "what"),
    [("team_task.yaml", "tasks[lift_sofa].team_size", "team_size 2"), ("shared_dock.yaml", "resources[dock]", "capacity 2")],
)
def test_cli_rejects_what_the_milp_cannot_represent(
    solver: str, name: str, field: str, what: str, capsys: pytest.CaptureFixture[str]
) -> None:
    from fleet.cli import main

    path = MILP_DATA / name
    assert main(["solve", str(path), "--solver", solver, "-q"]) == 2
    msg = capsys.readouterr().err
    assert str(path) in msg and field in msg and what in msg and solver in msg
    assert "Traceback" not in msg
    # the same file schedules on the auction
    assert main(["solve", str(path), "--solver", "auction", "-q", "--json"]) == 0


@pytest.mark.parametrize("solver", MILPS)
def test_stability_keeps_the_previous_robot(solver: str) -> None:
    # r1 is 0.5 s faster at a; without stability the MILP moves a there, with stability 5 it stays on r2.
    m = Mission("replan", (Robot("r1"), Robot("r2")), (Task("a", durations=FrozenDict({"r1": 4.0, "r2": 4.5})),))
    before = Schedule.of(m.name, [Assignment("a", "r2", 0.0, 4.5)])
    moved = solve(m, solver=solver, initial_schedule=before)
    kept = solve(m, solver=solver, initial_schedule=before, stability=5.0)
    assert moved.schedule.robot_of() == {"a": "r1"} and kept.schedule.robot_of() == {"a": "r2"}
    assert verify(m, moved).ok and verify(m, kept).ok


@pytest.mark.parametrize("cls", [MilpScheduler, HighsMilpScheduler])
def test_cost_variant_plan_that_misses_a_deadline_once_timed_exactly_is_not_returned(cls: type) -> None:
    # 10 s of travel to A, deadline 5: the cost variant's model (no travel in the timing) is feasible,
    # its plan is not; the duration variant sees the leg and proves the mission infeasible.
    m = Mission("far", (Robot("r1", start="home"),), (Task("a", duration=1.0, location="A", window=(0.0, 5.0)),),
                locations=FrozenDict({"home": (0.0, 0.0), "A": (10.0, 0.0)}))
    res = cls(travel="cost").solve(m, SolveParams(time_limit=5.0))
    assert res.fallback_from == cls.name and "fails once times are exact" in res.message
    assert "task 'a' ends at 11, after its deadline 5" in res.message
    assert not res.feasible  # the auction cannot meet it either, and says so
    res = cls().solve(m, SolveParams(time_limit=5.0))
    assert res.status is Status.INFEASIBLE


def test_an_infeasible_claim_a_list_schedule_refutes_is_not_reported() -> None:
    """CBC called this two-task mission infeasible (its tolerances against a 5e7 s big-M): a list
    schedule meets every constraint, so the MILP falls back instead of saying "infeasible"."""
    from fleet.model import load_mission

    m = load_mission(MILP_DATA / "tight_windows_large_horizon.json")
    for solver in MILPS:
        r = solve(m, solver=solver, time_limit=5.0)
        assert r.status != Status.INFEASIBLE and r.feasible and verify(m, r.schedule).ok, (solver, r.message)
