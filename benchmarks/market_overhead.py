"""Market decision overhead per step, and MarketCoordinator steps/s against the bare field.

    SDL_VIDEODRIVER=dummy .venv/bin/python benchmarks/market_overhead.py [--steps 3000]

- market_us: microseconds per step for MarketTeam.act (costs, broadcasts, five role decisions,
  the auction and the plays), measured inside a game against chaser;
- field_steps_per_s: SoccerEnv with two scripted teams (chaser inside, chaser driving blue);
- coordinator_steps_per_s: MarketCoordinator against chaser with random role actions;
- ratio: the coordinator's time per step over the field's (the bar: at most 1.5).
The last line is JSON. Best of three runs each, as the machine is shared.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from soccer_env import SoccerEnv
from soccer_env.teams import make_team

import market


def field_step_s(steps: int) -> float:
    env = SoccerEnv(opponent="chaser", max_cycles=steps)
    env.reset(seed=0)
    blue = make_team("chaser")
    blue.reset(env.field_config, np.random.default_rng(0))
    start = time.perf_counter()
    for _ in range(steps):
        m = blue.act(env.view())
        env.step({f"blue_{k}": m[k] for k in range(5)})
    return (time.perf_counter() - start) / steps


def coordinator_step_s(steps: int) -> float:
    env = market.parallel_env(opponent="chaser", max_cycles=steps)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    actions = rng.integers(0, 4, size=(steps, 4)).tolist()
    start = time.perf_counter()
    for row in actions:
        env.step(dict(zip(env.possible_agents, row)))
    return (time.perf_counter() - start) / steps


def market_step_s(steps: int) -> float:
    env = SoccerEnv(opponent="chaser", max_cycles=steps)
    env.reset(seed=0)
    team = market.MarketTeam()
    team.reset(env.field_config, np.random.default_rng(0))
    spent = 0.0
    for _ in range(steps):
        view = env.view()
        start = time.perf_counter()
        m = team.act(view)
        spent += time.perf_counter() - start
        env.step({f"blue_{k}": m[k] for k in range(5)})
    return spent / steps


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=3000)
    args = ap.parse_args()
    market_step_s(200), coordinator_step_s(200)  # compile the numba kernels first
    field = min(field_step_s(args.steps) for _ in range(3))
    coordinator = min(coordinator_step_s(args.steps) for _ in range(3))
    decision = min(market_step_s(args.steps) for _ in range(3))
    out = {
        "market_us": round(decision * 1e6, 1),
        "field_steps_per_s": round(1 / field),
        "coordinator_steps_per_s": round(1 / coordinator),
        "ratio": round(coordinator / field, 3),
        "bar": 1.5,
        "within_bar": coordinator / field <= 1.5,
    }
    print(
        f"market decision {out['market_us']} us/step; field {out['field_steps_per_s']} steps/s; "
        f"coordinator {out['coordinator_steps_per_s']} steps/s; ratio {out['ratio']} (bar 1.5)"
    )
    print(json.dumps(out))


if __name__ == "__main__":
    main()
