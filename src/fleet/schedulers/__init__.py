"""Scheduling back-ends behind one entry point, `solve`.

Back-ends are imported only when chosen, so a missing optional solver never breaks the others.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterable, Mapping, Sequence

from fleet.errors import InputError
from fleet.model.mission import Mission
from fleet.model.schedule import Assignment, Result, Schedule
from fleet.schedulers.base import DEFAULT_TIME_LIMIT, Callback, Scheduler, SolveParams, check_params

#: name -> "module:Class"; the portfolio registers as "auto".
BACKENDS: dict[str, str] = {
    "greedy": "fleet.schedulers.greedy:GreedyScheduler",
    "milp": "fleet.schedulers.milp.cbc:MilpScheduler",
    "milp-highs": "fleet.schedulers.milp.highs:HighsMilpScheduler",
    "auction": "fleet.schedulers.auction:AuctionScheduler",
    "cpsat": "fleet.schedulers.cpsat:CpSatScheduler",
    "auto": "fleet.schedulers.portfolio:PortfolioScheduler",
}


def available() -> list[str]:
    return ["auto", *sorted(k for k in BACKENDS if k != "auto")]


def get_scheduler(name: str) -> Scheduler:
    if name not in BACKENDS:
        raise InputError(f"unknown solver {name!r}; choose one of {', '.join(available())}", field="solver")
    module, _, cls = BACKENDS[name].partition(":")
    return getattr(importlib.import_module(module), cls)()  # type: ignore[no-any-return]


def solve(
    mission: Mission,
    solver: str = "auto",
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
) -> Result:
    """Schedule a mission. The time limit covers model building; the Result is always complete.

    A given ``initial_schedule`` must be feasible (it may leave tasks out); ``strict_hint=False``
    accepts one whose times are stale, as the replanner's are, and uses it as an order only."""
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
    )
    check_params(mission, params, strict_hint=strict_hint)
    return get_scheduler(solver).solve(mission, params)


__all__ = ["BACKENDS", "SolveParams", "available", "get_scheduler", "solve"]
