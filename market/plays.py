"""The motor behaviour of each role, for a whole team at once, in its own frame.

| role | where it goes | when it kicks |
| --- | --- | --- |
| GOALIE | on its goal line where a ball rolling at the goal will cross it, else at skills' goalie spot; it clears a ball in the goal area that it is behind, and stands still when the ball touches it from behind | facing away from its goal |
| ATTACKER | curls behind the ball (its interception point when it rolls), opposite its aim: the shot's aim point, or the pass's reception point; in its own third it clears the ball the way it comes at it | facing the aim; a shot only within ``shot_range`` of the aim, farther out it dribbles |
| SECOND | the ball's mirror image across the long axis, a little behind it (no deeper than x = -0.3), to catch rebounds | facing the opponents' goal |
| THIRD | 0.25 m from the ball towards its own goal, 60 degrees round on the side away from the attacker, to take over a lost ball | facing the opponents' goal |
| DEFENDER | the paper's defence point, halfway between the own goal's centre and the ball | facing away from its goal |
| OUT | nowhere: a disabled robot stands | never |

SECOND and THIRD first go back to the defence point while they are not goal-side of the ball.
Only the goalie and the attackers enter the goal area (x < -L + 0.35).
Every robot but the attackers treats the ball as an obstacle (so it never pushes it towards its own
goal on its way), and every robot goes round the robots in its way (``motion.avoid``).
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import motor
from soccer_env.teams.skills import curl_behind, goalie_spot

from market.config import MarketConfig
from market.kernels import wrap
from market.motion import avoid, intercept
from market.roles import Role

ARRIVED = 0.03
"""Within this of its spot a robot stops and faces its way, m."""
BRAKE = 0.10
"""A robot slows down linearly within this of its spot, m."""
LOOKAHEAD = 0.30
"""Obstacles farther ahead than this are not avoided yet, m."""
GOAL_AREA = 0.35
"""The goalie leaves its line for a ball within this of the goal line (and near the mouth), m."""
SUPPORT = 0.25
"""How far the third attacker stays behind the ball, m."""
MIRROR_Y = 0.35
"""The secondary attacker stays at least this far off the long axis, m."""
SECOND_BACK = 0.15
"""The secondary attacker stays this far behind the ball (towards its own goal), m."""
SECOND_X = -0.3
"""The secondary attacker waits for rebounds and clearances no deeper than this x, m."""
SUPPORT_ANGLE = math.radians(60)
"""The third attacker stands this far round from straight behind the ball, on the side away from
the primary attacker, so it never blocks the attacker's way to the ball."""
CLEAR_X = -0.45
"""In its own third (ball x below this) an attacker clears: it kicks the ball the way it comes at
it, within CLEAR_CONE of straight down the field, instead of going round it to aim at the goal."""
CLEAR_CONE = math.radians(70)
SAFE_COS = 0.2
"""A defensive kick needs a heading whose cosine with +x is at least this (never towards own goal)."""


