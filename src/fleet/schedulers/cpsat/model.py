"""Build the CP-SAT model of a mission and read schedules back out of it."""

from __future__ import annotations

from collections.abc import Callable

from ortools.sat.python import cp_model

from fleet.model.mission import Mission
from fleet.model.schedule import Assignment
from fleet.schedulers.base import Clock, SolveParams
from fleet.schedulers.cpsat.constraints import add_constraints
from fleet.schedulers.cpsat.grid import Grid
from fleet.schedulers.cpsat.objective import Scaled, add_objective
from fleet.schedulers.cpsat.options import CpSatOptions
from fleet.schedulers.cpsat.variables import Variables, add_objective_variables, add_task_variables
from fleet.schedulers.retime import forward_pass

#: above this many route arcs (sum over robots of candidate tasks squared) the model is not built
ARC_LIMIT = 30_000
#: above this many (task, robot) choices the model is not built either
CHOICE_LIMIT = 6_000


def full_model_size(mission: Mission) -> tuple[int, int]:
    """(route arcs, task-robot choices) of the full model: at 20 robots x 500 tasks the circuits
    alone would take a minute to build."""
    per_robot = dict.fromkeys(mission.robot_ids, 0)
    choices = 0
    for t in mission.tasks:
        for r in mission.eligible_robots(t.id):
            per_robot[r] += 1
            choices += 1
    arcs = sum(n * n for n in per_robot.values()) if mission.has_travel else 0
    return arcs, choices


def is_large(mission: Mission) -> bool:
    arcs, choices = full_model_size(mission)
    return arcs > ARC_LIMIT or choices > CHOICE_LIMIT


def build(
    mission: Mission,
    params: SolveParams,
    grid: Grid,
    clock: Clock | None = None,
    options: CpSatOptions | None = None,
) -> tuple[Variables, Scaled]:
    """The model; raises BuildTimeout when `clock` runs out first."""
    v = Variables(mission, params, grid, cp_model.CpModel(), clock=clock, options=options or CpSatOptions())
    add_task_variables(v)
    add_objective_variables(v)
    add_constraints(v)
    return v, add_objective(v)


def extract(v: Variables, value: Callable[[cp_model.IntVar], int]) -> list[Assignment]:
    """The schedule of a (partial) CP-SAT solution: grid starts, true durations, exact travel legs."""
    m, g = v.mission, v.grid
    placed: list[tuple[str, tuple[str, ...], float, float]] = []
    out: list[Assignment] = []
    for tid, tv in v.tasks.items():
        if tv.frozen:
            out.extend(v.params.frozen[tid])
            continue
        robots = tuple(r for r, lit in tv.presence.items() if value(lit))
        start = g.seconds(value(tv.start))
        placed.append((tid, robots, start, start + m.team_duration(tid, robots)))
    frozen_tasks = {a.task for a in out}
    # Travel legs are reported like greedy does: from where the robot last was to the task's place.
    per_robot: dict[str, list[tuple[float, float, str]]] = {r: [] for r in m.robot_ids}
    for tid, robots, s, e in placed:
        for r in robots:
            per_robot[r].append((s, e, tid))
    for a in out:
        per_robot[a.robot].append((a.start, a.end, a.task))
    for r, items in per_robot.items():
        here = m.robot(r).start
        for s, e, tid in sorted(items):
            loc = m.task(tid).location
            if tid not in frozen_tasks:
                if loc is None:
                    out.append(Assignment(tid, r, s, e, None, 0.0))
                else:
                    out.append(Assignment(tid, r, s, e, here, m.travel_time(r, here, loc)))
            if loc is not None:
                here = loc
    return out


def compact(mission: Mission, params: SolveParams, placed: list[Assignment]) -> list[Assignment] | None:
    """The same assignment and orders at exact times (retime.py): every travel leg was rounded up
    onto the grid, so tasks can usually start a little earlier. None when that does not apply
    (team tasks, a partial schedule) or the pass reports a problem; the caller keeps the cheaper."""
    robot = {a.task: a.robot for a in placed}
    if any(t.team_size > 1 for t in mission.tasks) or not len(placed) == len(robot) == len(mission.tasks):
        return None  # one assignment per task, every task
    out, problems = forward_pass(mission, params, robot, {a.task: a.start for a in placed})
    return None if problems else out
