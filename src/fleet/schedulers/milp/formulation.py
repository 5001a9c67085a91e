"""The paper's big-M MILP (eq. 1-8), built once as plain rows so that CBC and HiGHS solve the same model.

Variables (paper notation): x_ij assignment, s_j start, y^i_jk order of j before k on robot i, C_i robot
completion, C_max makespan. Deviations the paper leaves open, each stated where it is made:

- Per-robot durations: the paper has one d_j; with per-robot durations every term ``d_j`` on robot i
  reads d_ij, and ``d_j`` outside a robot's context (precedence eq. 4, makespan eq. 8) reads
  sum_i d_ij x_ij, which is linear because x is binary.
- Eq. 3 (x_ij <= g_ij) is applied by creating x_ij only where g_ij = 1.
- M: the paper's sum_j d_j with the largest per-robot duration per task. It must bound every start
  difference in the schedules the model should admit, so when the mission has what the paper's
  model does not (travel legs in the durations, windows, a release time, frozen work, a longer warm
  start) the horizon they add is added to M; for the paper's own setting M is exactly sum_j max_i d_ij.
- Travel, the two variants the paper names (option ``travel``):
  ``"duration"`` (default) augments d_ij by the leg from j to k in the no-overlap pair (eq. 5/6) and
  adds s_j >= travel from the robot's start location; ``"cost"`` leaves timing alone and counts
  travel only through tau in c_ij. Neither is exact (legs around tasks without a location, tables
  without the triangle inequality), so the caller recomputes start times from the assignment and order.
- Our extensions, not in the paper: windows (r_j <= s_j, s_j + d_j <= l_j), release_time
  (s_j >= release), frozen tasks (x and s fixed), the pairwise no-overlap on capacity-1 resources
  with the same big-M construction, and the stability term of replanning (when it is > 0).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Literal

from fleet.errors import UnsupportedFeature
from fleet.model.mission import Mission
from fleet.model.schedule import Schedule
from fleet.schedulers.base import BuildTimeout, Clock, SolveParams

Travel = Literal["duration", "cost"]
TRAVEL_VARIANTS: tuple[Travel, ...] = ("duration", "cost")
INF = float("inf")


@dataclass
class Formulation:
    """A MILP in row form: columns with bounds and integrality, rows lo <= a.x <= hi, min c.x."""

    names: list[str] = field(default_factory=list)
    lb: list[float] = field(default_factory=list)
    ub: list[float] = field(default_factory=list)
    integer: list[bool] = field(default_factory=list)
    cost: list[float] = field(default_factory=list)
    rows: list[tuple[list[int], list[float], float, float]] = field(default_factory=list)
    # Variable indices by meaning, for warm starts and decoding.
    x: dict[tuple[str, str], int] = field(default_factory=dict)  # (robot, task)
    s: dict[str, int] = field(default_factory=dict)
    y: dict[tuple[str, str, str], int] = field(default_factory=dict)  # (robot, j, k), j before k in file order
    z: dict[tuple[str, str, str], int] = field(default_factory=dict)  # (resource, j, k)
    c: dict[str, int] = field(default_factory=dict)  # robot completion C_i
    cmax: int = -1
    big_m: float = 0.0
    objective_constant: float = 0.0
    durations: dict[tuple[str, str], float] = field(default_factory=dict)  # (robot, task) -> d_ij

    def var(self, name: str, lb: float, ub: float, integer: bool, cost: float = 0.0) -> int:
        self.names.append(name)
        self.lb.append(lb)
        self.ub.append(ub)
        self.integer.append(integer)
        self.cost.append(cost)
        return len(self.names) - 1

    def row(self, idx: list[int], coef: list[float], lo: float, hi: float) -> None:
        self.rows.append((idx, coef, lo, hi))

    @property
    def n_cols(self) -> int:
        return len(self.names)

    @property
    def nnz(self) -> int:
        return sum(len(r[0]) for r in self.rows)


@dataclass(frozen=True)
class Size:
    binaries: int
    rows: int
    nnz: int

    def __str__(self) -> str:
        return f"{self.binaries} binaries, {self.rows} rows, {self.nnz} nonzeros"


def check_supported(mission: Mission, params: SolveParams, solver: str) -> None:
    """What the paper's model cannot represent is refused by name, never scheduled wrongly."""
    for t in mission.tasks:
        if t.team_size > 1:
            raise UnsupportedFeature(
                f"{solver}: task {t.id!r} has team_size {t.team_size}; the paper's MILP assigns each task to "
                "exactly one robot (eq. 2) and cannot schedule team tasks (use cpsat, auction or greedy)",
                source=mission.source,
                field=f"tasks[{t.id}].team_size",
            )
    for res, cap in mission.resources.items():
        users = [t.id for t in mission.tasks if res in t.uses]
        if cap > 1 and len(users) > cap:
            raise UnsupportedFeature(
                f"{solver}: resource {res!r} has capacity {cap} with {len(users)} users; the MILP models only "
                "capacity-1 resources (pairwise no-overlap), not cumulative capacity (use cpsat, auction or greedy)",
                source=mission.source,
                field=f"resources[{res}]",
            )


