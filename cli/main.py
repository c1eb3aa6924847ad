"""The ``marketsoccer`` command line.

    marketsoccer teams                          the registered teams
    marketsoccer match chaser idle              one game between two teams
    marketsoccer eval --opponent riy            the paper's table: 30 games from both ends
    marketsoccer tournament --teams a,b,c       a round robin with standings and head-to-head
    marketsoccer train                          train MarketQL, then evaluate it
    marketsoccer reproduce                      the paper's experiment end to end, into docs/results.md
    marketsoccer watch market riy --record g.gif  a game on screen, or recorded headless
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Optional

import numpy as np
import typer
from rich.console import Console
from rich.table import Table

from cli.train import TrainConfig

app = typer.Typer(help="Market-driven robot soccer: SoccerBots five-a-side on a PettingZoo field.",
                  no_args_is_help=True, add_completion=False)
console = Console()


def fail(message: str) -> None:
    """One clear line on stderr, exit code 2: no traceback for bad input."""
    Console(stderr=True).print(f"[bold red]error:[/] {message}")
    raise typer.Exit(2)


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
    home: str = typer.Argument(..., help="Home team: a registered name (see `marketsoccer teams`)."),
    away: str = typer.Argument(..., help="Away team: a registered name."),
    seed: int = typer.Option(0, help="Seed of the game: the same seed replays the same game."),
    minutes: float = typer.Option(10.0, min=0.05, help="Game length in simulated minutes (SoccerBots: 10)."),
    home_side: str = typer.Option("west", help="The end the home team defends: west or east."),
    as_json: bool = typer.Option(False, "--json", help="Print the result as one JSON object."),
) -> None:
    """Play one game between two scripted teams and print the score."""
    from soccer_env import FieldConfig, play_match

    steps = FieldConfig().cycles(minutes)
    try:
        result = play_match(home, away, seed=seed, max_cycles=steps, home_side=home_side)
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
    console.print(f"outcome for {home}: [bold]{result.outcome}[/]  "
                  f"(shot-clock resets {result.shot_clock_resets}, stalled-ball resets {result.stalled_resets})")


def game_specs(team: str, opponent: str, games: int, seed: int, minutes: float,
               team_kwargs: dict | None = None):
    """The paper's protocol: ``games`` games from both ends, each seed played once from each end."""
    from soccer_env import FieldConfig
    from soccer_env.runner import GameSpec, kwargs_of

    steps = FieldConfig().cycles(minutes)
    return [GameSpec(team, opponent, seed=seed + i // 2, home_side=("west", "east")[i % 2],
                     max_cycles=steps, home_kwargs=kwargs_of(team_kwargs)) for i in range(games)]


