"""The shared world model: an append-only event log in SQLite and the state it folds to.

Every change is an event (a dict with `seq`, `t`, `kind`, `robot`, `task`, `data`). The live state
of a run is `World.apply` over its events in order, so `World.fold(log.events(run_id))` rebuilds it
exactly; there is no other mutable copy. The log is one SQLite file in WAL mode with one row per
event; the coordinator appends the events of one simulated instant in one transaction and issues
the commands they record only after that transaction has committed (so a crash never leaves a
command that the log does not know about).
"""

from __future__ import annotations

import dataclasses
import json
import math
import sqlite3
import time
import uuid
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fleet.errors import InputError
from fleet.execution.household import HouseholdState
from fleet.execution.household import apply as apply_skill
from fleet.execution.lanes import Motion
from fleet.execution.lanes import position as motion_position
from fleet.model.mission import FrozenDict, Mission, Task
from fleet.model.scene import Scene

_SCHEMA = """
CREATE TABLE IF NOT EXISTS runs (
    run_id  TEXT PRIMARY KEY,
    created REAL NOT NULL,
    status  TEXT NOT NULL,          -- running | finished
    config  TEXT NOT NULL           -- everything needed to resume: mission, scenario, seed, ...
);
CREATE TABLE IF NOT EXISTS events (
    run_id TEXT NOT NULL,
    seq    INTEGER NOT NULL,
    t      REAL NOT NULL,
    kind   TEXT NOT NULL,
    robot  TEXT,
    task   TEXT,
    data   TEXT NOT NULL,
    PRIMARY KEY (run_id, seq)
);
"""

_COLUMNS = {
    "runs": {"run_id", "created", "status", "config"},
    "events": {"run_id", "seq", "t", "kind", "robot", "task", "data"},
}

TASK_STATES = ("pending", "released", "running", "done", "failed", "impossible")


class EventLog:
    """Runs and their events in one SQLite database (a file, or memory when `path` is None)."""

    def __init__(self, path: str | Path | None = None) -> None:
        self.path = None if path is None else Path(path)
        try:
            if self.path is not None:
                self.path.parent.mkdir(parents=True, exist_ok=True)
            self.conn = sqlite3.connect(
                ":memory:" if path is None else str(path), isolation_level=None, check_same_thread=False
            )
            self._check_foreign()
            self.conn.execute("PRAGMA journal_mode=WAL")
            # NORMAL keeps WAL commits durable across a killed process (not across power loss).
            self.conn.execute("PRAGMA synchronous=NORMAL")
            self.conn.executescript(_SCHEMA)
        except (sqlite3.DatabaseError, OSError) as exc:
            raise InputError(f"not a usable run database: {exc}", source=str(path)) from None

    def _check_foreign(self) -> None:
        """Refuse, before changing anything, a database that holds tables other than ours: a
        mistyped --db must not turn someone's database into a run log (or fail half-way in it)."""
        tables = {
            name: {col[1] for col in self.conn.execute(f"PRAGMA table_info({name!r})")}
            for (name,) in self.conn.execute("SELECT name FROM sqlite_master WHERE type = 'table'")
        }
        if not tables:
            return
        foreign = sorted(set(tables) - set(_COLUMNS))
        odd = sorted(t for t, cols in _COLUMNS.items() if t in tables and not cols <= tables[t])
        if foreign or odd:
            what = f"table(s) {', '.join(foreign)}" if foreign else f"a {odd[0]!r} table that is not fleet's"
            self.conn.close()
            raise InputError(f"not a fleet run database (it has {what}); give a new file", source=str(self.path))

    def close(self) -> None:
        self.conn.close()

    def __enter__(self) -> EventLog:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- runs -------------------------------------------------------------------------------
    def create_run(self, config: Mapping[str, Any], run_id: str | None = None) -> str:
        rid = run_id or uuid.uuid4().hex[:12]
        self.conn.execute(
            "INSERT INTO runs (run_id, created, status, config) VALUES (?, ?, 'running', ?)",
            (rid, time.time(), json.dumps(config)),
        )
        return rid

    def run_config(self, run_id: str) -> dict[str, Any]:
        row = self.conn.execute("SELECT config FROM runs WHERE run_id = ?", (run_id,)).fetchone()
        if row is None:
            raise InputError(f"no run {run_id!r} in this database", source=str(self.path), field="resume")
        return json.loads(row[0])  # type: ignore[no-any-return]

    def run_status(self, run_id: str) -> str:
        row = self.conn.execute("SELECT status FROM runs WHERE run_id = ?", (run_id,)).fetchone()
        if row is None:
            raise InputError(f"no run {run_id!r} in this database", source=str(self.path), field="resume")
        return str(row[0])

    def set_status(self, run_id: str, status: str) -> None:
        self.conn.execute("UPDATE runs SET status = ? WHERE run_id = ?", (status, run_id))

    def runs(self) -> list[dict[str, Any]]:
        """Every run, oldest first, with its status and event count."""
        rows = self.conn.execute(
            "SELECT r.run_id, r.created, r.status, (SELECT COUNT(*) FROM events e WHERE e.run_id = r.run_id) "
            "FROM runs r ORDER BY r.created, r.rowid"
        ).fetchall()
        return [{"run_id": r[0], "created": r[1], "status": r[2], "events": r[3]} for r in rows]

    def latest_unfinished(self) -> str | None:
        row = self.conn.execute(
            "SELECT run_id FROM runs WHERE status != 'finished' ORDER BY created DESC, rowid DESC LIMIT 1"
        ).fetchone()
        return None if row is None else str(row[0])

    # -- events -----------------------------------------------------------------------------
    def append(self, run_id: str, events: Sequence[Mapping[str, Any]]) -> None:
        """Append events in one transaction: all of them are stored, or none."""
        if not events:
            return
        rows = [
            (run_id, e["seq"], e["t"], e["kind"], e.get("robot"), e.get("task"), json.dumps(e.get("data", {})))
            for e in events
        ]
        with self.conn:  # BEGIN ... COMMIT
            self.conn.execute("BEGIN")
            self.conn.executemany(
                "INSERT INTO events (run_id, seq, t, kind, robot, task, data) VALUES (?, ?, ?, ?, ?, ?, ?)", rows
            )

    def events(self, run_id: str, after_seq: int = 0) -> list[dict[str, Any]]:
        """Events of a run with seq > after_seq, in order (poll with the last seq seen to stream)."""
        rows = self.conn.execute(
            "SELECT seq, t, kind, robot, task, data FROM events WHERE run_id = ? AND seq > ? ORDER BY seq",
            (run_id, after_seq),
        ).fetchall()
        return [
            {"seq": r[0], "t": r[1], "kind": r[2], "robot": r[3], "task": r[4], "data": json.loads(r[5])} for r in rows
        ]

    def count(self, run_id: str) -> int:
        return int(self.conn.execute("SELECT COUNT(*) FROM events WHERE run_id = ?", (run_id,)).fetchone()[0])


