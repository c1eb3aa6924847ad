"""Round robin between scripted teams: every pair, from both ends, over several seeds.

Each game depends only on its own (home, away, seed, end), so the standings are the same whatever
the number of workers. Mirror games (a team against itself, once per seed: from the other end it is
the same game) are an option; they are kept apart from the standings, in ``Standings.mirror``.
"""

from __future__ import annotations

import itertools
from dataclasses import asdict, dataclass, field

from soccer_env.config import FieldConfig
from soccer_env.field import SIDES
from soccer_env.match import MatchResult

from experiments.runner import GameSpec, kwargs_of, run_games


@dataclass
class Record:
    """One team's games: wins, ties, losses, goals for and against."""

    team: str
    won: int = 0
    tied: int = 0
    lost: int = 0
    goals_for: int = 0
    goals_against: int = 0

    @property
    def played(self) -> int:
        return self.won + self.tied + self.lost

    @property
    def goals_per_game(self) -> float:
        """Goals by both sides, a game."""
        return (self.goals_for + self.goals_against) / max(self.played, 1)

    @property
    def points(self) -> int:
        """Three for a win, one for a tie."""
        return 3 * self.won + self.tied

    def add(self, scored: int, conceded: int) -> None:
        self.won += scored > conceded
        self.tied += scored == conceded
        self.lost += scored < conceded
        self.goals_for += scored
        self.goals_against += conceded


@dataclass
class Standings:
    """The outcome of a round robin."""

    table: list[Record]
    """Every team's record, best first (points, then goal difference, then goals scored)."""
    head_to_head: dict[str, dict[str, Record]]
    """``head_to_head[a][b]``: a's record against b."""
    games: list[MatchResult] = field(repr=False)
    mirror: dict[str, Record] = field(default_factory=dict)
    """With mirror games: each team's record against itself, as the home side (its goals for and
    against add up to the goals of its mirror games)."""

    def to_dict(self) -> dict:
        out = {r.team: {**asdict(r), "points": r.points} for r in self.table}
        for team, r in self.mirror.items():
            out[team]["mirror"] = {**asdict(r), "played": r.played, "goals_per_game": r.goals_per_game}
        return out


def round_robin(
    teams: list[str],
    seeds: list[int],
    minutes: float = 10.0,
    workers: int = 1,
    results_path=None,
    ray_address: str | None = None,
    on_result=None,
    entries: dict[str, tuple[str, dict]] | None = None,
    field_config: FieldConfig | None = None,
    mirror: bool = False,
) -> Standings:
    """Play every pair of ``teams`` once per seed from each end on ``field_config``, through
    ``runner.run_games`` (``workers`` processes or Ray; with ``results_path`` an interrupted round
    robin resumes). ``entries`` maps a name of ``teams`` to a registered team and its keyword
    arguments, so one team can enter twice (two MarketQL checkpoints); by default a name is a team.
    With ``mirror``, also every team against itself, once per seed."""
    field_config = field_config or FieldConfig()
    steps = field_config.cycles(minutes)
    entry = {t: (entries or {}).get(t, (t, {})) for t in teams}
    games = [
        (home, away, seed, end)
        for home, away in itertools.combinations(teams, 2)
        for seed in seeds
        for end in SIDES
    ]
    if mirror:
        games += [(team, team, seed, SIDES[0]) for team in teams for seed in seeds]
    specs = [
        GameSpec(
            entry[home][0],
            entry[away][0],
            seed=seed,
            home_side=end,
            max_cycles=steps,
            home_kwargs=kwargs_of(entry[home][1]),
            away_kwargs=kwargs_of(entry[away][1]),
            field_config=field_config,
        )
        for home, away, seed, end in games
    ]
    report = run_games(
        specs, workers=workers, results_path=results_path, ray_address=ray_address, on_result=on_result
    )
    if report.failed:
        raise RuntimeError(f"{len(report.failed)} games failed: {next(iter(report.failed.values()))}")
    return standings_of(teams, games, report.results, mirror)


def standings_of(teams: list[str], games: list[tuple], results: list[MatchResult], mirror: bool) -> Standings:
    """The table, head to head and mirror records of ``games`` (home, away, seed, end) and their
    ``results``: 3 points a win, 1 a tie; ties broken by goal difference, goals, then name."""
    records = {t: Record(t) for t in teams}
    head_to_head = {a: {b: Record(a) for b in teams if b != a} for a in teams}
    mirrors = {t: Record(t) for t in teams} if mirror else {}
    for (home, away, _, _), r in zip(games, results):
        h, a = r.score
        if home == away:
            mirrors[home].add(h, a)
            continue
        records[home].add(h, a)
        records[away].add(a, h)
        head_to_head[home][away].add(h, a)
        head_to_head[away][home].add(a, h)
    table = sorted(
        records.values(), key=lambda r: (-r.points, r.goals_against - r.goals_for, -r.goals_for, r.team)
    )
    return Standings(table, head_to_head, results, mirrors)
