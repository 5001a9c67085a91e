"""The flexible job-shop tabu search: verified, never worse, acyclic after any move, stops at a bound,
and takes a better schedule offered from outside."""

from __future__ import annotations

import itertools
import random
import time

import pytest

from fleet.model import Schedule, read_fjsp
from fleet.schedulers import tabu
from fleet.schedulers.base import Clock, SolveParams
from fleet.schedulers.cpsat.dispatch import dispatch
from fleet.verify import verify
from tests.conftest import KACEM, ROOT

BRANDIMARTE = ROOT / "benchmarks" / "data" / "fjsp" / "brandimarte"
PARAMS = SolveParams(time_limit=5.0, threads=1)


def _start(name: str) -> tuple[object, list]:
    path = (KACEM if name.startswith("Kacem") else BRANDIMARTE) / f"{name}.fjs"
    m = read_fjsp(path)
    start = dispatch(m, PARAMS, Clock(5.0), budget=0.05)
    assert start is not None
    return m, start


@pytest.mark.parametrize("name", ["Kacem3", "Mk01", "Mk04"])
def test_improves_a_dispatching_schedule_and_verifies(name: str) -> None:
    m, start = _start(name)
    seen: list[float] = []
    got = tabu.improve(m, PARAMS, start, time.perf_counter() + 0.5, lambda a, v: seen.append(v))
    assert got is not None, "dispatching is never a local optimum of these instances"
    placed, makespan = got
    sched = Schedule.of(m.name, placed)
    assert verify(m, sched).ok
    assert makespan == pytest.approx(sched.makespan)
    assert makespan < Schedule.of(m.name, start).makespan
    assert seen == sorted(seen, reverse=True) and seen[-1] == pytest.approx(makespan)


def test_stops_at_the_bound_it_is_given() -> None:
    m, start = _start("Mk01")
    first = tabu.improve(m, PARAMS, start, time.perf_counter() + 0.5)
    assert first is not None
    # The same seed takes the same path: told that first's makespan is a bound, it stops there.
    t0 = time.perf_counter()
    again = tabu.improve(m, PARAMS, start, time.perf_counter() + 30.0, bound=first[1])
    assert again is not None and again[1] <= first[1] and time.perf_counter() - t0 < 20.0


def test_moves_to_a_better_schedule_offered_from_outside() -> None:
    m, start = _start("Mk01")
    better = tabu.improve(m, PARAMS, start, time.perf_counter() + 1.0)
    assert better is not None
    # From the start again, with the better schedule on offer: it is taken at the first look.
    looks: list[int] = []

    def fetch() -> tuple[float, list]:
        looks.append(1)
        return better[1], better[0]

    got = tabu.improve(m, PARAMS, start, time.perf_counter() + 2.0, fetch=fetch)
    assert looks and got is not None and got[1] <= better[1] and verify(m, Schedule.of(m.name, got[0])).ok


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_every_move_leaves_an_acyclic_verified_schedule(seed: int) -> None:
    m, start = _start("Mk04")
    shop = tabu.shop_of(m, PARAMS)
    g = tabu._graph(shop, start)
    assert g is not None
    rng = random.Random(seed)
    for it in range(1, 200):
        path = g.critical_path(rng)
        moves = [mv for b in tabu._blocks(g, path) for mv in tabu._sequencing(g, b)]
        for v in path:
            moves.extend(tabu._reassignments(g, v))
        _, v, k, at, _ = rng.choice(moves)
        undo = g.move(v, k, at)
        if not g.time():  # it closed a cycle: undone, the graph times again
            g.move(v, *undo)
            assert g.time()
            continue
        if it % 40 == 0:
            assert verify(m, Schedule.of(m.name, tabu._assignments(g))).ok
    assert verify(m, Schedule.of(m.name, tabu._assignments(g))).ok


def _path_through(g: object, v: int, k: int, at: int) -> float:
    """Estimated longest path through v inserted at index `at` of machine k's order (no shortcut)."""
    s = g.seq[k]  # type: ignore[attr-defined]
    r, p, q = g.r, g.p, g.q  # type: ignore[attr-defined]
    head = max(g.jh[v], r[s[at - 1]] + p[s[at - 1]] if at else g.shop.release)  # type: ignore[attr-defined]
    tail = max(g.jt[v], p[s[at]] + q[s[at]] if at < len(s) else 0.0)  # type: ignore[attr-defined]
    return head + g.shop.dur[v][k] + tail  # type: ignore[attr-defined]


