"""Who tells the caller about improving schedules: CP-SAT's solution callback and the reporter the
heuristic phases (warm start, local search, tabu search) share. Both keep what they told for the
Result's history; the callback may be called from CP-SAT's thread while the tabu search reports
from the caller's (cpsat/shop.py), so it holds a lock."""

from __future__ import annotations

import math
import threading

from ortools.sat.python import cp_model

from fleet.model.mission import Mission
from fleet.model.objective import evaluate
from fleet.model.schedule import Assignment, Progress, Schedule
from fleet.schedulers.base import Clock, SolveParams, notify, penalised
from fleet.schedulers.cpsat.model import compact, extract
from fleet.schedulers.cpsat.variables import Variables


class Incumbents(cp_model.CpSolverSolutionCallback):
    """Keeps the best schedule seen (by true eq. 1 plus stability) and reports each improvement."""

    def __init__(self, v: Variables, params: SolveParams, clock: Clock, reported: float) -> None:
        super().__init__()
        self.v, self.params, self.clock = v, params, clock
        self.reported = reported  # best objective the caller has already been told about
        self.own_best = math.inf
        self.assignments: list[Assignment] | None = None
        self.maker = ""  # the method that made `assignments` (cpsat, tabu, local-search, ...)
        self.history: list[Progress] = []
        self.lock = threading.Lock()

    def on_solution_callback(self) -> None:
        placed = extract(self.v, self.Value)
        sched = Schedule.of(self.v.mission.name, placed)
        obj = penalised(self.v.mission, self.params, sched)
        # Off the grid (travel, fine data) the legs were rounded up: re-time exactly. On an exact grid
        # there is nothing to win, and job shops report thousands of incumbents.
        exact = None if self.v.grid.exact else compact(self.v.mission, self.params, placed)
        if exact is not None:
            exact_sched = Schedule.of(self.v.mission.name, exact)
            exact_obj = penalised(self.v.mission, self.params, exact_sched)
            if exact_obj < obj:
                placed, obj = exact, exact_obj
        self.offer(placed, obj, "cpsat")

    def offer(self, placed: list[Assignment], obj: float, name: str) -> None:
        """A verified-by-construction schedule with its objective, from CP-SAT or a heuristic."""
        with self.lock:
            if obj < self.own_best - 1e-9:
                self.own_best = obj
                self.assignments = placed
                self.maker = name
            if obj < self.reported - 1e-9:
                self.reported = obj
                p = Progress(self.clock.elapsed, obj, Schedule.of(self.v.mission.name, placed).makespan, None, name)
                self.history.append(p)
                notify(self.params, p)

    def best(self) -> tuple[float, list[Assignment]] | None:
        with self.lock:
            return None if self.assignments is None else (self.own_best, self.assignments)


class Reporter:
    """Tells the callbacks of each schedule better (by the model's objective) than any told so far,
    and keeps what it told for the Result's history."""

    def __init__(self, mission: Mission, params: SolveParams, clock: Clock, reported: float) -> None:
        self.mission, self.params, self.clock = mission, params, clock
        self.reported = reported
        self.history: list[Progress] = []

    def __call__(self, placed: list[Assignment], value: float, name: str) -> None:
        if value < self.reported - 1e-9:
            self.reported = value
            sched = Schedule.of(self.mission.name, placed)
            p = Progress(self.clock.elapsed, evaluate(self.mission, sched), sched.makespan, None, name)
            self.history.append(p)
            notify(self.params, p)
