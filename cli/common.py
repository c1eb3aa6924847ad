"""What the commands share: one-line errors, teams from the command line, output checks, the field,
and series of games with a progress bar. cli/main.py and marketql/reproduce.py both build on it."""

from __future__ import annotations

import math
from contextlib import contextmanager
from pathlib import Path

import typer
from rich.console import Console
from rich.markup import escape

from soccer_env.config import PHYSICS

from experiments.runner import MAX_MINUTES

CHECKPOINT_HINT = "RUN/checkpoints/games_NNNNN.npz, written by `marketsoccer train`"


def fail(message: str) -> None:
    """One clear line on stderr, exit code 2: no traceback for bad input."""
    # escaped: keeps [video] and lists; soft wrap: one line however long, for logs and greps
    Console(stderr=True).print(f"[bold red]error:[/] {escape(message)}", soft_wrap=True)
    raise typer.Exit(2)


def warn(message: str) -> None:
    Console(stderr=True).print(f"[yellow]warning:[/] {escape(message)}", soft_wrap=True)


def check_minutes(minutes: float) -> float:
    """Typer callback: a game length in (0, MAX_MINUTES] simulated minutes, finite."""
    if not (math.isfinite(minutes) and 0.05 <= minutes <= MAX_MINUTES):
        raise typer.BadParameter(f"expected simulated minutes in [0.05, {MAX_MINUTES:g}], got {minutes}")
    return minutes


def minutes_option(default: float, help: str):
    return typer.Option(default, callback=check_minutes, help=help)


def seed_option(help: str):
    return typer.Option(0, min=0, help=help)


def physics_option():
    return typer.Option(
        "soccerbots",
        help=f"The field's physics: {' or '.join(PHYSICS)} "
        "(SoccerBots' rules, or rigid bodies with momentum).",
    )


def field_config(physics: str):
    """The FieldConfig of a command's ``--physics``."""
    from soccer_env import FieldConfig

    try:
        return FieldConfig(physics=physics)
    except ValueError as err:
        fail(f"--physics: {err}")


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
            f"team marketql needs a trained checkpoint: pass --checkpoint {CHECKPOINT_HINT}, "
            f"or name the team marketql:PATH"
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


def check_output(path: Path, option: str, folder: bool = False) -> None:
    """Fail before any game, in one line, if ``path`` cannot be written (see runner.check_writable)."""
    from experiments.runner import check_writable

    try:
        check_writable(path, option, folder=folder)
    except ValueError as err:
        fail(str(err))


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


def play_series(specs, workers: int, results: Path | None, ray_address: str | None, label: str):
    """Run games with a progress bar showing the running W-T-L; one clear line per failed game and
    per line of the results file that could not be read."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeRemainingColumn

    from experiments.runner import run_games

    tally = {"W": 0, "T": 0, "L": 0}
    with progress_bar(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("W-T-L {task.fields[record]}"),
        TimeRemainingColumn(),
    ) as progress:
        task = progress.add_task(label, total=len(specs), record="0-0-0")

        def on_result(spec, result):
            tally[result.outcome] += 1
            progress.update(task, advance=1, record=f"{tally['W']}-{tally['T']}-{tally['L']}")

        try:
            report = run_games(
                specs, workers=workers, results_path=results, ray_address=ray_address, on_result=on_result
            )
        except (ValueError, RuntimeError, OSError) as err:  # OSError: a result could not be saved
            fail(str(err))
        progress.update(task, completed=len(specs))
    for line in report.skipped:
        warn(line)
    for key, error in report.failed.items():
        Console(stderr=True).print(f"[yellow]game {escape(key)} failed after retries:[/] {escape(error)}")
    return report