@pytest.mark.parametrize("name", ["Mk04", "Mk10"])
def test_reassignment_takes_the_best_place_on_each_machine(name: str) -> None:
    # The scan starts after the operations that end before v can start; no place it skips is better.
    m, start = _start(name)
    g = tabu._graph(tabu.shop_of(m, PARAMS), start)
    assert g is not None
    checked = 0
    for v in range(len(g.mach)):
        for est, _, k, at, _ in tabu._reassignments(g, v):
            best = min(_path_through(g, v, k, i) for i in range(len(g.seq[k]) + 1))
            assert est == pytest.approx(best) and _path_through(g, v, k, at) == pytest.approx(best)
            checked += 1
    assert checked > 50


def test_a_release_time_shifts_the_critical_path_but_the_search_still_runs() -> None:
    # With params.release_time every head starts there: the critical path begins at the release.
    m, start = _start("Mk01")
    params = SolveParams(time_limit=5.0, threads=1, release_time=50.0)
    shifted = [type(a)(a.task, a.robot, a.start + 50.0, a.end + 50.0) for a in start]
    got = tabu.improve(m, params, shifted, time.perf_counter() + 0.3)
    assert got is not None and got[1] < Schedule.of(m.name, shifted).makespan
    assert min(a.start for a in got[0]) >= 50.0 and verify(m, Schedule.of(m.name, got[0])).ok


def _critical_count(m: object, placed: list) -> tuple[float, int]:
    """Makespan and number of operations on a longest path, from the schedule alone: tails by
    recursion over job successors and the next operation on the same robot."""
    by = {a.task: a for a in placed}
    nxt: dict[str, str] = {}
    for robot in {a.robot for a in placed}:
        order = sorted((a for a in placed if a.robot == robot), key=lambda a: a.start)
        nxt.update({a.task: b.task for a, b in itertools.pairwise(order)})
    tail: dict[str, float] = {}

    def q(t: str) -> float:
        if t not in tail:
            after = [*m.successors[t], *([nxt[t]] if t in nxt else [])]  # type: ignore[attr-defined]
            tail[t] = max((by[s].end - by[s].start + q(s) for s in after), default=0.0)
        return tail[t]
    cmax = max(a.end for a in placed)
    return cmax, sum(1 for a in placed if a.end + q(a.task) >= cmax - 1e-9)


@pytest.mark.parametrize("seed", [0, 1])
def test_each_step_leaves_the_exact_timing_and_counts_the_critical_operations(seed: int) -> None:
    # A step re-times several moves and undoes all but one, restoring saved heads and tails: they
    # must be those of the graph it leaves, and ncrit the count on the schedule itself.
    m, start = _start("Mk06")
    shop = tabu.shop_of(m, PARAMS)
    g = tabu._graph(shop, start)
    assert g is not None
    search = tabu._Search(shop, random.Random(seed))
    for it in range(1, 150):
        assert search.step(g, it, g.cmax, g.ncrit)
        r, q, cmax, ncrit = list(g.r), list(g.q), g.cmax, g.ncrit
        assert g.time() and (g.r, g.q, g.cmax, g.ncrit) == (r, q, cmax, ncrit)
        if it % 30 == 0:
            placed = tabu._assignments(g)
            assert verify(m, Schedule.of(m.name, placed)).ok
            assert _critical_count(m, placed) == (pytest.approx(cmax), ncrit)


def test_beats_ranks_equal_makespans_by_critical_operations() -> None:
    m, start = _start("Mk04")
    g = tabu._graph(tabu.shop_of(m, PARAMS), start)
    assert g is not None and g.ncrit >= 1
    assert tabu._beats(g, g.cmax + 1, 0, 1e-9)  # shorter wins whatever the count
    assert tabu._beats(g, g.cmax, g.ncrit + 1, 1e-9)
    assert not tabu._beats(g, g.cmax, g.ncrit, 1e-9)
    assert not tabu._beats(g, g.cmax - 1, 10**6, 1e-9)
