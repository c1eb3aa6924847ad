"""The market's configuration objects: the cost weights and auction (``MarketConfig``), the radio
(``CommConfig``) and the plays (``PlaysConfig``), both carried by ``MarketConfig``. docs/market.md
explains every default.

The paper's point is that the game plan changes with the cost functions, so every weight is a
field here and ``MarketConfig().replace(mu_7=0.0)`` gives a new plan without touching code.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from configs import check, instance, real, setting, whole
from soccer_env.teams.riy import RIYWeights


@dataclass(frozen=True)
class CommConfig:
    """How the robots' broadcasts travel. The defaults are the paper's: perfect and instant."""

    loss: float = setting(
        0.0,
        "Probability that one robot's broadcast of one step is lost (to every teammate at once).",
        real(ge=0, lt=1),
    )
    latency: int = setting(
        0, "Steps between a broadcast and its delivery (0: heard in the step it is sent).", whole(ge=0)
    )

    def __post_init__(self) -> None:
        check(self)


GAIN = real(ge=0, le=1.0)
"""A potential-field gain: the force it gives is at most ~1 (the attraction's full strength) at
the distances that matter, so a gain above 1 at 1 m is a mistake, and an overflow is refused."""
DISTANCE = real(ge=0, le=3.0)
"""A distance on the field, m (the field's diagonal is 3.1 m)."""
ANGLE = real(ge=0, le=math.pi)


@dataclass(frozen=True)
class PlaysConfig:
    """The plays' potential field and the attacker's geometry (plays.py). The field's gains are
    RIYTeam's (``RIYWeights``), the attacker's cones AIKHomoG's."""

    mates: float = setting(RIYWeights.mates, "Repulsion gain / d^2 from each teammate (d to its rim).", GAIN)
    opponents: float = setting(RIYWeights.opponents, "Repulsion gain / d^2 from each opponent.", GAIN)
    walls: float = setting(RIYWeights.walls, "Repulsion gain / r^2 from each wall.", GAIN)
    arrive: float = setting(
        RIYWeights.arrive,
        "Within this of its spot the attraction fades linearly, so a robot settles there, m.",
        DISTANCE,
    )
    restart_gap: float = setting(
        0.002,
        """SECOND waits behind the centre spot, facing the opponents' goal, this far from touching a
        ball put back there, so a restarted ball lands in its kick zone, m.""",
        DISTANCE,
    )
    stand_within: float = setting(
        0.01, "Within this of its spot SECOND stands still and faces the opponents' goal, m.", DISTANCE
    )
    hold_x: float = setting(
        -0.274, "THIRD holds midfield at this x (0.274 m behind the halfway line) ...", real(ge=-3, le=3)
    )
    hold_y: float = setting(
        0.31, "... and this far off the long axis on the far side of the ball, m.", DISTANCE
    )
    near: float = setting(
        0.3, "Robots within this count for the attacker's free direction and steering, m.", DISTANCE
    )
    free_cone: float = setting(
        math.radians(30),
        "A free direction further than this off the goal gives way to the goal centre, rad.",
        ANGLE,
    )
    kick_cone: float = setting(
        math.radians(15), "The attacker kicks when the ball's bearing is this close to its aim, rad.", ANGLE
    )
    goalie_depth: float = setting(
        0.03,
        """The goalie's spot lies this far in front of its goal line, m: its back reaches past the
        line, so a ball pushed along the line meets it instead of slipping behind it.""",
        DISTANCE,
    )
    goalie_reach: float = setting(
        0.5, "Within this of its goal's centre the goalie plays the ball as the attacker does, m.", DISTANCE
    )
    help_reach: float = setting(
        0.5, "Within this of the ball THIRD plays it as the attacker does, m.", DISTANCE
    )

    def __post_init__(self) -> None:
        check(self)


WEIGHT = real(ge=0, le=1000)
"""A cost weight, in seconds of robot time per unit of its term."""


@dataclass(frozen=True)
class MarketConfig:
    """Weights of the paper's cost functions (1) to (4), and the auction's and the plays' constants.

    Costs are in seconds of robot time: t_dist and t_align are seconds, and a clearance (0 for a
    free path, about 1 for each robot in the way) is priced in seconds by its weight.
    """

    mu_1: float = setting(
        1.0, "C_ES and C_bidder: weight of t_dist (a second of driving costs a second).", WEIGHT
    )
    mu_2: float = setting(
        0.5,
        """C_ES and C_bidder: weight of t_align (a second of turning costs half a second: the
        attacker curls round the ball as it drives, so turning overlaps driving).""",
        WEIGHT,
    )
    mu_3: float = setting(
        0.5,
        """C_ES: weight of clear_goal, the seconds a robot in the shooting lane is worth (the
        attacker shoots through the free direction, so a blocked lane costs it little).""",
        WEIGHT,
    )
    mu_4: float = setting(
        2.0,
        "C_bidder: weight of clear_teammate(i), the seconds a robot in the passing lane is worth.",
        WEIGHT,
    )
    mu_5: float = setting(1.0, "C_defender: weight of t_dist to the defence point.", WEIGHT)
    mu_6: float = setting(0.5, "C_defender: weight of t_align towards the defence point.", WEIGHT)
    mu_7: float = setting(1.0, "C_defender: weight of clear_defense.", WEIGHT)
    role_inertia: float = setting(
        0.5,
        "Seconds off a robot's cost for keeping the role it had (hysteresis, ours: see roles.py).",
        WEIGHT,
    )
    aim_points: int = setting(
        7,
        "Points across the goal mouth a shot may aim at; clear_goal takes the clearest.",
        whole(ge=1, le=1000),
    )
    aim_span: float = setting(
        0.7, "The aim points cover this fraction of the mouth (the posts deflect the rest).", real(ge=0, le=1)
    )
    lane_margin: float = setting(
        0.02, "Added to a lane's half-width: how close to a path a robot still obstructs it, m.", DISTANCE
    )
    pass_range: float = setting(
        1.0,
        """Longest pass, m: a kick rolls kick_speed^2 / (2 friction) = 1.25 m, and a pass must
        arrive.""",
        real(gt=0, le=3.0),
    )
    pass_lead: float = setting(
        0.12, "A pass is aimed this far ahead of the receiver, towards the opponents' goal, m.", DISTANCE
    )
    comm: CommConfig = setting(None, "The radio.", instance(CommConfig), default_factory=CommConfig)
    plays: PlaysConfig = setting(None, "The plays.", instance(PlaysConfig), default_factory=PlaysConfig)

    def __post_init__(self) -> None:
        check(self)

    def replace(self, **changes) -> MarketConfig:
        return dataclasses.replace(self, **changes)


__all__ = ["CommConfig", "MarketConfig", "PlaysConfig"]
