"""The one configuration object of the field: every SoccerBots number, typed and documented.

Units are metres, seconds and radians. The origin is the centre of the field and +x points at the
east goal. Defaults are the facts of SoccerBots (TeamBots 2.0e); see docs/env.md for where each
comes from and which ones are our choices.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

#: Kick-off spots of the team that defends the *west* goal, in its own frame (its own goal at -x).
#: SoccerBots lists the east team's spots; the west team uses them with x negated, which in a
#: team's own frame (see sensing.py) gives the same spots for both teams.
KICKOFF_SPOTS = (
    (-1.2, 0.0),
    (-0.5, 0.0),
    (-0.15, 0.5),
    (-0.15, 0.0),
    (-0.15, -0.5),
)
RECEIVE_SPOTS = (
    (-1.2, 0.0),
    (-0.5, 0.25),
    (-0.15, 0.5),
    (-0.5, -0.25),
    (-0.15, -0.5),
)


#: Players per team. Five is the game (the paper's 33-value state, the teams' numbering, the
#: kick-off spots), so it is a constant, not a knob.
N_PLAYERS = 5

PHYSICS = ("soccerbots", "rigid")
UPDATE_ORDERS = ("west_first", "alternate")


class Constants(NamedTuple):
    """A FieldConfig's numbers as the compiled kernels read them, by name: built once
    (``FieldConfig.constants``) and passed as one argument, so no two can be swapped."""

    half_length: float
    half_width: float
    goal_half_width: float
    corners: np.ndarray
    """(4, 2) the corner circles' centres (``FieldConfig.corner_centres``)."""
    corner_radius: float
    robot_radius: float
    ball_radius: float
    touching: float
    kick_zone: float
    max_speed: float
    max_turn_rate: float
    dt: float
    friction: float
    push_noise: float
    west_end_slip: bool


