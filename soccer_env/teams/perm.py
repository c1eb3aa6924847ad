"""PermHomoG: five spots shared out each step by the cheapest assignment, ported rule for rule
from its source (docs/teams.md).

Every player computes five spots: the kick spot R behind the ball on the line from their goal
centre through the ball, the midpoint of the ball and its own goal centre, the midpoint of the
ball and the rim (nearest it) of the opponent nearest the ball, its own goal line at the ball's
height, and the back spot 5R behind the ball. It then tries all 120 ways of giving the five spots
to itself and its four teammates (their sensed rim points) and takes the one with the least total
distance; its own spot in that assignment is where it drives, at full speed, swerving 22.5
degrees when the ball or a robot within 2R lies within 22.5 degrees of it. Within R/2 of its spot
it stops facing their goal. It kicks whenever it can with the ball ahead of it in x.

The assignments are tried in the original's order (each one's spots for the five players, the
spots' owners running through the permutations in lexicographic order) and the first of equal
cost wins; the swerve turns clockwise (absolute) for an even-numbered assignment, anticlockwise
for an odd one. Those absolute turns, and the raw (unwrapped) angle differences of the blocking
test, play differently at each end, so the rules run in the absolute frame (``TeamView.side``),
in one numba kernel (``decide``), which calls a compiled function per step of the rule. On the first step, seeing no teammates, the original returns before asking
anything: its robots keep the heading 0 (absolute) and speed 0 they start with.
"""

from __future__ import annotations

import itertools
import math
from typing import NamedTuple

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.field import TEAM_ORDER
from soccer_env.jit import njit
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team, motor
from soccer_env.teams.skills import angle, motor_row, rim_vectors, to_points

N_SPOTS = 5
KICK, DEFEND, BLOCK, GOALIE, BACK = range(N_SPOTS)
SWERVE = math.pi / 8
"""A player swerves this far when something within 2R lies within this angle of its spot."""


def assignments(n: int = N_SPOTS) -> np.ndarray:
    """(n!, n) the assignments in the original's order: row k gives, for players 0..n-1 (0 being
    the deciding player, then its teammates in sensing order), the spot each takes; the spots'
    owners, read spot by spot, run through the permutations of 0..n-1 in lexicographic order."""
    rows = []
    for owners in itertools.permutations(range(n)):
        row = [0] * n
        for spot, player in enumerate(owners):
            row[player] = spot
        rows.append(row)
    return np.array(rows, dtype=np.int64)


class Constants(NamedTuple):
    """PermHomoG's numbers, from the original's (R the robot radius)."""

    goal: float  # their goal's |x|
    kick_spot: float  # R behind the ball, from their goal; the back spot 5R
    back_spot: float
    arrived: float  # within R/2 of its spot a player stops
    near: float  # a ball or a robot's rim within 2R ...
    swerve: float  # ... within this angle (raw) of the spot's makes it swerve by as much


@njit
def five_spots(me, b, goal, back, opps, c, spots):
    """Into ``spots`` (from me): the kick spot, the midpoint of the ball and our goal, the midpoint
    of the ball and the rim of the opponent nearest it, our goal line at the ball's height and the
    back spot; ``back`` the unit vector from their goal through the ball."""
    danger, best = 1.0 + 0j, 99999.0  # the opponent nearest the ball
    for j in range(opps.shape[0]):
        if abs(opps[j] - b) < best:
            danger, best = opps[j], abs(opps[j] - b)
    spots[KICK] = b + c.kick_spot * back
    spots[DEFEND] = (b - goal - me) / 2  # halfway to our goal, at -goal
    spots[BLOCK] = (b + danger) / 2
    spots[GOALIE] = complex(-goal.real - me.real, b.imag)
    spots[BACK] = b + c.back_spot * back


@njit
def cheapest(team, spots, table, cost):
    """The row of ``table`` giving ``spots`` to ``team`` for the least total distance, the first of
    equals; ``cost`` (n, N_SPOTS) is scratch."""
    n = team.shape[0]
    for p in range(n):
        for s in range(N_SPOTS):
            cost[p, s] = abs(team[p] - spots[s])
    strategy, least = 0, 9999.0
    for row in range(table.shape[0]):
        total = 0.0
        for p in range(n):
            total += cost[p, table[row, p]]
        if total < least:
            strategy, least = row, total
    return strategy


