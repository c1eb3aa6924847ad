"""The ``marketsoccer`` command line.

    marketsoccer teams                          the registered teams
    marketsoccer match chaser idle              one game between two teams
    marketsoccer eval --opponent riy            the paper's table: 30 games from both ends
    marketsoccer tournament --teams a,b,c       a round robin with standings and head-to-head
    marketsoccer train                          train MarketQL, then evaluate it
    marketsoccer tune --team riy                tune a team's gains with a genetic algorithm (DEAP)
    marketsoccer reproduce                      the paper's experiment end to end, into docs/results.md
    marketsoccer watch market riy --record g.gif  a game on screen, or recorded headless

A team is a registered name, or marketql:PATH for a trained MarketQL checkpoint; every command that
plays games takes --physics soccerbots|rigid. What each does on a fault: docs/training.md.
"""

from __future__ import annotations

import dataclasses
import inspect
import json
import os
import sys
import typing
from pathlib import Path

import numpy as np
import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from configs import doc_of

from cli.common import (
    check_output,
    fail,
    field_config,
    minutes_option,
    physics_option,
    play_series,
    progress_bar,
    seed_option,
    stage,
    team_entry,
    warn,
)
from experiments.runner import series_specs
from experiments.tune import TuneConfig
from marketql.train import TrainConfig

app = typer.Typer(
    help="Market-driven robot soccer: SoccerBots five-a-side on a PettingZoo field.",
    no_args_is_help=True,
    add_completion=False,
)
console = Console()
WORKERS_HELP = "Games in parallel processes (the same results as serial)."
CHECKPOINT_HELP = "MarketQL checkpoint for a team named marketql (or name the team marketql:PATH)."


@app.command()
def teams() -> None:
    """List the registered teams, with a line on each."""
    from soccer_env import list_teams

    table = Table("team", "what it does", title="registered teams")
    for name, description in list_teams().items():
        table.add_row(name, description)
    console.print(table)


@app.command()
def match(
    home: str = typer.Argument(
        ..., help="Home team: a registered name (`marketsoccer teams`), or marketql:PATH."
    ),
    away: str = typer.Argument(..., help="Away team: a registered name, or marketql:PATH."),
    seed: int = seed_option("Seed of the game: the same seed replays the same game."),
    minutes: float = minutes_option(10.0, "Game length in simulated minutes (SoccerBots: 10)."),
    home_side: str = typer.Option("west", help="The end the home team defends: west or east."),
    checkpoint: Path | None = typer.Option(None, help=CHECKPOINT_HELP),
    physics: str = physics_option(),
    as_json: bool = typer.Option(False, "--json", help="Print the result as one JSON object."),
) -> None:
    """Play one game between two scripted teams and print the score."""
    from soccer_env import play_match

    field = field_config(physics)
    (home_name, home_kwargs), (away_name, away_kwargs) = (
        team_entry(home, checkpoint),
        team_entry(away, checkpoint),
    )
    try:
        result = play_match(
            home_name,
            away_name,
            seed=seed,
            max_cycles=field.cycles(minutes),
            field_config=field,
            home_side=home_side,
            home_kwargs=home_kwargs,
            away_kwargs=away_kwargs,
        )
    except ValueError as err:
        fail(str(err))
    if as_json:
        print(json.dumps(result.to_dict()))
        return
    table = Table(title=f"{home} v {away}: {minutes:g} min, seed {seed}, {home} defends {home_side}")
    for col in ("team", "goals", "kicks"):
        table.add_column(col, justify="right" if col != "team" else "left")
    table.add_row(home, str(result.score[0]), str(result.kicks[0]))
    table.add_row(away, str(result.score[1]), str(result.kicks[1]))
    console.print(table)
    console.print(
        f"outcome for {home}: [bold]{result.outcome}[/]  "
        f"(shot-clock resets {result.shot_clock_resets}, stalled-ball resets {result.stalled_resets})"
    )


