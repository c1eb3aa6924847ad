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

from configs import check, instance, one_of, real, setting, whole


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


SECOND_PLAYS = ("mirror", "restart")
"""SECOND's plays: the paper's (the ball mirrored in the long axis), or the old field's (behind the
centre spot, for the restarted ball)."""
THIRD_PLAYS = ("ball", "midfield")
"""THIRD's plays: the paper's (to the ball), or the old field's (midfield on the ball's far side,
to the ball within ``help_reach``)."""


@dataclass(frozen=True)
class PlaysConfig:
    """The plays (plays.py): the roles' spots as we read the paper, and the potential field that
    drives to them; ``tune`` marks what ``marketsoccer tune`` searches. The defaults of the fields
    marked ``tune`` are the GA's (the paper tunes its locomotion so: ``marketsoccer tune --team
    market`` against kechze, schema and dteam, rounded to 4 digits; docs/market.md, "Tuning");
    ``HAND_SET`` keeps the values set by hand before it."""

    second: str = setting(
        "mirror",
        """SECOND's play: "mirror" (the paper's: the ball mirrored in the long axis) or "restart"
        (behind the centre spot: the old field's variant).""",
        one_of(*SECOND_PLAYS),
    )
    third: str = setting(
        "ball",
        """THIRD's play: "ball" (the paper's: to the ball, playing it as the attacker does) or
        "midfield" (holds midfield on the ball's far side: the old field's variant).""",
        one_of(*THIRD_PLAYS),
    )
    attract: float = setting(
        2.285,
        "Attraction to the role's spot, at full strength beyond ``arrive``.",
        real(ge=0, le=10),
        tune=(0.3, 3.0),
    )
    mates: float = setting(
        0.005948,
        "Repulsion gain / d^2 from each teammate (d to its rim).",
        GAIN,
        tune=(1e-4, 0.05, "log"),
    )
    opponents: float = setting(
        0.004480, "Repulsion gain / d^2 from each opponent.", GAIN, tune=(1e-4, 0.05, "log")
    )
    walls: float = setting(3.105e-05, "Repulsion gain / r^2 from each wall.", GAIN, tune=(1e-5, 0.01, "log"))
    arrive: float = setting(
        0.2953,
        "Within this of its spot the attraction fades linearly, so a robot settles there, m.",
        DISTANCE,
        tune=(0.02, 0.4),
    )
    second_back: float = setting(
        0.4755,
        "SECOND ('mirror') stands this far behind the ball's x, m.",
        real(ge=-1.0, le=1.5),
        tune=(-0.3, 0.6),
    )
    second_wide: float = setting(
        0.5476,
        """... and at least this far off the long axis, so it never stands on the ball's line, m.""",
        DISTANCE,
        tune=(0.0, 0.6),
    )
    restart_gap: float = setting(
        0.002,
        """SECOND ('restart') waits behind the centre spot, facing the opponents' goal, this far from
        touching a ball put back there, so a restarted ball lands in its kick zone, m.""",
        DISTANCE,
    )
    stand_within: float = setting(
        0.01,
        "Within this of its spot SECOND ('restart') stands still and faces the opponents' goal, m.",
        DISTANCE,
    )
    hold_x: float = setting(
        -0.274,
        "THIRD ('midfield') holds midfield at this x (0.274 m behind the halfway line) ...",
        real(ge=-3, le=3),
    )
    hold_y: float = setting(
        0.31, "... and this far off the long axis on the far side of the ball, m.", DISTANCE
    )
    help_reach: float = setting(
        0.5, "Within this of the ball THIRD ('midfield') plays it as the attacker does, m.", DISTANCE
    )
    near: float = setting(
        0.5051,
        "Robots within this count for the attacker's free direction and steering, m.",
        DISTANCE,
        tune=(0.1, 0.6),
    )
    free_cone: float = setting(
        1.059,
        "A free direction further than this off the goal gives way to the goal centre, rad.",
        ANGLE,
        tune=(0.1, 1.2),
    )
    kick_cone: float = setting(
        0.7935,
        "The attacker kicks when the ball's bearing is this close to its aim, rad.",
        ANGLE,
        tune=(0.05, 0.8),
    )
    goalie_depth: float = setting(
        0.09422,
        """The goalie's spot lies this far in front of its goal line, m: its back reaches past the
        line, so a ball pushed along the line meets it instead of slipping behind it.""",
        DISTANCE,
        tune=(0.0, 0.15),
    )
    goalie_reach: float = setting(
        0.5494,
        "Within this of its goal's centre the goalie plays the ball as the attacker does, m.",
        DISTANCE,
        tune=(0.2, 0.9),
    )

    def __post_init__(self) -> None:
        check(self)


HAND_SET = PlaysConfig(
    attract=1.0,
    mates=0.0036,
    opponents=0.0036,
    walls=0.0005,
    arrive=0.1,
    second_back=0.1,
    second_wide=0.25,
    near=0.3,
    free_cone=math.radians(30),
    kick_cone=math.radians(15),
    goalie_depth=0.03,
    goalie_reach=0.5,
)
"""The paper's roles on the gains set by hand before the tuning (the field's from RIYTeam's
hand-set weights, the cones from AIKHomoG's)."""

VARIANTS = {
    "paper": PlaysConfig(),
    "restart": PlaysConfig(second="restart", third="midfield"),
    "hand-set": HAND_SET,
}
"""The named plays: the paper's reading on the tuned gains (the default), the plays our market
used on the old field, and the paper's reading on the hand-set gains (docs/market.md measures
them)."""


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


__all__ = ["HAND_SET", "SECOND_PLAYS", "THIRD_PLAYS", "VARIANTS", "CommConfig", "MarketConfig", "PlaysConfig"]
