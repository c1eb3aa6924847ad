"""The cost engine's loops over robots, compiled (costs.py documents each cost).

On a team of five numpy pays about a microsecond per operation whatever the array size, and a cost
evaluation takes a few hundred; these loops do the same arithmetic in a few microseconds. They take
the view's arrays as one ``Sight`` and the constants as one ``CostParams``, so no two arguments can
be swapped. tests/test_market_speed_equivalence.py checks them against the paper's equations
written out plainly.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from soccer_env.geometry import wrap
from soccer_env.jit import njit


class CostParams(NamedTuple):
    """The cost functions' weights and constants, by name (``CostEngine`` builds it once)."""

    aims: np.ndarray
    """(k, 2) the aim points across the mouth, the centre-most first."""
    own_goal: np.ndarray
    max_speed: float
    turn_rate: float
    ball_lane: float
    robot_lane: float
    spread: float
    kick_offset: float
    mu_1: float
    mu_2: float
    mu_3: float
    mu_4: float
    mu_5: float
    mu_6: float
    mu_7: float
    pass_range: float
    pass_lead: float
    goal_x: float
    """The opponents' goal line, which a pass is aimed ahead towards."""


class TeamCosts(NamedTuple):
    """One step's costs of every player of a team (arrays indexed by player number)."""

    c_es: np.ndarray
    """(n,) score cost C_ES, eq. (1)."""
    c_defender: np.ndarray
    """(n,) defence cost C_defender, eq. (4)."""
    aim: np.ndarray
    """(n, 2) each player's clearest aim point in the mouth (the one clear_goal priced)."""
    clear_goal: np.ndarray
    """(n,) the clearance of that aim."""


@njit
def block(ux, uy, length, rx, ry, half_width, spread):
    """How much an obstacle at (rx, ry) from a lane's start obstructs the lane of direction
    (ux, uy) and ``length``."""
    along = rx * ux + ry * uy
    if along <= 0.0 or along >= length:
        return 0.0
    b = 1.0 - abs(ux * ry - uy * rx) / (half_width + spread * along)
    return b if b > 0.0 else 0.0


@njit
def lane(sx, sy, ex, ey, robots, skip_a, skip_b, half_width, spread, bound):
    """The obstruction of the lane from (sx, sy) to (ex, ey) by every robot but ``skip_a`` and
    ``skip_b``; its length and direction are worked out once for all the robots. The count stops
    once it reaches ``bound`` (it only grows): the caller wants only lanes clearer than that."""
    dx, dy = ex - sx, ey - sy
    length = math.hypot(dx, dy)
    if length < 1e-12:
        return 0.0
    ux, uy = dx / length, dy / length
    s = 0.0
    for c in range(robots.shape[0]):
        if c != skip_a and c != skip_b:
            s += block(ux, uy, length, robots[c, 0] - sx, robots[c, 1] - sy, half_width, spread)
            if s >= bound:
                break
    return s


@njit
def lane_obstruction(start, end, obstacles, counts, half_width, spread, out):
    """out[a, b]: obstruction of the lane from start[a] to end[a, b] by the counted obstacles."""
    for a in range(end.shape[0]):
        sx, sy = start[a, 0], start[a, 1]
        for b in range(end.shape[1]):
            dx, dy = end[a, b, 0] - sx, end[a, b, 1] - sy
            length = math.hypot(dx, dy)
            s = 0.0
            if length >= 1e-12:
                ux, uy = dx / length, dy / length
                for c in range(obstacles.shape[0]):
                    if counts[a, c]:
                        rx, ry = obstacles[c, 0] - sx, obstacles[c, 1] - sy
                        s += block(ux, uy, length, rx, ry, half_width, spread)
            out[a, b] = s


