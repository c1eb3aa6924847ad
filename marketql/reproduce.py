"""``marketsoccer reproduce``: the paper's experiment end to end, into one run folder and a page.

1. Table 1: MarketTeam against AIKHomoG and RIYTeam, ``games`` games each from both ends;
2. MarketQL trained against RIYTeam, the paper's moderate opponent (``marketql.train``);
3. Table 2: the trained MarketQL against both, on Table 1's seeds and ends;
4. significance: does MarketQL win by more than MarketTeam, its core? (a permutation test on the
   per-game goal differences, per opponent);
5. how MarketQL used its roles in the Table-2 games (``MarketQLTeam.stats``);
6. the results page (docs/results.md by default), every number beside the paper's.

Nothing finished is lost: each series appends game by game to a results file in the run folder,
and training checkpoints every round, so running the same command again continues where an
interrupted one stopped. The run folder remembers its options and refuses different ones.

Nothing here prints: ``run`` reports each stage's progress through ``stage`` (the command line
draws it as a progress bar) and what it passed over through ``warn``.
"""

from __future__ import annotations

import contextlib
import json
import math
import shutil
import subprocess
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from importlib.metadata import version
from pathlib import Path

import numpy as np

from configs import check, one_of, real, setting, whole
from soccer_env.config import PHYSICS

from experiments.runner import MAX_MINUTES, run_games, series_specs
from experiments.stats import permutation_test, summarise, t_quantile
from marketql.team import ROLE_NAMES, role_summary
from marketql.train import TrainConfig, checkpoint_path, read_run, train

OPPONENTS = {"aikhomog": "AIKHomoG", "riy": "RIYTeam"}
"""Our scripted opponents by the paper's names."""
PAPER = {
    "table1": {"aikhomog": (20, 5, 5, 51, 22), "riy": (20, 7, 3, 51, 17)},
    "table2": {"aikhomog": (23, 4, 3, 81, 30), "riy": (24, 4, 3, 82, 19)},
}
"""The paper's Tables 1 and 2: W, T, L, own scores, opponent scores over its 30 games."""
RESAMPLES = 20_000
CURVE = "marketql_learning_curve.png"

Stage = Callable[[str, int, int], contextlib.AbstractContextManager]
"""``stage(label, total, done)`` opens a stage of ``total`` steps, ``done`` of them already done;
it yields a function to call with the number done so far."""


@contextlib.contextmanager
def quiet_stage(label: str, total: int, done: int):
    yield lambda completed: None


@dataclass(frozen=True)
class ReproduceConfig:
    """The experiment's options; a run folder holds one experiment."""

    games: int = setting(30, "Games per opponent in each table (the paper: 30).", whole(ge=1, le=10**6))
    train_games: int = setting(60, "MarketQL's training games against RIYTeam.", whole(ge=1, le=10**7))
    minutes: float = setting(
        10.0, "Length of every game (TeamBots': 10 minutes).", real(gt=0, le=MAX_MINUTES)
    )
    seed: int = setting(0, "First seed of the tables and the training run's seed.", whole(ge=0))
    physics: str = setting(
        "soccerbots", "The field's physics for every game, training included.", one_of(*PHYSICS)
    )
    workers: int = setting(
        2,
        "Games in parallel; it shapes training too (a round's games start from the same weights).",
        whole(ge=1),
    )

    def __post_init__(self) -> None:
        check(self)

    def train_config(self) -> TrainConfig:
        return TrainConfig(
            opponent="riy",
            games=self.train_games,
            minutes=self.minutes,
            seed=self.seed,
            physics=self.physics,
            workers=self.workers,
        )


def claim_folder(out: Path, config: ReproduceConfig) -> None:
    """Record the experiment in ``out``, or check that ``out`` holds this same experiment."""
    stored_path = out / "reproduce.json"
    mine = asdict(config)
    if stored_path.exists():
        stored = json.loads(stored_path.read_text())
        for name, value in mine.items():
            if stored.get(name) != value:
                option = "--" + name.replace("_", "-")
                was = stored[name] if name in stored else "unset (written before the option existed)"
                raise ValueError(
                    f"{out} holds a reproduce with {option} {was} (not {value}): "
                    f"rerun with its options to resume it, or use another --out"
                )
        return
    out.mkdir(parents=True, exist_ok=True)
    stored_path.write_text(json.dumps(mine, indent=2) + "\n")