@dataclass
class RobotState:
    id: str
    location: str | None = None  # last location reached (a mission location id)
    xy: tuple[float, float] | None = None  # position when standing; start of `motion` when moving
    online: bool = True
    task: str | None = None  # the task it is working on
    motion: Motion | None = None  # t0, t1, path (from, via..., to): `fleet.execution.lanes`
    busy_s: float = 0.0
    skill_started: float | None = None

    def position(self, t: float) -> tuple[float, float] | None:
        if self.motion is None:
            return self.xy
        return motion_position(self.motion, t)


@dataclass
class TaskState:
    id: str
    state: str = "pending"
    robots: tuple[str, ...] = ()  # who runs (or last ran) it
    attempts: int = 0  # starts, including those cut short by a robot going offline
    failures: int = 0  # starts whose skills failed: what max_attempts counts
    start: float | None = None
    end: float | None = None
    done_count: int = 0
    reason: str = ""
    planned: tuple[tuple[str, ...], float, float] | None = None  # current plan: robots, start, end
    first_planned: tuple[tuple[str, ...], float, float] | None = None


@dataclass
class World:
    """What the team knows now: robots, tasks, plan, detections and (with a scene) the household."""

    mission: Mission
    scene: Scene | None = None
    t: float = 0.0
    robots: dict[str, RobotState] = field(default_factory=dict)
    tasks: dict[str, TaskState] = field(default_factory=dict)
    queues: dict[str, list[str]] = field(default_factory=dict)  # robot -> planned tasks, in order
    detections: dict[str, dict[str, str]] = field(default_factory=dict)  # target -> modality -> finding
    household: HouseholdState | None = None
    finished: bool = False
    last_seq: int = 0
    skill_times: Mapping[str, float] = field(default_factory=dict)  # fixed skill times overriding the defaults
    # task -> metres driven between its calls (a move's carry), measured when it is first planned;
    # a cache of what the agents measured, not part of the folded state
    drive_m: dict[str, float] = field(default_factory=dict)

    @classmethod
    def initial(cls, mission: Mission, scene: Scene | None = None) -> World:
        w = cls(mission, scene)
        for r in mission.robots:
            xy = mission.locations.get(r.start) if r.start else None
            w.robots[r.id] = RobotState(r.id, r.start, None if xy is None else (float(xy[0]), float(xy[1])))
            w.queues[r.id] = []
        for t in mission.tasks:
            w.tasks[t.id] = TaskState(t.id)
        if scene is not None:
            agents = {r.id: _scene_place(scene, r.start) for r in mission.robots}
            w.household = HouseholdState.initial(scene, agents)
        return w

    @classmethod
    def fold(cls, events: Iterable[Mapping[str, Any]], mission: Mission, scene: Scene | None = None) -> World:
        """Rebuild the state of a run from its events (the mission as it was when the run started)."""
        w = cls.initial(mission, scene)
        for e in events:
            w.apply(e)
        return w

    def xy_of(self, location: str | None) -> tuple[float, float] | None:
        if location is None:
            return None
        xy = self.mission.locations.get(location)
        return None if xy is None else (float(xy[0]), float(xy[1]))

    def position(self, robot: str, t: float | None = None) -> tuple[float, float] | None:
        return self.robots[robot].position(self.t if t is None else t)

    # -- the fold ---------------------------------------------------------------------------
    def apply(self, e: Mapping[str, Any]) -> None:
        kind, t, data = e["kind"], float(e["t"]), e.get("data") or {}
        rid, tid = e.get("robot"), e.get("task")
        self.t = max(self.t, t)
        self.last_seq = int(e.get("seq", self.last_seq + 1))
        handler = getattr(self, f"_on_{kind}", None)
        if handler is not None:
            handler(t, rid, tid, data)

    def _on_plan(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        for task, reason in (data.get("impossible") or {}).items():
            ts = self.tasks[task]
            if ts.state not in ("done", "running"):
                ts.state, ts.reason = "impossible", reason
        for task in data.get("revived") or []:
            ts = self.tasks[task]
            if ts.state == "impossible":
                ts.state, ts.reason = "pending", ""
        per_task: dict[str, tuple[list[str], float, float]] = {}
        for task, robot, start, end in data.get("assignments", []):
            entry = per_task.setdefault(task, ([], start, end))
            entry[0].append(robot)
        queues: dict[str, list[tuple[float, str]]] = {r: [] for r in self.robots}
        for task, (robots, start, end) in per_task.items():
            ts = self.tasks[task]
            if ts.state == "running":
                continue  # frozen: it keeps the plan it was started under
            ts.planned = (tuple(robots), float(start), float(end))
            if ts.first_planned is None:
                ts.first_planned = ts.planned
            if ts.state in ("pending", "released"):
                for r in robots:
                    queues[r].append((float(start), task))
        self.queues = {r: [task for _, task in sorted(q)] for r, q in queues.items()}

    _on_replan = _on_plan

    def _on_task_released(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        assert tid is not None
        if self.tasks[tid].state == "pending":
            self.tasks[tid].state = "released"

    def _on_task_started(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        assert tid is not None
        ts = self.tasks[tid]
        ts.state, ts.start, ts.attempts = "running", t, ts.attempts + 1
        ts.robots = tuple(data.get("robots") or ([rid] if rid else []))
        for r in ts.robots:
            self.robots[r].task = tid
            q = self.queues.get(r, [])
            if tid in q:
                q.remove(tid)

    def _on_skill_started(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        assert rid is not None
        for r in data.get("robots") or [rid]:
            rs = self.robots[r]
            rs.skill_started = t
            if data.get("skill") == "navigate" and data.get("to_xy") is not None and rs.xy is not None:
                path = (rs.xy, *(_xy(p) for p in data.get("via_xy") or ()), _xy(data["to_xy"]))
                rs.motion = (t, float(data["end"]), path)

    def _on_skill_finished(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        assert rid is not None
        for r in data.get("robots") or [rid]:
            rs = self.robots[r]
            if rs.skill_started is not None:
                rs.busy_s += t - rs.skill_started
                rs.skill_started = None
            if rs.motion is not None:
                rs.xy = rs.position(t)
                rs.motion = None
            if data.get("skill") == "navigate" and data.get("ok") and data.get("location"):
                rs.location = data["location"]
                if data.get("to_xy") is not None:
                    rs.xy = tuple(data["to_xy"])  # type: ignore[assignment]
            elif data.get("skill") == "navigate" and data.get("ok") and "location" in data and data.get("to_xy") is not None:
                rs.location, rs.xy = None, _xy(data["to_xy"])  # stopped at a point short of a place (a hold)
        if data.get("ok") and self.household is not None and data.get("skill") not in (None, "work"):
            args = data.get("args") or {}
            if data.get("skill") == "navigate" and not _known_to_scene(self.household.scene, args.get("target")):
                return  # a mission location outside the scene: no symbolic move
            apply_skill(self.household, rid, data["skill"], args)

    def _on_task_done(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        assert tid is not None
        ts = self.tasks[tid]
        ts.state, ts.end, ts.done_count = "done", t, ts.done_count + 1
        for r in ts.robots:
            if self.robots[r].task == tid:
                self.robots[r].task = None

    def _on_task_failed(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        assert tid is not None
        ts = self.tasks[tid]
        ts.reason = str(data.get("reason", ""))
        ts.failures += 1
        ts.state = "failed" if data.get("final") else "released"
        for r in ts.robots:
            if self.robots[r].task == tid:
                self.robots[r].task = None

    def _on_task_impossible(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        assert tid is not None
        ts = self.tasks[tid]
        ts.state, ts.reason = "impossible", str(data.get("reason", ""))

    def _on_robot_offline(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        assert rid is not None
        rs = self.robots[rid]
        rs.online = False
        if rs.skill_started is not None:
            rs.busy_s += t - rs.skill_started
            rs.skill_started = None
        if rs.motion is not None:
            rs.xy = rs.position(t)
            rs.motion = None
            rs.location = None  # stopped between places
        self.queues[rid] = []
        for task in data.get("interrupted") or []:
            ts = self.tasks[task]
            ts.state = "released"
            for r in ts.robots:
                if self.robots[r].task == task:
                    self.robots[r].task = None

    def _on_robot_online(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        assert rid is not None
        self.robots[rid].online = True

    def _on_new_task(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        task = task_from_dict(data["task"])
        tasks = []
        before = set(data.get("before") or [])
        for old in self.mission.tasks:
            if old.id in before and task.id not in old.after:
                old = dataclasses.replace(old, after=(*old.after, task.id))
            tasks.append(old)
        tasks.append(task)
        fitness = self.mission.fitness
        if fitness is not None and data.get("fitness"):
            rows = {r: dict(row) for r, row in fitness.items()}
            for r, score in data["fitness"].items():
                rows.setdefault(r, {})[task.id] = float(score)
            fitness = FrozenDict({r: FrozenDict(row) for r, row in rows.items()})
        self.mission = self.mission.replace(tasks=tuple(tasks), fitness=fitness)
        self.tasks[task.id] = TaskState(task.id)
        for s in before:
            if self.tasks[s].state == "released":
                self.tasks[s].state = "pending"

    def _on_detection(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        self.detections.setdefault(str(data["target"]), {})[str(data["modality"])] = str(data["finding"])

    def _on_perception_contradiction(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        self.detections.pop(str(data["target"]), None)

    def _on_run_finished(self, t: float, rid: str | None, tid: str | None, data: Mapping[str, Any]) -> None:
        self.finished = True


def _xy(p: Sequence[Any]) -> tuple[float, float]:
    return (float(p[0]), float(p[1]))


def _known_to_scene(scene: Scene, target: Any) -> bool:
    return isinstance(target, str) and (
        target in scene.room_index or target in scene.furniture_index or target in scene.object_index
    )


def _scene_place(scene: Scene, start: str | None) -> str:
    if start is not None and (start in scene.room_index or start in scene.furniture_index):
        return start
    return scene.rooms[0].id


def task_to_dict(t: Task) -> dict[str, Any]:
    d: dict[str, Any] = {"id": t.id}
    if t.description:
        d["description"] = t.description
    if t.duration is not None:
        d["duration"] = t.duration
    if t.durations:
        d["durations"] = dict(t.durations)
    if t.requires:
        d["requires"] = sorted(t.requires)
    if t.location is not None:
        d["location"] = t.location
    if t.after:
        d["after"] = list(t.after)
    if t.window is not None:
        d["window"] = list(t.window)
    if t.uses:
        d["uses"] = list(t.uses)
    if t.team_size != 1:
        d["team_size"] = t.team_size
    return d


def task_from_dict(d: Mapping[str, Any]) -> Task:
    window = d.get("window")
    return Task(
        id=str(d["id"]),
        description=str(d.get("description", "")),
        duration=None if d.get("duration") is None else float(d["duration"]),
        durations=FrozenDict({k: float(v) for k, v in (d.get("durations") or {}).items()}),
        requires=frozenset(d.get("requires") or ()),
        location=d.get("location"),
        after=tuple(d.get("after") or ()),
        window=None if window is None else (float(window[0]), float(window[1])),
        uses=tuple(d.get("uses") or ()),
        team_size=int(d.get("team_size", 1)),
    )


def distance(a: tuple[float, float] | None, b: tuple[float, float] | None) -> float:
    if a is None or b is None:
        return math.inf
    return math.hypot(a[0] - b[0], a[1] - b[1])
