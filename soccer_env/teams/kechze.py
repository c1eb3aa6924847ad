"""Kechze: a predicting goalie, a goalie blocker and a swarm, ported rule for rule
(docs/teams.md, Kechze).

Whoever has the ball or thinks itself closest to it goes behind it on the line from (G.x, -0.12)
through the ball (GoBehindBall); it kicks only for a shot from the strip |y| < 0.1 near the goal or
as the player closest to its own goal. The one closest to the centre waits beside the centre spot
while the ball is far out; everyone else runs at the ball predicted 600 ms ahead, fleeing a very
close robot. Player 0 keeps goal where it predicts the ball 200 ms ahead; player 4, while an
opposing goalie has been seen most of the recent time, shoves along the opponents' goal line.

The rules are mirror-symmetric apart from one raw angle test, so they run in the own frame; that
test uses the absolute bearings (``TeamView.side``). The decision is one numba kernel, ``decide``,
which calls a compiled function per rule and skills.py's.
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
    TAU,
    angle,
    between_posts,
    closest_to,
    motor_row,
    nearest,
    rim_points,
    to_points,
)

GOALIE, BLOCKER = 0, 4
STRAIGHT = math.pi / 6
"""GoBehindBall aims at the kick spot when the ball's and the goal's bearings differ by less than
this (raw, unwrapped); else at the point 1.5R behind the ball."""
MEMORY = 100
"""Player 4's goalie-seen average is a mean over the first 100 steps, then exponential with weight
1/100 a step."""


class Constants(NamedTuple):
    """Kechze's numbers, own frame, from the original's constants (its goal width 0.4, its ball
    radius 0.02)."""

    goal: float  # their goal's x
    post: float  # the posts' y
    close: float  # close to the ball: R + 0.02 + 0.02
    aim_lift: float  # GoBehindBall's line runs from (G.x, -2R) through the ball
    kick_spot: float  # GoBehindBall's points: R, 1.5R behind the ball, 2R beside it
    behind: float
    beside: float
    shot_range: float  # shots from within 0.35 of their goal centre
    centre_radius: float  # the waiter waits while the ball is farther than this from the centre
    wait: float  # ... at this x
    at_spot: float  # easeTo stops within this
    opp_gap: float  # fleeing an opponent's rim, a teammate's
    mate_gap: float
    goalie_zone: float  # an opponent this close to their goal line, in x, keeps goal
    goal_area: float  # the goalie's ellipse: its radius in x, and the scale of y
    y_scale: float
    step_out: float  # the goalie's spot goal-side of a ball in its ellipse: R + 0.02
    goalie_line: float  # its line, from its goal line: 0.9R
    goalie_reach: float  # |y| limit on the line: the posts plus R
    block_low: float  # player 4 runs to (G.x, -0.2 - 3R), then to the top post
    block_high: float
    block_turn: float  # ... once within R + 0.02 of their goal line in x
    ahead: float  # the swarm runs at the ball predicted 0.6 s ahead
    goalie_ahead: float  # the goalie, 0.2 s
    blocking: float  # player 4 blocks while its goalie-seen average is above this


@njit
def quadrant(a):
    """The original's quadrant (1-4) of an angle taken into [0, 2pi]; 0 itself is in IV."""
    t = a % TAU if a < 0 or a > TAU else a
    if 0 < t < math.pi / 2:
        return 1
    if math.pi / 2 <= t < math.pi:
        return 2
    if math.pi <= t < 1.5 * math.pi:
        return 3
    return 4


@njit
def predict(ball, last, now, last_time, ahead):
    """Where the ball will be ``ahead`` seconds on, from the last two sightings; a ball that has not
    moved is taken to be about to be put back at the centre. "Not moved" is exact equality of the
    robot's rebuilt positions, which rounding breaks now and then for a moving robot, as in the
    original. NaN on the first step, where the original divides by a zero time step."""
    if now == last_time:
        return complex(math.nan, math.nan)
    moved = ball - last
    if moved == 0:
        return 0j
    return ball + moved * (ahead / (now - last_time))


@njit
def ease_to(spot, final, current, at_spot):
    """Heading and speed towards ``spot`` (relative): slower the nearer it is and the more I face
    away from it, at least 0.2; there, stop facing ``final``."""
    r = abs(spot)
    if r < at_spot:
        return final, 0.0
    off = abs((current - angle(spot) + math.pi) % TAU - math.pi)
    return angle(spot), min(1.0, 10 * r * (math.pi - off) / math.pi + 0.2)


