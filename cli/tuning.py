"""The ``tune`` command: a team's potential-field gains tuned by DEAP's genetic algorithm. The work
is experiments/tune.py's (docs/tuning.md); this parses, shows progress and prints."""

from __future__ import annotations

import json
from pathlib import Path

import typer
from rich.console import Console
from rich.table import Table

from cli.common import check_output, fail, interruptible, progress_bar, warn
from cli.options import config_signature, config_values, parameter, resolved
from experiments.tune import TuneConfig

console = Console()


def tune(out: Path, resume: bool, ray_address: str | None, as_json: bool, **options) -> None:
    """Tune a team's gains with a genetic algorithm (DEAP): every individual plays the opponents
    from both ends, its fitness the mean goal difference; the best is played again, with the
    team's default gains, on held-out seeds. Writes everything to the --out folder (docs/tuning.md). The
    options are TuneConfig's fields; with --resume the run's stored ones are used (but --workers),
    and an option that contradicts them is refused."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeRemainingColumn

    from experiments import tune as tuning

    config = resolved(
        TuneConfig,
        config_values(TuneConfig, options),
        out,
        resume,
        "tuning",
        tuning.RESUMABLE_CHANGES,
    )
    check_output(out, "--out", folder=True)
    with progress_bar(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("best so far {task.fields[best]}"),
        TimeRemainingColumn(),
    ) as progress:
        task = progress.add_task("tuning", total=None, best="-")
        stage = {"name": None}

        def on_game(name: str, done: int, total: int) -> None:
            if name != stage["name"]:
                stage["name"] = name
                progress.reset(task, total=total, description=name)
            progress.update(task, completed=done, total=total)

        def on_generation(record: dict) -> None:
            progress.update(task, best=f"{record['hall_of_fame']:+.3f}")

        try:
            with interruptible(
                f"every finished game and generation is in {out}",
                f"continue with marketsoccer tune --out {out} --resume",
            ):
                summary = tuning.tune(
                    config,
                    out,
                    resume=resume,
                    ray_address=ray_address,
                    on_game=on_game,
                    on_generation=on_generation,
                    on_warning=warn,
                )
        except (OSError, ValueError, RuntimeError) as err:
            fail(str(err))
    if as_json:
        print(json.dumps(summary))
        return
    print_tuning(summary, config, out)


def print_tuning(summary: dict, config: TuneConfig, out: Path) -> None:
    """The gains, default and best, then both played on the held-out seeds."""
    genes = Table(
        "gain",
        "default",
        "best",
        "bounds",
        title=f"{config.team} tuned: {summary['generations']} generations",
    )
    for gene in config.genome:
        scale = ", log" if gene.log else ""
        genes.add_row(
            gene.name,
            f"{summary['default_gains'][gene.name]:.4g}",
            f"{summary['best_gains'][gene.name]:.4g}",
            f"[{gene.low:g}, {gene.high:g}{scale}]",
        )
    console.print(genes)
    held = summary["held_out"]
    table = Table(
        "gains",
        "tuning",
        "W-T-L",
        "goals",
        *config.opponents,
        "mean GD [95% CI]",
        title=f"held out: {held['games_per_opponent']} games per opponent, seeds {held['seeds'][0]}-{held['seeds'][1]}, both ends",
    )
    for key, label, fit in (
        ("best", "best", summary["best_fitness"]),
        ("defaults", "defaults", summary["defaults_fitness"]),
    ):
        s = held[key]
        lo, hi = s["ci95"]
        table.add_row(
            label,
            f"{fit:+.3f}",
            f"{s['wins']}-{s['ties']}-{s['losses']}",
            f"{s['goals_for']}:{s['goals_against']}",
            *(f"{s['by_opponent'][o]['mean_goal_difference']:+.2f}" for o in config.opponents),
            f"{s['mean_goal_difference']:+.3f} [{lo:+.2f}, {hi:+.2f}]",
        )
    console.print(table)
    lo, hi = held["difference"]["ci95"]
    console.print(
        f"best - defaults on the held-out games (paired): {held['difference']['mean']:+.3f} [{lo:+.2f}, {hi:+.2f}]"
    )
    console.print(
        f"best gains: {out / 'best.json'}; fitness curve: {out / 'fitness_curve.png'}", soft_wrap=True
    )


def _tune_signature():
    """tune's parameters: its own four, then one option per TuneConfig field."""
    own = [
        parameter(
            "out",
            Path,
            typer.Option(Path("runs/tune"), help="Run folder: config, games, checkpoints, best gains, plot."),
        ),
        parameter(
            "resume",
            bool,
            typer.Option(
                False, help="Continue the tuning in --out from its last checkpoint, with its stored options."
            ),
        ),
        parameter(
            "ray_address",
            str | None,
            typer.Option(None, help="Run the games on a Ray cluster: auto or host:port."),
        ),
        parameter(
            "as_json", bool, typer.Option(False, "--json", help="Print the result as one JSON object.")
        ),
    ]
    return config_signature(TuneConfig, own)


tune.__signature__ = _tune_signature()
