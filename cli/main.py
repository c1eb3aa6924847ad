"""The ``marketsoccer`` command line.

    marketsoccer teams                      the registered teams
    marketsoccer match chaser idle          one game between two scripted teams
"""

from __future__ import annotations

import json

import typer
from rich.console import Console
from rich.table import Table

app = typer.Typer(help="Market-driven robot soccer: SoccerBots five-a-side on a PettingZoo field.",
                  no_args_is_help=True, add_completion=False)
console = Console()


def fail(message: str) -> None:
    """One clear line on stderr, exit code 2: no traceback for bad input."""
    Console(stderr=True).print(f"[bold red]error:[/] {message}")
    raise typer.Exit(2)


@app.command()
def teams() -> None:
    """List the registered teams, with a line on each."""
    from soccer_env import list_teams

    table = Table("team", "what it does", title="registered teams")
    for name, description in list_teams().items():
        table.add_row(name, description)
    console.print(table)


@app.command()
def match(
    home: str = typer.Argument(..., help="Home team: a registered name (see `marketsoccer teams`)."),
    away: str = typer.Argument(..., help="Away team: a registered name."),
    seed: int = typer.Option(0, help="Seed of the game: the same seed replays the same game."),
    minutes: float = typer.Option(10.0, min=0.05, help="Game length in simulated minutes (SoccerBots: 10)."),
    home_side: str = typer.Option("west", help="The end the home team defends: west or east."),
    as_json: bool = typer.Option(False, "--json", help="Print the result as one JSON object."),
) -> None:
    """Play one game between two scripted teams and print the score."""
    from soccer_env import FieldConfig, play_match

    steps = max(1, round(minutes * 60 / FieldConfig().dt))
    try:
        result = play_match(home, away, seed=seed, max_cycles=steps, home_side=home_side)
    except ValueError as err:
        fail(str(err))
    if as_json:
        print(json.dumps(result.to_dict()))
        return
    table = Table(title=f"{home} v {away}: {minutes:g} min, seed {seed}, {home} defends {home_side}")
    for col in ("team", "goals", "kicks"):
        table.add_column(col, justify="right" if col != "team" else "left")
    table.add_row(home, str(result.score[0]), str(result.kicks[0]))
    table.add_row(away, str(result.score[1]), str(result.kicks[1]))
    console.print(table)
    console.print(f"outcome for {home}: [bold]{result.outcome}[/]  "
                  f"(shot-clock resets {result.shot_clock_resets}, stalled-ball resets {result.stalled_resets})")


if __name__ == "__main__":
    app()
