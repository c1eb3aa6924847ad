"""The paper's table for a series of games, with honest uncertainty (scipy's statistics).

``summarise`` gives W, T, L, goals for and against and the mean goal difference with a 95%
Student-t confidence interval; ``Tally`` adds games one at a time, for series streamed game by
game; ``permutation_test`` compares two series of goal differences (is team A's margin wider than
team B's?) without assuming normality; ``difference_ci`` is Welch's interval on the difference.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
from scipy import stats

from soccer_env.match import MatchResult


@dataclass(frozen=True)
class Summary:
    """A series of games from one team's point of view."""

    games: int
    wins: int
    ties: int
    losses: int
    goals_for: int
    goals_against: int
    mean_goal_difference: float
    ci95: tuple[float, float]
    """95% confidence interval on the mean goal difference (Student t over the games)."""

    @property
    def record(self) -> str:
        return f"{self.wins}-{self.ties}-{self.losses}"

    def to_dict(self) -> dict:
        return asdict(self)


def mean_ci(values, level: float = 0.95) -> tuple[float, tuple[float, float]]:
    """Mean and its Student-t confidence interval (infinite for a single value)."""
    x = np.asarray(values, dtype=float)
    if x.size == 0:
        raise ValueError("no values to summarise")
    return _ci(float(x.mean()), float(x.var(ddof=1)) if x.size > 1 else 0.0, x.size, level)


def _ci(mean: float, variance: float, n: int, level: float) -> tuple[float, tuple[float, float]]:
    if n < 2:
        return mean, (-math.inf, math.inf)
    half = float(stats.t.ppf(0.5 + level / 2, n - 1)) * math.sqrt(variance / n)
    return mean, (mean - half, mean + half)


class Tally:
    """A series' summary kept game by game, so a series of any length holds a few numbers, not its
    games. Goal differences are whole numbers: their sum and sum of squares are kept exactly, so
    the summary is the same whatever order the games finish in."""

    def __init__(self) -> None:
        self.games = self.wins = self.ties = self.losses = self.goals_for = self.goals_against = 0
        self._sum = self._squares = 0

    def add(self, result: MatchResult) -> None:
        d = int(result.goal_difference)
        self.games += 1
        self.wins += d > 0
        self.ties += d == 0
        self.losses += d < 0
        self.goals_for += result.score[0]
        self.goals_against += result.score[1]
        self._sum += d
        self._squares += d * d

    def summary(self) -> Summary:
        if not self.games:
            raise ValueError("no game to summarise")
        n = self.games
        variance = (n * self._squares - self._sum**2) / (n * (n - 1)) if n > 1 else 0.0
        mean, ci = _ci(self._sum / n, variance, n, 0.95)
        return Summary(
            self.games, self.wins, self.ties, self.losses, self.goals_for, self.goals_against, mean, ci
        )


def summarise(results: list[MatchResult]) -> Summary:
    """The paper's Table 1 row for the home team of ``results``."""
    tally = Tally()
    for result in results:
        tally.add(result)
    return tally.summary()


def permutation_test(a, b, resamples: int = 20_000, seed: int = 0) -> float:
    """One-sided p-value that the mean of ``a`` exceeds the mean of ``b`` by chance alone
    (scipy.stats.permutation_test over relabellings of the pooled values)."""
    result = stats.permutation_test(
        (np.asarray(a, dtype=float), np.asarray(b, dtype=float)),
        lambda x, y: np.mean(x) - np.mean(y),
        permutation_type="independent",
        alternative="greater",
        n_resamples=resamples,
        random_state=seed,
    )
    return float(result.pvalue)


def difference_ci(a, b, level: float = 0.95) -> tuple[float, tuple[float, float]]:
    """mean(a) - mean(b) with Welch's confidence interval."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    diff = float(a.mean() - b.mean())
    if min(a.size, b.size) < 2:
        return diff, (-math.inf, math.inf)
    va, vb = a.var(ddof=1) / a.size, b.var(ddof=1) / b.size
    if va + vb == 0:
        return diff, (diff, diff)
    df = (va + vb) ** 2 / (va**2 / (a.size - 1) + vb**2 / (b.size - 1))
    half = float(stats.t.ppf(0.5 + level / 2, df)) * math.sqrt(va + vb)
    return diff, (diff - half, diff + half)


__all__ = ["Summary", "Tally", "difference_ci", "mean_ci", "permutation_test", "summarise"]
