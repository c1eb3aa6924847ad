"""The cost engine's and the plays' loops over robots, compiled with numba (as soccer_env's field).

On a team of five numpy pays about a microsecond per operation whatever the array size, and a cost
evaluation takes a few hundred; these loops do the same arithmetic in a few microseconds. Each
kernel is documented, as a rule, where it is used (costs.py, plays.py).
tests/test_market_speed_equivalence.py checks them against the paper's equations written out plainly.
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.geometry import heading_command, wrap
from soccer_env.jit import njit
from soccer_env.teams.skills import (
    angle,
    attraction,
    curl_behind,
    direction,
    free_direction,
    goalie_spot,
    inverse_square,
    steer_clear,
    wall_forces,
)

from market.roles import Role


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
def lane(sx, sy, ex, ey, robots, skip_a, skip_b, half_width, spread, bound=np.inf):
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
                        s += block(
                            ux, uy, length, obstacles[c, 0] - sx, obstacles[c, 1] - sy, half_width, spread
                        )
            out[a, b] = s


@njit
def score_cost(j, x, y, h, bx, by, robots, aims, max_speed, turn_rate, ball_lane, spread, kick_offset, w_es):
    """Eq. (1) for robot ``j`` at (x, y) heading ``h`` with the ball at (bx, by): the cost, the
    index of the clearest aim point and its clearance; every robot but ``j`` is an obstacle."""
    best, best_k = np.inf, 0
    for k in range(aims.shape[0]):
        s = lane(x, y, aims[k, 0], aims[k, 1], robots, j, j, ball_lane, spread, best)
        if s < best:
            best, best_k = s, k
            if best == 0.0:  # a free lane: no later aim can be clearer
                break
    shot = math.atan2(aims[best_k, 1] - by, aims[best_k, 0] - bx)
    sx, sy = bx - kick_offset * math.cos(shot), by - kick_offset * math.sin(shot)
    to_ball = math.atan2(by - y, bx - x)
    t_dist = math.hypot(sx - x, sy - y) / max_speed
    t_align = (abs(wrap(to_ball - h)) + abs(wrap(shot - to_ball))) / turn_rate
    return w_es[0] * t_dist + w_es[1] * t_align + w_es[2] * best, best_k, best


@njit
def team_costs(
    own_pos,
    opp_pos,
    heading,
    ball,
    aims,
    own_goal,
    max_speed,
    turn_rate,
    ball_lane,
    robot_lane,
    spread,
    kick_offset,
    w_es,
    w_def,
    c_es,
    c_def,
    aim,
    clear_goal,
):
    """Eq. (1) and (4) for every player (see costs.py)."""
    robots = np.concatenate((own_pos, opp_pos))  # every robot, the own players first
    bx, by = ball[0], ball[1]
    px_def, py_def = 0.5 * (own_goal[0] + bx), 0.5 * (own_goal[1] + by)
    for j in range(own_pos.shape[0]):
        x, y = own_pos[j, 0], own_pos[j, 1]
        c_es[j], k, clear_goal[j] = score_cost(
            j,
            x,
            y,
            heading[j],
            bx,
            by,
            robots,
            aims,
            max_speed,
            turn_rate,
            ball_lane,
            spread,
            kick_offset,
            w_es,
        )
        aim[j, 0], aim[j, 1] = aims[k, 0], aims[k, 1]
        clear = lane(x, y, px_def, py_def, robots, j, j, robot_lane, 0.0)
        t_dist = math.hypot(px_def - x, py_def - y) / max_speed
        t_align = abs(wrap(math.atan2(py_def - y, px_def - x) - heading[j])) / turn_rate
        c_def[j] = w_def[0] * t_dist + w_def[1] * t_align + w_def[2] * clear


@njit
def bidder_costs(
    own_pos,
    opp_pos,
    heading,
    auctioneer,
    ball,
    targets,
    bidders,
    aims,
    max_speed,
    turn_rate,
    ball_lane,
    spread,
    kick_offset,
    w_es,
    mu_4,
    pass_range,
    out,
):
    """Eq. (2) for each bidder as the auctioneer prices it (costs.py): the pass's t_dist, the
    auctioneer's t_align and clear_teammate, plus the bidder's C_ES with the ball at its
    reception point; inf beyond pass range."""
    robots = np.concatenate((own_pos, opp_pos))  # every robot, the own players first
    ax, ay = robots[auctioneer, 0], robots[auctioneer, 1]
    for b in range(bidders.shape[0]):
        i = bidders[b]
        tx, ty = targets[b, 0], targets[b, 1]
        dist = math.hypot(tx - ball[0], ty - ball[1])
        if dist > pass_range:
            out[b] = np.inf
            continue
        clear = lane(ball[0], ball[1], tx, ty, robots, auctioneer, i, ball_lane, spread)
        turn = abs(wrap(math.atan2(ty - ay, tx - ax) - heading[auctioneer]))
        c_es_i = score_cost(
            i,
            robots[i, 0],
            robots[i, 1],
            heading[i],
            tx,
            ty,
            robots,
            aims,
            max_speed,
            turn_rate,
            ball_lane,
            spread,
            kick_offset,
            w_es,
        )[0]
        out[b] = w_es[0] * dist / max_speed + w_es[1] * turn / turn_rate + mu_4 * clear + c_es_i


# ------------------------------------------------------------------ the plays (plays.py)
ATTACKER, SECOND, THIRD, DEFENDER, GOALIE, OUT = map(int, Role)  # plain ints: numba constants


@njit
def motors(
    own_pos,
    opp_pos,
    heading,
    ball_xy,
    can_kick,
    roles,
    aims,
    passing,
    mate_gains,
    opp_gains,
    radius,
    cover,
    kick_zone,
    half_length,
    half_width,
    goal_half_width,
    walls,
    near,
    behind,
    around,
    free_cone,
    kick_cone,
    arrive,
    restart_back,
    hold_x,
    hold_y,
    stand_within,
    goalie_depth,
    goalie_reach,
    help_reach,
    out,
):
    """out (n, 3): the motor commands of plays.py's table for ``roles``.

    It calls the skills of soccer_env.teams.skills."""
    n = own_pos.shape[0]
    robots = np.empty(n + opp_pos.shape[0], np.complex128)  # skills.points: own, then opponents
    for i in range(n):
        robots[i] = complex(own_pos[i, 0], own_pos[i, 1])
    for i in range(opp_pos.shape[0]):
        robots[n + i] = complex(opp_pos[i, 0], opp_pos[i, 1])
    pos, opp_goal, own_goal = robots[:n], complex(half_length, 0.0), complex(-half_length, 0.0)
    push = (
        inverse_square(pos, pos, mate_gains, radius)
        + inverse_square(pos, robots[n:], opp_gains, radius)
        + wall_forces(pos, half_length, half_width, walls)
    )
    free = free_direction(pos, opp_goal, robots, radius, cover, radius + kick_zone, near)
    ball = complex(ball_xy[0], ball_xy[1])
    headings, reach = np.empty(n), np.empty(n)
    for k in range(n):
        p, hk, role = pos[k], heading[k], roles[k]
        if (
            role == ATTACKER
            or (role == GOALIE and abs(ball - own_goal) < goalie_reach)
            or (role == THIRD and abs(ball - p) < help_reach)
        ):  # plays the ball
            if passing == k:
                aim = angle(complex(aims[k, 0], aims[k, 1]) - ball)
            else:
                aim = free[k] if abs(free[k]) <= free_cone else angle(opp_goal - p)
            target = curl_behind(p, ball, ball + direction(aim), behind, around, math.pi / 2)
            kick = can_kick[k] and abs(angle((ball - p) * direction(aim).conjugate())) < kick_cone
            headings[k] = hk if kick else angle(target - p)  # a kick leaves along the heading
            out[k, 1] = 1.0
            out[k, 2] = 1.0 if kick else 0.0
            reach[k] = 0.0 if kick else abs(target - p)  # steer round robots short of the ball
            continue
        if role == OUT:  # a disabled robot stands
            force = 0j
        else:
            if role == GOALIE:
                spot = goalie_spot(ball, half_length, goal_half_width, goalie_depth)
            elif role == DEFENDER:
                spot = 0.5 * (own_goal + ball)
            elif role == SECOND:  # just behind the centre spot, where a stalled ball is put back
                spot = complex(-restart_back, 0.0)
                if abs(p - spot) < stand_within:  # on it: face their goal, so the ball lands on the kicker
                    headings[k], reach[k] = 0.0, 0.0
                    out[k, 1] = 0.0
                    out[k, 2] = 0.0
                    continue
            else:  # THIRD holds midfield on the ball's far side
                spot = complex(hold_x, -hold_y if ball.imag > 0 else hold_y)
            force = attraction(p, spot, 0.0, arrive) + push[k]
        headings[k] = angle(force) if force != 0j else hk
        out[k, 1] = min(abs(force), 1.0)  # within [0, 1], where skills.commands clips it
        out[k, 2] = 0.0
        reach[k] = 0.0
    headings = steer_clear(pos, headings, robots, radius, near, reach)
    for k in range(n):  # skills.commands
        out[k, 0] = heading_command(headings[k])
