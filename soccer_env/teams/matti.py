"""MattiHetero: players that curl round the ball to a spot behind it, wingers beside it, and kicks
only worth taking, ported rule for rule (docs/teams.md).

Heterogeneous by player number, no memory. "Behind the ball" is R behind it on the line from a
point R in front of their goal centre, or, with the ball within 0.6 of my own goal centre, 1.5R
towards that goal. A player is *closest* when every teammate's rim point is farther than 0.9 of
my distance from the ball, or from the point 2R behind it: several can be. The closest players go
round the ball to a spot just behind it (turning 1.2 times the ball's angular radius off it while on
the wrong side, and 0.5 rad off it when dribbling), or straight at the ball when a kick along the
ball's bearing would be worth taking. Of the rest, the goalie (0) keeps to its goal line or the arc
0.6 out from its goal centre; player 2 runs beside the ball on its left and player 4 on its right
(up to 0.3 out), unless the ball is far over to that side; the others go round the ball too, and
only a teammate within 4R turns them to a spot behind the ball, 0.4 back (in x) or 0.25 behind.
Speed is 1, or 0.5 when the target is within 2R and more than 90 degrees off the heading. A
player kicks when it can and the kick along its heading is worth something: the ball's bearing
between their posts (0.7; 3.5 within 0.4 of their goal), plus a pass value for each teammate
within 0.4 just off the line, and nothing (-1) when an opponent's rim point lies within R of the
line through me along the heading, behind me as well as ahead.

Its "left" and "right" are the original's absolute ones (the posts, the wingers' sides of the
field), which the mirror swaps, so the rules are evaluated in absolute coordinates
(``TeamView.side`` gives the end), and only the headings sent back are turned into the own frame.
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
from soccer_env.teams.skills import TAU, angle, motor_row, rim_vectors, set_angle, set_length, to_points

GOALIE, LEFT_WING, RIGHT_WING = 0, 2, 4
NOBODY = 9999.0
"""The original's distance from a point to the nearest teammate when it sees none."""


class Constants(NamedTuple):
    """MattiHetero's numbers, from the robot radius R and its own constants."""

    aim_in: float  # its "goal" lies R in front of their goal line: (+-1.31, 0)
    post: float  # the posts it aims between: 0.18 either side (its goal width 0.45 / 2.5)
    defence: float  # within 0.6 of my goal centre the ball is defended, not attacked
    behind: float  # behind the ball: R on the attack, 1.5R in defence
    behind_defending: float
    spot: float  # the spot it goes round the ball to: 0.3R behind the ball
    closer: float  # a teammate within 0.9 of my distance to the ball has it
    check: float  # ... or to the point 2R behind the ball
    swerve: float  # going round the ball: 1.2 times its angular radius off the spot
    dribble: float  # at the spot with the ball: 0.5 rad off it
    wing_gap: float  # the wingers run beside the ball: min(d / 4 + 0.15, 0.3) out,
    wing_reach: float  # d from the ball to their "goal"
    wing_limit: float
    wide: float  # ... unless the ball's y minus twice mine is past 0.55 on their side
    back: float  # the back spot: 0.4 back in x, or 0.25 behind the ball
    back_behind: float
    crowd: float  # a teammate within 4R turns a back player round it,
    round_mate: float  # 1.2 times 1.9R's angular radius off the spot
    goalie_far: float  # the goalie's arc: 0.6 out while the ball is within 1.2 ...
    mouth: float  # ... and on the line within 0.25 of the centre while within 0.6
    slow_near: float  # half speed within 2R of a target more than 90 degrees off
    slow_ball: float  # ... or within 0.02 of it, the ball farther than 2R
    pass_range: float  # shot values: teammates within 0.4 are worth a pass,
    pass_cone: float  # 1 falling to 0 at 30 degrees off them;
    goal_value: float  # the ball's bearing between the posts 0.7,
    close_value: float  # 3.5 within 0.4 of their "goal"


@njit
def normal(a):
    """An angle into [-pi, pi], as the original's normalizeZero (both ends kept)."""
    while a > math.pi:
        a -= TAU
    while a < -math.pi:
        a += TAU
    return a


@njit
def nearest_distance(p, mates, count):
    """The distance from the point ``p`` (from me) to the nearest of ``mates`` (rim vectors)."""
    best = NOBODY
    for j in range(count):
        best = min(best, abs(mates[j] - p))
    return best


