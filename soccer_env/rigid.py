"""A rigid-body field in pymunk: ``FieldConfig(physics="rigid")``.

For users who want momentum and restitution rather than SoccerBots' kinematic rules
(soccer_env/rules.py, the default). The ball is a disc of ``ball_radius`` with mass, robots are
heavy velocity-driven discs, walls and the shallow nets are thick static boxes, and each corner
arc is ``corner_segments`` chords. The restart rules (goal, shot clock, stall average) and the
kick-off placement are the field's own (field.py), the same as under SoccerBots' rules.

One step of 50 ms:
1. a ball that a placement left inside a robot (a restart puts it on the centre spot, whoever
   stands there) goes to the nearest free spot (``free_spot``);
2. each robot's heading slews towards its command by at most ``max_turn_rate * dt``;
3. robots that asked to kick and can kick send the ball off at ``kick_speed``, turned
   counter-clockwise by ``U * kick_noise``; the last in update order wins;
4. each robot's velocity is set to its commanded speed along its heading, less the part that would
   take it into another robot, a wall, or a ball that has no room to give way (``drive``): robots
   never shove each other (pymunk does not collide them) and never drive into a wall;
5. pymunk integrates ``substeps`` sub-steps; after each the ball is kept out of robots and walls
   (``unsink``: pymunk has no continuous collision detection), rolling friction slows it, and a
   goal counts the moment its centre is past a goal line inside the mouth;
6. the rules: kick-off after a goal, the shot clock, the stall average of the ball's movement
   (here every movement counts: contact and the ball's own roll are one in a dynamics engine).

Invariants (docs/env.md, benchmarks/soak.py): the ball stays inside the field's outline
(``outline``) and no robot reaches more than 5 mm into a wall, another robot or the ball.
"""

from __future__ import annotations

import math

import numpy as np
import pymunk

from soccer_env.field import EAST, WEST, Commands, Field, Robots, StepEvents
from soccer_env.geometry import wrap
from soccer_env.jit import njit


def outline(config) -> np.ndarray:
    """(k, 2) corners of the region the rigid field's walls leave free, counter-clockwise: the
    playing area with each corner cut by ``corner_segments`` chords of its arc, and the two nets
    behind the goal mouths. Everything on the field stays inside it by its radius."""
    c = config
    L, g, d = c.half_length, c.goal_half_width, c.goal_depth
    arc = _corner_arc(c)
    east_net = [(L, -g), (L + d, -g), (L + d, g), (L, g)]
    ne, nw = arc, [(-x, y) for x, y in reversed(arc)]
    sw, se = [(-x, -y) for x, y in arc], [(x, -y) for x, y in reversed(arc)]
    west_net = [(-x, -y) for x, y in east_net]
    return np.array(east_net + ne + nw + west_net + sw + se, dtype=np.float64)


def _corner_arc(c) -> list[tuple[float, float]]:
    """The north-east corner's arc as ``corner_segments + 1`` points, from the end wall (x = L) to
    the side wall (y = W); the other three corners are its mirror images."""
    L, W = c.half_length, c.half_width
    cx, cy = c.corner_centre
    r = c.corner_radius  # FieldConfig checks that the circle cuts both walls
    a0 = math.atan2(-math.sqrt(r * r - (L - cx) ** 2), L - cx)
    a1 = math.atan2(W - cy, -math.sqrt(r * r - (W - cy) ** 2))
    return [(cx + r * math.cos(a), cy + r * math.sin(a)) for a in np.linspace(a0, a1, c.corner_segments + 1)]