@app.command(name="eval")
def evaluate(
    team: str = typer.Option(
        "market", help="The team evaluated: a registered name (market, ...) or marketql:PATH."
    ),
    opponent: str = typer.Option("riy", help="The opponent: riy (the paper's RIYTeam), aikhomog, ..."),
    checkpoint: Path | None = typer.Option(None, help=CHECKPOINT_HELP),
    games: int = typer.Option(30, min=1, help="Number of games (the paper played 30)."),
    seed: int = seed_option("First seed; game i uses seed + i // 2, from alternate ends."),
    minutes: float = minutes_option(10.0, "Length of each game in simulated minutes."),
    workers: int = typer.Option(TrainConfig.workers, min=1, help=WORKERS_HELP),
    ray_address: str | None = typer.Option(None, help="Run the games on a Ray cluster: auto or host:port."),
    results: Path | None = typer.Option(
        None, help="JSON-lines file of finished games: an interrupted eval resumes from it."
    ),
    physics: str = physics_option(),
    as_json: bool = typer.Option(False, "--json", help="Print the table as one JSON object."),
) -> None:
    """Play a series of games and print the paper's table: W, T, L, own and opponent scores, and
    the mean goal difference with a 95% confidence interval."""
    from experiments.stats import summarise

    field = field_config(physics)
    team_name, kwargs = team_entry(team, checkpoint)
    opponent_name, opponent_kwargs = team_entry(opponent, checkpoint)
    if results is not None:
        check_output(results, "--results")
    specs = series_specs(team_name, opponent_name, games, seed, minutes, kwargs, field, opponent_kwargs)
    report = play_series(specs, workers, results, ray_address, f"{team} v {opponent}")
    played = [r for r in report.results if r is not None]
    if not played:
        fail("no game finished")
    summary = summarise(played)
    if as_json:
        print(
            json.dumps(
                {
                    "team": team_name,
                    "opponent": opponent_name,
                    **summary.to_dict(),
                    "failed": len(report.failed),
                    "resumed": report.resumed,
                }
            )
        )
        return
    table = Table(title=f"{team} against {opponent}: {summary.games} games of {minutes:g} min, both ends")
    for col in ("Opponent", "W", "T", "L", "Own scores", "Opponent scores", "mean goal diff [95% CI]"):
        table.add_column(col, justify="left" if col == "Opponent" else "right")
    lo, hi = summary.ci95
    table.add_row(
        opponent,
        str(summary.wins),
        str(summary.ties),
        str(summary.losses),
        str(summary.goals_for),
        str(summary.goals_against),
        f"{summary.mean_goal_difference:+.2f} [{lo:+.2f}, {hi:+.2f}]",
    )
    console.print(table)


