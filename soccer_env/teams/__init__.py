"""Scripted teams: the protocol (``base``), the registry (``registry``, whose table lists every
built-in team), the skills they share (``skills``), and one module a team."""

from soccer_env.teams.base import N_MOTOR, Team, motor
from soccer_env.teams.registry import (
    TEAMS,
    TeamSpec,
    list_teams,
    make_team,
    needs_arguments,
    register_team,
    team_spec,
)

__all__ = [
    "N_MOTOR",
    "TEAMS",
    "Team",
    "TeamSpec",
    "list_teams",
    "make_team",
    "motor",
    "needs_arguments",
    "register_team",
    "team_spec",
]
