"""The commands that play games: ``teams``, ``match``, ``eval``, ``tournament`` and ``watch``."""

from __future__ import annotations

import itertools
import json
import os
import sys
from pathlib import Path

import numpy as np
import typer
from rich.console import Console
from rich.table import Table

from cli.common import (
    check_output,
    count_option,
    fail,
    field_config,
    interruptible,
    minutes_option,
    physics_option,
    processes,
    record_bar,
    report_faults,
    seed_option,
    team_entry,
    workers_option,
)

console = Console()
CHECKPOINT_HELP = "MarketQL checkpoint for a team named marketql (or name the team marketql:PATH)."
RAY_HELP = "Run the games on a Ray cluster: auto, host:port or ray://host:port."


def teams(
    tag: str | None = typer.Option(
        None, help="Only the teams with this tag (classic, paper, market, baseline)."
    ),
) -> None:
    """List the registered teams, with a line on each."""
    from soccer_env import list_teams

    table = Table("team", "what it does", title="registered teams" + (f" tagged {tag}" if tag else ""))
    for name, description in list_teams(tag).items():
        table.add_row(name, description)
    console.print(table)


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


def evaluate(
    team: str = typer.Option(
        "market", help="The team evaluated: a registered name (market, ...) or marketql:PATH."
    ),
    opponent: str = typer.Option("riy", help="The opponent: riy (the paper's RIYTeam), aikhomog, ..."),
    checkpoint: Path | None = typer.Option(None, help=CHECKPOINT_HELP),
    games: int = count_option(30, "Number of games (the paper played 30)."),
    seed: int = seed_option("First seed; game i uses seed + i // 2, from alternate ends."),
    minutes: float = minutes_option(10.0, "Length of each game in simulated minutes."),
    workers: int = workers_option(),
    ray_address: str | None = typer.Option(None, help=RAY_HELP),
    results: Path | None = typer.Option(
        None, help="JSON-lines file of finished games: an interrupted eval resumes from it."
    ),
    physics: str = physics_option(),
    as_json: bool = typer.Option(False, "--json", help="Print the table as one JSON object."),
) -> None:
    """Play a series of games and print the paper's table: W, T, L, own and opponent scores, and
    the mean goal difference with a 95% confidence interval. The games stream: a series of any
    length holds only the games in flight."""
    from experiments.runner import RunReport, play_games, series
    from experiments.stats import Tally

    field = field_config(physics)
    team_name, kwargs = team_entry(team, checkpoint)
    opponent_name, opponent_kwargs = team_entry(opponent, checkpoint)
    if results is not None:
        check_output(results, "--results")
    specs = series(team_name, opponent_name, games, seed, minutes, kwargs, field, opponent_kwargs)
    tally, report = Tally(), RunReport(results=[])
    kept = f"{results} holds the games played" if results else "nothing was kept (no --results file)"
    with interruptible(
        kept, "run the same command again to resume" if results else "pass --results to keep games"
    ):
        with record_bar() as bar:
            task = bar.add_task(f"{team} v {opponent}", total=games, record="0-0-0")
            try:
                for finished in play_games(
                    specs, processes(workers), results, ray_address=ray_address, report=report
                ):
                    if finished.result is not None:
                        tally.add(finished.result)
                    bar.update(task, advance=1, record=f"{tally.wins}-{tally.ties}-{tally.losses}")
            except (ValueError, RuntimeError, OSError) as err:  # OSError: a result could not be saved
                fail(str(err))
    report_faults(report)
    if not tally.games:
        fail("no game finished")
    summary = tally.summary()
    if as_json:
        row = {"team": team_name, "opponent": opponent_name, **summary.to_dict()}
        print(json.dumps({**row, "failed": len(report.failed), "resumed": report.resumed}))
        return
    print_series(summary, team, opponent, minutes)


def print_series(summary, team: str, opponent: str, minutes: float) -> None:
    """The paper's table row for a series."""
    table = Table(title=f"{team} against {opponent}: {summary.games} games of {minutes:g} min, both ends")
    for col in ("Opponent", "W", "T", "L", "Own scores", "Opponent scores", "mean goal diff [95% CI]"):
        table.add_column(col, justify="left" if col == "Opponent" else "right")
    lo, hi = summary.ci95
    table.add_row(
        opponent,
        *map(str, (summary.wins, summary.ties, summary.losses, summary.goals_for, summary.goals_against)),
        f"{summary.mean_goal_difference:+.2f} [{lo:+.2f}, {hi:+.2f}]",
    )
    console.print(table)


