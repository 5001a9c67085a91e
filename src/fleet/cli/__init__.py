"""The `fleet` command line: thin typer commands over the public API (exit codes: docs/formats.md).

Each command group lives in its own module and registers itself on `app`; `main` maps FleetError
to its exit code and a one-line message, so bad input never shows a traceback.
"""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import click
import typer

# typer >= 0.29 vendors its own click and raises that copy's exceptions; catch both families.
_ABORT: tuple[type[BaseException], ...] = (click.exceptions.Abort, typer.Abort)
_CLICK_ERRORS: tuple[type[BaseException], ...] = (click.ClickException,)
try:
    from typer._click.exceptions import ClickException as _TyperClickException

    _CLICK_ERRORS = (click.ClickException, _TyperClickException)
except ImportError:  # pragma: no cover - older typer uses click itself
    pass

from fleet.errors import FleetError

app = typer.Typer(
    name="fleet",
    help="Instruction -> task graph -> fitness -> optimized multi-robot schedule -> closed-loop execution.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

#: the modules that register commands on `app` when imported
COMMAND_MODULES = ("solve", "demo", "bench", "serve", "plan", "bench_language", "bench_partnr", "bench_trials",
                   "run", "robot", "bench_solvers")
#: commands whose module alone makes a complete app (it holds solve, verify and schema): `fleet solve`
#: then does not load the language, execution and benchmark layers, 0.3-1 s of its time limit
ALONE = {"solve": "solve", "verify": "solve", "schema": "solve"}


def started_as_fleet() -> bool:
    """Is fleet the process (`fleet ...` or `python -m fleet ...`), rather than imported?"""
    main = sys.modules.get("__main__")
    spec = getattr(main, "__spec__", None)
    return (spec is not None and spec.name == "fleet.__main__") or Path(getattr(main, "__file__", "") or "").name == "fleet"


def _register() -> None:
    first = next((a for a in sys.argv[1:] if not a.startswith("-")), None) if started_as_fleet() else None
    for name in (ALONE[first],) if first in ALONE else COMMAND_MODULES:
        importlib.import_module(f"fleet.cli.{name}")


_register()


def main(argv: list[str] | None = None) -> int:
    try:
        rc = app(args=argv, standalone_mode=False)
    except FleetError as exc:
        print(f"error: {exc}", file=sys.stderr)
        for line in exc.lines():
            print(line, file=sys.stderr)  # a refusal: what was understood, the unread spans marked
        return exc.exit_code
    except _ABORT:
        print("aborted", file=sys.stderr)
        return 130
    except _CLICK_ERRORS as exc:
        exc.show()  # type: ignore[attr-defined]
        return int(exc.exit_code)  # type: ignore[attr-defined]
    except OSError as exc:  # an output path that cannot be written (missing parent, a file, no permission)
        where = f"{exc.filename}: " if exc.filename else ""
        why = "exists and is not a directory" if isinstance(exc, FileExistsError) else exc.strerror or str(exc)
        print(f"error: {where}{why}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    return rc if isinstance(rc, int) else 0


def run() -> None:
    sys.exit(main())
