"""Scaling curve: generated FLEET-style missions from 10 x 100 to 50 x 2000 (robots x tasks).

    nice -n 10 python benchmarks/scripts/scaling.py [--sizes 10x100,20x500,30x1000,50x2000]
        [--seeds 3] [--limits 2,10] [--threads 2] [--out benchmarks/results/scaling]

Missions: `fleet.bench.missions.generate(robots, tasks, seed, teams=0.05)` (travel between places
on a 40 x 40 m site, single-server inspection points, short precedence chains, 5% of the tasks
need two robots). Per size and seed:

- greedy and the auction, in this process: makespan and runtime;
- `fleet solve FILE --time-limit T --threads N --json` as a child process for each T in --limits:
  wall clock of the whole command (interpreter start-up, loading, solving, writing), peak memory
  (the child's maximum resident set), the time of its first schedule (the first entry of the
  result's history, counted from the start of the process), makespan, status, lower bound and the
  method that made the schedule (`made_by`); the schedule is checked with `fleet.verify` here.

Writes `scaling.json`, `scaling.md` (one row per size and seed) and `scaling.png` (time and
quality against size) to --out. Run it on an otherwise idle machine; the load average is recorded.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from fleet.bench.missions import generate
from fleet.model import load_result, save_mission
from fleet.schedulers import solve
from fleet.schedulers.bounds import lower_bound
from fleet.verify import verify

TEAMS = 0.05


def run_cli(path: Path, limit: float, threads: int) -> dict[str, Any]:
    """One `fleet solve` child process: its wall clock, peak memory and result."""
    out = path.with_suffix(f".{limit:g}s.json")
    cmd = [sys.executable, "-m", "fleet", "solve", str(path), "--time-limit", f"{limit:g}",
           "--threads", str(threads), "--json"]
    t0 = time.perf_counter()
    with out.open("w") as fh:
        child = subprocess.Popen(cmd, stdout=fh, stderr=subprocess.PIPE)
        _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - t0
    stderr = child.stderr.read().decode() if child.stderr else ""
    code = os.waitstatus_to_exitcode(status)
    row: dict[str, Any] = {"limit_s": limit, "wall_s": wall, "peak_rss_mb": usage.ru_maxrss / 1024, "exit": code}
    if code not in (0, 1):
        row["error"] = stderr.strip().splitlines()[-1:] or [f"exit {code}"]
        return row
    data = json.loads(out.read_text())
    row.update(
        solver=data["solver"], made_by=data.get("made_by", data["solver"]), status=data["status"], makespan=data["makespan"], lower_bound=data["lower_bound"],
        gap=data["gap"], message=data["message"],
        first_schedule_s=data["history"][0]["time_s"] if data.get("history") else None,
    )
    row["result_file"] = out
    return row


def measure(n_robots: int, n_tasks: int, seed: int, limits: list[float], threads: int, tmp: Path) -> dict[str, Any]:
    m = generate(n_robots, n_tasks, seed, teams=TEAMS)
    path = tmp / f"{m.name}.json"
    save_mission(m, path)
    row: dict[str, Any] = {"robots": n_robots, "tasks": n_tasks, "seed": seed, "mission": m.name}
    for name in ("greedy", "auction"):
        t0 = time.perf_counter()
        res = solve(m, solver=name, time_limit=60.0, threads=threads)
        row[name] = {"makespan": res.makespan, "runtime_s": time.perf_counter() - t0, "verified": verify(m, res).ok}
    t0 = time.perf_counter()
    row["lower_bound"] = lower_bound(m)
    row["lower_bound_s"] = time.perf_counter() - t0
    row["auto"] = []
    for limit in limits:
        got = run_cli(path, limit, threads)
        result_file = got.pop("result_file", None)
        if result_file is not None:
            got["verified"] = verify(m, load_result(result_file)).ok
        row["auto"].append(got)
        print(json.dumps({k: row[k] for k in ("mission",)} | got, default=str), flush=True)
    return row


def markdown(rows: list[dict[str, Any]], limits: list[float]) -> str:
    head = ["size", "seed", "greedy", "auction", "lower bound"]
    for limit in limits:
        head += [f"auto {limit:g} s", f"vs auction {limit:g} s", f"wall {limit:g} s", f"first schedule {limit:g} s",
                 f"peak MB {limit:g} s", f"made by {limit:g} s"]
    lines = ["| " + " | ".join(head) + " |", "|---|---:|" + "---:|" * (len(head) - 2)]
    for r in rows:
        cells = [f"{r['robots']} x {r['tasks']}", str(r["seed"]), f"{r['greedy']['makespan']:.1f}",
                 f"{r['auction']['makespan']:.1f}", f"{r['lower_bound']:.1f}"]
        for a in r["auto"]:
            if "makespan" not in a:
                cells += ["error", "-", f"{a['wall_s']:.2f}", "-", f"{a['peak_rss_mb']:.0f}", "-"]
                continue
            flag = "" if a.get("verified") else " (NOT VERIFIED)"
            cells += [f"{a['makespan']:.1f}{flag}", f"{a['makespan'] / r['auction']['makespan']:.3f}",
                      f"{a['wall_s']:.2f}", f"{a['first_schedule_s']:.2f}", f"{a['peak_rss_mb']:.0f}", a["made_by"]]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def plot(rows: list[dict[str, Any]], limits: list[float], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sizes = sorted({(r["robots"], r["tasks"]) for r in rows}, key=lambda s: s[1])
    labels = [f"{a} x {b}" for a, b in sizes]
    xs = [b for _, b in sizes]

    def mean(key: Any) -> list[float]:
        return [statistics.mean(key(r) for r in rows if (r["robots"], r["tasks"]) == s) for s in sizes]

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for i, limit in enumerate(limits):
        left.plot(xs, mean(lambda r, i=i: r["auto"][i]["wall_s"]), "o-", label=f"fleet solve wall clock, limit {limit:g} s")
        left.axhline(limit, color=f"C{i}", lw=0.8, ls=":")
    left.plot(xs, mean(lambda r: r["auto"][0]["first_schedule_s"]), "s--", label="first verified schedule")
    left.plot(xs, mean(lambda r: r["greedy"]["runtime_s"]), "^-.", label="greedy alone")
    left.plot(xs, mean(lambda r: r["auction"]["runtime_s"]), "v-.", label="auction alone")
    right.plot(xs, mean(lambda r: r["greedy"]["makespan"] / r["auction"]["makespan"]), "^-.", label="greedy")
    for i, limit in enumerate(limits):
        right.plot(xs, mean(lambda r, i=i: r["auto"][i]["makespan"] / r["auction"]["makespan"]), "o-",
                   label=f"auto, {limit:g} s")
    right.plot(xs, mean(lambda r: r["lower_bound"] / r["auction"]["makespan"]), "k:", label="lower bound")
    right.axhline(1.0, color="grey", lw=0.8)
    for ax, ylabel, title in ((left, "seconds", "time"), (right, "makespan / auction's", "quality (mean over seeds)")):
        ax.set_xscale("log")
        ax.set_xticks(xs, labels)
        ax.set_xlabel("robots x tasks")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="10x100,20x500,30x1000,50x2000")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--limits", default="2,10")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", type=Path, default=Path("benchmarks/results/scaling"))
    ap.add_argument("--plot", type=Path, default=None, help="where the plot goes (default: --out/scaling.png)")
    args = ap.parse_args()
    sizes = [tuple(int(x) for x in s.split("x")) for s in args.sizes.split(",")]
    limits = [float(x) for x in args.limits.split(",")]
    rows = []
    load = [os.getloadavg()[0]]
    with tempfile.TemporaryDirectory() as tmp:
        for n_robots, n_tasks in sizes:
            for seed in range(args.seeds):
                rows.append(measure(n_robots, n_tasks, seed, limits, args.threads, Path(tmp)))
                load.append(os.getloadavg()[0])
    args.out.mkdir(parents=True, exist_ok=True)
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    meta = {"command": "python benchmarks/scripts/scaling.py " + " ".join(sys.argv[1:]),
            "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "commit": commit,
            "machine": f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}",
            "load_average": [min(load), max(load)], "threads": args.threads, "teams": TEAMS}
    (args.out / "scaling.json").write_text(json.dumps({"meta": meta, "rows": rows}, indent=2, default=str) + "\n")
    (args.out / "scaling.md").write_text(f"`{meta['command']}` ({meta['date']}, commit {commit}, {meta['machine']}, "
                                         f"load average {min(load):.1f}-{max(load):.1f})\n\n"
                                         + markdown(rows, limits))
    plot(rows, limits, args.plot or args.out / "scaling.png")
    print(markdown(rows, limits))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
