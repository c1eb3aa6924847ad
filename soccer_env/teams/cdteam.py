"""CDTeamHetero: BasicTeam's spots with a blocking chain in front of the goal, ported rule for rule
(docs/teams.md).

Heterogeneous by player number, no memory; it kicks whenever it can. The player closest to the
ball (no teammate's rim point nearer it by more than R) heads for the kick spot R behind the ball
at full speed and, within 0.1 of the ball, at half speed, stepping 2R aside when the ball is
between it and the kick spot. The others: player 4 waits just short of the centre spot while the
ball is in its own half and otherwise heads 3R south of the kick spot; player 3 heads for the back
spot 3.5R behind the ball in the opponents' half and waits 6R south of the centre spot in its own;
players 2, 1 and 0 stand on the line from a point 0.4 behind their own goal centre to the ball,
1.2, 0.8 and 0.44 from it (the goalie 0.68 when an opponent, as it picks one, is within 2R). Every
player turns straight away from a teammate whose rim is within 0.10, and the field players from
such an opponent.

"The closest opponent" is the last opponent, in the order the robots are sensed, whose rim is
nearer than the closest teammate's: the original compares each opponent with the teammate, not with
the best opponent so far. The rules are mirror-symmetric, so they run in the own frame.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.field import TEAM_ORDER
from soccer_env.jit import njit
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.skills import angle, motor_row, set_length, to_points

GOALIE, BACK, MIDDLE, HELPER, FORWARD = range(5)
NOBODY = 99999.0
"""The original's distance to the closest teammate or opponent when it sees none."""


class Constants(NamedTuple):
    """CDTeamHetero's numbers, own frame, from the robot radius R and the code's goal width 0.4."""

    closer: float  # a teammate's rim nearer the ball than my centre by more than R takes it: R
    spot: float  # the kick spot, R behind the ball; the back spot, 3.5R
    back: float
    near_ball: float  # within 0.1 of the ball the chaser slows to half speed
    aside: float  # ... and steps 2R aside when the ball is between it and the kick spot
    centre_in: float  # the centre spot's stand-in, 1.5R short of it from my goal
    below_spot: float  # player 4: 3R south of the kick spot
    below_centre: float  # player 3: 6R south of the centre stand-in
    chain: float  # players 0-2 stand on the line from 0.4 behind their goal centre to the ball
    reach_back: float  # ... at 2 x 0.4 (player 1), 3 x 0.4 (player 2) from that point,
    reach_middle: float
    reach_goalie: float  # 1.1 x 0.4 (the goalie), 1.7 x 0.4 when blocked: an opponent within 2R
    reach_blocked: float
    blocked: float
    arrived: float  # a waiting player stops within 0.5R of its spot
    too_close: float  # turn away from a teammate's (or opponent's) rim within 0.10


@njit
def wait_at(target, c):
    """A waiting player's target and speed: it stops within 0.5R of its spot."""
    return target, 1.0 if abs(target) > c.arrived else 0.0


@njit
def on_the_chain(b, h, reach, c):
    """Target and speed: the point ``reach`` from the chain's anchor, 0.4 behind my goal centre,
    towards the ball (``b``, ``h``: from me to the ball and to my goal centre); there, stop."""
    anchor = h - c.chain
    return wait_at(set_length(b - anchor, reach) + anchor, c)


@njit
def closest_mate(own, i, b, alone, order, R, c):
    """The vector from player ``i`` to its closest teammate's rim and that rim's distance (NOBODY's
    when it sees none), and whether the player is closest to the ball (``b``): no teammate's rim
    point nearer it by more than R."""
    me = own[i]
    mate, mate_r, closest = complex(NOBODY, 0.0), NOBODY, True
    if not alone:
        for j in order:
            if j != i:
                d = own[j] - me
                v = d * (1 - R / abs(d))
                if abs(v) < mate_r:
                    mate, mate_r = v, abs(v)
                if abs(b - v) + c.closer < abs(b):
                    closest = False
    return mate, mate_r, closest


@njit
def closest_opponent(me, opp, mate_r, alone, order, R):
    """The vector from me to "the closest opponent"'s rim and that rim's distance (NOBODY's for
    none): the original's slip compares each opponent with the closest teammate (``mate_r``), so it
    is the last one sensed nearer than that teammate."""
    opp_v, opp_r = complex(NOBODY, 0.0), NOBODY
    if not alone:
        for j in order:
            d = opp[j] - me
            v = d * (1 - R / abs(d))
            if abs(v) < mate_r:
                opp_v, opp_r = v, abs(v)
    return opp_v, opp_r


