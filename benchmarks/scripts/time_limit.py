"""Wall time of `fleet solve --time-limit 1` on large inspection missions, process start included.

    nice -n 10 python benchmarks/scripts/time_limit.py [--tasks 5000] [--robots 8] [--repeat 3]

The mission (`fleet.bench.missions.inspection`) is written as JSON to a temporary folder and solved
by a fresh `fleet` process, as a user runs it; the script prints each run's wall time, the time
`fleet` reports, which method made the schedule, and the machine's load average.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from fleet.bench.missions import inspection
from fleet.model.io import mission_to_dict


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--tasks", type=int, default=5000)
    ap.add_argument("--robots", type=int, default=8)
    ap.add_argument("--limit", type=float, default=1.0)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "mission.json"
        path.write_text(json.dumps(mission_to_dict(inspection(a.tasks, a.robots))))
        walls = []
        for i in range(a.repeat):
            t0 = time.perf_counter()
            done = subprocess.run([sys.executable, "-m", "fleet", "solve", str(path), "--time-limit", str(a.limit),
                                   "--json"], capture_output=True, text=True, check=True)
            walls.append(time.perf_counter() - t0)
            data = json.loads(done.stdout)
            print(f"run {i}: wall {walls[-1]:.2f} s, fleet's own time {data['runtime_s']:.2f} s, "
                  f"made by {data['solver']}, status {data['status']}")
    walls.sort()
    print(f"{a.tasks} tasks x {a.robots} robots, --time-limit {a.limit:g}: median wall {walls[len(walls) // 2]:.2f} s "
          f"(load {' '.join(f'{x:.1f}' for x in os.getloadavg())})")


if __name__ == "__main__":
    main()
