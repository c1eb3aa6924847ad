"""The commands that train and reproduce: ``train`` (MarketQL) and ``reproduce`` (the paper end to
end). The work is marketql's; these parse, show progress and print."""

from __future__ import annotations

import json
from pathlib import Path

import typer
from rich.console import Console
from rich.table import Table

from cli.common import (
    check_output,
    count_option,
    fail,
    interruptible,
    minutes_option,
    physics_option,
    processes,
    stage,
    warn,
    workers_option,
)
from cli.options import config_signature, config_values, parameter, resolved
from marketql.train import TrainConfig

console = Console()


def train(out: Path, resume: bool, workers: int, ray_address: str | None, as_json: bool, **options) -> None:
    """Train MarketQL: the market team with its passive players' roles chosen by CMAC Q(lambda),
    several learners on their own seeds; then the learning curves: each seed's greedy policy at
    fixed points of training against the evaluation opponents on held-out seeds. Writes everything
    to the --out folder (docs/training.md). The training options are TrainConfig's fields; with
    --resume the run's stored ones are used, and an option that contradicts them is refused."""
    from marketql import train as training

    config = resolved(
        TrainConfig,
        config_values(TrainConfig, options),
        out,
        resume,
        "training",
    )
    try:
        config.check_teams()
    except ValueError as err:
        fail(str(err))
    check_output(out, "--out", folder=True)
    again = f"continue with marketsoccer train --out {out} --resume"
    with interruptible(f"every finished round is checkpointed in {out}", again):
        with stage(f"training MarketQL, {config.seeds} seeds", config.games * config.seeds, 0) as step:
            done = [0] * config.seeds

            def on_game(seed_index: int, record: dict) -> None:
                done[seed_index] = record["game"] + 1
                step(sum(done))

            try:
                records = training.train(
                    config if not resume else None,
                    out,
                    resume=resume,
                    on_game=on_game,
                    on_warning=warn,
                    ray_address=ray_address,
                    processes=processes(workers),
                )
            except (OSError, ValueError, RuntimeError) as err:
                fail(str(err))
        points = config.curve_games()
        with stage("learning curves", points, 0) as step:
            count = [0]

            def advance(spec, result) -> None:
                count[0] += 1
                step(count[0])

            try:
                curve = training.evaluate(config, out, processes(workers), ray_address, advance, warn)
            except (OSError, ValueError, RuntimeError) as err:
                fail(str(err))
    summary = summarise_training(out, config, records, curve)
    if as_json:
        print(json.dumps(summary))
        return
    print_training(summary, out)


def summarise_training(out: Path, config: TrainConfig, records: list[list[dict]], curve: dict) -> dict:
    last = str(config.games)
    return {
        "run": str(out),
        "seeds": config.seeds,
        "games": config.games,
        "goals_for": sum(r["goals_for"] for rows in records for r in rows),
        "goals_against": sum(r["goals_against"] for rows in records for r in rows),
        "curve": {
            opponent: {
                "first": cells["0"]["mean"],
                "last": cells[last]["mean"],
                "last_ci95": cells[last]["ci95"],
                "market": curve["market"][opponent]["mean"],
            }
            for opponent, cells in curve["points"].items()
        },
        "market_role": curve["roles"].get("all", {}).get("market_role"),
        "shared_role": curve["roles"].get("all", {}).get("shared_role"),
    }


def print_training(summary: dict, out: Path) -> None:
    table = Table(
        "opponent",
        "greedy GD, untrained",
        "greedy GD, trained [95% CI over seeds]",
        "MarketTeam, same games",
        title="MarketQL's learning curve",
    )
    for opponent, c in summary["curve"].items():
        lo, hi = c["last_ci95"]
        table.add_row(
            opponent, f"{c['first']:+.2f}", f"{c['last']:+.2f} [{lo:+.2f}, {hi:+.2f}]", f"{c['market']:+.2f}"
        )
    console.print(table)
    if summary["market_role"] is not None:
        console.print(
            f"trained policies: {summary['market_role']:.0%} of passive choices were the market's own role, "
            f"{summary['shared_role']:.0%} of decisions gave two passive players one role"
        )
    console.print(
        f"learning curve: {out / 'learning_curve.png'}; curve data: {out / 'curve.json'}", soft_wrap=True
    )