def tournament(
    teams: str = typer.Option("", help="Comma-separated teams: registered names, or marketql:PATH."),
    league: str | None = typer.Option(
        None, help="Every registered team with this tag (classic: the TeamBots league)."
    ),
    seeds: int = count_option(1, "Every pair plays once per seed from each end.", high=10**6),
    minutes: float = minutes_option(10.0, "Length of each game in simulated minutes."),
    checkpoint: Path | None = typer.Option(None, help=CHECKPOINT_HELP),
    workers: int = workers_option(),
    ray_address: str | None = typer.Option(None, help=RAY_HELP),
    results: Path | None = typer.Option(None, help="JSON-lines file of finished games: resume from it."),
    physics: str = physics_option(),
    as_json: bool = typer.Option(False, "--json", help="Print the standings as one JSON object."),
    mirror: bool = typer.Option(False, help="Also each team against itself, once a seed (not in standings)."),
) -> None:
    """A round robin: every pair from both ends; standings (W-T-L, goals) and head-to-head.
    ``--league classic`` enters every TeamBots team; ``--teams`` adds others (market, marketql:PATH)."""
    from soccer_env import list_teams

    from experiments.tournament import round_robin

    field = field_config(physics)
    names = [t.strip() for t in teams.split(",") if t.strip()]
    if league is not None:
        tagged = list(list_teams(league))
        if not tagged:
            fail(f"--league {league}: no registered team has that tag (try classic)")
        names = tagged + [n for n in names if n not in tagged]
    if len(names) < 2 or len(set(names)) != len(names):
        fail(f"--teams/--league: expected two or more different teams, got {names}")
    entries = {name: team_entry(name, checkpoint) for name in names}
    if results is not None:
        check_output(results, "--results")
    total = len(names) * (len(names) - 1) * seeds + (len(names) * seeds if mirror else 0)
    kept = f"{results} holds the games played" if results else "nothing was kept (no --results file)"
    with interruptible(
        kept, "run the same command again to resume" if results else "pass --results to keep games"
    ):
        with record_bar() as bar:
            task = bar.add_task("round robin", total=total, record="-")
            try:
                standings = round_robin(
                    names,
                    list(range(seeds)),
                    minutes,
                    processes(workers),
                    results_path=results,
                    ray_address=ray_address,
                    on_result=lambda spec, r: bar.advance(task),
                    entries=entries,
                    field_config=field,
                    mirror=mirror,
                )
            except (RuntimeError, ValueError) as err:
                fail(str(err))
    if as_json:
        print(json.dumps(standings.to_dict()))
        return
    print_standings(standings, names, total, minutes, mirror)


def print_standings(standings, names: list[str], total: int, minutes: float, mirror: bool) -> None:
    table = Table(
        "team", "P", "W", "T", "L", "GF", "GA", "pts", title=f"round robin: {total} games of {minutes:g} min"
    )
    for r in standings.table:
        table.add_row(
            r.team, *map(str, (r.played, r.won, r.tied, r.lost, r.goals_for, r.goals_against, r.points))
        )
    console.print(table)
    goals = {
        (a, b): f"{standings.head_to_head[a][b].goals_for}-{standings.head_to_head[a][b].goals_against}"
        for a in names
        for b in names
        if a != b
    }
    cell = max(map(len, [*names, *goals.values()]))
    if max(map(len, names)) + len(names) * (cell + 3) <= console.width:
        h2h = Table("", *names, title="head to head: row's goals for-against column")
        for a in names:
            h2h.add_row(a, *("" if a == b else goals[a, b] for b in names))
    else:  # a grid this wide would be cut to dots: one row a pairing instead
        h2h = Table("team", "opponent", "goals for-against", title="head to head, a pairing a row")
        for a, b in itertools.combinations(names, 2):
            h2h.add_row(a, b, goals[a, b])
    console.print(h2h)
    if mirror:
        own = Table("team", "P", "home W-T-L", "goals a game", title="mirror games (against itself)")
        for team, r in standings.mirror.items():
            own.add_row(team, str(r.played), f"{r.won}-{r.tied}-{r.lost}", f"{r.goals_per_game:.2f}")
        console.print(own)


def has_display() -> bool:
    """Whether a window can open: SDL has a video driver that shows one (not dummy or offscreen)
    and, on Linux and the BSDs, an X or Wayland display to show it on."""
    if os.environ.get("SDL_VIDEODRIVER", "").lower() in ("dummy", "offscreen"):
        return False
    if sys.platform.startswith(("linux", "freebsd", "openbsd")):
        return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
    return True


def watch(
    home: str = typer.Argument(..., help="Home team (blue): a registered name, or marketql:PATH."),
    away: str = typer.Argument(..., help="Away team (red): a registered name, or marketql:PATH."),
    seed: int = seed_option("Seed of the game."),
    minutes: float = minutes_option(1.0, "How much of the game to show."),
    record: Path | None = typer.Option(
        None, help="Write a .gif or .mp4 instead of opening a window (headless)."
    ),
    every: int = count_option(2, "With --record: keep one frame in this many steps.", high=10**6),
    checkpoint: Path | None = typer.Option(None, help=CHECKPOINT_HELP),
    physics: str = physics_option(),
) -> None:
    """Show a game in a pygame window, or record it to a GIF or MP4 without a screen. The market's
    teams label each robot with its role, and the auction's winner and its pass lane."""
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
    with interruptible("nothing was written", "run it again"):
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