@dataclass(frozen=True)
class FieldConfig:
    """Geometry, robots, ball, time and rules of the field.

    Every number has SoccerBots' value as its default (soccerbots.md); the fields marked "rigid"
    are read only by the rigid-body physics, those marked "ours" are our choices (docs/env.md).
    Every field is validated: a bad value raises ValueError naming it and the expected range.
    """

    # --- physics --------------------------------------------------------------------------------
    physics: str = "soccerbots"
    """"soccerbots": SoccerBots' own kinematic rules (soccer_env/rules.py); "rigid": a pymunk
    rigid-body field with momentum and restitution (soccer_env/rigid.py)."""
    update_order: str = "west_first"
    """Who acts and moves first in a step. "west_first" is SoccerBots' order, in which the east
    team, updated last, wins contested pushes and kicks (games alternate ends to even it out);
    "alternate" swaps the teams every step, which favours neither end but lets two robots nose
    to nose over the centre spot hold the ball there for minutes (docs/env.md)."""
    west_end_slip: bool = False
    """SoccerBots' west end wall reflects the ball 4 cm deeper than the east one (a sign slip,
    soccerbots.md 6.2); True reproduces it (ours: off, so the two ends are the same). A rule of
    the soccerbots physics only."""

    # --- geometry -------------------------------------------------------------------------------
    half_length: float = 1.37
    """Half the length of the playing area inside the walls (x in [-1.37, 1.37])."""
    half_width: float = 0.7625
    """Half the width of the playing area (y in [-0.7625, 0.7625])."""
    goal_half_width: float = 0.25
    """Half the width of each goal mouth (a goal needs abs(y) < 0.25 at the line)."""
    corner_radius: float = 1.0
    """Radius of the circle that cuts each corner."""
    corner_centre: tuple[float, float] = (2.047, 1.4396)
    """Centre of the north-east corner circle; the other three are its mirror images."""
    goal_depth: float = 0.10
    """Depth of the shallow net behind each goal line (rigid; SoccerBots has none)."""
    corner_segments: int = 6
    """Straight pieces approximating each corner arc (rigid)."""

    # --- robots ---------------------------------------------------------------------------------
    robot_radius: float = 0.06
    max_speed: float = 0.30
    """Top speed along the heading, m/s."""
    max_turn_rate: float = 2 * math.pi
    """Heading slew limit, rad/s."""
    kick_zone: float = 0.02
    """A robot can kick when the ball's centre is within this of its kick spot: the point on its
    rim straight ahead (with the rigid physics, where the ball is a disc, the point where the
    centre of a ball touching its front lies)."""
    kick_speed: float = 0.5
    """A kick sets the ball's speed to this, along the robot's heading."""
    kick_noise: float = 0.1
    """A kick's direction turns counter-clockwise by U * kick_noise rad, U uniform in [0, 1)."""
    push_noise: float = 0.1
    """The same for every push of the ball by a robot (soccerbots; the rigid physics' contacts
    have no noise)."""
    bench_gap: float = 0.3
    """A robot removed from the game waits this far outside the south wall, out of every robot's
    reach (ours: the observations' y range extends down to it)."""

    # --- ball -----------------------------------------------------------------------------------
    ball_radius: float = 0.02
    """Counts against walls and goal lines only: to a robot the ball is a point (soccerbots)."""
    ball_friction: float = 0.10
    """Rolling friction as a linear deceleration, m/s^2."""
    ball_mass: float = 0.046
    """A golf ball's mass (rigid)."""
    ball_wall_elasticity: float = 1.0
    """Restitution of the ball against walls (rigid; SoccerBots' walls are elastic)."""
    ball_robot_elasticity: float = 0.0
    """Restitution of the ball against robots (rigid): 0 lets a moving robot push the ball at its
    own speed and a standing one trap it."""

    # --- time -----------------------------------------------------------------------------------
    dt: float = 0.05
    """One step: every controller acts once per 50 ms."""
    substeps: int = 4
    """Physics sub-steps per step, so nothing tunnels at any reachable speed (rigid)."""
    max_cycles: int = 12_001
    """Steps per game: SoccerBots plays 12,001 steps in a ten-minute game."""

    # --- rules ----------------------------------------------------------------------------------
    shot_clock: float = 60.0
    """Seconds without a restart before the ball is put back at the centre (robots stay)."""
    stall_decay: float = 0.9
    """Per-step decay of the stall average of the ball's own movement."""
    stall_threshold: float = 0.01
    """The ball is put back at the centre whenever the stall average is under 1 cm."""
    kickoff_spots: tuple[tuple[float, float], ...] = KICKOFF_SPOTS
    receive_spots: tuple[tuple[float, float], ...] = RECEIVE_SPOTS

    def __post_init__(self) -> None:
        problems = []

        def need(name: str, ok: bool, expected: str) -> None:
            if not ok:
                problems.append(f"{name}={getattr(self, name)!r} (expected {expected})")

        def real(name: str, lo: float, hi: float = math.inf, lo_open: bool = True) -> None:
            v = getattr(self, name)
            ok = (
                isinstance(v, (int, float))
                and not isinstance(v, bool)
                and math.isfinite(v)
                and (lo < v if lo_open else lo <= v)
                and v <= hi
            )
            need(name, ok, f"a finite number in {'(' if lo_open else '['}{lo}, {hi}]")

        def whole(name: str, lo: int, hi: int) -> None:
            v = getattr(self, name)
            need(
                name,
                isinstance(v, int) and not isinstance(v, bool) and lo <= v <= hi,
                f"a whole number in [{lo}, {hi}]",
            )

        need("physics", self.physics in PHYSICS, f"one of {PHYSICS}")
        need("update_order", self.update_order in UPDATE_ORDERS, f"one of {UPDATE_ORDERS}")
        need(
            "west_end_slip",
            isinstance(self.west_end_slip, bool) and not (self.west_end_slip and self.physics == "rigid"),
            "True or False; True only with physics='soccerbots'",
        )
        real("half_length", 0.5, 10.0)
        real("half_width", 0.3, 10.0)
        real("goal_half_width", 0.0, 0.9 * self.half_width if math.isfinite(self.half_width) else 0)
        real("corner_radius", 0.0, 100.0, lo_open=False)
        pair = self.corner_centre
        need(
            "corner_centre",
            isinstance(pair, tuple)
            and len(pair) == 2
            and all(isinstance(v, (int, float)) and math.isfinite(v) for v in pair),
            "a pair of finite numbers",
        )
        real("goal_depth", 0.0, 1.0)
        whole("corner_segments", 1, 64)
        real("robot_radius", 0.0, 0.2)
        real("max_speed", 0.0, 10.0)
        real("max_turn_rate", 0.0, 100.0)
        real("kick_zone", 0.0, 0.2, lo_open=False)
        real("kick_speed", 0.0, 10.0)
        real("kick_noise", 0.0, math.pi, lo_open=False)
        real("push_noise", 0.0, math.pi, lo_open=False)
        real("bench_gap", 0.0, 10.0)
        real("ball_radius", 0.0, 0.2)
        real("ball_friction", 0.0, 100.0, lo_open=False)
        real("ball_mass", 0.0, 1e4)
        real("ball_wall_elasticity", 0.0, 1.0, lo_open=False)
        real("ball_robot_elasticity", 0.0, 1.0, lo_open=False)
        real("dt", 0.0, 1.0)
        whole("substeps", 1, 100)
        whole("max_cycles", 1, 10**9)
        real("shot_clock", 0.0, 1e6)
        real("stall_decay", 0.0, 1.0, lo_open=False)
        real("stall_threshold", 0.0, 1.0, lo_open=False)
        for name in ("kickoff_spots", "receive_spots"):
            spots = getattr(self, name)
            need(
                name,
                isinstance(spots, tuple)
                and len(spots) == N_PLAYERS
                and all(
                    len(s) == 2 and all(isinstance(v, (int, float)) and math.isfinite(v) for v in s)
                    for s in spots
                ),
                f"{N_PLAYERS} (x, y) pairs",
            )
        if not problems:
            need(
                "robot_radius",
                2 * self.robot_radius < min(self.half_width, self.goal_half_width * 4),
                "small enough for robots to fit on the field",
            )
            x_max, y_max = self.half_length - self.robot_radius, self.half_width - self.robot_radius
            for name in ("kickoff_spots", "receive_spots"):
                need(
                    name,
                    all(abs(x) <= x_max and abs(y) <= y_max for x, y in getattr(self, name)),
                    f"spots on the field, within |x| <= {x_max:.3f} and |y| <= {y_max:.4f} "
                    "(half_length or half_width too small for them?)",
                )
        if problems:
            raise ValueError("FieldConfig: invalid " + "; ".join(problems))

    @functools.cached_property
    def constants(self) -> Constants:
        """The numbers the kernels read, as one record."""
        return Constants(
            half_length=float(self.half_length),
            half_width=float(self.half_width),
            goal_half_width=float(self.goal_half_width),
            corners=self.corner_centres,
            corner_radius=float(self.corner_radius),
            robot_radius=float(self.robot_radius),
            ball_radius=float(self.ball_radius),
            touching=float(self.touching),
            kick_zone=float(self.kick_zone),
            max_speed=float(self.max_speed),
            max_turn_rate=float(self.max_turn_rate),
            dt=float(self.dt),
            friction=float(self.ball_friction),
            push_noise=float(self.push_noise),
            west_end_slip=bool(self.west_end_slip),
        )

    @property
    def n_players(self) -> int:
        """Players per team: always N_PLAYERS; player 0 is the goalie."""
        return N_PLAYERS

    @property
    def touching(self) -> float:
        """Centre-to-centre distance of a robot and a ball on its rim, which is also how far ahead
        of the robot's centre its kick spot lies: the robot's radius under SoccerBots' rules,
        where the ball is a point to robots, plus the ball's radius on the rigid field, where it
        is a disc."""
        return self.robot_radius + (self.ball_radius if self.physics == "rigid" else 0.0)

    @property
    def corner_centres(self) -> np.ndarray:
        """(4, 2) the four corner circles' centres in SoccerBots' object order: NE, NW, SE, SW."""
        cx, cy = self.corner_centre
        return np.array([(cx, cy), (-cx, cy), (cx, -cy), (-cx, -cy)], dtype=np.float64)

    @property
    def length(self) -> float:
        return 2 * self.half_length

    @property
    def width(self) -> float:
        return 2 * self.half_width

    @property
    def x_limit(self) -> float:
        """How far from the centre, along x, anything on the field can be: the ball's centre
        behind a goal line (up to one step of its fastest roll, and the rigid physics' net)."""
        return self.half_length + max(self.goal_depth, 2 * self.ball_radius + self.kick_speed * self.dt)

    @property
    def diagonal(self) -> float:
        """The longest distance between two points of the field, behind the goal lines included."""
        return math.hypot(2 * self.x_limit, self.width)

    @property
    def own_goal(self) -> np.ndarray:
        """Centre of a team's own goal in its own frame."""
        return np.array([-self.half_length, 0.0])

    @property
    def opponents_goal(self) -> np.ndarray:
        """Centre of the goal a team attacks, in its own frame."""
        return np.array([self.half_length, 0.0])

    def cycles(self, minutes: float) -> int:
        """Steps in ``minutes`` of game time (at least one)."""
        return max(1, round(minutes * 60 / self.dt))

    def replace(self, **changes) -> FieldConfig:
        return dataclasses.replace(self, **changes)


DEFAULT_FIELD = FieldConfig()
__all__ = [
    "Constants",
    "DEFAULT_FIELD",
    "FieldConfig",
    "KICKOFF_SPOTS",
    "N_PLAYERS",
    "PHYSICS",
    "RECEIVE_SPOTS",
    "UPDATE_ORDERS",
]
