"""The machinery that composes the packages: many games at once (in processes or on Ray), series
and tournaments, their statistics, and the tuning of a team's gains by a genetic algorithm
(experiments.tune). It knows teams only by their registered names."""

from experiments.runner import GameSpec, RunReport, kwargs_of, play_game, run_games, series_specs
from experiments.stats import Summary, permutation_test, summarise
from experiments.tournament import Record, Standings, round_robin
from experiments.tune import TuneConfig

__all__ = [
    "GameSpec",
    "Record",
    "RunReport",
    "Standings",
    "Summary",
    "TuneConfig",
    "kwargs_of",
    "permutation_test",
    "play_game",
    "round_robin",
    "run_games",
    "series_specs",
    "summarise",
]
