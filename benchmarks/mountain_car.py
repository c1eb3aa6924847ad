"""The Mountain Car yardstick: our learner on Sutton and Barto's features, beside their reference numbers.

gymnasium MountainCar-v0 with its 200-step limit lifted; 8 tilings of 8 x 8 tiles over (position,
velocity), alpha = 0.5 / 8 (and 1.2 / 8 for one Sarsa(0.9)), gamma = 1, epsilon = 0 (so Watkins's Q(lambda) is Sarsa(lambda)),
replacing traces. Steps per episode are averaged over seeds; "at episode k" is the mean of episodes
k-9..k. The last line is one JSON object.

    .venv/bin/python benchmarks/mountain_car.py [--seeds 10] [--episodes 500]
"""

from __future__ import annotations

import argparse
import json
import time

import gymnasium as gym
import numpy as np

from learners import QLambdaAgent, QLambdaConfig, TileCoder, TileCoderConfig, TilingGroup

FEATURES = TileCoderConfig(
    n_inputs=2,
    groups=(
        TilingGroup(
            variables=(0, 1), tile_widths=(1.7 / 8, 0.14 / 8), low=(-1.2, -0.07), high=(0.5, 0.07), tilings=8
        ),
    ),
)
LEARNERS = {  # name: (algorithm, lambda, alpha before division by the 8 tilings)
    "Sarsa(0)": ("watkins", 0.0, 0.5),
    "Sarsa(0.9)": ("watkins", 0.9, 0.5),
    "Sarsa(0.9)@1.2": ("watkins", 0.9, 1.2),  # nearer the best step size for lambda = 0.9
    "Peng(0.9)": ("peng", 0.9, 0.5),
}
REFERENCE = {
    "Sarsa(0)": {"at_100": 150, "at_500": 117.5},
    "Sarsa(0.9)": {"first_50": 225},  # Sutton and Barto: about 200-250 over the first 50
    "Sarsa(0.9)@1.2": {"first_50": 225},
}


def curve(algorithm: str, lambda_: float, alpha: float, episodes: int, seed: int) -> np.ndarray:
    env = gym.make("MountainCar-v0").unwrapped
    config = QLambdaConfig(algorithm=algorithm, alpha=alpha, gamma=1.0, lambda_=lambda_, epsilon=0.0)
    agent = QLambdaAgent(TileCoder(FEATURES), 3, config, rng=seed)
    steps = np.zeros(episodes)
    for episode in range(episodes):
        obs, _ = env.reset(seed=seed * 10_000 + episode)
        action = agent.begin_episode(obs)
        while action is not None:
            obs, reward, terminated, _, _ = env.step(action)
            action = agent.step(reward, obs, terminated)
            steps[episode] += 1
    return steps


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--episodes", type=int, default=500)
    args = parser.parse_args()
    if args.episodes < 100:
        parser.error(
            f"--episodes: expected at least 100 (the figures include episode 100), got {args.episodes}"
        )
    start = time.perf_counter()
    curves = {
        name: np.mean([curve(*learner, args.episodes, s) for s in range(args.seeds)], axis=0)
        for name, learner in LEARNERS.items()
    }
    figures = {
        name: {"first_50": c[:50].mean(), "at_100": c[90:100].mean(), f"at_{args.episodes}": c[-10:].mean()}
        for name, c in curves.items()
    }
    print(
        f"Mountain Car, steps per episode, mean of {args.seeds} seeds ({time.perf_counter() - start:.0f} s)"
    )
    block = max(args.episodes // 10, 1)
    print("episodes   " + "".join(f"{name:>15s}" for name in curves))
    for k in range(0, args.episodes, block):
        print(
            f"{k + 1:4d}-{k + block:<5d}"
            + "".join(f"{c[k : k + block].mean():15.1f}" for c in curves.values())
        )
    print(f"{'learner':15s} {'figure':10s} {'ours':>8s} {'reference':>10s} {'ratio':>6s}")
    ratios = {}
    for name, figs in figures.items():
        for key, value in figs.items():
            ref = REFERENCE.get(name, {}).get(key)
            if ref:
                ratios[f"{name} {key}"] = round(value / ref, 3)
            print(
                f"{name:15s} {key:10s} {value:8.1f} {ref or '':>10} " + (f"{value / ref:6.2f}" if ref else "")
            )
    print(
        "reference (Sutton and Barto): Sarsa(0) about 150 at 100 and 115-120 at 500 episodes; "
        "Sarsa(0.9) about 200-250 over its first 50; @1.2 is alpha = 1.2/8 instead of 0.5/8"
    )
    print(
        json.dumps(
            {
                "steps_per_episode": {n: {k: round(v, 1) for k, v in f.items()} for n, f in figures.items()},
                "ratio_to_reference": ratios,
                "seeds": args.seeds,
                "episodes": args.episodes,
            }
        )
    )


if __name__ == "__main__":
    main()
