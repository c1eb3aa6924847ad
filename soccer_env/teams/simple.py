"""The two simplest teams: ``idle`` stands still, ``chaser`` sends everyone at the ball."""

from __future__ import annotations

import numpy as np

from soccer_env.field import wrap_angle
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team, motor
from soccer_env.teams.registry import register_team
from soccer_env.teams.skills import approach, bearing, points, slide


class IdleTeam(Team):
    """Every player stands still facing the opponents' goal, and never kicks."""

    name = "idle"

    def act(self, view: TeamView) -> np.ndarray:
        n = len(view.own_pos)
        return motor(np.zeros(n), np.zeros(n), np.zeros(n))


class ChaserTeam(Team):
    """Everyone, goalie included, drives at full speed to get behind the ball and kicks towards
    the opponents' goal whenever it can and faces it within 45 degrees. A player touching
    another robot slides along it (``skills.slide``): under SoccerBots' rules a move into a
    robot is cancelled, so without it the chasers jam against each other round the ball."""

    name = "chaser"

    def act(self, view: TeamView) -> np.ndarray:
        goal = view.config.opponents_goal
        target = approach(view.own_pos, view.ball, goal, view.config.robot_radius)
        pos = points(view.own_pos)
        heading = slide(
            pos, bearing(view.own_pos, target), np.concatenate([pos, points(view.opp_pos)]), view.config
        )
        facing_goal = np.abs(wrap_angle(view.own_heading - bearing(view.own_pos, goal)))
        kick = view.can_kick & (facing_goal < np.pi / 4)
        return motor(heading, np.ones(len(heading)), kick)


register_team("idle", IdleTeam, "stands still: the floor of every comparison")
register_team("chaser", ChaserTeam, "everyone drives behind the ball and kicks at the goal")
