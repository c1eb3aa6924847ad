"""The motor behaviour of each role, for a whole team at once, in its own frame.

The paper's MarketTeam moves by "a potential field based method" (its section 5), as RIYTeam
does; so do we: every robot but the attacker follows attraction to its role's spot plus 1/d^2
repulsion from teammates, opponents and walls (``PlaysConfig``). The attacker shoots as the
strongest classic team does: through the free direction towards the goal.

| role | where it goes | when it kicks |
| --- | --- | --- |
| GOALIE | its spot 0.03 m in front of its line, its y following the ball's bearing from the goal centre; within 0.5 m of its goal's centre the ball is its: it plays it as the attacker does | as the attacker, when it plays the ball |
| ATTACKER | curls behind the ball, opposite its aim: the free direction towards the goal (the goal centre if that is more than 30 degrees off), or the pass's reception point | when the ball lies within 15 degrees of the aim |
| SECOND | just behind the centre spot, where the field puts a stalled ball back, standing there facing the opponents' goal: a restarted ball lands on its kicker | never: at a restart it has the lowest C_ES and becomes the attacker |
| THIRD | holds midfield on the ball's far side, 0.274 m behind the halfway line and 0.31 m off the long axis; within 0.5 m of the ball it goes to the ball to help, playing it as the attacker does | as the attacker, when it plays the ball |
| DEFENDER | the paper's defence point, halfway between the own goal's centre and the ball | never |
| OUT | nowhere: a disabled robot stands | never |

docs/market.md tells how these were chosen, version by version, against RIYTeam and AIKHomoG.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView

from market import kernels
from market.config import MarketConfig
from market.roles import Role


@dataclass(frozen=True)
class PlaysConfig:
    """The potential field and the attacker's geometry (RIYTeam's and AIKHomoG's values)."""

    mates: float = 0.002
    """Repulsion gain / d^2 from each teammate (d to its rim)."""
    opponents: float = 0.001
    """Repulsion gain / d^2 from each opponent."""
    walls: float = 0.0005
    """Repulsion gain / r^2 from each wall."""
    arrive: float = 0.1
    """Within this of its spot the attraction fades linearly, so a robot settles there, m."""
    restart_gap: float = 0.002
    """SECOND waits behind the centre spot, facing the opponents' goal, this far from touching a ball
    put back there, so a restarted ball lands in its kick zone (0.082 m behind the spot on the
    default field), m."""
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


class Plays:
    """Motor commands from roles and the auction's aims."""

    def __init__(self, field: FieldConfig, market: MarketConfig, config: PlaysConfig | None = None):
        self.field, self.market = field, market
        self.config = config or PlaysConfig()
        n, r = field.n_players, field.robot_radius
        self.mate_gains = self.config.mates * ~np.eye(n, dtype=bool)
        self.opp_gains = np.full((n, n), self.config.opponents)
        self.behind = r / math.sqrt(2)  # the spot behind the ball an attacker drives through
        self.around = r + 2 * field.ball_radius  # the circle it curls round the ball on
        self.restart_back = r + field.ball_radius + self.config.restart_gap  # SECOND, behind the centre

    def motors(self, view: TeamView, roles: list[Role], aims: np.ndarray, passing: int | None) -> np.ndarray:
        """(n, 3) motor commands. ``aims[k]`` is where attacker k passes to when ``passing == k``."""
        f, c = self.field, self.config
        out = np.empty((len(view.own_pos), 3), np.float32)
        kernels.motors(view.own_pos, view.opp_pos, view.own_heading, view.ball, view.can_kick,
                       np.array(roles, dtype=np.int64), aims, -1 if passing is None else passing,
                       self.mate_gains, self.opp_gains, f.robot_radius, f.ball_radius, f.kick_zone,
                       f.half_length, f.half_width, f.goal_half_width, c.walls, c.near, self.behind,
                       self.around, c.free_cone, c.kick_cone, c.arrive, self.restart_back, c.hold_x,
                       c.hold_y, c.stand_within, c.goalie_depth, c.goalie_reach, c.help_reach, out)
        return out


__all__ = ["Plays", "PlaysConfig"]
