"""The decision-error sweep of docs/results.md: the methods of `SWEEP_METHODS` (one per kind of
LLM decisions) at ε in {0, 0.05, 0.1, 0.2}.

    nice -n 10 env python benchmarks/scripts/partnr_sweep.py \\
        --n 300 --agents 2 --workers 2 --out benchmarks/results/partnr/sweep-gen300
    ... --episodes benchmarks/data/partnr_dev/episodes.jsonl --out benchmarks/results/partnr/sweep-dev
    (--plain RUN/episodes.csv takes the ε = 0 rows from the plain run of the same episodes and seed)

Writes OUT/sweep.md, OUT/sweep.csv and OUT/runtime.txt (wall time per ε and the load average).
"""

from __future__ import annotations

import argparse
import os
import shlex
import sys
import time
from pathlib import Path

from fleet.bench.episodes import load_suite
from fleet.bench.generate import generate_suite
from fleet.bench.runner import read_result
from fleet.bench.stamp import stamp_line
from fleet.bench.tables import SWEEP_EPS, SWEEP_METHODS, run_sweep, write_sweep


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--agents", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--episodes")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--eps", default=",".join(f"{e:g}" for e in SWEEP_EPS))
    ap.add_argument("--methods", default=",".join(SWEEP_METHODS))
    ap.add_argument("--out", required=True)
    ap.add_argument("--plain", help="episodes.csv of the plain run of the same episodes and seed: the ε = 0 rows, not rerun")
    a = ap.parse_args()
    eps = tuple(float(x) for x in a.eps.split(","))
    episodes = load_suite(a.episodes) if a.episodes else [g.episode for g in generate_suite(a.n, a.seed, a.agents)]
    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    times: dict[float, float] = {}
    t_eps = time.perf_counter()
    last = [t_eps]

    def progress(e: float, k: int, n: int) -> None:
        if k == n:
            times[e] = time.perf_counter() - last[0]
            last[0] = time.perf_counter()
            print(f"eps={e:g}: {n} jobs in {times[e]:.1f} s", flush=True)

    given = {0.0: read_result(Path(a.plain))} if a.plain else None
    sweep = run_sweep(episodes, a.methods.split(","), eps, seeds=(a.seed,), workers=a.workers, progress=progress,
                      given=given)
    paths = write_sweep(sweep, Path(a.out))
    with (Path(a.out) / "runtime.txt").open("w") as f:
        f.write(f"{len(episodes)} episodes x {len(next(iter(sweep.values())).methods)} methods, workers {a.workers}, "
                f"load before {load}\n")
        for e, s in times.items():
            f.write(f"eps={e:g}: {s:.1f} s wall\n")
        if given:
            f.write(f"eps=0: the plain run {a.plain}\n")
    command = " ".join(["python", "benchmarks/scripts/partnr_sweep.py", *(shlex.quote(x) for x in sys.argv[1:])])
    (Path(a.out) / "stamp.txt").write_text(stamp_line(command) + "\n")
    print(paths["md"].read_text())


if __name__ == "__main__":
    main()