@app.command()
def tournament(
    teams: str = typer.Option(
        "aikhomog,riy,market,schema,kechze,dteam,brian,basic,chaser",
        help="Comma-separated teams: registered names, or marketql:PATH.",
    ),
    seeds: int = typer.Option(1, min=1, help="Every pair plays once per seed from each end."),
    minutes: float = minutes_option(10.0, "Length of each game in simulated minutes."),
    checkpoint: Path | None = typer.Option(None, help=CHECKPOINT_HELP),
    workers: int = typer.Option(TrainConfig.workers, min=1, help=WORKERS_HELP),
    ray_address: str | None = typer.Option(None, help="Run the games on a Ray cluster: auto or host:port."),
    results: Path | None = typer.Option(None, help="JSON-lines file of finished games: resume from it."),
    physics: str = physics_option(),
    as_json: bool = typer.Option(False, "--json", help="Print the standings as one JSON object."),
    mirror: bool = typer.Option(False, help="Also each team against itself, once a seed (not in standings)."),
) -> None:
    """A round robin: every pair from both ends; standings (W-T-L, goals) and head-to-head."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeRemainingColumn

    from experiments.tournament import round_robin

    field = field_config(physics)
    names = [t.strip() for t in teams.split(",") if t.strip()]
    if len(names) < 2 or len(set(names)) != len(names):
        fail(f"--teams needs two or more different team names, got {teams!r}")
    entries = {name: team_entry(name, checkpoint) for name in names}
    if results is not None:
        check_output(results, "--results")
    total = len(names) * (len(names) - 1) * seeds + (len(names) * seeds if mirror else 0)
    with progress_bar(
        TextColumn("[bold]round robin"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn()
    ) as progress:
        task = progress.add_task("games", total=total)
        try:
            standings = round_robin(
                names,
                list(range(seeds)),
                minutes,
                workers,
                results_path=results,
                ray_address=ray_address,
                on_result=lambda spec, r: progress.advance(task),
                entries=entries,
                field_config=field,
                mirror=mirror,
            )
        except (RuntimeError, ValueError) as err:
            fail(str(err))
    if as_json:
        print(json.dumps(standings.to_dict()))
        return
    table = Table(
        "team", "P", "W", "T", "L", "GF", "GA", "pts", title=f"round robin: {total} games of {minutes:g} min"
    )
    for r in standings.table:
        table.add_row(
            r.team,
            str(r.played),
            str(r.won),
            str(r.tied),
            str(r.lost),
            str(r.goals_for),
            str(r.goals_against),
            str(r.points),
        )
    console.print(table)
    h2h = Table("", *names, title="head to head: row's goals for-against column")
    for a in names:
        h2h.add_row(
            a,
            *(
                ""
                if a == b
                else f"{standings.head_to_head[a][b].goals_for}-{standings.head_to_head[a][b].goals_against}"
                for b in names
            ),
        )
    console.print(h2h)
    if mirror:
        own = Table("team", "P", "home W-T-L", "goals a game", title="mirror games (against itself)")
        for team, r in standings.mirror.items():
            own.add_row(team, str(r.played), f"{r.won}-{r.tied}-{r.lost}", f"{r.goals_per_game:.2f}")
        console.print(own)


# ---------------------------------------------------------------------- train: options from TrainConfig
OPTION_NAMES = {"lambda_": "--lambda"}
"""Options whose name is not the field's (``lambda`` is a Python keyword)."""


def option_name(field: str) -> str:
    return OPTION_NAMES.get(field, "--" + field.replace("_", "-"))


