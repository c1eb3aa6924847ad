"""Skills the scripted teams share, in a team's own frame: own goal at -x, opponents' goal at +x.

Points and vectors are complex numbers x + iy; ``points`` turns an (n, 2) array of the view into
(n,) points. Two kinds of skill:

- point skills take one player's point, a Python complex (kick spot, curling behind the ball,
  the goalie spot, attractions, "behind the ball" tests);
- team skills take the (n,) points of all players and the (m,) points of the robots around them
  and work on the (n, m) pairs (free directions, steering clear, backing away, clear shots,
  inverse-square fields, wall forces); they are loops compiled with numba.

That split is for speed: numpy costs about a microsecond per operation on arrays this small,
whatever their size, and a Python operation on one complex number a twentieth of that; a team's
decision has a budget of a few tens of microseconds.

Distances to the ball and to points are centre to centre; a distance to a robot is to the nearest
point of its rim, as a SoccerBots robot senses it. Headings are radians, 0 towards the opponents'
goal. A robot list may include the players themselves: a robot at a player's own place is skipped.

``unit``, ``bearing``, ``kick_spot``, ``behind_ball`` and ``approach`` also take (..., 2) coordinate
arrays and then answer in that form, as simple.py's chaser uses them.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from soccer_env.config import FieldConfig

TINY = 1e-12
TAU = 2 * math.pi


# ------------------------------------------------------------------ points and angles
def points(xy) -> np.ndarray:
    """(..., 2) coordinates as (...,) complex points."""
    return np.ascontiguousarray(xy, dtype=np.float64).view(np.complex128)[..., 0]


class Scene(NamedTuple):
    """A team's view as complex points, the form every team's decision starts from."""

    pos: np.ndarray
    """(n,) own players."""
    opp: np.ndarray
    """(n,) opponents."""
    robots: np.ndarray
    """(2n,) own players, then opponents: the obstacles."""
    ball: complex
    players: list[complex]
    """``pos`` as a list, for per-player loops."""
    dist: list[float]
    """Each own player's distance to the ball."""


def scene(view) -> Scene:
    pos, opp = points(view.own_pos), points(view.opp_pos)
    ball = complex(view.ball[0], view.ball[1])
    players = pos.tolist()
    return Scene(pos, opp, np.concatenate([pos, opp]), ball, players, [abs(ball - p) for p in players])


def coordinates(z) -> np.ndarray:
    """(...,) complex points as (..., 2) coordinates."""
    z = np.asarray(z)
    return np.stack([z.real, z.imag], axis=-1)


def angle(v: complex) -> float:
    """Direction of one vector, radians in (-pi, pi]."""
    return math.atan2(v.imag, v.real)


def direction(heading: float) -> complex:
    """The unit vector along ``heading``."""
    return complex(math.cos(heading), math.sin(heading))


def off_angle(v: complex, w: complex) -> float:
    """Unsigned angle between vectors ``v`` and ``w``, in [0, pi]."""
    return abs(angle(v * w.conjugate()))


def unit(v) -> np.ndarray:
    """Unit vectors (zero vectors stay zero); (..., 2) arrays along their last axis."""
    if np.iscomplexobj(v):
        return v / np.maximum(np.abs(v), TINY)
    v = np.asarray(v, dtype=np.float64)
    norm = np.hypot(v[..., 0], v[..., 1])[..., None]
    return v / np.maximum(norm, TINY)


def bearing(frm, to) -> np.ndarray:
    """Heading from ``frm`` to ``to``."""
    d = np.asarray(to) - np.asarray(frm)
    if np.iscomplexobj(d):
        return np.arctan2(d.imag, d.real)
    return np.arctan2(d[..., 1], d[..., 0])


def inside(p: complex, config: FieldConfig, margin: float) -> complex:
    """A point moved into the playing area, at least ``margin`` from the walls."""
    x = min(max(p.real, margin - config.half_length), config.half_length - margin)
    y = min(max(p.imag, margin - config.half_width), config.half_width - margin)
    return complex(x, y)


