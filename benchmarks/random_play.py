"""How sparse the full game's reward is: a blue team of uniformly random actions plays whole
ten-minute games (SoccerBots' 12,001 steps) against scripted teams. docs/env.md, "Where to start".

    python benchmarks/random_play.py [--games 3] [--minutes 10]

Last line: JSON with, per opponent, the (blue, red) score of each game (seeds 0, 1, ...).
"""

from __future__ import annotations

import argparse
import json

import numpy as np

import soccer_env


def random_game(opponent: str, seed: int, minutes: float) -> tuple[int, int]:
    env = soccer_env.parallel_env(opponent=opponent, max_cycles=soccer_env.FieldConfig().cycles(minutes) + 1)
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    low, high = env.action_space("blue_0").low, env.action_space("blue_0").high
    while env.agents:
        _, _, _, _, infos = env.step({a: rng.uniform(low, high).astype(np.float32) for a in env.agents})
    score = infos["blue_0"]["score"]
    return score["blue"], score["red"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--games", type=int, default=3)
    parser.add_argument(
        "--minutes", type=float, default=10.0, help="game length (10: SoccerBots' 12,001 steps)"
    )
    args = parser.parse_args()
    scores = {
        opp: [random_game(opp, seed, args.minutes) for seed in range(args.games)]
        for opp in ("idle", "chaser", "riy")
    }
    for opp, games in scores.items():
        print(f"random vs {opp}: {games}")
    print(json.dumps(scores))


if __name__ == "__main__":
    main()
