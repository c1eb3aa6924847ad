"""The one configuration object of the field: every SoccerBots number, typed and documented.

Units are metres, seconds and radians. The origin is the centre of the field and +x points at the
east goal. Defaults are the facts of SoccerBots (TeamBots 2.0e); see docs/env.md for where each
comes from and which ones are our choices.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

#: Kick-off spots of the team that defends the *west* goal, in its own frame (its own goal at -x).
#: SoccerBots lists the east team's spots; the west team uses them with x negated, which in a
#: team's own frame (see sensing.py) gives the same spots for both teams.
KICKOFF_SPOTS = (
    (-1.2, 0.0), (-0.5, 0.0), (-0.15, 0.5), (-0.15, 0.0), (-0.15, -0.5),
)
RECEIVE_SPOTS = (
    (-1.2, 0.0), (-0.5, 0.25), (-0.15, 0.5), (-0.5, -0.25), (-0.15, -0.5),
)


@dataclass(frozen=True)
class FieldConfig:
    """Geometry, robots, ball, time and rules of the field.

    Every field has the SoccerBots value as its default; the few that are ours (physics sub-steps,
    masses, the net, the stall filter's constants) are marked "ours".
    """

    # --- geometry -------------------------------------------------------------------------------
    half_length: float = 1.37
    """Half the length of the playing area inside the walls (x in [-1.37, 1.37])."""
    half_width: float = 0.7625
    """Half the width of the playing area (y in [-0.7625, 0.7625])."""
    goal_half_width: float = 0.25
    """Half the width of each goal mouth (a goal needs abs(y) < 0.25 at the line)."""
    goal_depth: float = 0.10
    """Depth of the shallow net behind each goal line (ours: SoccerBots draws it, has none)."""
    corner_radius: float = 1.0
    """Radius of the circle that cuts each corner."""
    corner_centre: tuple[float, float] = (2.047, 1.4396)
    """Centre of the north-east corner circle; the other three are its mirror images."""
    corner_segments: int = 6
    """Straight pieces approximating each corner arc (ours)."""

    # --- robots ---------------------------------------------------------------------------------
    n_players: int = 5
    """Players per team; player 0 is the goalie."""
    robot_radius: float = 0.06
    max_speed: float = 0.30
    """Top speed along the heading, m/s."""
    max_turn_rate: float = 2 * math.pi
    """Heading slew limit, rad/s."""
    kick_zone: float = 0.025
    """A robot can kick when the ball's centre is within this of the point on its rim ahead.
    SoccerBots says 0.02, the ball's radius: a ball touching the robot's front. A rigid contact
    holds such a ball exactly 0.02 away, on the zone's edge, where rounding decides; 5 mm more
    lets a touching ball be kicked, as SoccerBots meant (ours)."""
    kick_speed: float = 0.5
    """A kick sets the ball's speed to this, along the robot's heading."""
    kick_noise: float = 0.05
    """Half-width of the uniform angle noise added to a kick, rad (SoccerBots: [0, 0.1) one-sided;
    ours is symmetric with the same spread)."""
    robot_mass: float = 20.0
    """Heavy compared to the ball, so a robot is never knocked about by it (ours)."""
    bench_gap: float = 0.3
    """A robot removed from the game waits this far outside the south wall, out of every robot's
    reach (ours: the observations' y range extends down to it)."""

    # --- ball -----------------------------------------------------------------------------------
    ball_radius: float = 0.02
    ball_mass: float = 0.046
    """A golf ball's mass (ours: SoccerBots moves the ball kinematically)."""
    ball_friction: float = 0.10
    """Rolling friction as a linear deceleration, m/s^2."""
    ball_wall_elasticity: float = 1.0
    """Bounces off walls are elastic."""
    ball_robot_elasticity: float = 0.0
    """0: a standing robot stops the ball dead and a moving one pushes it at its own speed, as in
    SoccerBots, which has no dribbler (see docs/env.md on this choice)."""

    # --- time -----------------------------------------------------------------------------------
    dt: float = 0.05
    """One step: every controller acts once per 50 ms."""
    substeps: int = 4
    """Physics sub-steps per step, so nothing tunnels at any reachable speed (ours)."""
    max_cycles: int = 12_000
    """Steps per game: 10 minutes."""

    # --- rules ----------------------------------------------------------------------------------
    shot_clock: float = 60.0
    """Seconds without a goal before the ball is put back at the centre (robots stay)."""
    stall_decay: float = 0.9
    """Per-step decay of the ball's movement sum (ours: a time constant of about 0.5 s)."""
    stall_threshold: float = 0.01
    """The ball is stalled when its decaying movement sum falls under 1 cm."""
    stall_initial: float = 0.1
    """The movement sum after every reset of the ball, so a ball at rest is left alone ~1 s."""
    kickoff_spots: tuple[tuple[float, float], ...] = KICKOFF_SPOTS
    receive_spots: tuple[tuple[float, float], ...] = RECEIVE_SPOTS

    def __post_init__(self) -> None:
        checks = {
            "half_length": self.half_length > 0,
            "half_width": self.half_width > 0,
            "goal_half_width": 0 < self.goal_half_width < self.half_width,
            "goal_depth": self.goal_depth > 2 * self.ball_radius,
            "n_players": 1 <= self.n_players <= len(self.kickoff_spots),
            "robot_radius": self.robot_radius > 0,
            "max_speed": self.max_speed > 0,
            "dt": self.dt > 0,
            "substeps": self.substeps >= 1,
            "max_cycles": self.max_cycles >= 1,
            "kick_noise": self.kick_noise >= 0,
        }
        bad = [name for name, ok in checks.items() if not ok]
        if bad:
            raise ValueError(f"FieldConfig: invalid value for {', '.join(bad)}")

    @property
    def length(self) -> float:
        return 2 * self.half_length

    @property
    def width(self) -> float:
        return 2 * self.half_width

    @property
    def diagonal(self) -> float:
        """The longest distance between two points of the field, net included."""
        return math.hypot(self.length + 2 * self.goal_depth, self.width)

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

    def replace(self, **changes) -> "FieldConfig":
        return dataclasses.replace(self, **changes)


DEFAULT_FIELD = FieldConfig()
__all__ = ["FieldConfig", "DEFAULT_FIELD", "KICKOFF_SPOTS", "RECEIVE_SPOTS"]
