"""marketsoccer: one import for the envs, the teams and the market.

    import marketsoccer
    env = marketsoccer.make("Soccer-v1", opponent="riy", **marketsoccer.SHORT_GAME)

Importing this package registers every env id (``ENV_IDS``): PettingZoo's ``marketsoccer/Soccer-v1``
and ``marketsoccer/MarketSoccer-v1``, Gymnasium's ``marketsoccer/SoccerTeam-v0``. PettingZoo has no
plugin entry points, so ``pettingzoo.make`` needs this import first; Gymnasium imports a module
named before a colon, so ``gymnasium.make("marketsoccer:marketsoccer/SoccerTeam-v0")`` works in a
fresh process.
"""

from __future__ import annotations

import gymnasium
import pettingzoo

import soccer_env
from soccer_env import (
    SHORT_GAME,
    FieldConfig,
    SoccerEnv,
    SoccerTeamEnv,
    Team,
    list_teams,
    make_team,
    play_match,
    register_team,
)

import market
from market import MarketConfig, MarketCoordinator, MarketTeam

__version__ = "0.1.0"

#: Each env's id, its API ("parallel": PettingZoo, whose AEC view ``make(..., api="aec")``
#: gives; "gymnasium": single agent) and its class.
ENV_IDS = {
    soccer_env.ENV_ID: ("parallel", SoccerEnv),
    market.ENV_ID: ("parallel", MarketCoordinator),
    soccer_env.TEAM_ENV_ID: ("gymnasium", SoccerTeamEnv),
}

soccer = soccer_env.parallel_env
market_soccer = market.parallel_env
soccer_team = SoccerTeamEnv


def make(env_id: str, api: str | None = None, **kwargs):
    """An env by id, with or without the ``marketsoccer/`` namespace ("Soccer-v1",
    "MarketSoccer-v1", "SoccerTeam-v0"). ``api="aec"`` gives a PettingZoo env's AEC view;
    keyword arguments go to the env's constructor."""
    full = env_id if env_id.startswith("marketsoccer/") else f"marketsoccer/{env_id}"
    if full not in ENV_IDS:
        raise ValueError(f"unknown env id {env_id!r}: expected one of {sorted(ENV_IDS)}")
    kind = ENV_IDS[full][0]
    if api not in (None, kind, "aec") or (api == "aec" and kind != "parallel"):
        raise ValueError(
            f"{full} is a {kind} env: api must be None or {kind!r}"
            f"{' or aec' if kind == 'parallel' else ''}, got {api!r}"
        )
    if kind == "gymnasium":
        return gymnasium.make(full, **kwargs)
    return pettingzoo.make(api or kind, full, **kwargs)


__all__ = [
    "ENV_IDS",
    "SHORT_GAME",
    "FieldConfig",
    "MarketConfig",
    "MarketCoordinator",
    "MarketTeam",
    "SoccerEnv",
    "SoccerTeamEnv",
    "Team",
    "__version__",
    "list_teams",
    "make",
    "make_team",
    "market_soccer",
    "play_match",
    "register_team",
    "soccer",
    "soccer_team",
]
