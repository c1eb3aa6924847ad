"""DTeam: fixed roles by player number, ported rule for rule (docs/teams.md, DTeam).

A goalie that charges a ball behind it and otherwise shuffles along its goal line; a backup that
gets behind a point 3R goal-side of the ball; an "offside" blocker that drives into the opponents'
goalie; a driver that gets behind the ball and charges the goal; a centre that gets behind the
field's centre. The backup and the centre drive when they think themselves closest to the ball.

The original compares raw angles, some in (-pi, pi] and some in [0, 2pi), so it plays differently
at each end; the rules are therefore evaluated in the absolute frame (``TeamView.side`` says which
end), and only the headings sent back are turned into the own frame. The decision is one numba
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
    avoid_collision,
    clip_rad,
    drive_ball,
    get_behind,
    motor_row,
    to_points,
)

GOALIE, BACKUP, BLOCKER, DRIVER, CENTRE = range(5)
SHUFFLE_LEAN = 7.0
"""The goalie shuffles along (SIDE, +-7): about 8 degrees off the y axis, towards its goal."""


class Constants(NamedTuple):
    """DTeam's distances, from the robot radius R."""

    beside: float  # get_behind's distance from its point: 1.8R
    backup_shift: float  # the backup's point from the ball, towards its own goal in x: 3R
    too_close: float  # avoid_collision, to a rim: 1.4R
    box_x: float  # the goalie's box, from its goal centre: 1.4R in x, 4.25R in y
    box_y: float
    still: float  # the goalie stands when the ball is this close in y: 0.15R
    charge_bearing: float  # the original compares the ball's bearing (rad) with 4R
    shot_range: float  # the driver's shooting range, to the goal centre: 15R


@njit
def decide(own_pos, opp_pos, ball_xy, headings, sx, side, alone, can_kick, L, R, c, out):
    """Every player's motor command into out (n, 3), from the view's own-frame arrays; ``sx`` -1
    mirrors them into the absolute frame of the east team."""
    own, opp = to_points(own_pos, sx), to_points(opp_pos, sx)
    ball, goal = complex(sx * ball_xy[0], ball_xy[1]), complex(sx * L, 0.0)
    n, m = own.shape[0], opp.shape[0]
    for i in range(n):
        me = own[i]
        b, g, h = ball - me, goal - me, -goal - me
        # egocentric vectors to the nearest point of each robot's rim (none on the first step)
        mate, mate_r, nearest, nearest_r = 0j, math.inf, 0j, math.inf
        opp_v, opp_r, near_opp, goalie_v, goalie_r, goalie = 0j, math.inf, -1, 0j, math.inf, -1
        if not alone:
            for j in range(n):
                if j != i:
                    d = own[j] - me
                    v = d * (1 - R / abs(d))
                    if abs(v) < mate_r:
                        mate, mate_r = v, abs(v)
                    if abs(v - b) < nearest_r:
                        nearest, nearest_r = v, abs(v - b)
            for j in range(m):
                d = opp[j] - me
                v = d * (1 - R / abs(d))
                if abs(v) < opp_r:
                    opp_v, opp_r, near_opp = v, abs(v), j
                if abs(v - g) < goalie_r:
                    goalie_v, goalie_r, goalie = v, abs(v - g), j
        # closest to the ball: the teammates' rim point nearest the ball is farther than my centre
        closest = abs(nearest - b) > abs(b)
        speed, kick = 1.0, False
        if i == GOALIE:
            if side * b.real > 0:  # the ball is behind me: at it, kicking whatever way I face
                heading, kick = angle(b), True
            elif abs(h.real) > c.box_x or abs(h.imag) > c.box_y:
                heading = angle(h)
            else:
                heading = math.atan2(SHUFFLE_LEAN if b.imag > 0 else -SHUFFLE_LEAN, side)
                speed = 1.0 if abs(b.imag) >= c.still else 0.0
        elif i == DRIVER or ((i == BACKUP or i == CENTRE) and closest):
            rotation = clip_rad(headings[i] if sx > 0 else math.pi - headings[i])  # in [0, 2pi)
            heading, kick = drive_ball(
                b, g, rotation, mate, opp_v, c.beside, c.too_close, c.charge_bearing, c.shot_range
            )
        elif i == BLOCKER:
            move = goalie_v + R * (g - goalie_v) / abs(g - goalie_v)  # 0.06 past its rim, goal-wards
            if goalie < 0 or goalie != near_opp:  # no backing off the goalie it shoves
                move = avoid_collision(move, mate, opp_v, c.too_close)
            heading = angle(move)
        else:
            if i == BACKUP:
                p = b + side * c.backup_shift
                a = angle(p)
            else:  # the centre's vector is its negated position, whose angle lies in [0, 2pi)
                p = -me
                a = clip_rad(angle(me) + math.pi)
            heading = angle(avoid_collision(get_behind(p, a, g, c.beside), mate, opp_v, c.too_close))
        motor_row(out, i, heading if sx > 0 else math.pi - heading, speed, kick and can_kick[i])


class DTeam(Team):
    """DTeam: fixed roles (goalie, backup, blocker, driver, centre)."""

    name = "dteam"
    tags = ("classic",)

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R = field_config.robot_radius
        self.constants = Constants(
            beside=1.8 * R,
            backup_shift=3 * R,
            too_close=1.4 * R,
            box_x=1.4 * R,
            box_y=4.25 * R,
            still=0.15 * R,
            charge_bearing=4 * R,
            shot_range=15 * R,
        )

    def side_constant(self, view: TeamView) -> float:
        """The original's SIDE: -1 for the west team, +1 for the east. The original keeps it in a
        static field, which every DTeam robot in the simulator shares, set by each robot's
        configure: all use the value of the last one configured. Against itself both teams
        therefore play with the east team's +1, which turns the west goalie into a chaser that
        kicks whenever it can and puts the west backup on the wrong side of the ball. Here it lives
        in the game's ``view.statics``, set at the game's first step (time 0), so games run
        interleaved in one process keep their own."""
        if view.time == 0 or "dteam.side" not in view.statics:
            view.statics["dteam.side"] = 1.0 if view.side else -1.0
        return view.statics["dteam.side"]

    def act(self, view: TeamView) -> np.ndarray:
        out = np.empty((len(view.own_pos), 3), dtype=np.float32)
        # the first step's sensors see no robots (docs/teams.md, The first step)
        decide(
            view.own_pos,
            view.opp_pos,
            view.ball,
            view.own_heading,
            -1.0 if view.side else 1.0,
            self.side_constant(view),
            view.time == 0,
            view.can_kick,
            self.field_config.half_length,
            self.field_config.robot_radius,
            self.constants,
            out,
        )
        return out
