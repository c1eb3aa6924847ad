"""How the ball moves here, beside SoccerBots' own figures (docs/env.md, Ball statistics beside SoccerBots').

    python benchmarks/ball_statistics.py [--physics soccerbots] [--mirror] [--seeds 1-16]
        [--update-order west_first] [--west-end-slip] [--minutes 10] [--workers 2]

Plays the five pairings of classic teams of the reference measurement, each seed from both ends
(SoccerBots measured seeds 1 and 2: 20 ten-minute games), and, with ``--mirror``, each classic team
against itself (with the bound of issue 12 on its goals), on the field of ``--physics``, and prints
per game: goals, kicks, stall and shot-clock resets, push steps, the share of steps with the ball
nearly still (under 0.05 m/s) and the ball's speed histogram (ten bins of 0.05 m/s), each beside
SoccerBots' 20 games and beside SoccerBots itself on 64 seeds (its own Java run headless on the
same design: 640 pairing games, whose seeds 1 and 2 are the 20 games exactly). Seeds are not the
same random streams in the two simulators, so compare distributions, not games; the default plays
16 seeds (160 pairing games), since a game's kicks and stall resets are heavy-tailed (below) and a
20-game mean swings by more than the 30% being judged, SoccerBots' own as much as ours.

Two states of SoccerBots' rules last long and dominate a mean of counts: a ball trapped among
robots and kicked or pushed every step, which only the shot clock ends, and a *deadlock*, two
robots nose to nose over the centre spot with the ball between them, put back by the stall rule
at every step; each stall reset restarts the shot clock, so nothing ends it. A game is counted as
deadlocked when the stall rule puts the ball back on more consecutive steps than the shot clock
lasts; the stall resets of the other games are printed beside all games', and so are the stall
*runs* (resets on consecutive steps counted once), which tell a held ball from many stopped ones.
A 20-game sample as small as SoccerBots' is drawn from ours, stratified like it, to say how likely
SoccerBots' figure is under our distribution; the same chance under SoccerBots' own 640 games is
printed beside it, and our deadlocked games are set against SoccerBots' by Fisher's exact test.
The last line is one JSON object over the five pairings' games (``mirror`` holds the mirror games).
"""

from __future__ import annotations

import argparse
import json
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np
from scipy.stats import fisher_exact

from soccer_env import FieldConfig, play_match

PAIRINGS = [
    ("kechze", "schema"),
    ("dteam", "schema"),
    ("aikhomog", "kechze"),
    ("dteam", "kechze"),
    ("brian", "schema"),
]
MIRRORS = ["basic", "brian", "dteam", "kechze", "aikhomog", "schema"]
BINS = 10
BIN_WIDTH = 0.05