def clip_length(v: complex, limit: float = 1.0) -> complex:
    """A vector shortened to at most ``limit``."""
    length = abs(v)
    return v * (limit / length) if length > limit else v


def commands(headings, speeds, kicks) -> np.ndarray:
    """(n, 3) motor commands from per-player sequences, as ``base.motor`` makes them, at a third
    of its cost on five players (one numpy call instead of six)."""
    return np.array(
        [
            ((h + math.pi) % TAU / math.pi - 1.0, min(max(s, 0.0), 1.0), 1.0 if k else 0.0)
            for h, s, k in zip(headings, speeds, kicks)
        ],
        dtype=np.float32,
    )


# ------------------------------------------------------------------ the ball
def kick_spot(ball, aim, offset: float):
    """The point ``offset`` behind the ball on the line from ``aim`` through the ball: driving
    through it pushes or kicks the ball towards ``aim``."""
    if isinstance(ball, complex):
        to_aim = aim - ball
        return ball - offset * to_aim / max(abs(to_aim), TINY)
    return ball - offset * unit(np.asarray(aim) - ball)


def behind_ball_in_x(pos, ball: complex, margin: float):
    """Whether the ball and the opponents' goal (at +x) lie on the same side of the player, by at
    least ``margin`` in x (one point or (n,) points)."""
    return pos.real <= ball.real - margin


BEHIND = math.pi / 6
"""``approach`` runs straight at the ball from within this angle of straight behind it."""


@njit(cache=True)
def _approach(pos, ball, aim, radius, cos_behind):
    d = (aim - ball) / max(abs(aim - ball), 1e-12)
    out = np.empty_like(pos)
    for i in range(pos.shape[0]):
        to_ball = ball - pos[i]
        if (to_ball * d.conjugate()).real >= cos_behind * abs(to_ball):
            out[i] = ball  # behind the ball: run straight through it
            continue
        rel = (pos[i] - ball) * d.conjugate()  # the player seen from the ball, aim along +x
        if rel.real > -radius:  # the ball is in the way: go beside it on the player's side
            side = 1j if rel.imag >= 0 else -1j
            out[i] = ball + (side * 2.5 * radius - radius) * d
        else:
            out[i] = ball - 2.0 * radius * d
    return out


def approach(pos, ball, aim, radius: float):
    """(n,) waypoints for reaching the ball from behind, to send it towards ``aim``.

    Behind the ball (within 30 degrees): the ball itself. Otherwise the kick spot 2 radii behind,
    or, when the ball is in the way, a point beside the ball on the player's side, so it curls
    round the ball instead of pushing it backwards.
    """
    if not np.iscomplexobj(pos):
        return coordinates(approach(points(pos), complex(*ball), complex(*aim), radius))
    return _approach(pos, complex(ball), complex(aim), radius, math.cos(BEHIND))


def curl_behind(
    pos: complex, ball: complex, aim: complex, offset: float, around: float, swing: float
) -> complex:
    """Where a player goes to get behind the ball and send it towards ``aim``.

    Within ``swing`` (radians) of straight behind the ball, seen from the ball: the spot
    ``offset`` behind it. Further round: the point of the circle of radius ``around`` that is
    ``swing`` closer to straight behind, so the player circles the ball instead of running into it.
    """
    back = ball - aim
    back /= max(abs(back), TINY)
    rel = angle((pos - ball) * back.conjugate())  # 0: straight behind the ball
    if abs(rel) <= swing:
        return ball + offset * back
    return ball + around * back * direction(rel - swing if rel > 0 else rel + swing)


def goalie_spot(ball: complex, config: FieldConfig, depth: float) -> complex:
    """The goalie's spot ``depth`` in front of its own goal line; its y follows the ball's bearing
    seen from the goal centre, across the mouth (the mouth's half-width times its sine)."""
    to_ball = ball + config.half_length
    return complex(
        depth - config.half_length, config.goal_half_width * to_ball.imag / max(abs(to_ball), TINY)
    )


