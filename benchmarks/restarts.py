"""Stalled-ball restarts (how often, and who reaches the restarted ball first), territory and shots.

    .venv/bin/python benchmarks/restarts.py [--opponent aikhomog] [--games 8] [--minutes 5]

On this field a ball pinned between robots stalls in about half a second and is put back at the
centre (docs/env.md), so restarts decide much of a game between strong teams; MarketTeam's
SECOND waits behind the centre spot for them (docs/market.md). For each home team (market, and riy
and aikhomog as baselines measured in the same run) against ``--opponent``: restarts per game and
the share the home team reached first (its robot kicked the ball or touched it, ``Field.toucher``,
before any other); the share of steps the ball spends in the opponents' end (within END of their
goal line); and shots per game (home kicks within SHOT_RANGE of their goal's centre whose heading
crosses the goal line inside the mouth). Games from both ends, seed 100 + i // 2 as in the docs'
experiment rows. The last line is JSON.
"""

from __future__ import annotations

import argparse
import json
import math

from soccer_env.config import FieldConfig
from soccer_env.field import SIDES
from soccer_env.match import play_match

END = 0.52
"""The opponents' end: the ball within this of their goal line, m."""
SHOT_RANGE = 1.1
"""A kick counts as a shot within this of their goal's centre (a kick rolls 1.25 m), m."""


def restarts(home: str, away: str, seed: int, home_side: str, steps: int) -> tuple[int, int, int, int]:
    """(stalled restarts, restarts whose ball the home team touched first, steps with the ball in
    the opponents' end, shots) in one game."""
    home_team = SIDES.index(home_side)
    tally = {"restarts": 0, "ours": 0, "waiting": False, "end": 0, "shots": 0}
    forward = 1.0 if home_side == "west" else -1.0  # the home team attacks towards +x from the west

    def watch(field, events):
        c = field.config
        goal_x = forward * c.half_length
        bx, by = field.ball_pos
        tally["end"] += forward * bx > c.half_length - END
        k = events.kicker
        if k is not None and k // field.n == home_team and math.hypot(goal_x - bx, by) < SHOT_RANGE:
            ux, uy = math.cos(field.heading[k]), math.sin(field.heading[k])
            if forward * ux > 0.0:
                tally["shots"] += abs(by + (goal_x - bx) * uy / ux) < c.goal_half_width
        if events.ball_reset == "stalled":
            tally["restarts"] += 1
            tally["waiting"] = True
        elif events.goal is not None:
            tally["waiting"] = False
        elif tally["waiting"]:
            first = events.kicker if events.kicker is not None else field.toucher()
            if first is not None:
                tally["ours"] += first // field.n == home_team
                tally["waiting"] = False

    play_match(home, away, seed=seed, max_cycles=steps, home_side=home_side, on_step=watch)
    return tally["restarts"], tally["ours"], tally["end"], tally["shots"]


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--opponent", default="aikhomog")
    parser.add_argument("--games", type=int, default=8)
    parser.add_argument("--minutes", type=float, default=5.0)
    args = parser.parse_args()
    steps = FieldConfig().cycles(args.minutes)
    figures = {"opponent": args.opponent, "games": args.games, "minutes": args.minutes}
    for home in ("market", "riy", "aikhomog"):
        games = [restarts(home, args.opponent, 100 + i // 2, SIDES[i % 2], steps) for i in range(args.games)]
        total, ours, end, shots = (sum(g[k] for g in games) for k in range(4))
        figures[home] = {
            "restarts_per_game": round(total / args.games, 1),
            "first_touch_share": round(ours / max(total, 1), 3),
            "ball_in_their_end": round(end / (args.games * steps), 3),
            "shots_per_game": round(shots / args.games, 2),
        }
        print(
            f"{home:>9} v {args.opponent}: {total / args.games:5.1f} stalled restarts a game, "
            f"reached first {ours}/{total} ({ours / max(total, 1):.0%}); ball in their end "
            f"{end / (args.games * steps):.0%} of the time; {shots / args.games:.2f} shots a game"
        )
    figures["market_over_riy_first_touch"] = round(
        figures["market"]["first_touch_share"] / max(figures["riy"]["first_touch_share"], 1e-9), 2
    )
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
