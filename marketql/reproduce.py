"""``marketsoccer reproduce``: the paper's experiment end to end, into one run folder and a page.

1. Table 1: MarketTeam (the paper's reading, ``market``) and its named variants against AIKHomoG
   and RIYTeam, ``games`` games each from both ends;
2. MarketQL trained (``marketql.train``: ``seeds`` learners, the learning curves over them);
3. Table 2: the first seed's trained MarketQL against both, on Table 1's seeds and ends;
4. significance: does MarketQL win by more than MarketTeam? (a one-sided permutation test on the
   per-game goal differences, per opponent);
5. MarketQL against MarketTeam head to head, and both against the strongest teams we have;
6. how MarketQL used its roles in the Table-2 games (``MarketQLTeam.stats``);
7. the results page (docs/results.md by default), every number beside the paper's.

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

from configs import Rule, check, one_of, real, setting, whole
from soccer_env.config import PHYSICS, FieldConfig
from soccer_env.teams import team_spec

from experiments.runner import MAX_MINUTES, run_games, series_specs
from experiments.stats import difference_ci, permutation_test, summarise
from marketql.roles import ROLE_NAMES, role_summary
from marketql.train import TrainConfig, evaluate, latest_checkpoint, read_metrics, seed_dir, train

OPPONENTS = {"aikhomog": "AIKHomoG", "riy": "RIYTeam"}
"""Our scripted opponents by the paper's names."""
PAPER = {
    "table1": {"aikhomog": (20, 5, 5, 51, 22), "riy": (20, 7, 3, 51, 17)},
    "table2": {"aikhomog": (23, 4, 3, 81, 30), "riy": (24, 4, 3, 82, 19)},
}
"""The paper's Tables 1 and 2: W, T, L, own scores, opponent scores over its 30 games."""
RESAMPLES = 20_000
CURVE = "marketql_learning_curve.png"
NAMES = Rule(lambda v: isinstance(v, str), "team names separated by commas (or nothing)")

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
    minutes: float = setting(
        10.0, "Length of every game (TeamBots': 10 minutes).", real(ge=0.05, le=MAX_MINUTES)
    )
    seed: int = setting(0, "First seed of the tables; game i uses seed + i // 2.", whole(ge=0, le=99))
    physics: str = setting(
        "soccerbots", "The field's physics for every game, training included.", one_of(*PHYSICS)
    )
    workers: int = setting(2, "Games played in parallel processes (changes no result).", whole(ge=1, le=4096))
    train_games: int = setting(
        0, "Training games of each seed (0: TrainConfig's default).", whole(ge=0, le=10**6)
    )
    train_seeds: int = setting(0, "Learners trained (0: TrainConfig's default).", whole(ge=0, le=100))
    variants: str = setting("market-restart", "MarketTeam's named variants that Table 1 also plays.", NAMES)
    strongest: str = setting(
        "matti,dooghomo,sib", "The strongest league teams both market teams also play (docs/teams.md).", NAMES
    )

    def __post_init__(self) -> None:
        check(self)

    def check_teams(self) -> None:
        """Every team named is registered (a ValueError naming the unknown one), before any game."""
        for name in (*self.names("variants"), *self.names("strongest")):
            team_spec(name)
        self.train_config().check_teams()

    def train_config(self) -> TrainConfig:
        extra = {"games": self.train_games} if self.train_games else {}
        extra |= {"seeds": self.train_seeds} if self.train_seeds else {}
        return TrainConfig(minutes=self.minutes, physics=self.physics, **extra)

    def names(self, field: str) -> list[str]:
        return [n.strip() for n in getattr(self, field).split(",") if n.strip()]


def claim_folder(out: Path, config: ReproduceConfig) -> None:
    """Record the experiment in ``out``, or check that ``out`` holds this same experiment."""
    stored_path = out / "reproduce.json"
    mine = asdict(config)
    if stored_path.exists():
        stored = json.loads(stored_path.read_text())
        for name, value in mine.items():
            if stored.get(name) != value and name != "workers":  # workers change no game
                option = "--" + name.replace("_", "-")
                was = stored[name] if name in stored else "unset (written before the option existed)"
                raise ValueError(
                    f"{out} holds a reproduce with {option} {was} (not {value}): "
                    f"rerun with its options to resume it, or use another --out"
                )
        return
    out.mkdir(parents=True, exist_ok=True)
    stored_path.write_text(json.dumps(mine, indent=2) + "\n")