def attraction(pos: complex, target: complex, zero_within: float, full_beyond: float) -> complex:
    """The vector towards ``target``: length 0 within ``zero_within``, rising linearly to 1 at
    ``full_beyond`` and 1 beyond."""
    v = target - pos
    d = abs(v)
    if d <= zero_within:
        return 0j
    return min((d - zero_within) / (full_beyond - zero_within), 1.0) / d * v


class BallWatch:
    """The ball's velocity from its last two sightings, to predict where it will be."""

    def __init__(self, config: FieldConfig):
        self.dt = config.dt
        self.max_step = 2 * config.kick_speed * config.dt  # a longer jump is a ball put back
        self.last: complex | None = None
        self.velocity = 0j

    def update(self, ball: complex, just_scored: bool) -> complex:
        """Note this step's ball; returns its velocity."""
        if self.last is None or just_scored or abs(ball - self.last) > self.max_step:
            self.velocity = 0j
        else:
            self.velocity = (ball - self.last) / self.dt
        self.last = ball
        return self.velocity

    def predict(self, ahead: float) -> complex:
        """Where the ball will be ``ahead`` seconds from now, rolling straight on."""
        return self.last + self.velocity * ahead


# ------------------------------------------------------------------ robots in the way
@njit(cache=True)
def _free_direction(pos, target, robots, R, cover, touching, reach):
    n, m = pos.shape[0], robots.shape[0]
    out = np.empty(n)
    centre = np.empty(m)
    half = np.empty(m)
    for i in range(n):
        ahead = target - pos[i]
        towards = math.atan2(ahead.imag, ahead.real)
        ahead /= max(abs(ahead), 1e-12)
        k = 0
        for j in range(m):
            v = (robots[j] - pos[i]) * ahead.conjugate()  # the target along +x
            d = abs(v)
            gap = d - R
            if gap > 0 and (gap <= touching or (gap < reach and v.real > 0)):
                centre[k] = math.atan2(v.imag, v.real)
                half[k] = math.asin(min(cover / max(d, R), 1.0))
                k += 1
        best = 0.0
        best_cost = math.inf
        for c in range(2 * k + 1):  # straight at the target, then each sector's two edges
            if c == 0:
                cand = 0.0
            elif c <= k:
                cand = centre[c - 1] - half[c - 1]
            else:
                cand = centre[c - 1 - k] + half[c - 1 - k]
            if abs(cand) >= best_cost:
                continue
            free = True
            for j in range(k):
                if abs((cand - centre[j] + math.pi) % (2 * math.pi) - math.pi) < half[j] - 1e-9:
                    free = False
                    break
            if free:
                best, best_cost = cand, abs(cand)
        out[i] = towards + best
    return out


def free_direction(pos, target: complex, robots, config: FieldConfig, reach: float) -> np.ndarray:
    """(n,) headings: for each player the direction nearest the one towards ``target`` in which a
    ball it sends off hits no robot (a robot covers ``FieldConfig.touching`` round its centre:
    its radius where the ball is a point to robots).

    The robots that count are those touching the player and those within ``reach`` and ahead,
    towards the target. With every direction blocked, the target's own direction.
    """
    R = config.robot_radius
    return _free_direction(pos, complex(target), robots, R, config.touching, R + config.kick_zone, reach)


@njit(cache=True)
def _steer_clear(pos, headings, robots, R, reach, limit):
    out = headings.copy()
    for i in range(pos.shape[0]):
        path = complex(math.cos(headings[i]), -math.sin(headings[i]))
        nearest = math.inf
        for j in range(robots.shape[0]):
            v = (robots[j] - pos[i]) * path  # the path along +x
            d = abs(v)
            if d <= R or d >= nearest or d - R >= min(reach, limit[i]):
                continue
            rel = math.atan2(v.imag, v.real)
            clear = math.asin(min(2 * R / d, 1.0))
            if abs(rel) < clear:  # the path would touch it: turn to the nearer tangent
                nearest = d
                out[i] = headings[i] + (rel - clear if rel > 0 else rel + clear)
    return out


