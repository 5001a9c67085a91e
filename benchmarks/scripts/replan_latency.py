"""Replanning latency after a disturbance on 50-task, 5-robot missions.

    nice -n 10 python benchmarks/scripts/replan_latency.py

Each of N generated missions runs with a delay, a skill failure, a robot going offline and coming
back, and a new task; every replan those cause is timed (residual mission, candidates, choice,
as recorded in the replan event's `latency_s`), and the mean makespan the runs realise. Three
policies:
  repair   - re-time + auction repair only (reoptimize: never)
  greedy   - plus a greedy re-solve of the residual mission (reoptimize: always, solver greedy)
  auto     - plus a warm-started solve with solver "auto" (CP-SAT once it is registered)
"""

from __future__ import annotations

import argparse
import statistics

from fleet.bench.missions import inspection as generate
from fleet.execution import run_mission, scenario_from_dict
from fleet.schedulers import BACKENDS

DISTURBANCES = ("delay", "skill_failure", "robot_offline", "robot_online", "new_task")


def scenario(reoptimize: str) -> dict:
    return {
        "reoptimize": reoptimize,
        "duration_noise": 0.1,
        "disturbances": [
            {"at": 60, "kind": "delay", "robot": "r1", "duration": 45},
            {"at": 120, "kind": "skill_failure", "robot": "r2"},
            {"at": 180, "kind": "robot_offline", "robot": "r0", "duration": 240},
            {"at": 240, "kind": "new_task", "task_spec": {"id": "late", "duration": 30, "requires": ["visual_qa"], "location": "p3"}},
        ],
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--missions", type=int, default=10)
    ap.add_argument("--time-limit", type=float, default=0.9)
    a = ap.parse_args()
    policies = [("repair", "never", "greedy"), ("greedy", "always", "greedy"), ("auto", "always", "auto")]
    print(f"registered back-ends: {sorted(BACKENDS)}")
    for label, reopt, solver in policies:
        lat: list[float] = []
        spans: list[float] = []
        for seed in range(a.missions):
            mission = generate(50, 5, seed=seed)
            s = run_mission(mission, scenario=scenario_from_dict(scenario(reopt)), seed=seed, solver=solver,
                            time_limit=a.time_limit)
            lat += [r["latency_s"] for r in s.replans if r["trigger"] in DISTURBANCES]
            spans.append(s.makespan)
        lat.sort()
        p90 = lat[min(len(lat) - 1, int(0.9 * len(lat)))]
        print(f"{label:>7} (solver {solver}, reoptimize {reopt}): {len(lat)} replans, median {1000 * statistics.median(lat):.1f} ms, "
              f"p90 {1000 * p90:.1f} ms, max {1000 * lat[-1]:.1f} ms; mean realised makespan {statistics.mean(spans):.1f} s")


if __name__ == "__main__":
    main()
