"""Compare CP-SAT settings on FJSP instances over several seeds.

    nice -n 10 python benchmarks/scripts/fjsp_tune.py --family brandimarte \
        --settings default no_tabu --seeds 0 1 2 --time-limit 20 --threads 2

A setting is a set of options of the CP-SAT back-end (`CpSatOptions`), passed through
`fleet.schedulers.solve(..., solver="cpsat", **options)`. Each run is one solve in a fresh worker process (so one
setting cannot warm up the next), a few at a time (--jobs). Prints one line per run and a table of
the mean gap to the best known makespan per setting and seed, then a Markdown table per setting
(makespan per instance and seed, mean gap per instance); --out appends the runs as JSON lines.
The machine is shared: wall-clock limits make results noisy, compare over seeds.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parents[1] / "data" / "fjsp"
#: family -> instance -> best known makespan; Brandimarte is the development set, Barnes is held out
FAMILIES = {d.name: json.loads((d / "best_known.json").read_text()) for d in sorted(HERE.iterdir())
            if (d / "best_known.json").is_file()}

#: name -> options of the CP-SAT back-end (fleet.schedulers.cpsat.options.CpSatOptions)
SETTINGS: dict[str, dict[str, Any]] = {
    "default": {},
    "no_tabu": {"tabu": False},  # the job-shop phase with CP-SAT's neighbourhood search alone
    "no_shop_phase": {"shop_min_tasks": None},  # one full search throughout
    "shop40": {"shop_min_tasks": 40},
    "shop90": {"shop_min_tasks": 90},
    "shop90_full": {"shop_min_tasks": 90, "shop_lns": False},
    "first05": {"shop_first_share": 0.05},
    "first30": {"shop_first_share": 0.3},
    "plain": {"cuts": False, "warm_start": False},
    "no_cuts": {"cuts": False},
    "no_hint": {"warm_start": False},
    "cumulative": {"global_cumulative": True},
    "lns_only": {"search": {"use_lns_only": True}},
    "workers8": {"search": {"num_workers": 8}},
    "probing0": {"search": {"cp_model_probing_level": 0}},
    "lin2": {"search": {"linearization_level": 2}},
    "interleave": {"search": {"interleave_search": True}},
}


def run(setting: str, family: str, instance: str, seed: int, time_limit: float, threads: int) -> dict[str, Any]:
    from fleet.model import read_fjsp
    from fleet.schedulers import solve
    from fleet.verify import verify

    mission = read_fjsp(HERE / family / f"{instance}.fjs")
    t0 = time.perf_counter()
    res = solve(mission, solver="cpsat", time_limit=time_limit, threads=threads, seed=seed, **SETTINGS[setting])
    wall = time.perf_counter() - t0
    assert verify(mission, res).ok
    best = FAMILIES[family][instance]
    return {
        "setting": setting, "family": family, "instance": instance, "seed": seed, "time_limit": time_limit,
        "threads": threads, "makespan": res.makespan, "lower_bound": res.lower_bound, "status": str(res.status),
        "gap_to_best": (res.makespan - best) / best if res.makespan is not None else None, "wall_s": round(wall, 2),
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--settings", nargs="+", default=["default"], choices=sorted(SETTINGS))
    ap.add_argument("--family", default="brandimarte", choices=sorted(FAMILIES))
    ap.add_argument("--instances", nargs="+", default=None, help="default: every instance of the family")
    ap.add_argument("--seeds", nargs="+", type=int, default=[0])
    ap.add_argument("--time-limit", type=float, default=20.0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--jobs", type=int, default=1, help="runs at a time (the machine has 2 cores)")
    ap.add_argument("--max-runs", type=int, default=120, help="refuse to start more runs than this")
    ap.add_argument("--out", type=Path, default=None, help="append runs as JSON lines")
    args = ap.parse_args(argv)
    best = FAMILIES[args.family]
    plan = [(s, i, seed) for s in args.settings for seed in args.seeds for i in (args.instances or sorted(best))]
    if len(plan) > args.max_runs:
        print(f"{len(plan)} runs planned, more than --max-runs {args.max_runs}", file=sys.stderr)
        return 2
    results: list[dict[str, Any]] = []
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)  # before the runs: a bad --out fails fast
    with ProcessPoolExecutor(max_workers=args.jobs, max_tasks_per_child=1) as pool:
        futures = [pool.submit(run, s, args.family, i, seed, args.time_limit, args.threads) for s, i, seed in plan]
        for fut in futures:
            r = fut.result()
            results.append(r)
            print(f"{r['setting']:>10} {r['instance']} seed {r['seed']}: makespan {r['makespan']:g} "
                  f"(best {best[r['instance']]}, gap {100 * r['gap_to_best']:.2f}%) {r['status']} {r['wall_s']} s", flush=True)
            if args.out:
                with args.out.open("a") as fh:
                    fh.write(json.dumps(r) + "\n")
    print(f"\n{'setting':>10} {'seed':>4} {'mean gap %':>10} {'runs':>4}")
    for s in args.settings:
        for seed in args.seeds:
            gaps = [r["gap_to_best"] for r in results if r["setting"] == s and r["seed"] == seed]
            print(f"{s:>10} {seed:>4} {100 * statistics.mean(gaps):10.2f} {len(gaps):>4}")
        gaps = [r["gap_to_best"] for r in results if r["setting"] == s]
        print(f"{s:>10} {'all':>4} {100 * statistics.mean(gaps):10.2f} {len(gaps):>4}")
    for s in args.settings:
        print(f"\nsetting {s} (`*` = proven optimal, time = wall clock of the run):\n")
        print("| instance | best known | " + " | ".join(f"seed {x}" for x in args.seeds) + " | mean gap % |")
        print("|---|---:|" + "---:|" * len(args.seeds) + "---:|")
        for inst in dict.fromkeys(i for _, i, _ in plan):
            runs = {r["seed"]: r for r in results if r["setting"] == s and r["instance"] == inst}
            cells = [f"{runs[x]['makespan']:g}{'*' if runs[x]['status'] == 'optimal' else ''} ({runs[x]['wall_s']:.1f} s)"
                     for x in args.seeds]
            mean = 100 * statistics.mean(runs[x]["gap_to_best"] for x in args.seeds)
            print(f"| {inst} | {best[inst]} | " + " | ".join(cells) + f" | {mean:.2f} |")
        gaps = [r["gap_to_best"] for r in results if r["setting"] == s]
        print("| **mean** | | " + " | ".join(
            f"{100 * statistics.mean(r['gap_to_best'] for r in results if r['setting'] == s and r['seed'] == x):.2f}%"
            for x in args.seeds) + f" | **{100 * statistics.mean(gaps):.2f}** |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
