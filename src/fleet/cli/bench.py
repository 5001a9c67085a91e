"""`fleet bench ...`: the sub-app that benchmark commands register on."""

from __future__ import annotations

from typing import Any

import typer

from fleet.cli import app

bench_app = typer.Typer(help="Benchmarks: solver comparison, PARTNR-style episodes, trace replay.", no_args_is_help=True)
app.add_typer(bench_app, name="bench")


def invocation(ctx: typer.Context) -> str:
    """The running `fleet bench ...` command as a user would type it: its path and every option
    that differs from its default (so a results stamp names exactly what made the numbers)."""
    import shlex

    names: list[str] = []
    c: Any = ctx
    while c.parent is not None:  # the root's name is "python -m fleet" under -m: always write "fleet"
        names.append(c.info_name or "")
        c = c.parent
    parts = ["fleet", *reversed(names)]
    for p in ctx.command.params:
        if not getattr(p, "opts", None) or p.name is None or getattr(p, "param_type_name", "") != "option":
            continue
        value = ctx.params.get(p.name)
        if value == p.default or value is None or (p.name == "as_json" and value):
            continue
        flag = max(p.opts, key=len)
        if isinstance(value, bool):
            parts.append(flag if value else (p.secondary_opts or [flag])[0])
        else:
            parts += [flag, str(value)]
    return " ".join(shlex.quote(x) for x in parts)
