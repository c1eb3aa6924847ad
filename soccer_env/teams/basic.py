"""BasicTeam, the simplest complete SoccerBots team (docs/teams.md).

Everyone drives at full speed and kicks whenever it can. Far from the ball (over 0.5) each player
keeps its post: the goalie halfway between its goal and the ball, player 1 a back spot 5R behind
the ball, players 2 and 4 that spot moved 0.7 to either side; near it they go for the kick spot
(round the ball when they are on its far side) and, closer still, straight at the ball. Player 3, the lead forward, always goes for the ball. All
but the lead forward first step away from a teammate closer than 0.3.
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.registry import register_team
from soccer_env.teams.skills import (
    angle, back_away, commands, curl_behind, inside, kick_spot, points,
)


class BasicTeam(Team):
    name = "basic"

    FAR = 0.5
    """Beyond this from the ball a player keeps its post."""
    STRAIGHT_AT = (0.1, 0.3, 0.3, 0.3, 0.3)
    """Within these (by player) a player drives straight at the ball rather than the kick spot."""
    WING = (0.0, 0.0, 0.7, 0.0, -0.7)
    """Sideways offsets of each player's post from the back spot."""
    CROWDED = 0.3
    """A player with a teammate closer than this steps away from it first (lead forward apart)."""
    LEAD_FORWARD = 3

    def reset(self, config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(config, rng)
        R = config.robot_radius
        self.goal = complex(config.half_length, 0.0)
        self.own_goal = -self.goal
        self.back_offset = 5 * R
        self.kick_offset = R  # driving through it touches the ball at its centre
        self.around = 2 * R  # reaching the kick spot from the far side means going round the ball
        self.gaps = np.full(config.n_players, self.CROWDED)
        self.step_away = np.arange(config.n_players) != self.LEAD_FORWARD

    def act(self, view: TeamView) -> np.ndarray:
        c = self.config
        pos = points(view.own_pos)
        ball = complex(view.ball[0], view.ball[1])
        back = kick_spot(ball, self.goal, self.back_offset)
        crowded, away = back_away(pos, pos, c, self.gaps)
        headings = []
        for i, p in enumerate(pos.tolist()):
            d = abs(ball - p)
            if crowded[i] and self.step_away[i]:
                headings.append(away[i])
                continue
            if d > self.FAR and i != self.LEAD_FORWARD:
                post = (self.own_goal + ball) / 2 if i == 0 else back + 1j * self.WING[i]
                target = inside(post, c, c.robot_radius)
            else:
                target = ball if d <= self.STRAIGHT_AT[i] else curl_behind(
                    p, ball, self.goal, self.kick_offset, self.around, math.pi / 2)
            headings.append(angle(target - p))
        n = len(headings)
        return commands(headings, [1.0] * n, [True] * n)


register_team("basic", BasicTeam, "BasicTeam: fixed posts far from the ball, kick spot near it, "
              "full speed, kicks whenever it can")
