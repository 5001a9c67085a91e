"""What both MILP back-ends share: limits, warm start, fallback, decoding and the Result.

A back-end only turns a Formulation into solver calls and answers with a RawSolution; the rules
of the paper's anytime MILP live here: on timeout the incumbent is used. A warm start is the first
incumbent, so a warm-started solve that finds nothing better returns it. With no incumbent at all (or
a model too large to build and solve inside the cap) the auction runs and ``fallback_from`` says so.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

from fleet.model.mission import Mission
from fleet.model.objective import evaluate
from fleet.model.schedule import Progress, Result, Schedule, Status
from fleet.schedulers.base import BuildTimeout, Clock, SolveParams, finish, notify
from fleet.schedulers.bounds import earliest_finish
from fleet.schedulers.greedy import list_schedule
from fleet.schedulers.milp.formulation import (
    TRAVEL_VARIANTS,
    Formulation,
    Travel,
    build,
    check_supported,
    decode,
    estimate_size,
    warm_values,
)
from fleet.schedulers.retime import forward_pass

#: Largest model (nonzeros) we try to build at all; beyond it no cap we accept is long enough.
MAX_NNZ = 3_000_000
#: Measured build rates (nonzeros per second) on the project machine, with a safety factor of 2;
#: used only to decide up front whether a model can be built within the cap.
BUILD_RATE = {"milp": 80_000.0, "milp-highs": 400_000.0}
#: Share of the cap that model building may use; the rest is for the solver and the fallback.
BUILD_SHARE = 0.6


@dataclass
class RawSolution:
    """What a back-end reports about one solve of the Formulation."""

    values: list[float] | None = None  # best incumbent, by column
    objective: float | None = None  # the MILP objective of the incumbent (without objective_constant)
    bound: float | None = None  # proven lower bound on the MILP objective
    optimal: bool = False  # the solver proved the incumbent optimal (sol_status, not status)
    infeasible: bool = False
    message: str = ""


#: True: warm-start from params.initial_schedule when it covers the mission; "greedy": else from
#: the greedy schedule; False: never.
WarmStart = bool | Literal["greedy"]

#: report(seconds since the back-end was called, MILP objective) for each improving incumbent, live.
Report = Callable[[float, float], None]
Backend = Callable[[Formulation, SolveParams, Clock, dict[int, float] | None, Report], RawSolution]


def solve_milp(
    name: str, mission: Mission, params: SolveParams, travel: Travel, backend: Backend,
    warm_start: WarmStart = True,
) -> Result:
    clock = Clock.of(params)
    check_supported(mission, params, name)
    history: list[Progress] = []

    size = estimate_size(mission)
    rate = BUILD_RATE.get(name, 150_000.0)
    budget = params.time_limit * BUILD_SHARE
    if size.nnz > MAX_NNZ or size.nnz / rate > budget:
        why = (
            f"{name}: the big-M model would have about {size} (robots x tasks^2); building it would take an "
            f"estimated {size.nnz / rate:.1f} s of the {params.time_limit:g} s cap, so the auction ran instead"
        )
        return _fallback(name, mission, params, clock, why, history)

    # Warm start from a given schedule only (the paper warm-starts replans from the current plan;
    # a first solve starts cold, which is why its auction fallback exists). ``warm_start="greedy"``
    # also seeds a cold solve with the greedy schedule: an improvement on the paper, opt-in.
    warm_schedule = params.initial_schedule if warm_start else None
    if warm_schedule is not None and not _covers(mission, warm_schedule):
        warm_schedule = None
    if warm_start == "greedy" and warm_schedule is None:
        placed, _ = list_schedule(mission, params)
        warm_schedule = Schedule.of(mission.name, placed) if placed else None
    if warm_schedule is not None and warm_schedule.assignments:
        p = Progress(clock.elapsed, evaluate(mission, warm_schedule), warm_schedule.makespan, None, name)
        history.append(p)
        notify(params, p)

    try:
        form = build(mission, params, travel, warm_schedule, clock, budget)
    except BuildTimeout as exc:
        kept = _warm_stands(name, mission, params, clock, warm_schedule, f"{name}: {exc}", history)
        return kept or _fallback(name, mission, params, clock, f"{name}: {exc}; the auction ran instead", history)
    warm = warm_values(form, mission, warm_schedule) if warm_schedule is not None else None
    solve_started = clock.elapsed
    reported = 0

    def report(t_s: float, obj: float) -> None:
        nonlocal reported
        reported += 1
        full = obj + form.objective_constant
        p = Progress(solve_started + t_s, full, _makespan_estimate(mission, full), None, name)
        history.append(p)
        notify(params, p)

    raw = backend(form, params, clock, warm, report)
    lam = mission.objective.lambda_

    if raw.values is None:
        if raw.infeasible and list_schedule(mission, params)[1] == "":
            # A list schedule meets every constraint: the claim comes from the engine's tolerances
            # against a large big-M (CBC, with tight windows, from horizons of about 1e6 s).
            why = f"{name}: {raw.message or 'the engine'} reported the model infeasible, but a list schedule is feasible"
            return _fallback(name, mission, params, clock, f"{why}; the auction ran instead", history)
        if raw.infeasible:
            return finish(name, mission, Status.INFEASIBLE, runtime_s=clock.elapsed, history=history,
                          message=f"{name}: the MILP is infeasible ({_infeasible_hint(mission, params)}). {raw.message}".strip())
        why = f"{name}: no incumbent within the {params.time_limit:g} s cap ({raw.message or 'no solution'})"
        kept = _warm_stands(name, mission, params, clock, warm_schedule, why, history)
        return kept or _fallback(name, mission, params, clock, f"{why}; the auction ran instead", history)

    dec = decode(form, mission, raw.values)
    placed, problems = forward_pass(mission, params, dec.robot, dec.start)
    if problems:
        why = f"{name}: the MILP's plan fails once times are exact ({problems[0]}); the auction ran instead"
        return _fallback(name, mission, params, clock, why, history)

    schedule = Schedule.of(mission.name, placed)
    value = evaluate(mission, schedule)
    lower = None
    if raw.bound is not None:
        # Objective bound -> makespan bound: obj <= (alpha + beta * n) C_max + lambda * sum_j max_i c_ij.
        o = mission.objective
        slope = o.alpha + o.beta * len(mission.robots)
        worst_cost = sum(max(mission.cost(r, t) for r in mission.eligible_robots(t)) for t in mission.task_ids)
        if slope > 0:
            # (the stability term, if any, is >= 0 in the full objective and drops out of the bound)
            lower = max(0.0, (raw.bound - lam * worst_cost) / slope)
    lower = max(lower or 0.0, critical_path_bound(mission, params))
    proven = raw.optimal and raw.objective is not None and value <= raw.objective + form.objective_constant + 1e-6 * max(1.0, abs(value))
    if proven and mission.objective.beta == 0 and mission.objective.lambda_ == 0:
        lower = max(lower, schedule.makespan)
    if history and reported:
        last = history[-1]
        history[-1] = dataclasses.replace(last, objective=value, makespan=schedule.makespan)
    message = raw.message
    if raw.optimal and not proven:
        message = (message + " " if message else "") + (
            "the MILP proved its model optimal; exact travel timing made the schedule longer than the model's"
        )
    status = Status.OPTIMAL if proven else Status.FEASIBLE
    milp = {"travel": travel, "big_m": form.big_m, "size": str(size), "model_objective": raw.objective,
            "model_bound": raw.bound}
    return finish(name, mission, status, placed, runtime_s=clock.elapsed, lower_bound=lower, message=message,
                  history=history, extra={"milp": milp})


def _warm_stands(
    name: str, mission: Mission, params: SolveParams, clock: Clock, warm: Schedule | None, why: str,
    history: list[Progress],
) -> Result | None:
    """The warm start, timed exactly, when the engine gave nothing better; None if it does not hold."""
    if warm is None or not warm.assignments:
        return None
    placed, problems = forward_pass(mission, params, warm.robot_of(), {a.task: a.start for a in warm.assignments})
    if problems:
        return None
    message = f"{why}; the warm start, found no better, is returned"
    return finish(name, mission, Status.FEASIBLE, placed, runtime_s=clock.elapsed,
                  lower_bound=critical_path_bound(mission, params), message=message, history=history,
                  extra={"milp": {"warm_start_kept": True}})


def _covers(mission: Mission, schedule: Schedule) -> bool:
    by_task = schedule.by_task()
    return set(by_task) == set(mission.task_ids) and all(
        mission.is_eligible(members[0].robot, tid) for tid, members in by_task.items()
    )


def _makespan_estimate(mission: Mission, objective: float) -> float:
    """Upper estimate of an incumbent's C_max from its objective alone (CBC's log gives no more):
    objective >= (alpha + beta) C_max + lambda sum_j min_i c_ij."""
    o = mission.objective
    slope = o.alpha + o.beta
    if slope <= 0:
        return max(0.0, objective)  # no time term in the objective: nothing better to say
    least = sum(min(mission.cost(r, t) for r in mission.eligible_robots(t)) for t in mission.task_ids)
    return max(0.0, (objective - o.lambda_ * least) / slope)


def critical_path_bound(mission: Mission, params: SolveParams) -> float:
    """Longest precedence chain with each task's shortest duration, from its earliest start."""
    return max(earliest_finish(mission, params).values(), default=0.0)


