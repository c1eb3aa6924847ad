"""What makes the market score: every goal MarketTeam scores, by the role of the robot that last
touched the ball (kick or push), from how far out, and whether a pass came before; then the same
team without each of its plays (ablations), so each play's share of the goal difference shows.

    python benchmarks/market_goals.py [--games 10] [--minutes 10] [--workers 2] [--opponents riy,aikhomog]

Ablations (each a PlaysConfig or MarketConfig change, everything else the default):
- no pass: the auction never passes (mu_4 so high that no bid wins);
- goal centre: the attacker always aims at the goal's centre (free_cone 0), not the free direction;
- no help: THIRD holds midfield instead of going to the ball ("midfield", with no help reach);
- lazy second: SECOND stands still behind the ball's x instead of mirroring it (second_wide 0, back 0).

Seeds start at 3000 (held out from the paper's tables and the tuner). The last line is one JSON
object with the goal attribution and each ablation's mean goal difference.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from collections import Counter

import numpy as np

from soccer_env import FieldConfig, play_match

from experiments.runner import GameSpec, kwargs_of, run_games
from experiments.stats import mean_ci
from market.config import PlaysConfig
from market.team import MarketTeam

ABLATIONS = {
    "default": {},
    "no pass": {"mu_4": 1000.0},
    "goal centre": {"plays": {"free_cone": 0.0}},
    "no help": {"plays": {"third": "midfield", "help_reach": 0.0}},
    "lazy second": {"plays": {"second_wide": 0.0, "second_back": 0.0}},
}


def attributed_game(spec: GameSpec):
    """One game, with the home team's goals attributed: the role, the touch, the distance."""
    kwargs = dict(spec.home_kwargs)
    if "plays" in kwargs:
        kwargs["plays"] = dataclasses.asdict(PlaysConfig(**kwargs["plays"]))
    team = MarketTeam(**kwargs)
    home = 0 if spec.home_side == "west" else 1
    last = {"role": None, "touch": None, "x": 0.0}
    goals = []
    previous_roles = [None]

    def on_step(field, events) -> None:
        toucher = events.kicker if events.kicker is not None else events.pusher
        if toucher is not None:
            side, k = divmod(toucher, field.n)
            roles = previous_roles[0]
            last.update(
                role=roles[k].name if side == home and roles is not None else "opponent",
                touch="kick" if events.kicker is not None else "push",
                x=float(field.ball_pos[0] * (1 if home == 0 else -1)),
            )
        if events.goal == home:
            passed = team.market.awards_out or any(box.awards for box in team.market.radio.mailboxes)
            goals.append(
                {**last, "from": round(field.config.half_length - last["x"], 2), "pass": bool(passed)}
            )
        previous_roles[0] = team.market.last.roles if team.market.last is not None else None

    result = play_match(
        team, spec.away, seed=spec.seed, max_cycles=spec.max_cycles, home_side=spec.home_side, on_step=on_step
    )
    result.home_stats = {"goals": goals}
    return result


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--games", type=int, default=10)
    ap.add_argument("--minutes", type=float, default=10.0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--opponents", default="riy,aikhomog")
    ap.add_argument("--seed", type=int, default=3000)
    args = ap.parse_args()
    opponents = args.opponents.split(",")
    steps = FieldConfig().cycles(args.minutes)
    plan = [
        (
            name,
            opp,
            GameSpec("market", opp, args.seed + i // 2, ("west", "east")[i % 2], steps, kwargs_of(kw)),
        )
        for name, kw in ABLATIONS.items()
        for opp in opponents
        for i in range(args.games)
    ]
    report = run_games([spec for *_, spec in plan], workers=args.workers, game=attributed_game)
    out = {"attribution": {}, "ablations": {}}
    for opp in opponents:
        default = [r for (name, o, _), r in zip(plan, report.results) if name == "default" and o == opp and r]
        goals = [g for r in default for g in r.home_stats["goals"]]
        by = Counter((g["role"], g["touch"]) for g in goals)
        out["attribution"][opp] = {
            "goals": len(goals),
            "by_role_and_touch": {f"{role} {touch}": n for (role, touch), n in by.most_common()},
            "after_a_pass": sum(g["pass"] for g in goals),
            "median_distance": float(np.median([g["from"] for g in goals])) if goals else None,
        }
        print(f"v {opp}: {len(goals)} goals in {len(default)} games; by the last toucher's role and touch:")
        for (role, touch), n in by.most_common():
            print(f"    {role:9s} {touch:5s} {n:4d} ({n / max(len(goals), 1):.0%})")
        print(
            f"    after a pass: {out['attribution'][opp]['after_a_pass']}; median distance from the goal line "
            f"at the last touch: {out['attribution'][opp]['median_distance']} m"
        )
        for name in ABLATIONS:
            gd = [
                r.goal_difference
                for (n, o, _), r in zip(plan, report.results)
                if n == name and o == opp and r
            ]
            mean, (lo, hi) = mean_ci(gd)
            out["ablations"].setdefault(name, {})[opp] = {
                "mean_gd": round(mean, 2),
                "ci": [round(lo, 2), round(hi, 2)],
            }
            print(f"    {name:12s} mean goal difference {mean:+6.2f} [{lo:+.2f}, {hi:+.2f}]")
    print(json.dumps(out))


if __name__ == "__main__":
    main()
