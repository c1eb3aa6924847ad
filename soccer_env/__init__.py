"""marketsoccer's field: SoccerBots five-a-side robot soccer on pymunk, as a PettingZoo env.

``parallel_env(**kwargs)`` and ``env(**kwargs)`` (the AEC view) build it; ``raw_env`` is the class.
Importing this package registers ``marketsoccer/Soccer-v0`` with PettingZoo, so
``pettingzoo.make("parallel", "marketsoccer/Soccer-v0")`` works.
"""

from __future__ import annotations

import pettingzoo
from pettingzoo.utils.conversions import parallel_to_aec

from soccer_env.config import DEFAULT_FIELD, FieldConfig
from soccer_env.field import Field
from soccer_env.match import MatchResult, play_match
from soccer_env.sensing import N_PERCEPTUAL, PERCEPTUAL_NAMES, TeamView, perception, team_view
from soccer_env.soccer import SoccerEnv
from soccer_env.teams import Team, list_teams, make_team, motor, register_team

raw_env = SoccerEnv


def parallel_env(**kwargs) -> SoccerEnv:
    """The field as a PettingZoo ParallelEnv; keyword arguments as in ``SoccerEnv``."""
    return SoccerEnv(**kwargs)


def env(**kwargs):
    """The field as a PettingZoo AEC env (``parallel_to_aec`` with order enforcement)."""
    return parallel_to_aec(SoccerEnv(**kwargs))


ENV_ID = "marketsoccer/Soccer-v0"
if ENV_ID not in pettingzoo.parallel_registry:
    pettingzoo.register("parallel", ENV_ID, entry_point="soccer_env:parallel_env")
    pettingzoo.register("aec", ENV_ID, entry_point="soccer_env:env")

__all__ = [
    "DEFAULT_FIELD", "ENV_ID", "Field", "FieldConfig", "MatchResult", "N_PERCEPTUAL",
    "PERCEPTUAL_NAMES", "SoccerEnv", "Team", "TeamView", "env", "list_teams", "make_team",
    "motor", "parallel_env", "perception", "play_match", "raw_env", "register_team", "team_view",
]
