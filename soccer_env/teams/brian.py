"""BrianTeam: homogeneous, always at full speed, ported rule for rule (shared/reference/teams.md
section 4).

A player that has the ball (near it, and the ball's bearing inside the angle its bearings to the
opponents' posts span) drives straight at the ball, kicking only inside the original's shooting
disc or in its own goal box. The others: whoever thinks itself closest runs to 0.08 behind the ball
in x, swerving 60 degrees when near but not behind it; an up-field player closest to its own goal
returns to the centre spot; the rest back away from a very close opponent or teammate, else head
for the ball. Every rule is symmetric under the mirror, so it runs in the own frame.
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.registry import register_team
from soccer_env.teams.skills import angle, commands


def rim_points(me: complex, others: list[complex], radius: float) -> list[complex]:
    """The point of each other robot's rim nearest me, as the original teams rebuild it from their
    sensed rim vectors (me + vector)."""
    return [o - radius * (o - me) / abs(o - me) for o in others]


def closest_to(me: complex, mates: list[complex], x: complex, margin: float) -> bool:
    """Whether no teammate's rim point (nearest me) is nearer ``x`` than my centre by more than
    ``margin``: several players, or all of them when they see no teammates, can be "closest"."""
    mine = abs(me - x) - margin
    return not any(abs(q - x) < mine for q in mates)


def keep_clear(me: complex, mates: list[complex], opps: list[complex], opp_gap: float,
               mate_gap: float) -> tuple[complex, int | None] | None:
    """The rim point to head straight away from: the closest opponent's when its rim is nearer
    than ``opp_gap`` (with its index in ``opps``), else the closest teammate's when nearer than
    ``mate_gap`` (index None); None when neither is."""
    for points, gap, kind in ((opps, opp_gap, True), (mates, mate_gap, False)):
        k = min(range(len(points)), key=lambda k: abs(points[k] - me), default=None)
        if k is not None and abs(points[k] - me) < gap:
            return points[k], (k if kind else None)
    return None


def wrap0(a: float) -> float:
    """An angle into [-pi, pi], as the originals' normalize_zero does it."""
    return (a + math.pi) % (2 * math.pi) - math.pi


def between_posts(bearing: float, top: float, bottom: float) -> bool:
    """Whether ``bearing`` lies inside the angle between the two post bearings (the originals'
    "0 between the wrapped differences", ends included)."""
    a, b = wrap0(top - bearing), wrap0(bottom - bearing)
    return min(a, b) <= 0.0 <= max(a, b)


class BrianTeam(Team):
    name = "brian"

    MARGIN = 0.05
    """A teammate is nearer only by more than this (the original's fudge factor)."""
    SWERVE = math.pi / 3
    """Near the ball but not behind it, the chaser turns this far off its target."""

    def reset(self, config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(config, rng)
        R, L = config.robot_radius, config.half_length
        self.goal = complex(L, 0.0)
        self.posts = (complex(L, 0.21), complex(L, -0.21))  # the code's goal width, 0.42
        self.near = R + 0.01 + 0.05  # the code's ball radius, 0.01, and closeness
        self.behind = R + 0.02  # the approach point's distance behind the ball, in x
        self.top_half = 0.1  # "top half of the field" is y > 0.1 in the code
        self.shooting_disc = 0.3  # |G - 2M| < 0.3: the code subtracts my position twice
        self.goal_box = 1.0  # x < -1.0: in my own goal box
        self.opp_gap, self.mate_gap = 2 * R, 4 * R

    def act(self, view: TeamView) -> np.ndarray:
        R = self.config.robot_radius
        east = view.side == 1
        own = [complex(x, y) for x, y in view.own_pos.tolist()]
        opp = [complex(x, y) for x, y in view.opp_pos.tolist()]
        ball = complex(view.ball[0], view.ball[1])
        alone = view.time == 0  # the first step's sensors see no robots (teams.md 0.2)
        headings, kicks = [], []
        for i, me in enumerate(own):
            mates = [] if alone else rim_points(me, own[:i] + own[i + 1:], R)
            heading, kick = angle(ball - me), False
            if self.has_ball(me, ball):
                # the shot's clear-line test reduces to having the ball (teams.md 4.1)
                kick = abs(self.goal - 2 * me) < self.shooting_disc or me.real < -self.goal_box
            elif closest_to(me, mates, ball, self.MARGIN):
                heading = angle(ball - self.behind - me)
                if abs(me - ball) <= self.near:  # near, not behind: swerve round it
                    heading += self.SWERVE if me.imag > self.top_half else -self.SWERVE
            elif (closest_to(me, mates, -self.goal, self.MARGIN)
                  and (me.real >= 0 if east else me.real > 0)):  # the code's test is me.x > 0, absolute
                heading = angle(-me)  # back to the centre spot
            else:
                away = keep_clear(me, mates, rim_points(me, opp, R), self.opp_gap, self.mate_gap)
                if away is not None:
                    heading = angle(me - away[0])
            headings.append(heading)
            kicks.append(kick and view.can_kick[i])
        return commands(headings, [1.0] * len(headings), kicks)

    def has_ball(self, me: complex, ball: complex) -> bool:
        """Near the ball, the ball ahead in x, and its bearing inside my post wedge."""
        if abs(me - ball) > self.near or ball.real <= me.real:
            return False
        top, bottom = (angle(p - me) for p in self.posts)
        return between_posts(angle(ball - me), top, bottom)


register_team("brian", BrianTeam, "BrianTeam: drives at the ball when behind it, one or more "
              "chasers, a centre-spot fallback; kicks only near the goal or to clear")
