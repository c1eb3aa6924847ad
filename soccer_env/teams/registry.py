"""Teams by name. Packages outside soccer_env add theirs with ``register_team`` or, without being
imported first, through the ``marketsoccer.teams`` entry-point group."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from importlib.metadata import entry_points

from soccer_env.teams.base import Team

ENTRY_POINT_GROUP = "marketsoccer.teams"


@dataclass(frozen=True)
class TeamSpec:
    name: str
    factory: Callable[..., Team]
    description: str


_REGISTRY: dict[str, TeamSpec] = {}


def register_team(name: str, factory: Callable[..., Team], description: str) -> None:
    """Make ``make_team(name)`` build ``factory(**kwargs)``. Re-registering a name replaces it."""
    _REGISTRY[name] = TeamSpec(name, factory, description)


def _load_entry_points(name: str | None = None) -> None:
    """Import the plugins that register ``name`` (all of them for None)."""
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        if ep.name not in _REGISTRY and name in (None, ep.name):
            ep.load()  # importing the module registers its teams


def list_teams() -> dict[str, str]:
    """Registered team names with a line on each."""
    _load_entry_points()
    return {name: spec.description for name, spec in sorted(_REGISTRY.items())}


def make_team(team: str | Team, **kwargs) -> Team:
    """A team from its registered name (or a Team instance, returned as it is)."""
    if isinstance(team, Team):
        return team
    if team not in _REGISTRY:
        _load_entry_points(team)
    if team not in _REGISTRY:
        known = ", ".join(list_teams())  # every plugin's teams too, not only those imported so far
        raise ValueError(f"unknown team {team!r}: expected one of {known}")
    return _REGISTRY[team].factory(**kwargs)
