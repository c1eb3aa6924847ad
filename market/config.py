"""The market's two configuration objects: the cost weights and auction (``MarketConfig``), and the
radio (``CommConfig``). docs/market.md explains every default.

The paper's point is that the game plan changes with the cost functions, so every weight is a
field here and ``MarketConfig().replace(mu_7=0.0)`` gives a new plan without touching code.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field


@dataclass(frozen=True)
class CommConfig:
    """How the robots' broadcasts travel. The defaults are the paper's: perfect and instant."""

    loss: float = 0.0
    """Probability that one robot's broadcast of one step is lost (to every teammate at once)."""
    latency: int = 0
    """Steps between a broadcast and its delivery (0: heard in the step it is sent)."""

    def __post_init__(self) -> None:
        if not 0.0 <= self.loss < 1.0:
            raise ValueError(f"CommConfig.loss must be in [0, 1), got {self.loss!r}")
        if self.latency < 0 or int(self.latency) != self.latency:
            raise ValueError(f"CommConfig.latency must be a whole number of steps >= 0, got {self.latency!r}")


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

    def __post_init__(self) -> None:
        weights = [getattr(self, f"mu_{k}") for k in range(1, 8)]
        if any(w < 0 for w in weights):
            raise ValueError(f"MarketConfig: the weights mu_1..mu_7 must be >= 0, got {weights}")
        if self.aim_points < 1 or not 0.0 <= self.aim_span <= 1.0:
            raise ValueError("MarketConfig: aim_points must be >= 1 and aim_span in [0, 1]")

    def replace(self, **changes) -> "MarketConfig":
        return dataclasses.replace(self, **changes)


__all__ = ["CommConfig", "MarketConfig"]
