"""Wall time of one simulated run of a 20-robot, 500-task mission (target: <= 10 s).

    nice -n 10 python benchmarks/scripts/large_run.py [--solver greedy]

Duration noise 10%, 5% skill failures, a robot offline for ten minutes, a delay, new tasks: the
run replans on every trigger; the events go to a SQLite file as in `fleet run`.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from fleet.bench.missions import inspection as generate
from fleet.execution import run_mission, scenario_from_dict


def scenario() -> dict:
    return {
        "failure_rate": 0.05,
        "duration_noise": 0.1,
        "disturbances": [
            {"at": 120, "kind": "robot_offline", "robot": "r3", "duration": 600},
            {"at": 300, "kind": "delay", "robot": "r7", "duration": 120},
            {"at": 450, "kind": "new_task", "task_spec": {"id": "late_1", "duration": 40, "requires": ["visual_qa"], "location": "p5"}},
            {"at": 900, "kind": "new_task", "task_spec": {"id": "late_2", "duration": 40, "requires": ["thermal_qa"], "location": "p9"}},
        ],
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--solver", default="greedy")
    ap.add_argument("--tasks", type=int, default=500)
    ap.add_argument("--robots", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    mission = generate(a.tasks, a.robots, seed=a.seed)
    walls = []
    for i in range(a.repeat):
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            s = run_mission(mission, scenario=scenario_from_dict(scenario()), seed=a.seed + i, db=Path(tmp) / "runs.db",
                            solver=a.solver, time_limit=2.0)
            walls.append(time.perf_counter() - t0)
        print(f"run {i}: wall {walls[-1]:.2f} s, success {s.success}, done {s.tasks['done']}/{s.tasks['total']}, "
              f"impossible {s.tasks['impossible']}, replans {len(s.replans)}, events {s.events}, "
              f"sim makespan {s.makespan:.0f} s")
    walls.sort()
    print(f"{a.robots} robots x {a.tasks} tasks, solver {a.solver}: median wall {walls[len(walls) // 2]:.2f} s "
          f"(min {walls[0]:.2f}, max {walls[-1]:.2f}) over {a.repeat} runs")


if __name__ == "__main__":
    main()
