"""DTeam: fixed roles by player number (docs/teams.md).

A goalie that shuffles across its mouth and charges a ball that gets behind it; a backup waiting
behind the ball; a blocker standing in front of the opponents' goalie; a driver that curls behind
the ball and drives it at the goal; a centre waiting behind the middle of the field. The backup and
the centre take over driving when they are the team's closest player to the ball.
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.registry import register_team
from soccer_env.teams.skills import (
    angle, back_away, behind_ball, commands, curl_behind, direction, off_angle, scene,
)

GOALIE, BACKUP, BLOCKER, DRIVER, CENTRE = range(5)


class DTeam(Team):
    name = "dteam"

    LINED_UP = math.cos(math.radians(18))
    """The driver drives at the goal once the ball is within 18 degrees of its line to the goal."""
    FACING = math.radians(22.5)
    SHOT_RANGE = 0.9
    """The driver kicks when facing the goal within FACING and within this of it."""

    def reset(self, config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(config, rng)
        R = config.robot_radius
        L = config.half_length
        self.goal = complex(L, 0.0)
        self.box = (1.4 * R, 4.25 * R)  # the goalie returns when further out, from line and centre
        self.home = complex(0.7 * R - L, 0.0)
        self.curl_offset = 1.8 * R
        self.backup_offset = 3 * R
        self.centre_spot = complex(-3 * R, 0.0)
        self.block_gap = 2 * R + 2 * config.ball_radius  # no ball passes between
        self.arrived = config.kick_zone
        self.shuffle_band = R / 4
        self.gaps = np.full(2 * config.n_players, 1.4 * R)  # backing away from any robot this close

    def act(self, view: TeamView) -> np.ndarray:
        c = self.config
        pos, opp, robots, ball, players, dist = scene(view)
        closest = dist.index(min(dist))
        crowded, away = back_away(pos, robots, c, self.gaps)
        their_goalie = min(opp.tolist(), key=lambda o: abs(self.goal - o))

        headings, speeds, kicks = [], [], []
        for i, p in enumerate(players):
            speed, kick = 1.0, False
            if i == GOALIE:
                if ball.real < p.real:  # the ball got behind: charge it
                    target, kick = ball, view.can_kick[i]
                elif p.real + c.half_length > self.box[0] or abs(p.imag) > self.box[1]:
                    target = self.home
                else:  # shuffle across the mouth towards the ball's side
                    gap = ball.imag - p.imag
                    target = p + (1j if gap > 0 else -1j)
                    speed = float(abs(gap) > self.shuffle_band)
                heading = angle(target - p)
            elif i == DRIVER or (i in (BACKUP, CENTRE) and i == closest):
                if behind_ball(p, ball, self.goal, self.LINED_UP):
                    kick = (view.can_kick[i] and abs(self.goal - p) < self.SHOT_RANGE
                            and off_angle(direction(view.own_heading[i]), self.goal - p) < self.FACING)
                    # a kicker holds its heading the step it kicks, following the ball's line
                    heading = view.own_heading[i] if kick else angle(self.goal - p)
                else:
                    heading = angle(curl_behind(p, ball, self.goal, self.curl_offset,
                                                self.curl_offset, math.pi / 2) - p)
            elif crowded[i]:  # goalie and driver apart, everyone backs away from a robot too close
                heading = away[i]
            else:
                if i == BACKUP:
                    target = curl_behind(p, ball, self.goal, self.backup_offset,
                                         self.backup_offset, math.pi / 2)
                elif i == BLOCKER:
                    target = their_goalie - self.block_gap
                else:
                    target = self.centre_spot
                if abs(target - p) < self.arrived:  # there: wait, facing the ball
                    heading, speed = angle(ball - p), 0.0
                else:
                    heading = angle(target - p)
            headings.append(heading)
            speeds.append(speed)
            kicks.append(kick)
        return commands(headings, speeds, kicks)


register_team("dteam", DTeam, "DTeam: fixed roles (goalie, backup, blocker, driver, centre)")
