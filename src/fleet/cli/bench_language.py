"""`fleet bench phrasings`: how the front-end reads the trial phrasing corpus."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from fleet.bench import trial_corpus
from fleet.cli.bench import bench_app
from fleet.cli.output import emit_json, out


@bench_app.command("phrasings")
def phrasings_cmd(
    files: Annotated[list[Path] | None, typer.Argument(help="Corpus files (fleet-phrasings/1); default: the repository's trial corpus.")] = None,
    show: Annotated[bool, typer.Option("--show", help="List every item that is not correct, with the difference.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="The tables and every item's verdict as JSON on stdout.")] = False,
    write_corpus: Annotated[bool, typer.Option("--write-corpus", help="Regenerate the combinatorial corpus instead of reading it.")] = False,
    seed: Annotated[int, typer.Option("--seed", help="With --write-corpus: the draw's seed.")] = trial_corpus.SEED,
    corpus_out: Annotated[Path, typer.Option("--out", help="With --write-corpus: where to write it.")] = trial_corpus.OUT,
) -> None:
    """Read each phrasing with the offline front-end: correct, refused, misread (reported) or silent misread."""
    from fleet.bench import readings  # with the front-end: imported only by this command

    if write_corpus:
        n = trial_corpus.write_corpus(seed, corpus_out)
        out.print(f"{n} phrasings -> {corpus_out}", markup=False, highlight=False)
        return
    outcomes = readings.run(files or readings.DEFAULT_FILES)
    summary = readings.tables(outcomes)
    if as_json:
        command = " ".join(["fleet bench phrasings", *(str(f) for f in files or [])])
        emit_json({"command": command, "tables": summary, "items": [o.__dict__ for o in outcomes]})
        return
    for name, table in summary.items():
        if name != "all" or len(summary) > 2:
            out.print(readings.render(table, name) + "\n", markup=False, highlight=False)
    for o in outcomes:
        if o.category == "base":
            out.print(f"{o.id}: {o.verdict}  {o.text!r}", markup=False, highlight=False)
    if show:
        for o in outcomes:
            if o.verdict == "correct":
                continue
            out.print(f"\n[{o.verdict}] {o.file} {o.id} ({o.category}): {o.text}", markup=False, highlight=False)
            for line in ([o.error] if o.error else []) + [f"unread: {s!r}" for s in o.unparsed] + o.differences:
                out.print(f"    {line}", markup=False, highlight=False, soft_wrap=True)
