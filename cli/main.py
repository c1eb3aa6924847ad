"""The ``marketsoccer`` command line.

    marketsoccer teams                          the registered teams (--tag classic: the league)
    marketsoccer match chaser idle              one game between two teams
    marketsoccer eval --opponent riy            the paper's table: 30 games from both ends
    marketsoccer tournament --league classic    a round robin with standings and head-to-head
    marketsoccer train                          train MarketQL on several seeds, with its learning curves
    marketsoccer tune --team riy                tune a team's gains with a genetic algorithm (DEAP)
    marketsoccer reproduce                      the paper's experiment end to end, into docs/results.md
    marketsoccer watch market riy --record g.gif  a game on screen, or recorded headless
    marketsoccer compile                        compile every kernel ahead (the first game waits less)

A team is a registered name, or marketql:PATH for a trained MarketQL checkpoint; every command that
plays games takes --physics soccerbots|rigid. What each does on a fault: docs/training.md.
"""

from __future__ import annotations

import typer

from cli import games, training, tuning
from cli.common import Commands
from cli.compile import compile_kernels

app = typer.Typer(
    cls=Commands,
    help="Market-driven robot soccer: SoccerBots five-a-side on a PettingZoo field.",
    no_args_is_help=True,
    add_completion=False,
)
app.command()(games.teams)
app.command()(games.match)
app.command(name="eval")(games.evaluate)
app.command()(games.tournament)
app.command()(games.watch)
app.command()(training.train)
app.command()(training.reproduce)
app.command()(tuning.tune)
app.command(name="compile")(compile_kernels)


if __name__ == "__main__":
    app()