class Plays:
    """Motor commands from roles, aims and the ball's estimated velocity."""

    def __init__(self, field: FieldConfig, market: MarketConfig):
        self.field, self.market = field, market
        n = field.n_players
        r = field.robot_radius
        self.clearance = np.concatenate([np.full(2 * n, 2 * r + market.lane_margin),
                                         [r + field.ball_radius + market.lane_margin]])
        self.not_self = np.ones((n, 2 * n + 1), dtype=bool)
        self.not_self[np.arange(n), np.arange(n)] = False
        self.x_max, self.y_max = field.half_length - r, field.half_width - r
        self.goal_x = -field.half_length + r + 0.005  # on the line: no gap for the ball behind it
        self.touch = r + field.ball_radius + 0.02
        self.behind = r / math.sqrt(2)  # the spot behind the ball an attacker drives through
        self.around = r + 2 * field.ball_radius  # the circle it curls round the ball on
        self.box_x = -field.half_length + GOAL_AREA  # the goal area is the goalie's and the attacker's
        self.opp_goal = complex(field.half_length, 0.0)
        self.own_goal = complex(-field.half_length, 0.0)

    def motors(self, view: TeamView, roles: list[Role], aims: np.ndarray, passing: int | None,
               ball_vel: complex) -> np.ndarray:
        """(n, 3) motor commands. ``aims[k]`` is where attacker k sends the ball; ``passing`` is the
        attacker that is passing (its kick needs no shot range), or None."""
        f, m = self.field, self.market
        p, h = view.own_pos, view.own_heading
        n = len(p)
        ball = complex(view.ball[0], view.ball[1])
        moving = abs(ball_vel) > 0.05
        target = np.empty((n, 2))
        heading = np.empty(n)
        speed = np.zeros(n)
        kick = np.zeros(n, dtype=bool)
        avoid_ball = np.ones(n, dtype=bool)
        face = np.empty(n)
        a = roles.index(Role.ATTACKER) if Role.ATTACKER in roles else 0
        attacker = complex(p[a, 0], p[a, 1])
        for k, role in enumerate(roles):
            pos, hk = complex(p[k, 0], p[k, 1]), float(h[k])
            can_kick = bool(view.can_kick[k])
            face[k] = math.atan2(ball.imag - pos.imag, ball.real - pos.real)  # stand facing the ball
            speed[k] = 1.0
            if role == Role.GOALIE and self._goalie_clears(ball, pos):
                role, aim = Role.ATTACKER, self.opp_goal
            elif role == Role.ATTACKER:
                aim = complex(aims[k, 0], aims[k, 1])
            if role == Role.ATTACKER and passing != k and ball.real < CLEAR_X:
                way = min(max(math.atan2(ball.imag - pos.imag, ball.real - pos.real), -CLEAR_CONE), CLEAR_CONE)
                aim = ball + complex(math.cos(way), math.sin(way))
            if role == Role.ATTACKER:
                meet = intercept(pos, ball, ball_vel, f) if moving else ball
                goal = curl_behind(pos, meet, aim, self.behind, self.around, math.pi / 2)
                avoid_ball[k] = False
                shot = math.atan2(aim.imag - ball.imag, aim.real - ball.real)
                in_range = (passing == k or abs(aim - ball) <= m.shot_range or roles[k] == Role.GOALIE
                            or ball.real < CLEAR_X)
                kick[k] = can_kick and abs(wrap(hk - shot)) < m.kick_tolerance and in_range
            elif (role == Role.GOALIE and ball.real < pos.real + f.ball_radius
                  and abs(ball - pos) < self.touch):
                goal, speed[k] = pos, 0.0  # a ball behind it: moving could push it in, standing stops it
            elif role == Role.GOALIE:
                goal = self._goalie_spot(ball, ball_vel)
                kick[k] = can_kick and math.cos(hk) > SAFE_COS
            elif role == Role.DEFENDER:
                goal = 0.5 * (self.own_goal + ball)
                goal = complex(max(goal.real, self.box_x), goal.imag)
                kick[k] = can_kick and math.cos(hk) > SAFE_COS
            elif role == Role.SECOND:
                mirror = -1.0 if ball.imag > 0 else 1.0
                goal = complex(max(ball.real - SECOND_BACK, SECOND_X), mirror * max(abs(ball.imag), MIRROR_Y))
                kick[k] = can_kick and self._facing_goal(pos, hk)
            elif role == Role.THIRD:
                back = (self.own_goal - ball) / max(abs(self.own_goal - ball), 1e-12)
                side = 1.0 if ((attacker - ball) * back.conjugate()).imag < 0 else -1.0
                goal = ball + SUPPORT * back * complex(math.cos(SUPPORT_ANGLE), side * math.sin(SUPPORT_ANGLE))
                goal = complex(max(goal.real, self.box_x), goal.imag)
                kick[k] = can_kick and self._facing_goal(pos, hk)
            else:  # OUT
                goal, speed[k] = pos, 0.0
            if role in (Role.SECOND, Role.THIRD) and pos.real > ball.real:
                goal = 0.5 * (self.own_goal + ball)  # first get goal-side of the ball
            target[k, 0] = min(max(goal.real, -self.x_max), self.x_max)
            target[k, 1] = min(max(goal.imag, -self.y_max), self.y_max)

        obstacles = np.concatenate([p, view.opp_pos, view.ball[None, :]])
        counts = self.not_self.copy()
        counts[:, -1] = avoid_ball
        waypoint = avoid(p, target, obstacles, self.clearance, counts, LOOKAHEAD)
        for k in range(n):
            dist = math.hypot(target[k, 0] - p[k, 0], target[k, 1] - p[k, 1])
            if dist < ARRIVED:
                heading[k], speed[k] = face[k], 0.0
                continue
            heading[k] = math.atan2(waypoint[k, 1] - p[k, 1], waypoint[k, 0] - p[k, 0])
            if avoid_ball[k]:  # attackers drive through the ball at full speed; the others brake
                speed[k] *= min(dist / BRAKE, 1.0)
        return motor(heading, speed, kick)

    def _facing_goal(self, pos: complex, heading: float) -> bool:
        to_goal = self.opp_goal - pos
        return abs(wrap(heading - math.atan2(to_goal.imag, to_goal.real))) < self.market.kick_tolerance

    def _goalie_clears(self, ball: complex, pos: complex) -> bool:
        f = self.field
        return (ball.real < -f.half_length + GOAL_AREA and abs(ball.imag) < f.goal_half_width + 0.15
                and pos.real < ball.real)

    def _goalie_spot(self, ball: complex, ball_vel: complex) -> complex:
        """On the goal line where a ball rolling at the goal will cross it, else at skills'
        goalie spot (its y follows the ball's bearing from the goal centre)."""
        f = self.field
        if ball_vel.real >= -0.05:
            return goalie_spot(ball, f, self.goal_x + f.half_length)
        y = ball.imag + ball_vel.imag * (self.goal_x - ball.real) / ball_vel.real
        edge = f.goal_half_width - 0.5 * f.robot_radius
        return complex(self.goal_x, min(max(y, -edge), edge))


__all__ = ["Plays"]
