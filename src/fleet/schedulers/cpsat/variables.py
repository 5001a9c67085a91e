"""Decision variables of the CP-SAT model: one start/end per task, one optional interval per
(task, eligible robot), a makespan and per-robot completion times."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ortools.sat.python import cp_model

from fleet.model.mission import Mission
from fleet.schedulers.base import BuildTimeout, Clock, SolveParams
from fleet.schedulers.cpsat.grid import Grid
from fleet.schedulers.cpsat.options import CpSatOptions

Lit = cp_model.IntVar  # a Boolean variable or a constant; negations are stored as Any


@dataclass
class TaskVars:
    start: cp_model.IntVar
    end: cp_model.IntVar
    master: cp_model.IntervalVar  # the task as one block of time, for resources and bounds
    presence: dict[str, Lit]  # robot -> "robot does this task"
    intervals: dict[str, cp_model.IntervalVar]  # robot -> its (optional) interval
    durations: dict[str, int]  # robot -> ticks (rounded up)
    lo: int  # earliest start tick (release time, window opening), or the frozen start
    hi: int  # latest end tick (deadline, horizon), or the frozen end
    frozen: bool = False
    choices: frozenset[str] = frozenset()  # robots whose presence literal is a real decision
    size: cp_model.IntVar | None = None  # variable length (team tasks, several candidate robots)


@dataclass
class Variables:
    mission: Mission
    params: SolveParams
    grid: Grid
    model: cp_model.CpModel
    tasks: dict[str, TaskVars] = field(default_factory=dict)
    makespan: cp_model.IntVar | None = None
    completion: dict[str, cp_model.IntVar] = field(default_factory=dict)
    # robot -> {(i, j): literal}; 0 is the depot (robot start / end of its route)
    arcs: dict[str, dict[tuple[int, int], Any]] = field(default_factory=dict)
    nodes: dict[str, list[str]] = field(default_factory=dict)  # robot -> task id of node k+1
    clock: Clock | None = None  # building stops with BuildTimeout when it runs out
    options: CpSatOptions = field(default_factory=CpSatOptions)

    def check_clock(self) -> None:
        if self.clock is not None and self.clock.expired():
            raise BuildTimeout

    def robots_for(self, task_id: str) -> tuple[str, ...]:
        return self.grid.eligible(task_id)


def add_task_variables(v: Variables) -> None:
    m, g, model, params = v.mission, v.grid, v.model, v.params
    release = g.up(params.release_time)
    for t in m.tasks:
        v.check_clock()
        frozen = params.frozen.get(t.id)
        if frozen:
            s = g.down(min(a.start for a in frozen))
            e = g.up(max(a.end for a in frozen))
            start = model.new_constant(s)
            end = model.new_constant(e)
            master = model.new_fixed_size_interval_var(start, e - s, f"{t.id}")
            one = model.new_constant(1)
            v.tasks[t.id] = TaskVars(
                start, end, master, {a.robot: one for a in frozen}, {a.robot: master for a in frozen},
                {a.robot: e - s for a in frozen}, s, e, frozen=True,
            )
            continue
        robots = v.robots_for(t.id)
        lo = release
        if t.window is not None:
            lo = max(lo, g.up(t.window[0]))
        hi = g.horizon
        if t.window is not None:
            hi = min(hi, g.down(t.window[1]))
        durs = {r: g.duration(t.id, r) for r in robots}
        dmin, dmax = min(durs.values()), max(durs.values())
        start = model.new_int_var(lo, max(lo, hi - dmin), f"s_{t.id}")
        end = model.new_int_var(lo + dmin, max(lo + dmin, hi), f"e_{t.id}")
        presence: dict[str, Lit] = {}
        intervals: dict[str, cp_model.IntervalVar] = {}
        if t.team_size == 1:
            if len(robots) == 1:
                r = robots[0]
                presence[r] = model.new_constant(1)
                master = model.new_interval_var(start, dmin, end, f"{t.id}")
                intervals[r] = master
            else:
                for r in robots:
                    lit = model.new_bool_var(f"x_{t.id}_{r}")
                    presence[r] = lit
                    intervals[r] = model.new_optional_fixed_size_interval_var(start, durs[r], lit, f"{t.id}@{r}")
                model.add_exactly_one(presence.values())
                size = model.new_int_var(dmin, dmax, f"d_{t.id}")
                model.add(size == sum(durs[r] * presence[r] for r in robots))
                master = model.new_interval_var(start, size, end, f"{t.id}")
        else:
            # A team lasts as long as its slowest member and every member is busy throughout.
            size = model.new_int_var(dmin, dmax, f"d_{t.id}")
            master = model.new_interval_var(start, size, end, f"{t.id}")
            for r in robots:
                lit = model.new_bool_var(f"x_{t.id}_{r}")
                presence[r] = lit
                intervals[r] = model.new_optional_interval_var(start, size, end, lit, f"{t.id}@{r}")
                model.add(size >= durs[r]).only_enforce_if(lit)
            model.add(sum(presence.values()) == t.team_size)
        choices = frozenset(r for r in presence if not (t.team_size == 1 and len(robots) == 1))
        v.tasks[t.id] = TaskVars(
            start, end, master, presence, intervals, durs, lo, hi, choices=choices,
            size=None if t.team_size == 1 and len(robots) == 1 else size,
        )


def add_objective_variables(v: Variables) -> None:
    m, model, g = v.mission, v.model, v.grid
    v.makespan = model.new_int_var(0, g.horizon, "makespan")
    for tid, tv in v.tasks.items():
        if not m.successors[tid]:
            model.add(v.makespan >= tv.end)
    if m.objective.beta > 0:
        for r in m.robot_ids:
            c = model.new_int_var(0, g.horizon, f"C_{r}")
            v.completion[r] = c
            for tv in v.tasks.values():
                if r in tv.presence:
                    model.add(c >= tv.end).only_enforce_if(tv.presence[r])
            model.add(c <= v.makespan)
