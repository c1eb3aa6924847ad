"""Which training design works? Short MarketQL runs against riy, each evaluated against both
opponents beside MarketTeam on the same games.

    SDL_VIDEODRIVER=dummy .venv/bin/python benchmarks/training_designs.py [--games 20] [--minutes 5] [--evals 32]

Designs (marketql.train.TrainConfig fields): the paper's learner (Peng's Q(lambda), no heuristic) with
every-step decisions and goals only; a decision every 10 steps; ball-progress shaping; both; both
with the paper's coarse tiling, with Watkins's Q(lambda), or with the market's role as HAQL
heuristic; Watkins's with the heuristic (the default), with and without shaping.
Evaluation games use seeds 500 on, from alternate ends. The last line is JSON.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

from soccer_env import FieldConfig

from experiments.runner import GameSpec, kwargs_of, run_games
from experiments.stats import summarise
from marketql.train import TrainConfig, train

PAPER = {"algorithm": "peng", "heuristic_weight": 0.0}  # the paper's learner: Peng's Q(lambda), no heuristic
DEFAULT_LEARNER = {"algorithm": TrainConfig.algorithm, "heuristic_weight": TrainConfig.heuristic_weight}
H = f"{TrainConfig.heuristic_weight:g}"
SHAPED = {"decision_interval": 10, "ball_progress_reward": 1.0}
DESIGNS = {
    "every step, goals only (the paper)": {**PAPER, "decision_interval": 1, "ball_progress_reward": 0.0},
    "every 10 steps, goals only": {**PAPER, "decision_interval": 10, "ball_progress_reward": 0.0},
    "every step, shaping": {**PAPER, "decision_interval": 1, "ball_progress_reward": 1.0},
    "every 10 steps, shaping": {**PAPER, **SHAPED},
    "... paper tiling": {**PAPER, **SHAPED, "tiling": "paper"},
    "... Watkins": {**PAPER, **SHAPED, "algorithm": "watkins"},
    "... market heuristic 0.1": {**PAPER, **SHAPED, "heuristic_weight": 0.1},
    "... market heuristic 1": {**PAPER, **SHAPED, "heuristic_weight": 1.0},
    f"... Watkins, market heuristic {H} (the default)": {**SHAPED, **DEFAULT_LEARNER},
    f"... Watkins, market heuristic {H}, goals only": {
        **SHAPED,
        **DEFAULT_LEARNER,
        "ball_progress_reward": 0.0,
    },
}


def evaluate(team: str, kwargs: dict, opponent: str, games: int, minutes: float) -> str:
    specs = [
        GameSpec(
            team,
            opponent,
            seed=500 + i // 2,
            home_side=("west", "east")[i % 2],
            max_cycles=FieldConfig().cycles(minutes),
            home_kwargs=kwargs_of(kwargs),
        )
        for i in range(games)
    ]
    s = summarise(run_games(specs, workers=2).results)
    return f"{s.record} {s.goals_for}:{s.goals_against}"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--games", type=int, default=20, help="training games per design")
    p.add_argument("--minutes", type=float, default=5.0)
    p.add_argument("--evals", type=int, default=32, help="evaluation games per opponent")
    args = p.parse_args()
    rows = {
        "MarketTeam (no learning)": {
            opp: evaluate("market", {}, opp, args.evals, args.minutes) for opp in ("riy", "aikhomog")
        }
    }
    with tempfile.TemporaryDirectory() as tmp:
        for name, design in DESIGNS.items():
            start = time.perf_counter()
            run = Path(tmp) / str(len(rows))
            records = train(TrainConfig(games=args.games, minutes=args.minutes, workers=2, **design), run)
            checkpoint = str(sorted((run / "checkpoints").glob("*.npz"))[-1])
            rows[name] = {
                opp: evaluate("marketql", {"checkpoint": checkpoint}, opp, args.evals, args.minutes)
                for opp in ("riy", "aikhomog")
            }
            rows[name]["roles"] = records[-1]["role_share"]
            rows[name]["seconds"] = round(time.perf_counter() - start)
    print(f"{'design':38s} {'v riy':14s} {'v aikhomog':14s} roles (A, S, T, D) in the last training game")
    for name, row in rows.items():
        print(f"{name:38s} {row['riy']:14s} {row['aikhomog']:14s} {row.get('roles', '')}")
    print(json.dumps({"games": args.games, "minutes": args.minutes, "evals": args.evals, "designs": rows}))


if __name__ == "__main__":
    main()
