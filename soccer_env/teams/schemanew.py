"""SchemaNewHetero: SchemaDemo's Clay motor schemas with a three-bit state, ported rule for rule
from its source (docs/teams.md, SchemaNewHetero).

Each player sums weighted motor schemas and drives along the sum, clipped to length 1 (its length
is the speed). The state has three bits: behind the ball (the ball at least R/2 nearer the
opponents' goal in x), close to the ball (its centre within 0.05 of mine, which a ball resting on
a robot's rim, 0.06 out, never is) and closest to the ball (no teammate's rim point, nearest me,
as near it as my centre). Not behind the ball, everyone gets behind it as SchemaDemo does: avoid
teammates, swirl round the ball towards the point halfway between its own goal and the ball, head
for that point. Behind it, the field players make for the kick spot R behind the ball while
avoiding their teammates, and, close to the ball and closest, run for the opponents' goal
avoiding opponents instead; the goalie (player 0) makes for the kick spot only when closest, and
otherwise goes at the ball on a leash to its own goal. It kicks when it can and is behind the ball.

The rules are mirror-symmetric, so they run in the own frame; the decision is one numba kernel,
with the Clay schemas (avoid_robots, swirl) shared with SchemaDemo in skills.py.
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
    attraction,
    avoid_robots,
    behind_ball_in_x,
    clip_length,
    commands,
    kick_spot,
    motor_row,
    rim_points,
    swirl,
    to_points,
    toward,
)

GOALIE = 0


class Constants(NamedTuple):
    """SchemaNewHetero's schema parameters and weights (distances from the robot radius R)."""

    margin: float  # behind the ball: by R/2 in x
    close: float  # close to the ball: within 0.05, centre to centre
    kick_offset: float  # the sweet spot: R behind the ball
    mate_safety: float  # AvoidTeammates: infinite within R + 0.1 of a rim, zero beyond 1.0
    mate_sphere: float
    opp_safety: float  # AvoidOpponents: infinite within R - 0.01 of a rim, zero beyond 0.2
    opp_sphere: float
    swirl_sphere: float  # the swirl round the ball reaches 0.5
    leash_zero: float  # the pulls to a goal: zero within 0.2 of its centre, full beyond 0.3
    leash_full: float
    avoid_weight: float  # 0.8 on AvoidTeammates in every assemblage that has it
    swirl_weight: float  # get behind the ball: 1.2 swirl + 1.0 to halfway
    goal_weight: float  # 1.2 on the pull to a goal (backfield: own; downfield: theirs)


@njit
def decide(own_pos, opp_pos, ball_xy, can_kick, L, R, c, out):
    """Every player's motor command into out (n, 3), from the view's own-frame arrays."""
    own, opp = to_points(own_pos, 1.0), to_points(opp_pos, 1.0)
    ball, goal = complex(ball_xy[0], ball_xy[1]), complex(L, 0.0)
    n = own.shape[0]
    apart = avoid_robots(own, own, R, c.mate_safety, c.mate_sphere)
    clear = avoid_robots(own, opp, R, c.opp_safety, c.opp_sphere)
    spot = kick_spot(ball, goal, c.kick_offset)
    halfway = (ball - goal) / 2  # halfway between the own goal and the ball
    rims = np.empty(n, dtype=np.complex128)
    for i in range(n):
        p = own[i]
        b = ball - p
        behind = behind_ball_in_x(p, ball, c.margin)
        close = abs(b) < c.close
        # closest: my centre strictly nearer the ball than every teammate's rim point nearest me
        closest = True
        for j in range(rim_points(p, own, i, R, rims)):
            if abs(rims[j] - ball) <= abs(b):
                closest = False
        if not behind:  # get behind the ball
            v = c.avoid_weight * apart[i] + c.swirl_weight * swirl(b, halfway - p, c.swirl_sphere)
            v += toward(halfway - p)
        elif i == GOALIE and not closest:  # to the backfield: at the ball, on a leash to the goal
            v = toward(b) + c.goal_weight * attraction(p, -goal, c.leash_zero, c.leash_full)
        elif i != GOALIE and closest and close:  # downfield, avoiding opponents
            v = clear[i] + c.goal_weight * attraction(p, goal, c.leash_zero, c.leash_full)
        else:  # to the sweet spot
            v = c.avoid_weight * apart[i] + toward(spot - p)
        v = clip_length(v, 1.0)
        motor_row(out, i, angle(v), abs(v), behind and can_kick[i])  # Clay's b_And_bb


class SchemaNewHetero(Team):
    """SchemaNewHetero: SchemaDemo's schemas with closest and close bits; kicks only from behind
    the ball."""

    name = "schemanew"
    tags = ("classic",)

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R = field_config.robot_radius
        self.constants = Constants(
            margin=R / 2,
            close=0.05,
            kick_offset=R,
            mate_safety=R + 0.1,
            mate_sphere=1.0,
            opp_safety=R - 0.01,
            opp_sphere=0.2,
            swirl_sphere=0.5,
            leash_zero=0.2,
            leash_full=0.3,
            avoid_weight=0.8,
            swirl_weight=1.2,
            goal_weight=1.2,
        )

    def act(self, view: TeamView) -> np.ndarray:
        n = len(view.own_pos)
        if view.time == 0:
            # the original's Clay caches answer nothing at time 0: absolute east at full speed, and
            # its kick node (cached too) says no
            east = 0.0 if view.side == 0 else math.pi
            return commands([east] * n, [1.0] * n, [False] * n)
        out = np.empty((n, 3), dtype=np.float32)
        c = self.field_config
        decide(
            view.own_pos,
            view.opp_pos,
            view.ball,
            view.can_kick,
            c.half_length,
            c.robot_radius,
            self.constants,
            out,
        )
        return out
