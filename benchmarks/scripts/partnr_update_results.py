"""Paste the current results into docs/results.md: one table per suite, each with its stamp.

    python benchmarks/scripts/partnr_update_results.py [--check]

Markers in docs/results.md say where each table goes; the script replaces what is between them:

- `<!-- suite:NAME -->`: the PARTNR suite NAME, from benchmarks/results/partnr/NAME/ and, when it
  exists, NAME-rough/ (the same episodes under the disturbance suite): success, completion time
  and idle time on the runs every method solved, success under disturbances, method errors;
- `<!-- trials:NAME -->`: benchmarks/results/trials/NAME/ (table and plot);
- `<!-- sweep:NAME -->`: benchmarks/results/partnr/NAME/ of the decision-error sweep;
- `<!-- real:NAME -->`: benchmarks/results/partnr/NAME/report.json of partnr_real_model.py --out;
- `<!-- parser -->`: the offline front-end's failure classes on the gen300 suite;
- `<!-- runtime -->`: benchmarks/results/partnr/runtime.txt (wall time per configuration).

Every table carries its stamp (date, commit, machine, command). A marker whose results are
missing, or a results folder that no marker uses, is an error (exit 1): results/ holds current
results only, and docs/results.md shows each of them once. `--check` only reports what would change.
"""

from __future__ import annotations

import json
import re
import sys
from collections import defaultdict
from pathlib import Path

from fleet.bench.runner import read_result, suite_table

ROOT = Path(__file__).resolve().parents[2]
PARTNR = ROOT / "benchmarks" / "results" / "partnr"
TRIALS = ROOT / "benchmarks" / "results" / "trials"
DOC = ROOT / "docs" / "results.md"


def _stamp(folder: Path) -> str:
    path = folder / "stamp.txt"
    return path.read_text(encoding="utf-8").strip() if path.is_file() else "(no stamp: made before stamps were written)"


def suite(name: str) -> str:
    plain = read_result(PARTNR / name / "episodes.csv")
    rough_dir = PARTNR / f"{name}-rough"
    rough = read_result(rough_dir / "episodes.csv") if rough_dir.is_dir() else None
    lines = [f"Plain: {_stamp(PARTNR / name)}."]
    if rough is not None:
        lines.append(f"Disturbances: {_stamp(rough_dir)}.")
    return "\n".join(lines) + "\n\n" + suite_table(plain, rough)


def trials(name: str) -> str:
    folder = TRIALS / name
    return (f"{_stamp(folder)}.\n\n" + (folder / "table.md").read_text(encoding="utf-8")
            + f"\n![{name}](../benchmarks/results/trials/{name}/trials.png)\n")


def sweep(name: str) -> str:
    folder = PARTNR / name
    return (f"{_stamp(folder)}.\n\n" + (folder / "sweep.md").read_text(encoding="utf-8") + "\n```\n"
            + (folder / "runtime.txt").read_text(encoding="utf-8") + "```\n")


def real(name: str) -> str:
    """The real-model runs: one row per run, then what went wrong in each LLM episode."""
    folder = PARTNR / name
    rep = json.loads((folder / "report.json").read_text(encoding="utf-8"))
    runs = [("`fleet`, LLM front-end", rep["llm"].get("fleet")),
            ("`decentralized`, LLM front-end", rep["llm"].get("decentralized")),
            ("`decentralized`, the model picking over the offline task list",
             rep["llm_picker_on_offline_tasks"].get("decentralized")),
            ("`fleet`, offline front-end (reference)", rep["offline"].get("fleet")),
            ("`decentralized`, offline front-end (reference)", rep["offline"].get("decentralized"))]
    out = [f"{_stamp(folder)}.", "", f"Model: {rep['model']}. Episodes: {', '.join(rep['episodes'])}. "
           f"The LLM front-end runs took {rep['llm_wall_s']:.0f} s wall.", "",
           "| run | success | percent complete | LLM calls | front-end issues | method errors |",
           "|---|---|---|---|---|---|"]
    for label, s in runs:
        if s is None:
            continue
        issues = ", ".join(f"{k} {v}" for k, v in s["front_end_issues"].items()) or "-"
        out.append(f"| {label} | {s['success']:.2f} (n={s['episodes']}) | {s['percent_complete']:.2f} | "
                   f"{s['llm_calls']} | {issues} | {s['errors']} |")
    notes = [f"- {e['method']} on {e['episode_id']}: {(e['issue'] or e['error']).replace('|', '/')}"
             for e in rep["per_episode"] if e["issue"] or e["error"]]
    return "\n".join(out + (["", *notes] if notes else [])) + "\n"