def play_series(specs, workers: int, results: Path | None, ray_address: str | None, label: str):
    """Run games with a progress bar showing the running W-T-L; one clear line per failed game."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    from soccer_env.runner import run_games

    tally = {"W": 0, "T": 0, "L": 0}
    with Progress(TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
                  TextColumn("W-T-L {task.fields[record]}"), TimeRemainingColumn(),
                  console=Console(stderr=True), transient=False) as progress:
        task = progress.add_task(label, total=len(specs), record="0-0-0")

        def on_result(spec, result):
            tally[result.outcome] += 1
            progress.update(task, advance=1, record=f"{tally['W']}-{tally['T']}-{tally['L']}")

        report = run_games(specs, workers=workers, results_path=results, ray_address=ray_address,
                           on_result=on_result)
        progress.update(task, completed=len(specs))
    for key, error in report.failed.items():
        Console(stderr=True).print(f"[yellow]game {key} failed after retries:[/] {error}")
    return report


def check_team(name: str, kwargs: dict | None = None) -> None:
    """Build a team once here, so a bad name or checkpoint is one clear line before any game."""
    from soccer_env import make_team

    try:
        make_team(name, **(kwargs or {}))
    except (ValueError, FileNotFoundError, TypeError) as err:
        fail(str(err))


@app.command(name="eval")
def evaluate(
    team: str = typer.Option("market", help="The team evaluated: a registered name, e.g. market or marketql."),
    opponent: str = typer.Option("riy", help="The opponent: riy (the paper's RIYTeam), aikhomog, ..."),
    checkpoint: Optional[Path] = typer.Option(None, help="Learner checkpoint, for --team marketql."),
    games: int = typer.Option(30, min=1, help="Number of games (the paper played 30)."),
    seed: int = typer.Option(0, help="First seed; game i uses seed + i // 2, from alternate ends."),
    minutes: float = typer.Option(10.0, min=0.05, help="Length of each game in simulated minutes."),
    workers: int = typer.Option(1, min=1, help="Games in parallel processes (same results as serial)."),
    ray_address: Optional[str] = typer.Option(None, help="Run the games on a Ray cluster: auto or host:port."),
    results: Optional[Path] = typer.Option(None, help="JSON-lines file of finished games: an interrupted eval resumes from it."),
    as_json: bool = typer.Option(False, "--json", help="Print the table as one JSON object."),
) -> None:
    """Play a series of games and print the paper's table: W, T, L, own and opponent scores, and
    the mean goal difference with a 95% confidence interval."""
    from soccer_env.stats import summarise

    kwargs = {"checkpoint": str(checkpoint)} if checkpoint is not None else None
    check_team(team, kwargs)
    check_team(opponent)
    specs = game_specs(team, opponent, games, seed, minutes, kwargs)
    report = play_series(specs, workers, results, ray_address, f"{team} v {opponent}")
    played = [r for r in report.results if r is not None]
    if not played:
        fail("no game finished")
    summary = summarise(played)
    if as_json:
        print(json.dumps({"team": team, "opponent": opponent, **summary.to_dict(),
                          "failed": len(report.failed), "resumed": report.resumed}))
        return
    table = Table(title=f"{team} against {opponent}: {summary.games} games of {minutes:g} min, both ends")
    for col in ("Opponent", "W", "T", "L", "Own scores", "Opponent scores", "mean goal diff [95% CI]"):
        table.add_column(col, justify="left" if col == "Opponent" else "right")
    lo, hi = summary.ci95
    table.add_row(opponent, str(summary.wins), str(summary.ties), str(summary.losses),
                  str(summary.goals_for), str(summary.goals_against),
                  f"{summary.mean_goal_difference:+.2f} [{lo:+.2f}, {hi:+.2f}]")
    console.print(table)


@app.command()
def tournament(
    teams: str = typer.Option("aikhomog,riy,market,schema,kechze,dteam,brian,basic,chaser",
                              help="Comma-separated registered teams."),
    seeds: int = typer.Option(1, min=1, help="Every pair plays once per seed from each end."),
    minutes: float = typer.Option(10.0, min=0.05, help="Length of each game in simulated minutes."),
    workers: int = typer.Option(1, min=1, help="Games in parallel processes (same standings as serial)."),
    ray_address: Optional[str] = typer.Option(None, help="Run the games on a Ray cluster: auto or host:port."),
    results: Optional[Path] = typer.Option(None, help="JSON-lines file of finished games: resume from it."),
    as_json: bool = typer.Option(False, "--json", help="Print the standings as one JSON object."),
    mirror: bool = typer.Option(False, help="Also each team against itself, once a seed (not in the standings)."),
) -> None:
    """A round robin: every pair from both ends; standings (W-T-L, goals) and head-to-head."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    from soccer_env.tournament import round_robin

    names = [t.strip() for t in teams.split(",") if t.strip()]
    if len(names) < 2 or len(set(names)) != len(names):
        fail(f"--teams needs two or more different team names, got {teams!r}")
    for name in names:
        check_team(name)
    total = len(names) * (len(names) - 1) * seeds + (len(names) * seeds if mirror else 0)
    with Progress(TextColumn("[bold]round robin"), BarColumn(), MofNCompleteColumn(),
                  TimeRemainingColumn(), console=Console(stderr=True)) as progress:
        task = progress.add_task("games", total=total)
        try:
            standings = round_robin(names, list(range(seeds)), minutes, workers, results_path=results,
                                    ray_address=ray_address,
                                    on_result=lambda spec, r: progress.advance(task), mirror=mirror)
        except RuntimeError as err:
            fail(str(err))
    if as_json:
        print(json.dumps(standings.to_dict()))
        return
    table = Table("team", "P", "W", "T", "L", "GF", "GA", "pts", title=f"round robin: {total} games of {minutes:g} min")
    for r in standings.table:
        table.add_row(r.team, str(r.played), str(r.won), str(r.tied), str(r.lost),
                      str(r.goals_for), str(r.goals_against), str(r.points))
    console.print(table)
    h2h = Table("", *names, title="head to head: row's goals for-against column")
    for a in names:
        h2h.add_row(a, *("" if a == b else f"{standings.head_to_head[a][b].goals_for}-"
                         f"{standings.head_to_head[a][b].goals_against}" for b in names))
    console.print(h2h)
    if mirror:
        own = Table("team", "P", "home W-T-L", "goals a game", title="mirror games (against itself)")
        for team, r in standings.mirror.items():
            own.add_row(team, str(r.played), f"{r.won}-{r.tied}-{r.lost}",
                        f"{r.goals_per_game:.2f}")
        console.print(own)


