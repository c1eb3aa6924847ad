"""The field: the state of one game and what every physics shares, with no PettingZoo in sight.

``Field`` is the simulation core of the PettingZoo env and ``play_match``; each physics is a
subclass, and ``engines.make_field(config)`` builds the one ``config.physics`` names (the table is
in engines.py), so nothing above the field knows which one runs. Both work in the absolute frame (+x east): robots 0..4 defend the west goal, 5..9 the east goal.
Teams talk to the field in their own frame through ``sensing.py``. Both keep the same state arrays
(below), apply the same restart rules (goal, shot clock, stall) and place robots the same way;
each engine implements ``step`` and its own geometry.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from soccer_env import kernels
from soccer_env.config import N_PLAYERS, FieldConfig
from soccer_env.geometry import wrap

WEST, EAST = 0, 1
SIDES = ("west", "east")
#: x-sign that maps a side's own frame (own goal at -x) onto the absolute frame.
SIDE_SIGN = np.array([1.0, -1.0])
#: SoccerBots' update order within a team: players 1, 2, 3, 4, then the goalie, 0.
TEAM_ORDER = (1, 2, 3, 4, 0)


class Robots(NamedTuple):
    """The field's robot arrays, as the kernels change them in place (absolute frame)."""

    pos: np.ndarray
    heading: np.ndarray
    speed: np.ndarray
    active: np.ndarray
    present: np.ndarray
    """Not removed from the game: a disabled robot still present is an obstacle."""


class Ball(NamedTuple):
    pos: np.ndarray
    vel: np.ndarray


class Commands(NamedTuple):
    """Every robot's commanded heading (rad, absolute) and speed fraction."""

    heading: np.ndarray
    speed: np.ndarray


@dataclass
class StepEvents:
    """What happened in one step, for rewards, infos and statistics."""

    goal: int | None = None
    """Side (WEST or EAST) that scored, or None."""
    kicker: int | None = None
    """Robot index that kicked the ball this step (the last one, if several did), or None."""
    kicks: int = 0
    """How many robots kicked the ball this step (each kick overwrites the one before)."""
    ball_reset: str | None = None
    """"shot_clock" or "stalled" when the ball was put back at the centre."""
    pusher: int | None = None
    """Robot index that pushed the ball last this step, or None (the rigid physics: the robot
    touching it)."""


