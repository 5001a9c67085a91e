"""The CP-SAT back-end: build the exact model inside the time limit, warm-start it, report every
improving incumbent, and always hand back a verified schedule (at worst the greedy one)."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

from ortools.sat.python import cp_model

from fleet.model.mission import Mission
from fleet.model.schedule import Assignment, Result, Schedule, Status
from fleet.schedulers import tabu
from fleet.schedulers.auction import auction_schedule
from fleet.schedulers.base import BuildTimeout, Clock, SolveParams, finish, penalised
from fleet.schedulers.bounds import lower_bound, makespan_from_objective
from fleet.schedulers.cpsat.diagnose import diagnose
from fleet.schedulers.cpsat.dispatch import applies, dispatch
from fleet.schedulers.cpsat.grid import Grid, make_grid
from fleet.schedulers.cpsat.hint import add_hint
from fleet.schedulers.cpsat.incumbents import Incumbents, Reporter
from fleet.schedulers.cpsat.model import build, is_large
from fleet.schedulers.cpsat.objective import Scaled
from fleet.schedulers.cpsat.options import CpSatOptions, configure
from fleet.schedulers.cpsat.shop import shop_phase
from fleet.schedulers.cpsat.variables import Variables
from fleet.schedulers.greedy import list_schedule
from fleet.schedulers.local_search import applies as local_search_applies
from fleet.schedulers.local_search import hinted_start
from fleet.schedulers.local_search import improve as local_search
from fleet.verify import verify

#: share of the time limit the dispatching warm start may use (at most 1 s)
DISPATCH_SHARE = 0.05
#: the tabu search on the dispatching schedule before CP-SAT, at most this many seconds
TABU_FIRST_MAX = 1.0
#: the presolve-free first phase on non-job-shop models: this share of the time, at most QUICK_MAX s,
#: and only when at least 2 * QUICK_MIN s are left
QUICK_SHARE = 0.1
QUICK_MAX = 1.0
QUICK_MIN = 0.05
QUICK_SEARCH: dict[str, object] = {"cp_model_presolve": False}
#: the local search (local_search.py) before CP-SAT: this share of the time limit, at most LOCAL_MAX s
LOCAL_SHARE = 0.03
LOCAL_MAX = 0.3
#: seconds kept back from the search for reading the solution out, verifying it (here and in the
#: portfolio) and computing the lower bound: a fixed part and one per task (about 0.4 s at 2 000
#: tasks, where verify and bounds.lower_bound take 0.1-0.2 s each)
RESERVE = 0.05
RESERVE_PER_TASK = 2e-4


class CpSatScheduler:
    name = "cpsat"

    def __init__(self, **options: Any) -> None:
        self.options = CpSatOptions.of(options)

    def solve(
        self, mission: Mission, params: SolveParams, *, warm: Schedule | None = None, warm_solver: str = "greedy",
        auction: bool = True,
    ) -> Result:
        """`warm` is a verified schedule to start from, made by `warm_solver` (the portfolio passes the
        better of greedy's and the auction's, and `auction=False` since it ran the auction already);
        params.initial_schedule wins when given, since the caller chose it. `extra["made_by"]` of the
        Result names the method that made its schedule."""
        clock = Clock.of(params)
        opts = self.options
        reserve = RESERVE + RESERVE_PER_TASK * len(mission.tasks)
        if not mission.tasks:
            return finish(self.name, mission, Status.OPTIMAL, [], runtime_s=clock.elapsed, lower_bound=0.0)
        greedy: list[Assignment] | None = None
        start_name = "greedy"
        deadline = clock.start + params.time_limit - reserve  # for the heuristics (time.perf_counter())
        if warm is None:
            placed, _ = list_schedule(mission, params, deadline=deadline)
            greedy = placed or None
        else:
            greedy, start_name = list(warm.assignments), warm_solver  # the portfolio's, verified
        greedy_obj = math.inf
        if greedy is not None:
            greedy_obj = penalised(mission, params, Schedule.of(mission.name, greedy))
        if auction and opts.warm_start and clock.remaining > reserve:
            # The auction costs about as much as greedy and is often better, on large missions by
            # 2-9% (docs/cpsat.md): start from the better.
            bid, _ = auction_schedule(mission, params, deadline=deadline)
            bid_obj = penalised(mission, params, Schedule.of(mission.name, bid)) if bid else math.inf
            if bid_obj < greedy_obj - 1e-9:
                greedy, greedy_obj, start_name = bid, bid_obj, "auction"
        told = Reporter(mission, params, clock, greedy_obj if warm is not None else math.inf)
        if greedy is not None:
            told(greedy, greedy_obj, start_name)  # a verified schedule we hold: the caller hears of it at once
        job_shop_like = applies(mission, params) and not (mission.objective.beta or mission.objective.lambda_)
        searchable = opts.warm_start and local_search_applies(mission, params)
        if greedy is not None and searchable and not is_large(mission) and not job_shop_like:
            # A few hundred milliseconds of local search get most of the way to CP-SAT's eventual
            # schedule long before CP-SAT's first improvement; CP-SAT starts from its result.
            # Pure-makespan job shops get the priority dispatcher below instead (tuned on Brandimarte).
            budget = min(LOCAL_MAX, LOCAL_SHARE * params.time_limit, clock.remaining - reserve)
            local = _local(mission, params, greedy, budget, told) if budget > 0 else None
            if local is not None and local[1] < greedy_obj - 1e-9:
                greedy, greedy_obj, start_name = local[0], local[1], "local-search"
        hint = params.initial_schedule
        if hint is None and opts.warm_start and greedy is not None:
            hint = Schedule.of(mission.name, greedy)
        if start_name == "local-search" and greedy is not None:
            hint = Schedule.of(mission.name, greedy)  # it searched from the hint, if there was one, and did better
        if params.initial_schedule is None and opts.warm_start:
            # Job-shop-like missions get a much better warm start from priority dispatching.
            better = dispatch(mission, params, clock, budget=min(1.0, DISPATCH_SHARE * params.time_limit))
            if better is not None and (
                greedy is None or penalised(mission, params, Schedule.of(mission.name, better)) < greedy_obj
            ):
                hint = Schedule.of(mission.name, better)
        tabu_hint: Schedule | None = None  # the tabu search's schedule, when it improved the hint
        if hint is not None and params.initial_schedule is None and job_shop_like and opts.tabu and not is_large(mission):
            # A second of tabu search takes a dispatching schedule most of the way (Brandimarte Mk10:
            # 255 to about 215) long before CP-SAT's first improvement, which a loaded machine
            # delays by seconds; CP-SAT starts from its best.
            budget = min(TABU_FIRST_MAX, opts.tabu_first_share * params.time_limit, clock.remaining - reserve)
            alpha = mission.objective.alpha
            found = tabu.improve(mission, params, hint.assignments, time.perf_counter() + budget,
                                 lambda placed, mk: told(placed, alpha * mk, "tabu")) if budget > 0 else None
            if found is not None and verify(mission, candidate := Schedule.of(mission.name, found[0])).ok:
                hint = tabu_hint = candidate

        def fallback(why: str) -> Result:
            if greedy is None:
                return finish(self.name, mission, Status.UNKNOWN, runtime_s=clock.elapsed, message=why)
            return finish(
                start_name, mission, Status.FEASIBLE, greedy, runtime_s=clock.elapsed, fallback_from=self.name,
                message=f"{why}; returning the {start_name} schedule", history=told.history,
                lower_bound=lower_bound(mission, params), extra={"made_by": start_name},
            )

        if greedy is not None and is_large(mission):
            return self._large(mission, params, clock, hint, greedy, greedy_obj, start_name, told, reserve)
        if clock.remaining <= reserve:
            return fallback(f"the {params.time_limit:g} s limit was used up before CP-SAT could start "
                            f"(loading, checks and warm start took {clock.elapsed:.2f} s)")
        grid = make_grid(mission, params)
        try:
            v, scaled = build(mission, params, grid, clock=clock, options=opts)
            if hint is not None:
                add_hint(v, hint)
        except BuildTimeout:
            return fallback(f"building the CP-SAT model took more than the {params.time_limit:g} s limit")
        if clock.remaining <= reserve:
            return fallback(f"building the CP-SAT model took {clock.elapsed:.2f} s of the {params.time_limit:g} s limit")
        cb = Incumbents(v, params, clock, told.reported)
        cb.history.extend(told.history)
        if tabu_hint is not None:  # held whether or not CP-SAT takes the hint in time
            cb.offer(list(tabu_hint.assignments), penalised(mission, params, tabu_hint), "tabu")
        if not (scaled.pure_makespan and grid.exact) and clock.remaining - reserve > 2 * QUICK_MIN:
            # Presolve (with probing) takes a large share of the first second on travel models: a short
            # run without it finds the first improvements far sooner; the full search below then
            # starts from its best schedule.
            quick = cp_model.CpSolver()
            configure(quick, params, opts, min(QUICK_MAX, QUICK_SHARE * (clock.remaining - reserve)))
            for key, value in QUICK_SEARCH.items():
                setattr(quick.parameters, key, value)
            code = quick.solve(v.model, cb)
            if code in (cp_model.OPTIMAL, cp_model.INFEASIBLE) or clock.remaining <= reserve + QUICK_MIN:
                return self._result(mission, params, clock, v, grid, scaled, quick, code, cb, greedy, greedy_obj, fallback, start_name=start_name)
            if cb.assignments is not None:
                v.model.clear_hints()
                add_hint(v, Schedule.of(mission.name, cb.assignments))
        solver = cp_model.CpSolver()
        configure(solver, params, opts, clock.remaining - reserve)
        job_shop = scaled.pure_makespan and grid.exact and applies(mission, params)
        shop = job_shop and opts.shop_min_tasks is not None and len(mission.tasks) >= opts.shop_min_tasks
        if shop:
            # A full search first: it proves the easy instances and finds the bound.
            configure(solver, params, opts, opts.shop_first_share * (clock.remaining - reserve))
        code = solver.solve(v.model, cb)
        if not shop or code not in (cp_model.FEASIBLE, cp_model.UNKNOWN) or clock.remaining <= reserve + 0.2:
            return self._result(mission, params, clock, v, grid, scaled, solver, code, cb, greedy, greedy_obj, fallback, start_name=start_name)
        bound = solver.best_objective_bound if code == cp_model.FEASIBLE else None
        complete = hint is not None and len(hint.assignments) == len(mission.tasks)
        if cb.assignments is None and hint is not None and complete and verify(mission, hint).ok:
            # CP-SAT has not even taken the hint yet (a loaded machine): the phase starts from it.
            cb.offer(list(hint.assignments), penalised(mission, params, hint), "dispatch")
        if cb.assignments is None:
            # No schedule at all: the full search simply goes on.
            solver = cp_model.CpSolver()
            configure(solver, params, opts, clock.remaining - reserve)
            code = solver.solve(v.model, cb)
            return self._result(mission, params, clock, v, grid, scaled, solver, code, cb, greedy, greedy_obj, fallback, start_name=start_name)
        # The rest of the time: CP-SAT's neighbourhood search beside the tabu search (shop.py).
        out = shop_phase(params, opts, clock, v, scaled, cb, bound, reserve)
        note = f"job-shop phase: {out.rounds} CP-SAT neighbourhood rounds"
        if opts.tabu:
            note += f", {out.tabu_improvements} tabu-search improvements"
        return self._result(mission, params, clock, v, grid, scaled, solver, out.code, cb, greedy, greedy_obj, fallback,
                            start_name=start_name, bound=out.bound, note=note)

    def _large(
        self,
        mission: Mission,
        params: SolveParams,
        clock: Clock,
        hint: Schedule | None,
        greedy: list[Assignment],
        greedy_obj: float,
        start_name: str,
        told: Reporter,
        reserve: float,
    ) -> Result:
        """The full model would not even be built in time: the local search gets all the time, from
        the hint when it is usable and better than the warm start. The Result is named after the
        method that made its schedule, as a fallback from cpsat."""
        centre, made_by = Schedule.of(mission.name, greedy), start_name
        complete = hint is not None and len(hint.by_task()) == len(mission.tasks)
        # verify (0.05-0.2 s at 2 000 tasks) only a hint that would be worth it
        if hint is not None and complete and penalised(mission, params, hint) < greedy_obj and verify(mission, hint).ok:
            centre, made_by = hint, "hint"
        best = list(centre.assignments)
        note = "no improvement method applies"
        if self.options.warm_start and local_search_applies(mission, params):
            # Its neighbourhood cut to the cheapest detours, the local search re-routes all robots.
            local = _local(mission, params, best, max(0.0, clock.remaining - reserve), told)
            note = "no local-search move improved the warm start"
            if local is not None and local[1] < penalised(mission, params, centre):
                found = Schedule.of(mission.name, local[0])
                note = (f"local search took the {made_by} schedule from {centre.makespan:.1f} to "
                        f"{found.makespan:.1f} s makespan")
                best, made_by = local[0], "local-search"
        return finish(
            made_by, mission, Status.FEASIBLE, best, runtime_s=clock.elapsed, fallback_from=self.name,
            lower_bound=lower_bound(mission, params), message=f"large mission, no CP-SAT model: {note}",
            history=told.history, extra={"made_by": made_by},
        )

    def _result(
        self,
        mission: Mission,
        params: SolveParams,
        clock: Clock,
        v: Variables,
        grid: Grid,
        scaled: Scaled,
        solver: cp_model.CpSolver,
        code: cp_model.CpSolverStatus,
        cb: Incumbents,
        greedy: list[Assignment] | None,
        greedy_obj: float,
        fallback: Callable[[str], Result],
        start_name: str = "greedy",
        bound: float | None = None,
        note: str = "",
    ) -> Result:
        grid_note = "" if grid.exact else f" on the {1 / grid.scale:g} s time grid"
        if code == cp_model.INFEASIBLE:
            # Rounding onto an inexact grid lengthens durations and tightens deadlines: infeasible
            # there proves nothing about the mission (the greedy schedule, when there is one, shows it).
            if greedy is not None or not grid.exact:
                return fallback(f"the model is infeasible{grid_note}, which proves nothing for the mission itself")
            reason = diagnose(mission, params, clock, _feasible)
            return finish(self.name, mission, Status.INFEASIBLE, runtime_s=clock.elapsed, message=f"infeasible: {reason}")
        if code == cp_model.MODEL_INVALID:
            return fallback(f"CP-SAT rejected the model: {v.model.validate()}")
        if code == cp_model.OPTIMAL and bound is None and solver.best_objective_bound < solver.objective_value - 1e-9:
            code = cp_model.FEASIBLE  # stopped at the relative gap limit (`gap`), not a proof
        searched = code in (cp_model.OPTIMAL, cp_model.FEASIBLE)  # else the bound below means nothing
        if cb.assignments is None:
            return fallback("CP-SAT found no schedule within the time limit")
        assignments, made_by = cb.assignments, cb.maker
        if greedy is not None and greedy_obj < cb.own_best - 1e-9:
            # Rounding onto the grid can cost a little; never hand back worse than the warm start.
            assignments, made_by = greedy, start_name
            note = "the warm start is better than CP-SAT's grid solution"
        lb = lower_bound(mission, params)
        mk = Schedule.of(mission.name, assignments).makespan
        alpha, beta = mission.objective.alpha, mission.objective.beta
        # Rounding durations and legs up onto the grid adds less than a tick per task and per leg on
        # any path, so the grid's optimum is at most this much above the true one (makespan).
        slack = 0.0 if grid.exact else grid.seconds(2 * len(mission.tasks))
        objective_bound: float | None = None  # eq. 1 (+ stability), for the true mission
        if searched:
            raw = solver.best_objective_bound if bound is None else bound
            if scaled.pure_makespan and scaled.makespan_weight > 0:
                lb = max(lb, grid.seconds(math.ceil(raw / scaled.makespan_weight - 1e-9)) - slack)
                objective_bound = alpha * lb
            else:
                objective_bound = max(0.0, scaled.eq1_bound(raw) - (alpha + beta * len(mission.robots)) * slack)
                lb = max(lb, makespan_from_objective(mission, params, objective_bound))
        # Proven outright: on an exact grid, or the schedule meets a proven makespan bound (e.g. the
        # full search's, after the job-shop phase). Proven on the grid only: the rest of optima.
        exact_proof = (code == cp_model.OPTIMAL and grid.exact) or (scaled.pure_makespan and mk <= lb + 1e-9)
        grid_proof = code == cp_model.OPTIMAL and not exact_proof
        if exact_proof and scaled.pure_makespan:
            lb = mk
            objective_bound = alpha * mk
        status = Status.OPTIMAL if exact_proof or grid_proof else Status.FEASIBLE
        message = note
        if status is Status.OPTIMAL and params.stability > 0:
            message = "optimal including the stability penalty"
        if grid_proof:
            objective = penalised(mission, params, Schedule.of(mission.name, assignments))
            within = max(0.0, objective - (objective_bound or 0.0))
            message = (f"optimal on the {1 / grid.scale:g} s time grid (durations and travel rounded up to it): "
                       f"at most {within:.3g} above the true optimum of the objective")
        extra: dict[str, object] = {"made_by": made_by}
        if objective_bound is not None:
            extra["objective_bound"] = objective_bound
        res = finish(
            self.name, mission, status, assignments, runtime_s=clock.elapsed, lower_bound=lb, message=message,
            history=cb.history, extra=extra,
        )
        report = verify(mission, res)
        if not report.ok:
            return fallback(f"CP-SAT schedule failed verification ({report.violations[0].message})")
        return res


def _local(
    mission: Mission, params: SolveParams, warm: list[Assignment], budget: float, told: Reporter
) -> tuple[list[Assignment], float] | None:
    """The local search's verified schedule and its value (eq. 1 + stability), or None; a replan
    searches around its hint, a cold solve around the warm start."""
    origin = hinted_start(mission, params) or warm
    searched = local_search(mission, params, origin, budget, lambda a, v: told(a, v, "local-search"))
    if searched is None:
        return None
    sched = Schedule.of(mission.name, searched[0])
    if not verify(mission, sched).ok:
        return None
    return searched[0], penalised(mission, params, sched)


def _feasible(mission: Mission, params: SolveParams, seconds: float) -> bool | None:
    """Is a relaxed copy of the mission feasible? None when the solver cannot tell in time."""
    grid = make_grid(mission, params)
    v, _ = build(mission, params, grid)
    solver = cp_model.CpSolver()
    configure(solver, params, CpSatOptions(), seconds)
    solver.parameters.stop_after_first_solution = True
    code = solver.solve(v.model)
    if code in (cp_model.OPTIMAL, cp_model.FEASIBLE):
        return True
    return False if code == cp_model.INFEASIBLE else None
