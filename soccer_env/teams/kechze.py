"""Kechze: a predicting goalie, a goalie blocker and a swarm, ported rule for rule
(shared/reference/teams.md section 5).

Whoever has the ball or thinks itself closest to it goes behind it on the line from (G.x, -0.12)
through the ball (GoBehindBall); it kicks only for a shot from the strip |y| < 0.1 near the goal or
as the player closest to its own goal. The one closest to the centre waits beside the centre spot
while the ball is far out; everyone else runs at the ball predicted 600 ms ahead, fleeing a very
close robot. Player 0 keeps goal where it predicts the ball 200 ms ahead; player 4, while an
opposing goalie has been seen most of the recent time, shoves along the opponents' goal line.

The rules are mirror-symmetric apart from one raw angle test, so they run in the own frame; that
test uses the absolute bearings (``TeamView.side``).
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.brian import between_posts, closest_to, keep_clear, rim_points
from soccer_env.teams.registry import register_team
from soccer_env.teams.skills import angle, commands

GOALIE, BLOCKER = 0, 4
TAU = 2 * math.pi


def quadrant(a: float) -> int:
    """The original's quadrant (1-4) of an angle taken into [0, 2pi]; 0 itself is in IV."""
    t = a % TAU if a < 0 or a > TAU else a
    if 0 < t < math.pi / 2:
        return 1
    if math.pi / 2 <= t < math.pi:
        return 2
    if math.pi <= t < 1.5 * math.pi:
        return 3
    return 4


