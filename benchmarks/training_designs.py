"""Which training design learns? Each design is a set of TrainConfig fields; each is trained on
several seeds (marketql.train) and its learning curve played on held-out seeds beside MarketTeam
on the same games (marketql.train.evaluate), and whether the trained policies copy the market.

    SDL_VIDEODRIVER=dummy .venv/bin/python benchmarks/training_designs.py --out runs/designs \\
        [--designs paper,shaped,...] [--games 200] [--seeds 3] [--minutes 10] [--workers 2]

Every design's run folder is kept under --out, so an interrupted comparison resumes (rerun the same
command). Evaluation games are on marketql.train.EVAL_SEEDS, never the seeds of the paper's tables.
Per design the table gives, against each evaluation opponent, the trained greedy policy's mean goal
difference with its 95% interval over seeds, MarketTeam's on the same games, and their gap; then
the share of passive choices that were the market's own role (1.0: a copy of the market) and of
decisions in which two passive players shared a role. The last line is JSON.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import time
from pathlib import Path

from marketql.train import TrainConfig, evaluate, train

PAPER = {"algorithm": "peng", "heuristic_weight": 0.0, "tiling": "paper"}
DESIGNS = {
    "paper": {**PAPER, "decision_interval": 1, "shaping": 0.0},
    "semi-mdp": {**PAPER, "decision_interval": 10, "shaping": 0.0},
    "shaped": {**PAPER, "decision_interval": 10, "shaping": 1.0},
    "shaped-fine": {**PAPER, "decision_interval": 10, "shaping": 1.0, "tiling": "fine"},
    "shaped-watkins": {**PAPER, "decision_interval": 10, "shaping": 1.0, "algorithm": "watkins"},
    "shaped-curriculum": {**PAPER, "decision_interval": 10, "shaping": 1.0, "opponents": "riy,aikhomog"},
    "shaped-selfplay": {**PAPER, "decision_interval": 10, "shaping": 1.0, "opponents": "market"},
    "shaped-fast": {**PAPER, "decision_interval": 10, "shaping": 1.0, "alpha": 0.3},
    "shaped-explore": {
        **PAPER,
        "decision_interval": 10,
        "shaping": 1.0,
        "epsilon": 0.3,
        "epsilon_final": 0.05,
    },
}
"""The designs by name: the paper's learner (every step, goals only), then one change at a time."""


def run_design(name: str, fields: dict, args) -> dict:
    config = TrainConfig(
        **{
            **fields,
            "games": args.games,
            "seeds": args.seeds,
            "minutes": args.minutes,
            "eval_every": args.eval_every,
        }
    )
    run = Path(args.out) / name
    start = time.perf_counter()
    resume = (run / "config.json").exists()
    train(None if resume else config, run, resume=resume, processes=args.workers)
    curve = evaluate(config, run, workers=args.workers)
    last = str(config.games)
    row = {"design": name, "fields": fields, "seconds": round(time.perf_counter() - start)}
    for opponent, cells in curve["points"].items():
        market = curve["market"][opponent]["mean"]
        row[opponent] = {
            "untrained": cells["0"]["mean"],
            "trained": cells[last]["mean"],
            "ci95": cells[last]["ci95"],
            "market": market,
            "gap": cells[last]["mean"] - market,
        }
    roles = curve["roles"].get("all", {})
    row["market_role"], row["shared_role"] = roles.get("market_role"), roles.get("shared_role")
    return row


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True, help="folder of the designs' run folders (rerun to resume)")
    p.add_argument("--designs", default=",".join(DESIGNS), help=f"comma-separated, of {', '.join(DESIGNS)}")
    p.add_argument("--games", type=int, default=TrainConfig.games, help="training games of each seed")
    p.add_argument("--seeds", type=int, default=TrainConfig.seeds)
    p.add_argument("--minutes", type=float, default=TrainConfig.minutes)
    p.add_argument("--eval-every", type=int, default=TrainConfig.eval_every)
    p.add_argument("--workers", type=int, default=2)
    args = p.parse_args()
    unknown = [d for d in args.designs.split(",") if d not in DESIGNS]
    if unknown:
        p.error(f"--designs: unknown {', '.join(unknown)}; expected some of {', '.join(DESIGNS)}")
    rows = [run_design(name, DESIGNS[name], args) for name in args.designs.split(",")]
    opponents = [k for k in rows[0] if isinstance(rows[0][k], dict) and "gap" in rows[0][k]]
    print(
        f"{'design':20s}"
        + "".join(f" {'v ' + o + ': trained [CI] (market) gap':44s}" for o in opponents)
        + " market's role  shared"
    )
    for row in rows:
        cells = "".join(
            f" {row[o]['trained']:+6.2f} [{row[o]['ci95'][0]:+6.2f}, {row[o]['ci95'][1]:+6.2f}] ({row[o]['market']:+6.2f}) {row[o]['gap']:+6.2f}   "
            for o in opponents
        )
        print(f"{row['design']:20s}{cells} {row['market_role'] or 0:13.1%} {row['shared_role'] or 0:7.1%}")
    defaults = dataclasses.asdict(TrainConfig())
    print(
        json.dumps(
            {
                "games": args.games,
                "seeds": args.seeds,
                "minutes": args.minutes,
                "defaults": defaults,
                "designs": rows,
            }
        )
    )


if __name__ == "__main__":
    main()
