"""Skills the scripted teams and the market share, in a team's own frame: own goal at -x,
opponents' goal at +x. Each skill is compiled once, here, and the same compiled skill is called by
every team's Python, every team's kernel and the market's plays.

Points and vectors are complex numbers x + iy; ``points`` turns an (n, 2) array of the view into
(n,) points. Two kinds of skill:

- point skills take one player's point (kick spot, curling behind the ball, the goalie spot,
  attractions, "behind the ball" tests);
- team skills take the (n,) points of all players and the (m,) points of the robots around them
  and work on the (n, m) pairs (free directions, steering clear, sliding, backing away,
  inverse-square fields, wall forces).

They are compiled because a team's decision has a budget of a few tens of microseconds, and numpy
costs about a microsecond per operation on arrays this small, whatever their size.

Distances to the ball and to points are centre to centre; a distance to a robot is to the nearest
point of its rim, as a SoccerBots robot senses it. Headings are radians, 0 towards the opponents'
goal. A robot list may include the players themselves: a robot at a player's own place is skipped.
With ``NUMBA_DISABLE_JIT=1`` every skill runs as the Python it is written in.
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.geometry import TAU, angle, direction, heading_command, wrap
from soccer_env.jit import njit

TINY = 1e-12
BEHIND = math.pi / 6
"""``approach`` runs straight at the ball from within this angle of straight behind it."""


# ------------------------------------------------------------------ points and commands
def points(xy) -> np.ndarray:
    """(..., 2) coordinates as (...,) complex points."""
    return np.ascontiguousarray(xy, dtype=np.float64).view(np.complex128)[..., 0]


def coordinates(z) -> np.ndarray:
    """(...,) complex points as (..., 2) coordinates."""
    z = np.asarray(z)
    return np.stack([z.real, z.imag], axis=-1)


@njit
def to_points(xy, sx):
    """(n, 2) coordinates as (n,) complex points, x multiplied by ``sx`` (-1: mirrored)."""
    out = np.empty(xy.shape[0], dtype=np.complex128)
    for i in range(xy.shape[0]):
        out[i] = complex(sx * xy[i, 0], xy[i, 1])
    return out


@njit
def motor_row(out, i, heading, speed, kick):
    """Player ``i``'s motor command (base.py's layout) from a heading (rad, own frame)."""
    out[i, 0] = heading_command(heading)
    out[i, 1] = min(max(speed, 0.0), 1.0)
    out[i, 2] = 1.0 if kick else 0.0


def commands(headings, speeds, kicks) -> np.ndarray:
    """(n, 3) motor commands from per-player sequences of headings, speeds and kicks."""
    out = np.empty((len(headings), 3), dtype=np.float32)
    for i, (h, s, k) in enumerate(zip(headings, speeds, kicks)):
        motor_row(out, i, h, s, k)
    return out


# ------------------------------------------------------------------ point skills
@njit
def off_angle(v, w):
    """Unsigned angle between vectors ``v`` and ``w``, in [0, pi]."""
    return abs(angle(v * w.conjugate()))


@njit
def clip_length(v, limit):
    """A vector shortened to at most ``limit``."""
    length = abs(v)
    return v * (limit / length) if length > limit else v


@njit
def inside(p, half_length, half_width, margin):
    """A point moved into the playing area, at least ``margin`` from the walls."""
    x = min(max(p.real, margin - half_length), half_length - margin)
    y = min(max(p.imag, margin - half_width), half_width - margin)
    return complex(x, y)


@njit
def kick_spot(ball, aim, offset):
    """The point ``offset`` behind the ball on the line from ``aim`` through the ball: driving
    through it pushes or kicks the ball towards ``aim``."""
    to_aim = aim - ball
    return ball - offset * to_aim / max(abs(to_aim), TINY)


@njit
def behind_ball_in_x(pos, ball, margin):
    """Whether the ball and the opponents' goal (at +x) lie on the same side of the player, by at
    least ``margin`` in x."""
    return pos.real <= ball.real - margin


@njit
def curl_behind(pos, ball, aim, offset, around, swing):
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


@njit
def goalie_spot(ball, half_length, goal_half_width, depth):
    """The goalie's spot ``depth`` in front of its own goal line; its y follows the ball's bearing
    seen from the goal centre, across the mouth (the mouth's half-width times its sine)."""
    to_ball = ball + half_length
    return complex(depth - half_length, goal_half_width * to_ball.imag / max(abs(to_ball), TINY))


@njit
def attraction(pos, target, zero_within, full_beyond):
    """The vector towards ``target``: length 0 within ``zero_within``, rising linearly to 1 at
    ``full_beyond`` and 1 beyond."""
    v = target - pos
    d = abs(v)
    if d <= zero_within:
        return 0j
    return min((d - zero_within) / (full_beyond - zero_within), 1.0) / d * v


@njit
def toward(v):
    """Clay's LinearAttraction with zero zones: length 1 along ``v`` whatever its length."""
    d = abs(v)
    return v / d if d > 0.0 else 0j


# ------------------------------------------------------------------ the classic teams' tests
@njit
def rim_vectors(me, robots, order, skip, radius, out):
    """Into ``out``: the vectors from me to the rim point (nearest me) of each robot, taken in
    ``order`` and skipping index ``skip`` (-1: none), as the original teams sense them; returns the
    count."""
    k = 0
    for j in order:
        if j != skip:
            d = robots[j] - me
            out[k] = d * (1 - radius / abs(d))
            k += 1
    return k


@njit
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


@njit
def closest_to(me, mates, count, x, margin):
    """Whether no teammate's rim point (nearest me) is nearer ``x`` than my centre by more than
    ``margin``: several players, or all of them when they see no teammates, can be "closest"."""
    mine = abs(me - x) - margin
    for j in range(count):
        if abs(mates[j] - x) < mine:
            return False
    return True


@njit
def nearest(me, pts, count):
    """Index of the point nearest me (the first of equals), -1 for none."""
    best, best_d = -1, math.inf
    for j in range(count):
        if abs(pts[j] - me) < best_d:
            best, best_d = j, abs(pts[j] - me)
    return best


@njit
def between_posts(bearing, top, bottom):
    """Whether ``bearing`` lies inside the angle between the two post bearings (the originals'
    "0 between the wrapped differences", ends included)."""
    a, b = wrap(top - bearing), wrap(bottom - bearing)
    return min(a, b) <= 0.0 <= max(a, b)


# ------------------------------------------------------------------ DTeam's moves
# DTeam and JunTeamHeteroG (whose playing strategy is DTeam's) share them. The original compares
# raw angles, some in (-pi, pi] and some in [0, 2pi), so they take absolute-frame vectors.
LINED_UP = math.pi / 10
"""drive_ball charges when the ball's and the goal's bearings differ by less than this (raw)."""
FACING = math.pi / 8
"""... and shoots when its heading in [0, 2pi) and the goal's bearing differ by less (raw)."""


@njit
def clip_rad(a):
    """An angle into [0, 2pi), as the original's Vec2 stores a set or flipped angle."""
    return a % TAU


@njit
def get_behind(p, a, g, beside):
    """The move to the point ``beside`` from ``p`` on the far side from the goal, turned by +-90
    degrees when I am on the goal's side of ``p``; ``a`` is the original's angle of ``p``. The side
    comes from a raw, unwrapped angle difference, which differs at each end."""
    d = p - g
    # p exactly on the goal centre: the original's zero vector keeps the goal's angle, flipped
    back = d / abs(d) if d != 0 else -g / abs(g)
    delta = abs(a - clip_rad(angle(back)))
    if math.cos(delta) > 0:
        back *= 1j if math.sin(delta) > 0 else -1j
    return p + beside * back


@njit
def avoid_collision(move, mate, opp, too_close):
    """Away from the closest teammate within ``too_close`` of its rim, else the closest such
    opponent (``mate``, ``opp``: the sensed rim vectors)."""
    for v in (mate, opp):
        if abs(v) < too_close:
            if v == 0:  # no robots seen: the original's Vec2 arithmetic turns the move north or
                s = math.sin(angle(move))  # south by the sign of its y, rebuilt from its angle
                return complex(0.0, math.copysign(1.0, s)) if s != 0 else move
            return -v
    return move


@njit
def drive_ball(b, g, rotation, mate, opp, beside, too_close, charge_bearing, shot_range):
    """Heading and shot flag: charge the goal when lined up (raw angle tests: the bearings of the
    ball ``b`` and the goal ``g`` within LINED_UP, the ball's bearing below ``charge_bearing``),
    shooting when the heading ``rotation`` (in [0, 2pi)) is within FACING of the goal's bearing
    within ``shot_range`` of it; else get behind the ball and avoid collisions."""
    tb, tg = angle(b), angle(g)
    if abs(tb - tg) < LINED_UP and tb < charge_bearing:
        return tg, abs(rotation - tg) < FACING and abs(g) < shot_range
    return angle(avoid_collision(get_behind(b, tb, g, beside), mate, opp, too_close)), False


# ------------------------------------------------------------------ Clay's motor schemas
# SchemaDemo and SchemaNewHetero build their assemblages from the same Clay nodes.
INFINITE = 1e14
"""Clay's repulsion inside the safety zone: it drowns every other schema."""


@njit
def avoid_robots(pos, robots, radius, safety, sphere):
    """(n,) Clay's AvoidArray for each player on the robots (m,) round it (their rims, as sensed;
    a robot at the player's own place is skipped): a vector away from each, INFINITE inside
    ``safety``, (sphere - r)/(sphere - safety) up to ``sphere``; a sum longer than 1 is cut to the
    largest single contribution (the original's normalisation)."""
    n = pos.shape[0]
    out = np.zeros_like(pos)
    for i in range(n):
        total = 0j
        biggest = 0.0
        for j in range(robots.shape[0]):
            v = pos[i] - robots[j]
            d = abs(v)
            if d == 0.0:
                continue
            r = d - radius
            if r < safety:
                size = INFINITE
            elif r < sphere:
                size = (sphere - r) / (sphere - safety)
            else:
                continue
            total += size / d * v
            biggest = max(biggest, size)
        length = abs(total)
        out[i] = total * (biggest / length) if length > 1.0 else total
    return out


@njit
def swirl(to_ball, to_reference, sphere):
    """Clay's Swirl round the ball with safety 0: perpendicular to the ball's direction, turned to
    the side of ``to_reference`` (zero when that is more than 90 degrees off the ball's), of length
    (sphere - d)/sphere at ball distance d."""
    d = abs(to_ball)
    if d >= sphere:
        return 0j
    delta = angle(to_reference) - angle(to_ball)
    if delta > math.pi:
        delta -= TAU
    elif delta < -math.pi:
        delta += TAU
    if abs(delta) >= math.pi / 2:
        return 0j
    turn = 1j if delta >= 0 else -1j
    return (sphere - d) / sphere * turn * to_ball / d


# ------------------------------------------------------------------ the originals' vectors
@njit
def set_length(v, r):
    """TeamBots' ``Vec2.setr``: ``v`` made ``r`` long (negative: reversed) along its angle, x and
    y rebuilt from the polar form. A vector along an axis so keeps a rounding error off it (R
    along pi has y = R sin(pi) = 7e-18), whose sign some originals' tests then read."""
    t = angle(v)
    return complex(r * math.cos(t), r * math.sin(t))


@njit
def set_angle(v, t):
    """TeamBots' ``Vec2.sett``: ``v``'s length along the angle ``t``, taken into [0, 2pi] first
    and x and y rebuilt from it (``Vec2.rotate`` by a is ``set_angle(v, angle(v) + a)``)."""
    while t > TAU:
        t -= TAU
    while t < 0:
        t += TAU
    r = abs(v)
    return complex(r * math.cos(t), r * math.sin(t))


# ------------------------------------------------------------------ team skills
@njit
def approach(pos, ball, aim, radius):
    """(n,) waypoints for reaching the ball from behind, to send it towards ``aim``.

    Behind the ball (within ``BEHIND``): the ball itself. Otherwise the kick spot 2 radii behind,
    or, when the ball is in the way, a point beside the ball on the player's side, so it curls
    round the ball instead of pushing it backwards.
    """
    d = (aim - ball) / max(abs(aim - ball), TINY)
    cos_behind = math.cos(BEHIND)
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


@njit
def free_direction(pos, target, robots, radius, cover, touching, reach):
    """(n,) headings: for each player the direction nearest the one towards ``target`` in which a
    ball it sends off hits no robot (a robot covers ``cover`` round its centre: its radius, where
    the ball is a point to robots).

    The robots that count are those whose rim is within ``touching`` of the player and those
    within ``reach`` and ahead, towards the target. With every direction blocked, the target's
    own direction.
    """
    n, m = pos.shape[0], robots.shape[0]
    out = np.empty(n)
    centre = np.empty(m)
    half = np.empty(m)
    for i in range(n):
        ahead = target - pos[i]
        towards = angle(ahead)
        ahead /= max(abs(ahead), TINY)
        k = 0
        for j in range(m):
            v = (robots[j] - pos[i]) * ahead.conjugate()  # the target along +x
            d = abs(v)
            gap = d - radius
            if gap > 0 and (gap <= touching or (gap < reach and v.real > 0)):
                centre[k] = angle(v)
                half[k] = math.asin(min(cover / max(d, radius), 1.0))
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
                if abs(wrap(cand - centre[j])) < half[j] - 1e-9:
                    free = False
                    break
            if free:
                best, best_cost = cand, abs(cand)
        out[i] = towards + best
    return out


@njit
def steer_clear(pos, headings, robots, radius, reach, limit):
    """(n,) headings turned just clear of the nearest robot in the way.

    A robot is in the way when its rim is within ``reach`` and nearer than ``limit`` (n,), and the
    player's path along its heading would touch it.
    """
    out = headings.copy()
    for i in range(pos.shape[0]):
        path = direction(headings[i]).conjugate()
        nearest_d = math.inf
        for j in range(robots.shape[0]):
            v = (robots[j] - pos[i]) * path  # the path along +x
            d = abs(v)
            if d <= radius or d >= nearest_d or d - radius >= min(reach, limit[i]):
                continue
            rel = angle(v)
            clear = math.asin(min(2 * radius / d, 1.0))
            if abs(rel) < clear:  # the path would touch it: turn to the nearer tangent
                nearest_d = d
                out[i] = headings[i] + (rel - clear if rel > 0 else rel + clear)
    return out


@njit
def slide(pos, headings, robots, radius, gap):
    """(n,) headings with the part that points into a touching robot taken out, so a player
    slides along it. SoccerBots cancels a whole move that would end within two radii of another
    robot; a robot counts as touching within ``gap`` (a step's travel) of that. Headings pointing
    straight into robots are kept."""
    out = headings.copy()
    for i in range(pos.shape[0]):
        u = direction(headings[i])
        for j in range(robots.shape[0]):
            v = robots[j] - pos[i]
            d = abs(v)
            if radius < d < 2 * radius + gap:
                normal = v / d
                into = (u * normal.conjugate()).real
                if into > 0:
                    u -= into * normal
        if abs(u) > 1e-9:
            out[i] = angle(u)
    return out


@njit
def back_away(pos, robots, radius, gaps):
    """(n,) bool and (n,) headings: the players with a robot whose rim is closer than its entry in
    ``gaps`` (m,), and for each the heading straight away from the nearest such robot."""
    n = pos.shape[0]
    crowded = np.zeros(n, dtype=np.bool_)
    away = np.zeros(n)
    for i in range(n):
        nearest_d = math.inf
        for j in range(robots.shape[0]):
            v = pos[i] - robots[j]
            d = abs(v)
            if radius < d < nearest_d and d - radius < gaps[j]:
                nearest_d = d
                crowded[i] = True
                away[i] = angle(v)
    return crowded, away


@njit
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


@njit
def wall_forces(pos, half_length, half_width, gain):
    """(n,) forces pushing the players off the four walls, ``gain`` / r^2 from each."""
    out = np.empty_like(pos)
    for i in range(pos.shape[0]):
        x, y = pos[i].real, pos[i].imag
        fx = 1.0 / max(x + half_length, 1e-3) ** 2 - 1.0 / max(half_length - x, 1e-3) ** 2
        fy = 1.0 / max(y + half_width, 1e-3) ** 2 - 1.0 / max(half_width - y, 1e-3) ** 2
        out[i] = gain * complex(fx, fy)
    return out


__all__ = [
    "BEHIND",
    "FACING",
    "INFINITE",
    "LINED_UP",
    "TAU",
    "angle",
    "approach",
    "attraction",
    "avoid_collision",
    "avoid_robots",
    "back_away",
    "behind_ball_in_x",
    "between_posts",
    "clip_length",
    "clip_rad",
    "closest_to",
    "commands",
    "coordinates",
    "curl_behind",
    "direction",
    "drive_ball",
    "free_direction",
    "get_behind",
    "goalie_spot",
    "inside",
    "inverse_square",
    "kick_spot",
    "motor_row",
    "nearest",
    "off_angle",
    "points",
    "rim_points",
    "rim_vectors",
    "set_angle",
    "set_length",
    "slide",
    "steer_clear",
    "swirl",
    "to_points",
    "toward",
    "wall_forces",
    "wrap",
]
