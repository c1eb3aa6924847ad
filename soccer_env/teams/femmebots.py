"""FemmeBotsHeteroG: a shuffling goalie, a defender, a centre and two attackers that wait for the
ball in the middle, ported rule for rule (docs/teams.md).

Heterogeneous by player number. A player is *closest* when no robot of either team has its rim
point nearer the ball than my centre. The closest centre or attacker heads for the kick spot R
behind the ball, or at their goal centre once within 5R of it. Otherwise the centre (3) runs at the
ball when only an opponent is nearer it, else waits on the centre spot; the attackers (2, 4) head
for the kick spot while the ball is nearer their goal than ours, else wait 3R east and 3R north
(2) or south (4) of the centre spot. The defender (1) waits at (3R, 2R) east and north of its own
goal centre while the ball is less than twice as far from their goal as from ours, else stands
halfway between its goal and the ball, heading at their goal when the ball is within R. The goalie
(0) charges a ball behind it (in x) and kicks it whatever way it faces, returns to its goal
centre when out of its box (1.4R by 4.25R) and otherwise shuffles along its goal line, standing
when level with the ball within 0.1R. Waiting players back straight away from a robot whose rim is
within 1.5R (a teammate first) and stop within 2R of their spot. Everyone kicks when it can if the
ball is ahead of it in x; a player that could kick a ball behind it turns its back on the ball.

A stopped player keeps the heading it had set the step before (the original leaves its command
vector as it was), so the team remembers each player's last heading. The defender's and the
attackers' waiting spots are offset along +x whichever end the team plays, so the rules are
evaluated in absolute coordinates (``TeamView.side`` gives the end), and only the headings sent
back are turned into the own frame.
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
from soccer_env.teams.skills import angle, motor_row, rim_vectors, set_length, to_points

GOALIE, DEFENDER, NORTH, CENTRE, SOUTH = range(5)
SHUFFLE = 7.0
"""The goalie shuffles along (+-1, +-7): 8 degrees off the y axis, towards its goal line."""


class Constants(NamedTuple):
    """FemmeBotsHeteroG's numbers, from the robot radius R."""

    spot: float  # the kick spot, R behind the ball on the line from their goal centre
    near_goal: float  # within 5R of their goal centre the closest player heads at it
    own_goal: float  # ... and within R of its own goal centre too (it never is)
    wait_x: float  # the attackers wait 3R east of the centre spot, 3R north or south of it
    wait_y: float
    guard_x: float  # the defender waits 3R east, 2R north of its goal centre
    guard_y: float
    arrived: float  # a waiting player stops within 2R of its spot
    at_ball: float  # the defender, within R of the ball, heads at their goal centre
    too_close: float  # backing away from a robot's rim within 1.5R
    box_x: float  # the goalie's box round its goal centre: 1.4R in x, 4.25R in y
    box_y: float
    level: float  # the goalie stands when level with the ball within 0.1R


@njit
def nearest(ref, vectors, count):
    """The vector (from me) of ``vectors`` nearest the point ``ref`` (from me), the first of equals;
    the zero vector when there is none."""
    best, best_d = 0j, 99999.0
    for j in range(count):
        if abs(vectors[j] - ref) < best_d:
            best, best_d = vectors[j], abs(vectors[j] - ref)
    return best


@njit
def back_away(heading, target_y, mate, opp, c):
    """The original's avoidcollision: away from the nearest teammate whose rim is within 1.5R, else
    the nearest such opponent. A zero vector (no robot seen, the first step) passes the test: then
    the command vector's x is set to 0 and its y kept, which points it north or south by the sign
    of ``target_y`` (the vector's y before), or leaves it when that is 0."""
    for v in (mate, opp):
        if abs(v) < c.too_close:
            if v != 0:
                return angle(-v)
            if target_y != 0:
                return math.copysign(math.pi / 2, target_y)
            return heading
    return heading


@njit
def wait_at(spot, heading, mate, opp, c):
    """Heading and speed of a player waiting at ``spot`` (from me): there it stops, keeping its
    last ``heading``; on the way it backs away from a robot too close."""
    if abs(spot) < c.arrived:
        return heading, 0.0
    return back_away(angle(spot), spot.imag, mate, opp, c), 1.0


@njit
def goalie(b, h, mate, opp, c):
    """Player 0's heading, speed and whether it charges: at a ball behind it (in x), kicking; back
    to its goal centre when out of its box; else shuffling along its goal line, standing level with
    the ball."""
    if b.real * h.real > 0:
        return angle(b), 1.0, True
    if abs(h.real) > c.box_x or abs(h.imag) > c.box_y:
        # its command vector has length 0 until it first shuffles: no y to keep
        return back_away(angle(h), 0.0, mate, opp, c), 1.0, False
    heading = math.atan2(SHUFFLE if b.imag > 0 else -SHUFFLE, 1.0 if h.real > 0 else -1.0)
    return heading, 0.0 if abs(b.imag) < c.level else 1.0, False


