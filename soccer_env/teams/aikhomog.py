"""AIKHomoG, the strongest classic SoccerBots team (docs/teams.md, AIKHomoG).

Homogeneous: every player runs the same rule and the roles emerge each step. A player chases unless
a teammate has the ball covered; a chaser drives at full speed to a kick position just behind the
ball, shoots along the free direction to the goal (robots all the way to it block arcs) and, with
the ball off that direction, turns to the free direction's mirror image. Everyone else drifts at
half speed in a potential field towards a goalie spot and two striker spots off the opponents'
posts, and stands facing the ball on a spot or where the forces are weak.

The rules are evaluated in absolute coordinates, as the original's are: its free-direction
obstacle list is ordered counter-clockwise and only its first (most counter-clockwise) arc can
deflect, so the two ends play differently; ``TeamView.side`` says which end this is.
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.jit import njit
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.skills import motor_row

MARGIN = 0.02
"""Closer than this to a spot is on it; a teammate this much nearer the ball has it."""
RANGE = 0.3
"""Who covers the ball, and how far a robot counts when deflecting round robots."""
TEAMMATE_G, WALL_G, SPOT_G = 1.0, 1.0, 2.0
FORCE_LIMIT = 1.0
"""Under a total force this weak a field player stands."""
FIELD_SPEED = 0.5
STRIKER_X = 0.4
"""The striker spots' distance from the centre line, as a fraction of the field's length."""


@njit
def angdist(a, b):
    return math.acos(math.cos(a - b))


@njit
def covers(right, left, a):
    """Whether angle ``a`` lies strictly inside the counter-clockwise sweep from right to left."""
    if left > right:
        return right < a < left
    return a < left or a > right


@njit
def compare(o, t, left, right):
    """0 when obstacles o and t overlap, else 1 when o is to the right of t, -1 to its left."""
    if (
        covers(right[o], left[o], left[t])
        or covers(right[o], left[o], right[t])
        or covers(right[t], left[t], left[o])
        or covers(right[t], left[t], right[o])
    ):
        return 0
    return 1 if angdist(left[o], right[t]) < angdist(right[o], left[t]) else -1


@njit
def insert(order, length, at, value):
    for k in range(length, at, -1):
        order[k] = order[k - 1]
    order[at] = value
    return length + 1


@njit
def arc(p, g, d):
    """The (left, right) edges of the arc that the robot at ``p`` (a vector from me) blocks for a
    heading towards ``g``: 99 degrees either side of it when it is within ``d``, else from ``d``
    beside it to as far short of it, on the side of ``g`` it stands."""
    r = abs(p)
    p_t = math.atan2(p.imag, p.real)
    if r <= d:
        lt, rt = p_t + 0.55 * math.pi, p_t - 0.55 * math.pi
        return math.atan2(math.sin(lt), math.cos(lt)), math.atan2(math.sin(rt), math.cos(rt))
    g_t = math.atan2(g.imag, g.real)
    back = p - d * g / abs(g)
    if g.real * p.imag - g.imag * p.real >= 0.0:
        side = p + d * complex(math.cos(g_t - math.pi / 2), math.sin(g_t - math.pi / 2))
        return math.atan2(back.imag, back.real), math.atan2(side.imag, side.real)
    side = p + d * complex(math.cos(g_t + math.pi / 2), math.sin(g_t + math.pi / 2))
    return math.atan2(side.imag, side.real), math.atan2(back.imag, back.real)


@njit
def free_direction(g, others, R, reach):
    """The original's getFreeDirection: the heading nearest ``g`` (a vector from me) past the
    robots ``others`` (vectors from me to their centres, opponents first) that block it.

    A robot within 2R + MARGIN blocks 99 degrees either side of it; one within ``reach``, not
    beyond the target and nearer it than I am, an arc from 2R + MARGIN beside it to as far short
    of it. The arcs go into a list meant to run counter-clockwise to clockwise, by the original's
    insertion (which leaves some arcs in twice); when the list's span covers ``g`` only its first
    arc can turn the heading, to that arc's nearer edge.
    """
    d = 2 * R + MARGIN
    m = others.shape[0]
    left, right = np.empty(m), np.empty(m)
    order = np.empty(1 << m, np.int64)  # an insertion at most doubles the list
    length = 0
    g_len, g_t = abs(g), math.atan2(g.imag, g.real)
    for j in range(m):
        p = others[j]
        r = abs(p)
        if not (r < d or (r < reach and r < g_len + R and abs(g - p) < g_len)):
            continue
        left[j], right[j] = arc(p, g, d)
        o = j
        if length == 0:
            order[0] = o
            length = 1
            continue
        i = length - 1
        while i >= 0:
            t = order[i]
            c = compare(o, t, left, right)
            if c < 0:  # o to the left: t appears twice, and o takes the front when i is 0
                length = insert(order, length, i + 1, t)
                if i == 0:
                    order[0] = o
            elif c > 0:
                length = insert(order, length, i + 1, o)
                break
            else:  # overlap: t takes o's covering edges and, unless at the front, moves on as o
                l_covered = covers(right[o], left[o], left[t])
                r_covered = covers(right[o], left[o], right[t])
                if l_covered:
                    left[t] = left[o]
                if r_covered:
                    right[t] = right[o]
                if i > 0:
                    first = 0
                    while order[first] != t:
                        first += 1
                    for k in range(first, length - 1):
                        order[k] = order[k + 1]
                    length -= 1
                    o = t
            i -= 1
    heading = g_t
    if length > 0 and covers(right[order[length - 1]], left[order[0]], heading):
        f = order[0]
        if covers(right[f], left[f], heading):
            heading = left[f] if angdist(heading, left[f]) < angdist(right[f], heading) else right[f]
    return heading


@njit
def kick_position(ball, target, R):
    """The original's getKickPosition (vectors from me): R/sqrt(2) behind the ball on the line from
    ``target`` through it, turned square to my line of sight when I am on the target's side."""
    v = target - ball
    alpha = math.atan2(v.imag, v.real) + math.pi
    o = R / math.sqrt(2) * complex(math.cos(alpha), math.sin(alpha))
    cos_a = (ball.real * o.real + ball.imag * o.imag) / (abs(ball) * abs(o))
    a = math.acos(min(max(cos_a, -1.0), 1.0))
    if a < math.pi / 2:
        turn = math.pi / 2 - a
        if ball.real * o.imag - ball.imag * o.real <= 0.0:
            turn = -turn
        o *= complex(math.cos(turn), math.sin(turn))
    return ball + o