#: SoccerBots' figures (its release build, seeds 1 and 2, both ends; docs/env.md, Ball statistics
#: beside SoccerBots'): the 20 pairing games, then each pairing and mirror.
SOCCERBOTS = {
    "goals_per_game": 10.35,
    "kicks_per_game": 288,
    "stall_resets_per_game": 27.1,
    "clock_resets_per_game": 0.90,
    "push_share": 0.122,
    "still_share": 0.082,
    "speed_hist": [0.082, 0.038, 0.064, 0.103, 0.179, 0.372, 0.025, 0.030, 0.038, 0.068],
}
SOCCERBOTS_PAIRINGS = {  # kicks, stall resets, shot-clock resets, still, push steps
    "kechze v schema": (278, 38.8, 0.75, 0.118, 0.114),
    "dteam v schema": (396, 31.0, 1.50, 0.093, 0.084),
    "aikhomog v kechze": (73, 15.2, 1.25, 0.042, 0.148),
    "dteam v kechze": (408, 22.8, 0.25, 0.054, 0.143),
    "brian v schema": (282, 27.8, 0.75, 0.101, 0.119),
}
SOCCERBOTS_MIRRORS = {  # goals, kicks, stall resets, shot-clock resets, still, push steps
    "basic": (23.5, 1352, 30.0, 0.00, 0.086, 0.054),
    "brian": (20.5, 67, 13.5, 2.50, 0.057, 0.333),
    "dteam": (11.0, 1336, 47.0, 0.00, 0.131, 0.112),
    "kechze": (7.5, 340, 28.5, 0.00, 0.109, 0.155),
    "aikhomog": (4.5, 59, 28.5, 1.50, 0.055, 0.105),
    "schema": (3.0, 557, 57.0, 1.50, 0.173, 0.123),
}
#: SoccerBots itself on seeds 1-64: the original's own Java classes (TeamBots 2.0e) run headless
#: here on the design above, 640 pairing games and 64 mirror games a team (BasicTeam's source is
#: lost). Its seeds 1 and 2 give the 20 games' figures above exactly, count for count; the harness
#: is the original's code, so it stays out of the repository (docs/log/field.md, 2026-12-22). Its
#: histogram is sampled at the end of each step, as ours is.
SOCCERBOTS_64 = {
    "games": 640,
    "goals_per_game": 10.68,
    "kicks_per_game": 328.7,
    "stall_resets_per_game": 154.9,
    "stall_resets_median": 26.0,
    "stall_resets_per_game_undeadlocked": 35.5,
    "stall_runs_per_game": 21.3,
    "deadlocked_games": 10,
    "clock_resets_per_game": 0.78,
    "push_share": 0.137,
    "still_share": 0.085,
    "speed_hist": [0.0852, 0.0361, 0.0604, 0.0985, 0.1611, 0.3926, 0.0421, 0.0300, 0.0377, 0.0563],
    # a sample shaped like the 20 games, drawn from these 640, lands within 30% of the 20 games'
    # figure with this probability (sample_chance): SoccerBots passes the stall check by luck
    "sample_within_30pct": {"goals": 1.00, "kicks": 0.92, "stall_resets": 0.46},
}
SOCCERBOTS_64_MIRRORS = {"brian": 18.03, "dteam": 9.31, "kechze": 5.53, "aikhomog": 3.61, "schema": 5.61}
"""Goals a game in SoccerBots' own mirror games, 64 each (docs/log/field.md has the rest)."""


def game(args: tuple) -> dict:
    """One game's ball statistics: counts and the (BINS,) speed histogram of its steps."""
    home, away, seed, side, config, cycles = args
    hist = np.zeros(BINS)
    counts = {"kicks": 0, "push_steps": 0, "stall_run": 0, "longest_stall_run": 0, "stall_runs": 0}

    def on_step(field, events):
        counts["kicks"] += events.kicks
        counts["push_steps"] += events.pusher is not None
        counts["stall_run"] = counts["stall_run"] + 1 if events.ball_reset == "stalled" else 0
        counts["stall_runs"] += counts["stall_run"] == 1
        counts["longest_stall_run"] = max(counts["longest_stall_run"], counts["stall_run"])
        speed = float(np.hypot(*field.ball_vel))
        hist[min(int(speed / BIN_WIDTH), BINS - 1)] += 1

    r = play_match(
        home, away, seed=seed, home_side=side, field_config=config, max_cycles=cycles, on_step=on_step
    )
    return {
        "goals": sum(r.score),
        "kicks": counts["kicks"],
        "stall_resets": r.stalled_resets,
        "stall_runs": counts["stall_runs"],
        "clock_resets": r.shot_clock_resets,
        "push_steps": counts["push_steps"],
        "deadlocked": counts["longest_stall_run"] > round(config.shot_clock / config.dt),
        "steps": r.steps,
        "hist": hist.tolist(),
    }


def summary(games: list[dict]) -> dict:
    """Per-game means and step shares over ``games``."""
    n, steps = len(games), sum(g["steps"] for g in games)
    hist = np.sum([g["hist"] for g in games], axis=0) / steps
    return {
        "games": n,
        "goals_per_game": sum(g["goals"] for g in games) / n,
        "kicks_per_game": sum(g["kicks"] for g in games) / n,
        "stall_resets_per_game": sum(g["stall_resets"] for g in games) / n,
        "stall_runs_per_game": sum(g["stall_runs"] for g in games) / n,
        "clock_resets_per_game": sum(g["clock_resets"] for g in games) / n,
        "deadlocked_games": sum(g["deadlocked"] for g in games),
        "push_share": sum(g["push_steps"] for g in games) / steps,
        "still_share": float(hist[0]),
        "speed_hist": [round(float(h), 4) for h in hist],
    }


