"""The cost engine: the paper's equations (1) to (4), vectorised over a team, in its own frame.

Every cost is in seconds of robot time (docs/market.md):

    C_ES(j)        = mu_1 t_dist + mu_2 t_align + mu_3 clear_goal                      (1)
    C_bidder(i)    = mu_1 t_dist + mu_2 t_align + mu_4 clear_teammate(i) + C_ES(i)     (2)
    C_auctioneer   = C_ES(auctioneer)                                                  (3)
    C_defender(j)  = mu_5 t_dist + mu_6 t_align + mu_7 clear_defense                   (4)

The paper prints mu_2 three times in (1) and (2) and names seven weights; we read the third
weight of (1) as mu_3 and of (2) as mu_4, which makes seven.

- t_dist = distance / max_speed: the time to cover it at the robot's top speed.
- t_align = |angle| / max_turn_rate: the time to turn through it at the robot's turn rate.
- A clearance is the obstruction of a straight lane (``lane_obstruction``): the sum over robots
  ahead on it of max(0, 1 - perpendicular distance / lane half-width). 0 is a free lane, 1 a robot
  square in the middle of it. For a ball the half-width is the distance at which a robot touches
  the ball (``FieldConfig.touching``) + margin and widens by kick_noise per metre, as a kicked ball's spread
  does; for a robot it is two robot radii + margin.

What each term measures:
- C_ES(j): t_dist from j to its kick spot (touching the ball from behind, opposite j's aim point); t_align
  to turn from j's heading to the ball and then from there to the shot direction; clear_goal the
  clearest of the aim points across the mouth, seen from j, all other robots being obstacles.
- C_bidder(i), computed by the auctioneer a for teammate i: t_dist for the pass from the ball to
  i's reception point (``pass_lead`` ahead of i towards the goal); t_align for a to face that
  point; clear_teammate(i) the ball lane to it (a and i excluded); plus C_ES(i) *with the ball at
  that reception point*: i's cost to score once the pass has arrived. (Read literally, C_ES(i)
  would be i's broadcast cost to reach the ball where it is now; but the auctioneer is the robot
  with the lowest C_ES, so C_bidder(i) >= C_ES(i) >= C_auctioneer and no pass could ever win.
  The auctioneer computes it from its own sensing, as the paper says it can.)
  A teammate beyond ``pass_range`` cannot be reached by a rolling ball and does not bid (inf).
- C_defender(j): to the defence point, halfway between the own goal's centre and the ball.
"""

from __future__ import annotations

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.geometry import wrap
from soccer_env.sensing import TeamView

from market import kernels
from market.config import MarketConfig
from market.kernels import CostParams, TeamCosts


def t_dist(distance, field_config: FieldConfig):
    """Seconds to drive ``distance`` metres at the robot's top speed."""
    return np.asarray(distance) / field_config.max_speed


def t_align(angle, field_config: FieldConfig):
    """Seconds to turn through ``angle`` radians (either sense) at the robot's turn rate."""
    return np.abs(wrap(np.asarray(angle))) / field_config.max_turn_rate


def lane_obstruction(
    start: np.ndarray,
    end: np.ndarray,
    obstacles: np.ndarray,
    counts: np.ndarray,
    half_width: float,
    spread: float,
) -> np.ndarray:
    """(a, b) obstruction of the lanes from ``start`` (a, 2) to each of ``end`` (a, b, 2).

    ``obstacles`` (c, 2) are robot centres; ``counts`` (a, c) says which obstacles count for each
    start. An obstacle counts when its projection falls strictly between the lane's ends; it
    contributes max(0, 1 - perpendicular distance / w) with w = half_width + spread * distance
    along the lane.
    """
    end = np.asarray(end, dtype=np.float64)
    out = np.empty(end.shape[:2])
    kernels.lane_obstruction(
        np.asarray(start, dtype=np.float64),
        end,
        np.asarray(obstacles, dtype=np.float64),
        np.asarray(counts, dtype=np.bool_),
        half_width,
        spread,
        out,
    )
    return out


class CostEngine:
    """The cost functions for one field and one set of weights, with their constants precomputed."""

    def __init__(self, field_config: FieldConfig, market_config: MarketConfig):
        self.field_config, self.market_config = field_config, market_config
        field, market = field_config, market_config
        # aim points ordered centre first, so a tie between equally clear aims picks the centre-most
        k = np.arange(market.aim_points)
        offsets = np.where(k % 2, 1.0, -1.0) * ((k + 1) // 2)
        scale = market.aim_span * field.goal_half_width / max(market.aim_points // 2, 1)
        self.params = CostParams(
            aims=np.column_stack([np.full(market.aim_points, field.half_length), offsets * scale]),
            own_goal=field.own_goal,
            max_speed=field.max_speed,
            turn_rate=field.max_turn_rate,
            ball_lane=field.touching + market.lane_margin,
            robot_lane=2 * field.robot_radius + market.lane_margin,
            spread=field.kick_noise,
            kick_offset=field.touching,  # the kicker's centre behind the ball
            mu_1=market.mu_1,
            mu_2=market.mu_2,
            mu_3=market.mu_3,
            mu_4=market.mu_4,
            mu_5=market.mu_5,
            mu_6=market.mu_6,
            mu_7=market.mu_7,
            pass_range=market.pass_range,
            pass_lead=market.pass_lead,
            goal_x=field.half_length,
        )
        self.aims = self.params.aims

    def team_costs(self, view: TeamView) -> TeamCosts:
        """C_ES and C_defender of every player of ``view``'s team, each from its own position;
        every other robot, of either team, is an obstacle."""
        n = len(view.own_pos)
        out = TeamCosts(np.empty(n), np.empty(n), np.empty((n, 2)), np.empty(n))
        kernels.team_costs(view.sight, self.params, out)
        return out

    def reception_point(self, view: TeamView, player: int) -> np.ndarray:
        """Where a pass to ``player`` is aimed: ``pass_lead`` ahead of it towards the goal."""
        return np.array(kernels.reception(*view.own_pos[player], self.params))

    def bids(self, view: TeamView, auctioneer: int) -> np.ndarray:
        """(n,) C_bidder(i), eq. (2), of every field teammate as the auctioneer computes it from
        its own sensing; inf for a teammate out of pass range, and for those who do not bid."""
        out = np.empty(len(view.own_pos))
        kernels.bidder_costs(view.sight, auctioneer, self.params, out)
        return out

    def bidder_costs(self, view: TeamView, auctioneer: int, bidders: list[int]) -> np.ndarray:
        """(len(bidders),) C_bidder(i) of the given bidders (``bids``)."""
        return self.bids(view, auctioneer)[bidders]


__all__ = ["CostEngine", "TeamCosts", "lane_obstruction", "t_align", "t_dist"]
