"""What every scheduling back-end shares: parameters, the protocol, callbacks, result assembly."""

from __future__ import annotations

import dataclasses
import math
import os
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from fleet.errors import InputError
from fleet.model.mission import Mission
from fleet.model.objective import assignment_cost, evaluate, robot_completion
from fleet.model.schedule import Assignment, Progress, Result, Schedule, Status

#: A progress callback receives each improving incumbent; it must not block for long.
Callback = Callable[[Progress], None]

DEFAULT_TIME_LIMIT = 10.0


@dataclass(frozen=True)
class SolveParams:
    """Caps and warm-start data for one solve. Every back-end honours the caps it can."""

    time_limit: float = DEFAULT_TIME_LIMIT  # seconds, covers model building as well as search
    gap: float = 0.0  # stop when (objective - bound) / objective <= gap
    threads: int | None = None  # None: all cores
    seed: int = 0
    initial_schedule: Schedule | None = None  # hint; also the reference for the stability term
    frozen: Mapping[str, Sequence[Assignment]] = field(default_factory=dict)  # task -> kept as is
    release_time: float = 0.0  # nothing that is not frozen starts earlier ("now" when replanning)
    stability: float = 0.0  # cost per task moved to another robot than in initial_schedule
    callbacks: tuple[Callback, ...] = ()
    #: time.perf_counter() at which the time limit began (loading the back-end and the inputs
    #: count); None: when the back-end starts
    started: float | None = None

    @property
    def effective_threads(self) -> int:
        cores = os.cpu_count() or 1
        return cores if self.threads is None else min(self.threads, cores)


class Scheduler(Protocol):
    name: str

    def solve(self, mission: Mission, params: SolveParams) -> Result: ...


def check_params(mission: Mission, params: SolveParams, *, strict_hint: bool = False) -> None:
    """Reject caps and warm-start data that cannot be used, naming what is wrong. ``strict_hint``
    also rejects a hint that breaks any hard constraint (what a caller hands in by hand must be a
    schedule); the replanner's hints are only an order (see HINT_BLOCKERS)."""
    if not (math.isfinite(params.time_limit) and params.time_limit > 0):
        raise InputError(f"time limit must be a number of seconds > 0, got {params.time_limit!r}", field="time_limit")
    if not 0.0 <= params.gap < 1.0:
        raise InputError(f"gap must be in [0, 1), got {params.gap!r}", field="gap")
    if params.threads is not None and params.threads < 1:
        raise InputError(f"threads must be >= 1, got {params.threads!r}", field="threads")
    if params.release_time < 0:
        raise InputError(f"release time must be >= 0, got {params.release_time!r}", field="release_time")
    for tid, members in params.frozen.items():
        if tid not in mission.task_index:
            raise InputError(f"unknown task {tid!r}", field="frozen")
        for a in members:
            if a.task != tid:
                raise InputError(f"entry for {tid!r} holds an assignment of {a.task!r}", field="frozen")
            if a.robot not in mission.robot_index:
                raise InputError(f"task {tid!r}: unknown robot {a.robot!r}", field="frozen")
            if not mission.is_eligible(a.robot, tid):
                raise InputError(f"task {tid!r}: robot {a.robot!r} is not eligible", field="frozen")
    if params.initial_schedule is not None:
        for a in params.initial_schedule.assignments:
            if a.task not in mission.task_index:
                raise InputError(f"unknown task {a.task!r}", field="initial_schedule")
            if a.robot not in mission.robot_index:
                raise InputError(f"task {a.task!r}: unknown robot {a.robot!r}", field="initial_schedule")
    check_warm_start(mission, params, strict_hint=strict_hint)


#: Violations that make a hint unusable: who does what cannot be repaired. Its times are only an
#: order to start from — a replanner hands over the current plan re-based to "now", with delays,
#: changed durations and travel in it — so timing violations are left for the solver to fix, and
#: a hint may leave tasks out.
HINT_BLOCKERS = frozenset({"eligibility", "duplicate"})


