"""What the commands share: one error style, checked options, teams from the command line, output
checks, the field, workers, progress bars and interruptions. Every other cli module builds on it.

Every refusal is one ``error:`` line on stderr and exit code 2, whoever finds it: our own checks
(``fail``), the options' rules (``option``) and click's own parsing (``Commands``, which would
otherwise draw a box); a Ctrl-C says what was kept and how to go on (``interruptible``), exit 130.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import typer
from rich.console import Console
from rich.markup import escape
from typer.core import TyperGroup

from configs import Rule, real, whole
from soccer_env.config import PHYSICS

from experiments.pool import worker_cap
from experiments.runner import MAX_MINUTES

CHECKPOINT_HINT = "RUN/seed_K/checkpoints/games_NNNNN.npz, written by `marketsoccer train`"
MINUTES = real(ge=0.05, le=MAX_MINUTES)
"""A game's length in simulated minutes: at least a step's worth of play, at most a day."""


def fail(message: str) -> None:
    """One clear line on stderr, exit code 2: no traceback for bad input."""
    # escaped: keeps [video] and lists; soft wrap: one line however long, for logs and greps
    Console(stderr=True).print(f"[bold red]error:[/] {escape(message)}", soft_wrap=True)
    raise typer.Exit(2)


def warn(message: str) -> None:
    Console(stderr=True).print(f"[yellow]warning:[/] {escape(message)}", soft_wrap=True)


def note(message: str) -> None:
    Console(stderr=True).print(escape(message), soft_wrap=True)


UsageError = typer.BadParameter.__mro__[1]
"""click's UsageError, whichever click typer runs on (its own, in newer typers)."""


class Commands(TyperGroup):
    """The command group, with click's own refusals (a bad number, an unknown option) in the one
    ``error:`` line every other refusal uses, instead of a box."""

    def main(self, args=None, prog_name=None, complete_var=None, standalone_mode=True, **extra):
        try:
            code = super().main(args, prog_name, complete_var, standalone_mode=False, **extra)
        except UsageError as err:
            where = f" (marketsoccer {err.ctx.info_name} --help)" if err.ctx is not None else ""
            Console(stderr=True).print(
                f"[bold red]error:[/] {escape(err.format_message())}{where}", soft_wrap=True
            )
            sys.exit(2)
        except typer.Abort:
            sys.exit(1)
        sys.exit(code if isinstance(code, int) else 0)


def option(default, help: str, rule: Rule, *names: str):
    """A typer option checked by a configs rule: a bad value is one ``error:`` line naming it."""

    def checked(param: typer.CallbackParam, value):
        if value is not None and not rule.ok(value):
            fail(f"--{param.name.replace('_', '-')}: expected {rule.expected}, got {value!r}")
        return value

    return typer.Option(default, *names, callback=checked, help=help)


def minutes_option(default: float, help: str):
    return option(default, help, MINUTES)


def count_option(default: int, help: str, low: int = 1, high: int = 10**12):
    return option(default, help, whole(ge=low, le=high))


def seed_option(help: str):
    return option(0, help, whole(ge=0, le=2**31))


def workers_option(help: str = "Games in parallel processes (the same results as serial)."):
    return option(2, help, whole(ge=1, le=4096))


def physics_option():
    return typer.Option(
        "soccerbots",
        help=f"The field's physics: {' or '.join(PHYSICS)} (SoccerBots' rules, or rigid bodies with momentum).",
    )


def field_config(physics: str):
    """The FieldConfig of a command's ``--physics``."""
    from soccer_env import FieldConfig

    try:
        return FieldConfig(physics=physics)
    except ValueError as err:
        fail(f"--physics: {err}")


def processes(workers: int) -> int:
    """The worker processes a command starts for ``--workers``, saying so when it is fewer."""
    capped, why = worker_cap(workers)
    if why:
        note(f"--workers {workers}: {why}")
    return capped


def team_entry(spec: str, checkpoint: Path | None = None) -> tuple[str, dict]:
    """A team from the command line: a registered name, or ``marketql:PATH`` (a MarketQL checkpoint);
    a bare ``marketql`` takes ``checkpoint`` (--checkpoint). Built once here, so a bad name or
    checkpoint is one clear line before any game."""
    from soccer_env import list_teams, make_team

    name, sep, path = spec.partition(":")
    kwargs = {"checkpoint": path} if sep else {}
    if name == "marketql" and checkpoint is not None and not sep:
        kwargs = {"checkpoint": str(checkpoint)}
    if name == "marketql" and not kwargs:
        fail(
            f"team marketql needs a trained checkpoint: pass --checkpoint {CHECKPOINT_HINT}, or name the team marketql:PATH"
        )
    if name not in list_teams():
        fail(f"unknown team {name!r}: expected one of {', '.join(list_teams())} (marketql as marketql:PATH)")
    try:
        make_team(name, **kwargs)
    except TypeError:
        fail(f"team {name} takes no checkpoint: {spec!r}")
    except (ValueError, FileNotFoundError) as err:
        fail(str(err))
    return name, kwargs


def check_output(path: Path, option_name: str, folder: bool = False) -> None:
    """Fail before any game, in one line, if ``path`` cannot be written (see runner.check_writable)."""
    from experiments.runner import check_writable

    try:
        check_writable(path, option_name, folder=folder)
    except ValueError as err:
        fail(str(err))


@contextmanager
def interruptible(kept: str, again: str) -> Iterator[None]:
    """A Ctrl-C in the block says what was kept (``kept``) and how to go on (``again``), exit 130."""
    try:
        yield
    except KeyboardInterrupt:
        Console(stderr=True).print(f"[yellow]interrupted:[/] {escape(kept)}; {escape(again)}", soft_wrap=True)
        raise typer.Exit(130) from None


@contextmanager
def progress_bar(*columns):
    """A progress bar on stderr that an error takes away with it (no empty bar above the error)."""
    from rich.progress import Progress

    progress = Progress(*columns, console=Console(stderr=True))
    with progress:
        try:
            yield progress
        except BaseException:
            progress.live.transient = True
            raise


@contextmanager
def stage(label: str, total: int, done: int):
    """A progress bar for one stage of a long command (``marketql.reproduce.Stage``): yields a
    function to call with the steps done so far."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeRemainingColumn

    with progress_bar(
        TextColumn(f"[bold]{escape(label)}"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn()
    ) as progress:
        task = progress.add_task(label, total=total, completed=done)
        yield lambda completed: progress.update(task, completed=completed)


def record_bar():
    """A progress bar with the running W-T-L of a series (its task's ``record`` field)."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeRemainingColumn

    return progress_bar(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("W-T-L {task.fields[record]}"),
        TimeRemainingColumn(),
    )


def report_faults(report) -> None:
    """One line per results line passed over and per game that failed every attempt."""
    for line in report.skipped:
        warn(line)
    for key, error in report.failed.items():
        warn(f"game {key} failed after retries: {error}")