def _infeasible_hint(mission: Mission, params: SolveParams) -> str:
    """Which constraint family makes the model infeasible, where a cheap check can tell."""
    end = earliest_finish(mission, params)
    for tid in mission.topological_order:
        t = mission.task(tid)
        if tid not in params.frozen and t.window is not None and end[tid] > t.window[1] + 1e-9:
            chain = " after its predecessors" if t.after else ""
            return f"time windows: task {tid!r} cannot end by {t.window[1]:g} even alone{chain} (earliest end {end[tid]:g})"
    families = []
    if any(t.window is not None for t in mission.tasks):
        families.append("time windows")
    if mission.resources:
        families.append("resources")
    if any(t.after for t in mission.tasks):
        families.append("precedence")
    if params.frozen:
        families.append("frozen work")
    return "jointly: " + ", ".join(families) if families else "no family singled out"


#: seconds the auction fallback may take even when the cap is used up (it needs milliseconds)
FALLBACK_S = 0.2


def _fallback(name: str, mission: Mission, params: SolveParams, clock: Clock, why: str, history: list[Progress]) -> Result:
    from fleet.schedulers.auction import AuctionScheduler

    # The fallback must finish: it gets what is left, but at least FALLBACK_S.
    sub = dataclasses.replace(params, time_limit=max(clock.remaining, FALLBACK_S), started=None)
    res = AuctionScheduler().solve(mission, sub)
    message = why if not res.message else f"{why}; {res.message}"
    return dataclasses.replace(
        res, fallback_from=name, message=message, runtime_s=clock.elapsed, history=(*history, *res.history)
    )


class MilpBackend:
    """The shell both MILP back-ends share: the paper's model (eq. 1-8) handed to one engine.
    ``travel`` chooses the paper's travel variant (see formulation); ``warm_start`` (see WarmStart)
    says where a warm start may come from."""

    name = ""

    def __init__(self, travel: Travel = "duration", warm_start: WarmStart = True) -> None:
        if travel not in TRAVEL_VARIANTS:
            raise ValueError(f"travel must be one of {TRAVEL_VARIANTS}, got {travel!r}")
        self.travel: Travel = travel
        self.warm_start: WarmStart = warm_start

    def engine(self) -> Backend:
        raise NotImplementedError

    def solve(self, mission: Mission, params: SolveParams) -> Result:
        return solve_milp(self.name, mission, params, self.travel, self.engine(), self.warm_start)
