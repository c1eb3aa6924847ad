"""``play_match``: two scripted teams, one game, a result. Every evaluation goes through here."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import numpy as np

from configs import Rule, instance, one_of, real, whole
from soccer_env.config import FieldConfig
from soccer_env.engines import make_field
from soccer_env.envkit import whole_number
from soccer_env.field import EAST, SIDES, WEST, Field, StepEvents
from soccer_env.sensing import team_view
from soccer_env.teams import Team, make_team
from soccer_env.teams.base import commands_of


@dataclass
class MatchResult:
    """The outcome of one game, from the home team's point of view."""

    home: str
    away: str
    seed: int
    home_side: str
    steps: int
    score: tuple[int, int]
    """(home goals, away goals)."""
    goal_times: list[tuple[float, str]] = field(default_factory=list)
    """(seconds, "home" or "away") for every goal."""
    kicks: tuple[int, int] = (0, 0)
    shot_clock_resets: int = 0
    stalled_resets: int = 0
    home_stats: dict | None = None
    """The home team's own account of the game (its ``stats()``, JSON-able), if it keeps one."""
    away_stats: dict | None = None

    @property
    def goal_difference(self) -> int:
        return self.score[0] - self.score[1]

    @property
    def outcome(self) -> str:
        """ "W", "T" or "L" for the home team."""
        return "W" if self.goal_difference > 0 else "L" if self.goal_difference < 0 else "T"

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> MatchResult:
        """A result read back (a results file's line), each value checked as strictly as its type
        says: a ValueError in the configs' form naming the first bad field."""
        fields = {f.name for f in dataclasses.fields(cls)}
        if not isinstance(d, dict) or set(d) != fields:
            got = sorted(d) if isinstance(d, dict) else type(d).__name__
            raise ValueError(f"MatchResult: expected the fields {sorted(fields)}, got {got}")
        count = whole(ge=0)
        pair = Rule(
            lambda v: isinstance(v, (list, tuple)) and len(v) == 2 and all(count.ok(x) for x in v),
            "two whole numbers >= 0",
        )
        goal = Rule(
            lambda g: (
                isinstance(g, (list, tuple))
                and len(g) == 2
                and real(ge=0).ok(g[0])
                and g[1] in ("home", "away")
            ),
            "(seconds >= 0, 'home' or 'away')",
        )
        rules = {
            "home": instance(str),
            "away": instance(str),
            "seed": whole(),
            "home_side": one_of(*SIDES),
            "steps": whole(ge=1),
            "score": pair,
            "goal_times": Rule(
                lambda v: isinstance(v, list) and all(goal.ok(g) for g in v), f"a list of {goal.expected}"
            ),
            "kicks": pair,
            "shot_clock_resets": count,
            "stalled_resets": count,
            "home_stats": Rule(lambda v: v is None or isinstance(v, dict), "None or an object"),
            "away_stats": Rule(lambda v: v is None or isinstance(v, dict), "None or an object"),
        }
        for name, rule in rules.items():
            if not rule.ok(d[name]):
                raise ValueError(f"MatchResult.{name}: expected {rule.expected}, got {d[name]!r}")
        sides = [side for _, side in d["goal_times"]]
        if [sides.count("home"), sides.count("away")] != list(d["score"]):
            raise ValueError(
                f"MatchResult.goal_times: expected one a goal of the score {d['score']}, got {len(sides)}"
            )
        return cls(
            **{
                **d,
                "score": tuple(d["score"]),
                "kicks": tuple(d["kicks"]),
                "goal_times": [tuple(g) for g in d["goal_times"]],
            }
        )


def game_streams(rng: np.random.Generator) -> tuple[np.random.Generator, ...]:
    """The three independent generators of a game, in this order: the field's (kick and push
    noise), the home team's, the away team's. The env and ``play_match`` both take them from
    here, so the same seed gives the same game through either."""
    return tuple(rng.spawn(3))


def count(result: MatchResult, events: StepEvents, field: Field, home: int, kicks: list[int]) -> None:
    """One step's events into the result: kicks by side, goal times, the ball's restarts."""
    if events.kicker is not None:
        kicks[events.kicker // field.n] += 1
    if events.goal is not None:
        result.goal_times.append((field.cycle * field.config.dt, "home" if events.goal == home else "away"))
    if events.ball_reset == "shot_clock":
        result.shot_clock_resets += 1
    elif events.ball_reset == "stalled":
        result.stalled_resets += 1


def play_match(
    home: str | Team,
    away: str | Team,
    seed: int = 0,
    max_cycles: int | None = None,
    home_side: str = "west",
    field_config: FieldConfig | None = None,
    home_kwargs: dict | None = None,
    away_kwargs: dict | None = None,
    on_step: Callable[[Field, StepEvents], None] | None = None,
) -> MatchResult:
    """Play one game between two scripted teams and return the result.

    ``home`` and ``away`` are registered team names or Team instances; ``max_cycles`` defaults to
    the field's (12,001 steps: ten minutes); ``field_config`` is the field, any physics. The same
    seed gives the same game. ``on_step``, if given, is called after every step with the field and
    the step's events (for measurements that the result does not carry); it sees the field after
    the rules ran: after a goal the robots are back on their kick-off spots, after a reset the
    ball is at the centre. A team's command that is not finite is a ValueError naming the team.
    """
    if home_side not in SIDES:
        raise ValueError(f"play_match.home_side: expected 'west' or 'east', got {home_side!r}")
    field_config = field_config or FieldConfig()
    steps = (
        field_config.max_cycles
        if max_cycles is None
        else whole_number("play_match", "max_cycles", max_cycles)
    )
    home_team = make_team(home, **(home_kwargs or {}))
    away_team = make_team(away, **(away_kwargs or {}))
    field_rng, home_rng, away_rng = game_streams(np.random.default_rng(seed))
    home_team.reset(field_config, home_rng)
    away_team.reset(field_config, away_rng)
    h = SIDES.index(home_side)
    teams = {h: home_team, 1 - h: away_team}

    pitch = make_field(field_config)
    pitch.reset(field_rng, WEST)  # SoccerBots: the west team always kicks off first
    kicks = [0, 0]
    result = MatchResult(
        home=getattr(home_team, "name", str(home)),
        away=getattr(away_team, "name", str(away)),
        seed=seed,
        home_side=home_side,
        steps=steps,
        score=(0, 0),
    )
    just_scored = False
    for _ in range(steps):
        west = commands_of(teams[WEST], team_view(pitch, WEST, just_scored))
        east = commands_of(teams[EAST], team_view(pitch, EAST, just_scored))
        events = pitch.step_teams(west, east)
        if on_step is not None:
            on_step(pitch, events)
        just_scored = events.goal is not None
        count(result, events, pitch, h, kicks)
    result.score = (int(pitch.score[h]), int(pitch.score[1 - h]))
    result.kicks = (kicks[h], kicks[1 - h])
    result.home_stats, result.away_stats = (
        team.stats() if hasattr(team, "stats") else None for team in (home_team, away_team)
    )
    return result