KEYWORDS = re.compile(r"\b(another|same|different|other|next to|by the|beside|side by side|each other|power|turn|"
                      r"fill|wash|clean|rinse|wipe|dust|both|all|every|one of|guests|help|tidy|shift|set|relocate)\b")


def parser_table(name: str = "gen300") -> str:
    """Episodes by the front-end's first problem: a keyword of the first unparsed span, or its verb."""
    res = read_result(PARTNR / name / "episodes.csv")
    rows = [o for o in res.outcomes if o.method == res.methods[0]]
    counts: dict[str, list[str]] = defaultdict(list)
    for o in rows:
        p = o.parse_issue
        if not p:
            key = "read fully, solved" if o.success else "read fully, but misread (no method solves it)"
        elif p in ("no tasks",) or p.startswith("front-end error"):
            key = "no tasks / front-end error"
        else:
            span = p[len("unparsed: "):].split(" | ")[0]
            m = KEYWORDS.search(span.lower())
            key = f"unparsed span with \"{m.group(1)}\"" if m else f"unparsed span starting \"{span.split()[0].lower()}\""
        counts[key].append(f"{o.episode_id}: {p[:110]}" if p else o.episode_id)
    solved = {o.episode_id for o in rows if o.success}
    out = ["| class | episodes | solved (first method) | example |", "|---|---|---|---|"]
    for key, eps in sorted(counts.items(), key=lambda kv: -len(kv[1])):
        n_ok = sum(e.split(":")[0] in solved for e in eps)
        out.append(f"| {key} | {len(eps)} | {n_ok} | {eps[0].replace('|', '/')} |")
    return f"{_stamp(PARTNR / name)}.\n\n" + "\n".join(out) + "\n"


def runtime(_: str) -> str:
    return "```\n" + (PARTNR / "runtime.txt").read_text(encoding="utf-8") + "```\n"


MAKERS = {"suite": suite, "trials": trials, "sweep": sweep, "real": real}


def update(text: str) -> tuple[str, list[str]]:
    """The document with every marked table replaced, and the problems found."""
    problems: list[str] = []
    used: set[Path] = set()
    for kind, make in MAKERS.items():
        for name in dict.fromkeys(re.findall(rf"<!-- {kind}:([\w-]+) -->", text)):
            folder = (TRIALS if kind == "trials" else PARTNR) / name
            if not folder.is_dir():
                problems.append(f"docs/results.md: marker {kind}:{name} has no results in {folder.relative_to(ROOT)}")
                continue
            used.add(folder)
            if kind == "suite" and (PARTNR / f"{name}-rough").is_dir():
                used.add(PARTNR / f"{name}-rough")
            body = make(name)
            text = re.sub(rf"(<!-- {kind}:{name} -->\n).*?(<!-- /{kind}:{name} -->)",
                          lambda m, b=body: m.group(1) + b + m.group(2), text, flags=re.S)
    for marker, make_plain in (("parser", parser_table), ("runtime", runtime)):
        if f"<!-- {marker} -->" in text:
            body = make_plain("gen300")
            text = re.sub(rf"(<!-- {marker} -->\n).*?(<!-- /{marker} -->)", lambda m, b=body: m.group(1) + b + m.group(2),
                          text, flags=re.S)
    for base in (PARTNR, TRIALS):
        for folder in sorted(p for p in base.glob("*") if p.is_dir()) if base.is_dir() else []:
            if folder not in used:
                problems.append(f"{folder.relative_to(ROOT)}: results that docs/results.md does not show "
                                "(delete them or give them a marker)")
    return text, problems


def main(argv: list[str]) -> int:
    check = "--check" in argv
    text = DOC.read_text(encoding="utf-8")
    new, problems = update(text)
    for p in problems:
        print(p, file=sys.stderr)
    if check:
        if new != text:
            print("docs/results.md is not up to date with benchmarks/results/", file=sys.stderr)
            return 1
        return 1 if problems else 0
    DOC.write_text(new, encoding="utf-8")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
