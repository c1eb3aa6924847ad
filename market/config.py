"""The market's configuration objects: the cost weights and auction (``MarketConfig``), the radio
(``CommConfig``) and the plays (``PlaysConfig``), both carried by ``MarketConfig``. docs/market.md
explains every default.

The paper's point is that the game plan changes with the cost functions, so every weight is a
field here and ``MarketConfig().replace(mu_7=0.0)`` gives a new plan without touching code.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from dataclasses import dataclass, field

from soccer_env.teams.riy import RIYWeights


def _real(v) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, bool) and math.isfinite(v)


def _whole(v) -> bool:
    return isinstance(v, numbers.Integral) and not isinstance(v, bool)


def _raise(what: str, problems: list[str]) -> None:
    """One ValueError naming every bad field, as FieldConfig does."""
    if problems:
        raise ValueError(f"{what}: invalid " + "; ".join(problems))


@dataclass(frozen=True)
class CommConfig:
    """How the robots' broadcasts travel. The defaults are the paper's: perfect and instant."""

    loss: float = 0.0
    """Probability that one robot's broadcast of one step is lost (to every teammate at once)."""
    latency: int = 0
    """Steps between a broadcast and its delivery (0: heard in the step it is sent)."""

    def __post_init__(self) -> None:
        problems = []
        if not (_real(self.loss) and 0.0 <= self.loss < 1.0):
            problems.append(f"loss={self.loss!r} (expected a finite number in [0, 1))")
        if not (_whole(self.latency) and self.latency >= 0):
            problems.append(f"latency={self.latency!r} (expected a whole number of steps >= 0)")
        _raise("CommConfig", problems)


@dataclass(frozen=True)
class PlaysConfig:
    """The plays' potential field and the attacker's geometry (plays.py). The field's gains are
    RIYTeam's (``RIYWeights``), the attacker's cones AIKHomoG's."""

    mates: float = RIYWeights.mates
    """Repulsion gain / d^2 from each teammate (d to its rim)."""
    opponents: float = RIYWeights.opponents
    """Repulsion gain / d^2 from each opponent."""
    walls: float = RIYWeights.walls
    """Repulsion gain / r^2 from each wall."""
    arrive: float = RIYWeights.arrive
    """Within this of its spot the attraction fades linearly, so a robot settles there, m."""
    restart_gap: float = 0.002
    """SECOND waits behind the centre spot, facing the opponents' goal, this far from touching a ball
    put back there, so a restarted ball lands in its kick zone, m."""
    stand_within: float = 0.01
    """Within this of its spot SECOND stands still and faces the opponents' goal, m."""
    hold_x: float = -0.274
    """THIRD holds midfield at this x (0.274 m behind the halfway line) ..."""
    hold_y: float = 0.31
    """... and this far off the long axis on the far side of the ball, m."""
    near: float = 0.3
    """Robots within this count for the attacker's free direction and steering, m."""
    free_cone: float = math.radians(30)
    """A free direction further than this off the goal gives way to the goal centre."""
    kick_cone: float = math.radians(15)
    """The attacker kicks when the ball's bearing is this close to its aim."""
    goalie_depth: float = 0.03
    """The goalie's spot lies this far in front of its goal line, m: its back reaches past the
    line, so a ball pushed along the line meets it instead of slipping behind it."""
    goalie_reach: float = 0.5
    """Within this of its goal's centre the goalie plays the ball as the attacker does, m."""
    help_reach: float = 0.5
    """Within this of the ball THIRD plays it as the attacker does, m."""

    def __post_init__(self) -> None:
        values = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        bad = [
            f"{k}={v!r}"
            for k, v in values.items()  # only hold_x (behind halfway) is negative
            if not isinstance(v, (int, float)) or not math.isfinite(v) or (v < 0 and k != "hold_x")
        ]
        if bad:
            raise ValueError(
                f"PlaysConfig: expected finite numbers >= 0 (hold_x of any sign), got {', '.join(bad)}"
            )


@dataclass(frozen=True)
class MarketConfig:
    """Weights of the paper's cost functions (1) to (4), and the auction's and the plays' constants.

    Costs are in seconds of robot time: t_dist and t_align are seconds, and a clearance (0 for a
    free path, about 1 for each robot in the way) is priced in seconds by its weight.
    """

    mu_1: float = 1.0
    """C_ES and C_bidder: weight of t_dist (a second of driving costs a second)."""
    mu_2: float = 0.5
    """C_ES and C_bidder: weight of t_align (a second of turning costs half a second: the attacker
    curls round the ball as it drives, so turning overlaps driving)."""
    mu_3: float = 0.5
    """C_ES: weight of clear_goal, the seconds a robot in the shooting lane is worth (the attacker
    shoots through the free direction, so a blocked lane costs it little)."""
    mu_4: float = 2.0
    """C_bidder: weight of clear_teammate(i), the seconds a robot in the passing lane is worth."""
    mu_5: float = 1.0
    """C_defender: weight of t_dist to the defence point."""
    mu_6: float = 0.5
    """C_defender: weight of t_align towards the defence point."""
    mu_7: float = 1.0
    """C_defender: weight of clear_defense."""

    role_inertia: float = 0.5
    """Seconds off a robot's cost for keeping the role it had (hysteresis, ours: see roles.py)."""
    aim_points: int = 7
    """Points across the goal mouth a shot may aim at; clear_goal takes the clearest."""
    aim_span: float = 0.7
    """The aim points cover this fraction of the mouth (the posts deflect the rest)."""
    lane_margin: float = 0.02
    """Added to a lane's half-width: how close to a path a robot still obstructs it, m."""
    pass_range: float = 1.0
    """Longest pass, m: a kick rolls kick_speed^2 / (2 friction) = 1.25 m, and a pass must arrive."""
    pass_lead: float = 0.12
    """A pass is aimed this far ahead of the receiver, towards the opponents' goal, m."""
    comm: CommConfig = field(default_factory=CommConfig)
    plays: PlaysConfig = field(default_factory=PlaysConfig)

    def __post_init__(self) -> None:
        problems = []

        def need(name: str, ok: bool, expected: str) -> None:
            if not ok:
                problems.append(f"{name}={getattr(self, name)!r} (expected {expected})")

        for name in [f"mu_{k}" for k in range(1, 8)] + ["role_inertia", "lane_margin", "pass_lead"]:
            need(name, _real(getattr(self, name)) and getattr(self, name) >= 0, "a finite number >= 0")
        need(
            "aim_points",
            _whole(self.aim_points) and 1 <= self.aim_points <= 1000,
            "a whole number in [1, 1000]",
        )
        need("aim_span", _real(self.aim_span) and 0.0 <= self.aim_span <= 1.0, "a finite number in [0, 1]")
        need("pass_range", _real(self.pass_range) and self.pass_range > 0, "a finite number > 0")
        need("comm", isinstance(self.comm, CommConfig), "a CommConfig")
        need("plays", isinstance(self.plays, PlaysConfig), "a PlaysConfig")
        _raise("MarketConfig", problems)

    def replace(self, **changes) -> MarketConfig:
        return dataclasses.replace(self, **changes)


__all__ = ["CommConfig", "MarketConfig", "PlaysConfig"]