class Kechze(Team):
    name = "kechze"

    PREDICT_AHEAD = 0.6
    """Field players run at the ball predicted this many seconds ahead."""
    GOALIE_AHEAD = 0.2
    BLOCKING = 0.7
    """Player 4 blocks while its running average of "they have a goalie" is above this."""
    MEMORY = 100
    """... an average over the first 100 steps, then exponential with weight 1/100 a step."""
    STRAIGHT = math.pi / 6
    """GoBehindBall aims at the kick spot when the ball's and the goal's bearings differ by less
    than this (raw, unwrapped); else at the point 1.5R behind the ball."""

    def reset(self, config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(config, rng)
        R, L, r_ball = config.robot_radius, config.half_length, 0.02  # the code's ball radius
        self.goal = complex(L, 0.0)
        self.posts = (complex(L, 0.2), complex(L, -0.2))  # the code's goal width, 0.4
        self.close = R + r_ball + 0.02
        self.aim_lift = 2 * R  # GoBehindBall's line runs from (G.x, -2R) through the ball
        self.spots = (R, 1.5 * R, 2 * R)  # kick spot, behind, beside
        self.shot_range = 0.35
        self.strip = 0.1  # the shot test with 2M for M (teams.md 5.3) comes to |y| < 0.1
        self.centre_radius = 1.3
        self.wait = complex(-0.1, 0.0)
        self.at_spot = 0.01
        self.opp_gap, self.mate_gap = 2 * R, 4 * R
        self.goalie_zone = 3 * R  # an opponent this close to their goal line, in x, keeps goal
        self.goal_area = (0.4, 0.8)  # the goalie's ellipse: radius, and the y scale
        self.step_out = R + r_ball
        self.goalie_line = 0.9 * R
        self.goalie_reach = 0.2 + R  # |y| limit on the line: the posts plus R
        self.block_low = -0.2 - 3 * R
        self.block_high = 0.2
        self.block_turn = R + r_ball  # within this of their goal line in x, sweep to the top post
        # memory between steps: the ball each robot last saw, the time, player 4's goalie-seen average
        self.last_ball, self.last_time = [0j] * config.n_players, 0.0
        self.steps, self.ratio = 0, 0.0

    def act(self, view: TeamView) -> np.ndarray:
        R = self.config.robot_radius
        east = view.side == 1
        own = [complex(x, y) for x, y in view.own_pos.tolist()]
        opp = [complex(x, y) for x, y in view.opp_pos.tolist()]
        ball = complex(view.ball[0], view.ball[1])
        alone = view.time == 0  # the first step's sensors see no robots (teams.md 0.2)
        goal = self.goal
        self.steps = min(self.steps + 1, self.MEMORY)
        headings, speeds, kicks = [], [], []
        seen = [(ball - me) + me for me in own]  # each robot rebuilds the ball from its own sensing
        for i, me in enumerate(own):
            mates = [] if alone else rim_points(me, own[:i] + own[i + 1:], R)
            opps = [] if alone else rim_points(me, opp, R)
            heading, speed, kick = angle(ball - me), 1.0, False
            if self.has_ball(me, ball):
                if self.clear_shot(me, ball) and abs(goal - me) < self.shot_range:
                    kick = True
                elif closest_to(me, mates, -goal, 0.0):  # clearing
                    kick = True
                else:
                    heading = self.go_behind_ball(me, ball, east)
            elif closest_to(me, mates, ball, 0.0):
                heading = self.go_behind_ball(me, ball, east)
            elif closest_to(me, mates, 0j, 0.0) and abs(ball) > self.centre_radius:
                heading, speed = self.ease_to(self.wait - me, 0.0, view.own_heading[i])
            else:
                away = keep_clear(me, mates, opps, self.opp_gap, self.mate_gap)
                if away is None:
                    heading = angle(self.predict(i, seen[i], view.time, self.PREDICT_AHEAD) - me)
                else:
                    q, k = away
                    heading = angle(me - q)
                    if k is not None:  # the original's flee rewrites the sensed opponent as a unit
                        opps[k] = me + (me - q) / abs(me - q)  # vector away, seen by the goalie test
            if i == GOALIE:
                heading, speed = self.goalie(me, seen[i], view.time, view.own_heading[i])
            if i == BLOCKER:
                keeper = any(abs(q.real - goal.real) < self.goalie_zone for q in opps)
                self.ratio = self.ratio * (1 - 1 / self.steps) + float(keeper) / self.steps
                if self.ratio > self.BLOCKING:
                    low = abs(goal.real - me.real) >= self.block_turn
                    heading = angle(complex(goal.real, self.block_low if low else self.block_high) - me)
                    speed = 1.0
            headings.append(heading)
            speeds.append(speed)
            kicks.append(kick and view.can_kick[i])
        self.last_ball, self.last_time = seen, view.time
        return commands(headings, speeds, kicks)

    def has_ball(self, me: complex, ball: complex) -> bool:
        """Close to the ball, ahead of me in x, and the original's "behind" test, which measures
        the ball's polar angle from the field centre, not its bearing from me (teams.md 5.3)."""
        if abs(me - ball) > self.close or ball.real <= me.real:
            return False
        polar = angle(ball) if ball != 0 else angle(ball - me)  # a zero Vec2 keeps its old angle
        top, bottom = (angle(p - me) for p in self.posts)
        return between_posts(polar, top, bottom)

    def clear_shot(self, me: complex, ball: complex) -> bool:
        """The ball's bearing between the bearings of the posts seen from 2M: the original
        subtracts my position from the already relative post vectors a second time."""
        a, top, bottom = angle(ball - me), *(angle(p - 2 * me) for p in self.posts)
        return min(top, bottom) <= a <= max(top, bottom)

    def go_behind_ball(self, me: complex, ball: complex, east: bool) -> float:
        """The heading to the kick spot, the point behind, or a point beside the ball, on the line
        from (G.x, -2R) through the ball, by the ball's bearing relative to the goal's."""
        w = ball - self.goal + complex(0.0, self.aim_lift)
        u = w / abs(w)
        to_ball, to_goal = ball - me, self.goal - me
        if east:  # the raw tests take absolute bearings, which the mirror does not preserve
            tb, tg = angle(complex(-to_ball.real, to_ball.imag)), angle(complex(-to_goal.real, to_goal.imag))
        else:
            tb, tg = angle(to_ball), angle(to_goal)
        quad = quadrant(tb - tg)
        kick, behind, beside = self.spots
        if quad in (1, 4):
            target = ball + (kick if abs(tb - tg) < self.STRAIGHT else behind) * u
        else:  # III: a quarter turn clockwise (absolute), II: anticlockwise
            turn = -1j if quad == 3 else 1j
            target = ball + beside * u * (turn.conjugate() if east else turn)
        return angle(target - me)

    def ease_to(self, spot: complex, final: float, current: float) -> tuple[float, float]:
        """Heading and speed towards ``spot`` (relative): slower the nearer it is and the more I
        face away from it, at least 0.2; there (within 1 cm), stop facing ``final``."""
        r = abs(spot)
        if r < self.at_spot:
            return final, 0.0
        off = abs((current - angle(spot) + math.pi) % TAU - math.pi)
        return angle(spot), min(1.0, 10 * r * (math.pi - off) / math.pi + 0.2)

    def predict(self, i: int, ball: complex, now: float, ahead: float) -> complex:
        """Where robot ``i`` expects the ball ``ahead`` seconds on, from its last two sightings; a
        ball that has not moved is taken to be about to be put back at the centre. "Not moved" is
        exact equality of the rebuilt positions, which rounding breaks now and then for a moving
        robot, as in the original. NaN on the first step."""
        moved = ball - self.last_ball[i]
        if now == self.last_time:  # the original divides by a zero time step
            return complex(math.nan, math.nan)
        if moved == 0:
            return 0j
        return ball + moved * (ahead / (now - self.last_time))

    def goalie(self, me: complex, ball: complex, now: float, current: float) -> tuple[float, float]:
        """Player 0: out to just goal-side of the predicted ball inside the goal area's ellipse,
        else on its line at half the predicted ball's y; eased there, then facing up the field."""
        p = self.predict(GOALIE, ball, now, self.GOALIE_AHEAD)
        home = -self.goal
        radius, y_scale = self.goal_area
        if math.isnan(p.real):
            target = home
        elif abs(complex((home - p).real, (home - p).imag / y_scale)) < radius:
            target = p - self.step_out
        else:
            y = min(max(p.imag / 2, -self.goalie_reach), self.goalie_reach)
            target = complex(home.real + self.goalie_line, y)
        return self.ease_to(target - me, 0.0, current)


register_team("kechze", Kechze, "Kechze: a swarm on the predicted ball, a predicting goalie and a "
              "goalie-shoving blocker")