def difference_ci(a, b, level: float = 0.95) -> tuple[float, tuple[float, float]]:
    """mean(a) - mean(b) with Welch's confidence interval (degrees of freedom rounded down, so
    the interval errs wide)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    diff = float(a.mean() - b.mean())
    if min(a.size, b.size) < 2:
        return diff, (-math.inf, math.inf)
    va, vb = a.var(ddof=1) / a.size, b.var(ddof=1) / b.size
    if va + vb == 0:
        return diff, (diff, diff)
    df = (va + vb) ** 2 / (va**2 / (a.size - 1) + vb**2 / (b.size - 1))
    half = t_quantile(0.5 + level / 2, max(1, math.floor(df))) * math.sqrt(va + vb)
    return diff, (diff - half, diff + half)


def series(
    team: str,
    opponent: str,
    config: ReproduceConfig,
    results: Path,
    label: str,
    stage: Stage,
    warn: Callable[[str], None],
    team_kwargs: dict | None = None,
) -> tuple[list, int, int]:
    """One table row's games: (results of the finished games, games resumed, games failed)."""
    specs = series_specs(
        team,
        opponent,
        config.games,
        config.seed,
        config.minutes,
        team_kwargs,
        config.train_config().field_config,
    )
    count = [0]

    def advance(spec, result):
        count[0] += 1
        step(count[0])

    with stage(label, len(specs), 0) as step:
        report = run_games(specs, workers=config.workers, results_path=results, on_result=advance)
    for line in report.skipped:
        warn(line)
    for key, error in report.failed.items():
        warn(f"game {key} failed after retries: {error}")
    played = [r for r in report.results if r is not None]
    if not played:
        raise RuntimeError(f"no game of {label} finished: see the errors above")
    return played, report.resumed, len(report.failed)


def train_marketql(
    config: ReproduceConfig, run: Path, stage: Stage, warn: Callable[[str], None]
) -> tuple[list[dict], int]:
    """Train (or continue training) MarketQL in ``run``; its records and the games resumed."""
    resume = (run / "config.json").exists()
    done = read_run(run)[2] if resume else 0
    with stage("training MarketQL v riy", config.train_games, done) as step:
        records = train(
            config.train_config(),
            run,
            resume=resume,
            on_warning=warn,
            on_game=lambda record: step(record["game"] + 1),
        )
    return records, done


def code_version() -> str:
    """The package version and, in a git checkout, the commit (and whether it had local changes)."""
    here = Path(__file__).resolve().parent.parent
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], cwd=here, capture_output=True, text=True, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=here,
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return f"marketsoccer {version('marketsoccer')}"
    return f"marketsoccer {version('marketsoccer')}, commit {commit}" + (
        " with uncommitted changes" if dirty else ""
    )


