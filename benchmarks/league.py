"""The TeamBots league, ours beside the original's: standings, goals, every pairing.

    SDL_VIDEODRIVER=dummy .venv/bin/python benchmarks/league.py --results runs/league.jsonl \\
        [--play] [--seeds 4] [--workers 2] [--markdown docs-table.md]

``--play`` first plays (or resumes) our league into --results: ``marketsoccer tournament --league
classic --seeds N --mirror`` (every classic team, each pair once a seed from both ends). The
original's games are benchmarks/data/league_original.csv (TeamBots 2.0e run headless, seeds 1-4,
every ordered pair). Measures, as the league issue states them:

- standings: Kendall's tau between the two tables' orders (points, then goal difference);
- goals a game over all non-mirror games, ours over the original's;
- per-pairing goal ratio: for every ordered pair (team, opponent), (our goals a game + 0.5) over
  (the original's + 0.5), so scoreless pairings count; the rms of the log ratios, as a factor;
- per pairing, a Mann-Whitney test of the goal differences (the first team's view): how many have
  p < 0.05.

Beside each, what chance alone gives: the same measure between two samples of the sizes compared,
drawn from each pairing's pooled games (ours and the original's together), 200 times: its median
and 90% range. A measure within that range is as close as two runs of one simulator get. The last
line is JSON.
"""

from __future__ import annotations

import argparse
import csv
import itertools
import json
import math
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np
from scipy import stats

ORIGINAL = Path(__file__).resolve().parent / "data" / "league_original.csv"
RESAMPLES = 200


def original_games() -> list[tuple[str, str, int, int]]:
    """(west, east, west goals, east goals) of the original's games."""
    with ORIGINAL.open() as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        return [(r["west"], r["east"], int(r["west_goals"]), int(r["east_goals"])) for r in rows]


def our_games(path: Path) -> list[tuple[str, str, int, int]]:
    """(west, east, west goals, east goals) of a tournament's results file."""
    out = []
    for line in path.read_text().splitlines():
        r = json.loads(line)["result"]
        (h, a), home_west = r["score"], r["home_side"] == "west"
        out.append((r["home"], r["away"], h, a) if home_west else (r["away"], r["home"], a, h))
    return out


def pairings(games) -> dict[tuple[str, str], list[tuple[int, int]]]:
    """Unordered pairing (a, b), a < b, to its games as (a's goals, b's goals); mirrors left out."""
    out = defaultdict(list)
    for west, east, wg, eg in games:
        if west == east:
            continue
        a, b = sorted((west, east))
        out[(a, b)].append((wg, eg) if west == a else (eg, wg))
    return out


def table(by_pair) -> dict[str, dict]:
    """Each team's record: played, won, tied, lost, goals for and against, points."""
    rows = defaultdict(lambda: dict(P=0, W=0, T=0, L=0, GF=0, GA=0))
    for (a, b), games in by_pair.items():
        for ga, gb in games:
            for me, gf, gagainst in ((a, ga, gb), (b, gb, ga)):
                r = rows[me]
                r["P"] += 1
                r["GF"] += gf
                r["GA"] += gagainst
                r["W" if gf > gagainst else "T" if gf == gagainst else "L"] += 1
    for r in rows.values():
        r["Pts"] = 3 * r["W"] + r["T"]
    return dict(rows)


def order(rows: dict) -> list[str]:
    return sorted(rows, key=lambda t: (-rows[t]["Pts"], rows[t]["GA"] - rows[t]["GF"], -rows[t]["GF"], t))


def measures(ours, theirs) -> dict:
    """The league issue's four measures between two sets of pairings."""
    pairs = sorted(set(ours) & set(theirs))
    a, b = table({p: ours[p] for p in pairs}), table({p: theirs[p] for p in pairs})
    teams = order(b)
    tau = stats.kendalltau([order(a).index(t) for t in teams], range(len(teams))).statistic
    goals = [sum(sum(map(sum, d[p])) for p in pairs) / sum(len(d[p]) for p in pairs) for d in (ours, theirs)]
    logs, p_values = [], []
    for p in pairs:
        x, y = np.array(ours[p], float), np.array(theirs[p], float)
        for side in (0, 1):
            logs.append(math.log((x[:, side].mean() + 0.5) / (y[:, side].mean() + 0.5)))
        dx, dy = x[:, 0] - x[:, 1], y[:, 0] - y[:, 1]
        same = np.array_equal(np.sort(dx), np.sort(dy)) or (np.ptp(np.r_[dx, dy]) == 0)
        p_values.append(1.0 if same else stats.mannwhitneyu(dx, dy, alternative="two-sided").pvalue)
    return {
        "kendall_tau": float(tau),
        "goals_ratio": goals[0] / goals[1],
        "rms_factor": math.exp(math.sqrt(np.mean(np.square(logs)))),
        "mann_whitney_below_05": int(sum(p < 0.05 for p in p_values)),
        "pairings": len(pairs),
    }