def spread(games: list[dict], key: str) -> dict:
    """Median a game and a 95% percentile-bootstrap interval of the mean (5,000 resamples,
    seeded): a few jammed games dominate a mean of counts, so the median is printed beside it."""
    x = np.array([g[key] for g in games], dtype=float)
    means = np.random.default_rng(0).choice(x, (5000, len(x))).mean(axis=1)
    low, high = np.percentile(means, [2.5, 97.5])
    return {"median": float(np.median(x)), "mean_ci95": [round(float(low), 2), round(float(high), 2)]}


def sample_chance(games: list[dict], key: str, target: float, within: float = 0.3) -> float:
    """The chance that a sample the size of SoccerBots' (each pairing from both ends on two
    seeds: 20 games) drawn from ``games`` (the pairings' games, in job order) has a mean within
    ``within`` of ``target``: whether SoccerBots' figure is a likely draw from our distribution.
    5,000 seeded resamples, stratified by pairing and end like the reference measurement."""
    x = np.array([g[key] for g in games], dtype=float).reshape(len(PAIRINGS), -1, 2)  # pairing, seed, end
    seeds = np.random.default_rng(0).integers(0, x.shape[1], (5000, len(PAIRINGS), 2, 2))
    draws = x[np.arange(len(PAIRINGS))[None, :, None, None], seeds, np.arange(2)[None, None, None, :]]
    return float(np.mean(np.abs(draws.mean(axis=(1, 2, 3)) - target) <= within * target))


def parse_seeds(text: str) -> list[int]:
    """ "1-3,7" -> [1, 2, 3, 7]."""
    seeds = []
    for part in text.split(","):
        first, _, last = part.partition("-")
        seeds += range(int(first), int(last or first) + 1)
    return seeds


def goals_bound(reference: float) -> tuple[float, float]:
    """Issue 12's bound on a mirror game's goals: within a factor of 1.5 of SoccerBots' or within
    2 goals, whichever is wider."""
    return min(reference / 1.5, reference - 2), max(reference * 1.5, reference + 2)


def within_goals_bound(goals: float, reference: float) -> tuple[list[float], bool]:
    """``goals_bound(reference)``, rounded for the JSON, and whether ``goals`` lies in it."""
    low, high = goals_bound(reference)
    return [round(low, 3), round(high, 3)], low <= goals <= high


