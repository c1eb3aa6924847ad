"""DoogHomoG and DoogHeteroG: one rule for every player (the Hetero team's player 4 apart),
roles by who is closest to what, ported rule for rule from their sources (docs/teams.md).

Every step each player picks its mode. The player that no teammate's rim point (nearest it)
matches or beats for nearness to the ball attacks: it drives at the spot R behind the ball on the
line from a point 0.18 off their goal centre, on its own side of the x axis, through the ball,
and kicks whenever it can within 1.0 of their goal centre. Else, the one so closest to its own
goal keeps goal: back to the goal centre until within 0.9 of the goal line's distance from the
centre line, then up or down the line after the ball, inside the posts. Everyone else is a goon:
it drives into the nearest opponent no teammate is within 2R + 0.03 of. DoogHeteroG's player 4
always "crashes the cage": it drives at the opponents' goalie, as its odd test picks it. Speed is
always full. A player that has not moved for more than 100 steps (DoogHomoG: 50) drives a random
heading each step until it moves, or for as many steps again.

Two memories per player carry over from step to step, as in the original: where it was (to count
the steps it stood still), and its kick flag, which only attacking sets, so a player that stops
attacking near their goal keeps kicking whenever it can. The original draws its random headings
from the unseeded java.lang.Math.random; here every player gets one draw a step from the team's
own generator (``reset``'s ``rng``), used only when it is stuck, so a game replays from its seed.

The rules are mirror-symmetric but for the heading a goon or the cage crasher gets with no
opponent to go for (the original's placeholder vector points absolute east), the random heading,
and the rounding of a player standing on its attacking spot, so they run in the absolute frame
(``TeamView.side``), in one numba kernel shared by both teams (``decide``), which calls a
compiled function per mode.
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
from soccer_env.teams.skills import TAU, angle, motor_row, rim_vectors, set_length, to_points

CAGE = 4
"""DoogHeteroG's cage crasher."""


class Constants(NamedTuple):
    """The Doog teams' numbers, from the original's constants (its goal width 0.4)."""

    goal: float  # their goal's x
    kick_spot: float  # the attacker's spot, R behind the ball
    aim_off: float  # ... on the line from (G.x, +-0.9 * 0.2) through the ball
    kick_range: float  # it kicks within this of their goal centre
    keeper_line: float  # the goalie is back in goal beyond 0.9 of its goal line's |x|
    post: float  # the goalie follows the ball only within the posts, |y| <= 0.2
    defended: float  # an opponent with a teammate's rim point within 2R + 0.03 is covered


@njit
def closest_to(me, mates, count, spot):
    """The original's ClosestTo: no teammate's ``me + vector`` is as near ``spot`` as ``me``,
    ``mates`` holding the vectors from this player to each teammate's rim. ``me`` is this player's
    position, except for the cage crasher, which passes a vector from itself to an opponent."""
    mine = abs(me - spot)
    for k in range(count):
        if abs(mates[k] + me - spot) <= mine:
            return False
    return True


@njit
def crash_the_cage(me, goal, mates, count, opps, m):
    """The cage crasher's heading: at their goalie, by the original's test, the last opponent o that
    no o + teammate vector beats for nearness to their goal; the original's placeholder (99999, 0)
    when none passes."""
    heading = 0.0
    for j in range(m):
        if closest_to(opps[j], mates, count, (goal - me) + me):
            heading = angle(opps[j])
    return heading


@njit
def attack(me, ball, goal, c):
    """The attacker's heading, R behind the ball from the aim point, and whether it is in kicking
    range of their goal. In the original's Vec2 steps: a player on its spot takes the heading their
    rounding leaves, as the original does."""
    b, g = ball - me, goal - me
    g += complex(0.0, c.aim_off if me.imag > 0 else -c.aim_off if me.imag < 0 else 0.0)
    return angle(set_length(b - g, c.kick_spot) + b), abs(goal - me) < c.kick_range


@njit
def keep_goal(me, seen, own_goal, c):
    """The goalie's heading: back to the goal centre until near its goal line, then up or down
    the line after the ball (``seen``), inside the posts."""
    if abs(me.real) < abs(((own_goal - me) + me).real * c.keeper_line):
        return angle(own_goal - me)
    up = me.imag < seen.imag and not me.imag > c.post
    down = me.imag > seen.imag and not me.imag < -c.post
    if down:
        return -math.pi / 2
    if up:
        return math.pi / 2
    if me.imag != 0.0:  # the original's zero vector keeps the angle of (0, -y)
        return -math.pi / 2 if me.imag > 0 else math.pi / 2
    return angle(own_goal - me)  # ... or, at y = 0, of the vector to the goal centre


