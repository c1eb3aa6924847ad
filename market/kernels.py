"""The cost engine's and the plays' loops over robots, compiled with numba (as soccer_env's field).

On a team of five numpy pays about a microsecond per operation whatever the array size, and a cost
evaluation takes a few hundred; these loops do the same arithmetic in a few microseconds. Each
kernel is documented, as a rule, where it is used (costs.py).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

TWO_PI = 2.0 * math.pi


@njit(cache=True)
def wrap(a: float) -> float:
    """An angle into [-pi, pi)."""
    return (a + math.pi) % TWO_PI - math.pi


@njit(cache=True)
def lane_block(sx, sy, ex, ey, ox, oy, half_width, spread):
    """How much the obstacle at (ox, oy) obstructs the lane from (sx, sy) to (ex, ey)."""
    dx, dy = ex - sx, ey - sy
    length = math.hypot(dx, dy)
    if length < 1e-12:
        return 0.0
    ux, uy = dx / length, dy / length
    rx, ry = ox - sx, oy - sy
    along = rx * ux + ry * uy
    if along <= 0.0 or along >= length:
        return 0.0
    b = 1.0 - abs(ux * ry - uy * rx) / (half_width + spread * along)
    return b if b > 0.0 else 0.0


@njit(cache=True)
def lane_obstruction(start, end, obstacles, counts, half_width, spread, out):
    """out[a, b]: obstruction of the lane from start[a] to end[a, b] by the counted obstacles."""
    for a in range(end.shape[0]):
        for b in range(end.shape[1]):
            s = 0.0
            for c in range(obstacles.shape[0]):
                if counts[a, c]:
                    s += lane_block(start[a, 0], start[a, 1], end[a, b, 0], end[a, b, 1],
                                    obstacles[c, 0], obstacles[c, 1], half_width, spread)
            out[a, b] = s


@njit(cache=True)
def score_cost(j, x, y, h, bx, by, robots, aims, max_speed, turn_rate, ball_lane, spread,
               kick_offset, w_es):
    """Eq. (1) for robot ``j`` at (x, y) heading ``h`` with the ball at (bx, by): the cost, the
    index of the clearest aim point and its clearance; every robot but ``j`` is an obstacle."""
    best, best_k = np.inf, 0
    for k in range(aims.shape[0]):
        s = 0.0
        for c in range(robots.shape[0]):
            if c != j:
                s += lane_block(x, y, aims[k, 0], aims[k, 1], robots[c, 0], robots[c, 1],
                                ball_lane, spread)
        if s < best:
            best, best_k = s, k
    shot = math.atan2(aims[best_k, 1] - by, aims[best_k, 0] - bx)
    sx, sy = bx - kick_offset * math.cos(shot), by - kick_offset * math.sin(shot)
    to_ball = math.atan2(by - y, bx - x)
    t_dist = math.hypot(sx - x, sy - y) / max_speed
    t_align = (abs(wrap(to_ball - h)) + abs(wrap(shot - to_ball))) / turn_rate
    return w_es[0] * t_dist + w_es[1] * t_align + w_es[2] * best, best_k, best


@njit(cache=True)
def team_costs(pos, heading, robots, ball, aims, own_goal, max_speed, turn_rate, ball_lane,
               robot_lane, spread, kick_offset, w_es, w_def, c_es, c_def, aim_index, clear_goal):
    """Eq. (1) and (4) for every player; ``robots`` holds the own players first (see costs.py)."""
    bx, by = ball[0], ball[1]
    px_def, py_def = 0.5 * (own_goal[0] + bx), 0.5 * (own_goal[1] + by)
    for j in range(pos.shape[0]):
        x, y = pos[j, 0], pos[j, 1]
        c_es[j], aim_index[j], clear_goal[j] = score_cost(
            j, x, y, heading[j], bx, by, robots, aims, max_speed, turn_rate, ball_lane, spread,
            kick_offset, w_es)
        clear = 0.0
        for c in range(robots.shape[0]):
            if c != j:
                clear += lane_block(x, y, px_def, py_def, robots[c, 0], robots[c, 1], robot_lane, 0.0)
        t_dist = math.hypot(px_def - x, py_def - y) / max_speed
        t_align = abs(wrap(math.atan2(py_def - y, px_def - x) - heading[j])) / turn_rate
        c_def[j] = w_def[0] * t_dist + w_def[1] * t_align + w_def[2] * clear


@njit(cache=True)
def bidder_costs(robots, heading, auctioneer, ball, targets, bidders, aims, max_speed, turn_rate,
                 ball_lane, spread, kick_offset, w_es, mu_4, pass_range, out):
    """Eq. (2) for each bidder as the auctioneer prices it (costs.py): the pass's t_dist, the
    auctioneer's t_align and clear_teammate, plus the bidder's C_ES with the ball at its
    reception point; inf beyond pass range."""
    ax, ay = robots[auctioneer, 0], robots[auctioneer, 1]
    for b in range(bidders.shape[0]):
        i = bidders[b]
        tx, ty = targets[b, 0], targets[b, 1]
        dist = math.hypot(tx - ball[0], ty - ball[1])
        if dist > pass_range:
            out[b] = np.inf
            continue
        clear = 0.0
        for c in range(robots.shape[0]):
            if c != auctioneer and c != i:
                clear += lane_block(ball[0], ball[1], tx, ty, robots[c, 0], robots[c, 1], ball_lane, spread)
        turn = abs(wrap(math.atan2(ty - ay, tx - ax) - heading[auctioneer]))
        c_es_i = score_cost(i, robots[i, 0], robots[i, 1], heading[i], tx, ty, robots, aims,
                            max_speed, turn_rate, ball_lane, spread, kick_offset, w_es)[0]
        out[b] = w_es[0] * dist / max_speed + w_es[1] * turn / turn_rate + mu_4 * clear + c_es_i