def train(out: Path, resume: bool, eval_games: int, as_json: bool, **options) -> None:
    """Train MarketQL: the market team with its passive players' roles chosen by CMAC Q(lambda),
    then evaluate it against the opponent. Writes everything to the --out folder. The training
    options are TrainConfig's fields; with --resume the run's stored ones are used, and an option
    that contradicts them is refused."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeRemainingColumn

    from marketql.train import contradictions, stored_config
    from marketql.train import train as run_training

    given = config_values(TrainConfig, options)
    if resume:
        try:
            stored = stored_config(out)
            config = dataclasses.replace(stored, **given)
        except (FileNotFoundError, ValueError) as err:
            fail(str(err))
        differ = contradictions(stored, config)
        if differ:
            fail(
                f"{out} was trained with other options ("
                + "; ".join(f"{option_name(name)} {was} (not {now})" for name, was, now in differ)
                + "): resume without those options, or train into another --out"
            )
    else:
        try:
            config = TrainConfig(**given)
        except ValueError as err:
            fail(str(err))
        if (out / "config.json").exists():
            fail(f"{out} already holds a training run: use --resume, or another --out")
    check_output(out, "--out", folder=True)
    team_entry(config.opponent)
    tally = {"W": 0, "T": 0, "L": 0}
    recent: list[str] = []
    with progress_bar(
        TextColumn("[bold]training"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("W-T-L {task.fields[record]}  last {task.fields[recent]}"),
        TimeRemainingColumn(),
    ) as progress:
        task = progress.add_task("train", total=config.games, record="0-0-0", recent="")

        def on_game(record: dict) -> None:
            gd = record["goal_difference"]
            outcome = "W" if gd > 0 else "L" if gd < 0 else "T"
            tally[outcome] += 1
            recent[:] = (recent + [outcome])[-10:]
            progress.update(
                task,
                completed=record["game"] + 1,
                record=f"{tally['W']}-{tally['T']}-{tally['L']}",
                recent="".join(recent),
            )

        try:
            records = run_training(config, out, resume=resume, on_game=on_game, on_warning=warn)
        except (OSError, ValueError) as err:
            fail(str(err))
    summary = {
        "run": str(out),
        "games": len(records),
        "goals_for": sum(r["goals_for"] for r in records),
        "goals_against": sum(r["goals_against"] for r in records),
        "last_10_mean_goal_difference": float(np.mean([r["goal_difference"] for r in records[-10:]])),
        "steps_per_s": float(np.mean([r["steps_per_s"] for r in records])),
    }
    if as_json:
        print(json.dumps(summary))
    else:
        table = Table(
            "run",
            "games",
            "goals for",
            "goals against",
            "mean GD, last 10",
            "steps/s",
            title="MarketQL training",
        )
        table.add_row(
            summary["run"],
            str(summary["games"]),
            str(summary["goals_for"]),
            str(summary["goals_against"]),
            f"{summary['last_10_mean_goal_difference']:+.2f}",
            f"{summary['steps_per_s']:.0f}",
        )
        console.print(table)
        console.print(f"learning curve: {out / 'learning_curve.png'}")
    if eval_games:
        evaluate(
            team="marketql",
            opponent=config.opponent,
            checkpoint=latest_checkpoint(out),
            games=eval_games,
            seed=10_000 + config.seed,
            minutes=config.minutes,
            workers=config.workers,
            ray_address=None,
            results=out / f"eval_{config.opponent}.jsonl",
            physics=config.physics,
            as_json=as_json,
        )


def shown(value) -> str:
    """An option's value as it is typed: a tuple comma-separated."""
    return ",".join(map(str, value)) if isinstance(value, tuple) else str(value)


def parameter(name: str, annotation, option) -> inspect.Parameter:
    """One keyword parameter of a command, declared as typer declares options."""
    return inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, annotation=annotation, default=option)


def config_signature(cls, own: list[inspect.Parameter]) -> inspect.Signature:
    """A command's parameters: its ``own``, then one option per field of the config class ``cls``
    (default None: not given), each with the field's type, doc and default, written once in the
    class. A tuple field (a list of names) is one comma-separated option (``config_values``)."""
    types = typing.get_type_hints(cls)
    generated = [
        parameter(
            f.name,
            (str if typing.get_origin(types[f.name]) is tuple or types[f.name] is tuple else types[f.name])
            | None,
            typer.Option(
                None,
                option_name(f.name),
                show_default=False,
                help=escape(
                    f"{doc_of(f)}{' Comma-separated.' if isinstance(f.default, tuple) else ''} "
                    f"[default: {shown(f.default)}]"
                ),
            ),
        )
        for f in dataclasses.fields(cls)
    ]
    return inspect.Signature(own + generated)


def config_values(cls, options: dict) -> dict:
    """The options given on the command line (those not None) as ``cls``'s field values: a tuple
    field's comma-separated names split."""
    tuples = {f.name for f in dataclasses.fields(cls) if isinstance(f.default, tuple)}
    given = {name: value for name, value in options.items() if value is not None}
    for name in tuples & set(given):
        given[name] = tuple(part.strip() for part in given[name].split(",") if part.strip())
    return given


def _train_signature() -> inspect.Signature:
    """train's parameters: its own four, then one option per TrainConfig field."""
    own = [
        parameter(
            "out",
            Path,
            typer.Option(Path("runs/marketql"), help="Run folder: config, metrics, checkpoints, plot."),
        ),
        parameter(
            "resume",
            bool,
            typer.Option(
                False, help="Continue the run in --out from its last checkpoint, with its stored options."
            ),
        ),
        parameter(
            "eval_games",
            int,
            typer.Option(10, min=0, help="Games against the opponent after training (0: none)."),
        ),
        parameter(
            "as_json", bool, typer.Option(False, "--json", help="Print the final summary as one JSON object.")
        ),
    ]
    return config_signature(TrainConfig, own)


