"""The `fleet` command line: thin typer commands over the public API (exit codes: docs/formats.md).

Each command group lives in its own module and registers itself on `app`; `main` maps FleetError
to its exit code and a one-line message, so bad input never shows a traceback.
"""

from __future__ import annotations

import sys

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

# Registration by import: each module adds its commands to `app`.
from fleet.cli import solve as _solve  # noqa: F401
from fleet.cli import demo as _demo  # noqa: F401
from fleet.cli import bench as _bench  # noqa: F401
from fleet.cli import serve as _serve  # noqa: F401
from fleet.cli import plan as _plan  # noqa: F401
from fleet.cli import bench_language as _bench_language  # noqa: F401
from fleet.cli import bench_partnr as _bench_partnr  # noqa: F401
from fleet.cli import bench_trials as _bench_trials  # noqa: F401
from fleet.cli import run as _run  # noqa: F401
from fleet.cli import robot as _robot  # noqa: F401
from fleet.cli import bench_solvers as _bench_solvers  # noqa: F401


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