@njit
def score_cost(j, x, y, h, bx, by, robots, k):
    """Eq. (1) for robot ``j`` at (x, y) heading ``h`` with the ball at (bx, by): the cost, the
    index of the clearest aim point and its clearance; every robot but ``j`` is an obstacle."""
    aims = k.aims
    best, best_k = np.inf, 0
    for a in range(aims.shape[0]):
        s = lane(x, y, aims[a, 0], aims[a, 1], robots, j, j, k.ball_lane, k.spread, best)
        if s < best:
            best, best_k = s, a
            if best == 0.0:  # a free lane: no later aim can be clearer
                break
    shot = math.atan2(aims[best_k, 1] - by, aims[best_k, 0] - bx)
    sx, sy = bx - k.kick_offset * math.cos(shot), by - k.kick_offset * math.sin(shot)
    to_ball = math.atan2(by - y, bx - x)
    t_dist = math.hypot(sx - x, sy - y) / k.max_speed
    t_align = (abs(wrap(to_ball - h)) + abs(wrap(shot - to_ball))) / k.turn_rate
    return k.mu_1 * t_dist + k.mu_2 * t_align + k.mu_3 * best, best_k, best


@njit
def team_costs(sight, k, out):
    """Eq. (1) and (4) for every player into ``out`` (a TeamCosts of arrays; see costs.py)."""
    robots = np.concatenate((sight.own_pos, sight.opp_pos))  # every robot, the own players first
    bx, by = sight.ball[0], sight.ball[1]
    px_def, py_def = 0.5 * (k.own_goal[0] + bx), 0.5 * (k.own_goal[1] + by)
    for j in range(sight.own_pos.shape[0]):
        x, y, h = sight.own_pos[j, 0], sight.own_pos[j, 1], sight.own_heading[j]
        out.c_es[j], a, out.clear_goal[j] = score_cost(j, x, y, h, bx, by, robots, k)
        out.aim[j, 0], out.aim[j, 1] = k.aims[a, 0], k.aims[a, 1]
        clear = lane(x, y, px_def, py_def, robots, j, j, k.robot_lane, 0.0, np.inf)
        t_dist = math.hypot(px_def - x, py_def - y) / k.max_speed
        t_align = abs(wrap(math.atan2(py_def - y, px_def - x) - h)) / k.turn_rate
        out.c_defender[j] = k.mu_5 * t_dist + k.mu_6 * t_align + k.mu_7 * clear


@njit
def reception(x, y, k):
    """Where a pass to a player at (x, y) is aimed: ``pass_lead`` ahead of it towards the goal."""
    dx, dy = k.goal_x - x, -y
    ahead = k.pass_lead / max(math.hypot(dx, dy), 1e-12)
    return x + ahead * dx, y + ahead * dy


@njit
def bidder_costs(sight, auctioneer, k, out):
    """Eq. (2) for every bidder, as the auctioneer prices it (costs.py), into ``out`` (n,): the
    pass's t_dist to the bidder's reception point, the auctioneer's t_align and
    clear_teammate, plus the bidder's C_ES with the ball at that point; inf beyond pass range and
    for the goalie, the auctioneer and a disabled player, who do not bid."""
    robots = np.concatenate((sight.own_pos, sight.opp_pos))  # every robot, the own players first
    ball = sight.ball
    ax, ay = robots[auctioneer, 0], robots[auctioneer, 1]
    out[0] = np.inf
    for i in range(1, sight.own_pos.shape[0]):
        tx, ty = reception(robots[i, 0], robots[i, 1], k)
        dist = math.hypot(tx - ball[0], ty - ball[1])
        if i == auctioneer or not sight.active[i] or dist > k.pass_range:
            out[i] = np.inf
            continue
        clear = lane(ball[0], ball[1], tx, ty, robots, auctioneer, i, k.ball_lane, k.spread, np.inf)
        turn = abs(wrap(math.atan2(ty - ay, tx - ax) - sight.own_heading[auctioneer]))
        c_es_i = score_cost(i, robots[i, 0], robots[i, 1], sight.own_heading[i], tx, ty, robots, k)[0]
        out[i] = k.mu_1 * dist / k.max_speed + k.mu_2 * turn / k.turn_rate + k.mu_4 * clear + c_es_i


__all__ = [
    "CostParams",
    "TeamCosts",
    "bidder_costs",
    "block",
    "reception",
    "lane",
    "lane_obstruction",
    "score_cost",
    "team_costs",
]