def _own_options() -> list:
    return [
        parameter(
            "out",
            Path,
            typer.Option(Path("runs/marketql"), help="Run folder: config, metrics, checkpoints, curves."),
        ),
        parameter(
            "resume",
            bool,
            typer.Option(
                False, help="Continue the run in --out from its checkpoints, with its stored options."
            ),
        ),
        parameter(
            "workers",
            int,
            workers_option("Processes that play the games (not stored: a resumed run may change it)."),
        ),
        parameter(
            "ray_address",
            str | None,
            typer.Option(None, help="Run the games on a Ray cluster: auto, host:port or ray://host:port."),
        ),
        parameter(
            "as_json", bool, typer.Option(False, "--json", help="Print the final summary as one JSON object.")
        ),
    ]


train.__signature__ = config_signature(TrainConfig, _own_options())


def reproduce(
    games: int = count_option(30, "Games per opponent in each table (the paper: 30).", high=10**6),
    train_games: int = count_option(
        0, "Training games of each seed (0: TrainConfig's default).", low=0, high=10**6
    ),
    minutes: float = minutes_option(10.0, "Length of every game in simulated minutes."),
    train_seeds: int = count_option(0, "Learners trained (0: TrainConfig's default).", low=0, high=100),
    workers: int = workers_option(),
    out: Path = typer.Option(
        Path("runs/reproduce"), help="Run folder: every game and the training run; rerun to resume."
    ),
    seed: int = count_option(0, "First seed of the tables.", low=0, high=99),
    docs: Path = typer.Option(Path("docs/results.md"), help="The results page to write."),
    physics: str = physics_option(),
    as_json: bool = typer.Option(False, "--json", help="Print everything on the page as one JSON object."),
) -> None:
    """The paper's experiment end to end: Table 1 (MarketTeam and its variants v aikhomog and riy),
    MarketQL trained with its learning curves, Table 2 (MarketQL v both), significance, MarketQL v
    MarketTeam, both v the strongest teams, and the role statistics, all on one page."""
    from marketql.reproduce import ReproduceConfig, run

    command = (
        f"marketsoccer reproduce --games {games} --train-games {train_games} --train-seeds {train_seeds} --minutes {minutes:g} "
        f"--workers {workers} --out {out} --seed {seed} --docs {docs} --physics {physics}"
    )
    try:
        config = ReproduceConfig(
            games=games,
            train_games=train_games,
            train_seeds=train_seeds,
            minutes=minutes,
            seed=seed,
            workers=workers,
            physics=physics,
        )
    except ValueError as err:
        fail(str(err))
    check_output(docs, "--docs")
    check_output(out, "--out", folder=True)
    with interruptible(
        f"every finished game and training round is in {out}", f"run `{command}` again to resume"
    ):
        try:
            report = run(config, out, docs, command, stage=stage, warn=warn)
        except (ValueError, RuntimeError, OSError) as err:
            fail(str(err))
    if as_json:
        print(json.dumps(report))
        return
    print_reproduce(report, docs)


def print_reproduce(report: dict, docs: Path) -> None:
    table = Table(
        "", "Opponent", "W-T-L", "goals", "paper W-T-L", "paper goals", title="the paper's tables, reproduced"
    )
    rows = [(f"MarketTeam ({team})", by) for team, by in report["table1"].items()] + [
        ("MarketQL", report["table2"])
    ]
    for label, by in rows:
        for opponent, s in by.items():
            p = s["paper"]
            table.add_row(
                label,
                opponent,
                f"{s['wins']}-{s['ties']}-{s['losses']}",
                f"{s['goals_for']}:{s['goals_against']}",
                f"{p['wins']}-{p['ties']}-{p['losses']}",
                f"{p['goals_for']}:{p['goals_against']}",
            )
    console.print(table)
    for opponent, sig in report["significance"].items():
        console.print(
            f"MarketQL - MarketTeam v {opponent}: {sig['difference']:+.2f} goals a game, one-sided permutation p = {sig['p']:.4f}"
        )
    console.print(f"wrote {docs}")
