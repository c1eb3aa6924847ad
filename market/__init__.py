"""The paper's market-driven team for soccer_env, and a PettingZoo wrapper for learning its roles.

- ``MarketTeam`` (registered in soccer_env's team registry as ``"market"``);
- ``MarketCoordinator``: the home team's field players blue_1..blue_4 choose roles, the market
  runs the goalie and the primary attacker; ``parallel_env``, ``env`` (AEC) and ``raw_env``, and
  ``marketsoccer/MarketSoccer-v1`` in PettingZoo's registry.
"""

from __future__ import annotations

import pettingzoo
from pettingzoo.utils.conversions import parallel_to_aec

from market.comm import Award, Message, Radio
from market.config import CommConfig, MarketConfig, PlaysConfig
from market.coordinator import MarketCoordinator
from market.costs import CostEngine, TeamCosts, lane_obstruction, t_align, t_dist
from market.engine import Decision, Market
from market.roles import N_ACTIONS, Role, assign_roles, auction
from market.team import MarketTeam

raw_env = MarketCoordinator


def parallel_env(**kwargs) -> MarketCoordinator:
    """The market wrapper as a PettingZoo ParallelEnv; keyword arguments as in MarketCoordinator."""
    return MarketCoordinator(**kwargs)


def env(**kwargs):
    """The market wrapper as a PettingZoo AEC env (``parallel_to_aec``)."""
    return parallel_to_aec(MarketCoordinator(**kwargs))


ENV_ID = "marketsoccer/MarketSoccer-v1"
if ENV_ID not in pettingzoo.parallel_registry:
    pettingzoo.register("parallel", ENV_ID, entry_point="market:parallel_env")
    pettingzoo.register("aec", ENV_ID, entry_point="market:env")

__all__ = [
    "Award",
    "CommConfig",
    "CostEngine",
    "Decision",
    "ENV_ID",
    "Market",
    "MarketConfig",
    "MarketCoordinator",
    "MarketTeam",
    "Message",
    "N_ACTIONS",
    "PlaysConfig",
    "Radio",
    "Role",
    "TeamCosts",
    "assign_roles",
    "auction",
    "env",
    "lane_obstruction",
    "parallel_env",
    "raw_env",
    "t_align",
    "t_dist",
]