@njit
def chaser(me, b, h, spot, c):
    """The closest player's target and speed: the kick spot at full speed; within 0.1 of the ball
    at half speed, stepping 2R aside in y when the ball is between it and the kick spot."""
    if abs(b) > c.near_ball:
        return spot, 1.0
    if abs(spot) > abs(b):
        return complex(0.0, spot.imag + (-c.aside if me.imag > h.imag else c.aside)), 0.5
    return spot, 0.5


@njit
def forward(in_our_half, centre, spot, c):
    """Player 4's target and speed: waiting just short of the centre spot while the ball is in our
    half, else 3R south of the kick spot."""
    if in_our_half:
        return wait_at(centre, c)
    return spot - complex(0.0, c.below_spot), 1.0


@njit
def helper(in_our_half, b, g, centre, c):
    """Player 3's target and speed: the back spot in their half, else waiting 6R south of the
    centre spot's stand-in."""
    if not in_our_half:
        return set_length(b - g, c.back) + b, 1.0
    return wait_at(centre - complex(0.0, c.below_centre), c)


@njit
def decide(own_pos, opp_pos, ball_xy, alone, order, R, L, c, out):
    """Every player's motor command into out (n, 3), from the view's own-frame arrays; ``order``
    the players in the order the robots are sensed."""
    own, opp = to_points(own_pos, 1.0), to_points(opp_pos, 1.0)
    ball = complex(ball_xy[0], ball_xy[1])
    goal, home = complex(L, 0.0), complex(-L, 0.0)
    n = own.shape[0]
    for i in range(n):
        me = own[i]
        b, g, h = ball - me, goal - me, home - me
        centre = set_length(g - h, abs(g - h) / 2 - c.centre_in) + h
        in_our_half = (b + me).real < 0  # the ball, rebuilt from my sensing
        mate, mate_r, closest = closest_mate(own, i, b, alone, order, R, c)
        opp_v, opp_r = closest_opponent(me, opp, mate_r, alone, order, R)
        spot = set_length(b - g, c.spot) + b  # on the line from their goal centre through the ball
        if closest:
            target, speed = chaser(me, b, h, spot, c)
        elif i == FORWARD:
            target, speed = forward(in_our_half, centre, spot, c)
        elif i == HELPER:
            target, speed = helper(in_our_half, b, g, centre, c)
        elif i == MIDDLE:
            target, speed = on_the_chain(b, h, c.reach_middle, c)
        elif i == BACK:
            target, speed = on_the_chain(b, h, c.reach_back, c)
        else:
            reach = c.reach_blocked if opp_r <= c.blocked else c.reach_goalie
            target, speed = on_the_chain(b, h, reach, c)
        heading = angle(target)
        if mate_r <= c.too_close:
            heading = angle(mate) + math.pi
        if opp_r <= c.too_close and i != GOALIE:
            heading = angle(opp_v) + math.pi
        motor_row(out, i, heading, speed, True)


class CDTeam(Team):
    """CDTeamHetero: a chaser on the kick spot, two forwards by the ball's half, a three-player
    chain between the ball and its goal; kicks whenever it can."""

    name = "cdteam"
    tags = ("classic",)

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R, width = field_config.robot_radius, 0.4  # the code's goal width
        self.constants = Constants(
            closer=R,
            spot=R,
            back=3.5 * R,
            near_ball=0.1,
            aside=2 * R,
            centre_in=1.5 * R,
            below_spot=3 * R,
            below_centre=6 * R,
            chain=width,
            reach_back=2 * width,
            reach_middle=3 * width,
            reach_goalie=1.1 * width,
            reach_blocked=1.7 * width,
            blocked=2 * R,
            arrived=0.5 * R,
            too_close=0.10,
        )
        self.order = np.array(TEAM_ORDER)

    def act(self, view: TeamView) -> np.ndarray:
        out = np.empty((len(view.own_pos), 3), dtype=np.float32)
        # the first step's sensors see no robots (docs/teams.md)
        decide(
            view.own_pos,
            view.opp_pos,
            view.ball,
            view.time == 0,
            self.order,
            self.field_config.robot_radius,
            self.field_config.half_length,
            self.constants,
            out,
        )
        return out