@njit
def goalie_spot(ball, fwd, R, half_length, goal_half_width):
    """The goalie spot, absolute, of the team attacking +x (``fwd`` 1) or -x (-1): R in front of
    its goal line, at y = half the mouth times the sine of the ball's bearing from the spot's
    anchor on the line's centre, or at a post when the ball is beyond the anchor in x."""
    anchor = -fwd * (half_length - R)
    v = ball - anchor
    if fwd * v.real < 0.0:
        k = -1.0 if v.imag < 0.0 else 1.0
    else:
        k = v.imag / abs(v) if v != 0j else 0.0
    return complex(anchor, k * goal_half_width)


@njit
def chase(g, b, others, can_kick, forward, R):
    """A chaser's heading and kick (vectors from me: ``g`` to the goal, ``b`` to the ball): along
    the free direction to the goal (the goal itself when that is more than 30 degrees off
    ``forward``), turning to the free direction's mirror image while the ball is off it."""
    free = free_direction(g, others, R, abs(g))
    f = abs(g) * complex(math.cos(free), math.sin(free))
    aim = g if angdist(free, forward) > math.pi / 6 else f
    if not can_kick:
        return free_direction(kick_position(b, aim, R), others, R, RANGE), False
    if angdist(free, math.atan2(b.imag, b.real)) > math.pi / 12:
        return -free, False  # the original's: the free direction reflected in the x-axis
    spot = kick_position(b, f, R)  # the original's: along f even when aiming at the goal
    return math.atan2(spot.imag, spot.real), True


