"""Scenes for the classic teams' rule tests: a TeamView built from absolute positions, and the
commands read back as absolute headings (the frame of shared/reference/teams.md)."""

from __future__ import annotations

import cmath
import math

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView, heading_to_own_frame, to_own_frame

FIELD = FieldConfig()
#: Robots parked where no rule of a scene sees them: far from each other and from the action.
FAR_OWN = [(-1.3, -0.65), (-1.3, 0.65), (-0.9, -0.65), (-0.9, 0.65), (-0.6, -0.65)]
FAR_OPP = [(1.3, 0.65), (1.3, -0.65), (0.9, 0.65), (0.9, -0.65), (0.6, 0.65)]


def view(own, ball, opp=None, side=0, heading=None, time=1.0, can_kick=None, statics=None) -> TeamView:
    """One team's view; ``own``, ``opp`` and ``ball`` absolute, ``heading`` absolute (default:
    each player faces the goal it attacks); ``statics`` the game's shared memory (default: a
    game of its own)."""
    n = len(own)
    own = np.array([(pt(p).real, pt(p).imag) for p in own])
    opp = np.array([(pt(p).real, pt(p).imag) for p in (FAR_OPP if opp is None else opp)])
    if heading is None:
        heading = np.full(n, math.pi if side else 0.0)
    return TeamView(
        config=FIELD,
        own_pos=to_own_frame(own, side),
        own_heading=heading_to_own_frame(np.array(heading, dtype=float), side),
        own_speed=np.zeros(n),
        opp_pos=to_own_frame(opp, side),
        ball=to_own_frame(np.array(ball, dtype=float), side),
        can_kick=np.array([False] * n if can_kick is None else can_kick),
        active=np.ones(n, dtype=bool),
        time=time,
        score=(0, 0),
        just_scored=False,
        side=side,
        statics={} if statics is None else statics,
    )


def decode(out: np.ndarray, side: int = 0):
    """(headings, speeds, kicks) of the commands, headings absolute."""
    own = math.pi * out[:, 0].astype(float)
    headings = own if side == 0 else math.pi - own
    return headings, out[:, 1].astype(float), out[:, 2] >= 0.5


def pt(p) -> complex:
    """A point as a complex number, from (x, y) or a complex."""
    return p if isinstance(p, complex) else complex(*p)


def angle_to(frm, to) -> float:
    """The absolute heading from point ``frm`` to point ``to``."""
    return cmath.phase(pt(to) - pt(frm))


def same_angle(a: float, b: float, tol: float = 1e-5) -> bool:
    return abs((a - b + math.pi) % (2 * math.pi) - math.pi) < tol


def rim_point(centre, seen_from) -> complex:
    """The point of a robot's rim nearest ``seen_from``."""
    c, m = pt(centre), pt(seen_from)
    return c - FIELD.robot_radius * (c - m) / abs(c - m)