class Experiment:
    """One reproduce run: its config, folder, progress and warnings, and the series it plays."""

    def __init__(self, config: ReproduceConfig, out: Path, stage: Stage, warn: Callable[[str], None]):
        self.config, self.out, self.stage, self.warn = config, Path(out), stage, warn
        self.resumed = self.failed = self.resumed_training = 0

    def series(self, team: str, opponent: str, name: str, team_kwargs: dict | None = None) -> list:
        """One table row's games (results in spec order, failed games left out)."""
        c = self.config
        specs = series_specs(
            team, opponent, c.games, c.seed, c.minutes, team_kwargs, FieldConfig(physics=c.physics)
        )
        count = [0]
        with self.stage(f"{name}: {team} v {opponent}", len(specs), 0) as step:

            def advance(spec, result):
                count[0] += 1
                step(count[0])

            report = run_games(
                specs, workers=c.workers, results_path=self.out / f"{name}.jsonl", on_result=advance
            )
        for line in report.skipped:
            self.warn(line)
        for key, error in report.failed.items():
            self.warn(f"game {key} failed after retries: {error}")
        self.resumed += report.resumed
        self.failed += len(report.failed)
        played = [r for r in report.results if r is not None]
        if not played:
            raise RuntimeError(f"no game of {team} v {opponent} finished: see the errors above")
        return played

    def train(self) -> tuple[TrainConfig, dict]:
        """Train (or continue training) MarketQL in out/train, then its learning curves."""
        run, config = self.out / "train", self.config.train_config()
        resume = (run / "config.json").exists()
        total = config.games * config.seeds
        if resume:  # training games an earlier invocation finished (their lines in metrics.jsonl)
            lines = (seed_dir(run, k) / "metrics.jsonl" for k in range(config.seeds))
            self.resumed_training = sum(len(p.read_text().splitlines()) for p in lines if p.exists())
        done = [0] * config.seeds
        with self.stage("training MarketQL", total, 0) as step:

            def on_game(seed_index, record):
                done[seed_index] = record["game"] + 1
                step(sum(done))

            train(
                config if not resume else None,
                run,
                resume=resume,
                on_game=on_game,
                on_warning=self.warn,
                processes=self.config.workers,
            )
        points = config.curve_games()
        with self.stage("learning curves", points, 0) as step:
            count = [0]

            def advance(spec, result):
                count[0] += 1
                step(count[0])

            curve = evaluate(config, run, workers=self.config.workers, on_result=advance, warn=self.warn)
        return config, curve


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
    start, code = time.perf_counter(), code_version()  # the code that plays, not the one at the end
    out = Path(out)
    config.check_teams()
    claim_folder(out, config)
    x = Experiment(config, out, stage, warn)
    teams = ["market", *config.names("variants")]
    table1 = {team: {opp: x.series(team, opp, "table1") for opp in OPPONENTS} for team in teams}
    train_config, curve = x.train()
    checkpoint = {"checkpoint": str(latest_checkpoint(out / "train", 0))}
    table2 = {opp: x.series("marketql", opp, "table2", checkpoint) for opp in OPPONENTS}
    head_to_head = x.series("marketql", "market", "head_to_head", checkpoint)
    strongest = {
        team: {
            opp: x.series(team, opp, "strongest", checkpoint if team == "marketql" else None)
            for opp in config.names("strongest")
        }
        for team in ("market", "marketql")
    }
    report = {
        "command": command,
        "code": code,
        "config": asdict(config),
        "run_folder": str(out),
        "train_config": asdict(train_config),
        "checkpoint": checkpoint["checkpoint"],
        "resumed_games": x.resumed,
        "resumed_training_games": x.resumed_training,
        "failed_games": x.failed,
        "table1": {
            team: {opp: row(rows, PAPER["table1"][opp]) for opp, rows in by.items()}
            for team, by in table1.items()
        },
        "table2": {opp: row(rows, PAPER["table2"][opp]) for opp, rows in table2.items()},
        "significance": {
            opp: significance(table2[opp], table1["market"][opp], config.seed) for opp in OPPONENTS
        },
        "head_to_head": summarise(head_to_head).to_dict(),
        "strongest": {
            team: {opp: summarise(rows).to_dict() for opp, rows in by.items()}
            for team, by in strongest.items()
        },
        "roles": {opp: role_summary([r.home_stats for r in rows]) for opp, rows in table2.items()},
        "curve": curve,
        "training": training_summary(out / "train", train_config),
    }
    report["roles"]["both"] = role_summary([r.home_stats for rows in table2.values() for r in rows])
    report["wall_seconds"] = time.perf_counter() - start
    write_page(docs, report, out / "train" / "learning_curve.png")
    return report


def row(results: list, paper: tuple) -> dict:
    return {
        **summarise(results).to_dict(),
        "paper": dict(zip(("wins", "ties", "losses", "goals_for", "goals_against"), paper)),
    }


