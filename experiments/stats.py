"""The paper's table for a series of games, with honest uncertainty.

``summarise`` gives W, T, L, goals for and against and the mean goal difference with a 95%
Student-t confidence interval; ``permutation_test`` compares two series of goal differences
(is team A's margin wider than team B's?) without assuming normality.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from soccer_env.match import MatchResult


def _t_central(t: float, df: int) -> float:
    """P(|T| < t) for Student's t with integer ``df``: the finite series of Abramowitz and Stegun
    26.7.3 and 26.7.4, exact up to rounding."""
    theta = math.atan(t / math.sqrt(df))
    c2 = math.cos(theta) ** 2
    if df % 2:  # odd
        term, total = 1.0, 0.0
        if df > 1:
            term = math.cos(theta)
            total = term
            for k in range(3, df - 1, 2):
                term *= c2 * (k - 1) / k
                total += term
        return 2 / math.pi * (theta + math.sin(theta) * total) if df > 1 else 2 * theta / math.pi
    term = total = 1.0
    for k in range(2, df - 1, 2):
        term *= c2 * (k - 1) / k
        total += term
    return math.sin(theta) * total


def t_quantile(p: float, df: int) -> float:
    """Student-t quantile for integer ``df``, by bisection on the exact CDF (spares a SciPy
    dependency for one number)."""
    if df < 1 or not 0.5 < p < 1:
        raise ValueError(f"t_quantile needs df >= 1 and 0.5 < p < 1, got df={df}, p={p}")
    target = 2 * p - 1
    lo, hi = 0.0, 1.0
    while _t_central(hi, df) < target:
        hi *= 2
    for _ in range(100):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if _t_central(mid, df) < target else (lo, mid)
    return (lo + hi) / 2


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
    """Mean and its Student-t confidence interval."""
    x = np.asarray(values, dtype=float)
    if x.size == 0:
        raise ValueError("no values to summarise")
    mean = float(x.mean())
    if x.size == 1:
        return mean, (-math.inf, math.inf)
    half = t_quantile(0.5 + level / 2, x.size - 1) * float(x.std(ddof=1)) / math.sqrt(x.size)
    return mean, (mean - half, mean + half)


def summarise(results: list[MatchResult]) -> Summary:
    """The paper's Table 1 row for the home team of ``results``."""
    diffs = [r.goal_difference for r in results]
    mean, ci = mean_ci(diffs)
    return Summary(
        games=len(results),
        wins=sum(d > 0 for d in diffs),
        ties=sum(d == 0 for d in diffs),
        losses=sum(d < 0 for d in diffs),
        goals_for=sum(r.score[0] for r in results),
        goals_against=sum(r.score[1] for r in results),
        mean_goal_difference=mean,
        ci95=ci,
    )


def permutation_test(a, b, resamples: int = 20_000, seed: int = 0) -> float:
    """One-sided p-value that the mean of ``a`` exceeds the mean of ``b`` by chance alone:
    the share of random relabellings of the pooled values whose difference of means is at least
    the observed one."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    pooled = np.concatenate([a, b])
    observed = a.mean() - b.mean()
    rng = np.random.default_rng(seed)
    perms = rng.permuted(np.tile(pooled, (resamples, 1)), axis=1)
    diffs = perms[:, : a.size].mean(axis=1) - perms[:, a.size :].mean(axis=1)
    return float((np.sum(diffs >= observed - 1e-12) + 1) / (resamples + 1))
