"""The SoccerBots field in pymunk: bodies, motors, kicker and rules, with no PettingZoo in sight.

``Field`` is the simulation core shared by the PettingZoo env and ``play_match``. It works in the
absolute frame (+x east); robots 0..n-1 defend the west goal, n..2n-1 the east goal. Teams talk to
it in their own frame through ``sensing.py``.

One step of 50 ms:
1. each robot's heading slews towards its command by at most ``max_turn_rate * dt``;
2. robots that asked to kick and can kick send the ball off at ``kick_speed`` (with seeded noise);
3. each robot's velocity is set to its commanded speed along its heading;
4. pymunk integrates ``substeps`` sub-steps; rolling friction slows the ball after each, and a goal
   counts the moment the ball's centre is past a goal line inside the mouth;
5. the rules: kick-off after a goal, the shot clock, the stalled ball.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pymunk

from soccer_env import kernels
from soccer_env.config import FieldConfig

WEST, EAST = 0, 1
SIDES = ("west", "east")
#: x-sign that maps a side's own frame (own goal at -x) onto the absolute frame.
SIDE_SIGN = np.array([1.0, -1.0])


@dataclass
class StepEvents:
    """What happened in one step, for rewards, infos and statistics."""

    goal: int | None = None
    """Side (WEST or EAST) that scored, or None."""
    kicker: int | None = None
    """Robot index that kicked the ball this step, or None."""
    ball_reset: str | None = None
    """"shot_clock" or "stalled" when the ball was put back at the centre."""


def wrap_angle(a):
    """Angles into [-pi, pi)."""
    return (a + np.pi) % (2 * np.pi) - np.pi


class Field:
    """Physics and rules of one game. Build with a config; ``reset`` builds a fresh pymunk space."""

    def __init__(self, config: FieldConfig):
        self.config = config
        n = config.n_players
        self.n = n
        self.robot_pos = np.zeros((2 * n, 2))
        self.heading = np.zeros(2 * n)
        self.speed = np.zeros(2 * n)
        self.active = np.ones(2 * n, dtype=bool)
        self.removed = np.zeros(2 * n, dtype=bool)
        self._velocities = np.zeros((2 * n, 2))
        self.ball_pos = np.zeros(2)
        self.ball_vel = np.zeros(2)
        self.score = np.zeros(2, dtype=np.int64)
        self.cycle = 0
        self.last_toucher: int | None = None
        self.space: pymunk.Space | None = None

    # ------------------------------------------------------------------ building
    def reset(self, rng: np.random.Generator, kickoff_side: int = WEST) -> None:
        """A fresh space with both teams on their kick-off spots; ``kickoff_side`` kicks off."""
        c = self.config
        self.rng = rng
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
        ball_shape.elasticity = 1.0  # pymunk multiplies elasticities: walls 1, robots as configured
        ball_shape.friction = 0.0
        space.add(self.ball, ball_shape)
        self.score[:] = 0
        self.cycle = 0
        self.active[:] = True
        self.removed[:] = False
        self.last_toucher = None
        self.kickoff(kickoff_side)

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
                [(s * (L + d), -g - t), (s * (L + d + t), -g - t),
                 (s * (L + d + t), g + t), (s * (L + d), g + t)],  # net back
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

    # ------------------------------------------------------------------ placing
    def kickoff(self, kicking_side: int) -> None:
        """All robots to their kick-off spots facing the opponents' goal; the ball to the centre."""
        c = self.config
        spots = {True: np.array(c.kickoff_spots), False: np.array(c.receive_spots)}
        for side in (WEST, EAST):
            own = spots[side == kicking_side][: self.n].copy()
            own[:, 0] *= SIDE_SIGN[side]
            facing = 0.0 if side == WEST else math.pi
            for k in range(self.n):
                i = side * self.n + k
                if self.removed[i]:
                    continue
                body = self.robots[i]
                body.position = tuple(own[k])
                body.velocity = (0.0, 0.0)
                self.heading[i] = facing
        self.speed[:] = 0.0
        self.centre_ball()

    def centre_ball(self) -> None:
        """Ball at the centre at rest; restarts the shot clock and the stall filter."""
        self.ball.position = (0.0, 0.0)
        self.ball.velocity = (0.0, 0.0)
        self.shot_clock_start = self.cycle
        self.stall_sum = self.config.stall_initial
        self._read_state()

    def place_robot(self, robot: int, position, heading: float) -> None:
        """Put a robot somewhere at rest (for set pieces, tests and pictures)."""
        if self.removed[robot]:
            raise ValueError(f"robot {robot} was removed from the game; it cannot be placed")
        body = self.robots[robot]
        body.position = (float(position[0]), float(position[1]))
        body.velocity = (0.0, 0.0)
        self.heading[robot] = heading
        self.speed[robot] = 0.0
        self._read_state()

    def place_ball(self, position, velocity=(0.0, 0.0)) -> None:
        """Put the ball somewhere with some velocity; the stall filter starts afresh."""
        self.ball.position = (float(position[0]), float(position[1]))
        self.ball.velocity = (float(velocity[0]), float(velocity[1]))
        self.stall_sum = self.config.stall_initial
        self._read_state()

    def disable(self, robot: int, remove: bool = False) -> None:
        """Stop a robot for the rest of the game. It stays on the field as an obstacle or, with
        ``remove``, leaves it: its body goes out of the space and waits on its team's bench,
        ``bench_gap`` outside the south wall, too far for any robot's avoidance or the ball's
        touch to reach it, while every distance to it stays finite."""
        self.active[robot] = False
        if remove and not self.removed[robot]:
            self.removed[robot] = True
            body = self.robots[robot]
            self.space.remove(body, *body.shapes)
            c, (side, k) = self.config, divmod(robot, self.n)
            spacing = 2.5 * c.robot_radius  # benched robots side by side in their own half
            body.position = (-SIDE_SIGN[side] * spacing * (k + 1), -(c.half_width + c.bench_gap))
            body.velocity = (0.0, 0.0)
            self._read_state()

    # ------------------------------------------------------------------ sensing helpers
    def can_kick(self) -> np.ndarray:
        """(2n,) bool: the ball's centre is within the kick zone of the point ahead on each rim."""
        c = self.config
        out = np.empty(2 * self.n, dtype=bool)
        kernels.kickable(self.robot_pos, self.heading, self.ball_pos, self.active, c.robot_radius,
                         c.kick_zone, out)
        return out

    def _read_state(self) -> None:
        self.robot_pos[:] = [body.position for body in self.robots]
        self.ball_pos[:] = self.ball.position
        self.ball_vel[:] = self.ball.velocity
        self.kickable = self.can_kick()

    # ------------------------------------------------------------------ stepping
    def step(self, heading_cmd: np.ndarray, speed_cmd: np.ndarray, kick_cmd: np.ndarray) -> StepEvents:
        """Advance one step. Commands are (2n,) arrays in the absolute frame: heading (rad),
        speed fraction in [0, 1], kick (bool). Disabled robots ignore theirs."""
        c = self.config
        events = StepEvents()
        # a robot kicks with what it sensed: the kick zone and the heading of the step's start
        kickers = np.flatnonzero(kick_cmd & self.kickable)
        kick_heading = self.heading[kickers]
        velocities = self._velocities
        kernels.drive(self.robot_pos, self.heading, self.speed, self.active,
                      np.asarray(heading_cmd, dtype=np.float64), np.asarray(speed_cmd, dtype=np.float64),
                      c.max_turn_rate * c.dt, c.max_speed, c.dt, 2 * c.robot_radius, velocities)

        if kickers.size:
            # of several robots able to kick at once, the one nearest the ball
            j = 0 if kickers.size == 1 else int(np.argmin(np.sum(
                (self.robot_pos[kickers] - self.ball_pos) ** 2, axis=1)))
            k = int(kickers[j])
            a = kick_heading[j] + self.rng.uniform(-c.kick_noise, c.kick_noise)
            self.ball.velocity = (c.kick_speed * math.cos(a), c.kick_speed * math.sin(a))
            events.kicker = k
            self.last_toucher = k

        # circles are rotation-invariant, so the heading lives here and the bodies never turn
        for body, v in zip(self.robots, velocities.tolist()):
            body.velocity = v

        h = c.dt / c.substeps
        slow = c.ball_friction * h
        L, g = c.half_length, c.goal_half_width
        ball, step = self.ball, self.space.step
        x0, y0 = self.ball_pos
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
        self._read_state()
        self._note_toucher()

        if events.goal is not None:
            self.score[events.goal] += 1
            self.kickoff(kicking_side=1 - events.goal)  # the conceding team kicks off
            return events
        self.stall_sum = c.stall_decay * self.stall_sum + math.hypot(x - x0, y - y0)
        if (self.cycle - self.shot_clock_start) * c.dt >= c.shot_clock:
            events.ball_reset = "shot_clock"
        elif self.stall_sum < c.stall_threshold and x * x + y * y > c.stall_threshold**2:
            events.ball_reset = "stalled"
        if events.ball_reset:
            self.centre_ball()
        return events

    def step_teams(self, west: np.ndarray, east: np.ndarray) -> StepEvents:
        """Advance one step from each side's (n, 3) motor commands in its own frame (teams/base.py)."""
        cmd = np.concatenate([west, east]).astype(np.float64)
        heading = np.pi * cmd[:, 0]
        heading[self.n:] = np.pi - heading[self.n:]  # the east team's frame is the mirror image
        return self.step(heading, cmd[:, 1], cmd[:, 2] >= 0.5)

    def toucher(self) -> int | None:
        """The robot touching the ball now (its rim within 2 mm of the ball; the nearest), or None."""
        c = self.config
        i = kernels.nearest_within(self.robot_pos, self.ball_pos, c.robot_radius + c.ball_radius + 0.002)
        return int(i) if i >= 0 else None

    def _note_toucher(self) -> None:
        i = self.toucher()
        if i is not None:
            self.last_toucher = i
