"""The summary of a run, computed from its event log alone (so a resumed run reports the same)."""

from __future__ import annotations

import statistics
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fleet.execution import lanes
from fleet.execution.lanes import Motion
from fleet.execution.world import World


@dataclass(frozen=True)
class RunSummary:
    run_id: str
    success: bool
    makespan: float
    tasks: Mapping[str, int]
    replans: tuple[Mapping[str, Any], ...]
    busy_s: Mapping[str, float]
    idle_s: Mapping[str, float]
    min_separation_m: float | None
    handoff_latency_s: float | None
    events: int
    planned: Mapping[str, Mapping[str, Any]]
    actual: Mapping[str, Mapping[str, Any]]
    impossible: Mapping[str, str] = field(default_factory=dict)
    skill_failures: int = 0
    invalid_calls: int = 0
    finished: bool = True
    mission: str = ""
    connections: Mapping[str, tuple[tuple[float, str], ...]] = field(default_factory=dict)  # remote robots

    def to_dict(self) -> dict[str, Any]:
        return {
            "run_id": self.run_id,
            "success": self.success,
            "makespan": self.makespan,
            "tasks": dict(self.tasks),
            "replans": [dict(r) for r in self.replans],
            "busy_s": dict(self.busy_s),
            "idle_s": dict(self.idle_s),
            "min_separation_m": self.min_separation_m,
            "handoff_latency_s": self.handoff_latency_s,
            "events": self.events,
            "planned": {k: dict(v) for k, v in self.planned.items()},
            "actual": {k: dict(v) for k, v in self.actual.items()},
            "impossible_tasks": dict(self.impossible),
            "skill_failures": self.skill_failures,
            "invalid_calls": self.invalid_calls,
            "finished": self.finished,
            "mission": self.mission,
            **({"connections": {r: [list(c) for c in cs] for r, cs in self.connections.items()}} if self.connections else {}),
        }


def summarize(run_id: str, events: Sequence[Mapping[str, Any]], world: World) -> RunSummary:
    """`world` is the fold of `events`."""
    tasks = world.tasks
    done = [t for t, ts in tasks.items() if ts.state == "done"]
    failed = [t for t, ts in tasks.items() if ts.state == "failed"]
    impossible = {t: ts.reason for t, ts in tasks.items() if ts.state == "impossible"}
    duplicates = sum(1 for ts in tasks.values() if ts.done_count > 1)
    makespan = round(max((tasks[t].end or 0.0 for t in done), default=0.0), 6)
    replans = tuple(
        {"at": e["t"], "trigger": e["data"].get("trigger"), "latency_s": e["data"].get("latency_s"),
         "source": e["data"].get("source"), "moved": len(e["data"].get("moved") or [])}
        for e in events if e["kind"] == "replan"
    )
    busy = {r: round(rs.busy_s, 6) for r, rs in world.robots.items()}
    idle = {r: round(max(0.0, makespan - b), 6) for r, b in busy.items()}
    planned = {
        t: {"robot": ts.first_planned[0][0], "robots": list(ts.first_planned[0]),
            "start": ts.first_planned[1], "end": ts.first_planned[2]}
        for t, ts in tasks.items() if ts.first_planned is not None
    }
    actual = {
        t: {"robot": tasks[t].robots[0] if tasks[t].robots else None, "robots": list(tasks[t].robots),
            "start": tasks[t].start, "end": tasks[t].end}
        for t in done
    }
    waits = []
    mission = world.mission
    for t in done:
        preds = [p for p in mission.task(t).after if tasks[p].state == "done"]
        if not preds:
            continue
        last = max(preds, key=lambda p: tasks[p].end or 0.0)
        if not set(tasks[last].robots) & set(tasks[t].robots):
            waits.append((tasks[t].start or 0.0) - (tasks[last].end or 0.0))
    handoff = None if not waits else round(float(statistics.median(waits)), 6)
    success = (
        world.finished and not failed and duplicates == 0
        and all(ts.state == "done" or (ts.state == "impossible" and ts.reason) for ts in tasks.values())
    )
    return RunSummary(
        run_id=run_id,
        success=success,
        makespan=makespan,
        tasks={"done": len(done), "failed": len(failed), "impossible": len(impossible), "duplicates": duplicates,
               "total": len(tasks)},
        replans=replans,
        busy_s=busy,
        idle_s=idle,
        min_separation_m=min_separation(events, world),
        handoff_latency_s=handoff,
        events=len(events),
        planned=planned,
        actual=actual,
        impossible=impossible,
        skill_failures=sum(1 for e in events if e["kind"] == "skill_finished" and not e["data"].get("ok")),
        invalid_calls=sum(int(e["data"].get("invalid_calls", 0)) for e in events if e["kind"] == "task_started"),
        finished=world.finished,
        mission=mission.name,
        connections=connections(events),
    )


