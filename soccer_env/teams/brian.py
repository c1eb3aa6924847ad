"""BrianTeam: homogeneous, always at full speed, ported rule for rule (shared/reference/teams.md
section 4).

A player that has the ball (near it, and the ball's bearing inside the angle its bearings to the
opponents' posts span) drives straight at the ball, kicking only inside the original's shooting
disc or in its own goal box. The others: whoever thinks itself closest runs to 0.08 behind the ball
in x, swerving 60 degrees when near but not behind it; an up-field player closest to its own goal
returns to the centre spot; the rest back away from a very close opponent or teammate, else head
for the ball. Every rule is symmetric under the mirror, so it runs in the own frame. The decision
is one numba kernel (a Python loop over the players cost about three times as much); the helpers
shared with Kechze are numba functions too.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.registry import register_team
from soccer_env.teams.skills import points

TAU = 2 * math.pi
SWERVE = math.pi / 3
"""Near the ball but not behind it, the chaser turns this far off its target."""


class Constants(NamedTuple):
    """BrianTeam's numbers, own frame, from the original's constants (its goal width 0.42, its
    ball radius 0.01)."""

    goal: float  # their goal's x
    post: float  # the posts' y
    near: float  # near the ball: R + 0.01 + 0.05
    behind: float  # the approach point's distance behind the ball, in x: R + 0.02
    top_half: float  # "top half of the field" is y > 0.1 in the code
    disc: float  # the shooting disc: |G - 2M| < 0.3, the code subtracts my position twice
    goal_box: float  # x < -1.0: in my own goal box
    opp_gap: float  # backing away from an opponent's rim (2R), a teammate's (4R)
    mate_gap: float
    margin: float  # a teammate is nearer only by more than this (the code's fudge factor)


@njit(cache=True)
def angle(v):
    return math.atan2(v.imag, v.real)


@njit(cache=True)
def rim_points(me, others, skip, radius, out):
    """Into ``out``: the point of each other robot's rim nearest me (skipping index ``skip``), as
    the original teams rebuild it from their sensed rim vectors (me + vector); returns the count."""
    k = 0
    for j in range(others.shape[0]):
        if j != skip:
            d = others[j] - me
            out[k] = others[j] - radius * d / abs(d)
            k += 1
    return k


@njit(cache=True)
def closest_to(me, mates, count, x, margin):
    """Whether no teammate's rim point (nearest me) is nearer ``x`` than my centre by more than
    ``margin``: several players, or all of them when they see no teammates, can be "closest"."""
    mine = abs(me - x) - margin
    for j in range(count):
        if abs(mates[j] - x) < mine:
            return False
    return True


@njit(cache=True)
def nearest(me, pts, count):
    """Index of the point nearest me (the first of equals), -1 for none."""
    best, best_d = -1, math.inf
    for j in range(count):
        if abs(pts[j] - me) < best_d:
            best, best_d = j, abs(pts[j] - me)
    return best


@njit(cache=True)
def wrap0(a):
    """An angle into [-pi, pi), as the originals' normalize_zero does it (but for pi itself)."""
    return (a + math.pi) % TAU - math.pi


@njit(cache=True)
def between_posts(bearing, top, bottom):
    """Whether ``bearing`` lies inside the angle between the two post bearings (the originals'
    "0 between the wrapped differences", ends included)."""
    a, b = wrap0(top - bearing), wrap0(bottom - bearing)
    return min(a, b) <= 0.0 <= max(a, b)


@njit(cache=True)
def decide(own, opp, ball, east, alone, can_kick, R, c, out):
    """Every player's command, own-frame headings, speeds and kicks, into out (n, 3)."""
    n = own.shape[0]
    goal = complex(c.goal, 0.0)
    top, bottom = complex(c.goal, c.post), complex(c.goal, -c.post)
    mates = np.empty(n, dtype=np.complex128)
    opps = np.empty(opp.shape[0], dtype=np.complex128)
    for i in range(n):
        me = own[i]
        count = 0 if alone else rim_points(me, own, i, R, mates)
        heading, kick = angle(ball - me), False
        near = abs(me - ball) <= c.near
        if near and ball.real > me.real and between_posts(angle(ball - me), angle(top - me),
                                                          angle(bottom - me)):
            # it has the ball; the shot's clear-line test reduces to that (teams.md 4.1)
            kick = abs(goal - 2 * me) < c.disc or me.real < -c.goal_box
        elif closest_to(me, mates, count, ball, c.margin):
            heading = angle(ball - c.behind - me)
            if near:  # near, not behind: swerve round it
                heading += SWERVE if me.imag > c.top_half else -SWERVE
        elif closest_to(me, mates, count, -goal, c.margin) and (me.real >= 0 if east else me.real > 0):
            heading = angle(-me)  # back to the centre spot (the code's test is me.x > 0, absolute)
        else:
            m = 0 if alone else rim_points(me, opp, -1, R, opps)
            j = nearest(me, opps, m)
            if j >= 0 and abs(opps[j] - me) < c.opp_gap:
                heading = angle(me - opps[j])
            else:
                j = nearest(me, mates, count)
                if j >= 0 and abs(mates[j] - me) < c.mate_gap:
                    heading = angle(me - mates[j])
        out[i, 0] = heading
        out[i, 1] = 1.0
        out[i, 2] = 1.0 if kick and can_kick[i] else 0.0


def motor_commands(out: np.ndarray) -> np.ndarray:
    """(n, 3) float32 motor commands from own-frame headings (rad), speeds and kicks."""
    out[:, 0] = (out[:, 0] + math.pi) % TAU / math.pi - 1.0
    return out.astype(np.float32)


class BrianTeam(Team):
    name = "brian"

    def reset(self, config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(config, rng)
        R = config.robot_radius
        self.constants = Constants(
            goal=config.half_length, post=0.21, near=R + 0.01 + 0.05, behind=R + 0.02, top_half=0.1,
            disc=0.3, goal_box=1.0, opp_gap=2 * R, mate_gap=4 * R, margin=0.05)

    def act(self, view: TeamView) -> np.ndarray:
        out = np.empty((len(view.own_pos), 3))
        # the first step's sensors see no robots (teams.md 0.2)
        decide(points(view.own_pos), points(view.opp_pos), complex(view.ball[0], view.ball[1]),
               view.side == 1, view.time == 0, view.can_kick, self.config.robot_radius,
               self.constants, out)
        return motor_commands(out)


register_team("brian", BrianTeam, "BrianTeam: drives at the ball when behind it, one or more "
              "chasers, a centre-spot fallback; kicks only near the goal or to clear")
