"""The motor behaviour of each role, for a whole team at once, in its own frame.

The paper's MarketTeam moves by "a potential field based method" (its section 5), as RIYTeam
does; so do we: every robot but the attacker follows attraction to its role's spot plus 1/d^2
repulsion from teammates, opponents and walls (``PlaysConfig``). The attacker shoots as the
strongest classic team does: through the free direction towards the goal.

| role | where it goes | when it kicks |
| --- | --- | --- |
| GOALIE | the goalie spot a robot radius in front of its line, its y following the ball's bearing from the goal centre | never: it stands in the way |
| ATTACKER | curls behind the ball, opposite its aim: the free direction towards the goal (the goal centre if that is more than 30 degrees off), or the pass's reception point | when the ball lies within 15 degrees of the aim |
| SECOND | beside the ball on the roomier side and a little behind it, to catch rebounds | never |
| THIRD | the same on the other side of the ball, to help when the attacker fails | never |
| DEFENDER | the paper's defence point, halfway between the own goal's centre and the ball | never |
| OUT | nowhere: a disabled robot stands | never |

docs/market.md tells how these were chosen: the first version (intercepting attackers, avoidance
waypoints, a goalie on its line) lost 0-2-28 to RIYTeam; this one wins more than it loses.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.skills import (
    angle, attraction, commands, curl_behind, direction, free_direction, goalie_spot, inside,
    inverse_square, off_angle, points, steer_clear, wall_forces,
)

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
    support_side: float = 0.35
    """SECOND and THIRD stand this far beside the ball ..."""
    support_back: float = 0.15
    """... and this far behind it, m."""
    near: float = 0.3
    """Robots within this count for the attacker's free direction and steering, m."""
    free_cone: float = math.radians(30)
    """A free direction further than this off the goal gives way to the goal centre."""
    kick_cone: float = math.radians(15)
    """The attacker kicks when the ball's bearing is this close to its aim."""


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
        self.opp_goal = complex(field.half_length, 0.0)
        self.own_goal = complex(-field.half_length, 0.0)

    def motors(self, view: TeamView, roles: list[Role], aims: np.ndarray, passing: int | None) -> np.ndarray:
        """(n, 3) motor commands. ``aims[k]`` is where attacker k passes to when ``passing == k``."""
        f, c = self.field, self.config
        R = f.robot_radius
        pos = points(view.own_pos)
        robots = np.concatenate([pos, points(view.opp_pos)])
        ball = complex(view.ball[0], view.ball[1])
        push = (inverse_square(pos, pos, self.mate_gains, R)
                + inverse_square(pos, points(view.opp_pos), self.opp_gains, R)
                + wall_forces(pos, f, c.walls)).tolist()
        free = free_direction(pos, self.opp_goal, robots, f, c.near).tolist()
        side = -1j if ball.imag > 0 else 1j  # SECOND takes the roomier side of the ball
        back = ball - c.support_back
        headings, speeds, kicks, reach = [], [], [], []
        for k, role in enumerate(roles):
            p, hk = complex(*view.own_pos[k]), float(view.own_heading[k])
            if role == Role.ATTACKER:
                if passing == k:
                    aim = angle(complex(*aims[k]) - ball)
                else:
                    aim = free[k] if abs(free[k]) <= c.free_cone else angle(self.opp_goal - p)
                target = curl_behind(p, ball, ball + direction(aim), self.behind, self.around, math.pi / 2)
                kick = bool(view.can_kick[k]) and off_angle(ball - p, direction(aim)) < c.kick_cone
                headings.append(hk if kick else angle(target - p))  # a kick leaves along the heading
                speeds.append(1.0)
                kicks.append(kick)
                reach.append(0.0 if kick else abs(target - p))  # steer round robots short of the ball
                continue
            if role == Role.OUT:  # a disabled robot stands
                force = 0j
            else:
                if role == Role.GOALIE:
                    spot = goalie_spot(ball, f, R)
                elif role == Role.DEFENDER:
                    spot = 0.5 * (self.own_goal + ball)
                else:
                    spot = inside(back + (side if role == Role.SECOND else -side) * c.support_side, f, R)
                force = attraction(p, spot, 0.0, c.arrive) + push[k]
            headings.append(angle(force) if force else hk)
            speeds.append(min(abs(force), 1.0))
            kicks.append(False)
            reach.append(0.0)
        headings = steer_clear(pos, np.array(headings), robots, f, c.near, np.array(reach))
        return commands(headings.tolist(), speeds, kicks)


__all__ = ["Plays", "PlaysConfig"]
