"""Scripted teams: the protocol, the registry, and the built-in teams."""

from soccer_env.teams import simple  # noqa: F401  (registers idle and chaser)
from soccer_env.teams.base import N_MOTOR, Team, motor
from soccer_env.teams.registry import list_teams, make_team, register_team

__all__ = ["N_MOTOR", "Team", "motor", "list_teams", "make_team", "register_team"]
