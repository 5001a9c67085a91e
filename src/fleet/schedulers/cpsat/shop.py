"""The job-shop phase: after a first full search, CP-SAT's neighbourhood search and our tabu search
(tabu.py) improve the same incumbent side by side until the time runs out or a schedule meets the
proven bound.

CP-SAT runs in a thread (its solve releases the interpreter lock) on all threads but one, in
rounds of ROUND_S seconds, each hinted with the best schedule either method has found; the tabu
search runs on the caller's thread, reports each improvement at once, and moves to CP-SAT's
schedule when that is better than its own best. With one thread the two take turns.
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass

from ortools.sat.python import cp_model

from fleet.model.schedule import Schedule
from fleet.schedulers import tabu
from fleet.schedulers.base import Clock, SolveParams
from fleet.schedulers.cpsat.hint import add_hint
from fleet.schedulers.cpsat.incumbents import Incumbents
from fleet.schedulers.cpsat.objective import Scaled
from fleet.schedulers.cpsat.options import CpSatOptions, configure
from fleet.schedulers.cpsat.variables import Variables

#: seconds per CP-SAT round; each round starts from the best schedule known
ROUND_S = 2.0


@dataclass
class ShopOutcome:
    code: cp_model.CpSolverStatus  # OPTIMAL when a schedule met the bound, else FEASIBLE
    bound: float | None  # the model objective's proven bound
    rounds: int  # CP-SAT rounds
    tabu_improvements: int


def shop_phase(
    params: SolveParams,
    options: CpSatOptions,
    clock: Clock,
    v: Variables,
    scaled: Scaled,
    cb: Incumbents,
    bound: float | None,
    reserve: float,
) -> ShopOutcome:
    """Improve cb's incumbent until `reserve` seconds are left; `bound` is the first phase's."""
    mission = v.mission
    assert v.makespan is not None and cb.assignments is not None
    weight = scaled.makespan_weight
    if bound is not None:
        # The proven bound, told to the model: a round stops once a schedule meets it.
        v.model.add(v.makespan >= math.ceil(bound / weight - 1e-9))
    bound_s = 0.0 if bound is None else v.grid.seconds(math.ceil(bound / weight - 1e-9))
    stop = threading.Event()
    state = _State(bound)
    threads = params.effective_threads
    side_by_side = options.tabu and threads >= 2
    workers = threads - 1 if side_by_side else threads
    deadline = time.perf_counter() + max(0.0, clock.remaining - reserve)

    def cpsat_round(seconds: float) -> None:
        best = cb.best()
        assert best is not None
        v.model.clear_hints()
        add_hint(v, Schedule.of(mission.name, best[1]))
        solver = cp_model.CpSolver()
        configure(solver, params, options, seconds)
        solver.parameters.num_workers = workers
        solver.parameters.use_lns_only = options.shop_lns
        with state.lock:
            if stop.is_set():
                return
            state.solver = solver
        code = solver.solve(v.model, cb)
        with state.lock:
            state.solver = None
            state.rounds += 1
        if code == cp_model.OPTIMAL:  # with the bound in the model: the schedule meets it
            state.proven = True
            stop.set()
        elif code == cp_model.FEASIBLE and state.bound is not None:
            state.bound = max(state.bound, solver.best_objective_bound)

    def cpsat_rounds() -> None:
        while not stop.is_set() and clock.remaining > reserve + 0.05:
            cpsat_round(min(ROUND_S, clock.remaining - reserve))

    def on_tabu(placed: list, makespan: float) -> None:
        state.tabu_improvements += 1
        cb.offer(placed, mission.objective.alpha * makespan, "tabu")

    def fetch() -> tuple[float, list] | None:
        best = cb.best()
        return None if best is None else (best[0] / mission.objective.alpha, best[1])

    def tabu_until(end: float) -> None:
        best = cb.best()
        assert best is not None
        found = tabu.improve(mission, params, best[1], end, on_tabu, bound=bound_s, stop=stop, fetch=fetch)
        if found is not None and found[1] <= bound_s + 1e-9:
            state.proven = True
            stop.set()

    if not options.tabu:
        cpsat_round(max(0.01, clock.remaining - reserve))
    elif side_by_side:
        worker = threading.Thread(target=cpsat_rounds, name="cpsat-rounds", daemon=True)
        worker.start()
        try:
            tabu_until(deadline)
        finally:
            stop.set()
            with state.lock:
                if state.solver is not None:
                    state.solver.stop_search()
            worker.join()
    else:
        while not stop.is_set() and clock.remaining > reserve + 0.05:
            tabu_until(min(deadline, time.perf_counter() + ROUND_S))
            if not stop.is_set() and clock.remaining > reserve + 0.05:
                cpsat_round(min(ROUND_S / 2, clock.remaining - reserve))
    code = cp_model.OPTIMAL if state.proven else cp_model.FEASIBLE
    return ShopOutcome(code, state.bound, state.rounds, state.tabu_improvements)


class _State:
    def __init__(self, bound: float | None) -> None:
        self.lock = threading.Lock()
        self.solver: cp_model.CpSolver | None = None
        self.bound = bound
        self.proven = False
        self.rounds = 0
        self.tabu_improvements = 0