def significance(marketql: list, market: list, seed: int) -> dict:
    """Does MarketQL win by more than MarketTeam, on the same seeds and ends?"""
    ql, mt = [r.goal_difference for r in marketql], [r.goal_difference for r in market]
    diff, ci = difference_ci(ql, mt)
    return {"difference": diff, "ci95": ci, "p": permutation_test(ql, mt, resamples=RESAMPLES, seed=seed)}


def training_summary(run: Path, config: TrainConfig) -> dict:
    """Each seed's training games: goals, and the last ten's mean goal difference."""
    out = {}
    for k in range(config.seeds):
        records = read_metrics(run, k, config.games)
        last = [r["goal_difference"] for r in records[-10:]]
        out[str(k)] = {
            "games": len(records),
            "goals_for": sum(r["goals_for"] for r in records),
            "goals_against": sum(r["goals_against"] for r in records),
            "last_10_mean_goal_difference": sum(last) / max(len(last), 1),
        }
    return out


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


# ---------------------------------------------------------------------- the page
def _ci(lo: float, hi: float) -> str:
    return "[-inf, inf]" if math.isinf(lo) else f"[{lo:+.2f}, {hi:+.2f}]"


def _duration(seconds: float) -> str:
    minutes, s = divmod(round(seconds), 60)
    hours, minutes = divmod(minutes, 60)
    return f"{hours} h {minutes} min {s} s" if hours else f"{minutes} min {s} s" if minutes else f"{s} s"


def _table(rows: dict, paper: bool = True) -> list[str]:
    head = "| Opponent | W | T | L | Own scores | Opponent scores | mean goal difference [95% CI] |"
    rule = "| --- | ---: | ---: | ---: | ---: | ---: | ---: |"
    lines = [
        head + (" paper: W-T-L | paper: scores |" if paper else ""),
        rule + (" ---: | ---: |" if paper else ""),
    ]
    for opponent, s in rows.items():
        line = (
            f"| {OPPONENTS.get(opponent, opponent)} | {s['wins']} | {s['ties']} | {s['losses']} | {s['goals_for']} "
            f"| {s['goals_against']} | {s['mean_goal_difference']:+.2f} {_ci(*s['ci95'])} |"
        )
        if paper:
            p = s["paper"]
            line += f" {p['wins']}-{p['ties']}-{p['losses']} | {p['goals_for']}:{p['goals_against']} |"
        lines.append(line)
    return lines


def _verdict(sig: dict) -> str:
    if sig["p"] < 0.05:
        return "MarketQL wins by more (p < 0.05)"
    if sig["difference"] > 0:
        return "MarketQL wins by more here, but not significantly"
    return "MarketQL does not win by more"


def header_section(report: dict) -> list[str]:
    c = report["config"]
    timing = f"{_duration(report['wall_seconds'])} with {c['workers']} workers"
    resumed = [
        f"{report[key]} {what}"
        for key, what in (("resumed_games", "games"), ("resumed_training_games", "training games"))
        if report.get(key)
    ]
    if resumed:
        timing += f" (this invocation; {' and '.join(resumed)} had been played by an earlier one)"
    lines = [
        "# Reproducing the paper: MarketTeam and MarketQL",
        "",
        "Written by `marketsoccer reproduce` (marketql/reproduce.py); run the command again to regenerate it.",
        "The paper's numbers are copied from its Tables 1 and 2; everything else is measured here.",
        "",
        f"- Command: `{report['command']}`",
        f"- Wall time: {timing}",
        f"- Code: {report['code']}",
        f"- Protocol: against each opponent {c['games']} games of {c['minutes']:g} simulated minutes; game i uses seed "
        f"{c['seed']} + i // 2 and the ends alternate, so each seed is played from both ends. Every other table "
        "replays Table 1's seeds and ends. The paper played 30 TeamBots games per opponent.",
        f"- Run folder: `{report['run_folder']}` (every game's result, the training run, its checkpoints)",
    ]
    if report["failed_games"]:
        lines.append(
            f"- **{report['failed_games']} games failed** after retries and are missing from the tables."
        )
    return lines


def tables_section(report: dict) -> list[str]:
    lines = []
    for team, rows in report["table1"].items():
        name = "the paper's reading, the default" if team == "market" else "a named variant (docs/market.md)"
        lines += ["", f"## Table 1: MarketTeam (`{team}`, {name})", "", *_table(rows)]
    lines += ["", "## Table 2: MarketQL (`marketql`, trained below: the first seed's last checkpoint)", ""]
    lines += [
        *_table(report["table2"]),
        "",
        "The paper's Table 2 RIYTeam row, 24-4-3, adds up to 31 games, not 30.",
    ]
    return lines


