"""LoneForwardTeamHomoG: one forward, four defenders on their goal line, ported rule for rule
(docs/teams.md).

Homogeneous, no memory, full speed always. The player that thinks itself closest to the ball (no
teammate's rim point nearer it than 0.95 of its own distance) is the forward: from the goal side of
the ball it swirls to a point 2R north or south of the ball, on its own side; otherwise it heads for
the kick spot R behind the ball and, once within 0.1R of that spot, drives at the ball, kicking when
it can and their goal is within 1 m. Everyone else runs back to its own goal line, to a y that
follows its own y and the ball's a little, stepping straight north or south away from a teammate
whose rim is within 0.08; a "trapped" rule near the goal line turns it along (2, 1) or (-2, -1),
absolute, at either end.

The original writes its defending target into the vector of its own goal and then reads that
vector again as the goal: its later tests see the target, not the goal, and one of them sets an
absolute x from y, which does not mirror. The rules are therefore evaluated in absolute coordinates
(``TeamView.side`` gives the end), and only the headings sent back are turned into the own frame.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.jit import njit
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.skills import angle, motor_row, set_angle, set_length, to_points

NOBODY = 99999.0
"""The original's distance to the closest teammate when it sees none."""


class Constants(NamedTuple):
    """LoneForwardTeamHomoG's numbers, from the robot radius R."""

    spot: float  # the kick spot, R behind the ball on the line from their goal centre
    front: float  # the test point, 2R in front of the ball on that line
    swirl: float  # the swirl points, 2R north and south of the ball
    at_spot: float  # on the kick spot within 0.1R: drive at the ball
    shot_range: float  # kicks within 1 m of their goal centre
    modesty: float  # closest: no teammate's rim nearer the ball than 0.95 of my distance
    lead: float  # a defender's x leads by 0.01 of the ball's x offset
    line_reach: float  # the side-step test: |target x| < 2 (metres, the original's)
    crowded: float  # ... and a teammate's rim closer than 0.08
    step_aside: float  # ... side-step 1.5 times that teammate's y away
    trap_x: float  # the trapped test: |target x| < 5R and |(target y + goalie y / 2) / 2| > 3R
    trap_y: float


@njit
def defend(b, h, mate, mate_r, c):
    """A defender's target, as a vector from me (``b``, ``h``: to the ball and to my own goal
    centre; ``mate``: to the closest teammate's rim)."""
    halfway = set_length(h + b, 0.5 * abs(h + b))  # to halfway between my goal centre and the ball
    target = complex(h.real + c.lead * b.real, (h.imag + 0.5 * halfway.imag) / 2)
    # the original wrote the target into its goal vector: from here on "the goal" is the target
    if abs(target.real) < c.line_reach and mate_r < c.crowded:
        # away from it, turned through the polar form: a teammate straight east or west leaves
        # a rounding error in y, whose sign the side-step follows
        target = complex(0.0, c.step_aside * set_angle(mate, angle(mate) + math.pi).imag)
    if abs(target.real) < c.trap_x and abs((target.imag + 0.5 * halfway.imag) / 2) > c.trap_y:
        target = complex(2 * target.imag, target.imag)  # x set to -500 x, then to 2 y
    return target


@njit
def decide(own_pos, opp_pos, ball_xy, sx, alone, can_kick, L, R, c, out):
    """Every player's motor command into out (n, 3), from the view's own-frame arrays; ``sx`` -1
    mirrors them into the absolute frame of the east team."""
    own = to_points(own_pos, sx)
    ball, goal = complex(sx * ball_xy[0], ball_xy[1]), complex(sx * L, 0.0)
    n = own.shape[0]
    for i in range(n):
        me = own[i]
        b, g, h = ball - me, goal - me, -goal - me
        # the closest teammate's rim, and the teammates' rim points' least distance to the ball
        mate, mate_r, to_ball = complex(NOBODY, 0.0), NOBODY, NOBODY
        if not alone:
            for j in range(n):
                if j != i:
                    d = own[j] - me
                    v = d * (1 - R / abs(d))
                    if abs(v) < mate_r:
                        mate, mate_r = v, abs(v)
                    to_ball = min(to_ball, abs(b - v))
        kick = False
        if c.modesty * abs(b) <= to_ball:  # the forward
            # R behind the ball and 2R in front of it, on the line from their goal centre
            spot, front = set_length(b - g, c.spot) + b, set_length(b - g, -c.front) + b
            if abs(spot) > abs(front):  # on the goal side: swirl round on my own side
                target = b + complex(0.0, c.swirl if b.imag < 0 else -c.swirl)
            elif abs(spot) < c.at_spot:  # on the spot: at the ball, kicking near their goal
                target = b
                kick = can_kick[i] and abs(g) <= c.shot_range
            else:
                target = spot
        else:
            target = defend(b, h, mate, mate_r, c)
        heading = angle(target)
        motor_row(out, i, heading if sx > 0 else math.pi - heading, 1.0, kick)


class LoneForward(Team):
    """LoneForwardTeamHomoG: the player closest to the ball attacks, the rest line up on their goal
    line."""

    name = "loneforward"
    tags = ("classic",)

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R = field_config.robot_radius
        self.constants = Constants(
            spot=R,
            front=2 * R,
            swirl=2 * R,
            at_spot=0.1 * R,
            shot_range=1.0,
            modesty=0.95,
            lead=0.01,
            line_reach=2.0,
            crowded=0.08,
            step_aside=1.5,
            trap_x=5 * R,
            trap_y=3 * R,
        )

    def act(self, view: TeamView) -> np.ndarray:
        out = np.empty((len(view.own_pos), 3), dtype=np.float32)
        # the first step's sensors see no robots (docs/teams.md)
        decide(
            view.own_pos,
            view.opp_pos,
            view.ball,
            -1.0 if view.side else 1.0,
            view.time == 0,
            view.can_kick,
            self.field_config.half_length,
            self.field_config.robot_radius,
            self.constants,
            out,
        )
        return out
