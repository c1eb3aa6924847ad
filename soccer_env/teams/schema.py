"""SchemaDemo: Clay motor schemas, summed (docs/teams.md, SchemaDemo).

Each player adds up weighted vectors and drives along the sum, clipped to length 1 (its length is
the speed). A player not yet behind the ball (in x, by R/2) avoids its teammates, swirls round the
ball towards the side where the point halfway between its goal and the ball lies, and heads for
that point; once behind the ball the forwards make for the kick spot R behind it while avoiding
their teammates, and the goalie goes at the ball on a leash to its goal. It kicks whenever it can.
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.jit import njit
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.skills import (
    angle,
    attraction,
    behind_ball_in_x,
    clip_length,
    commands,
    kick_spot,
    points,
    toward,
)

INFINITE = 1e14
"""Clay's repulsion inside the safety zone: it drowns every other schema."""


@njit
def avoid_teammates(pos, R, safety, sphere):
    """(n,) Clay's AvoidArray on each player's teammates (rims, as sensed): a vector away from each,
    INFINITE inside ``safety``, (sphere - r)/(sphere - safety) up to ``sphere``; a sum longer than 1
    is cut to the largest single contribution (the original's normalisation)."""
    n = pos.shape[0]
    out = np.zeros_like(pos)
    for i in range(n):
        total = 0j
        biggest = 0.0
        for j in range(n):
            v = pos[i] - pos[j]
            d = abs(v)
            if j == i or d == 0.0:
                continue
            r = d - R
            if r < safety:
                size = INFINITE
            elif r < sphere:
                size = (sphere - r) / (sphere - safety)
            else:
                continue
            total += size / d * v
            biggest = max(biggest, size)
        length = abs(total)
        out[i] = total * (biggest / length) if length > 1.0 else total
    return out


def swirl(to_ball: complex, to_reference: complex, sphere: float) -> complex:
    """Clay's Swirl round the ball with safety 0: perpendicular to the ball's direction, turned to
    the side of ``to_reference`` (zero when that is more than 90 degrees off the ball's), of length
    (sphere - d)/sphere at ball distance d."""
    d = abs(to_ball)
    if d >= sphere:
        return 0j
    delta = math.remainder(angle(to_reference) - angle(to_ball), 2 * math.pi)
    if abs(delta) >= math.pi / 2:
        return 0j
    turn = 1j if delta >= 0 else -1j
    return (sphere - d) / sphere * turn * to_ball / d


class SchemaDemo(Team):
    """SchemaDemo: summed Clay motor schemas (avoid, swirl, attract), kicks whenever it can."""

    name = "schema"
    tags = ("classic",)

    AVOID_WEIGHT, SWIRL_WEIGHT, HOME_WEIGHT, SPOT_WEIGHT = 0.8, 1.2, 1.0, 1.0
    BALL_WEIGHT, GOAL_WEIGHT = 1.0, 1.2
    """The goalie's schemas once behind the ball."""
    AVOID_SPHERE = 1.0
    SWIRL_SPHERE = 0.5
    LEASH = (0.2, 0.3)
    """The goalie's pull to its goal: zero within 0.2 of it, full beyond 0.3."""

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R = field_config.robot_radius
        self.goal = complex(field_config.half_length, 0.0)
        self.own_goal = -self.goal
        self.margin = R / 2
        self.kick_offset = R
        self.safety = R + 0.1

    def act(self, view: TeamView) -> np.ndarray:
        n = len(view.own_pos)
        if view.time == 0:
            # the original's Clay caches answer nothing at time 0: absolute east at full speed
            east = 0.0 if view.side == 0 else math.pi
            return commands([east] * n, [1.0] * n, [True] * n)
        R = self.field_config.robot_radius
        pos = points(view.own_pos)
        ball = complex(view.ball[0], view.ball[1])
        spot = kick_spot(ball, self.goal, self.kick_offset)
        halfway = (self.own_goal + ball) / 2
        apart = (self.AVOID_WEIGHT * avoid_teammates(pos, R, self.safety, self.AVOID_SPHERE)).tolist()
        headings, speeds = [], []
        for i, p in enumerate(pos.tolist()):
            if not behind_ball_in_x(p, ball, self.margin):
                v = (
                    apart[i]
                    + self.SWIRL_WEIGHT * swirl(ball - p, halfway - p, self.SWIRL_SPHERE)
                    + self.HOME_WEIGHT * toward(halfway - p)
                )
            elif i == 0:
                v = self.BALL_WEIGHT * toward(ball - p) + self.GOAL_WEIGHT * attraction(
                    p, self.own_goal, *self.LEASH
                )
            else:
                v = apart[i] + self.SPOT_WEIGHT * toward(spot - p)
            v = clip_length(v, 1.0)
            headings.append(angle(v))
            speeds.append(abs(v))
        return commands(headings, speeds, [True] * n)
