"""The motor behaviour of each role, for a whole team at once, in its own frame.

| role | where it goes | when it kicks |
| --- | --- | --- |
| GOALIE | its goal line, at the y where the ball will cross it (or the ball's y, within the mouth); it clears a ball that enters the goal area | facing away from its goal |
| ATTACKER | behind the ball (its interception point when it rolls), opposite its aim: the shot's aim point, or the pass's reception point | facing the aim; a shot only within ``shot_range`` of the goal, farther out it dribbles |
| SECOND | the ball's mirror image across the long axis, a little behind it, to catch rebounds | facing the opponents' goal |
| THIRD | 0.25 m behind the ball on the own-goal side, to take over a lost ball | facing the opponents' goal |
| DEFENDER | the defence point, halfway between the own goal's centre and the ball | facing away from its goal |
| OUT | nowhere: a disabled robot stands | never |

Every robot but the attackers treats the ball as an obstacle (so it never pushes it towards its own
goal on its way), and every robot goes round the robots in its way (``motion.avoid``).
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import motor
from soccer_env.teams.skills import approach, goalie_spot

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
        self.goal_x = -field.half_length + r + 0.02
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
        for k, role in enumerate(roles):
            pos, hk = complex(p[k, 0], p[k, 1]), float(h[k])
            can_kick = bool(view.can_kick[k])
            face[k] = math.atan2(ball.imag - pos.imag, ball.real - pos.real)  # stand facing the ball
            speed[k] = 1.0
            if role == Role.GOALIE and self._goalie_clears(ball, pos):
                role, aim = Role.ATTACKER, self.opp_goal
            elif role == Role.ATTACKER:
                aim = complex(aims[k, 0], aims[k, 1])
            if role == Role.ATTACKER:
                meet = intercept(pos, ball, ball_vel, f) if moving else ball
                goal = complex(approach(np.array([pos]), meet, aim, f.robot_radius)[0])
                avoid_ball[k] = False
                shot = math.atan2(aim.imag - ball.imag, aim.real - ball.real)
                in_range = passing == k or abs(aim - ball) <= m.shot_range or roles[k] == Role.GOALIE
                kick[k] = can_kick and abs(wrap(hk - shot)) < m.kick_tolerance and in_range
            elif role == Role.GOALIE:
                goal = self._goalie_spot(ball, ball_vel)
                kick[k] = can_kick and math.cos(hk) > SAFE_COS
            elif role == Role.DEFENDER:
                goal = 0.5 * (self.own_goal + ball)
                goal = complex(max(goal.real, -f.half_length + GOAL_AREA), goal.imag)
                kick[k] = can_kick and math.cos(hk) > SAFE_COS
            elif role == Role.SECOND:
                mirror = -1.0 if ball.imag > 0 else 1.0
                goal = complex(ball.real - 0.15, mirror * max(abs(ball.imag), MIRROR_Y))
                kick[k] = can_kick and self._facing_goal(pos, hk)
            elif role == Role.THIRD:
                back = self.own_goal - ball
                goal = ball + SUPPORT * back / max(abs(back), 1e-12)
                kick[k] = can_kick and self._facing_goal(pos, hk)
            else:  # OUT
                goal, speed[k] = pos, 0.0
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
