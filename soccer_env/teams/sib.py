"""SibHeteroG: BasicTeam's posts with a cherry picker and a goalie on its line, ported rule for
rule from its source (docs/teams.md).

Each player drives at full speed at one point. Far from the ball the goalie (0) runs to its goal
line at the ball's height, player 1 waits beside the centre spot (the "cherry picker", which the
ball comes back to after every reset), players 2 and 4 hold spots a quarter of the field's width
north and south of the back spot 5R behind the ball; nearer the ball (0.5 for the goalie, 5R for
the others, and player 1 only while it is itself within 5R of the centre) each heads for the kick
spot R behind the ball and, within 1.1R, at the ball. Player 3, the lead forward, always goes for
the kick spot or the ball. Players 1, 2 and 4 turn away from a teammate whose rim is within 2R.
Everyone kicks whenever it can, but outside its own quarter of the field only (the goalie
everywhere).

Every rule is symmetric under the mirror, so it runs in the own frame, in one numba kernel.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.jit import njit
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.skills import angle, motor_row, to_points

GOALIE, CHERRY, NORTH, LEAD, SOUTH = range(5)


class Constants(NamedTuple):
    """SibHeteroG's numbers, own frame, from the original's (R the robot radius)."""

    goal: float  # their goal's x
    kick_spot: float  # the kick spot and the back spot: R and 5R behind the ball, from their goal
    back_spot: float
    wing: float  # players 2 and 4: the back spot moved a quarter of the field's width in y
    cherry: float  # player 1 waits at (-cherry, 0): 0.2 from the centre spot, on its own side
    far: float  # beyond 5R from the ball a field player keeps its post ...
    goalie_far: float  # ... the goalie beyond 0.5
    at_ball: float  # within 1.1R it drives at the ball itself
    goalie_band: float  # the goalie stops following the ball's height beyond y = +-0.2
    crowded: float  # turn away from a teammate's rim within 2R
    own_quarter: float  # no kicks from behind x = -L/2 (the goalie apart)


@njit
def decide(own_pos, ball_xy, alone, can_kick, R, c, out):
    """Every player's motor command into out (n, 3), from the view's own-frame arrays; ``alone``:
    the first step, when the original's sensors list no teammates."""
    own = to_points(own_pos, 1.0)
    ball = complex(ball_xy[0], ball_xy[1])
    goal = complex(c.goal, 0.0)
    n = own.shape[0]
    back = (ball - goal) / abs(ball - goal)  # from their goal through the ball
    for i in range(n):
        me = own[i]
        b = ball - me
        # the nearest teammate's rim, first in the original's (description-file) order on a tie
        closest, closest_r = 0j, 99999.0
        if not alone:
            for jj in range(n):
                j = (jj + 1) % n
                if j != i:
                    d = own[j] - me
                    v = d * (1 - R / abs(d))
                    if abs(v) < closest_r:
                        closest, closest_r = v, abs(v)
        near = (ball + c.kick_spot * back - me) if abs(b) > c.at_ball else b
        if i == GOALIE:
            if abs(b) > c.goalie_far:
                # to its goal line at the ball's height, or straight at the line when the ball
                # is farther out than I am beyond +-0.2
                y = b.imag
                if (b.imag > 0 and me.imag > c.goalie_band) or (b.imag < 0 and me.imag < -c.goalie_band):
                    y = 0.0
                target = complex(-c.goal - me.real, y)
            else:
                target = near
        elif i == LEAD:
            target = near
        else:
            if i == CHERRY:
                post = complex(-c.cherry, 0.0) - me
                far = abs(b) > c.far or abs(me) > c.far
            else:
                wing = c.wing if i == NORTH else -c.wing
                post = ball + c.back_spot * back + complex(0.0, wing) - me
                far = abs(b) > c.far
            target = post if far else near
            if closest_r < c.crowded:
                target = -closest
        kick = can_kick[i] and (me.real > -c.own_quarter or i == GOALIE)
        motor_row(out, i, angle(target), 1.0, kick)


class SibHeteroG(Team):
    """SibHeteroG: BasicTeam's posts with a cherry picker by the centre spot and a goalie on its
    line; no kicks from its own quarter."""

    name = "sib"
    tags = ("classic",)

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R = field_config.robot_radius
        self.constants = Constants(
            goal=field_config.half_length,
            kick_spot=R,
            back_spot=5 * R,
            wing=field_config.half_width / 2,
            cherry=0.2,
            far=5 * R,
            goalie_far=0.5,
            at_ball=1.1 * R,
            goalie_band=0.2,
            crowded=2 * R,
            own_quarter=field_config.half_length / 2,
        )

    def act(self, view: TeamView) -> np.ndarray:
        out = np.empty((len(view.own_pos), 3), dtype=np.float32)
        # the first step's sensors see no robots (docs/teams.md)
        decide(
            view.own_pos,
            view.ball,
            view.time == 0,
            view.can_kick,
            self.field_config.robot_radius,
            self.constants,
            out,
        )
        return out