@njit
def shot_value(theta, b, g, fwd, mates, count, opps, m, c, R):
    """The original's worth of a kick along ``theta``: positive is worth taking. ``b``, ``g``:
    vectors from me to the ball and to their "goal"; ``fwd`` 1 for the west team, -1 for the
    east; the robots as rim vectors."""
    value = 0.0
    for j in range(count):
        r = abs(mates[j])
        if r < c.pass_range:
            t = angle(mates[j])
            off = normal(t - theta)
            gap = R / r if r > 0 else math.inf
            if normal(angle(g) - t) < 0:  # a teammate on the goal's left: the kick passes right of it
                if off > gap and 1 - off / c.pass_cone > 0:
                    value += 1 - off / c.pass_cone
            elif off < -gap and 1 + off / c.pass_cone > 0:
                value += 1 + off / c.pass_cone
    # the ball's bearing, not theta, between the posts
    left, right = g + complex(0.0, fwd * c.post), g - complex(0.0, fwd * c.post)  # as seen facing it
    ball_off = normal(angle(b) - angle(g))
    if normal(angle(right) - angle(g)) < ball_off < normal(angle(left) - angle(g)):
        value += c.close_value if abs(g) < c.pass_range else c.goal_value
    for j in range(m):
        if abs(math.sin(normal(angle(opps[j]) - theta))) * abs(opps[j]) < R:
            value = -1.0  # an opponent within R of the line, ahead or behind
    return value


@njit
def round_ball(b, behind, closest, g, R, c):
    """find_around_ball: the spot 0.3R behind the ball (``behind`` points from the ball to it), as
    a vector from me, turned off while I am on the wrong side of the ball or dribbling it."""
    spot = set_length(behind, c.spot) + b
    if abs(normal(angle(behind) - angle(-b))) > math.pi / 2:  # not behind the ball
        swerve = c.swerve * math.asin(min(1.0, R / abs(b)))
        turn = swerve if normal(angle(spot) - angle(b)) > 0 else -swerve
        return set_angle(spot, angle(spot) + turn)
    if abs(spot) < R and closest and abs(normal(angle(g) - angle(b))) < math.pi / 2:  # I have it
        turn = c.dribble if normal(angle(spot) - angle(b)) > 0 else -c.dribble
        return set_angle(spot, angle(spot) + turn)
    return spot


@njit
def round_mate(mate, spot, R, c):
    """find_around_player: ``spot``, turned off round the teammate ``mate`` when it is in the way."""
    if abs(normal(angle(spot - mate) - angle(-mate))) > math.pi / 2:
        swerve = c.swerve * math.asin(min(1.0, c.round_mate / abs(mate)))
        turn = swerve if normal(angle(spot) - angle(mate)) > 0 else -swerve
        return set_angle(spot, angle(spot) + turn)
    return spot


@njit
def goalie(b, h, fwd, c):
    """The goalie's target (a vector from me): on the arc 0.6 out from its goal centre at the
    ball's y while the ball is over 1.2 out in x, else moving out towards the ball by its distance
    beyond 0.6 (at most 0.6), else on its goal line within 0.25 of the centre."""
    v = b - h  # from my goal centre to the ball
    if fwd * v.real > 2 * c.goalie_far:
        p = set_length(v, c.goalie_far) + h
        return complex(p.real, b.imag)
    if abs(v) > c.goalie_far:
        return set_length(v, min(abs(v) - c.goalie_far, c.goalie_far)) + h
    return complex(0.0, min(max(v.imag, -c.mouth), c.mouth)) + h


