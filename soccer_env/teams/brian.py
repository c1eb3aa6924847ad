"""BrianTeam: one chaser, everyone else keeps its distance (docs/teams.md).

Homogeneous and always at full speed. The player closest to the ball runs behind it, circling it
when near but not behind; with the ball it drives at the goal, and kicks only with a clear shot in
the attacking third or to clear from its own third. The others head for the ball but back away
from any opponent closer than 2R and any teammate closer than 4R.
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.registry import register_team
from soccer_env.teams.skills import (
    angle, back_away, behind_ball_in_x, clear_shot, commands, curl_behind, kick_spot, scene,
)


class BrianTeam(Team):
    name = "brian"

    MARGIN = 0.05
    """A player chases unless a teammate is closer to the ball by more than this."""
    SWING = math.radians(60)
    """Near but not behind the ball, the chaser circles it by up to this much."""
    NEAR = 0.3
    """Near the ball, for circling it (ours: teams.md gives no number)."""
    HAS_BALL = 0.13
    """Within this of the ball, and behind it, the chaser has the ball."""

    def reset(self, config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(config, rng)
        R, n = config.robot_radius, config.n_players
        self.goal = complex(config.half_length, 0.0)
        self.kick_offset = R
        self.around = 2 * R
        self.behind_margin = R / 2
        self.third = config.length / 3
        self.gaps = np.concatenate([np.full(n, 4 * R), np.full(n, 2 * R)])  # teammates, opponents

    def chase(self, view: TeamView, p: complex, ball: complex, clear: bool) -> tuple[float, bool]:
        """The chaser's heading and kick; ``clear`` says whether its shot at the goal is clear."""
        behind = behind_ball_in_x(p, ball, self.behind_margin)
        if behind and abs(ball - p) < self.HAS_BALL:
            x = p.real + self.config.half_length  # from the own goal line
            shoot = (clear and x > 2 * self.third) or x < self.third
            return angle(self.goal - p), shoot
        if abs(ball - p) < self.NEAR and not behind:
            target = curl_behind(p, ball, self.goal, self.kick_offset, self.around, self.SWING)
        else:
            target = kick_spot(ball, self.goal, self.kick_offset)
        return angle(target - p), False

    def chasers(self, dist: list[float], candidates) -> set[int]:
        """The candidates no other candidate beats to the ball by more than MARGIN."""
        closest = min(dist[i] for i in candidates)
        return {i for i in candidates if dist[i] <= closest + self.MARGIN}

    def act(self, view: TeamView) -> np.ndarray:
        c = self.config
        pos, _, robots, ball, players, dist = scene(view)
        chasing = self.chasers(dist, range(len(players)))
        clear = clear_shot(pos, self.goal, robots, c)
        crowded, away = back_away(pos, robots, c, self.gaps)
        headings, kicks = [], []
        for i, p in enumerate(players):
            if i in chasing:
                heading, kick = self.chase(view, p, ball, clear[i])
            else:
                heading, kick = (away[i] if crowded[i] else angle(ball - p)), False
            kick = kick and view.can_kick[i]
            headings.append(view.own_heading[i] if kick else heading)  # a kicker follows the ball's line
            kicks.append(kick)
        n = len(headings)
        return commands(headings, [1.0] * n, kicks)


register_team("brian", BrianTeam, "BrianTeam: one chaser, the others keep their distance; "
              "kicks only with a clear shot or to clear")