@njit
def has_ball(me, ball, c):
    """Close to the ball, ahead of me in x, and the original's "behind" test, which measures the
    ball's polar angle from the field centre, not its bearing from me (docs/teams.md, Kechze's
    predicates)."""
    if abs(me - ball) > c.close or ball.real <= me.real:
        return False
    polar = angle(ball) if ball != 0 else angle(ball - me)  # a zero Vec2 keeps its old angle
    return between_posts(polar, angle(complex(c.goal, c.post) - me), angle(complex(c.goal, -c.post) - me))


@njit
def clear_shot(me, ball, c):
    """The ball's bearing between the bearings of the posts seen from 2M: the original subtracts my
    position from the already relative post vectors a second time."""
    a = angle(ball - me)
    top, bottom = angle(complex(c.goal, c.post) - 2 * me), angle(complex(c.goal, -c.post) - 2 * me)
    return min(top, bottom) <= a <= max(top, bottom)


@njit
def go_behind_ball(me, ball, east, c):
    """The heading to the kick spot, the point behind, or a point beside the ball, on the line from
    (G.x, -2R) through the ball, by the ball's bearing relative to the goal's."""
    goal = complex(c.goal, 0.0)
    w = ball - goal + complex(0.0, c.aim_lift)
    u = w / abs(w)
    to_ball, to_goal = ball - me, goal - me
    if east:  # the raw tests take absolute bearings, which the mirror does not preserve
        tb, tg = math.atan2(to_ball.imag, -to_ball.real), math.atan2(to_goal.imag, -to_goal.real)
    else:
        tb, tg = angle(to_ball), angle(to_goal)
    quad = quadrant(tb - tg)
    if quad == 1 or quad == 4:
        target = ball + (c.kick_spot if abs(tb - tg) < STRAIGHT else c.behind) * u
    else:  # III: a quarter turn clockwise (absolute), II: anticlockwise
        turn = -1j if quad == 3 else 1j
        target = ball + c.beside * u * (turn.conjugate() if east else turn)
    return angle(target - me)


@njit
def goalie(me, ball, last, now, last_time, current, c):
    """Player 0: out to just goal-side of the predicted ball inside the goal area's ellipse, else on
    its line at half the predicted ball's y; eased there, then facing up the field."""
    p = predict(ball, last, now, last_time, c.goalie_ahead)
    if math.isnan(p.real):
        target = complex(-c.goal, 0.0)
    elif abs(complex(-c.goal - p.real, -p.imag / c.y_scale)) < c.goal_area:
        target = p - c.step_out
    else:
        target = complex(-c.goal + c.goalie_line, min(max(p.imag / 2, -c.goalie_reach), c.goalie_reach))
    return ease_to(target - me, 0.0, current, c.at_spot)


@njit
def goalie_seen(opps, m, ratio, steps, c):
    """Player 4's average of the steps in which it saw an opposing goalie (a robot within
    ``goalie_zone`` of the opponents' goal line), updated by this step's sighting."""
    keeper = False
    for j in range(m):
        keeper = keeper or abs(opps[j].real - c.goal) < c.goalie_zone
    return ratio * (1 - 1 / steps) + (1.0 if keeper else 0.0) / steps


@njit
def shove(me, c):
    """The blocker's heading along the opponents' goal line: to its low end until it is near the
    line, then to its high end."""
    low = abs(c.goal - me.real) >= c.block_turn
    return angle(complex(c.goal, c.block_low if low else c.block_high) - me)


@njit
def with_the_ball(me, ball, east, mates, count, c):
    """Heading and kick of a player that has the ball: a shot from near their goal, or a clearing
    kick by the player closest to its own goal; else behind the ball."""
    goal = complex(c.goal, 0.0)
    if (clear_shot(me, ball, c) and abs(goal - me) < c.shot_range) or closest_to(
        me, mates, count, -goal, 0.0
    ):
        return angle(ball - me), True
    return go_behind_ball(me, ball, east, c), False