def total_variation(p, q) -> float:
    return 0.5 * float(np.abs(np.asarray(p) - np.asarray(q)).sum())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--physics", default="soccerbots", choices=["soccerbots", "rigid"])
    parser.add_argument("--mirror", action="store_true", help="also each classic team against itself")
    parser.add_argument(
        "--seeds", default="1-16", help="game seeds, comma-separated, ranges as a-b (SoccerBots': 1,2)"
    )
    parser.add_argument("--update-order", default="west_first", choices=["west_first", "alternate"])
    parser.add_argument("--west-end-slip", action="store_true", help="SoccerBots' west end wall slip")
    parser.add_argument("--minutes", type=float, default=10.0)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    cycles = FieldConfig().max_cycles if args.minutes == 10.0 else FieldConfig().cycles(args.minutes)
    seeds = parse_seeds(args.seeds)
    config = FieldConfig(
        physics=args.physics, update_order=args.update_order, west_end_slip=args.west_end_slip
    )
    jobs = [(h, a, s, side, config, cycles) for h, a in PAIRINGS for s in seeds for side in ("west", "east")]
    if args.mirror:
        jobs += [(t, t, s, "west", config, cycles) for t in MIRRORS for s in seeds]
    start = time.perf_counter()
    with ProcessPoolExecutor(args.workers) as pool:
        results = list(pool.map(game, jobs))
    wall = time.perf_counter() - start
    per_pairing = 2 * len(seeds)
    pairing_games = results[: per_pairing * len(PAIRINGS)]

    print(
        f"physics={args.physics}, update_order={args.update_order}, west_end_slip={args.west_end_slip}, "
        f"seeds {seeds}: {len(results)} games of {cycles} steps in {wall:.0f} s"
    )
    print(
        f"{'pairing':18s} {'goals':>6s} {'kicks':>11s} {'stall':>11s} {'clock':>9s} "
        f"{'still':>11s} {'push':>11s} {'deadlocked':>10s}   (ours / SoccerBots)"
    )
    for k, (h, a) in enumerate(PAIRINGS):
        s = summary(pairing_games[per_pairing * k : per_pairing * (k + 1)])
        ref = SOCCERBOTS_PAIRINGS[f"{h} v {a}"]
        print(
            f"{h + ' v ' + a:18s} {s['goals_per_game']:6.1f} {s['kicks_per_game']:5.0f}/{ref[0]:<5.0f}"
            f" {s['stall_resets_per_game']:5.1f}/{ref[1]:<5.1f} {s['clock_resets_per_game']:4.2f}/{ref[2]:<4.2f}"
            f" {s['still_share']:5.1%}/{ref[3]:<5.1%} {s['push_share']:5.1%}/{ref[4]:<5.1%}"
            f" {s['deadlocked_games']:4d}/{s['games']:<5d}"
        )
    out = summary(pairing_games)
    out.update(
        physics=args.physics, update_order=args.update_order, west_end_slip=args.west_end_slip, seeds=seeds
    )
    out["speed_hist_tv"] = round(total_variation(out["speed_hist"], SOCCERBOTS["speed_hist"]), 4)
    out["speed_hist_tv_soccerbots_64"] = round(
        total_variation(out["speed_hist"], SOCCERBOTS_64["speed_hist"]), 4
    )
    print(f"\nall five pairings, a game:         ours  SoccerBots: 20 games  {SOCCERBOTS_64['games']} games")
    if (args.physics, args.update_order, args.minutes) != ("soccerbots", "west_first", 10.0):
        print("  (SoccerBots' figures are ten-minute games on its own rules and order; this run is not)")
    for key in (
        "goals_per_game",
        "kicks_per_game",
        "stall_resets_per_game",
        "clock_resets_per_game",
        "push_share",
        "still_share",
    ):
        print(f"  {key:28s} {out[key]:9.3f} {SOCCERBOTS[key]:20.3f} {SOCCERBOTS_64[key]:10.3f}")
    for key in ("goals", "kicks", "stall_resets"):
        out[f"{key}_spread"] = s = spread(pairing_games, key)
        print(f"  {key + ' a game':28s} median {s['median']:.1f}, mean's 95% CI {s['mean_ci95']}")
    print(
        f"  {'':28s} SoccerBots' {SOCCERBOTS_64['games']} games: stall resets' median {SOCCERBOTS_64['stall_resets_median']:.1f}"
    )
    free = [g for g in pairing_games if not g["deadlocked"]]
    out["stall_resets_per_game_undeadlocked"] = summary(free)["stall_resets_per_game"] if free else None
    dead, n64 = SOCCERBOTS_64["deadlocked_games"], SOCCERBOTS_64["games"]
    table = [[out["deadlocked_games"], len(pairing_games) - out["deadlocked_games"]], [dead, n64 - dead]]
    out["deadlocked_fisher_p"] = round(float(fisher_exact(table).pvalue), 3)
    print(
        f"  deadlocked games             {out['deadlocked_games']} of {len(pairing_games)} (SoccerBots {dead} of"
        f" {n64}; Fisher's exact test p = {out['deadlocked_fisher_p']:.2f}); stall resets a game in the others"
        f" {out['stall_resets_per_game_undeadlocked']:.1f} (SoccerBots"
        f" {SOCCERBOTS_64['stall_resets_per_game_undeadlocked']:.1f})"
    )
    print(
        f"  stall runs a game            {out['stall_runs_per_game']:.1f} (SoccerBots"
        f" {SOCCERBOTS_64['stall_runs_per_game']:.1f}; resets on consecutive steps counted once: the ball held"
        f" on the centre spot, put back every step)"
    )
    out["soccerbots_sized_sample_within_30pct"] = chance = {
        key: sample_chance(pairing_games, key, SOCCERBOTS[f"{key}_per_game"])
        for key in ("goals", "kicks", "stall_resets")
    }
    print(
        "  a 20-game sample like SoccerBots' (each pairing, two seeds, both ends) has its mean within 30% of"
        " the 20 games' figure with probability, drawn from these games: "
        + ", ".join(f"{key} {p:.2f}" for key, p in chance.items())
        + f"; drawn from SoccerBots' {n64}: "
        + ", ".join(f"{key} {p:.2f}" for key, p in SOCCERBOTS_64["sample_within_30pct"].items())
    )
    print("  speed histogram, % of steps (0-0.05, ..., 0.45-0.50 m/s)")
    print("    ours            " + " ".join(f"{100 * h:5.1f}" for h in out["speed_hist"]))
    print("    SoccerBots, 20  " + " ".join(f"{100 * h:5.1f}" for h in SOCCERBOTS["speed_hist"]))
    print(f"    SoccerBots, {n64} " + " ".join(f"{100 * h:5.1f}" for h in SOCCERBOTS_64["speed_hist"]))
    print(
        f"    total variation {out['speed_hist_tv']:.3f} from the 20 games' (sampled after the ball's own"
        f" update), {out['speed_hist_tv_soccerbots_64']:.3f} from the {n64} games' (at the end of the step, as ours)"
    )

    if args.mirror:
        out["mirror"] = {}
        print(
            f"\n{'mirror game':12s} {'goals':>11s} {'kicks':>11s} {'stall':>11s} {'clock':>9s} "
            f"{'still':>11s} {'push':>11s}   (ours / SoccerBots, 2 games)   goals' bound"
            f"   SoccerBots, 64 games: goals, their bound"
        )
        for k, team in enumerate(MIRRORS):
            base = len(pairing_games) + len(seeds) * k
            s = summary(results[base : base + len(seeds)])
            ref = SOCCERBOTS_MIRRORS[team]
            out["mirror"][team] = {
                key: s[key]
                for key in (
                    "goals_per_game",
                    "kicks_per_game",
                    "stall_resets_per_game",
                    "clock_resets_per_game",
                    "still_share",
                    "push_share",
                )
            }
            bound, within = within_goals_bound(s["goals_per_game"], ref[0])
            out["mirror"][team].update(goals_bound=bound, goals_within_bound=within)
            line = (
                f"{team:12s} {s['goals_per_game']:5.1f}/{ref[0]:<5.1f} {s['kicks_per_game']:5.0f}/{ref[1]:<5.0f}"
                f" {s['stall_resets_per_game']:5.1f}/{ref[2]:<5.1f} {s['clock_resets_per_game']:4.2f}/{ref[3]:<4.2f}"
                f" {s['still_share']:5.1%}/{ref[4]:<5.1%} {s['push_share']:5.1%}/{ref[5]:<5.1%}"
                f"   {bound[0]:.2f}-{bound[1]:.2f} {'within ' if within else 'OUTSIDE'}"
            )
            if team in SOCCERBOTS_64_MIRRORS:
                goals64 = SOCCERBOTS_64_MIRRORS[team]
                bound, within = within_goals_bound(s["goals_per_game"], goals64)
                out["mirror"][team].update(
                    goals_bound_soccerbots_64=bound, goals_within_bound_soccerbots_64=within
                )
                line += (
                    f"   {goals64:5.2f}, {bound[0]:.2f}-{bound[1]:.2f} {'within' if within else 'OUTSIDE'}"
                )
            print(line)
    out["wall_s"] = round(wall, 1)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