def connections(events: Sequence[Mapping[str, Any]]) -> dict[str, tuple[tuple[float, str], ...]]:
    """Per robot, (t, connection) each time a remote robot's connection changed."""
    out: dict[str, list[tuple[float, str]]] = {}
    for e in events:
        if e["kind"] == "robot_state" and e.get("robot"):
            state = str(e["data"].get("connection"))
            seen = out.setdefault(e["robot"], [])
            if not seen or seen[-1][1] != state:
                seen.append((float(e["t"]), state))
    return {r: tuple(cs) for r, cs in out.items()}


def trajectories(events: Sequence[Mapping[str, Any]], world: World) -> dict[str, list[tuple[float, float, float]]]:
    """Per robot, knots (t, x, y) of its piecewise-linear path: it stands still between drives."""
    knots: dict[str, list[tuple[float, float, float]]] = {}
    for r in world.mission.robots:
        xy = world.mission.locations.get(r.start) if r.start else None
        if xy is not None:
            knots[r.id] = [(0.0, float(xy[0]), float(xy[1]))]
    moving: dict[str, Motion] = {}
    for e in events:
        rid, kind, data = e.get("robot"), e["kind"], e.get("data") or {}
        if rid is None or rid not in knots:
            continue
        t = float(e["t"])
        if kind == "skill_started" and data.get("skill") == "navigate" and data.get("to_xy") is not None:
            _, x, y = knots[rid][-1]
            knots[rid].append((t, x, y))
            path = ((x, y), *((float(p[0]), float(p[1])) for p in data.get("via_xy") or ()),
                    (float(data["to_xy"][0]), float(data["to_xy"][1])))
            moving[rid] = (t, float(data.get("end", t)), path)
        elif kind == "skill_finished" and rid in moving:
            knots[rid].extend(lanes.knots(moving.pop(rid), t))  # the drive took until now
        elif kind == "robot_offline" and rid in moving and data.get("position") is not None:
            t0, t1, path = moving.pop(rid)
            knots[rid].extend(k for k in lanes.knots((t0, t1, path), t1)[:-1] if k[0] < t)  # via points passed
            knots[rid].append((t, float(data["position"][0]), float(data["position"][1])))
    return knots


def min_separation(events: Sequence[Mapping[str, Any]], world: World) -> float | None:
    """Smallest distance between two robots at any time (exact between knots: every robot moves
    linearly between consecutive breakpoints of all paths). Robots that share a start are parked
    side by side there, not on one point, so such a pair counts only once both have reached
    another place; None when no pair counts (or fewer than two positions are known)."""
    knots = trajectories(events, world)
    if len(knots) < 2:
        return None
    paths = list(knots.values())
    times = np.unique(np.array([k[0] for ks in paths for k in ks]))
    pos = np.stack([
        np.stack([np.interp(times, [k[0] for k in ks], [k[1] for k in ks]),
                  np.interp(times, [k[0] for k in ks], [k[2] for k in ks])], axis=-1)
        for ks in paths
    ], axis=1)  # (T, R, 2)
    away = np.array([_arrival_elsewhere(ks) for ks in paths])  # (R,) inf: never left its start
    i, j = np.triu_indices(pos.shape[1], k=1)
    shared = np.all(pos[0, i, :] == pos[0, j, :], axis=-1)
    since = np.where(shared, np.maximum(away[i], away[j]), times[0])  # (P,) when the pair starts to count
    if not np.isfinite(since).any():
        return None
    rel = pos[:, i, :] - pos[:, j, :]  # (T, P, 2)
    at = np.where(times[:, None] >= since[None, :], np.linalg.norm(rel, axis=-1), np.inf)
    best = float(np.min(at))
    if len(times) > 1:
        d0, d1 = rel[:-1], rel[1:]
        v = d1 - d0
        vv = np.einsum("tpk,tpk->tp", v, v)
        s = np.where(vv > 0, np.clip(-np.einsum("tpk,tpk->tp", d0, v) / np.where(vv > 0, vv, 1.0), 0.0, 1.0), 0.0)
        closest = np.linalg.norm(d0 + s[..., None] * v, axis=-1)
        # `since` is a knot time, so a segment lies wholly before or wholly after it.
        best = min(best, float(np.min(np.where(times[:-1, None] >= since[None, :], closest, np.inf))))
    return round(best, 6)


def _arrival_elsewhere(knots: Sequence[tuple[float, float, float]]) -> float:
    """When a robot first stands somewhere other than its start (inf if it never does): a knot
    away from the start ends a drive (or an interrupted one)."""
    _, x0, y0 = knots[0]
    return next((t for t, x, y in knots if (x, y) != (x0, y0)), float("inf"))
