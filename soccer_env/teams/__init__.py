"""Scripted teams: the protocol, the registry, and the built-in teams."""

# importing a team's module registers it
from soccer_env.teams import (  # noqa: F401  (the classic SoccerBots teams, docs/teams.md)
    aikhomog,
    basic,
    brian,
    dteam,
    kechze,
    random_team,
    riy,
    schema,
    simple,  # noqa: F401  (idle and chaser)
)
from soccer_env.teams.base import N_MOTOR, Team, motor
from soccer_env.teams.registry import list_teams, make_team, register_team

__all__ = ["N_MOTOR", "Team", "motor", "list_teams", "make_team", "register_team"]