def run(
    config: ReproduceConfig,
    out: Path,
    docs: Path,
    command: str,
    stage: Stage = quiet_stage,
    warn: Callable[[str], None] = lambda message: None,
) -> dict:
    """The whole experiment (resuming whatever ``out`` already holds); writes ``docs`` and returns
    everything on it as one JSON-able dict."""
    start = time.perf_counter()
    out = Path(out)
    claim_folder(out, config)
    resumed = {"games": 0, "training_games": 0}
    failed = 0
    tables: dict[str, dict[str, list]] = {"table1": {}, "table2": {}}
    for opponent, paper_name in OPPONENTS.items():
        played, r, f = series(
            "market",
            opponent,
            config,
            out / f"table1_{opponent}.jsonl",
            f"Table 1: MarketTeam v {paper_name}",
            stage,
            warn,
        )
        tables["table1"][opponent] = played
        resumed["games"] += r
        failed += f

    train_run = out / "train"
    records, resumed["training_games"] = train_marketql(config, train_run, stage, warn)
    checkpoint = checkpoint_path(train_run, config.train_games)
    for opponent, paper_name in OPPONENTS.items():
        played, r, f = series(
            "marketql",
            opponent,
            config,
            out / f"table2_{opponent}.jsonl",
            f"Table 2: MarketQL v {paper_name}",
            stage,
            warn,
            {"checkpoint": str(checkpoint)},
        )
        tables["table2"][opponent] = played
        resumed["games"] += r
        failed += f

    report = {
        "command": command,
        "code": code_version(),
        "config": asdict(config),
        "run_folder": str(out),
        "train_config": asdict(config.train_config()),
        "checkpoint": str(checkpoint),
        "resumed": resumed,
        "failed_games": failed,
        "tables": {
            name: {
                opp: {
                    **summarise(rows).to_dict(),
                    "paper": dict(
                        zip(("wins", "ties", "losses", "goals_for", "goals_against"), PAPER[name][opp])
                    ),
                }
                for opp, rows in by_opponent.items()
            }
            for name, by_opponent in tables.items()
        },
        "significance": {},
        "roles": {opp: role_summary([r.home_stats for r in rows]) for opp, rows in tables["table2"].items()},
        "training": {
            "games": len(records),
            "goals_for": sum(r["goals_for"] for r in records),
            "goals_against": sum(r["goals_against"] for r in records),
            "last_10_mean_goal_difference": float(np.mean([r["goal_difference"] for r in records[-10:]])),
        },
    }
    report["roles"]["both"] = role_summary([r.home_stats for rows in tables["table2"].values() for r in rows])
    for opponent in OPPONENTS:
        ql = [r.goal_difference for r in tables["table2"][opponent]]
        mt = [r.goal_difference for r in tables["table1"][opponent]]
        diff, ci = difference_ci(ql, mt)
        report["significance"][opponent] = {
            "difference": diff,
            "ci95": ci,
            "p": permutation_test(ql, mt, resamples=RESAMPLES, seed=config.seed),
        }
    report["wall_seconds"] = time.perf_counter() - start
    write_page(docs, report, train_run / "learning_curve.png")
    return report


# ---------------------------------------------------------------------- the page
def _ci(lo: float, hi: float) -> str:
    return "[-inf, inf]" if math.isinf(lo) else f"[{lo:+.2f}, {hi:+.2f}]"


def _duration(seconds: float) -> str:
    minutes, s = divmod(round(seconds), 60)
    hours, minutes = divmod(minutes, 60)
    return f"{hours} h {minutes} min {s} s" if hours else f"{minutes} min {s} s" if minutes else f"{s} s"