@njit
def swarm(me, seen, last_seen, now, last_time, mates, count, opps, m, c):
    """The swarm's heading: away from an opponent's rim within 2R, else from a teammate's within
    4R, else at the ball predicted 600 ms ahead."""
    j = nearest(me, opps, m)
    if j >= 0 and abs(opps[j] - me) < c.opp_gap:
        heading = angle(me - opps[j])
        # the original's flee rewrites the sensed opponent as a unit vector away from it, which
        # the blocker's goalie test then reads
        opps[j] = me + (me - opps[j]) / abs(me - opps[j])
        return heading
    j = nearest(me, mates, count)
    if j >= 0 and abs(mates[j] - me) < c.mate_gap:
        return angle(me - mates[j])
    return angle(predict(seen, last_seen, now, last_time, c.ahead) - me)


@njit
def decide(
    own_pos,
    opp_pos,
    ball_xy,
    east,
    alone,
    now,
    last_time,
    last_ball,
    steps,
    ratio,
    headings,
    can_kick,
    R,
    c,
    out,
):
    """Every player's motor command into out (n, 3), from the view's own-frame arrays; writes this
    step's ball sightings into ``last_ball`` and returns player 4's new goalie-seen average."""
    own, opp = to_points(own_pos, 1.0), to_points(opp_pos, 1.0)
    ball = complex(ball_xy[0], ball_xy[1])
    n = own.shape[0]
    mates = np.empty(n, dtype=np.complex128)
    opps = np.empty(opp.shape[0], dtype=np.complex128)
    for i in range(n):
        me = own[i]
        seen = (ball - me) + me  # each robot rebuilds the ball from its own sensing
        count = 0 if alone else rim_points(me, own, i, R, mates)
        m = 0 if alone else rim_points(me, opp, -1, R, opps)
        speed, kick = 1.0, False
        if has_ball(me, seen, c):
            heading, kick = with_the_ball(me, ball, east, mates, count, c)
        elif closest_to(me, mates, count, seen, 0.0):
            heading = go_behind_ball(me, ball, east, c)
        elif closest_to(me, mates, count, 0j, 0.0) and abs(seen) > c.centre_radius:
            heading, speed = ease_to(complex(c.wait, 0.0) - me, 0.0, headings[i], c.at_spot)
        else:
            heading = swarm(me, seen, last_ball[i], now, last_time, mates, count, opps, m, c)
        if i == GOALIE:
            heading, speed = goalie(me, seen, last_ball[i], now, last_time, headings[i], c)
        if i == BLOCKER:
            ratio = goalie_seen(opps, m, ratio, steps, c)
            if ratio > c.blocking:
                heading, speed = shove(me, c), 1.0
        motor_row(out, i, heading, speed, kick and can_kick[i])
        last_ball[i] = seen
    return ratio


class Kechze(Team):
    """Kechze: a swarm on the predicted ball, a predicting goalie and a goalie-shoving blocker."""

    name = "kechze"
    tags = ("classic",)

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        R, r_ball = field_config.robot_radius, 0.02  # the code's ball radius
        self.constants = Constants(
            goal=field_config.half_length,
            post=0.2,
            close=R + r_ball + 0.02,
            aim_lift=2 * R,
            kick_spot=R,
            behind=1.5 * R,
            beside=2 * R,
            shot_range=0.35,
            centre_radius=1.3,
            wait=-0.1,
            at_spot=0.01,
            opp_gap=2 * R,
            mate_gap=4 * R,
            goalie_zone=3 * R,
            goal_area=0.4,
            y_scale=0.8,
            step_out=R + r_ball,
            goalie_line=0.9 * R,
            goalie_reach=0.2 + R,
            block_low=-0.2 - 3 * R,
            block_high=0.2,
            block_turn=R + r_ball,
            ahead=0.6,
            goalie_ahead=0.2,
            blocking=0.7,
        )
        # memory between steps: the ball each robot last saw, the time, player 4's goalie average
        self.last_ball = np.zeros(field_config.n_players, dtype=np.complex128)
        self.last_time = 0.0
        self.steps, self.ratio = 0, 0.0

    def act(self, view: TeamView) -> np.ndarray:
        self.steps = min(self.steps + 1, MEMORY)
        out = np.empty((len(view.own_pos), 3), dtype=np.float32)
        # the first step's sensors see no robots (docs/teams.md, The first step)
        self.ratio = decide(
            view.own_pos,
            view.opp_pos,
            view.ball,
            view.side == 1,
            view.time == 0,
            view.time,
            self.last_time,
            self.last_ball,
            self.steps,
            self.ratio,
            view.own_heading,
            view.can_kick,
            self.field_config.robot_radius,
            self.constants,
            out,
        )
        self.last_time = view.time
        return out
