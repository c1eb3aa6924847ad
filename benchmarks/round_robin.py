"""Round robin of the scripted teams: standings and head-to-head table.

    python benchmarks/round_robin.py [--teams a,b,...] [--seeds 2] [--minutes 10] [--workers 2] [--mirror]

Every pair plays once per seed from each end. Prints the standings (W-T-L, goals for and against),
then the head-to-head table (row's goals for-against the column, summed over its games), with
``--mirror`` each team's games against itself (goals a game), and last a JSON object of the
standings (a team's mirror record under its "mirror" key).
"""

from __future__ import annotations

import argparse
import json
import os
import time

from soccer_env.teams import list_teams

from experiments.tournament import Standings, round_robin

#: Every scripted team: the TeamBots league, the paper's opponents and the baselines.
CLASSIC = sorted({*list_teams("classic"), *list_teams("paper"), *list_teams("baseline")})


def print_standings(s: Standings) -> None:
    print(f"{'team':10s} {'P':>3s} {'W-T-L':>9s} {'GF':>5s} {'GA':>5s} {'pts':>4s}")
    for r in s.table:
        print(
            f"{r.team:10s} {r.played:3d} {f'{r.won}-{r.tied}-{r.lost}':>9s} "
            f"{r.goals_for:5d} {r.goals_against:5d} {r.points:4d}"
        )


def print_head_to_head(s: Standings) -> None:
    names = [r.team for r in s.table]
    print("head to head (row's goals for-against the column):")
    print(f"{'':10s}" + "".join(f"{n[:8]:>9s}" for n in names))
    for a in names:
        cells = [
            "" if a == b else f"{s.head_to_head[a][b].goals_for}-{s.head_to_head[a][b].goals_against}"
            for b in names
        ]
        print(f"{a:10s}" + "".join(f"{c:>9s}" for c in cells))


def print_mirror(s: Standings) -> None:
    print("mirror games (each team against itself, once a seed):")
    print(f"{'team':10s} {'P':>3s} {'home W-T-L':>11s} {'goals a game':>13s}")
    for team, r in s.mirror.items():
        print(f"{team:10s} {r.played:3d} {f'{r.won}-{r.tied}-{r.lost}':>11s} {r.goals_per_game:13.2f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--teams", default=",".join(CLASSIC), help=f"comma-separated, from: {', '.join(list_teams())}"
    )
    parser.add_argument("--seeds", type=int, default=2, help="seeds 0..N-1 for every pair and end")
    parser.add_argument("--minutes", type=float, default=10.0)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--mirror", action="store_true", help="also every team against itself")
    args = parser.parse_args()
    teams = args.teams.split(",")
    start = time.perf_counter()
    standings = round_robin(teams, list(range(args.seeds)), args.minutes, args.workers, mirror=args.mirror)
    print(
        f"{len(standings.games)} games of {args.minutes:g} min, seeds 0..{args.seeds - 1}, "
        f"both ends, {args.workers} workers, {time.perf_counter() - start:.0f} s"
    )
    print_standings(standings)
    print_head_to_head(standings)
    if args.mirror:
        print_mirror(standings)
    print(json.dumps(standings.to_dict()))


if __name__ == "__main__":
    main()