def estimate_size(mission: Mission) -> Size:
    """Size of the model before building it: the y^i_jk pairs dominate (robots x tasks^2)."""
    per_robot = {r: 0 for r in mission.robot_ids}
    x = 0
    for t in mission.tasks:
        el = mission.eligible_robots(t.id)
        x += len(el)
        for r in el:
            per_robot[r] += 1
    y = sum(n * (n - 1) // 2 for n in per_robot.values())
    z = 0
    for res, cap in mission.resources.items():
        users = sum(1 for t in mission.tasks if res in t.uses)
        if cap == 1:
            z += users * (users - 1) // 2
    n = len(mission.tasks)
    prec = sum(len(t.after) for t in mission.tasks)
    rows = n + prec + 2 * y + x + n + 2 * z + n
    nnz = 2 * n + prec * 4 + 2 * y * 5 + x * 3 + n * 3 + 2 * z * 6
    return Size(x + y + z, rows, nnz)


def _frozen_spans(params: SolveParams) -> dict[str, tuple[str, float, float]]:
    out = {}
    for tid, members in params.frozen.items():
        a = members[0]
        out[tid] = (a.robot, a.start, a.end)
    return out


def horizon(mission: Mission, params: SolveParams, travel: Travel, warm: Schedule | None) -> float:
    """The big-M: the paper's sum of durations, plus only what the mission adds beyond the paper."""
    frozen = _frozen_spans(params)
    m = 0.0
    for t in mission.tasks:
        if t.id in frozen:
            _, s, e = frozen[t.id]
            m += e - s
        else:
            m += max(mission.duration(t.id, r) for r in mission.eligible_robots(t.id))
    offset = params.release_time
    for t in mission.tasks:
        if t.window is not None:
            offset = max(offset, t.window[0])
    for _, _, e in frozen.values():
        offset = max(offset, e)
    if travel == "duration" and mission.has_travel:
        located = [t for t in mission.tasks if t.location is not None]
        places = {t.location for t in located} | {r.start for r in mission.robots if r.start}
        leg = max(
            (mission.travel_time(r.id, a, b) for r in mission.robots for a in places for b in places if a and b),
            default=0.0,
        )
        m += leg * len(located)
    m += offset
    if warm is not None:
        m = max(m, warm.makespan)
    return m


def build(
    mission: Mission,
    params: SolveParams,
    travel: Travel = "duration",
    warm: Schedule | None = None,
    clock: Clock | None = None,
    budget_s: float = INF,
) -> Formulation:
    """Eq. 1-8 plus the extensions listed in the module docstring. Raises BuildTimeout past budget_s."""
    f = Formulation()
    obj = mission.objective
    frozen = _frozen_spans(params)
    big_m = horizon(mission, params, travel, warm)
    f.big_m = big_m
    tasks = list(mission.tasks)

    def tick() -> None:
        if clock is not None and clock.elapsed > budget_s:
            raise BuildTimeout(f"building the MILP took more than {budget_s:.2f} s ({len(f.rows)} rows so far)")

    eligible: dict[str, tuple[str, ...]] = {}
    for t in tasks:
        eligible[t.id] = (frozen[t.id][0],) if t.id in frozen else mission.eligible_robots(t.id)
        for r in eligible[t.id]:
            d = frozen[t.id][2] - frozen[t.id][1] if t.id in frozen else mission.duration(t.id, r)
            f.durations[(r, t.id)] = d

    # Objective pieces (eq. 1) are the columns' costs.
    f.cmax = f.var("Cmax", 0.0, INF, False, obj.alpha)
    for r in mission.robot_ids:
        f.c[r] = f.var(f"C_{r}", 0.0, INF, False, obj.beta)
    keep: dict[str, str] = {}
    if params.stability > 0 and params.initial_schedule is not None:
        keep = params.initial_schedule.robot_of()
    for t in tasks:
        for r in eligible[t.id]:
            cost = obj.lambda_ * mission.cost(r, t.id)
            if keep.get(t.id) == r:
                # stability * (1 - x): the constant part goes to objective_constant.
                cost -= params.stability
                f.objective_constant += params.stability
            fixed = t.id in frozen
            f.x[(r, t.id)] = f.var(f"x_{r}_{t.id}", 1.0 if fixed else 0.0, 1.0, True, cost)
        if t.id in frozen:
            s0 = frozen[t.id][1]
            f.s[t.id] = f.var(f"s_{t.id}", s0, s0, False)
        else:
            lo = params.release_time
            if t.window is not None:
                lo = max(lo, t.window[0])
            f.s[t.id] = f.var(f"s_{t.id}", lo, INF, False)

    def dur_terms(tid: str) -> tuple[list[int], list[float]]:
        rs = eligible[tid]
        return [f.x[(r, tid)] for r in rs], [f.durations[(r, tid)] for r in rs]

    # (2) each task on exactly one robot.
    for t in tasks:
        rs = eligible[t.id]
        f.row([f.x[(r, t.id)] for r in rs], [1.0] * len(rs), 1.0, 1.0)
    # (4) precedence: s_j >= s_k + d_k for (k, j) in E.
    for t in tasks:
        for k in t.after:
            xi, dv = dur_terms(k)
            f.row([f.s[t.id], f.s[k], *xi], [1.0, -1.0, *(-d for d in dv)], 0.0, INF)
    tick()

    # (5)/(6) pairwise no-overlap on each robot, with the travel leg in the duration variant.
    use_travel = travel == "duration" and mission.has_travel
    on_robot: dict[str, list[str]] = {r: [] for r in mission.robot_ids}
    for t in tasks:
        for r in eligible[t.id]:
            on_robot[r].append(t.id)
    for r, tids in on_robot.items():
        for n_pairs, (j, k) in enumerate(itertools.combinations(tids, 2)):
            if j in frozen and k in frozen:
                continue  # both fixed: their order is already decided and consistent
            if n_pairs % 2000 == 0:
                tick()
            lj, lk = mission.task(j).location, mission.task(k).location
            t_jk = mission.travel_time(r, lj, lk) if use_travel and lj and lk else 0.0
            t_kj = mission.travel_time(r, lk, lj) if use_travel and lj and lk else 0.0
            yv = f.var(f"y_{r}_{j}_{k}", 0.0, 1.0, True)
            f.y[(r, j, k)] = yv
            xj, xk = f.x[(r, j)], f.x[(r, k)]
            dj, dk = f.durations[(r, j)], f.durations[(r, k)]
            # s_j + d_j + t_jk <= s_k + M(1 - y) + M(2 - x_ij - x_ik)
            f.row([f.s[j], f.s[k], yv, xj, xk], [1.0, -1.0, big_m, big_m, big_m], -INF, 3 * big_m - dj - t_jk)
            # s_k + d_k + t_kj <= s_j + M y + M(2 - x_ij - x_ik)
            f.row([f.s[k], f.s[j], yv, xj, xk], [1.0, -1.0, -big_m, big_m, big_m], -INF, 2 * big_m - dk - t_kj)
    tick()

    # Travel from the robot's start location (duration variant).
    if use_travel:
        for t in tasks:
            if t.id in frozen or t.location is None:
                continue
            legs = [(r, mission.travel_time(r, mission.robot(r).start, t.location)) for r in eligible[t.id]]
            legs = [(r, leg) for r, leg in legs if leg > 0]
            if legs:
                f.row([f.s[t.id], *(f.x[(r, t.id)] for r, _ in legs)], [1.0, *(-leg for _, leg in legs)], 0.0, INF)

    # (7) C_i >= s_j + d_ij - M(1 - x_ij).
    for t in tasks:
        for r in eligible[t.id]:
            d = f.durations[(r, t.id)]
            f.row([f.c[r], f.s[t.id], f.x[(r, t.id)]], [1.0, -1.0, -big_m], d - big_m, INF)
    # (8) C_max >= s_j + d_j.
    for t in tasks:
        xi, dv = dur_terms(t.id)
        f.row([f.cmax, f.s[t.id], *xi], [1.0, -1.0, *(-d for d in dv)], 0.0, INF)
    # Windows (extension): s_j + d_j <= l_j; r_j <= s_j is the column's lower bound.
    for t in tasks:
        if t.window is not None and t.id not in frozen:
            xi, dv = dur_terms(t.id)
            f.row([f.s[t.id], *xi], [1.0, *dv], -INF, t.window[1])
    tick()

    # Capacity-1 resources (extension): the same big-M disjunction between every pair of users.
    for res, cap in mission.resources.items():
        users = [t.id for t in tasks if res in t.uses]
        if cap > 1:
            continue  # check_supported: more capacity than users, never binding
        for j, k in itertools.combinations(users, 2):
            if j in frozen and k in frozen:
                continue
            zv = f.var(f"z_{res}_{j}_{k}", 0.0, 1.0, True)
            f.z[(res, j, k)] = zv
            xs_j, ds_j = dur_terms(j)
            xs_k, ds_k = dur_terms(k)
            # s_j + d_j <= s_k + M(1 - z)
            f.row([f.s[j], f.s[k], zv, *xs_j], [1.0, -1.0, big_m, *ds_j], -INF, big_m)
            # s_k + d_k <= s_j + M z
            f.row([f.s[k], f.s[j], zv, *xs_k], [1.0, -1.0, -big_m, *ds_k], -INF, 0.0)
    tick()
    return f


def warm_values(f: Formulation, mission: Mission, schedule: Schedule) -> dict[int, float] | None:
    """A full assignment of the model's variables from a schedule (None if the schedule does not fit)."""
    by_task = schedule.by_task()
    if set(by_task) != set(mission.task_ids):
        return None
    vals: dict[int, float] = {}
    robot_of: dict[str, str] = {}
    start: dict[str, float] = {}
    for tid, members in by_task.items():
        a = members[0]
        if (a.robot, tid) not in f.x:
            return None
        robot_of[tid], start[tid] = a.robot, a.start
    for (r, tid), v in f.x.items():
        vals[v] = 1.0 if robot_of[tid] == r else 0.0
    for tid, v in f.s.items():
        vals[v] = start[tid]
    for (_, j, k), v in f.y.items():
        vals[v] = 1.0 if start[j] <= start[k] else 0.0
    for (_, j, k), v in f.z.items():
        vals[v] = 1.0 if start[j] <= start[k] else 0.0
    ends: dict[str, float] = {}
    for tid in mission.task_ids:
        ends[tid] = start[tid] + f.durations[(robot_of[tid], tid)]
    for r, v in f.c.items():
        vals[v] = max((ends[t] for t in mission.task_ids if robot_of[t] == r), default=0.0)
    vals[f.cmax] = max(ends.values(), default=0.0)
    return vals


@dataclass(frozen=True)
class Decoded:
    robot: dict[str, str]  # task -> robot
    start: dict[str, float]  # task -> the MILP's start time (the order the forward pass keeps)
    makespan: float


def decode(f: Formulation, mission: Mission, values: list[float]) -> Decoded:
    robot: dict[str, str] = {}
    for tid in mission.task_ids:
        best, best_v = "", -1.0
        for r in mission.robot_ids:
            v = f.x.get((r, tid))
            if v is not None and values[v] > best_v:
                best, best_v = r, values[v]
        robot[tid] = best
    start = {tid: values[v] for tid, v in f.s.items()}
    return Decoded(robot, start, values[f.cmax])
