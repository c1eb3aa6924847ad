"""Training throughput: field steps per second with the Q(lambda) learner in the loop.

    SDL_VIDEODRIVER=dummy .venv/bin/python benchmarks/training_throughput.py [--minutes 2]

In one run, on one core: a MarketQL training game (marketql.train.play_training_game: the
coordinator, four agents learning one table), the same coordinator driven by random roles (no
learner), and the bare field with the training opponent against itself (the baseline). Each is
played once untimed first, so numba's compiling is not counted. The last line is JSON.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

import soccer_env

import market
from marketql.train import TrainConfig, agents_for, play_training_game


def training(config: TrainConfig) -> float:
    weights = np.zeros_like(agents_for(config, None, 0, 0, 0)[0].weights)
    play_training_game(config, 0, weights, 0, 0)  # compiles the kernels; the next game is timed
    record = play_training_game(config, 0, weights, 1, 0)["record"]
    return config.steps / record["seconds"]


def random_roles(config: TrainConfig) -> float:
    def game(seed: int) -> float:
        env = market.parallel_env(**config.env_kwargs(0))
        env.reset(seed=seed)
        rng = np.random.default_rng(seed)
        start = time.perf_counter()
        while env.agents:
            env.step(dict(zip(env.agents, rng.integers(0, 4, 4).tolist())))
        return config.steps / (time.perf_counter() - start)

    game(0)
    return game(1)


def bare_field(config: TrainConfig) -> float:
    opponent = config.opponent_list[0]

    def game(seed: int) -> float:
        env = soccer_env.parallel_env(opponent=opponent, max_cycles=config.steps)
        env.reset(seed=seed)
        team = soccer_env.make_team(opponent)
        team.reset(env.field_config, env.home_rng)
        start = time.perf_counter()
        while env.agents:
            env.step(dict(zip(env.agents, team.act(env.view()))))
        return config.steps / (time.perf_counter() - start)

    game(0)
    return game(1)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--minutes", type=float, default=2.0, help="length of each timed game")
    p.add_argument("--tiling", default=TrainConfig.tiling)
    p.add_argument("--algorithm", default=TrainConfig.algorithm)
    p.add_argument("--decision-interval", type=int, default=TrainConfig.decision_interval)
    args = p.parse_args()
    config = TrainConfig(
        minutes=args.minutes,
        tiling=args.tiling,
        algorithm=args.algorithm,
        decision_interval=args.decision_interval,
        games=2,
    )
    learn = training(config)
    roles = random_roles(config)
    field = bare_field(config)
    opponent = config.opponent_list[0]
    print(f"training game (learner in the loop)   {learn:7.0f} steps/s")
    print(f"coordinator, random roles             {roles:7.0f} steps/s")
    print(f"bare field, {opponent} v {opponent}              {field:7.0f} steps/s")
    print(f"training / bare field                 {learn / field:7.2f}")
    print(
        json.dumps(
            {
                "training_steps_per_s": round(learn),
                "coordinator_steps_per_s": round(roles),
                "field_steps_per_s": round(field),
                "ratio_training_to_field": round(learn / field, 3),
                "tiling": args.tiling,
                "algorithm": args.algorithm,
                "decision_interval": args.decision_interval,
            }
        )
    )


if __name__ == "__main__":
    main()
