"""Decisions plus updates per second of Q(lambda) for the paper's state, against a dictionary tile coder.

The shape: 33 variables in the paper's layout, 4 actions, lambda = 0.9, gamma = 0.99, epsilon = 0.01,
the "fine" preset (161 active features), episodes of 200 decisions along a random walk of states.
Each of our configurations is timed after a warm-up (numba compiles on first use). The baseline, in
the same run, codes the same tilings with a Python dict of tile coordinates in the style of Sutton's
reference tile coder (his IHT) and keeps its traces in a dict, as reference Q(lambda) code does.
The last line is one JSON object.

    .venv/bin/python benchmarks/learner_throughput.py [--decisions 40000]
"""

from __future__ import annotations

import argparse
import json
import math
import time

import numpy as np

from learners import QLambdaAgent, QLambdaConfig, StateLayout, TileCoder, paper_tiling
from learners.kernels import NUMBA

BAR = 20_000
EPISODE = 200
CONFIG = dict(lambda_=0.9, gamma=0.99, epsilon=0.01, alpha=0.125)


def random_walk(n: int, seed: int = 0) -> np.ndarray:
    """States of the paper's layout drifting by about 2% of each variable's range per decision,
    reflected at the range's ends."""
    layout, rng = StateLayout(), np.random.default_rng(seed)
    low, high = np.zeros(33), np.zeros(33)
    high[list(layout.distances)] = layout.max_distance
    low[list(layout.angles)], high[list(layout.angles)] = -np.pi, np.pi
    high[list(layout.costs)] = layout.max_cost
    high[list(layout.categories)] = layout.n_categories - 1
    walk = rng.uniform(0.0, 1.0, 33) + np.cumsum(rng.normal(0.0, 0.02, (n, 33)), axis=0)
    x = low + (high - low) * np.abs(walk % 2.0 - 1.0)  # a triangle wave folds the walk back into range
    x[:, list(layout.categories)] = np.round(x[:, list(layout.categories)])
    return x


def run_ours(agent: QLambdaAgent, states: np.ndarray, rewards: np.ndarray) -> float:
    start = time.perf_counter()
    for i, x in enumerate(states):
        if i % EPISODE == 0:
            agent.begin_episode(x)
        else:
            agent.step(rewards[i], x, terminated=i % EPISODE == EPISODE - 1)
    return len(states) / (time.perf_counter() - start)


class DictTileCoder:
    """Sutton-style tile coding: each tile's integer coordinates are looked up in a dict of indices."""

    def __init__(self, config):
        self.groups, self.index = config.groups, {}

    def tiles(self, x):
        out = []
        for g_id, g in enumerate(self.groups):
            for t in range(g.tilings):
                coords = [g_id, t]
                for i, (v, w, lo, hi, wrap) in enumerate(
                    zip(g.variables, g.tile_widths, g.low, g.high, g.wrap)
                ):
                    n = (
                        round((hi - lo) / w)
                        if wrap
                        else math.ceil((hi - lo) / w + (g.tilings - 1) / g.tilings)
                    )
                    q = math.floor((x[v] - lo) / w + (t * (2 * i + 1) / g.tilings) % 1.0)
                    coords.append(q % n if wrap else min(max(q, 0), n - 1))
                out.append(self.index.setdefault(tuple(coords), len(self.index)))
        return out


class DictWatkins:
    """Watkins's Q(lambda) as reference code writes it: a list of weights per action, traces in a dict."""

    def __init__(self, coder, n_actions, rng, alpha, gamma, lambda_, epsilon):
        self.coder, self.n_actions, self.rng = coder, n_actions, rng
        self.alpha, self.gamma, self.lambda_, self.epsilon = alpha, gamma, lambda_, epsilon
        self.w = [[0.0] * n_actions for _ in range(200_000)]

    def _q(self, tiles):
        return [sum(self.w[i][a] for i in tiles) for a in range(self.n_actions)]

    def _choose(self, q):
        if self.rng.random() < self.epsilon:
            return int(self.rng.integers(self.n_actions))
        return max(range(self.n_actions), key=q.__getitem__)

    def begin_episode(self, x):
        self.e, self.tiles = {}, self.coder.tiles(x)
        self.action = self._choose(self._q(self.tiles))

    def step(self, reward, x, terminated):
        a, tiles = self.action, self.tiles
        delta = reward - self._q(tiles)[a]
        for i in tiles:
            for b in range(self.n_actions):
                self.e.pop((i, b), None)
            self.e[(i, a)] = 1.0
        if not terminated:
            self.tiles = self.coder.tiles(x)
            q = self._q(self.tiles)
            self.action = self._choose(q)
            delta += self.gamma * max(q)
        step = self.alpha / len(tiles) * delta
        for (i, b), z in self.e.items():
            self.w[i][b] += step * z
        if terminated or q[self.action] < max(q):
            self.e = {}
        else:
            self.e = {
                k: z * self.gamma * self.lambda_
                for k, z in self.e.items()
                if z * self.gamma * self.lambda_ >= 0.01
            }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--decisions", type=int, default=40_000)
    args = parser.parse_args()
    states = random_walk(args.decisions)
    rewards = np.random.default_rng(1).normal(size=args.decisions)
    backends = ["numba", "numpy"] if NUMBA is not None else ["numpy"]

    baseline_n = max(args.decisions // 20, 2 * EPISODE)
    baseline = DictWatkins(DictTileCoder(paper_tiling("fine")), 4, np.random.default_rng(0), **CONFIG)
    start = time.perf_counter()
    run_ours(baseline, states[:baseline_n], rewards)
    base_rate = baseline_n / (time.perf_counter() - start)

    rates = {}
    for backend in backends:
        for algorithm in ("watkins", "peng"):
            config = QLambdaConfig(algorithm=algorithm, **CONFIG)
            agent = QLambdaAgent(
                TileCoder(paper_tiling("fine"), backend=backend), 4, config, rng=0, backend=backend
            )
            run_ours(agent, states[: 2 * EPISODE], rewards)  # warm-up: numba compiles here
            rates[(backend, algorithm)] = run_ours(agent, states, rewards)

    coder = TileCoder(paper_tiling("fine"))
    print(
        f"paper's state, fine preset: {coder.n_active} active of {coder.n_features} features x 4 actions, "
        f"lambda 0.9, {args.decisions} decisions (baseline {baseline_n})"
    )
    print(f"{'learner':32s} {'decisions+updates/s':>20s} {'x baseline':>11s}")
    print(f"{'baseline: dict tiles, dict traces':32s} {base_rate:20,.0f} {1.0:11.1f}")
    for (backend, algorithm), rate in rates.items():
        print(f"{algorithm + ' (' + backend + ')':32s} {rate:20,.0f} {rate / base_rate:11.1f}")
    best = backends[0]
    slowest = min(rates[(best, a)] for a in ("watkins", "peng"))
    print(f"bar {BAR:,}/s per agent on one core with {best}: {'met' if slowest >= BAR else 'NOT met'}")
    print(
        json.dumps(
            {
                "updates_per_s": round(slowest),
                "ratio_to_baseline": round(slowest / base_rate, 1),
                "backend": best,
                "baseline_updates_per_s": round(base_rate),
                "bar": BAR,
                "by_learner": {f"{a}_{b}": round(r) for (b, a), r in rates.items()},
            }
        )
    )


if __name__ == "__main__":
    main()