class Field:
    """Physics and rules of one game, what every engine shares; ``reset`` starts a game.

    State, in the absolute frame: ``robot_pos`` (10, 2), ``heading`` (10,) in [-pi, pi),
    ``speed`` (10,) m/s, ``active`` and ``removed`` (10,) bool, ``ball_pos`` and ``ball_vel``
    (2,), ``score`` (2,) west and east, ``cycle``, ``last_toucher``, ``kickable`` (10,) bool,
    ``stall_sum`` (the stall average, m) and ``clock_steps`` (ball updates since the shot clock
    last started).
    """

    def __init__(self, config: FieldConfig | None = None):
        self.config = config = config or FieldConfig()
        self.constants = config.constants
        self.n = n = N_PLAYERS
        self.robot_pos = np.zeros((2 * n, 2))
        self.heading = np.zeros(2 * n)
        self.speed = np.zeros(2 * n)
        self.active = np.ones(2 * n, dtype=bool)
        self.removed = np.zeros(2 * n, dtype=bool)
        self.ball_pos = np.zeros(2)
        self.ball_vel = np.zeros(2)
        self.score = np.zeros(2, dtype=np.int64)
        self.cycle = 0
        self.last_toucher: int | None = None
        self.kickable = np.zeros(2 * n, dtype=bool)
        self.stall_sum = 0.0
        self.clock_steps = 0
        self.statics: dict = {}  # the teams' per-game shared memory (TeamView.statics)
        self.rng = np.random.default_rng(0)
        self._shot_clock_steps = round(config.shot_clock / config.dt)
        west = np.array(TEAM_ORDER)
        self._orders = (np.concatenate([west, west + n]), np.concatenate([west + n, west]))

    # ------------------------------------------------------------------ building
    def reset(self, rng: np.random.Generator, kickoff_side: int = WEST) -> None:
        """A new game: both teams on their spots, ``kickoff_side`` kicking off (SoccerBots: west),
        the ball at rest at the centre, the stall average 0 and the shot clock full."""
        self.rng = rng
        self.score[:] = 0
        self.cycle = 0
        self.active[:] = True
        self.removed[:] = False
        self.last_toucher = None
        self.stall_sum = 0.0
        self.statics = {}
        self._build()
        self.kickoff(kickoff_side)

    def _build(self) -> None:
        """Engine hook: make the world of a new game (the rigid physics builds its space)."""

    # ------------------------------------------------------------------ placing
    def spots(self, kicking_side: int) -> tuple[np.ndarray, np.ndarray]:
        """(10, 2) absolute spots and (10,) headings of a kick-off by ``kicking_side``: the
        kicking team on its kick-off spots, the other on its receiving spots, every robot facing
        the centre of the goal it attacks."""
        c = self.config
        pos = np.empty((2 * self.n, 2))
        for side in (WEST, EAST):
            own = np.array(c.kickoff_spots if side == kicking_side else c.receive_spots, float)
            own[:, 0] *= SIDE_SIGN[side]
            pos[side * self.n : (side + 1) * self.n] = own
        goal_x = np.repeat([c.half_length, -c.half_length], self.n)
        return pos, np.arctan2(-pos[:, 1], goal_x - pos[:, 0])

    def kickoff(self, kicking_side: int) -> None:
        """Every robot still in the game to its spot (``spots``), the ball to the centre."""
        self.place_teams(kicking_side)
        self.centre_ball()

    def place_teams(self, kicking_side: int) -> None:
        """Every robot still in the game to its spot of a kick-off by ``kicking_side``, at rest.
        After a goal this is all that happens to the robots: the ball is already at the centre."""
        pos, heading = self.spots(kicking_side)
        keep = ~self.removed
        self.robot_pos[keep] = pos[keep]
        self.heading[keep] = heading[keep]
        self.speed[:] = 0.0
        self._sync()

    def centre_ball(self) -> None:
        """The ball to the centre at rest and the shot clock restarted; the stall average stays."""
        self._centre()
        self._sync()

    def _centre(self) -> None:
        """``centre_ball`` inside a step, whose end brings the engine and the sensing up to date."""
        self.ball_pos[:] = 0.0
        self.ball_vel[:] = 0.0
        self.clock_steps = 0

    def place_robot(self, robot: int, position, heading: float) -> None:
        """Put a robot somewhere at rest (for set pieces, tests and pictures)."""
        if self.removed[robot]:
            raise ValueError(f"robot {robot} was removed from the game; it cannot be placed")
        self.robot_pos[robot] = (float(position[0]), float(position[1]))
        self.heading[robot] = float(wrap(float(heading)))
        self.speed[robot] = 0.0
        self._sync()

    def place_ball(self, position, velocity=(0.0, 0.0), stall_sum: float | None = None) -> None:
        """Put the ball somewhere with some velocity; ``stall_sum`` sets the stall average (by
        default it is left as it is, as SoccerBots never resets it)."""
        self.ball_pos[:] = (float(position[0]), float(position[1]))
        self.ball_vel[:] = (float(velocity[0]), float(velocity[1]))
        if stall_sum is not None:
            self.stall_sum = float(stall_sum)
        self._sync()

    def disable(self, robot: int, remove: bool = False) -> None:
        """Stop a robot for the rest of the game. It stays on the field as a standing obstacle or,
        with ``remove``, leaves it and waits on its team's bench, ``bench_gap`` outside the south
        wall, out of every robot's and the ball's reach, while every distance to it stays finite."""
        self.active[robot] = False
        self.speed[robot] = 0.0
        if remove and not self.removed[robot]:
            self.removed[robot] = True
            c, (side, k) = self.config, divmod(robot, self.n)
            spacing = 2.5 * c.robot_radius  # benched robots side by side in their own half
            self.robot_pos[robot] = (-SIDE_SIGN[side] * spacing * (k + 1), -(c.half_width + c.bench_gap))
            self._sync()

    def _sync(self) -> None:
        """Engine hook: the state arrays were changed from outside ``step``."""
        self.kickable = self.can_kick()

    # ------------------------------------------------------------------ sensing helpers
    def can_kick(self) -> np.ndarray:
        """(10,) bool: the ball's centre is within the kick zone of each robot's kick spot, the
        point ``FieldConfig.touching`` straight ahead of its centre."""
        c = self.config
        out = np.empty(2 * self.n, dtype=bool)
        kernels.kickable(
            self.robot_pos,
            self.heading,
            self.ball_pos,
            self.active,
            c.touching,
            c.kick_zone,
            out,
        )
        return out

    def toucher(self) -> int | None:
        """The robot touching the ball now (its rim within 2 mm of the ball; the nearest), or None."""
        c = self.config
        reach = c.touching + 0.002
        i = kernels.nearest_within(self.robot_pos, self.ball_pos, reach, self.removed)
        return int(i) if i >= 0 else None

    # ------------------------------------------------------------------ stepping
    def step(self, heading_cmd: np.ndarray, speed_cmd: np.ndarray, kick_cmd: np.ndarray) -> StepEvents:
        """Advance one step. Commands are (10,) arrays in the absolute frame: heading (rad),
        speed fraction in [0, 1], kick (bool: the robot kicks if it can). Disabled robots
        ignore theirs."""
        raise NotImplementedError

    def step_teams(self, west: np.ndarray, east: np.ndarray) -> StepEvents:
        """Advance one step from each side's (5, 3) motor commands in its own frame (teams/base.py)."""
        cmd = np.concatenate([west, east]).astype(np.float64)
        heading = np.pi * cmd[:, 0]
        heading[self.n :] = np.pi - heading[self.n :]  # the east team's frame is the mirror image
        return self.step(heading, cmd[:, 1], cmd[:, 2] >= 0.5)

    def order(self) -> np.ndarray:
        """The robots in this step's update order, which is also the order of kicks: SoccerBots'
        players 1, 2, 3, 4, 0 of the west team, then of the east team; with
        ``update_order="alternate"`` the east team first on odd steps."""
        return self._orders[self.config.update_order == "alternate" and self.cycle % 2 == 1]

    def _kick(self, order: np.ndarray, kick_cmd: np.ndarray, noise: np.ndarray, events: StepEvents) -> bool:
        """The controllers' kicks, in update order: each robot that asked to kick and can kick sets
        the ball's velocity to ``kick_speed`` along its heading, turned counter-clockwise by
        ``noise[i] * kick_noise``; each overwrites the last. True if any robot kicked."""
        c = self.config
        kickers = [i for i in order if kick_cmd[i] and self.kickable[i]]
        for i in kickers:
            a = self.heading[i] + c.kick_noise * noise[i]
            self.ball_vel[:] = (c.kick_speed * math.cos(a), c.kick_speed * math.sin(a))
        if kickers:
            events.kicker = self.last_toucher = int(kickers[-1])
            events.kicks = len(kickers)
        return bool(kickers)

    def _restart(self, events: StepEvents, before: np.ndarray) -> None:
        """The rules at the end of the ball's own update, in SoccerBots' order: a goal (already
        in ``events``) or the shot clock put the ball at the centre; then the stall average takes
        the ball's movement in this update (``before`` is where it started, so a teleport counts
        and pushes, made outside the ball's update, never do), and under the threshold the ball
        goes to the centre, which also restarts the shot clock."""
        c = self.config
        if events.goal is not None:
            self.score[events.goal] += 1
            self._centre()
        elif self.clock_steps > self._shot_clock_steps:
            events.ball_reset = "shot_clock"
            self._centre()
        self.stall_sum = c.stall_decay * self.stall_sum + math.hypot(*(self.ball_pos - before))
        if self.stall_sum < c.stall_threshold:
            if events.goal is None and events.ball_reset is None and self.ball_pos.any():
                events.ball_reset = "stalled"
            self._centre()

    # ------------------------------------------------------------------ branching a game
    def snapshot(self) -> dict:
        """Everything the next steps depend on (state, engine objects, the generator's state),
        as a picklable dict that ``restore`` takes. One deep copy, so objects that refer to each
        other (the rigid physics' bodies and space) still do in the copy."""
        state = copy.deepcopy(
            {k: v for k, v in self.__dict__.items() if k not in ("config", "constants", "rng")}
        )
        state["rng_state"] = copy.deepcopy(self.rng.bit_generator.state)
        return state

    def restore(self, snapshot: dict) -> None:
        """Go back to a ``snapshot`` of a field with the same config; the snapshot stays usable."""
        state = copy.deepcopy(snapshot)
        self.rng.bit_generator.state = state.pop("rng_state")
        self.__dict__.update(state)