@njit
def defender(b, g, h, heading, mate, opp, c):
    """Player 1's heading and speed: waiting east and north of its goal centre while the ball is
    less than twice as far from their goal as from ours, else halfway between its goal and the
    ball, heading at their goal within R of the ball."""
    if abs(g - b) < 2 * abs(h - b):
        guard = complex(h.real + c.guard_x, h.imag + c.guard_y)  # east of the goal at both ends
        return wait_at(guard, heading, mate, opp, c)
    return angle(g) if abs(b) <= c.at_ball else angle(set_length(b + h, 0.5 * abs(b + h))), 1.0


@njit
def centre_player(b, to_mate, centre, heading, mate, opp, c):
    """Player 3's heading and speed when not closest: at the ball when only an opponent is nearer
    it, else waiting on the centre spot."""
    if abs(to_mate) > abs(b):
        return angle(b), 1.0
    return wait_at(centre, heading, mate, opp, c)


@njit
def attacker(i, b, g, h, centre, to_spot, heading, mate, opp, c):
    """Player 2's or 4's heading and speed when not closest: for the kick spot while the ball is
    nearer their goal than ours, else waiting 3R east and 3R north (2) or south (4) of the centre
    spot."""
    if abs(g - b) <= abs(h - b):
        return angle(to_spot), 1.0
    return wait_at(centre + complex(c.wait_x, c.wait_y if i == NORTH else -c.wait_y), heading, mate, opp, c)


@njit
def decide(own_pos, opp_pos, ball_xy, sx, alone, can_kick, last, order, L, R, c, out):
    """Every player's motor command into out (n, 3), from the view's own-frame arrays; ``sx`` -1
    mirrors them into the absolute frame of the east team. ``last`` (n,) holds each player's last
    heading (absolute) and is updated."""
    own, opp = to_points(own_pos, sx), to_points(opp_pos, sx)
    ball, goal = complex(sx * ball_xy[0], ball_xy[1]), complex(sx * L, 0.0)
    n, m = own.shape[0], 0 if alone else opp.shape[0]
    mates = np.empty(n, dtype=np.complex128)
    opps = np.empty(opp.shape[0], dtype=np.complex128)
    for i in range(n):
        me = own[i]
        b, g, h, centre = ball - me, goal - me, -goal - me, -me
        k = 0
        if not alone:
            k = rim_vectors(me, own, order, i, R, mates)
            rim_vectors(me, opp, order, -1, R, opps)
        to_mate = nearest(b, mates, k) - b  # from the ball to the nearest rim point of each team
        to_opp = nearest(b, opps, m) - b
        closest = min(abs(to_mate), abs(to_opp)) >= abs(b)
        mate, opp_v = nearest(0j, mates, k), nearest(0j, opps, m)
        kick = b.real * g.real >= 0  # the ball is ahead of me, in x
        to_spot = set_length(b - g, c.spot) + b  # on the line from their goal centre through the ball
        if i == GOALIE:
            heading, speed, charge = goalie(b, h, mate, opp_v, c)
            kick = kick or charge
        elif i == DEFENDER:
            heading, speed = defender(b, g, h, last[i], mate, opp_v, c)
        elif closest:
            heading = angle(g) if abs(h) < c.own_goal or abs(g) < c.near_goal else angle(to_spot)
            speed = 1.0
        elif i == CENTRE:
            heading, speed = centre_player(b, to_mate, centre, last[i], mate, opp_v, c)
        else:
            heading, speed = attacker(i, b, g, h, centre, to_spot, last[i], mate, opp_v, c)
        if not kick and can_kick[i]:
            heading = angle(b) + math.pi  # it would kick the ball backwards: turn away from it
        last[i] = heading
        motor_row(out, i, heading if sx > 0 else math.pi - heading, speed, kick and can_kick[i])


class FemmeBots(Team):
    """FemmeBotsHeteroG: a shuffling goalie, a defender, a centre and two attackers waiting in the
    middle; kicks only balls ahead of it."""

    name = "femmebots"
    tags = ("classic",)

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R = field_config.robot_radius
        self.constants = Constants(
            spot=R,
            near_goal=5 * R,
            own_goal=R,
            wait_x=3 * R,
            wait_y=3 * R,
            guard_x=3 * R,
            guard_y=2 * R,
            arrived=2 * R,
            at_ball=R,
            too_close=1.5 * R,
            box_x=1.4 * R,
            box_y=4.25 * R,
            level=0.1 * R,
        )
        self.order = np.array(TEAM_ORDER)
        self.last = np.zeros(field_config.n_players)  # the original's command vectors start at (0, 0)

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
            self.last,
            self.order,
            self.field_config.half_length,
            self.field_config.robot_radius,
            self.constants,
            out,
        )
        return out