@app.command()
def train(
    opponent: str = typer.Option(TrainConfig.opponent, help="Training opponent (the paper: a moderate team, RIYTeam)."),
    games: int = typer.Option(20, min=1, help="Training games."),
    minutes: float = typer.Option(TrainConfig.minutes, min=0.05, help="Length of a training game in simulated minutes."),
    seed: int = typer.Option(TrainConfig.seed, help="Seed of the run: the same seed and options train the same weights."),
    algorithm: str = typer.Option(TrainConfig.algorithm, help="watkins, or peng (Peng and Williams, as the paper)."),
    lambda_: float = typer.Option(TrainConfig.lambda_, "--lambda", help="Trace decay lambda."),
    alpha: float = typer.Option(TrainConfig.alpha, help="Step size, divided by the number of active tiles."),
    gamma: float = typer.Option(TrainConfig.gamma, help="Discount per 50 ms field step."),
    epsilon: float = typer.Option(TrainConfig.epsilon, help="Exploration at the first game..."),
    epsilon_final: float = typer.Option(TrainConfig.epsilon_final, help="...decaying linearly to this at the last game."),
    tiling: str = typer.Option(TrainConfig.tiling, help="Tile preset: fine, or paper (the paper's coarse bands)."),
    decision_interval: int = typer.Option(TrainConfig.decision_interval, min=1, help="Field steps per role decision (the paper: 1)."),
    shaping: float = typer.Option(TrainConfig.ball_progress_reward, help="Reward per metre of ball progress towards the goal (0: goals only)."),
    heuristic_weight: float = typer.Option(TrainConfig.heuristic_weight, min=0.0, help="HAQL: the greedy role maximises Q plus this weight for the market's own role (0: plain Q(lambda))."),
    workers: int = typer.Option(2, min=1, help="Games per round, each in its own process, feeding one learner."),
    out: Path = typer.Option(Path("runs/marketql"), help="Run folder: config, metrics, checkpoints, plot."),
    resume: bool = typer.Option(False, help="Continue the run in --out from its last checkpoint."),
    eval_games: int = typer.Option(10, min=0, help="Games against the opponent after training (0: none)."),
    as_json: bool = typer.Option(False, "--json", help="Print the final summary as one JSON object."),
) -> None:
    """Train MarketQL: the market team with its passive players' roles chosen by CMAC Q(lambda),
    then evaluate it against the opponent. Writes everything to the --out folder."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    from cli.train import train as run_training

    check_team(opponent)
    try:
        config = TrainConfig(opponent=opponent, games=games, minutes=minutes, seed=seed,
                             algorithm=algorithm, lambda_=lambda_, alpha=alpha, gamma=gamma,
                             epsilon=epsilon, epsilon_final=epsilon_final, tiling=tiling,
                             decision_interval=decision_interval, ball_progress_reward=shaping,
                             heuristic_weight=heuristic_weight, workers=workers)
    except ValueError as err:
        fail(str(err))
    tally = {"W": 0, "T": 0, "L": 0}
    recent: list[str] = []
    with Progress(TextColumn("[bold]training"), BarColumn(), MofNCompleteColumn(),
                  TextColumn("W-T-L {task.fields[record]}  last {task.fields[recent]}"),
                  TimeRemainingColumn(), console=Console(stderr=True)) as progress:
        task = progress.add_task("train", total=games, record="0-0-0", recent="")

        def on_game(record: dict) -> None:
            gd = record["goal_difference"]
            outcome = "W" if gd > 0 else "L" if gd < 0 else "T"
            tally[outcome] += 1
            recent[:] = (recent + [outcome])[-10:]
            progress.update(task, completed=record["game"] + 1, record=f"{tally['W']}-{tally['T']}-{tally['L']}",
                            recent="".join(recent))

        try:
            records = run_training(config, out, resume=resume, on_game=on_game)
        except (FileExistsError, FileNotFoundError, ValueError) as err:
            fail(str(err))
    summary = {"run": str(out), "games": len(records),
               "goals_for": sum(r["goals_for"] for r in records),
               "goals_against": sum(r["goals_against"] for r in records),
               "last_10_mean_goal_difference": float(np.mean([r["goal_difference"] for r in records[-10:]])),
               "steps_per_s": float(np.mean([r["steps_per_s"] for r in records]))}
    if as_json:
        print(json.dumps(summary))
    else:
        table = Table("run", "games", "goals for", "goals against", "mean GD, last 10", "steps/s",
                      title="MarketQL training")
        table.add_row(summary["run"], str(summary["games"]), str(summary["goals_for"]),
                      str(summary["goals_against"]), f"{summary['last_10_mean_goal_difference']:+.2f}",
                      f"{summary['steps_per_s']:.0f}")
        console.print(table)
        console.print(f"learning curve: {out / 'learning_curve.png'}")
    if eval_games:
        evaluate(team="marketql", opponent=opponent, checkpoint=latest_checkpoint(out), games=eval_games,
                 seed=10_000 + seed, minutes=minutes, workers=workers, ray_address=None,
                 results=out / f"eval_{opponent}.jsonl", as_json=as_json)


@app.command()
def reproduce(
    games: int = typer.Option(30, min=1, help="Games per opponent in each table (the paper: 30)."),
    train_games: int = typer.Option(60, min=1, help="MarketQL's training games against riy."),
    minutes: float = typer.Option(10.0, min=0.05, help="Length of every game in simulated minutes."),
    workers: int = typer.Option(2, min=1, help="Games in parallel; training rounds too, so it is part of the experiment."),
    out: Path = typer.Option(Path("runs/reproduce"), help="Run folder: every game and the training run; rerun to resume."),
    seed: int = typer.Option(0, help="First seed of the tables and the training run's seed."),
    docs: Path = typer.Option(Path("docs/results.md"), help="The results page to write."),
    as_json: bool = typer.Option(False, "--json", help="Print everything on the page as one JSON object."),
) -> None:
    """The paper's experiment end to end: Table 1 (MarketTeam v aikhomog and riy), MarketQL trained
    against riy, Table 2 (MarketQL v both), significance and role statistics, all on one page."""
    from cli.reproduce import ReproduceConfig, run

    command = (f"marketsoccer reproduce --games {games} --train-games {train_games} --minutes {minutes:g} "
               f"--workers {workers} --out {out} --seed {seed} --docs {docs}")
    try:
        report = run(ReproduceConfig(games=games, train_games=train_games, minutes=minutes, seed=seed,
                                     workers=workers), out, docs, command)
    except (ValueError, RuntimeError) as err:
        fail(str(err))
    if as_json:
        print(json.dumps(report))
        return
    table = Table("", "Opponent", "W-T-L", "goals", "paper W-T-L", "paper goals", title="the paper's tables, reproduced")
    for name, label in (("table1", "MarketTeam"), ("table2", "MarketQL")):
        for opponent, s in report["tables"][name].items():
            p = s["paper"]
            table.add_row(label, opponent, f"{s['wins']}-{s['ties']}-{s['losses']}",
                          f"{s['goals_for']}:{s['goals_against']}", f"{p['wins']}-{p['ties']}-{p['losses']}",
                          f"{p['goals_for']}:{p['goals_against']}")
    console.print(table)
    for opponent, sig in report["significance"].items():
        console.print(f"MarketQL - MarketTeam v {opponent}: mean goal difference {sig['difference']:+.2f}, "
                      f"one-sided permutation p = {sig['p']:.4f}")
    console.print(f"wrote {docs}")


def latest_checkpoint(run: Path) -> Path:
    from cli.train import checkpoints

    found = checkpoints(run)
    if not found:
        fail(f"no checkpoint in {run / 'checkpoints'}")
    return found[-1]


@app.command()
def watch(
    home: str = typer.Argument(..., help="Home team (blue)."),
    away: str = typer.Argument(..., help="Away team (red)."),
    seed: int = typer.Option(0, help="Seed of the game."),
    minutes: float = typer.Option(1.0, min=0.05, help="How much of the game to show."),
    record: Optional[Path] = typer.Option(None, help="Write a .gif or .mp4 instead of opening a window (headless)."),
    every: int = typer.Option(2, min=1, help="With --record: keep one frame in this many steps."),
) -> None:
    """Show a game in a pygame window, or record it to a GIF or MP4 without a screen."""
    import soccer_env

    if record is not None and record.suffix.lower() not in (".gif", ".mp4"):
        fail(f"--record must name a .gif or .mp4 file, got {record}")
    check_team(home)
    check_team(away)
    steps = soccer_env.FieldConfig().cycles(minutes)
    env = soccer_env.parallel_env(opponent=away, max_cycles=steps,
                                  render_mode="rgb_array" if record else "human")
    env.reset(seed=seed)
    team = soccer_env.make_team(home)
    team.reset(env.config, env.home_rng)
    frames = []
    while env.agents:
        env.step(dict(zip(env.agents, team.act(env.view()))))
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
