"""Field throughput: the raw field (floor), a scripted game with every observation, random agents.

    python benchmarks/env_throughput.py [--steps 12000] [--home chaser] [--away chaser] [--physics soccerbots]

Prints steps per second for each, then one JSON line. The bar (issue 2): env_steps_per_s >= 3,000
on one core; the aim is 10,000.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

import soccer_env
from soccer_env import FieldConfig, make_team
from soccer_env.engines import make_field


def raw_field(steps: int, config: FieldConfig) -> float:
    """The floor: the field's physics and rules alone, from precomputed random commands; no
    teams, observations, rewards or infos."""
    f = make_field(config)
    f.reset(np.random.default_rng(0))
    rng = np.random.default_rng(1)
    n = 2 * config.n_players
    headings = rng.uniform(-np.pi, np.pi, (steps, n))
    speeds = rng.random((steps, n))
    kicks = rng.random((steps, n)) < 0.5
    t = time.perf_counter()
    for k in range(steps):
        f.step(headings[k], speeds[k], kicks[k])
    return steps / (time.perf_counter() - t)


def scripted_game(steps: int, home: str, away: str, config: FieldConfig) -> tuple[float, tuple]:
    """A game through the env: ``away`` inside it, ``home`` driving the five agents from
    ``env.view()``, observations, rewards and infos computed for every step."""
    env = soccer_env.parallel_env(opponent=away, max_cycles=steps, field_config=config)
    team = make_team(home)
    env.reset(seed=0)
    team.reset(env.field_config, np.random.default_rng(0))
    agents = env.possible_agents
    t = time.perf_counter()
    while env.agents:
        motor = team.act(env.view("blue"))
        _, _, _, _, infos = env.step(dict(zip(agents, motor)))
    rate = steps / (time.perf_counter() - t)
    return rate, infos["blue_0"]["score"]


def random_agents(steps: int, away: str, config: FieldConfig) -> float:
    env = soccer_env.parallel_env(opponent=away, max_cycles=steps, field_config=config)
    env.reset(seed=0)
    for a in env.possible_agents:
        env.action_space(a).seed(0)
    t = time.perf_counter()
    while env.agents:
        env.step({a: env.action_space(a).sample() for a in env.agents})
    return steps / (time.perf_counter() - t)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=12_000)
    p.add_argument("--home", default="chaser")
    p.add_argument("--away", default="chaser")
    p.add_argument("--physics", default="soccerbots", choices=["soccerbots", "rigid"])
    args = p.parse_args()
    config = FieldConfig(physics=args.physics)
    raw = raw_field(args.steps, config)
    game, score = scripted_game(args.steps, args.home, args.away, config)
    loop = random_agents(args.steps, args.away, config)
    print(f"physics={args.physics}")
    print(f"raw field (floor)             {raw:9.0f} steps/s")
    print(f"env, {args.home} v {args.away} game     {game:9.0f} steps/s  (score {score})")
    print(f"env, random agents v {args.away} {loop:9.0f} steps/s")
    print(f"env / raw                     {game / raw:9.2f}")
    print(
        json.dumps(
            {
                "physics": args.physics,
                "steps": args.steps,
                "home": args.home,
                "away": args.away,
                "raw_steps_per_s": round(raw),
                "env_steps_per_s": round(game),
                "agent_loop_steps_per_s": round(loop),
                "ratio_env_to_raw": round(game / raw, 3),
            }
        )
    )


if __name__ == "__main__":
    main()
