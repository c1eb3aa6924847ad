"""SoccerBots' own rules: the field's default physics, ``FieldConfig(physics="soccerbots")``.

SoccerBots (TeamBots 2.0e) is not a dynamics engine: nothing has mass or momentum, and every rule
is a kinematic test on a proposed position. This module implements those rules directly, in
SoccerBots' order (soccerbots.md, sections 2 to 6), as two compiled kernels over the 10 robots
and the ball. One step of 50 ms:

1. **Controllers' kicks** (section 5): each robot that asked to kick and can kick, in update
   order, sets the ball's velocity to ``kick_speed`` along its current heading, turned
   counter-clockwise by ``U * kick_noise``; the last one wins.
2. **The ball** (``ball_update``, section 6): it moves ``v * dt``, reflected from its old position
   by the end walls beside the mouths and by the side walls (the ball's radius counts here);
   a move that would end within a corner circle or within ``robot_radius`` of a robot's centre is
   dropped and the velocity reflected specularly at full speed; friction; the goal test; then
   the shot clock and the stall average of the ball's own movement (``Field._restart``).
3. **Robots, one by one** (``robots_update``, sections 3 and 4), each against the robots before it
   at their new places and those after it at their old ones: turn by at most ``max_turn_rate *
   dt``, move along the new heading, drop the axis of the move that would put the rim past a wall,
   cancel the whole move if the new centre would come within ``2 * robot_radius`` of another
   robot or ``robot_radius`` of a corner circle; then, from its *intended* centre (even when the
   move was cancelled), push a ball whose centre is within ``robot_radius`` out to the rim, with
   the robot's full speed along the line from that centre, turned by ``U * push_noise``.
4. After a goal, every robot to its kick-off spot (the conceding team kicking off).

To a robot the ball is a point; its radius counts only against walls and goal lines. The update
order is SoccerBots' (players 1, 2, 3, 4, 0 of the west team, then of the east team) or, with
``update_order="alternate"``, the east team first on odd steps.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from soccer_env.field import EAST, WEST, Field, StepEvents

TWO_PI = 2.0 * math.pi


@njit(cache=True)
def _reflect(vel, qx, qy, cx, cy):
    """Specular reflection of ``vel`` off an obstacle centred at (cx, cy), seen from (qx, qy)."""
    nx, ny = cx - qx, cy - qy
    d = math.hypot(nx, ny)
    if d == 0.0:
        return
    nx, ny = nx / d, ny / d
    dot = vel[0] * nx + vel[1] * ny
    vel[0] -= 2.0 * dot * nx
    vel[1] -= 2.0 * dot * ny


@njit(cache=True)
def ball_update(
    ball,
    vel,
    robots,
    present,
    ids,
    corners,
    corner_radius,
    robot_radius,
    half_length,
    half_width,
    goal_half_width,
    ball_radius,
    dt,
    friction,
    west_end_slip,
):
    """The ball's own update (soccerbots.md 6.1, steps 4 to 10). Moves ``ball`` and changes
    ``vel`` in place; robots are tried in SoccerBots' object order ``ids``. Returns the side that
    scored (0 west, 1 east) or -1."""
    mx, my = vel[0] * dt, vel[1] * dt
    qx, qy = ball[0] + mx, ball[1] + my
    # end walls beside the mouths, reflected from the old position
    if qx + ball_radius >= half_length and abs(qy) > goal_half_width:
        vel[0], mx = -abs(vel[0]), -abs(mx)
    elif (qx + ball_radius <= -half_length if west_end_slip else qx - ball_radius <= -half_length) and abs(
        qy
    ) > goal_half_width:
        vel[0], mx = abs(vel[0]), abs(mx)
    if qy + ball_radius >= half_width:
        vel[1], my = -abs(vel[1]), -abs(my)
    elif qy - ball_radius <= -half_width:
        vel[1], my = abs(vel[1]), abs(my)
    qx, qy = ball[0] + mx, ball[1] + my
    # the first obstacle the move would end in, corners before robots: the move is dropped
    hit = False
    for k in range(corners.shape[0]):
        if math.hypot(qx - corners[k, 0], qy - corners[k, 1]) <= corner_radius:
            _reflect(vel, qx, qy, corners[k, 0], corners[k, 1])
            hit = True
            break
    if not hit:
        for i in ids:
            if present[i] and math.hypot(qx - robots[i, 0], qy - robots[i, 1]) <= robot_radius:
                _reflect(vel, qx, qy, robots[i, 0], robots[i, 1])
                hit = True
                break
    if not hit:
        ball[0], ball[1] = qx, qy
    speed = math.hypot(vel[0], vel[1])
    if speed > 0.0:
        f = max(speed - friction * dt, 0.0) / speed
        vel[0] *= f
        vel[1] *= f
    if abs(ball[1]) < goal_half_width:
        if ball[0] > half_length:
            return 0
        if ball[0] < -half_length:
            return 1
    return -1


@njit(cache=True)
def robots_update(
    order,
    pos,
    heading,
    speed,
    active,
    present,
    cmd_heading,
    cmd_speed,
    ball,
    vel,
    corners,
    corner_radius,
    radius,
    half_length,
    half_width,
    slew,
    max_speed,
    dt,
    push_noise,
    noise,
):
    """Every robot's update in ``order`` (soccerbots.md 3 and 4.1): turn, move, walls, the
    cancelled move, the push. ``noise`` holds one uniform draw per robot, used by its push.
    Writes the robots' state, the ball's position and velocity in place; returns the index of
    the last robot that pushed the ball, or -1."""
    pusher = -1
    for i in order:
        if not present[i]:
            continue
        vx = vy = 0.0
        if active[i]:
            # SoccerBots' shortest turn: both angles into [0, 2pi), so a half turn keeps its sign
            turn = cmd_heading[i] % TWO_PI - heading[i] % TWO_PI
            if turn > math.pi:
                turn -= TWO_PI
            elif turn < -math.pi:
                turn += TWO_PI
            turn = min(max(turn, -slew), slew)
            heading[i] = (heading[i] + turn + math.pi) % TWO_PI - math.pi
            s = min(max(cmd_speed[i], 0.0), 1.0) * max_speed
            vx, vy = s * math.cos(heading[i]), s * math.sin(heading[i])
        px, py = pos[i, 0] + vx * dt, pos[i, 1] + vy * dt
        if px + radius > half_length or px - radius < -half_length:
            vx = 0.0
        if py + radius > half_width or py - radius < -half_width:
            vy = 0.0
        px, py = pos[i, 0] + vx * dt, pos[i, 1] + vy * dt
        blocked = False
        for k in range(corners.shape[0]):
            if math.hypot(px - corners[k, 0], py - corners[k, 1]) - corner_radius < radius:
                blocked = True
        for j in range(pos.shape[0]):
            if j != i and present[j] and math.hypot(px - pos[j, 0], py - pos[j, 1]) < 2.0 * radius:
                blocked = True
        full = math.hypot(vx, vy)
        if blocked:
            speed[i] = 0.0
        else:
            pos[i, 0], pos[i, 1] = px, py
            speed[i] = full
        # the push, from the intended centre even when the move was cancelled
        bx, by = ball[0] - px, ball[1] - py
        d = math.hypot(bx, by)
        if d < radius:
            ux, uy = (bx / d, by / d) if d > 0.0 else (1.0, 0.0)
            ball[0], ball[1] = px + radius * ux, py + radius * uy
            a = math.atan2(uy, ux) + push_noise * noise[i]
            vel[0], vel[1] = full * math.cos(a), full * math.sin(a)
            pusher = i
    return pusher


class RulesField(Field):
    """The field under SoccerBots' rules (module docstring)."""

    physics = "soccerbots"

    def __init__(self, config=None):
        super().__init__(config)
        self.corners = self.config.corner_centres

    def step(self, heading_cmd, speed_cmd, kick_cmd) -> StepEvents:
        c = self.config
        events = StepEvents()
        order = self.order()
        noise = self.rng.random(4 * self.n)  # one draw per kick and per push, in a fixed layout
        self._kick(order, kick_cmd, noise[2 * self.n :], events)

        before = self.ball_pos.copy()
        present = ~self.removed
        goal = ball_update(
            self.ball_pos,
            self.ball_vel,
            self.robot_pos,
            present,
            self._orders[0],
            self.corners,
            c.corner_radius,
            c.robot_radius,
            c.half_length,
            c.half_width,
            c.goal_half_width,
            c.ball_radius,
            c.dt,
            c.ball_friction,
            c.west_end_slip,
        )
        self.clock_steps += 1
        if goal >= 0:
            events.goal = WEST if goal == 0 else EAST
        self._restart(events, before)

        pusher = robots_update(
            order,
            self.robot_pos,
            self.heading,
            self.speed,
            self.active,
            present,
            np.asarray(heading_cmd, dtype=np.float64),
            np.asarray(speed_cmd, dtype=np.float64),
            self.ball_pos,
            self.ball_vel,
            self.corners,
            c.corner_radius,
            c.robot_radius,
            c.half_length,
            c.half_width,
            c.max_turn_rate * c.dt,
            c.max_speed,
            c.dt,
            c.push_noise,
            noise,
        )
        if pusher >= 0:
            events.pusher = self.last_toucher = int(pusher)
        self.cycle += 1
        if events.goal is not None:
            self.place_teams(kicking_side=1 - events.goal)  # the conceding team kicks off
        else:
            self._sync()
        return events