def check_warm_start(mission: Mission, params: SolveParams, *, strict_hint: bool = False) -> None:
    """Reject a frozen set that is infeasible on its own, and a hint that breaks hard constraints
    (with ``strict_hint`` any of them; else only HINT_BLOCKERS). A partial hint is not infeasible."""
    from fleet.verify import verify

    if params.frozen:
        keep = set(params.frozen)
        tasks = [
            dataclasses.replace(mission.task(t), after=tuple(p for p in mission.task(t).after if p in keep))
            for t in mission.task_ids if t in keep
        ]
        sub = mission.with_tasks(tasks)
        report = verify(sub, Schedule.of(mission.name, (a for ms in params.frozen.values() for a in ms)))
        if not report.ok:
            raise InputError(f"frozen assignments are infeasible: {report.violations[0].message}", field="frozen")
    if params.initial_schedule is not None:
        report = verify(mission, params.initial_schedule)
        bad = [v for v in report.violations if (v.kind != "missing" if strict_hint else v.kind in HINT_BLOCKERS)]
        if bad:
            raise InputError(f"the hint is infeasible: {bad[0].message}", field="initial_schedule")


class BuildTimeout(Exception):
    """The time limit ran out while a back-end (CP-SAT, the MILP) was building its model."""


class Clock:
    """Wall-clock budget shared by model building and search, from `start` (default: now)."""

    def __init__(self, limit: float, start: float | None = None) -> None:
        self.start = time.perf_counter() if start is None else start
        self.limit = limit

    @classmethod
    def of(cls, params: SolveParams) -> Clock:
        return cls(params.time_limit, params.started)

    @property
    def elapsed(self) -> float:
        return time.perf_counter() - self.start

    @property
    def remaining(self) -> float:
        return max(0.0, self.limit - self.elapsed)

    def expired(self) -> bool:
        return self.elapsed >= self.limit


def finish(
    solver: str,
    mission: Mission,
    status: Status,
    assignments: Iterable[Assignment] = (),
    *,
    runtime_s: float,
    lower_bound: float | None = None,
    fallback_from: str | None = None,
    message: str = "",
    history: Sequence[Progress] = (),
    extra: Mapping[str, Any] | None = None,
) -> Result:
    """Assemble a complete Result: makespan, objective and gap are computed the same way for all.
    `extra` carries solver metadata (an "objective_bound" on eq. 1 that a proof gives); the
    objective's terms ("objective_terms") are added here."""
    schedule = Schedule.of(mission.name, assignments)
    if status in (Status.INFEASIBLE, Status.UNKNOWN, Status.ERROR) and not schedule.assignments:
        return Result(
            solver, status, schedule, lower_bound=lower_bound, runtime_s=runtime_s,
            fallback_from=fallback_from, message=message, history=tuple(history),
        )
    makespan = schedule.makespan
    gap = None
    if lower_bound is not None:
        lower_bound = min(lower_bound, makespan)
        gap = 0.0 if makespan <= 0 else max(0.0, (makespan - lower_bound) / makespan)
    meta = {"objective_terms": objective_terms(mission, schedule), **(extra or {})}
    return Result(
        solver=solver,
        status=status,
        schedule=schedule,
        objective=evaluate(mission, schedule),
        makespan=makespan,
        lower_bound=lower_bound,
        gap=gap,
        runtime_s=runtime_s,
        fallback_from=fallback_from,
        message=message,
        history=tuple(history),
        extra=meta,
    )


def objective_terms(mission: Mission, schedule: Schedule) -> dict[str, float]:
    """What eq. 1 counts, so that a reader can tell: objective = alpha * makespan_s
    + beta * completion_sum_s (each robot's last end, seconds) + lambda * assignment_cost (the
    c_ij of the assignments: 1 / (1 + gamma * fitness) + tau * travel from the robot's start)."""
    o = mission.objective
    return {
        "alpha": o.alpha, "makespan_s": schedule.makespan,
        "beta": o.beta, "completion_sum_s": sum(robot_completion(schedule).values()),
        "lambda": o.lambda_, "assignment_cost": assignment_cost(mission, schedule),
    }


def notify(params: SolveParams, progress: Progress) -> None:
    for cb in params.callbacks:
        cb(progress)


def penalised(mission: Mission, params: SolveParams, schedule: Schedule) -> float:
    """What the back-ends minimise, evaluated exactly: eq. 1 plus the stability penalty per task that a
    hint (`initial_schedule`) put on another robot, frozen tasks excepted."""
    value = evaluate(mission, schedule)
    if params.stability > 0 and params.initial_schedule is not None:
        now = schedule.by_task()
        for tid, members in params.initial_schedule.by_task().items():
            moved = tid in now and {a.robot for a in members} - {a.robot for a in now[tid]}
            if moved and tid not in params.frozen:
                value += params.stability
    return value