@njit
def spot_force(me, mates, spots, half_length, half_width):
    """The potential field of a player that does not chase: away from its teammates and the walls,
    towards the spots no teammate holds; none at all on a spot it holds itself."""
    force = 0j
    for T in mates:
        force -= TEAMMATE_G / abs(T) ** 3 * T
    y, x = me.imag, me.real
    force += complex(
        WALL_G / (half_length + x) ** 2 - WALL_G / (half_length - x) ** 2,
        WALL_G / (half_width + y) ** 2 - WALL_G / (half_width - y) ** 2,
    )
    for s in spots:
        v = s - me
        if abs(v) < MARGIN:  # I hold this spot
            return 0j
        held = False
        for T in mates:
            if abs(T - v) < MARGIN:
                held = True
        if not held:
            force += SPOT_G / abs(v) ** 3 * v
    return force


@njit
def decide(pos, opp, ball, can_kick, fwd, alone, R, half_length, half_width, goal_half_width, out):
    """out (n, 3): every player's motor command, all in absolute coordinates; ``fwd`` is +1 for the
    west team and -1 for the east; ``alone``: the first step, seeing no other robot."""
    n = pos.shape[0]
    forward = 0.0 if fwd > 0 else math.pi
    goal = complex(fwd * half_length, 0.0)
    strikers = (
        complex(fwd * STRIKER_X * 2 * half_length, goal_half_width + R),
        complex(fwd * STRIKER_X * 2 * half_length, -goal_half_width - R),
    )
    n_opp = 0 if alone else opp.shape[0]
    others = np.empty(n_opp + n - 1, np.complex128)
    for i in range(n):
        me = pos[i]
        b = ball - me
        k = 0
        # as the original senses them: in description-file order, players 1, 2, 3, 4, then 0
        # (field.TEAM_ORDER); the free direction's obstacle list depends on the order
        for jj in range(n_opp):
            others[k] = opp[(jj + 1) % n_opp] - me
            k += 1
        for jj in range(n):
            j = (jj + 1) % n
            if j != i and not alone:
                others[k] = pos[j] - me
                k += 1
        mates = others[n_opp:k]
        chaser = True
        for T in mates:
            e = abs(b - T)
            if (fwd * T.real < fwd * b.real and fwd * b.real < 0.0 and e < RANGE) or (
                abs(b) >= RANGE and e + MARGIN < abs(b)
            ):
                chaser = False
                break
        if chaser:
            heading, kick = chase(goal - me, b, others[:k], can_kick[i], forward, R)
            speed = 1.0
        else:
            spots = (goalie_spot(ball, fwd, R, half_length, goal_half_width), strikers[0], strikers[1])
            force = spot_force(me, mates, spots, half_length, half_width)
            if abs(force) < FORCE_LIMIT:
                heading, speed = math.atan2(b.imag, b.real), 0.0
            else:
                heading, speed = free_direction(force, others[:k], R, RANGE), FIELD_SPEED
            kick = False
        if fwd < 0:
            heading = math.pi - heading  # back into the team's own frame
        motor_row(out, i, heading, speed, kick)


class AIKHomoG(Team):
    """AIKHomoG: emergent chasers shooting through free directions; a potential field holds a goalie
    and two strikers."""

    name = "aikhomog"
    tags = ("classic", "paper")

    def act(self, view: TeamView) -> np.ndarray:
        c = self.field_config
        flip = np.array([1.0, 1.0]) if view.side == 0 else np.array([-1.0, 1.0])
        pos = np.ascontiguousarray(view.own_pos * flip).view(np.complex128)[:, 0]
        opp = np.ascontiguousarray(view.opp_pos * flip).view(np.complex128)[:, 0]
        ball = complex(view.ball[0] * flip[0], view.ball[1])
        out = np.empty((len(pos), 3), np.float32)
        decide(
            pos,
            opp,
            ball,
            view.can_kick,
            1.0 - 2.0 * view.side,
            view.time == 0,
            c.robot_radius,
            c.half_length,
            c.half_width,
            c.goal_half_width,
            out,
        )
        return out
