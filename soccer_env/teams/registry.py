"""Teams by name: the built-in table, plugins, and teams registered at run time.

Every team the package ships is one line of ``TEAMS``: its name and where its class is. Its
description is the first paragraph of the class's docstring and its tags are the class's ``tags``,
so nothing about a team is written twice; a module is imported only when one of its teams is
made or listed. Packages outside soccer_env add teams of the same form through the
``marketsoccer.teams`` entry-point group (name = "module:Class"), and anyone can add a team at run
time with ``register_team``.

Tags: ``classic`` for the TeamBots 2.0e teams ported from their source (the league), ``paper``
for the paper's two opponents, ``baseline`` for the simple floors of every comparison, ``market``
for the paper's own teams.
"""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Callable
from dataclasses import dataclass
from importlib.metadata import entry_points

from soccer_env.teams.base import Team

ENTRY_POINT_GROUP = "marketsoccer.teams"

TEAMS = {
    "idle": "soccer_env.teams.simple:IdleTeam",
    "chaser": "soccer_env.teams.simple:ChaserTeam",
    "random": "soccer_env.teams.random_team:RandomTeam",
    "riy": "soccer_env.teams.riy:RIYTeam",
    "riy-hand": "soccer_env.teams.riy:HandSetRIYTeam",
    "aikhomog": "soccer_env.teams.aikhomog:AIKHomoG",
    "basic": "soccer_env.teams.basic:BasicTeam",
    "brian": "soccer_env.teams.brian:BrianTeam",
    "dteam": "soccer_env.teams.dteam:DTeam",
    "kechze": "soccer_env.teams.kechze:Kechze",
    "schema": "soccer_env.teams.schema:SchemaDemo",
    "junteam": "soccer_env.teams.junteam:JunTeamHeteroG",
    "schemanew": "soccer_env.teams.schemanew:SchemaNewHetero",
    "comm": "soccer_env.teams.comm:CommTeam",
    "gotoball": "soccer_env.teams.gotoball:GoToBall",
    "matti": "soccer_env.teams.matti:Matti",
    "cdteam": "soccer_env.teams.cdteam:CDTeam",
    "femmebots": "soccer_env.teams.femmebots:FemmeBots",
    "loneforward": "soccer_env.teams.loneforward:LoneForward",
    "dave": "soccer_env.teams.dave:DaveHeteroG",
    "dooghetero": "soccer_env.teams.doog:DoogHeteroG",
    "dooghomo": "soccer_env.teams.doog:DoogHomoG",
    "perm": "soccer_env.teams.perm:PermHomoG",
    "sib": "soccer_env.teams.sib:SibHeteroG",
}
"""The built-in teams: one line a team."""


@dataclass(frozen=True)
class TeamSpec:
    name: str
    factory: Callable[..., Team]
    description: str
    tags: tuple[str, ...] = ()


_REGISTERED: dict[str, TeamSpec] = {}
"""Teams registered at run time, and every team loaded so far."""


def register_team(
    name: str, factory: Callable[..., Team], description: str, tags: tuple[str, ...] = ()
) -> None:
    """Make ``make_team(name)`` build ``factory(**kwargs)``. Re-registering a name replaces it."""
    _REGISTERED[name] = TeamSpec(name, factory, description, tuple(tags))


def _sources() -> dict[str, str]:
    """Every name a team can be loaded by, to its "module:Class": the built-in table, then the
    entry points (a built-in name wins)."""
    plugins = {ep.name: ep.value for ep in entry_points(group=ENTRY_POINT_GROUP)}
    return {**plugins, **TEAMS}


def describe(cls) -> str:
    """The first paragraph of a team class's docstring, as one line."""
    doc = inspect.getdoc(cls) or ""
    return " ".join(doc.split("\n\n")[0].split())


def team_spec(name: str) -> TeamSpec:
    """The spec of a registered team (loading its module if need be); ValueError if unknown."""
    if name not in _REGISTERED:
        where = _sources().get(name)
        if where is None:
            known = ", ".join(sorted({*_sources(), *_REGISTERED}))
            raise ValueError(f"unknown team {name!r}: expected one of {known}")
        module, _, attr = where.partition(":")
        cls = getattr(importlib.import_module(module), attr)
        _REGISTERED.setdefault(name, TeamSpec(name, cls, describe(cls), tuple(getattr(cls, "tags", ()))))
    return _REGISTERED[name]


def needs_arguments(name: str) -> bool:
    """Whether the team cannot be made with no arguments (MarketQL needs its checkpoint)."""
    try:
        inspect.signature(team_spec(name).factory).bind()
    except TypeError:
        return True
    return False


def list_teams(tag: str | None = None) -> dict[str, str]:
    """Registered team names with a line on each, sorted; with ``tag``, only the teams tagged so."""
    specs = [team_spec(name) for name in sorted({*_sources(), *_REGISTERED})]
    return {s.name: s.description for s in specs if tag is None or tag in s.tags}


def make_team(team: str | Team, **kwargs) -> Team:
    """A team from its registered name (or a Team instance, returned as it is)."""
    if isinstance(team, Team):
        return team
    return team_spec(team).factory(**kwargs)


__all__ = [
    "TEAMS",
    "TeamSpec",
    "describe",
    "list_teams",
    "make_team",
    "needs_arguments",
    "register_team",
    "team_spec",
]
