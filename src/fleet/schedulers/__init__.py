"""Scheduling back-ends behind one entry point, `solve`.

Back-ends are imported only when chosen, so a missing optional solver never breaks the others.
"""

from __future__ import annotations

import importlib
import inspect
import time
from collections.abc import Iterable, Mapping, Sequence
from typing import Any, Literal, get_args

from fleet.errors import InputError
from fleet.model.mission import Mission
from fleet.model.schedule import Assignment, Result, Schedule
from fleet.schedulers.base import DEFAULT_TIME_LIMIT, Callback, Scheduler, SolveParams, check_params

#: The back-ends `solve` can run.
SolverName = Literal["auto", "cpsat", "milp", "milp-highs", "auction", "greedy"]

#: name -> "module:Class"; the portfolio registers as "auto". Keyword options of `solve` go to the
#: class: cpsat and auto take CpSatOptions (cpsat/options.py), milp and milp-highs `travel` and
#: `warm_start`, the auction `epsilon`.
BACKENDS: dict[str, str] = {
    "greedy": "fleet.schedulers.greedy:GreedyScheduler",
    "milp": "fleet.schedulers.milp.cbc:MilpScheduler",
    "milp-highs": "fleet.schedulers.milp.highs:HighsMilpScheduler",
    "auction": "fleet.schedulers.auction:AuctionScheduler",
    "cpsat": "fleet.schedulers.cpsat.solver:CpSatScheduler",
    "auto": "fleet.schedulers.portfolio:PortfolioScheduler",
}


def available() -> list[str]:
    return ["auto", *sorted(k for k in BACKENDS if k != "auto")]


def solver_name(name: str) -> SolverName:
    """`name` as a SolverName (a name read from a file, a flag or a request); InputError when unknown."""
    for known in get_args(SolverName):
        if name == known:
            return known  # type: ignore[no-any-return]
    raise InputError(f"unknown solver {name!r}; choose one of {', '.join(available())}", field="solver")


def get_scheduler(name: str, **options: Any) -> Scheduler:
    """The back-end `name`, built with `options`; an unknown name or option raises InputError."""
    if name not in BACKENDS:
        raise InputError(f"unknown solver {name!r}; choose one of {', '.join(available())}", field="solver")
    module, _, attr = BACKENDS[name].partition(":")
    cls = getattr(importlib.import_module(module), attr)
    try:
        inspect.signature(cls).bind(**options)
    except TypeError:
        known = [p for p in inspect.signature(cls).parameters if p not in ("args", "kwargs")]
        raise InputError(
            f"solver {name!r} takes {'the options ' + ', '.join(known) if known else 'no options'}, "
            f"got {', '.join(options)}", field=next(iter(options), "options"),
        ) from None
    try:
        return cls(**options)  # type: ignore[no-any-return]
    except ValueError as exc:
        raise InputError(str(exc), field=next(iter(options), "options")) from None


def solve(
    mission: Mission,
    solver: SolverName = "auto",
    time_limit: float = DEFAULT_TIME_LIMIT,
    gap: float = 0.0,
    threads: int | None = None,
    seed: int = 0,
    initial_schedule: Schedule | None = None,
    frozen: Mapping[str, Sequence[Assignment]] | Iterable[Assignment] | None = None,
    callbacks: Iterable[Callback] | None = None,
    *,
    release_time: float = 0.0,
    stability: float = 0.0,
    strict_hint: bool = True,
    started: float | None = None,
    **options: Any,
) -> Result:
    """Schedule a mission. The time limit covers loading the back-end, checking the inputs and
    building its model; the Result is always complete.

    A given ``initial_schedule`` must be feasible (it may leave tasks out); ``strict_hint=False``
    accepts one whose times are stale, as the replanner's are, and uses it as an order only.
    ``options`` go to the back-end (see BACKENDS), e.g. ``solve(m, "cpsat", cuts=False)``.
    ``started`` (a time.perf_counter() value, default: now) is when the time limit began, so a
    caller can count what it did before (`fleet solve` counts from the start of the process)."""
    if started is None:
        started = time.perf_counter()
    if frozen is None:
        frozen_map: dict[str, list[Assignment]] = {}
    elif isinstance(frozen, Mapping):
        frozen_map = {k: list(v) for k, v in frozen.items()}
    else:
        frozen_map = {}
        for a in frozen:
            frozen_map.setdefault(a.task, []).append(a)
    params = SolveParams(
        time_limit=time_limit,
        gap=gap,
        threads=threads,
        seed=seed,
        initial_schedule=initial_schedule,
        frozen=frozen_map,
        release_time=release_time,
        stability=stability,
        callbacks=tuple(callbacks or ()),
        started=started,
    )
    scheduler = get_scheduler(solver, **options)  # the first call imports the back-end (OR-Tools: ~0.3 s)
    check_params(mission, params, strict_hint=strict_hint)
    return scheduler.solve(mission, params)


assert set(get_args(SolverName)) == set(BACKENDS)

__all__ = ["BACKENDS", "SolveParams", "SolverName", "available", "get_scheduler", "solve", "solver_name"]
