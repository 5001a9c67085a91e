"""The CP-SAT back-end's phases: the auction or greedy warm start reported at once, the
presolve-free first phase on travel models, the LNS phase on job shops. Every schedule verifies."""

from __future__ import annotations

import itertools

import pytest

from fleet.bench.missions import generate
from fleet.errors import InputError
from fleet.model import read_fjsp
from fleet.model.objective import evaluate
from fleet.model.schedule import Progress, Schedule, Status
from fleet.schedulers import solve
from fleet.schedulers.auction import auction_schedule
from fleet.schedulers.base import SolveParams
from fleet.schedulers.bounds import lower_bound
from fleet.schedulers.cpsat import solver as cpsat_solver
from fleet.schedulers.cpsat.shop import shop_phase
from fleet.schedulers.greedy import list_schedule
from fleet.verify import verify
from tests.conftest import KACEM, ROOT


def test_warm_start_is_the_better_heuristic_and_is_reported_first() -> None:
    m = generate(5, 30, seed=2)  # the auction beats greedy here (docs/benchmark-results.md)
    greedy = evaluate(m, Schedule.of(m.name, list_schedule(m, SolveParams())[0]))
    bid = evaluate(m, Schedule.of(m.name, auction_schedule(m, SolveParams())[0]))
    assert bid < greedy
    seen: list[Progress] = []
    res = solve(m, solver="cpsat", time_limit=1.0, threads=2, callbacks=[seen.append])
    assert verify(m, res).ok
    first = seen[0]
    assert first.solver == "auction" and first.objective == pytest.approx(bid) and first.time_s < 0.5
    assert res.history[0] == first  # the Result's history starts with it too
    assert all(b.objective < a.objective for a, b in itertools.pairwise(seen))  # only improvements
    assert res.objective is not None and res.objective <= bid + 1e-9


def test_quick_phase_off_and_on_give_verified_schedules(monkeypatch: pytest.MonkeyPatch) -> None:
    m = generate(3, 15, seed=1)
    with_quick = solve(m, solver="cpsat", time_limit=1.5, threads=2)
    monkeypatch.setattr(cpsat_solver, "QUICK_MAX", 0.0)  # no time for the first phase: one full search
    monkeypatch.setattr(cpsat_solver, "QUICK_MIN", 10.0)
    without = solve(m, solver="cpsat", time_limit=1.5, threads=2)
    for res in (with_quick, without):
        assert verify(m, res).ok and res.solver == "cpsat" and res.status is Status.FEASIBLE


def test_quick_phase_alone_when_no_time_is_left_still_returns_its_best(monkeypatch: pytest.MonkeyPatch) -> None:
    # the first phase takes all but the reserve: the result is its incumbent, verified
    monkeypatch.setattr(cpsat_solver, "QUICK_SHARE", 1.0)
    m = generate(3, 10, seed=0)
    res = solve(m, solver="cpsat", time_limit=0.5, threads=2)
    assert verify(m, res).ok and res.feasible


@pytest.mark.parametrize("tabu", [True, False])
def test_job_shop_phase_keeps_the_first_phase_bound(tabu: bool, monkeypatch: pytest.MonkeyPatch) -> None:
    # Kacem 4 (optimum 11): the full search cannot prove it in 0.3 s (it takes seconds), so the
    # job-shop phase runs; whatever bound the full search reached (it depends on the machine's
    # load), the result keeps it and is no worse than the schedule the phase started from.
    seen: list[tuple[float | None, float]] = []

    def spy(params: SolveParams, options: object, clock: object, v: object, scaled: object, cb: object,
            bound: float | None, reserve: float) -> object:
        best = cb.best()  # type: ignore[attr-defined]
        seen.append((bound, best[0]))
        return shop_phase(params, options, clock, v, scaled, cb, bound, reserve)  # type: ignore[arg-type]

    monkeypatch.setattr(cpsat_solver, "shop_phase", spy)
    m = read_fjsp(KACEM / "Kacem4.fjs")
    res = solve(m, solver="cpsat", time_limit=3.0, threads=2, shop_min_tasks=5, shop_first_share=0.1, tabu=tabu)
    assert verify(m, res).ok and "job-shop phase" in res.message and len(seen) == 1, res.message
    first_bound, first_makespan = seen[0]  # pure makespan, weight 1 on the 1 s grid: both in seconds
    assert res.makespan is not None and res.lower_bound is not None
    assert 11 <= res.makespan <= first_makespan
    assert res.lower_bound >= max(lower_bound(m, SolveParams()), first_bound or 0.0)
    assert res.lower_bound <= 11
    assert res.status is (Status.OPTIMAL if res.makespan == res.lower_bound else Status.FEASIBLE)


@pytest.mark.parametrize("threads", [1, 2])
def test_job_shop_phase_result_meeting_the_bound_is_optimal(threads: int) -> None:
    # Kacem 1 is proven in the first phase or, if not, the job-shop phase meets the bound: optimal either way
    m = read_fjsp(KACEM / "Kacem1.fjs")
    res = solve(m, solver="cpsat", time_limit=3.0, threads=threads, shop_min_tasks=5, shop_first_share=0.02)
    assert verify(m, res).ok and res.makespan == 11
    assert res.status is Status.OPTIMAL and res.lower_bound == 11 and res.gap == 0
    assert res.runtime_s < 2.5  # it stops once a schedule meets the bound


def test_tabu_search_improves_the_dispatching_hint_before_cpsat() -> None:
    # Mk04's dispatching schedule is no local optimum: the tabu search's first second improves it,
    # its schedules are reported as "tabu" before CP-SAT's, and switching it off leaves none.
    m = read_fjsp(ROOT / "benchmarks" / "data" / "fjsp" / "brandimarte" / "Mk04.fjs")
    res = solve(m, solver="cpsat", time_limit=2.0, threads=2)
    assert verify(m, res).ok
    names = [p.solver for p in res.history]
    assert "tabu" in names and ("cpsat" not in names or names.index("tabu") < names.index("cpsat"))
    off = solve(m, solver="cpsat", time_limit=1.0, threads=2, tabu_first_share=0.0)
    assert verify(m, off).ok and "tabu" not in [p.solver for p in off.history]


@pytest.mark.parametrize("share", [-0.1, 1.5, "half"])
def test_a_share_outside_0_1_is_refused(share: object) -> None:
    m = read_fjsp(KACEM / "Kacem1.fjs")
    with pytest.raises(InputError, match="tabu_first_share"):
        solve(m, solver="cpsat", time_limit=1.0, tabu_first_share=share)
