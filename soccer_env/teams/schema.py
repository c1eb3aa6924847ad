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
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.skills import (
    angle,
    attraction,
    avoid_robots,
    behind_ball_in_x,
    clip_length,
    commands,
    kick_spot,
    points,
    swirl,
    toward,
)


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
        apart = (self.AVOID_WEIGHT * avoid_robots(pos, pos, R, self.safety, self.AVOID_SPHERE)).tolist()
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