def penetration(corners: np.ndarray, centres: np.ndarray, radius: float) -> np.ndarray:
    """How far each disc of ``radius`` at ``centres`` (n, 2) reaches past the outline ``corners``
    (``outline``): negative while it is clear of every wall, its radius plus its distance
    outside when its centre has left the field."""
    a, b = corners, np.roll(corners, -1, axis=0)
    ab = b - a
    ap = centres[:, None, :] - a[None]
    t = np.clip((ap * ab).sum(-1) / (ab * ab).sum(-1), 0.0, 1.0)
    dist = np.linalg.norm(ap - t[..., None] * ab[None], axis=-1).min(axis=1)
    x, y = centres[:, :1], centres[:, 1:]
    crosses = (a[None, :, 1] > y) != (b[None, :, 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        at = a[None, :, 0] + (y - a[None, :, 1]) * ab[None, :, 0] / ab[None, :, 1]
    inside = (crosses & (x < at)).sum(axis=1) % 2 == 1
    return radius - np.where(inside, dist, -dist)


@njit
def _segment_normal(px, py, walls, k):
    """Unit vector from (px, py) to the nearest point of wall segment ``k``, and the distance."""
    ax, ay, ex, ey = walls[k, 0], walls[k, 1], walls[k, 2] - walls[k, 0], walls[k, 3] - walls[k, 1]
    t = min(max(((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey), 0.0), 1.0)
    nx, ny = ax + t * ex - px, ay + t * ey - py
    dist = math.hypot(nx, ny)
    return nx / dist, ny / dist, dist


@njit
def _feasible(wx, wy, nrm, gaps, m):
    """The ball's move (wx, wy) crosses none of the first ``m`` tangents (normal, gap)."""
    for k in range(m):
        if wx * nrm[k, 0] + wy * nrm[k, 1] > gaps[k] + 1e-12:
            return False
    return True


@njit
def ball_room(ball, ux, uy, pos, skip, walls, radius, ball_radius, reach, with_robots):
    """How far along the unit vector (ux, uy) the ball can go in one step: its move is at most
    ``reach`` (a pusher's step) and may not cross the tangent of any wall, or of any robot but
    ``skip``, that it could reach, so a ball held by a wall slides along it or stays put. This is
    a small linear programme; its optimum lies at one of the candidates tried here."""
    m_max = walls.shape[0] + pos.shape[0]
    nrm = np.empty((m_max, 2))
    gaps = np.empty(m_max)
    m = 0
    for k in range(walls.shape[0]):
        nx, ny, dist = _segment_normal(ball[0], ball[1], walls, k)
        if dist - ball_radius < reach:
            nrm[m, 0], nrm[m, 1], gaps[m] = nx, ny, max(dist - ball_radius, 0.0)
            m += 1
    for j in range(pos.shape[0]):
        dx, dy = pos[j, 0] - ball[0], pos[j, 1] - ball[1]
        dist = math.hypot(dx, dy)
        if with_robots and j != skip and dist - radius - ball_radius < reach:
            nrm[m, 0], nrm[m, 1], gaps[m] = dx / dist, dy / dist, max(dist - radius - ball_radius, 0.0)
            m += 1
    if _feasible(reach * ux, reach * uy, nrm, gaps, m):
        return reach
    best = 0.0
    for k in range(m):  # along one tangent, to the edge of the step
        nx, ny, g = nrm[k, 0], nrm[k, 1], gaps[k]
        tx, ty = -ny, nx
        if tx * ux + ty * uy < 0.0:
            tx, ty = -tx, -ty
        s = math.sqrt(max(reach * reach - g * g, 0.0))
        wx, wy = g * nx + s * tx, g * ny + s * ty
        if _feasible(wx, wy, nrm, gaps, m):
            best = max(best, wx * ux + wy * uy)
        for q in range(k + 1, m):  # where two tangents meet
            det = nx * nrm[q, 1] - ny * nrm[q, 0]
            if abs(det) > 1e-9:
                wx = (g * nrm[q, 1] - ny * gaps[q]) / det
                wy = (nx * gaps[q] - g * nrm[q, 0]) / det
                if wx * wx + wy * wy <= reach * reach and _feasible(wx, wy, nrm, gaps, m):
                    best = max(best, wx * ux + wy * uy)
    return best


@njit
def _limits(i, pos, active, ball, walls, k, reach, normal, allowed):
    """Robot i's constraints this step (move . normal <= allowed): the robots and walls it could
    reach, and the ball, with the room the ball has to give way (``drive``); returns their count."""
    radius, ball_radius = k.robot_radius, k.ball_radius
    m = 0
    for j in range(pos.shape[0]):
        dx, dy = pos[j, 0] - pos[i, 0], pos[j, 1] - pos[i, 1]
        dist = math.hypot(dx, dy)
        gap = dist - 2.0 * radius
        if j != i and gap < 2.0 * reach:  # else too far apart to touch this step
            normal[m, 0], normal[m, 1] = dx / dist, dy / dist
            allowed[m] = 0.5 * gap if active[j] else gap
            m += 1
    for w in range(walls.shape[0]):
        ux, uy, dist = _segment_normal(pos[i, 0], pos[i, 1], walls, w)
        if dist - radius < reach:
            normal[m, 0], normal[m, 1], allowed[m] = ux, uy, dist - radius
            m += 1
    dx, dy = ball[0] - pos[i, 0], ball[1] - pos[i, 1]
    dist = math.hypot(dx, dy)
    gap = dist - radius - ball_radius
    if gap < reach:
        ux, uy = dx / dist, dy / dist
        room = ball_room(ball, ux, uy, pos, i, walls, radius, ball_radius, reach, True)
        if room < reach:
            # a room another robot limits, that robot may close on the ball too: share it
            if room < ball_room(ball, ux, uy, pos, i, walls, radius, ball_radius, reach, False):
                gap, room = 0.5 * gap, 0.5 * room
            normal[m, 0], normal[m, 1], allowed[m] = ux, uy, gap + room
            m += 1
    return m


@njit
def drive(robots, commands, ball, walls, k, vel):
    """Slew headings towards their commands (at most ``max_turn_rate * dt``), set speeds and
    velocities, then keep robots from pushing into anything that cannot give way. pymunk moves a
    body by the velocity it is given before it solves contacts, so a velocity-driven robot would
    sink into what it drives at by a sub-step's move every step (11 mm into a wall at
    equilibrium). So in a step a robot closes on another robot at most the gap between them (half
    of it if the other is active too), on a wall (``walls``: (k, 4) segments) at most the gap,
    and on the ball at most the gap plus the ball's ``ball_room`` (``_limits``): the part of its
    velocity that would go further is removed, so it slides along them as a frictionless heavy
    body would, and pushes a free ball as before. A robot found overlapping one of them backs out
    of it within the step. Writes the robots' heading and speed (m/s, along the resulting
    velocity) and ``vel`` in place."""
    pos, heading, speed, active = robots.pos, robots.heading, robots.speed, robots.active
    n, dt, slew = pos.shape[0], k.dt, k.max_turn_rate * k.dt
    reach = k.max_speed * dt
    normal = np.empty((n + walls.shape[0], 2))  # robot i's constraints: move . normal <= allowed
    allowed = np.empty(n + walls.shape[0])
    for i in range(n):
        vel[i, 0] = vel[i, 1] = speed[i] = 0.0
        if not active[i]:
            continue
        turn = min(max(wrap(commands.heading[i] - heading[i]), -slew), slew)
        heading[i] = wrap(heading[i] + turn)
        s = min(max(commands.speed[i], 0.0), 1.0) * k.max_speed
        vel[i, 0], vel[i, 1] = s * math.cos(heading[i]), s * math.sin(heading[i])
        m = _limits(i, pos, active, ball, walls, k, reach, normal, allowed)
        for _ in range(3):  # slide off each in turn: a slide off one may lead into another
            for c in range(m):
                excess = (vel[i, 0] * normal[c, 0] + vel[i, 1] * normal[c, 1]) * dt - allowed[c]
                if excess > 0.0:
                    vel[i, 0] -= excess / dt * normal[c, 0]
                    vel[i, 1] -= excess / dt * normal[c, 1]
        scale = 1.0  # wedged between obstacles the slides disagree: then slow down until all hold
        for c in range(m):
            closing = (vel[i, 0] * normal[c, 0] + vel[i, 1] * normal[c, 1]) * dt
            if closing > max(allowed[c], 0.0):
                scale = min(scale, max(allowed[c], 0.0) / closing)
        vel[i, 0] *= scale
        vel[i, 1] *= scale
        speed[i] = math.hypot(vel[i, 0], vel[i, 1])


@njit
def ball_neighbours(ball, pos, present, walls, radius, ball_radius, reach, out):
    """What the ball could touch in a step in which it and the robots each move at most
    ``reach``: writes the indices of those robots to ``out`` and returns their count, and whether
    any wall is within reach."""
    count = 0
    for j in range(pos.shape[0]):
        near = math.hypot(ball[0] - pos[j, 0], ball[1] - pos[j, 1]) < radius + ball_radius + 2 * reach
        if present[j] and near:
            out[count] = j
            count += 1
    for k in range(walls.shape[0]):
        if _segment_normal(ball[0], ball[1], walls, k)[2] < ball_radius + reach:
            return count, True
    return count, False


@njit
def _out_of_walls(p, walls, radius):
    """Move the disc at ``p`` out of every wall it overlaps; returns whether it moved."""
    moved = False
    for k in range(walls.shape[0]):
        nx, ny, dist = _segment_normal(p[0], p[1], walls, k)
        if dist < radius:
            p[0] -= (radius - dist) * nx
            p[1] -= (radius - dist) * ny
            moved = True
    return moved


@njit
def _apart(p, q, dist_min):
    """Move the disc at ``p`` away from ``q`` to ``dist_min`` if it is closer; returns whether it moved."""
    dx, dy = p[0] - q[0], p[1] - q[1]
    dist = math.hypot(dx, dy)
    if dist >= dist_min or dist == 0.0:
        return False
    p[0] += (dist_min - dist) * dx / dist
    p[1] += (dist_min - dist) * dy / dist
    return True


@njit
def _entering(px, py, dx, dy, cx, cy, r):
    """Fraction of the move (dx, dy) from (px, py) at which a point enters the circle (c, r), or 2.0
    if it does not enter it within the move (a point already inside is left to ``_apart``)."""
    fx, fy = px - cx, py - cy
    a = dx * dx + dy * dy
    b = fx * dx + fy * dy
    c = fx * fx + fy * fy - r * r
    disc = b * b - a * c
    if c < -1e-9 * r * r or b >= 0.0 or disc < 0.0 or a == 0.0:  # inside (beyond rounding), or leaving
        return 2.0
    t = max((-b - math.sqrt(disc)) / a, 0.0)
    return t if t <= 1.0 else 2.0


@njit
def first_contact(p0, p1, starts, ends, walls, radius, ball_radius):
    """Where the ball's straight move in a sub-step from ``p0`` to ``p1`` first touches a robot,
    the robots moving from ``starts`` to ``ends`` ((k, 2) centres), or a wall (``walls``, the
    outline's counter-clockwise segments, the field on their left): the fraction of the move, and
    the robot touched (-1 for a wall, or for nothing when the fraction is 1.0). The test a
    continuous collision detection makes, in each robot's moving frame."""
    dx, dy = p1[0] - p0[0], p1[1] - p0[1]
    t, hit = 1.0, -1
    for j in range(starts.shape[0]):
        rx, ry = p0[0] - starts[j, 0], p0[1] - starts[j, 1]  # the ball seen from robot j
        tj = _entering(
            rx,
            ry,
            dx - (ends[j, 0] - starts[j, 0]),
            dy - (ends[j, 1] - starts[j, 1]),
            0.0,
            0.0,
            radius + ball_radius,
        )
        if tj < t:
            t, hit = tj, j
    for k in range(walls.shape[0]):
        ax, ay, ex, ey = walls[k, 0], walls[k, 1], walls[k, 2] - walls[k, 0], walls[k, 3] - walls[k, 1]
        length = math.hypot(ex, ey)
        nx, ny = -ey / length, ex / length  # into the field
        s0 = (p0[0] - ax) * nx + (p0[1] - ay) * ny
        rate = dx * nx + dy * ny
        tk = 2.0
        if s0 >= ball_radius - 1e-9 and rate < 0.0:
            th = max(s0 - ball_radius, 0.0) / -rate
            along = ((p0[0] + th * dx - ax) * ex + (p0[1] + th * dy - ay) * ey) / length
            if th <= 1.0 and 0.0 <= along <= length:
                tk = th
        tk = min(tk, _entering(p0[0], p0[1], dx, dy, ax, ay, ball_radius))  # the segment's first corner
        if tk < t:
            t, hit = tk, -1
    return t, hit


@njit
def _clear(x, y, robots, walls, radius, ball_radius):
    """A ball centred at (x, y) overlaps none of the ``robots`` and no wall."""
    for j in range(robots.shape[0]):
        if math.hypot(x - robots[j, 0], y - robots[j, 1]) < radius + ball_radius - 1e-9:
            return False
    for k in range(walls.shape[0]):
        if _segment_normal(x, y, walls, k)[2] < ball_radius - 1e-9:
            return False
    return True


@njit
def _try(x, y, ball, best, robots, walls, radius, ball_radius):
    """The better of ``best`` (distance, x, y) and the candidate (x, y), if it is clear."""
    d = math.hypot(x - ball[0], y - ball[1])
    if d < best[0] and _clear(x, y, robots, walls, radius, ball_radius):
        best[0], best[1], best[2] = d, x, y


@njit
def _offset_walls(ball, walls, ball_radius, near):
    """(m, 4) a point and a unit direction of each wall within ``near`` of the ball, moved
    ``ball_radius`` into the field: the lines the ball's centre may not cross."""
    lines = np.empty((walls.shape[0], 4))
    m = 0
    for w in range(walls.shape[0]):
        if _segment_normal(ball[0], ball[1], walls, w)[2] < near:
            ex, ey = walls[w, 2] - walls[w, 0], walls[w, 3] - walls[w, 1]
            length = math.hypot(ex, ey)
            ex, ey = ex / length, ey / length
            lines[m] = walls[w, 0] - ball_radius * ey, walls[w, 1] + ball_radius * ex, ex, ey
            m += 1
    return lines[:m]


@njit
def free_spot(ball, robots, walls, radius, ball_radius, near, limit):
    """Move ``ball`` to the nearest point clear of the ``robots`` ((k, 2) centres) and the walls,
    if it overlaps one and there is such a point within ``limit``; returns whether it is clear.
    Its centre must keep ``radius + ball_radius`` from each robot's centre (circles) and
    ``ball_radius`` from each wall within ``near`` of it (lines, the field on their left), and the
    nearest such point is on one of those boundaries or where two of them meet: the candidates."""
    if _clear(ball[0], ball[1], robots, walls, radius, ball_radius):
        return True
    reach = radius + ball_radius
    lines = _offset_walls(ball, walls, ball_radius, near)
    best = np.array([limit, ball[0], ball[1]])
    for j in range(robots.shape[0]):
        cx, cy = robots[j, 0], robots[j, 1]
        d = math.hypot(ball[0] - cx, ball[1] - cy)
        if d > 0.0:
            x, y = cx + reach * (ball[0] - cx) / d, cy + reach * (ball[1] - cy) / d
            _try(x, y, ball, best, robots, walls, radius, ball_radius)
        for q in range(j + 1, robots.shape[0]):  # touching robots j and q
            ex, ey = robots[q, 0] - cx, robots[q, 1] - cy
            d = math.hypot(ex, ey)
            if 0.0 < d < 2.0 * reach:
                h = math.sqrt(reach * reach - 0.25 * d * d)
                for sgn in (-1.0, 1.0):
                    x, y = cx + 0.5 * ex - sgn * h * ey / d, cy + 0.5 * ey + sgn * h * ex / d
                    _try(x, y, ball, best, robots, walls, radius, ball_radius)
        for px, py, ux, uy in lines:  # touching robot j and a wall
            along = (cx - px) * ux + (cy - py) * uy
            off = (cx - px) * uy - (cy - py) * ux
            if abs(off) < reach:
                h = math.sqrt(reach * reach - off * off)
                for sgn in (-1.0, 1.0):
                    x, y = px + (along + sgn * h) * ux, py + (along + sgn * h) * uy
                    _try(x, y, ball, best, robots, walls, radius, ball_radius)
    for w in range(lines.shape[0]):
        px, py, ux, uy = lines[w]
        along = (ball[0] - px) * ux + (ball[1] - py) * uy
        _try(px + along * ux, py + along * uy, ball, best, robots, walls, radius, ball_radius)
        for v in range(w + 1, lines.shape[0]):  # touching two walls
            qx, qy, vx, vy = lines[v]
            det = ux * vy - uy * vx
            if abs(det) > 1e-9:
                t = ((qx - px) * vy - (qy - py) * vx) / det
                _try(px + t * ux, py + t * uy, ball, best, robots, walls, radius, ball_radius)
    if best[0] == limit:
        return False
    ball[0], ball[1] = best[1], best[2]
    return True


@njit
def unsink(before, ball, starts, robots, walls, radius, ball_radius, near, reach, pushed):
    """Keep the ball out of the robots and the walls after a sub-step that moved it from
    ``before`` to ``ball`` and the robots near it from ``starts`` to ``robots``; sets ``pushed``
    for robots it had to move. pymunk moves the ball by its full velocity before it looks for
    contacts (it has no continuous collision detection), so a fast ball ends a sub-step up to its
    move (6 mm at kick speed) inside what it hit, its velocity already resolved, and a kick or a
    robot drives it in again every step while pymunk's bias pushes it out over several. So the
    ball goes back to its first contact (``first_contact``): on a wall it stays there, on a robot
    it goes on with the robot; if that is still inside something (a robot drove it into a wall),
    it goes to the nearest free spot within ``reach`` (``free_spot``: it slides along the wall),
    clear of robots not given too; and if there is none and a wall holds the ball, the robots it
    overlaps are moved out of it and the walls: the ball cannot give way, so the robots do.
    Returns False, the ball left where it is, for a ball pinched between robots alone."""
    t, hit = first_contact(before, ball, starts, robots, walls, radius, ball_radius)
    if t < 1.0:
        if hit < 0:
            ball[0] = before[0] + t * (ball[0] - before[0])
            ball[1] = before[1] + t * (ball[1] - before[1])
        else:  # touched while robot and ball moved, then carried along by the (far heavier) robot
            cx = starts[hit, 0] + t * (robots[hit, 0] - starts[hit, 0])
            cy = starts[hit, 1] + t * (robots[hit, 1] - starts[hit, 1])
            bx, by = before[0] + t * (ball[0] - before[0]), before[1] + t * (ball[1] - before[1])
            ball[0], ball[1] = robots[hit, 0] + bx - cx, robots[hit, 1] + by - cy
    pushed[:] = False
    if free_spot(ball, robots, walls, radius, ball_radius, near, 1.5 * reach):  # clear of robots not given
        return True
    _out_of_walls(ball, walls, ball_radius)
    if _clear(ball[0], ball[1], robots[:0], walls, radius, ball_radius + 1e-6):
        return False  # pinched between robots alone
    for j in range(robots.shape[0]):
        pushed[j] = _apart(robots[j], ball, radius + ball_radius)
        if pushed[j]:
            _out_of_walls(robots[j], walls, radius)
    return True


#: Shapes of one non-zero group never collide in pymunk: robots meet only through ``drive``.
ROBOTS = pymunk.ShapeFilter(group=1)


class RigidField(Field):
    """The rigid-body field (module docstring). ``reset`` builds a fresh pymunk space."""

    def __init__(self, config=None):
        super().__init__(config)
        self._velocities = np.zeros((2 * self.n, 2))
        self._near = np.zeros(2 * self.n, dtype=np.int64)  # robots the ball may touch this step
        corners = outline(self.config)
        self._walls = np.hstack([corners, np.roll(corners, -1, axis=0)])  # (k, 4) segments
        self.space: pymunk.Space | None = None
        self.robots: list[pymunk.Body] = []
        self.ball: pymunk.Body | None = None

    # ------------------------------------------------------------------ building
    def _build(self) -> None:
        c = self.config
        self.space = space = pymunk.Space()
        space.collision_slop = 0.0005  # pymunk's default 0.1 is in *our* units: 10 cm, far too loose
        space.iterations = 10
        self._add_walls(space)
        self.robots = []
        for _ in range(2 * self.n):
            # kinematic: moved by its velocity alone, as if infinitely heavy against the ball, so
            # pymunk never shoves a robot into another (their shapes do not collide) or a wall
            body = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
            shape = pymunk.Circle(body, c.robot_radius)
            shape.elasticity = c.ball_robot_elasticity
            shape.friction = 0.0
            shape.filter = ROBOTS  # robots keep apart through ``drive``
            space.add(body, shape)
            self.robots.append(body)
        self.ball = pymunk.Body(c.ball_mass, math.inf)
        ball_shape = pymunk.Circle(self.ball, c.ball_radius)
        ball_shape.elasticity = 1.0  # pymunk multiplies elasticities: walls and robots as configured
        ball_shape.friction = 0.0
        space.add(self.ball, ball_shape)

    def _add_walls(self, space: pymunk.Space) -> None:
        """Thick static boxes outside the playing area, so nothing can tunnel through a wall."""
        c = self.config
        L, W, g, d, t = c.half_length, c.half_width, c.goal_half_width, c.goal_depth, 0.2
        boxes = [
            [(-L - d - t, W), (L + d + t, W), (L + d + t, W + t), (-L - d - t, W + t)],  # north
            [(-L - d - t, -W - t), (L + d + t, -W - t), (L + d + t, -W), (-L - d - t, -W)],
        ]
        for s in (1.0, -1.0):  # east end, then west end (mirrored)
            x0, x1 = s * L, s * (L + t)
            boxes += [
                [(x0, g), (x1, g), (x1, W), (x0, W)],  # end wall beside the mouth
                [(x0, -W), (x1, -W), (x1, -g), (x0, -g)],
                [(x0, g), (s * (L + d), g), (s * (L + d), g + t), (x0, g + t)],  # net sides
                [(x0, -g - t), (s * (L + d), -g - t), (s * (L + d), -g), (x0, -g)],
                [
                    (s * (L + d), -g - t),
                    (s * (L + d + t), -g - t),
                    (s * (L + d + t), g + t),
                    (s * (L + d), g + t),
                ],  # net back
            ]
        boxes += self._corner_triangles()
        for verts in boxes:
            shape = pymunk.Poly(space.static_body, verts)
            shape.elasticity = c.ball_wall_elasticity
            shape.friction = 0.0
            space.add(shape)

    def _corner_triangles(self) -> list[list[tuple[float, float]]]:
        """Each corner cut by its circle, as triangles between the arc's chords and the corner."""
        L, W = self.config.half_length, self.config.half_width
        arc = _corner_arc(self.config)
        tris = []
        for sx in (1.0, -1.0):
            for sy in (1.0, -1.0):
                for (x0, y0), (x1, y1) in zip(arc, arc[1:]):
                    tris.append([(sx * x0, sy * y0), (sx * x1, sy * y1), (sx * L, sy * W)])
        return tris

    def _sync(self) -> None:
        """The state arrays into the bodies (after a placement), the removed robots out of the space."""
        if self.space is not None:
            for i, body in enumerate(self.robots):
                if self.removed[i] and body.space is not None:
                    self.space.remove(body, *body.shapes)
                body.position = tuple(self.robot_pos[i])
                body.velocity = (0.0, 0.0)
            self.ball.position = tuple(self.ball_pos)
            self.ball.velocity = tuple(self.ball_vel)
        super()._sync()

    def _read_state(self) -> None:
        self.robot_pos[:] = [body.position for body in self.robots]
        self.ball_pos[:] = self.ball.position
        self.ball_vel[:] = self.ball.velocity

    # ------------------------------------------------------------------ stepping
    def _unsink(self, before, xy, starts, ends, near, reach, pushed) -> bool:
        """``unsink`` on the ball and the robots ``near`` it, the result written to their bodies;
        True if the ball was pinched and went further, so every robot is near it from now on."""
        c = self.config
        pinched = not unsink(
            before,
            xy,
            starts,
            ends,
            self._walls,
            c.robot_radius,
            c.ball_radius,
            c.ball_radius + c.robot_radius,
            reach,
            pushed,
        )
        if pinched:  # squeezed out between the robots, as a pinched ball is, to the nearest free spot
            everyone = np.array([body.position for body in self.robots])[~self.removed]
            free_spot(
                xy,
                everyone,
                self._walls,
                c.robot_radius,
                c.ball_radius,
                c.ball_radius + c.robot_radius,
                math.inf,
            )
        self.ball.position = tuple(xy)
        for body, moved, p in zip(near, pushed, ends.tolist()):
            if moved:
                body.position = p
        return pinched

    def step(self, heading_cmd, speed_cmd, kick_cmd) -> StepEvents:
        events = StepEvents()
        order = self.order()
        # a robot kicks with what it sensed: the kick zone and the heading of the step's start
        if self._kick(order, kick_cmd, self.rng.random(2 * self.n), events):
            self.ball.velocity = tuple(self.ball_vel)
        self._free_the_ball()
        commands = Commands(np.asarray(heading_cmd, np.float64), np.asarray(speed_cmd, np.float64))
        robots = Robots(self.robot_pos, self.heading, self.speed, self.active, ~self.removed)
        drive(robots, commands, self.ball_pos, self._walls, self.constants, self._velocities)
        # circles are rotation-invariant, so the heading lives here and the bodies never turn
        for body, v in zip(self.robots, self._velocities.tolist()):
            body.velocity = v
        before = self.ball_pos.copy()
        self._roll(events)
        self.cycle += 1
        self.clock_steps += 1
        self._read_state()
        toucher = self.toucher()
        if toucher is not None:
            events.pusher = self.last_toucher = toucher
        self._restart(events, before)
        if events.goal is not None:
            self.place_teams(kicking_side=1 - events.goal)  # the conceding team kicks off
        else:
            self.ball.position = tuple(self.ball_pos)  # a restart may have moved it
            self.ball.velocity = tuple(self.ball_vel)
            self.kickable = self.can_kick()
        return events

    def _free_the_ball(self) -> None:
        """Out of any robot a placement put the ball in (a restart), before pymunk throws it out."""
        c, xy = self.config, self.ball_pos.copy()
        reach = c.ball_radius + c.robot_radius
        present = self.robot_pos[~self.removed]
        free_spot(self.ball_pos, present, self._walls, c.robot_radius, c.ball_radius, reach, math.inf)
        if (xy != self.ball_pos).any():
            self.ball.position = tuple(self.ball_pos)

    def _roll(self, events: StepEvents) -> None:
        """pymunk's sub-steps, each followed by ``unsink`` on what the ball could touch, the rolling
        friction and the goal test (the ball's centre past a goal line inside the mouth)."""
        c, ball = self.config, self.ball
        h = c.dt / c.substeps
        speed = math.hypot(*ball.velocity)
        reach = max(speed, c.max_speed) * c.dt
        count, walls_near = ball_neighbours(
            self.ball_pos,
            self.robot_pos,
            ~self.removed,
            self._walls,
            c.robot_radius,
            c.ball_radius,
            reach,
            self._near,
        )
        near = [self.robots[j] for j in self._near[:count]]
        pushed = np.zeros(count, dtype=np.bool_)
        guard = bool(near) or walls_near  # the ball might run into something this step
        for _ in range(c.substeps):
            if guard:
                start = np.array(ball.position)
                starts = np.array([body.position for body in near]).reshape(-1, 2)
            self.space.step(h)
            if guard:
                ends = np.array([body.position for body in near]).reshape(-1, 2)
                if self._unsink(start, np.array(ball.position), starts, ends, near, reach, pushed):
                    near = [body for body, gone in zip(self.robots, self.removed) if not gone]
                    pushed = np.zeros(len(near), dtype=np.bool_)
            vx, vy = ball.velocity
            s = math.hypot(vx, vy)
            if s > 0.0:
                # contacts may slow the ball or bring it up to a pusher's speed, never more: a ball
                # squeezed between a robot and a wall would otherwise shoot out faster than a kick
                speed = min(s, max(speed, c.max_speed)) - c.ball_friction * h
                f = max(speed, 0.0) / s
                ball.velocity = (vx * f, vy * f)
                speed = max(speed, 0.0)
            x, y = ball.position
            if abs(x) > c.half_length and abs(y) < c.goal_half_width:
                events.goal = WEST if x > 0 else EAST
                return