@njit
def decide(own_pos, opp_pos, ball_xy, headings, sx, alone, can_kick, order, L, R, c, out):
    """Every player's motor command into out (n, 3), from the view's own-frame arrays; ``sx`` -1
    mirrors them into the absolute frame of the east team."""
    own, opp = to_points(own_pos, sx), to_points(opp_pos, sx)
    ball, fwd = complex(sx * ball_xy[0], ball_xy[1]), sx
    n, m = own.shape[0], 0 if alone else opp.shape[0]
    mates = np.empty(n, dtype=np.complex128)
    opps = np.empty(opp.shape[0], dtype=np.complex128)
    for i in range(n):
        me = own[i]
        b, h = ball - me, complex(-fwd * L, 0.0) - me
        g = complex(fwd * (L - c.aim_in), 0.0) - me
        heading_now = headings[i] if sx > 0 else math.pi - headings[i]
        # rim vectors in the order the robots are sensed (none on the first step), and the
        # closest teammate (the first of equals)
        k = 0 if alone else rim_vectors(me, own, order, i, R, mates)
        rim_vectors(me, opp, order[:m], -1, R, opps)
        mate, mate_r = 0j, math.inf
        for j in range(k):
            if abs(mates[j]) < mate_r:
                mate, mate_r = mates[j], abs(mates[j])
        # from the ball to the spot behind it
        behind = (
            set_length(b - g, c.behind) if abs(h - b) > c.defence else set_length(h - b, c.behind_defending)
        )
        check = set_length(behind, c.check) + b
        closest = nearest_distance(b, mates, k) > c.closer * abs(b) or nearest_distance(
            check, mates, k
        ) > c.closer * abs(check)
        result = round_ball(b, behind, closest, g, R, c)
        if closest:
            if shot_value(angle(b), b, g, fwd, mates, k, opps, m, c, R) > 0:
                result = b  # a kick along the ball's bearing is worth it: straight at the ball
        elif i == GOALIE:
            result = goalie(b, h, fwd, c)
        elif i == LEFT_WING and fwd * (b - me).imag < c.wide:  # the original's ball minus my position
            gap = min(abs(b - g) / c.wing_reach + c.wing_gap, c.wing_limit)
            result = behind + set_length(set_angle(behind, angle(behind) - math.pi / 2), gap) + b
        elif i == RIGHT_WING and -fwd * (b - me).imag < c.wide:
            gap = min(abs(b - g) / c.wing_reach + c.wing_gap, c.wing_limit)
            result = behind + set_length(set_angle(behind, angle(behind) + math.pi / 2), gap) + b
        elif mate_r < c.crowd:
            if fwd * b.real > 0:  # the ball ahead of me in x: 0.4 back from it
                back = complex(-fwd * c.back, 0.0)
            else:
                back = set_length(behind, c.back_behind)
            result = round_mate(mate, behind + b + back, R, c)
        heading = angle(result)
        off = abs(normal(heading_now - heading))
        slow = (abs(result) < c.slow_near and off > math.pi / 2) or (
            abs(result) < c.slow_ball and abs(b) > c.slow_near
        )
        kick = can_kick[i] and shot_value(heading_now, b, g, fwd, mates, k, opps, m, c, R) > 0
        motor_row(out, i, heading if sx > 0 else math.pi - heading, 0.5 if slow else 1.0, kick)


class Matti(Team):
    """MattiHetero: curls round the ball, wingers beside it, a goal-line goalie; kicks only when a
    kick is worth it."""

    name = "matti"
    tags = ("classic",)

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R = field_config.robot_radius
        self.constants = Constants(
            aim_in=R,
            post=0.45 / 2.5,
            defence=0.6,
            behind=R,
            behind_defending=1.5 * R,
            spot=0.3 * R,
            closer=0.9,
            check=2 * R,
            swerve=1.2,
            dribble=0.5,
            wing_gap=0.15,
            wing_reach=4.0,
            wing_limit=0.3,
            wide=0.55,
            back=0.4,
            back_behind=0.25,
            crowd=4 * R,
            round_mate=1.9 * R,
            goalie_far=0.6,
            mouth=0.25,
            slow_near=2 * R,
            slow_ball=0.02,
            pass_range=0.4,
            pass_cone=math.pi / 6,
            goal_value=0.7,
            close_value=3.5,
        )
        self.order = np.array(TEAM_ORDER)

    def act(self, view: TeamView) -> np.ndarray:
        out = np.empty((len(view.own_pos), 3), dtype=np.float32)
        # the first step's sensors see no robots (docs/teams.md)
        decide(
            view.own_pos,
            view.opp_pos,
            view.ball,
            view.own_heading,
            -1.0 if view.side else 1.0,
            view.time == 0,
            view.can_kick,
            self.order,
            self.field_config.half_length,
            self.field_config.robot_radius,
            self.constants,
            out,
        )
        return out
