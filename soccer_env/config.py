"""The one configuration object of the field: every SoccerBots number, typed and documented.

Units are metres, seconds and radians. The origin is the centre of the field and +x points at the
east goal. Defaults are the facts of SoccerBots (TeamBots 2.0e); docs/rules.md says where each
comes from, docs/env.md which ones are our choices.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from configs import Rule, check, flag, one_of, problem, problems, real, setting, whole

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


def _spot_pairs(value) -> bool:
    return (
        isinstance(value, tuple)
        and len(value) == N_PLAYERS
        and all(
            isinstance(s, tuple)
            and len(s) == 2
            and all(isinstance(v, (int, float)) and math.isfinite(v) for v in s)
            for s in value
        )
    )


SPOTS = Rule(_spot_pairs, f"{N_PLAYERS} (x, y) pairs of finite numbers")
PAIR = Rule(
    lambda v: (
        isinstance(v, tuple)
        and len(v) == 2
        and all(isinstance(x, (int, float)) and math.isfinite(x) for x in v)
    ),
    "a pair of finite numbers",
)


@dataclass(frozen=True)
class FieldConfig:
    """Geometry, robots, ball, time and rules of the field.

    Every number has SoccerBots' value as its default (docs/rules.md); the fields marked "rigid"
    are read only by the rigid-body physics, those marked "ours" are our choices (docs/env.md).
    Every field is checked: a bad value raises one ValueError naming it and what was expected,
    and so are settings the rules cannot keep their invariants under (``invariants``).
    """

    # --- physics --------------------------------------------------------------------------------
    physics: str = setting(
        "soccerbots",
        """"soccerbots": SoccerBots' own kinematic rules (soccer_env/rules.py); "rigid": a pymunk
        rigid-body field with momentum and restitution (soccer_env/rigid.py).""",
        one_of(*PHYSICS),
    )
    update_order: str = setting(
        "west_first",
        """Who acts and moves first in a step. "west_first" is SoccerBots' order, in which the east
        team, updated last, wins contested pushes and kicks (games alternate ends to even it out);
        "alternate" swaps the teams every step, which favours neither end but lets two robots nose
        to nose over the centre spot hold the ball there for minutes (docs/env.md).""",
        one_of(*UPDATE_ORDERS),
    )
    west_end_slip: bool = setting(
        False,
        """SoccerBots' west end wall reflects the ball 4 cm deeper than the east one (a sign slip,
        docs/rules.md); True reproduces it (ours: off, so the two ends are the same). A rule of
        the soccerbots physics only.""",
        flag(),
    )

    # --- geometry -------------------------------------------------------------------------------
    half_length: float = setting(
        1.37,
        "Half the length of the playing area inside the walls (x in [-1.37, 1.37]).",
        real(ge=0.5, le=10),
    )
    half_width: float = setting(
        0.7625, "Half the width of the playing area (y in [-0.7625, 0.7625]).", real(ge=0.3, le=10)
    )
    goal_half_width: float = setting(
        0.25, "Half the width of each goal mouth (a goal needs abs(y) < 0.25 at the line).", real(gt=0, le=9)
    )
    corner_radius: float = setting(1.0, "Radius of the circle that cuts each corner.", real(ge=0, le=100))
    corner_centre: tuple[float, float] = setting(
        (2.047, 1.4396),
        "Centre of the north-east corner circle; the other three are its mirror images.",
        PAIR,
    )
    goal_depth: float = setting(
        0.10, "Depth of the shallow net behind each goal line (rigid; SoccerBots has none).", real(gt=0, le=1)
    )
    corner_segments: int = setting(
        6, "Straight pieces approximating each corner arc (rigid).", whole(ge=1, le=64)
    )

    # --- robots ---------------------------------------------------------------------------------
    robot_radius: float = setting(0.06, "A robot's radius, m.", real(gt=0, le=0.2))
    max_speed: float = setting(0.30, "Top speed along the heading, m/s.", real(gt=0, le=10))
    max_turn_rate: float = setting(2 * math.pi, "Heading slew limit, rad/s.", real(gt=0, le=100))
    kick_zone: float = setting(
        0.02,
        """A robot can kick when the ball's centre is within this of its kick spot: the point on its
        rim straight ahead (with the rigid physics, where the ball is a disc, the point where the
        centre of a ball touching its front lies).""",
        real(ge=0, le=0.2),
    )
    kick_speed: float = setting(
        0.5, "A kick sets the ball's speed to this, along the robot's heading.", real(gt=0, le=10)
    )
    kick_noise: float = setting(
        0.1,
        "A kick's direction turns counter-clockwise by U * kick_noise rad, U uniform in [0, 1).",
        real(ge=0, le=math.pi),
    )
    push_noise: float = setting(
        0.1,
        """The same for every push of the ball by a robot (soccerbots; the rigid physics' contacts
        have no noise).""",
        real(ge=0, le=math.pi),
    )
    bench_gap: float = setting(
        0.3,
        """A robot removed from the game waits this far outside the south wall, out of every robot's
        reach (ours: the observations' y range extends down to it).""",
        real(gt=0, le=10),
    )

    # --- ball -----------------------------------------------------------------------------------
    ball_radius: float = setting(
        0.02,
        "Counts against walls and goal lines only: to a robot the ball is a point (soccerbots).",
        real(gt=0, le=0.2),
    )
    ball_friction: float = setting(
        0.10, "Rolling friction as a linear deceleration, m/s^2.", real(ge=0, le=100)
    )
    ball_mass: float = setting(0.046, "A golf ball's mass (rigid).", real(gt=0, le=1e4))
    ball_wall_elasticity: float = setting(
        1.0, "Restitution of the ball against walls (rigid; SoccerBots' walls are elastic).", real(ge=0, le=1)
    )
    ball_robot_elasticity: float = setting(
        0.0,
        """Restitution of the ball against robots (rigid): 0 lets a moving robot push the ball at its
        own speed and a standing one trap it.""",
        real(ge=0, le=1),
    )

    # --- time -----------------------------------------------------------------------------------
    dt: float = setting(0.05, "One step: every controller acts once per 50 ms.", real(gt=0, le=1))
    substeps: int = setting(
        4,
        "Physics sub-steps per step, so nothing tunnels at any reachable speed (rigid).",
        whole(ge=1, le=100),
    )
    max_cycles: int = setting(
        12_001, "Steps per game: SoccerBots plays 12,001 steps in a ten-minute game.", whole(ge=1, le=10**9)
    )

    # --- rules ----------------------------------------------------------------------------------
    shot_clock: float = setting(
        60.0,
        "Seconds without a restart before the ball is put back at the centre (robots stay).",
        real(gt=0, le=1e6),
    )
    stall_decay: float = setting(
        0.9, "Per-step decay of the stall average of the ball's own movement.", real(ge=0, le=1)
    )
    stall_threshold: float = setting(
        0.01, "The ball is put back at the centre whenever the stall average is under 1 cm.", real(ge=0, le=1)
    )
    kickoff_spots: tuple[tuple[float, float], ...] = setting(
        KICKOFF_SPOTS, "The kicking team's spots at a kick-off, in its own frame (player 0 first).", SPOTS
    )
    receive_spots: tuple[tuple[float, float], ...] = setting(
        RECEIVE_SPOTS, "The other team's spots at a kick-off, in its own frame.", SPOTS
    )

    def __post_init__(self) -> None:
        found = problems(self)
        check(self, [] if found else self.invariants())

    def invariants(self) -> list[str]:
        """What the rules need of the numbers together (each check's reason beside it)."""
        found = []
        R = self.robot_radius
        if not 2 * R < min(self.half_width, 4 * self.goal_half_width):
            found.append(problem(self, "robot_radius", "small enough for robots to fit on the field"))
        if not self.goal_half_width < 0.9 * self.half_width:
            found.append(problem(self, "goal_half_width", f"< 0.9 half_width ({0.9 * self.half_width:g})"))
        # the rules test where a move ends: a ball or a robot moving further than a robot's radius
        # in one step could pass through a robot, a wall or a corner arc
        for name, speed in (("kick_speed", self.kick_speed), ("max_speed", self.max_speed)):
            if not speed * self.dt < R:
                found.append(problem(self, name, f"a speed under robot_radius / dt = {R / self.dt:g} m/s"))
        cx, cy = self.corner_centre
        r = self.corner_radius
        if self.physics == "rigid" and (
            r * r < (self.half_length - cx) ** 2 or r * r < (self.half_width - cy) ** 2
        ):
            expected = "a circle that cuts both walls of its corner (rigid: the walls follow the arc)"
            found.append(problem(self, "corner_radius", expected))
        found += self._spot_problems()
        return found

    def _spot_problems(self) -> list[str]:
        """Every robot on its kick-off spot stands inside the field, clear of the corner circles and
        of every other robot: the rules cancel every move of robots that overlap."""
        R, found = self.robot_radius, []
        x_max, y_max = self.half_length - R, self.half_width - R
        for name in ("kickoff_spots", "receive_spots"):
            spots = np.abs(np.array(getattr(self, name), float))  # mirrored into the north-east corner
            inside = (spots[:, 0] <= x_max) & (spots[:, 1] <= y_max)
            clear = np.hypot(*(spots - self.corner_centre).T) >= self.corner_radius + R
            if not (inside & clear).all():
                where = f"within |x| <= {x_max:.3f}, |y| <= {y_max:.4f}, clear of the corner circles"
                found.append(problem(self, name, f"spots on the field, {where}"))
        # a kick-off puts one team on kickoff_spots and the other, mirrored, on receive_spots
        both = np.concatenate(
            [np.array(self.kickoff_spots, float), np.array(self.receive_spots, float) * [-1, 1]]
        )
        gaps = np.hypot(*(both[:, None] - both[None, :]).transpose(2, 0, 1)) + np.diag(
            np.full(len(both), np.inf)
        )
        if gaps.min() < 2 * R:
            expected = f"no two robots closer than 2 robot_radius ({2 * R:g}) at a kick-off, the receivers' spots mirrored"
            found.append(problem(self, "kickoff_spots", expected))
        return found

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
