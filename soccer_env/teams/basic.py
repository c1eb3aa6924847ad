"""BasicTeam, the simplest complete SoccerBots team (docs/teams.md, BasicTeam).

Everyone drives at full speed and kicks whenever it can. Far from the ball (over 0.5) each player
keeps its post: the goalie halfway between its goal and the ball, player 1 a back spot 5R behind
the ball on the line from the goal through it, players 2 and 4 that spot moved 0.7 north and south
(not clipped to the field); nearer, it drives straight at the kick spot R behind the ball, from
whichever side it is on, and, closer still, at the ball. Player 3, the lead forward, goes for the
kick spot, or the ball within 0.3, at any distance. All but the lead forward turn away from the
nearest teammate whose rim is within 0.3, whatever else they were doing.
"""

from __future__ import annotations

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.skills import angle, back_away, commands, kick_spot, points


class BasicTeam(Team):
    """BasicTeam: fixed posts far from the ball, straight at the kick spot near it, full speed,
    kicks whenever it can."""

    name = "basic"
    tags = ("classic",)

    FAR = 0.5
    """Beyond this from the ball a player keeps its post (the lead forward apart)."""
    AT_BALL = (0.1, 0.3, 0.3, 0.3, 0.3)
    """Within these (by player) a player drives at the ball rather than the kick spot."""
    WING = (0.0, 0.0, 0.7, 0.0, -0.7)
    """Sideways offsets of each player's post from the back spot."""
    CROWDED = 0.3
    """A player with a teammate's rim closer than this turns away from it (lead forward apart)."""
    LEAD_FORWARD = 3

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R = field_config.robot_radius
        self.goal = complex(field_config.half_length, 0.0)
        self.own_goal = -self.goal
        self.back_offset = 5 * R
        self.kick_offset = R
        self.gaps = np.full(field_config.n_players, self.CROWDED)
        self.step_away = np.arange(field_config.n_players) != self.LEAD_FORWARD

    def act(self, view: TeamView) -> np.ndarray:
        pos = points(view.own_pos)
        ball = complex(view.ball[0], view.ball[1])
        spot = kick_spot(ball, self.goal, self.kick_offset)
        back = kick_spot(ball, self.goal, self.back_offset)
        crowded, away = back_away(pos, pos, self.field_config.robot_radius, self.gaps)
        # the original's first step sees no teammates (docs/teams.md, The first step), so nobody turns away
        alone = view.time == 0
        headings = []
        for i, p in enumerate(pos.tolist()):
            d = abs(ball - p)
            if i != self.LEAD_FORWARD and d > self.FAR:
                target = (self.own_goal + ball) / 2 if i == 0 else back + 1j * self.WING[i]
            else:
                target = spot if d > self.AT_BALL[i] else ball
            turn_away = crowded[i] and self.step_away[i] and not alone
            headings.append(away[i] if turn_away else angle(target - p))
        n = len(headings)
        return commands(headings, [1.0] * n, [True] * n)
