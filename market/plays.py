"""The motor behaviour of each role, for a whole team at once, in its own frame.

The paper's MarketTeam moves by "a potential field based method" (its section 5), as RIYTeam
does; so do we: every robot but the attacker follows attraction to its role's spot plus 1/d^2
repulsion from teammates, opponents and walls (``MarketConfig.plays``, a ``PlaysConfig``). The attacker shoots as the
strongest classic team does: through the free direction towards the goal.

| role | where it goes | when it kicks |
| --- | --- | --- |
| GOALIE | its spot 0.03 m in front of its line, its y following the ball's bearing from the goal centre; within 0.5 m of its goal's centre the ball is its: it plays it as the attacker does | as the attacker, when it plays the ball |
| ATTACKER | curls behind the ball, opposite its aim: the free direction towards the goal (the goal centre if that is more than 30 degrees off), or the pass's reception point | when the ball lies within 15 degrees of the aim |
| SECOND | just behind the centre spot, where the field puts a stalled ball back, standing there facing the opponents' goal: a restarted ball lands on its kicker | never: at a restart it has the lowest C_ES and becomes the attacker |
| THIRD | holds midfield on the ball's far side, 0.274 m behind the halfway line and 0.31 m off the long axis; within 0.5 m of the ball it goes to the ball to help, playing it as the attacker does | as the attacker, when it plays the ball |
| DEFENDER | the paper's defence point, halfway between the own goal's centre and the ball | never |
| OUT | nowhere: a disabled robot stands | never |

docs/market.md gives the reasons; docs/log/market.md how they were chosen against RIYTeam and AIKHomoG.
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView

from market import kernels
from market.config import MarketConfig
from market.roles import Role


class Plays:
    """Motor commands from roles and the auction's aims."""

    def __init__(self, field_config: FieldConfig, market_config: MarketConfig):
        self.field_config, self.market_config = field_config, market_config
        self.plays_config = market_config.plays
        field = field_config
        n, r = field.n_players, field.robot_radius
        self.mate_gains = self.plays_config.mates * ~np.eye(n, dtype=bool)
        self.opp_gains = np.full((n, n), self.plays_config.opponents)
        self.behind = r / math.sqrt(2)  # the spot behind the ball an attacker drives through
        self.around = r + 2 * field.ball_radius  # the circle it curls round the ball on
        self.restart_back = field.touching + self.plays_config.restart_gap  # SECOND, behind the centre

    def motors(self, view: TeamView, roles: list[Role], aims: np.ndarray, passing: int | None) -> np.ndarray:
        """(n, 3) motor commands. ``aims[k]`` is where attacker k passes to when ``passing == k``."""
        f, c = self.field_config, self.plays_config
        out = np.empty((len(view.own_pos), 3), np.float32)
        kernels.motors(
            view.own_pos,
            view.opp_pos,
            view.own_heading,
            view.ball,
            view.can_kick,
            np.array(roles, dtype=np.int64),
            aims,
            -1 if passing is None else passing,
            self.mate_gains,
            self.opp_gains,
            f.robot_radius,
            f.touching,  # how close to a robot's centre a ball passing it hits it
            f.kick_zone,
            f.half_length,
            f.half_width,
            f.goal_half_width,
            c.walls,
            c.near,
            self.behind,
            self.around,
            c.free_cone,
            c.kick_cone,
            c.arrive,
            self.restart_back,
            c.hold_x,
            c.hold_y,
            c.stand_within,
            c.goalie_depth,
            c.goalie_reach,
            c.help_reach,
            out,
        )
        return out


__all__ = ["Plays"]
