"""A rigid-body field in pymunk: ``FieldConfig(physics="rigid")``.

For users who want momentum and restitution rather than SoccerBots' kinematic rules
(soccer_env/rules.py, the default). The ball is a disc of ``ball_radius`` with mass, robots are
heavy velocity-driven discs, walls and the shallow nets are thick static boxes, and each corner
arc is ``corner_segments`` chords. The restart rules (goal, shot clock, stall average) and the
kick-off placement are the field's own (field.py), the same as under SoccerBots' rules.

One step of 50 ms:
1. each robot's heading slews towards its command by at most ``max_turn_rate * dt``;
2. robots that asked to kick and can kick send the ball off at ``kick_speed``, turned
   counter-clockwise by ``U * kick_noise``; the last in update order wins;
3. each robot's velocity is set to its commanded speed along its heading, less the part that would
   take it into another robot (``drive``): robots never shove each other;
4. pymunk integrates ``substeps`` sub-steps; rolling friction slows the ball after each, and a goal
   counts the moment the ball's centre is past a goal line inside the mouth;
5. the rules: kick-off after a goal, the shot clock, the stall average of the ball's movement
   (here every movement counts: contact and the ball's own roll are one in a dynamics engine).
"""

from __future__ import annotations

import math

import numpy as np
import pymunk
from numba import njit

from soccer_env.field import EAST, WEST, Field, StepEvents
from soccer_env.kernels import wrap


@njit(cache=True)
def drive(pos, heading, speed, active, cmd_heading, cmd_speed, slew, max_speed, dt, diameter, vel):
    """Slew headings towards their commands (at most ``slew`` rad), set speeds and velocities,
    then keep robots from pushing into each other: the part of a robot's velocity that would take
    it into another robot beyond touching is removed (sharing the gap with a robot that closes in
    too), so it slides along the other robot as a frictionless heavy body would, but never shoves
    it. Writes ``heading``, ``speed`` (m/s, along the resulting velocity) and ``vel`` in place."""
    n = pos.shape[0]
    for i in range(n):
        if active[i]:
            turn = min(max(wrap(cmd_heading[i] - heading[i]), -slew), slew)
            heading[i] = wrap(heading[i] + turn)
            speed[i] = min(max(cmd_speed[i], 0.0), 1.0) * max_speed
        else:
            speed[i] = 0.0
        vel[i, 0] = speed[i] * math.cos(heading[i])
        vel[i, 1] = speed[i] * math.sin(heading[i])
    wanted = vel.copy()
    for i in range(n):
        if speed[i] == 0.0:
            continue
        for k in range(2 * n):  # twice round: a slide off one robot may lead into another
            j = k % n
            if j == i:
                continue
            dx, dy = pos[j, 0] - pos[i, 0], pos[j, 1] - pos[i, 1]
            dist = math.hypot(dx, dy)
            gap = dist - diameter
            if gap > 2.0 * max_speed * dt:  # too far apart to touch this step
                continue
            ux, uy = dx / dist, dy / dist
            closing = (vel[i, 0] * ux + vel[i, 1] * uy) * dt
            share = 0.5 if wanted[j, 0] * ux + wanted[j, 1] * uy < 0.0 else 1.0
            allowed = share * max(gap, 0.0)
            if closing > allowed:
                excess = (closing - allowed) / dt
                vel[i, 0] -= excess * ux
                vel[i, 1] -= excess * uy
        speed[i] = math.hypot(vel[i, 0], vel[i, 1])


class RigidField(Field):
    """The rigid-body field (module docstring). ``reset`` builds a fresh pymunk space."""

    physics = "rigid"
    kick_reach = property(lambda self: self.config.ball_radius)  # the ball is a disc here

    def __init__(self, config=None):
        super().__init__(config)
        self._velocities = np.zeros((2 * self.n, 2))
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
            body = pymunk.Body(c.robot_mass, math.inf)  # infinite moment: we set the heading
            shape = pymunk.Circle(body, c.robot_radius)
            shape.elasticity = c.ball_robot_elasticity
            shape.friction = 0.0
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
        c = self.config
        L, W = c.half_length, c.half_width
        cx, cy = c.corner_centre
        r = c.corner_radius
        if r * r < (L - cx) ** 2 or r * r < (W - cy) ** 2:
            raise ValueError(
                f"FieldConfig: corner_centre={c.corner_centre} with corner_radius={r} "
                f"does not cut the corners of a {2 * L} x {2 * W} m field"
            )
        # the arc meets the end wall (x = L) and the side wall (y = W)
        a0 = math.atan2(-math.sqrt(r * r - (L - cx) ** 2), L - cx)
        a1 = math.atan2(W - cy, -math.sqrt(r * r - (W - cy) ** 2))
        angles = np.linspace(a0, a1, c.corner_segments + 1)
        arc = [(cx + r * math.cos(a), cy + r * math.sin(a)) for a in angles]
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
    def step(self, heading_cmd, speed_cmd, kick_cmd) -> StepEvents:
        c = self.config
        events = StepEvents()
        order = self.order()
        # a robot kicks with what it sensed: the kick zone and the heading of the step's start
        kickers = [i for i in order if kick_cmd[i] and self.kickable[i]]
        kick_heading = self.heading.copy()
        velocities = self._velocities
        drive(
            self.robot_pos,
            self.heading,
            self.speed,
            self.active,
            np.asarray(heading_cmd, dtype=np.float64),
            np.asarray(speed_cmd, dtype=np.float64),
            c.max_turn_rate * c.dt,
            c.max_speed,
            c.dt,
            2 * c.robot_radius,
            velocities,
        )
        for i in kickers:  # each overwrites the last
            a = kick_heading[i] + c.kick_noise * self.rng.random()
            self.ball.velocity = (c.kick_speed * math.cos(a), c.kick_speed * math.sin(a))
        if kickers:
            events.kicker = self.last_toucher = int(kickers[-1])
            events.kicks = len(kickers)

        # circles are rotation-invariant, so the heading lives here and the bodies never turn
        for body, v in zip(self.robots, velocities.tolist()):
            body.velocity = v

        h = c.dt / c.substeps
        slow = c.ball_friction * h
        L, g = c.half_length, c.goal_half_width
        ball, step = self.ball, self.space.step
        before = self.ball_pos.copy()
        speed = math.hypot(*ball.velocity)
        for _ in range(c.substeps):
            step(h)
            vx, vy = ball.velocity
            s = math.hypot(vx, vy)
            if s > 0.0:
                # contacts may slow the ball or bring it up to a pusher's speed, never more: a ball
                # squeezed between a robot and a wall would otherwise shoot out faster than a kick
                speed = min(s, max(speed, c.max_speed)) - slow
                f = max(speed, 0.0) / s
                ball.velocity = (vx * f, vy * f)
                speed = max(speed, 0.0)
            x, y = ball.position
            if abs(x) > L and abs(y) < g:
                events.goal = WEST if x > 0 else EAST
                break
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
