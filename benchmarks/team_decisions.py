"""What a decision costs: mean microseconds per act() of each scripted team over a real game, and
the game loop's steps/s, with the bar for the heaviest pair of classic teams.

    python benchmarks/team_decisions.py [--minutes 3] [--teams a,b,...]

Each team plays itself (both sides timed) for the act() figure; the steps/s is the same game
played again untimed. The bar: AIKHomoG against Kechze runs the whole game loop at 3,000 steps/s
or more. The last line is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import time

from soccer_env.config import FieldConfig
from soccer_env.match import play_match
from soccer_env.teams import Team, list_teams, make_team, needs_arguments

BAR = 3000.0
HEAVIEST = ("aikhomog", "kechze")
#: Every registered team that needs no arguments.
TEAMS = [name for name in list_teams() if not needs_arguments(name)]


class Timed(Team):
    """A team whose act() calls are timed."""

    def __init__(self, team: str):
        self.team = make_team(team)
        self.name = self.team.name
        self.calls = 0
        self.seconds = 0.0

    def reset(self, config, rng):
        self.team.reset(config, rng)

    def act(self, view):
        start = time.perf_counter()
        out = self.team.act(view)
        self.seconds += time.perf_counter() - start
        self.calls += 1
        return out


def steps_per_second(home: str, away: str, steps: int) -> float:
    start = time.perf_counter()
    play_match(home, away, seed=0, max_cycles=steps)
    return steps / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=3.0)
    parser.add_argument("--teams", default=",".join(TEAMS))
    args = parser.parse_args()
    steps = FieldConfig().cycles(args.minutes)
    for team in {*args.teams.split(","), *HEAVIEST}:
        play_match(team, team, seed=0, max_cycles=20)  # numba's first calls load their code
    report = {"minutes": args.minutes, "teams": {}}
    print(f"{'team':10s} {'us/act':>8s} {'self-play steps/s':>18s}")
    for team in args.teams.split(","):
        home, away = Timed(team), Timed(team)
        play_match(home, away, seed=0, max_cycles=steps)
        us = 1e6 * (home.seconds + away.seconds) / (home.calls + away.calls)
        rate = steps_per_second(team, team, steps)
        report["teams"][team] = {"us_per_act": round(us, 1), "steps_per_s": round(rate)}
        print(f"{team:10s} {us:8.1f} {rate:18.0f}")
    rate = steps_per_second(*HEAVIEST, steps)
    report["heaviest"] = {
        "pair": "-".join(HEAVIEST),
        "steps_per_s": round(rate),
        "bar": BAR,
        "meets_bar": rate >= BAR,
    }
    print(f"{' vs '.join(HEAVIEST)}: {rate:.0f} steps/s (bar {BAR:.0f})")
    print(json.dumps(report))


if __name__ == "__main__":
    main()