def steer_clear(pos, headings, robots, config: FieldConfig, reach: float, limit) -> np.ndarray:
    """(n,) headings turned just clear of the nearest robot in the way.

    A robot is in the way when its rim is within ``reach`` and nearer than ``limit`` (n,), and the
    player's path along its heading would touch it.
    """
    return _steer_clear(pos, headings, robots, config.robot_radius, reach, limit)


@njit(cache=True)
def _slide(pos, headings, robots, R, gap):
    out = headings.copy()
    for i in range(pos.shape[0]):
        u = complex(math.cos(headings[i]), math.sin(headings[i]))
        for j in range(robots.shape[0]):
            v = robots[j] - pos[i]
            d = abs(v)
            if R < d < 2 * R + gap:
                normal = v / d
                into = (u * normal.conjugate()).real
                if into > 0:
                    u -= into * normal
        if abs(u) > 1e-9:
            out[i] = math.atan2(u.imag, u.real)
    return out


def slide(pos, headings, robots, config: FieldConfig) -> np.ndarray:
    """(n,) headings with the part that points into a touching robot taken out, so a player
    slides along it. SoccerBots cancels a whole move that would end within two radii of another
    robot; a robot counts as touching within one step's travel of that. Headings pointing
    straight into robots are kept."""
    return _slide(pos, headings, robots, config.robot_radius, config.max_speed * config.dt)


@njit(cache=True)
def _back_away(pos, robots, R, gaps):
    n = pos.shape[0]
    crowded = np.zeros(n, dtype=np.bool_)
    away = np.zeros(n)
    for i in range(n):
        nearest = math.inf
        for j in range(robots.shape[0]):
            v = pos[i] - robots[j]
            d = abs(v)
            if R < d < nearest and d - R < gaps[j]:
                nearest = d
                crowded[i] = True
                away[i] = math.atan2(v.imag, v.real)
    return crowded, away


def back_away(pos, robots, config: FieldConfig, gaps) -> tuple[np.ndarray, np.ndarray]:
    """(n,) bool and (n,) headings: the players with a robot whose rim is closer than its entry in
    ``gaps`` (m,), and for each the heading straight away from the nearest such robot."""
    return _back_away(pos, robots, config.robot_radius, gaps)


# ------------------------------------------------------------------ potential fields
@njit(cache=True)
def inverse_square(pos, sources, gains, radius):
    """(n,) forces on the players from (m,) sources, each ``gains[i, j]`` / d^2 away from the
    source (a negative gain attracts), d measured to ``radius`` from its centre."""
    out = np.zeros_like(pos)
    for i in range(pos.shape[0]):
        for j in range(sources.shape[0]):
            v = pos[i] - sources[j]
            d = abs(v)
            if d > 1e-9 and gains[i, j] != 0.0:
                r = max(d - radius, 1e-3)
                out[i] += gains[i, j] / (d * r * r) * v
    return out


@njit(cache=True)
def _wall_forces(pos, half_length, half_width, gain):
    out = np.empty_like(pos)
    for i in range(pos.shape[0]):
        x, y = pos[i].real, pos[i].imag
        fx = 1.0 / max(x + half_length, 1e-3) ** 2 - 1.0 / max(half_length - x, 1e-3) ** 2
        fy = 1.0 / max(y + half_width, 1e-3) ** 2 - 1.0 / max(half_width - y, 1e-3) ** 2
        out[i] = gain * complex(fx, fy)
    return out


def wall_forces(pos, config: FieldConfig, gain: float) -> np.ndarray:
    """(n,) forces pushing the players off the four walls, ``gain`` / r^2 from each."""
    return _wall_forces(pos, config.half_length, config.half_width, gain)
