"""BrianTeam: homogeneous, always at full speed, ported rule for rule (docs/teams.md,
BrianTeam).

A player that has the ball (near it, and the ball's bearing inside the angle its bearings to the
opponents' posts span) drives straight at the ball, kicking only inside the original's shooting
disc or in its own goal box. The others: whoever thinks itself closest runs to 0.08 behind the ball
in x, swerving 60 degrees when near but not behind it; an up-field player closest to its own goal
returns to the centre spot; the rest back away from a very close opponent or teammate, else head
for the ball. Every rule is symmetric under the mirror, so it runs in the own frame, in one numba
kernel (its helpers are skills.py's).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.jit import njit
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.skills import (
    angle,
    between_posts,
    closest_to,
    motor_row,
    nearest,
    rim_points,
    to_points,
)

SWERVE = math.pi / 3
"""Near the ball but not behind it, the chaser turns this far off its target."""


class Constants(NamedTuple):
    """BrianTeam's numbers, own frame, from the original's constants (its goal width 0.42, its
    ball radius 0.01)."""

    goal: float  # their goal's x
    post: float  # the posts' y
    near: float  # near the ball: R + 0.01 + 0.05
    behind: float  # the approach point's distance behind the ball, in x: R + 0.02
    top_half: float  # "top half of the field" is y > 0.1 in the code
    disc: float  # the shooting disc: |G - 2M| < 0.3, the code subtracts my position twice
    goal_box: float  # x < -1.0: in my own goal box
    opp_gap: float  # backing away from an opponent's rim (2R), a teammate's (4R)
    mate_gap: float
    margin: float  # a teammate is nearer only by more than this (the code's fudge factor)


@njit
def decide(own_pos, opp_pos, ball_xy, east, alone, can_kick, R, c, out):
    """Every player's motor command into out (n, 3), from the view's own-frame arrays."""
    own, opp = to_points(own_pos, 1.0), to_points(opp_pos, 1.0)
    ball = complex(ball_xy[0], ball_xy[1])
    n = own.shape[0]
    goal = complex(c.goal, 0.0)
    top, bottom = complex(c.goal, c.post), complex(c.goal, -c.post)
    mates = np.empty(n, dtype=np.complex128)
    opps = np.empty(opp.shape[0], dtype=np.complex128)
    for i in range(n):
        me = own[i]
        count = 0 if alone else rim_points(me, own, i, R, mates)
        heading, kick = angle(ball - me), False
        near = abs(me - ball) <= c.near
        if (
            near
            and ball.real > me.real
            and between_posts(angle(ball - me), angle(top - me), angle(bottom - me))
        ):
            # it has the ball; the shot's clear-line test reduces to that (docs/teams.md, BrianTeam's
            # predicates)
            kick = abs(goal - 2 * me) < c.disc or me.real < -c.goal_box
        elif closest_to(me, mates, count, ball, c.margin):
            heading = angle(ball - c.behind - me)
            if near:  # near, not behind: swerve round it
                heading += SWERVE if me.imag > c.top_half else -SWERVE
        elif closest_to(me, mates, count, -goal, c.margin) and (me.real >= 0 if east else me.real > 0):
            heading = angle(-me)  # back to the centre spot (the code's test is me.x > 0, absolute)
        else:
            m = 0 if alone else rim_points(me, opp, -1, R, opps)
            j = nearest(me, opps, m)
            if j >= 0 and abs(opps[j] - me) < c.opp_gap:
                heading = angle(me - opps[j])
            else:
                j = nearest(me, mates, count)
                if j >= 0 and abs(mates[j] - me) < c.mate_gap:
                    heading = angle(me - mates[j])
        motor_row(out, i, heading, 1.0, kick and can_kick[i])


class BrianTeam(Team):
    """BrianTeam: drives at the ball when behind it, one or more chasers, a centre-spot fallback;
    kicks only near the goal or to clear."""

    name = "brian"
    tags = ("classic",)

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R = field_config.robot_radius
        self.constants = Constants(
            goal=field_config.half_length,
            post=0.21,
            near=R + 0.01 + 0.05,
            behind=R + 0.02,
            top_half=0.1,
            disc=0.3,
            goal_box=1.0,
            opp_gap=2 * R,
            mate_gap=4 * R,
            margin=0.05,
        )

    def act(self, view: TeamView) -> np.ndarray:
        out = np.empty((len(view.own_pos), 3), dtype=np.float32)
        # the first step's sensors see no robots (docs/teams.md, The first step)
        decide(
            view.own_pos,
            view.opp_pos,
            view.ball,
            view.side == 1,
            view.time == 0,
            view.can_kick,
            self.field_config.robot_radius,
            self.constants,
            out,
        )
        return out