def chance(ours, theirs, rng, resamples: int = RESAMPLES) -> dict:
    """Each measure's median and 90% range between two samples of the compared sizes drawn from
    each pairing's pooled games."""
    draws = []
    for _ in range(resamples):
        x, y = {}, {}
        for p in sorted(set(ours) & set(theirs)):  # sorted: set order changes with the hash seed
            pool = ours[p] + theirs[p]
            pick = rng.integers(0, len(pool), len(ours[p]) + len(theirs[p]))
            x[p] = [pool[i] for i in pick[: len(ours[p])]]
            y[p] = [pool[i] for i in pick[len(ours[p]) :]]
        draws.append(measures(x, y))
    return {
        key: [float(np.percentile([d[key] for d in draws], q)) for q in (5, 50, 95)]
        for key in ("kendall_tau", "goals_ratio", "rms_factor", "mann_whitney_below_05")
    }


def markdown(ours_pairs, theirs_pairs, found: dict, by_chance: dict) -> str:
    """The two leagues' tables on the pairings both played, the measures, every pairing, and then
    our whole league with the teams the original has not (the market teams, RIYTeam)."""
    common = sorted(set(ours_pairs) & set(theirs_pairs))
    a, b = table({p: ours_pairs[p] for p in common}), table({p: theirs_pairs[p] for p in common})
    lines = [
        "| # | team | ours W-T-L | ours GF:GA | ours pts | original # | original W-T-L | original GF:GA | original pts |",
        "| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    theirs_order = order(b)
    for i, t in enumerate(order(a), 1):
        r, s = a[t], b.get(t)
        lines.append(
            f"| {i} | {t} | {r['W']}-{r['T']}-{r['L']} | {r['GF']}:{r['GA']} | {r['Pts']} | "
            + (
                f"{theirs_order.index(t) + 1} | {s['W']}-{s['T']}-{s['L']} | {s['GF']}:{s['GA']} | {s['Pts']} |"
                if s
                else "- | - | - | - |"
            )
        )
    lines += ["", "| measure | ours v original | chance: median [90% range] |", "| --- | ---: | ---: |"]
    for key, label in (
        ("kendall_tau", "standings, Kendall's tau"),
        ("goals_ratio", "goals a game, ours / original"),
        ("rms_factor", "per-pairing goal ratio, rms factor"),
        ("mann_whitney_below_05", f"pairings at Mann-Whitney p < 0.05 (of {found['pairings']})"),
    ):
        lo, mid, hi = by_chance[key]
        lines.append(f"| {label} | {found[key]:.3f} | {mid:.3f} [{lo:.3f}, {hi:.3f}] |")
    lines += [
        "",
        "| pairing | ours: goals a game | original | Mann-Whitney p |",
        "| --- | ---: | ---: | ---: |",
    ]
    for p in common:
        x, y = np.array(ours_pairs[p], float), np.array(theirs_pairs[p], float)
        dx, dy = x[:, 0] - x[:, 1], y[:, 0] - y[:, 1]
        pv = 1.0 if np.ptp(np.r_[dx, dy]) == 0 else stats.mannwhitneyu(dx, dy).pvalue
        lines.append(
            f"| {p[0]} v {p[1]} | {x[:, 0].mean():.2f}-{x[:, 1].mean():.2f} | {y[:, 0].mean():.2f}-{y[:, 1].mean():.2f} | {pv:.3f} |"
        )
    everyone = table(ours_pairs)
    if len(everyone) > len(a):
        lines += [
            "",
            "| # | team (our whole league) | W-T-L | GF:GA | pts |",
            "| ---: | --- | ---: | ---: | ---: |",
        ]
        for i, t in enumerate(order(everyone), 1):
            r = everyone[t]
            name = t if t in b else f"{t} (not in the original's)"
            lines.append(f"| {i} | {name} | {r['W']}-{r['T']}-{r['L']} | {r['GF']}:{r['GA']} | {r['Pts']} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--results", required=True, help="our league's results file (marketsoccer tournament --results)"
    )
    ap.add_argument("--play", action="store_true", help="play (or resume) our league into --results first")
    ap.add_argument("--seeds", type=int, default=4)
    ap.add_argument("--minutes", type=float, default=10.0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--markdown", default=None, help="write the tables as markdown here")
    ap.add_argument("--resamples", type=int, default=RESAMPLES, help="draws of the chance reference")
    args = ap.parse_args()
    results = Path(args.results)
    if args.play:
        command = [sys.executable, "-m", "cli.main", "tournament", "--league", "classic", "--mirror"]
        command += [
            "--seeds",
            str(args.seeds),
            "--minutes",
            str(args.minutes),
            "--workers",
            str(args.workers),
        ]
        subprocess.run([*command, "--results", str(results), "--json"], check=True, stdout=subprocess.DEVNULL)
    ours, theirs = pairings(our_games(results)), pairings(original_games())
    found = measures(ours, theirs)
    by_chance = chance(ours, theirs, np.random.default_rng(0), args.resamples)
    text = markdown(ours, theirs, found, by_chance)
    if args.markdown:
        Path(args.markdown).write_text(text)
    print(text)
    common = [ours[p] for p in sorted(set(ours) & set(theirs))]
    goals_ours = sum(map(sum, itertools.chain(*common))) / sum(map(len, common))
    print(json.dumps({**found, "goals_a_game": goals_ours, "chance": by_chance}))


if __name__ == "__main__":
    main()
