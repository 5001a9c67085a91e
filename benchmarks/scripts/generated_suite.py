"""The generated PARTNR-style suites of docs/evaluation.md: generation time, oracle traces, variety.

    nice -n 10 python benchmarks/scripts/generated_suite.py [--n 300] [--seed 0]

For 2 and 3 agents: the wall time of `generate_suite`, how many oracle traces replay to success,
the distinct template ids and instructions, and the categories (an episode can have several).
Then the wall time of replaying every two-agent oracle trace, per call applied.
"""

from __future__ import annotations

import argparse
import collections
import time

from fleet.bench.generate import generate_suite
from fleet.bench.replay import replay


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    ap.add_argument("--n", type=int, default=300, help="episodes per suite")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    print("| agents | episodes | generation s | oracle traces succeeding | distinct template ids | distinct instructions | categories (overlapping) |")
    print("|---|---:|---:|---:|---:|---:|---|")
    two_agents = []
    for n_agents in (2, 3):
        t0 = time.perf_counter()
        suite = generate_suite(args.n, seed=args.seed, n_agents=n_agents)
        dt = time.perf_counter() - t0
        ok = sum(replay(g.episode, g.trace).success for g in suite)
        templates = {t for g in suite for t in g.episode.extras["x_templates"]}
        instructions = {g.episode.instruction for g in suite}
        cats = collections.Counter(c for g in suite for c in g.episode.categories)
        cat_text = ", ".join(f"{c} {k}" for c, k in cats.most_common())
        print(f"| {n_agents} | {len(suite)} | {dt:.2f} | {ok} / {len(suite)} | {len(templates)} | {len(instructions)} | {cat_text} |")
        if n_agents == 2:
            two_agents = suite
    calls = sum(len(g.trace) for g in two_agents)
    t0 = time.perf_counter()
    for g in two_agents:
        replay(g.episode, g.trace)
    dt = time.perf_counter() - t0
    print(f"\nreplaying the {len(two_agents)} two-agent oracle traces ({calls} calls): {dt:.2f} s, "
          f"{1e6 * dt / max(calls, 1):.0f} µs per call")


if __name__ == "__main__":
    main()