train.__signature__ = _train_signature()
app.command()(train)


# ---------------------------------------------------------------------- tune: options from TuneConfig
def tune(out: Path, resume: bool, ray_address: str | None, as_json: bool, **options) -> None:
    """Tune a team's gains with a genetic algorithm (DEAP): every individual plays the opponents
    from both ends, its fitness the mean goal difference; the best is played again, with the
    hand-set gains, on held-out seeds. Writes everything to the --out folder (docs/tuning.md). The
    options are TuneConfig's fields; with --resume the run's stored ones are used (but --workers),
    and an option that contradicts them is refused."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeRemainingColumn

    from experiments import tune as tuning

    given = config_values(TuneConfig, options)
    if resume:
        try:
            stored = tuning.stored_config(out)
            config = dataclasses.replace(stored, **given)
        except (FileNotFoundError, ValueError) as err:
            fail(str(err))
        differ = tuning.contradictions(stored, config)
        if differ:
            fail(
                f"{out} was tuned with other options ("
                + "; ".join(
                    f"{option_name(name)} {shown(was)} (not {shown(now)})" for name, was, now in differ
                )
                + "): resume without those options, or tune into another --out"
            )
    else:
        try:
            config = TuneConfig(**given)
        except ValueError as err:
            fail(str(err))
        if (out / "config.json").exists():
            fail(f"{out} already holds a tuning run: use --resume, or another --out")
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
    genes = Table(
        "gain",
        "hand-set",
        "best",
        "bounds",
        title=f"{config.team} tuned: {summary['generations']} generations",
    )
    for gene in config.genome:
        scale = ", log" if gene.log else ""
        genes.add_row(
            gene.name,
            f"{summary['hand_set_gains'][gene.name]:.4g}",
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
        ("hand_set", "hand-set", summary["hand_set_fitness"]),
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
        f"best - hand-set on the held-out games (paired): {held['difference']['mean']:+.3f} [{lo:+.2f}, {hi:+.2f}]"
    )
    console.print(
        f"best gains: {out / 'best.json'}; fitness curve: {out / 'fitness_curve.png'}", soft_wrap=True
    )


def _tune_signature() -> inspect.Signature:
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
app.command()(tune)


@app.command()
def reproduce(
    games: int = typer.Option(30, min=1, help="Games per opponent in each table (the paper: 30)."),
    train_games: int = typer.Option(60, min=1, help="MarketQL's training games against riy."),
    minutes: float = minutes_option(10.0, "Length of every game in simulated minutes."),
    workers: int = typer.Option(
        2, min=1, help="Games in parallel; training rounds too, so it is part of the experiment."
    ),
    out: Path = typer.Option(
        Path("runs/reproduce"), help="Run folder: every game and the training run; rerun to resume."
    ),
    seed: int = seed_option("First seed of the tables and the training run's seed."),
    docs: Path = typer.Option(Path("docs/results.md"), help="The results page to write."),
    physics: str = physics_option(),
    as_json: bool = typer.Option(False, "--json", help="Print everything on the page as one JSON object."),
) -> None:
    """The paper's experiment end to end: Table 1 (MarketTeam v aikhomog and riy), MarketQL trained
    against riy, Table 2 (MarketQL v both), significance and role statistics, all on one page."""
    from marketql.reproduce import ReproduceConfig, run

    command = (
        f"marketsoccer reproduce --games {games} --train-games {train_games} --minutes {minutes:g} "
        f"--workers {workers} --out {out} --seed {seed} --docs {docs} --physics {physics}"
    )
    field_config(physics)
    check_output(docs, "--docs")
    check_output(out, "--out", folder=True)
    try:
        report = run(
            ReproduceConfig(
                games=games,
                train_games=train_games,
                minutes=minutes,
                seed=seed,
                workers=workers,
                physics=physics,
            ),
            out,
            docs,
            command,
            stage=stage,
            warn=warn,
        )
    except (ValueError, RuntimeError) as err:
        fail(str(err))
    if as_json:
        print(json.dumps(report))
        return
    table = Table(
        "", "Opponent", "W-T-L", "goals", "paper W-T-L", "paper goals", title="the paper's tables, reproduced"
    )
    for name, label in (("table1", "MarketTeam"), ("table2", "MarketQL")):
        for opponent, s in report["tables"][name].items():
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
            f"MarketQL - MarketTeam v {opponent}: mean goal difference {sig['difference']:+.2f}, "
            f"one-sided permutation p = {sig['p']:.4f}"
        )
    console.print(f"wrote {docs}")


def latest_checkpoint(run: Path) -> Path:
    from marketql.train import checkpoints

    found = checkpoints(run)
    if not found:
        fail(f"no checkpoint in {run / 'checkpoints'}")
    return found[-1]


def has_display() -> bool:
    """Whether a window can open: SDL has a video driver that shows one (not dummy or offscreen)
    and, on Linux and the BSDs, an X or Wayland display to show it on."""
    if os.environ.get("SDL_VIDEODRIVER", "").lower() in ("dummy", "offscreen"):
        return False
    if sys.platform.startswith(("linux", "freebsd", "openbsd")):
        return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
    return True


@app.command()
def watch(
    home: str = typer.Argument(..., help="Home team (blue): a registered name, or marketql:PATH."),
    away: str = typer.Argument(..., help="Away team (red): a registered name, or marketql:PATH."),
    seed: int = seed_option("Seed of the game."),
    minutes: float = minutes_option(1.0, "How much of the game to show."),
    record: Path | None = typer.Option(
        None, help="Write a .gif or .mp4 instead of opening a window (headless)."
    ),
    every: int = typer.Option(2, min=1, help="With --record: keep one frame in this many steps."),
    checkpoint: Path | None = typer.Option(None, help=CHECKPOINT_HELP),
    physics: str = physics_option(),
) -> None:
    """Show a game in a pygame window, or record it to a GIF or MP4 without a screen."""
    import soccer_env

    if record is None and not has_display():
        fail("no display to open a window on: use --record game.gif (or .mp4) to record the game instead")
    if record is not None:
        if record.suffix.lower() not in (".gif", ".mp4"):
            fail(f"--record must name a .gif or .mp4 file, got {record}")
        check_output(record, "--record")
    field = field_config(physics)
    (home_name, home_kwargs), (away_name, away_kwargs) = (
        team_entry(home, checkpoint),
        team_entry(away, checkpoint),
    )
    env = soccer_env.parallel_env(
        opponent=away_name,
        opponent_kwargs=away_kwargs,
        field_config=field,
        max_cycles=field.cycles(minutes),
        render_mode="rgb_array" if record else "human",
    )
    env.reset(seed=seed)
    team = soccer_env.make_team(home_name, **home_kwargs)
    team.reset(env.field_config, env.home_rng)
    frames = []
    while env.agents:
        env.step(dict(zip(env.agents, team.act(env.view()))))
        if hasattr(team, "annotations"):  # the market shows its roles and its pass lanes
            env.annotate(**team.annotations())
        if record is not None and env.field.cycle % every == 0:
            frames.append(env.render())
    env.close()
    if record is not None:
        write_video(record, np.stack(frames), fps=20 / every)
        console.print(f"wrote {len(frames)} frames to {record}")


def write_video(path: Path, frames, fps: float) -> None:
    import imageio.v3 as iio

    if path.suffix.lower() == ".gif":
        iio.imwrite(path, frames, duration=1000 / fps, loop=0)
        return
    try:
        iio.imwrite(path, frames, fps=fps, codec="libx264")
    except (ImportError, OSError, ValueError) as err:
        fail(f"writing MP4 needs imageio-ffmpeg (pip install 'marketsoccer[video]'): {err}")


if __name__ == "__main__":
    app()
