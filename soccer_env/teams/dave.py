"""DaveHeteroG: a lone offender, a goalie on its line and man-to-man markers, ported rule for rule
from its source (docs/teams.md).

Player 3, the offender, drives at the point 0.9R behind the ball on the line from their goal
centre through the ball (shifted R in y towards itself when that point is behind it), slowing
near it only by its own goal line; within 0.01 of that point it kicks if it can and otherwise
stops and turns to 45 degrees anticlockwise (absolute) of the ball-to-goal direction. The goalie
(0) runs at full speed to R in front of its goal line at the ball's height, within +-0.27. Each
other player marks a man: the opponents are taken in order of nearness to the ball, and each goes
to whichever of this player and its not yet allocated teammates is nearest it (the teammates
nearest the ball and nearest its own goal count as allocated already); a player that gets an
opponent drives for the point 1.9R from that opponent's rim towards the ball, pushed off its
teammates and the opponents. A player left without one (also everyone but the offender and the
goalie on the first step, when it sees no robots) drives a random heading at full speed.

The original draws that heading from the unseeded java.lang.Math.random; here every player gets
one draw a step from the team's own generator (``reset``'s ``rng``), used only when it has no
opponent to mark, so a game replays from its seed. A kick sets no heading or speed in the
original, which keeps the last ones; the port repeats its last command. The offender's turn is 45
degrees anticlockwise in absolute terms at either end, and the random heading is absolute, so the
rules run in the absolute frame (``TeamView.side``), in one numba kernel (``decide``) that calls a
compiled function per rule.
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
from soccer_env.teams.skills import angle, motor_row, rim_vectors, to_points

GOALIE, OFFENDER = 0, 3
PI = 3.141
"""The original's pi in its two turns (the offender's 45 degrees, the random heading)."""


class Constants(NamedTuple):
    """DaveHeteroG's numbers, from the original's (R the robot radius)."""

    goal: float  # their goal's |x|
    behind: float  # the offender's spot: 0.9R behind the ball, from their goal
    sidestep: float  # ... moved R in y towards me when it lies behind me
    at_spot: float  # within half the kick spot's radius of its spot the offender kicks or turns
    slow_zone: float  # it slows near its spot only within 2R of its own goal line
    goalie_x: float  # the goalie's line, R in front of its goal line ...
    goalie_y: float  # ... within +-0.27
    mark: float  # a marker's spot: 1.9R from its opponent's rim, towards the ball
    mate_push: float  # pushed off each teammate 3R / r, each opponent R / r (r to its rim) ...
    opp_push: float
    push_scale: float  # ... the sum scaled by 2R


@njit
def offender(me, ball, goal, own_goal, sx, can_kick, heading, speed, R, c):
    """Player 3's heading, speed and kick: at its spot behind the ball from their goal, slowing
    only by its own goal line; there it kicks, keeping its last heading and speed, or else stops
    turned 45 degrees anticlockwise of the ball-to-goal direction."""
    to_goal = goal - ball
    turn = angle(to_goal) + PI / 4
    dest = ball - c.behind * to_goal / abs(to_goal) - me
    if dest.real * sx < 0:  # its spot is behind me: aim R beside it, towards me in y
        dest += complex(0.0, c.sidestep if dest.imag < 0 else -c.sidestep)
    if abs(dest) < c.at_spot:
        if can_kick:
            return heading, speed, True
        return turn, 0.0, False
    slow = abs(dest) < R and (me.real - own_goal.real) * sx < c.slow_zone
    return angle(dest), abs(dest) / R if slow else 1.0, False


@njit
def goalie_heading(me, ball, own_goal, sx, c):
    """Player 0's heading: to R in front of its goal line at the ball's height, within the line's
    ends."""
    y = min(max(ball.imag, -c.goalie_y), c.goalie_y)
    return angle(complex(own_goal.real + sx * c.goalie_x, y) - me)


@njit
def mate_nearer(me, x, mates, count):
    """The teammate whose rim point is nearest ``x``, if nearer it than me (the first of equals);
    -1 for none."""
    who, best = -1, abs(x - me)
    for q in range(count):
        if abs(x - mates[q]) < best:
            who, best = q, abs(x - mates[q])
    return who


@njit
def man_to_mark(me, ball, own_goal, mates, count, opps, m, taken, handled):
    """The opponent a marker marks, -1 for none: the opponents, nearest the ball first, each go to
    whichever of me and my teammates not yet allocated is nearest it; the teammates nearest the
    ball and nearest our goal are allocated already (counted twice when they are one and the
    same). ``taken`` (count,) and ``handled`` (m,) are scratch."""
    n_taken = 0
    for q in range(count):
        taken[q] = False
    near_ball, near_goal = mate_nearer(me, ball, mates, count), mate_nearer(me, own_goal, mates, count)
    if near_ball >= 0:
        taken[near_ball] = True
        n_taken += 1
    if near_goal >= 0:
        taken[near_goal] = True
        n_taken += 1
    for j in range(m):
        handled[j] = False
    n_handled = 0
    while n_handled < m and n_taken < count + 1:
        o, best = -1, 100000.0
        for j in range(m):
            if not handled[j] and abs(ball - opps[j]) < best:
                o, best = j, abs(ball - opps[j])
        handled[o] = True
        n_handled += 1
        who, best = -1, abs(opps[o] - me)
        for q in range(count):
            if not taken[q] and abs(opps[o] - mates[q]) < best:
                who, best = q, abs(opps[o] - mates[q])
        if who < 0:
            return o
        taken[who] = True
        n_taken += 1
    return -1


@njit
def mark_heading(me, ball, man, mates, count, opps, m, c):
    """A marker's heading: to the point 1.9R from its man's rim towards the ball, pushed off its
    teammates and the opponents."""
    to_ball = ball - man
    spot = man - me + c.mark * to_ball / abs(to_ball)
    push = 0j
    for q in range(count):
        v = mates[q] - me
        push -= c.mate_push / abs(v) * v / abs(v)
    for j in range(m):
        v = opps[j] - me
        push -= c.opp_push / abs(v) * v / abs(v)
    return angle(spot + c.push_scale * push)


@njit
def decide(own_pos, opp_pos, ball_xy, sx, alone, draws, last, can_kick, order, R, c, out):
    """Every player's motor command into out (n, 3) from the view's own-frame arrays, evaluated in
    the absolute frame (``sx`` -1 mirrors the east team's); ``alone``: the first step, when the
    sensors list no robots; ``draws`` (n,) uniform [0, 1) draws, one a player; ``last`` (n, 2) each
    player's last absolute heading and speed, which a kick keeps (updated here); ``order`` the
    players in the order the robots are sensed."""
    own, opp = to_points(own_pos, sx), to_points(opp_pos, sx)
    ball = complex(sx * ball_xy[0], ball_xy[1])
    goal = complex(sx * c.goal, 0.0)
    own_goal = -goal
    n = own.shape[0]
    m = 0 if alone else opp.shape[0]
    count = 0 if alone else n - 1
    mates = np.empty(n, dtype=np.complex128)
    opps = np.empty(opp.shape[0], dtype=np.complex128)
    taken = np.empty(n, dtype=np.bool_)
    handled = np.empty(opp.shape[0], dtype=np.bool_)
    for i in range(n):
        me = own[i]
        if not alone:  # the rim points, as the original rebuilds them: me + its sensed vectors
            rim_vectors(me, own, order, i, R, mates)
            rim_vectors(me, opp, order, -1, R, opps)
            mates[:count] += me
            opps[:m] += me
        heading, speed, kick = last[i, 0], last[i, 1], False
        if i == OFFENDER:
            heading, speed, kick = offender(me, ball, goal, own_goal, sx, can_kick[i], heading, speed, R, c)
        elif i == GOALIE:
            heading, speed = goalie_heading(me, ball, own_goal, sx, c), 1.0
        else:
            o = man_to_mark(me, ball, own_goal, mates, count, opps, m, taken, handled)
            if o >= 0:
                heading, speed = mark_heading(me, ball, opps[o], mates, count, opps, m, c), 1.0
            else:  # unemployed: a random absolute heading
                heading, speed = draws[i] * 2 * PI, 1.0
        last[i, 0], last[i, 1] = heading, speed
        motor_row(out, i, heading if sx > 0 else math.pi - heading, speed, kick)


class DaveHeteroG(Team):
    """DaveHeteroG: a lone offender, a goalie on its line and man-to-man markers; players left
    without a man wander."""

    name = "dave"
    tags = ("classic",)

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R = field_config.robot_radius
        self.constants = Constants(
            goal=field_config.half_length,
            behind=0.9 * R,
            sidestep=R,
            at_spot=field_config.kick_zone / 2,
            slow_zone=2 * R,
            goalie_x=R,
            goalie_y=0.27,
            mark=1.9 * R,
            mate_push=3 * R,
            opp_push=R,
            push_scale=2 * R,
        )
        n = field_config.n_players
        # the original's robots start with heading 0 and speed 0 asked for
        self.last = np.zeros((n, 2))
        self.draws = np.zeros(n)
        self.order = np.array(TEAM_ORDER)

    def act(self, view: TeamView) -> np.ndarray:
        out = np.empty((len(view.own_pos), 3), dtype=np.float32)
        self.draws = self.rng.random(len(view.own_pos))
        # the first step's sensors see no robots (docs/teams.md)
        decide(
            view.own_pos,
            view.opp_pos,
            view.ball,
            -1.0 if view.side else 1.0,
            view.time == 0,
            self.draws,
            self.last,
            view.can_kick,
            self.order,
            self.field_config.robot_radius,
            self.constants,
            out,
        )
        return out
