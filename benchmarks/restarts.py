"""Stalled-ball restarts: how often they come, and which team reaches the restarted ball first.

    .venv/bin/python benchmarks/restarts.py [--opponent aikhomog] [--games 8] [--minutes 5]

On this field a ball pinned between robots stalls in about half a second and is put back at the
centre (docs/env.md), so restarts decide much of a game between strong teams; MarketTeam's
SECOND waits on the centre spot for them (docs/market.md). For each home team (market, and riy
and aikhomog as baselines measured in the same run) against ``--opponent``: restarts per game and
the share the home team reached first (its robot kicked the ball or touched it, ``Field.toucher``,
before any other), over games from both ends, seed 100 + i // 2 as in the docs' experiment rows.
The last line is JSON.
"""

from __future__ import annotations

import argparse
import json

from soccer_env.config import FieldConfig
from soccer_env.field import SIDES
from soccer_env.match import play_match


def restarts(home: str, away: str, seed: int, home_side: str, steps: int) -> tuple[int, int]:
    """(stalled restarts, restarts whose ball the home team touched first) in one game."""
    home_team = SIDES.index(home_side)
    tally = {"restarts": 0, "ours": 0, "waiting": False}

    def watch(field, events):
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
    return tally["restarts"], tally["ours"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--opponent", default="aikhomog")
    parser.add_argument("--games", type=int, default=8)
    parser.add_argument("--minutes", type=float, default=5.0)
    args = parser.parse_args()
    steps = FieldConfig().cycles(args.minutes)
    figures = {"opponent": args.opponent, "games": args.games, "minutes": args.minutes}
    for home in ("market", "riy", "aikhomog"):
        games = [restarts(home, args.opponent, 100 + i // 2, SIDES[i % 2], steps) for i in range(args.games)]
        total, ours = (sum(g[k] for g in games) for k in (0, 1))
        figures[home] = {"restarts_per_game": round(total / args.games, 1),
                         "first_touch_share": round(ours / max(total, 1), 3)}
        print(f"{home:>9} v {args.opponent}: {total / args.games:5.1f} stalled restarts a game, "
              f"reached first {ours}/{total} ({ours / max(total, 1):.0%})")
    figures["market_over_riy_first_touch"] = round(
        figures["market"]["first_touch_share"] / max(figures["riy"]["first_touch_share"], 1e-9), 2)
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
