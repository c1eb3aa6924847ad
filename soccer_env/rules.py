"""SoccerBots' own rules: the field's default physics, ``FieldConfig(physics="soccerbots")``.

SoccerBots (TeamBots 2.0e) is not a dynamics engine: nothing has mass or momentum, and every rule
is a kinematic test on a proposed position. This module implements those rules directly, in
SoccerBots' order (docs/rules.md, One step to Restarts), as two compiled kernels over the 10 robots
and the ball. One step of 50 ms:

1. **Controllers' kicks** (docs/rules.md, The kick): each robot that asked to kick and can kick,
   in update order, sets the ball's velocity to ``kick_speed`` along its current heading, turned
   counter-clockwise by ``U * kick_noise``; the last one wins.
2. **The ball** (``ball_update``; docs/rules.md, The ball): it moves ``v * dt``, reflected from its
   old position by the end walls beside the mouths and by the side walls (the ball's radius counts
   here); a move that would end within a corner circle or within ``robot_radius`` of a robot's
   centre is dropped and the velocity reflected specularly at full speed; friction; the goal test;
   then the shot clock and the stall average of the ball's own movement (``Field._restart``).
3. **Robots, one by one** (``robots_update``; docs/rules.md, Robots and Pushes), each against the
   robots before it at their new places and those after it at their old ones: turn by at most
   ``max_turn_rate * dt``, move along the new heading, drop the axis of the move that would put the
   rim past a wall, cancel the whole move if the new centre would come within ``2 * robot_radius``
   of another robot or ``robot_radius`` of a corner circle; then, from its *intended* centre (even
   when the move was cancelled), push a ball whose centre is within ``robot_radius`` out to the
   rim, with the robot's full speed along the line from that centre, turned by ``U * push_noise``.
4. After a goal, every robot to its kick-off spot (the conceding team kicking off).

To a robot the ball is a point; its radius counts only against walls and goal lines. The update
order is SoccerBots' (players 1, 2, 3, 4, 0 of the west team, then of the east team) or, with
``update_order="alternate"``, the east team first on odd steps.
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.field import EAST, WEST, Ball, Commands, Field, Robots, StepEvents
from soccer_env.geometry import TAU, wrap
from soccer_env.jit import njit


@njit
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


@njit
def ball_update(ball, robots, ids, k):
    """The ball's own update (docs/rules.md, The ball's update, in order: steps 4 to 10). Moves
    ``ball.pos`` and changes ``ball.vel`` in place; robots are tried in SoccerBots' object order
    ``ids``. Returns the side that scored (0 west, 1 east) or -1."""
    vel = ball.vel
    mx, my = vel[0] * k.dt, vel[1] * k.dt
    qx, qy = ball.pos[0] + mx, ball.pos[1] + my
    # end walls beside the mouths, reflected from the old position
    west_wall = (
        qx + k.ball_radius <= -k.half_length if k.west_end_slip else qx - k.ball_radius <= -k.half_length
    )
    if qx + k.ball_radius >= k.half_length and abs(qy) > k.goal_half_width:
        vel[0], mx = -abs(vel[0]), -abs(mx)
    elif west_wall and abs(qy) > k.goal_half_width:
        vel[0], mx = abs(vel[0]), abs(mx)
    if qy + k.ball_radius >= k.half_width:
        vel[1], my = -abs(vel[1]), -abs(my)
    elif qy - k.ball_radius <= -k.half_width:
        vel[1], my = abs(vel[1]), abs(my)
    qx, qy = ball.pos[0] + mx, ball.pos[1] + my
    # the first obstacle the move would end in, corners before robots: the move is dropped
    hit = False
    for c in range(k.corners.shape[0]):
        if math.hypot(qx - k.corners[c, 0], qy - k.corners[c, 1]) <= k.corner_radius:
            _reflect(vel, qx, qy, k.corners[c, 0], k.corners[c, 1])
            hit = True
            break
    if not hit:
        for i in ids:
            near = math.hypot(qx - robots.pos[i, 0], qy - robots.pos[i, 1]) <= k.robot_radius
            if robots.present[i] and near:
                _reflect(vel, qx, qy, robots.pos[i, 0], robots.pos[i, 1])
                hit = True
                break
    if not hit:
        ball.pos[0], ball.pos[1] = qx, qy
    speed = math.hypot(vel[0], vel[1])
    if speed > 0.0:
        f = max(speed - k.friction * k.dt, 0.0) / speed
        vel[0] *= f
        vel[1] *= f
    if abs(ball.pos[1]) < k.goal_half_width:
        if ball.pos[0] > k.half_length:
            return 0
        if ball.pos[0] < -k.half_length:
            return 1
    return -1


@njit
def robots_update(order, robots, commands, ball, noise, k):
    """Every robot's update in ``order`` (docs/rules.md, Robots; Pushes): turn, move, walls, the
    cancelled move, the push. ``noise`` holds one uniform draw per robot, used by its push.
    Writes the robots' state, the ball's position and velocity in place; returns the index of
    the last robot that pushed the ball, or -1."""
    pos, heading, R = robots.pos, robots.heading, k.robot_radius
    slew = k.max_turn_rate * k.dt
    pusher = -1
    for i in order:
        if not robots.present[i]:
            continue
        vx = vy = 0.0
        if robots.active[i]:
            # SoccerBots' shortest turn: both angles into [0, 2pi), so a half turn keeps its sign
            turn = commands.heading[i] % TAU - heading[i] % TAU
            if turn > math.pi:
                turn -= TAU
            elif turn < -math.pi:
                turn += TAU
            turn = min(max(turn, -slew), slew)
            heading[i] = wrap(heading[i] + turn)
            s = min(max(commands.speed[i], 0.0), 1.0) * k.max_speed
            vx, vy = s * math.cos(heading[i]), s * math.sin(heading[i])
        px, py = pos[i, 0] + vx * k.dt, pos[i, 1] + vy * k.dt
        if px + R > k.half_length or px - R < -k.half_length:
            vx = 0.0
        if py + R > k.half_width or py - R < -k.half_width:
            vy = 0.0
        px, py = pos[i, 0] + vx * k.dt, pos[i, 1] + vy * k.dt
        blocked = False
        for c in range(k.corners.shape[0]):
            if math.hypot(px - k.corners[c, 0], py - k.corners[c, 1]) - k.corner_radius < R:
                blocked = True
        for j in range(pos.shape[0]):
            if j != i and robots.present[j] and math.hypot(px - pos[j, 0], py - pos[j, 1]) < 2.0 * R:
                blocked = True
        full = math.hypot(vx, vy)
        if blocked:
            robots.speed[i] = 0.0
        else:
            pos[i, 0], pos[i, 1] = px, py
            robots.speed[i] = full
        # the push, from the intended centre even when the move was cancelled
        bx, by = ball.pos[0] - px, ball.pos[1] - py
        d = math.hypot(bx, by)
        if d < R:
            ux, uy = (bx / d, by / d) if d > 0.0 else (1.0, 0.0)
            ball.pos[0], ball.pos[1] = px + R * ux, py + R * uy
            a = math.atan2(uy, ux) + k.push_noise * noise[i]
            ball.vel[0], ball.vel[1] = full * math.cos(a), full * math.sin(a)
            pusher = i
    return pusher


class RulesField(Field):
    """The field under SoccerBots' rules (module docstring)."""

    def step(self, heading_cmd, speed_cmd, kick_cmd) -> StepEvents:
        events = StepEvents()
        order = self.order()
        noise = self.rng.random(4 * self.n)  # one draw per kick and per push, in a fixed layout
        self._kick(order, kick_cmd, noise[2 * self.n :], events)

        before = self.ball_pos.copy()
        robots = Robots(self.robot_pos, self.heading, self.speed, self.active, ~self.removed)
        ball = Ball(self.ball_pos, self.ball_vel)
        goal = ball_update(ball, robots, self._orders[0], self.constants)
        self.clock_steps += 1
        if goal >= 0:
            events.goal = WEST if goal == 0 else EAST
        self._restart(events, before)

        commands = Commands(np.asarray(heading_cmd, np.float64), np.asarray(speed_cmd, np.float64))
        pusher = robots_update(order, robots, commands, ball, noise, self.constants)
        if pusher >= 0:
            events.pusher = self.last_toucher = int(pusher)
        self.cycle += 1
        if events.goal is not None:
            self.place_teams(kicking_side=1 - events.goal)  # the conceding team kicks off
        else:
            self._sync()
        return events