@njit
def swerve(result, strategy, b, team, opps, c):
    """The heading to my spot ``result``, swerved 22.5 degrees when the ball or a robot within 2R
    lies within as much of it: clockwise (absolute) for an even-numbered assignment, anticlockwise
    for an odd one."""
    # the raw difference of two angles in (-pi, pi]: no wrap across the west
    blocked = abs(b) < c.near and abs(angle(b) - angle(result)) < c.swerve
    for q in range(1, team.shape[0]):
        v = team[q]
        blocked = blocked or (abs(v) < c.near and abs(angle(v) - angle(result)) < c.swerve)
    for j in range(opps.shape[0]):
        v = opps[j]
        blocked = blocked or (abs(v) < c.near and abs(angle(v) - angle(result)) < c.swerve)
    turn = -c.swerve if blocked else 0.0
    return angle(result) + (turn if strategy % 2 == 0 else -turn)


@njit
def decide(own_pos, opp_pos, ball_xy, sx, can_kick, table, order, R, c, out):
    """Every player's motor command into out (n, 3), from the view's own-frame arrays, evaluated in
    the absolute frame (``sx`` -1 mirrors the east team's); ``table`` the assignments, ``order`` the
    players in the order the robots are sensed."""
    own, opp = to_points(own_pos, sx), to_points(opp_pos, sx)
    ball = complex(sx * ball_xy[0], ball_xy[1])
    goal = complex(sx * c.goal, 0.0)
    n, m = own.shape[0], opp.shape[0]
    team = np.empty(n, dtype=np.complex128)  # vectors from me: myself (0), then my teammates
    team[0] = 0j
    opps = np.empty(m, dtype=np.complex128)
    spots = np.empty(N_SPOTS, dtype=np.complex128)
    cost = np.empty((n, N_SPOTS))
    back = (ball - goal) / abs(ball - goal)  # from their goal through the ball
    for i in range(n):
        me = own[i]
        b, to_goal = ball - me, goal - me
        rim_vectors(me, own, order, i, R, team[1:])
        rim_vectors(me, opp, order, -1, R, opps)
        five_spots(me, b, goal, back, opps, c, spots)
        strategy = cheapest(team, spots, table, cost)
        result = spots[table[strategy, 0]]
        kick = can_kick[i] and b.real * to_goal.real > 0  # the ball ahead of me in x
        if abs(result) < c.arrived:
            heading, speed = angle(to_goal), 0.0
        else:
            heading, speed = swerve(result, strategy, b, team, opps, c), 1.0
        motor_row(out, i, heading if sx > 0 else math.pi - heading, speed, kick)


class PermHomoG(Team):
    """PermHomoG: five spots (kick, defend, block, goal line, back) shared out each step by the
    cheapest assignment; kicks from behind the ball."""

    name = "perm"
    tags = ("classic",)

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R = field_config.robot_radius
        self.constants = Constants(
            goal=field_config.half_length,
            kick_spot=R,
            back_spot=5 * R,
            arrived=R / 2,
            near=2 * R,
            swerve=SWERVE,
        )
        self.table = assignments()
        self.order = np.array(TEAM_ORDER)

    def act(self, view: TeamView) -> np.ndarray:
        n = len(view.own_pos)
        out = np.empty((n, 3), dtype=np.float32)
        if view.time == 0:
            # the original's first step sees no teammates and returns at once: every robot keeps
            # the heading 0 (absolute east) and the speed 0 it starts with
            out[:] = motor(np.full(n, 0.0 if view.side == 0 else math.pi), np.zeros(n), np.zeros(n))
            return out
        decide(
            view.own_pos,
            view.opp_pos,
            view.ball,
            -1.0 if view.side else 1.0,
            view.can_kick,
            self.table,
            self.order,
            self.field_config.robot_radius,
            self.constants,
            out,
        )
        return out
