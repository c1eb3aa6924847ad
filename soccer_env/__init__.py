"""marketsoccer's field: SoccerBots five-a-side robot soccer, as a PettingZoo env.

``parallel_env(**kwargs)`` and ``env(**kwargs)`` (the AEC view) build it; ``raw_env`` is the class.
``SoccerTeamEnv`` is one team as a single Gymnasium agent. Importing this package registers
``marketsoccer/Soccer-v1`` with PettingZoo, so ``pettingzoo.make("parallel",
"marketsoccer/Soccer-v1")`` works, and ``marketsoccer/SoccerTeam-v0`` with Gymnasium. PettingZoo
has no plugin entry points, so its ids need this import (or ``import marketsoccer``) first;
Gymnasium imports a module named before a colon: ``gymnasium.make("marketsoccer:marketsoccer/SoccerTeam-v0")``.
"""

from __future__ import annotations

import gymnasium
import pettingzoo
from pettingzoo.utils.conversions import parallel_to_aec

from soccer_env.config import DEFAULT_FIELD, FieldConfig
from soccer_env.engines import ENGINES, make_field
from soccer_env.field import Field
from soccer_env.match import MatchResult, play_match
from soccer_env.sensing import N_PERCEPTUAL, PERCEPTUAL_NAMES, TeamView, perception, team_view
from soccer_env.single import SoccerTeamEnv
from soccer_env.soccer import SHORT_GAME, SoccerEnv
from soccer_env.teams import Team, list_teams, make_team, motor, register_team

raw_env = SoccerEnv


def parallel_env(**kwargs) -> SoccerEnv:
    """The field as a PettingZoo ParallelEnv; keyword arguments as in ``SoccerEnv``."""
    return SoccerEnv(**kwargs)


def env(**kwargs):
    """The field as a PettingZoo AEC env (``parallel_to_aec`` with order enforcement)."""
    return parallel_to_aec(SoccerEnv(**kwargs))


ENV_ID = "marketsoccer/Soccer-v1"
TEAM_ENV_ID = "marketsoccer/SoccerTeam-v0"
if ENV_ID not in pettingzoo.parallel_registry:
    pettingzoo.register("parallel", ENV_ID, entry_point="soccer_env:parallel_env")
    pettingzoo.register("aec", ENV_ID, entry_point="soccer_env:env")
if TEAM_ENV_ID not in gymnasium.registry:
    gymnasium.register(TEAM_ENV_ID, entry_point="soccer_env.single:SoccerTeamEnv")

__all__ = [
    "DEFAULT_FIELD",
    "ENGINES",
    "ENV_ID",
    "Field",
    "FieldConfig",
    "MatchResult",
    "N_PERCEPTUAL",
    "PERCEPTUAL_NAMES",
    "SHORT_GAME",
    "SoccerEnv",
    "SoccerTeamEnv",
    "TEAM_ENV_ID",
    "Team",
    "TeamView",
    "env",
    "list_teams",
    "make_field",
    "make_team",
    "motor",
    "parallel_env",
    "perception",
    "play_match",
    "raw_env",
    "register_team",
    "team_view",
]
