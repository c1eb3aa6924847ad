"""SchemaDemo: motor schemas, summed (docs/teams.md).

Each player adds up weighted vectors and drives along the sum, clipped to length 1 (its length is
the speed). A player not yet behind the ball avoids its teammates, swirls round the ball and heads
for the point halfway between its goal and the ball; once behind the ball the forwards make for the
kick spot while the goalie goes at the ball on a leash to its goal. It kicks whenever it can.
"""

from __future__ import annotations

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.registry import register_team
from soccer_env.teams.skills import (
    angle, attraction, avoid, behind_ball_in_x, clip_length, commands, kick_spot, points, swirl,
)


class SchemaDemo(Team):
    name = "schema"

    AVOID_WEIGHT, SWIRL_WEIGHT, HOME_WEIGHT, SPOT_WEIGHT = 0.8, 1.2, 1.0, 1.0
    BALL_WEIGHT, GOAL_WEIGHT = 1.0, 1.2
    """The goalie's schemas once behind the ball."""
    AVOID_SAFETY, AVOID_INFLUENCE = 0.16, 1.0
    SWIRL_INFLUENCE = 0.5
    LEASH = (0.2, 0.3)
    """The goalie's pull to its goal: zero within 0.2 of it, full beyond 0.3."""

    def reset(self, config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(config, rng)
        R = config.robot_radius
        self.goal = complex(config.half_length, 0.0)
        self.own_goal = -self.goal
        self.margin = R / 2
        self.touching = R + config.ball_radius  # the swirl is full strength against the ball
        self.kick_offset = R
        self.arrive = config.ball_radius  # attractions are full strength until almost there

    def act(self, view: TeamView) -> np.ndarray:
        c = self.config
        pos = points(view.own_pos)
        ball = complex(view.ball[0], view.ball[1])
        spot = kick_spot(ball, self.goal, self.kick_offset)
        halfway = (self.own_goal + ball) / 2
        apart = (self.AVOID_WEIGHT * avoid(pos, pos, c, self.AVOID_SAFETY, self.AVOID_INFLUENCE)).tolist()
        headings, speeds = [], []
        for i, p in enumerate(pos.tolist()):
            if not behind_ball_in_x(p, ball, self.margin):
                v = (apart[i] + self.SWIRL_WEIGHT * swirl(p, ball, spot, self.touching, self.SWIRL_INFLUENCE)
                     + self.HOME_WEIGHT * attraction(p, halfway, 0.0, self.arrive))
            elif i == 0:
                v = (self.BALL_WEIGHT * attraction(p, ball, 0.0, self.arrive)
                     + self.GOAL_WEIGHT * attraction(p, self.own_goal, *self.LEASH))
            else:
                v = apart[i] + self.SPOT_WEIGHT * attraction(p, spot, 0.0, self.arrive)
            v = clip_length(v)
            headings.append(angle(v))
            speeds.append(abs(v))
        return commands(headings, speeds, [True] * len(headings))


register_team("schema", SchemaDemo, "SchemaDemo: summed motor schemas (avoid, swirl, attract), "
              "kicks whenever it can")