def _table(rows: dict) -> list[str]:
    lines = [
        "| Opponent | W | T | L | Own scores | Opponent scores | mean goal difference [95% CI] "
        "| paper: W-T-L | paper: scores |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for opponent, s in rows.items():
        p = s["paper"]
        lines.append(
            f"| {OPPONENTS[opponent]} | {s['wins']} | {s['ties']} | {s['losses']} | {s['goals_for']} "
            f"| {s['goals_against']} | {s['mean_goal_difference']:+.2f} {_ci(*s['ci95'])} "
            f"| {p['wins']}-{p['ties']}-{p['losses']} | {p['goals_for']}:{p['goals_against']} |"
        )
    return lines


def _verdict(sig: dict) -> str:
    if sig["p"] < 0.05:
        return "MarketQL wins by more (p < 0.05)"
    if sig["difference"] > 0:
        return "MarketQL wins by more here, but not significantly"
    return "MarketQL does not win by more"


def write_page(path: Path, report: dict, curve: Path) -> None:
    """The results page, with the learning curve copied beside it (``img/``)."""
    path = Path(path)
    image = path.parent / "img" / CURVE
    image.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(curve, image)
    c, t = report["config"], report["train_config"]
    resumed = report["resumed"]
    timing = f"{_duration(report['wall_seconds'])} with {c['workers']} workers"
    if resumed["games"] or resumed["training_games"]:
        timing += (
            f" (this invocation only: {resumed['games']} games and {resumed['training_games']} "
            f"training games were resumed from an earlier, interrupted one)"
        )
    lines = [
        "# Reproducing the paper: MarketTeam and MarketQL",
        "",
        "Written by `marketsoccer reproduce` (marketql/reproduce.py); run the command again to regenerate it.",
        "The paper's numbers are copied from its Tables 1 and 2; everything else is measured here.",
        "",
        f"- Command: `{report['command']}`",
        f"- Wall time: {timing}",
        f"- Code: {report['code']}",
        f"- Protocol: against each opponent {c['games']} games of {c['minutes']:g} simulated minutes; game i "
        f"uses seed {c['seed']} + i // 2 and the ends alternate, so each seed is played from both ends. "
        "Table 2 replays Table 1's seeds and ends. The paper played 30 TeamBots games per opponent.",
        f"- Run folder: `{report['run_folder']}` (every game's result, the training run, its checkpoints)",
    ]
    if report["failed_games"]:
        lines.append(
            f"- **{report['failed_games']} games failed** after retries and are missing from the tables."
        )
    lines += [
        "",
        "## Table 1: MarketTeam (`market`)",
        "",
        *_table(report["tables"]["table1"]),
        "",
        "## Table 2: MarketQL (`marketql`, trained below)",
        "",
        *_table(report["tables"]["table2"]),
        "",
        "The paper's Table 2 RIYTeam row, 24-4-3, adds up to 31 games, not 30.",
        "",
        "## Does MarketQL win by more than MarketTeam?",
        "",
        "Per opponent, the goal differences of MarketQL's games (Table 2) against MarketTeam's "
        f"(Table 1): the difference of the means with Welch's 95% interval, and the one-sided p-value "
        f"of a permutation test ({RESAMPLES:,} relabellings) that MarketQL's mean is the larger by chance.",
        "",
        "| Opponent | MarketQL mean GD | MarketTeam mean GD | difference [95% CI] | p | reading |",
        "| --- | ---: | ---: | ---: | ---: | --- |",
    ]
    for opponent, sig in report["significance"].items():
        ql, mt = report["tables"]["table2"][opponent], report["tables"]["table1"][opponent]
        lines.append(
            f"| {OPPONENTS[opponent]} | {ql['mean_goal_difference']:+.2f} {_ci(*ql['ci95'])} "
            f"| {mt['mean_goal_difference']:+.2f} {_ci(*mt['ci95'])} | {sig['difference']:+.2f} "
            f"{_ci(*sig['ci95'])} | {sig['p']:.4f} | {_verdict(sig)} |"
        )
    tr = report["training"]
    lines += [
        "",
        "## Training MarketQL",
        "",
        f"Training games against RIYTeam: {tr['games']}, with {tr['goals_for']} goals for and "
        f"{tr['goals_against']} against; mean goal difference over the last {min(10, tr['games'])}: "
        f"{tr['last_10_mean_goal_difference']:+.2f}. "
        f"Table 2 plays the final checkpoint, `{report['checkpoint']}`, greedily.",
        "",
        f"![MarketQL learning curve](img/{CURVE})",
        "",
        "| TrainConfig | value |",
        "| --- | --- |",
        *(f"| {name} | {value} |" for name, value in t.items()),
        "",
        "## How MarketQL used its roles (Table-2 games)",
        "",
        "Per decision, the roles the learner gave the passive players (the market's goalie and primary "
        "attacker excluded). MarketTeam never gives one role to two players: its assignment is a "
        'permutation. The paper: "While our team is attacking, RL decides to assign two players as '
        'secondary attackers", and it "learned to assign a second defender ... when the team needs a '
        "more defensive behavior\". Attack: the ball in the opponents' half; defence: in the own half.",
        "",
        "| Opponent | situation | decisions | two passive players share a role | "
        + " | ".join(f"two or more {r}" for r in ROLE_NAMES)
        + " | "
        + " | ".join(f"share {r}" for r in ROLE_NAMES)
        + " |",
        "| --- | --- | ---: | ---: | " + " | ".join(["---:"] * 2 * len(ROLE_NAMES)) + " |",
    ]
    for opponent, by_situation in report["roles"].items():
        name = OPPONENTS.get(opponent, "both")
        for situation, s in by_situation.items():
            lines.append(
                f"| {name} | {situation} | {s['decisions']} | {s['shared_role']:.1%} | "
                + " | ".join(f"{s['doubled'][r]:.1%}" for r in ROLE_NAMES)
                + " | "
                + " | ".join(f"{s['role_share'][r]:.1%}" for r in ROLE_NAMES)
                + " |"
            )
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n")


__all__ = ["OPPONENTS", "PAPER", "ReproduceConfig", "difference_ci", "run", "write_page"]
