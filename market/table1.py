"""The paper's Table 1 protocol: MarketTeam plays 30 ten-minute games against an opponent.

    python -m market.table1 riy aikhomog --games 30 --workers 2

Game g uses seed g and alternates the ends (even g: market defends the west goal, odd g: the east),
so half the games are played from each end. It prints W-T-L, goals for and against, the mean goal
difference with its 95% Student-t confidence interval, and a last line of JSON.
"""

from __future__ import annotations

import argparse
import json
import math
from concurrent.futures import ProcessPoolExecutor

import numpy as np

import market  # noqa: F401  (registers "market")
from soccer_env import play_match


def _game(args: tuple[str, int, int, dict]) -> tuple[int, int]:
    opponent, seed, minutes, weights = args
    r = play_match("market", opponent, seed=seed, max_cycles=minutes * 1200,
                   home_side=("west", "east")[seed % 2], home_kwargs=weights)
    return r.score


def summary(scores: list[tuple[int, int]]) -> dict:
    """W-T-L, goals and the mean goal difference with its 95% Student-t interval."""
    from scipy.stats import t  # the test extra; only the experiment needs it

    diff = np.array([a - b for a, b in scores], dtype=float)
    n = len(diff)
    half = t.ppf(0.975, n - 1) * diff.std(ddof=1) / math.sqrt(n) if n > 1 else math.inf
    return {
        "games": n, "W": int((diff > 0).sum()), "T": int((diff == 0).sum()), "L": int((diff < 0).sum()),
        "goals_for": int(sum(a for a, _ in scores)), "goals_against": int(sum(b for _, b in scores)),
        "mean_diff": float(diff.mean()), "ci95": [float(diff.mean() - half), float(diff.mean() + half)],
    }


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("opponents", nargs="+")
    ap.add_argument("--games", type=int, default=30)
    ap.add_argument("--minutes", type=int, default=10)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--weights", type=json.loads, default={},
                    help='MarketConfig overrides as JSON, e.g. \'{"mu_3": 6.0}\'')
    args = ap.parse_args(argv)
    results = {}
    with ProcessPoolExecutor(args.workers) as pool:
        for opponent in args.opponents:
            jobs = [(opponent, g, args.minutes, args.weights) for g in range(args.games)]
            scores = list(pool.map(_game, jobs))
            s = summary(scores)
            results[opponent] = s
            print(f"market vs {opponent}: {s['W']}-{s['T']}-{s['L']}  goals {s['goals_for']}:"
                  f"{s['goals_against']}  mean difference {s['mean_diff']:+.2f}, 95% CI "
                  f"[{s['ci95'][0]:+.2f}, {s['ci95'][1]:+.2f}]  scores {scores}", flush=True)
    print(json.dumps(results))


if __name__ == "__main__":
    main()
