"""JunTeamHeteroG, ported rule for rule from its source (docs/teams.md, JunTeamHeteroG).

The original carries several strategies (homogeneous, Kechze-like, SchemaDemo-like, ...) but plays
only the one it calls "dteam", a variant of DTeam's roles: player 0 is a stopper that drives into
the opposing goalie (DTeam's blocker); players 1 and 2 are centres, which get behind a spot 4R on
their own side of the field's centre, or dribble when closest to the ball; players 3 and 4 are
centres when closest to the field's centre (and not to the ball), dribblers otherwise. A dribbler
is DTeam's driver: it charges the goal when lined up behind the ball (raw angle tests) and gets
behind the ball otherwise. Everyone drives at full speed all the time.

Two quirks of the original decide its games:

- A dribbler's shot only arms a flag that is never cleared: from its first shot on, a player kicks
  whenever it can, for the rest of the game, whatever its role and whichever way it faces.
- Which end the team plays is a static field, shared by every JunTeamHeteroG robot in the
  simulator and set by the last one configured. Against itself both teams therefore use the east
  team's value: the west centres wait on the wrong side of the centre line and the west dribblers
  cannot shoot from beyond x = 0.65 (the original's "near goal" zone is then the wrong one). It is
  kept in the game's ``TeamView.statics``, as DTeam's SIDE is.

The rules compare raw angles, so they are evaluated in the absolute frame (``TeamView.side`` says
which end); the decision is one numba kernel, with DTeam's moves from skills.py.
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
    closest_to,
    drive_ball,
    get_behind,
    motor_row,
    rim_points,
    to_points,
)

STOPPER = 0
CENTRES = (1, 2)
"""Players 1 and 2 always play centre; 3 and 4 only when closest to the field's centre."""
NOBODY = 99999.0
"""The length of the original's "closest robot" when it sees none (the first step)."""
XMAX = 1.3096740
"""The original's XMAX: its zones split the field at +-XMAX/2."""


class Constants(NamedTuple):
    """JunTeamHeteroG's distances, from the robot radius R (its zones from its XMAX)."""

    beside: float  # moveBehind's distance from its point: 1.8R
    too_close: float  # avoidCollision, to a rim: 1.4R
    charge_bearing: float  # the original compares the ball's bearing (rad) with 4R
    shot_range: float  # the dribbler's shooting range, to the goal centre: 15R
    centre_shift: float  # the centres' spot, from the field's centre towards their own goal: 4R
    zone: float  # the "near goal" and "near centre" zones end at x = +-XMAX/2


@njit
def no_shot_zone(x, side, zone):
    """The original's "near goal or near centre" test, which vetoes a shot, with its static side:
    for the west team (-1) x < 0 (bar x = -zone exactly); for the east team (+1) x > zone (its
    "near centre" test, 0 < x and zone < x, is its "near goal" one)."""
    if side < 0:
        return x < -zone or -zone < x < 0.0
    return x > zone


@njit
def decide(own_pos, opp_pos, ball_xy, headings, sx, side, alone, armed, L, R, c, out):
    """Every player's motor command into out (n, 3), from the view's own-frame arrays; ``sx`` -1
    mirrors them into the absolute frame of the east team. ``side`` is the original's static side
    (-1 west, +1 east); ``armed`` (n,) the players whose kick flag is set, updated in place."""
    own, opp = to_points(own_pos, sx), to_points(opp_pos, sx)
    ball, goal = complex(sx * ball_xy[0], ball_xy[1]), complex(sx * L, 0.0)
    n, m = own.shape[0], opp.shape[0]
    rims = np.empty(n, dtype=np.complex128)
    for i in range(n):
        me = own[i]
        b, g = ball - me, goal - me
        # egocentric rim vectors: the closest teammate, the closest opponent and the opponent
        # whose rim is nearest their goal centre (their "goalkeeper"); none on the first step
        mate, opp_v, near_opp, keeper_v, keeper_r, keeper = NOBODY + 0j, NOBODY + 0j, -1, 0j, NOBODY, -1
        count = 0
        if not alone:
            count = rim_points(me, own, i, R, rims)
            for j in range(count):
                if abs(rims[j] - me) < abs(mate):
                    mate = rims[j] - me
            for j in range(m):
                d = opp[j] - me
                v = d * (1 - R / abs(d))
                if abs(v) < abs(opp_v):
                    opp_v, near_opp = v, j
                if abs(v - g) < keeper_r:
                    keeper_v, keeper_r, keeper = v, abs(v - g), j
        # closest to a point: no teammate's rim point (nearest me) strictly nearer it than my centre
        closest_to_ball = closest_to(me, rims, count, ball, 0.0)
        dribble = False
        if i == STOPPER:
            move = keeper_v + R * (g - keeper_v) / abs(g - keeper_v)  # R past its rim, goal-wards
            if keeper != near_opp or keeper < 0:  # no backing off the keeper it shoves
                move = avoid_collision(move, mate, opp_v, c.too_close)
            heading = angle(move)
        elif i in CENTRES or (closest_to(me, rims, count, 0j, 0.0) and not closest_to_ball):
            if closest_to_ball:
                dribble = True
            else:
                # the spot 4R from the centre towards the own goal of the static side, seen as the
                # negated position of me shifted away from it: its angle lies in [0, 2pi)
                q = me - side * c.centre_shift
                a = clip_rad(angle(q) + math.pi) if q != 0 else angle(me)
                move = avoid_collision(get_behind(-q, a, g, c.beside), mate, opp_v, c.too_close)
                heading = angle(move)
        else:
            dribble = True
        if dribble:
            rotation = clip_rad(headings[i] if sx > 0 else math.pi - headings[i])  # in [0, 2pi)
            heading, shot = drive_ball(
                b, g, rotation, mate, opp_v, c.beside, c.too_close, c.charge_bearing, c.shot_range
            )
            if shot and not no_shot_zone(me.real, side, c.zone):
                armed[i] = True  # never cleared: from now on it kicks whenever it can
        motor_row(out, i, heading if sx > 0 else math.pi - heading, 1.0, armed[i])


class JunTeamHeteroG(Team):
    """JunTeamHeteroG: DTeam-like roles (stopper, centres, dribblers), full speed; a dribbler's first
    shot leaves it kicking whenever it can for the rest of the game."""

    name = "junteam"
    tags = ("classic",)

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R = field_config.robot_radius
        self.constants = Constants(
            beside=1.8 * R,
            too_close=1.4 * R,
            charge_bearing=4 * R,
            shot_range=15 * R,
            centre_shift=4 * R,
            zone=XMAX / 2,
        )
        self.armed = np.zeros(field_config.n_players, dtype=np.bool_)

    def side_constant(self, view: TeamView) -> float:
        """The original's static side: -1 west, +1 east, shared by every JunTeamHeteroG robot in
        the simulator and set by each robot's configure, so all use the last one's: against itself,
        the east team's. Kept in the game's ``view.statics``, set at the game's first step."""
        if view.time == 0 or "junteam.side" not in view.statics:
            view.statics["junteam.side"] = 1.0 if view.side else -1.0
        return view.statics["junteam.side"]

    def act(self, view: TeamView) -> np.ndarray:
        out = np.empty((len(view.own_pos), 3), dtype=np.float32)
        decide(
            view.own_pos,
            view.opp_pos,
            view.ball,
            view.own_heading,
            -1.0 if view.side else 1.0,
            self.side_constant(view),
            view.time == 0,  # the first step's sensors see no robots (teams.md 0.2)
            self.armed,
            self.field_config.half_length,
            self.field_config.robot_radius,
            self.constants,
            out,
        )
        return out
