"""Skills the scripted teams share, vectorised over players, in a team's own frame.

Positions are (n, 2) arrays (or (2,) for one point), headings in radians.
"""

from __future__ import annotations

import numpy as np


def unit(v: np.ndarray) -> np.ndarray:
    """Unit vectors along the last axis (zero vectors stay zero)."""
    v = np.asarray(v, dtype=np.float64)
    norm = np.hypot(v[..., 0], v[..., 1])[..., None]
    return v / np.maximum(norm, 1e-12)


def bearing(frm: np.ndarray, to: np.ndarray) -> np.ndarray:
    """Heading from ``frm`` to ``to``."""
    d = np.asarray(to) - np.asarray(frm)
    return np.arctan2(d[..., 1], d[..., 0])


def kick_spot(ball: np.ndarray, aim: np.ndarray, offset: float) -> np.ndarray:
    """The point ``offset`` behind the ball on the line from ``aim`` through the ball: driving
    through it pushes or kicks the ball towards ``aim``."""
    return ball - offset * unit(np.asarray(aim) - ball)


def behind_ball(pos: np.ndarray, ball: np.ndarray, aim: np.ndarray, cos_cone: float) -> np.ndarray:
    """(n,) bool: the ball lies ahead of each player within the cone around the ball-to-aim line
    whose half-angle has cosine ``cos_cone``."""
    to_ball = unit(ball - pos)
    return to_ball @ unit(np.asarray(aim) - ball) >= cos_cone


def approach(pos: np.ndarray, ball: np.ndarray, aim: np.ndarray, radius: float) -> np.ndarray:
    """(n, 2) waypoints for reaching the ball from behind, to send it towards ``aim``.

    Behind the ball (within 30 degrees): the ball itself. Otherwise the kick spot, or, when the
    ball is in the way, a point beside the ball on the player's side, so it curls round the ball
    instead of pushing it backwards.
    """
    d = unit(np.asarray(aim) - ball)
    spot = ball - 2.0 * radius * d
    perp = np.array([-d[1], d[0]])
    side = np.where((pos - ball) @ perp >= 0, 1.0, -1.0)[:, None]
    beside = ball + side * 2.5 * radius * perp - radius * d
    in_front = (pos - ball) @ d > -radius  # not clearly behind: the ball would be pushed back
    waypoint = np.where(in_front[:, None], beside, spot)
    return np.where(behind_ball(pos, ball, aim, np.cos(np.pi / 6))[:, None], ball, waypoint)
