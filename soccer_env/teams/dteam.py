"""DTeam: fixed roles by player number, ported rule for rule (shared/reference/teams.md section 3).

A goalie that charges a ball behind it and otherwise shuffles along its goal line; a backup that
gets behind a point 3R goal-side of the ball; an "offside" blocker that drives into the opponents'
goalie; a driver that gets behind the ball and charges the goal; a centre that gets behind the
field's centre. The backup and the centre drive when they think themselves closest to the ball.

The original compares raw angles, some in (-pi, pi] and some in [0, 2pi), so it plays differently
at each end; the rules are therefore evaluated in the absolute frame (``TeamView.side`` says which
end), and only the headings sent back are turned into the own frame.
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.registry import register_team
from soccer_env.teams.skills import angle, commands

GOALIE, BACKUP, BLOCKER, DRIVER, CENTRE = range(5)
TAU = 2 * math.pi


def clip_rad(a: float) -> float:
    """An angle into [0, 2pi), as the original's Vec2 stores a set or flipped angle."""
    return a % TAU


class DTeam(Team):
    name = "dteam"

    LINED_UP = math.pi / 10
    """The driver charges when the ball's and the goal's bearings differ by less than this (raw)."""
    FACING = math.pi / 8
    """... and kicks when its heading in [0, 2pi) and the goal's bearing differ by less (raw)."""
    shared_side: ClassVar[float | None] = None
    """The original keeps SIDE in a static field, which every DTeam robot in the simulator shares,
    set by each robot's configure: all use the value of the last one configured. Against itself
    both teams therefore play with the east team's +1, which turns the west goalie into a chaser
    that kicks whenever it can and puts the west backup on the wrong side of the ball. Like the
    original's, it is shared by the whole process: DTeam games run interleaved in one process, on
    different ends, would disturb each other's (games one after another do not)."""
    SHUFFLE_LEAN = 7.0
    """The goalie shuffles along (SIDE, +-7): about 8 degrees off the y axis, towards its goal."""

    def reset(self, config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(config, rng)
        R = config.robot_radius
        self.beside = 1.8 * R  # get_behind's distance from its point
        self.backup_shift = 3 * R
        self.too_close = 1.4 * R  # avoid_collision, to a rim
        self.box = (1.4 * R, 4.25 * R)  # the goalie's box, from its goal centre in x and y
        self.still = 0.15 * R  # the goalie stands when the ball is this close in y
        self.charge_bearing = 4 * R  # the original compares the ball's bearing (rad) with 4R
        self.shot_range = 15 * R

    def act(self, view: TeamView) -> np.ndarray:
        R = self.config.robot_radius
        sx = -1.0 if view.side else 1.0  # own frame -> absolute x
        side = self.side_constant(view)
        own = [complex(sx * x, y) for x, y in view.own_pos.tolist()]
        opp = [complex(sx * x, y) for x, y in view.opp_pos.tolist()]
        ball = complex(sx * view.ball[0], view.ball[1])
        goal = complex(sx * self.config.half_length, 0.0)
        alone = view.time == 0  # the first step's sensors see no robots (teams.md 0.2)
        headings, speeds, kicks = [], [], []
        for i, me in enumerate(own):
            if alone:
                mates, opps = [], []
            else:  # egocentric vectors to the nearest point of each robot's rim
                mates = [(o - me) * (1 - R / abs(o - me)) for j, o in enumerate(own) if j != i]
                opps = [(o - me) * (1 - R / abs(o - me)) for o in opp]
            b, g, h = ball - me, goal - me, -goal - me
            mate = min(mates, key=abs, default=0j)
            near_opp = min(range(len(opps)), key=lambda j: abs(opps[j]), default=None)
            opp_vec = 0j if near_opp is None else opps[near_opp]
            # closest to the ball: the teammates' rim points nearest me are all farther than my centre
            nearest = min(mates, key=lambda v: abs(v - b), default=0j)
            closest = abs(nearest - b) > abs(b)
            rotation = clip_rad(view.own_heading[i] if sx > 0 else math.pi - view.own_heading[i])
            speed, kick = 1.0, False
            if i == GOALIE:
                if side * b.real > 0:  # the ball is behind me: at it, kicking whatever way I face
                    heading, kick = angle(b), True
                elif abs(h.real) > self.box[0] or abs(h.imag) > self.box[1]:
                    heading = angle(h)
                else:
                    heading = math.atan2(self.SHUFFLE_LEAN if b.imag > 0 else -self.SHUFFLE_LEAN, side)
                    speed = float(abs(b.imag) >= self.still)
            elif i == DRIVER or (i in (BACKUP, CENTRE) and closest):
                heading, kick = self.drive_ball(b, g, rotation, mate, opp_vec)
            elif i == BLOCKER:
                goalie = min(range(len(opps)), key=lambda j: abs(opps[j] - g), default=None)
                rim = 0j if goalie is None else opps[goalie]
                move = rim + R * (g - rim) / abs(g - rim)  # 0.06 past its rim, goal-wards
                if goalie is None or goalie != near_opp:  # no backing off the goalie it shoves
                    move = self.avoid_collision(move, mate, opp_vec)
                heading = angle(move)
            else:
                if i == BACKUP:
                    p = b + side * self.backup_shift
                    a = angle(p)
                else:  # the centre's vector is its negated position, whose angle lies in [0, 2pi)
                    p = -me
                    a = clip_rad(angle(me) + math.pi)
                heading = angle(self.avoid_collision(self.get_behind(p, a, g), mate, opp_vec))
            headings.append(heading if sx > 0 else math.pi - heading)
            speeds.append(speed)
            kicks.append(kick and view.can_kick[i])
        return commands(headings, speeds, kicks)

    def side_constant(self, view: TeamView) -> float:
        """The original's SIDE: -1 for the west team, +1 for the east, set at the start of a game
        (time 0) in a field shared by every DTeam, as the original's static one is (see
        ``shared_side``)."""
        if view.time == 0 or DTeam.shared_side is None:
            DTeam.shared_side = 1.0 if view.side else -1.0
        return DTeam.shared_side

    def drive_ball(self, b: complex, g: complex, rotation: float, mate: complex,
                   opp: complex) -> tuple[float, bool]:
        """Heading and kick flag: charge the goal when lined up (raw angle tests), else get behind."""
        tb, tg = angle(b), angle(g)
        if abs(tb - tg) < self.LINED_UP and tb < self.charge_bearing:
            return tg, abs(rotation - tg) < self.FACING and abs(g) < self.shot_range
        return angle(self.avoid_collision(self.get_behind(b, tb, g), mate, opp)), False

    def get_behind(self, p: complex, a: float, g: complex) -> complex:
        """The move to the point ``beside`` from ``p`` on the far side from the goal, turned by
        +-90 degrees when I am on the goal's side of ``p``; ``a`` is the original's angle of ``p``.
        The side comes from a raw, unwrapped angle difference, which differs at each end."""
        back = (p - g) / abs(p - g)
        delta = abs(a - clip_rad(angle(back)))
        if math.cos(delta) > 0:
            back *= 1j if math.sin(delta) > 0 else -1j
        return p + self.beside * back

    def avoid_collision(self, move: complex, mate: complex, opp: complex) -> complex:
        """Away from the closest teammate within 1.4R of its rim, else the closest such opponent."""
        for v in (mate, opp):
            if abs(v) < self.too_close:
                if v == 0:  # no robots seen: the original's Vec2 arithmetic turns the move north or
                    s = math.sin(angle(move))  # south by the sign of its y, rebuilt from its angle
                    return complex(0.0, math.copysign(1.0, s)) if s != 0 else move
                return -v
        return move


register_team("dteam", DTeam, "DTeam: fixed roles (goalie, backup, blocker, driver, centre)")
