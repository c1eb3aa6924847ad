"""Kechze: BrianTeam with a goalie and a blocker (docs/teams.md).

BrianTeam's chaser and distance keepers, plus a goalie (player 0) that stays between its posts
where it predicts the ball 200 ms ahead, a centre waiter (player 3) behind the middle of the
field, and player 4, which blocks the opponents' goalie once it has seen one in front of their goal
most of the time.
"""

from __future__ import annotations

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.brian import BrianTeam
from soccer_env.teams.registry import register_team
from soccer_env.teams.skills import BallWatch, angle, back_away, clear_shot, commands, points

GOALIE, WAITER, BLOCKER = 0, 3, 4


class Kechze(BrianTeam):
    name = "kechze"

    LOOK_AHEAD = 0.2
    """The goalie goes where the ball will be this many seconds ahead."""
    MOST_OF_THE_TIME = 0.5
    """Player 4 blocks once an opposing goalie has been seen more than this share of the time."""
    SEEN_FOR = 1.0
    """... and for at least this many seconds."""

    def reset(self, config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(config, rng)
        R = config.robot_radius
        self.watch = BallWatch(config)
        self.goal_line = R - config.half_length
        self.post_reach = config.goal_half_width - R  # the goalie's body stays between the posts
        self.goal_area = 2 * config.goal_half_width  # an opponent this close to its goal keeps it
        self.centre_spot = complex(-3 * R, 0.0)
        self.block_gap = 2 * R + 2 * config.ball_radius
        self.arrived = config.kick_zone
        self.steps = self.seen = 0

    def act(self, view: TeamView) -> np.ndarray:
        c = self.config
        pos = points(view.own_pos)
        opp = points(view.opp_pos)
        robots = np.concatenate([pos, opp])
        ball = complex(view.ball[0], view.ball[1])
        self.watch.update(ball, view.just_scored)
        their_goalie = min(opp.tolist(), key=lambda o: abs(self.goal - o))
        self.steps += 1
        self.seen += abs(self.goal - their_goalie) < self.goal_area
        blocking = (self.seen > self.MOST_OF_THE_TIME * self.steps
                    and self.steps * c.dt >= self.SEEN_FOR)

        players = pos.tolist()
        dist = [abs(ball - p) for p in players]
        chasing = self.chasers(dist, [1, 2, 3] if blocking else [1, 2, 3, 4])
        clear = clear_shot(pos, self.goal, robots, c)
        crowded, away = back_away(pos, robots, c, self.gaps)
        headings, speeds, kicks = [], [], []
        for i, p in enumerate(players):
            speed, kick = 1.0, False
            if i == GOALIE:
                y = min(max(self.watch.predict(self.LOOK_AHEAD).imag, -self.post_reach), self.post_reach)
                target = complex(self.goal_line, y)
                kick = abs(view.own_heading[i]) < np.pi / 2  # clears only up the field
            elif i in chasing:
                heading, kick = self.chase(view, p, ball, clear[i])
                target = None
            elif i == WAITER:
                target = self.centre_spot
            elif i == BLOCKER and blocking:
                target = their_goalie - self.block_gap
            else:
                heading, target = (away[i] if crowded[i] else angle(ball - p)), None
            if target is not None:
                if abs(target - p) < self.arrived:  # there: wait, facing the ball
                    heading, speed = angle(ball - p), 0.0
                else:
                    heading = angle(target - p)
            kick = kick and view.can_kick[i]
            headings.append(view.own_heading[i] if kick else heading)  # a kicker follows the ball's line
            speeds.append(speed)
            kicks.append(kick)
        return commands(headings, speeds, kicks)


register_team("kechze", Kechze, "Kechze: BrianTeam's chaser with a predicting goalie, a centre "
              "waiter and a goalie blocker")