def significance_section(report: dict) -> list[str]:
    lines = [
        "",
        "## Does MarketQL win by more than MarketTeam?",
        "",
        "Per opponent, the goal differences of MarketQL's games (Table 2) against MarketTeam's (Table 1, "
        "`market`): the difference of the means with Welch's 95% interval, and the one-sided p-value of a "
        f"permutation test ({RESAMPLES:,} relabellings) that MarketQL's mean is the larger by chance.",
        "",
        "| Opponent | MarketQL mean GD | MarketTeam mean GD | difference [95% CI] | p | reading |",
        "| --- | ---: | ---: | ---: | ---: | --- |",
    ]
    for opponent, sig in report["significance"].items():
        ql, mt = report["table2"][opponent], report["table1"]["market"][opponent]
        lines.append(
            f"| {OPPONENTS[opponent]} | {ql['mean_goal_difference']:+.2f} {_ci(*ql['ci95'])} "
            f"| {mt['mean_goal_difference']:+.2f} {_ci(*mt['ci95'])} | {sig['difference']:+.2f} "
            f"{_ci(*sig['ci95'])} | {sig['p']:.4f} | {_verdict(sig)} |"
        )
    h = report["head_to_head"]
    lines += [
        "",
        "## MarketQL against MarketTeam, head to head",
        "",
        "Learned role assignment against the market's own, on the same plays: MarketQL at home.",
        "",
        *_table({"market": h}, paper=False),
    ]
    for team, rows in report["strongest"].items():
        lines += ["", f"## `{team}` against the strongest teams we have", "", *_table(rows, paper=False)]
    return lines


def training_section(report: dict) -> list[str]:
    t = report["train_config"]
    lines = [
        "",
        "## Training MarketQL",
        "",
        f"{t['seeds']} learners (seeds {t['seed']}-{t['seed'] + t['seeds'] - 1}), {t['games']} training games each "
        f"against {t['opponents']}. Every {t['eval_every']} games each one's greedy policy played {t['eval_games']} "
        f"games against each of {t['eval_opponents']} on held-out seeds: the curve is their mean with a 95% band "
        "across seeds (docs/training.md).",
        "",
        f"![MarketQL learning curve](img/{CURVE})",
        "",
        "| seed | training games | goals for | goals against | mean GD, last 10 |",
        "| --- | ---: | ---: | ---: | ---: |",
    ]
    for k, s in report["training"].items():
        lines.append(
            f"| {k} | {s['games']} | {s['goals_for']} | {s['goals_against']} | {s['last_10_mean_goal_difference']:+.2f} |"
        )
    lines += [
        "",
        "| TrainConfig | value |",
        "| --- | --- |",
        *(f"| {name} | {value} |" for name, value in t.items()),
    ]
    return lines


def roles_section(report: dict) -> list[str]:
    lines = [
        "",
        "## How MarketQL used its roles (Table-2 games)",
        "",
        "Per decision, the roles the learner gave the passive players (the market's goalie and primary attacker "
        "excluded). MarketTeam never gives one role to two players: its assignment is a permutation. The paper: "
        '"While our team is attacking, RL decides to assign two players as secondary attackers", and it "learned '
        'to assign a second defender ... when the team needs a more defensive behavior". Attack: the ball in the '
        "opponents' half; defence: in the own half. *Market's role*: the share of choices that were the market's "
        "own (1.0: a copy of the market); *Q spread*: the mean spread of Q between the roles.",
        "",
        "| Opponent | situation | decisions | two share a role | "
        + " | ".join(f"two or more {r}" for r in ROLE_NAMES)
        + " | market's role | Q spread |",
        "| --- | --- | ---: | ---: | " + " | ".join(["---:"] * len(ROLE_NAMES)) + " | ---: | ---: |",
    ]
    for opponent, by_situation in report["roles"].items():
        name = OPPONENTS.get(opponent, "both")
        for situation, s in by_situation.items():
            doubled = " | ".join(f"{s['doubled'][r]:.1%}" for r in ROLE_NAMES)
            lines.append(
                f"| {name} | {situation} | {s['decisions']} | {s['shared_role']:.1%} | {doubled} "
                f"| {s['market_role']:.1%} | {s['q_spread']:.3f} |"
            )
    return lines


def write_page(path: Path, report: dict, curve: Path) -> None:
    """The results page, with the learning curve copied beside it (``img/``)."""
    path = Path(path)
    image = path.parent / "img" / CURVE
    image.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(curve, image)
    sections = (header_section, tables_section, significance_section, training_section, roles_section)
    lines = [line for section in sections for line in section(report)]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n")


__all__ = ["OPPONENTS", "PAPER", "ReproduceConfig", "run", "write_page"]