@njit
def goon(mates, count, opps, m, c):
    """A goon's heading: into the nearest opponent that no teammate covers; the original's
    placeholder (99999, 0) when there is none."""
    best, heading = 99999.0, 0.0
    for j in range(m):
        covered = False
        for q in range(count):
            covered = covered or abs(opps[j] - mates[q]) < c.defended
        if not covered and abs(opps[j]) < best:
            best, heading = abs(opps[j]), angle(opps[j])
    return heading


@njit
def unstick(i, me, heading, draw, stuck_limit, last_pos, stuck):
    """The stuck check: player ``i``'s heading, or a random one (from ``draw``) once it has stood
    still more than ``stuck_limit`` steps, counted afresh after twice as many; updates
    ``last_pos`` and ``stuck``."""
    stuck[i] = stuck[i] + 1 if me == last_pos[i] else 0
    if stuck[i] > stuck_limit:
        heading = draw * TAU
        if stuck[i] > 2 * stuck_limit:
            stuck[i] = 0
    last_pos[i] = me
    return heading


@njit
def decide(
    own_pos,
    opp_pos,
    ball_xy,
    sx,
    alone,
    hetero,
    stuck_limit,
    draws,
    last_pos,
    stuck,
    kick_it,
    can_kick,
    order,
    R,
    c,
    out,
):
    """Every player's motor command into out (n, 3), from the view's own-frame arrays; updates each
    player's memory (``last_pos``, ``stuck``, ``kick_it``); evaluated in the absolute frame, which
    ``sx`` -1 mirrors for the east team; ``alone``: the first step, when the sensors list no robots;
    ``draws`` (n,) uniform [0, 1) draws, one a player; ``order`` the players in the order the
    robots are sensed."""
    own, opp = to_points(own_pos, sx), to_points(opp_pos, sx)
    ball = complex(sx * ball_xy[0], ball_xy[1])
    goal = complex(sx * c.goal, 0.0)
    own_goal = -goal
    n = own.shape[0]
    m = 0 if alone else opp.shape[0]
    count = 0 if alone else n - 1
    mates = np.empty(n, dtype=np.complex128)
    opps = np.empty(opp.shape[0], dtype=np.complex128)
    for i in range(n):
        me = own[i]
        seen = (ball - me) + me  # the original rebuilds the ball from its sensed vector
        if not alone:
            rim_vectors(me, own, order, i, R, mates)
            rim_vectors(me, opp, order, -1, R, opps)
        if hetero and i == CAGE:
            heading = crash_the_cage(me, goal, mates, count, opps, m)
        elif closest_to(me, mates, count, seen):
            heading, in_range = attack(me, ball, goal, c)
            kick_it[i] = in_range
        elif closest_to(me, mates, count, (own_goal - me) + me):
            heading = keep_goal(me, seen, own_goal, c)
        else:
            heading = goon(mates, count, opps, m, c)
        heading = unstick(i, me, heading, draws[i], stuck_limit, last_pos, stuck)
        motor_row(out, i, heading if sx > 0 else math.pi - heading, 1.0, can_kick[i] and kick_it[i])


class _Doog(Team):
    """The Doog teams' shared memory and call; subclasses set ``HETERO`` and ``STUCK_LIMIT``."""

    HETERO = False
    STUCK_LIMIT = 50
    """Steps a player may stand still before it drives random headings."""

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R = field_config.robot_radius
        self.constants = Constants(
            goal=field_config.half_length,
            kick_spot=R,
            aim_off=0.9 * 0.2,
            kick_range=1.0,
            keeper_line=0.9,
            post=0.2,
            defended=2 * R + 0.03,
        )
        n = field_config.n_players
        self.last_pos = np.zeros(n, dtype=np.complex128)  # the original starts from (0, 0)
        self.stuck = np.zeros(n, dtype=np.int64)
        self.kick_it = np.zeros(n, dtype=np.bool_)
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
            self.HETERO,
            self.STUCK_LIMIT,
            self.draws,
            self.last_pos,
            self.stuck,
            self.kick_it,
            view.can_kick,
            self.order,
            self.field_config.robot_radius,
            self.constants,
            out,
        )
        return out


class DoogHomoG(_Doog):
    """DoogHomoG: whoever is closest to the ball attacks, the one closest to its goal keeps it,
    the rest drive into uncovered opponents; stuck players wander."""

    name = "dooghomo"
    tags = ("classic",)
    HETERO = False
    STUCK_LIMIT = 50


class DoogHeteroG(_Doog):
    """DoogHeteroG: DoogHomoG with player 4 crashing the opponents' goalie, and more patience when
    stuck."""

    name = "dooghetero"
    tags = ("classic",)
    HETERO = True
    STUCK_LIMIT = 100
