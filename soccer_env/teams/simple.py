"""The two simplest teams: ``idle`` stands still, ``chaser`` sends everyone at the ball."""

from __future__ import annotations

import math

import numpy as np

from soccer_env.jit import njit
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team, motor
from soccer_env.teams.skills import angle, approach, motor_row, slide, to_points, wrap


class IdleTeam(Team):
    """Every player stands still facing the opponents' goal, and never kicks."""

    name = "idle"
    tags = ("baseline",)

    def act(self, view: TeamView) -> np.ndarray:
        n = len(view.own_pos)
        return motor(np.zeros(n), np.zeros(n), np.zeros(n))


class ChaserTeam(Team):
    """Chaser: everyone, goalie included, drives behind the ball and kicks at the goal.

    Each player drives at full speed to get behind the ball and kicks towards the opponents' goal
    whenever it can and faces it within 45 degrees. A player touching
    another robot slides along it (``skills.slide``): under SoccerBots' rules a move into a
    robot is cancelled, so without it the chasers jam against each other round the ball."""

    name = "chaser"
    tags = ("baseline",)

    def act(self, view: TeamView) -> np.ndarray:
        c = view.field_config
        out = np.empty((len(view.own_pos), 3), dtype=np.float32)
        _chase(
            view.own_pos,
            view.opp_pos,
            view.ball,
            c.half_length,
            view.own_heading,
            view.can_kick,
            c.robot_radius,
            c.max_speed * c.dt,
            out,
        )
        return out


@njit
def _chase(own_pos, opp_pos, ball_xy, goal_x, own_heading, can_kick, R, gap, out):
    """The chaser's decision in one kernel: ``skills.approach``, then ``skills.slide`` along the
    robots it touches, and the kick when it can and faces the goal within 45 degrees (the skills'
    composition is the readable form; tests/test_teams.py checks the two agree)."""
    own, opp = to_points(own_pos, 1.0), to_points(opp_pos, 1.0)
    ball, goal = complex(ball_xy[0], ball_xy[1]), complex(goal_x, 0.0)
    targets = approach(own, ball, goal, R)
    headings = np.empty(own.shape[0])
    for i in range(own.shape[0]):
        headings[i] = angle(targets[i] - own[i])
    headings = slide(own, headings, np.concatenate((own, opp)), R, gap)
    for i in range(own.shape[0]):
        facing = abs(wrap(own_heading[i] - angle(goal - own[i])))
        motor_row(out, i, headings[i], 1.0, can_kick[i] and facing < math.pi / 4)
