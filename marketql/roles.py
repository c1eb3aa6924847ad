"""How a learned team used its roles: the situations its decisions are counted in, and several
games' counts (``MarketQLTeam.stats()``) pooled as rates. Training (the curve's role table),
``reproduce`` (Table 2's) and the team itself read them."""

from __future__ import annotations

from market.roles import N_ACTIONS, Role

SITUATIONS = ("attack", "defence")
"""The ball in the opponents' half, and in the own half."""
ROLE_NAMES = tuple(Role(a).name for a in range(N_ACTIONS))


def role_summary(stats: list[dict]) -> dict:
    """Several games' ``stats()`` pooled, as rates: the share of decisions with a shared role and
    with each role doubled, and each role's share of the passive players' choices, by situation
    and overall ("all")."""

    def total(key, situation):
        return sum(s[key][situation] for s in stats)

    def add(rows):
        return {role: sum(r[role] for r in rows) for role in ROLE_NAMES}

    out = {}
    for situation in (*SITUATIONS, "all"):
        which = SITUATIONS if situation == "all" else (situation,)
        decisions = sum(total("decisions", s) for s in which)
        shared = sum(total("shared_role", s) for s in which)
        doubled = add([g["doubled"][s] for g in stats for s in which])
        roles = add([g["roles"][s] for g in stats for s in which])
        chosen = sum(roles.values())
        out[situation] = {
            "decisions": decisions,
            "shared_role": shared / max(decisions, 1),
            "doubled": {r: c / max(decisions, 1) for r, c in doubled.items()},
            "role_share": {r: c / max(chosen, 1) for r, c in roles.items()},
            "market_role": sum(total("market_role", s) for s in which) / max(chosen, 1),
            "q_spread": sum(total("q_spread", s) for s in which) / max(chosen, 1),
        }
    return out


__all__ = ["ROLE_NAMES", "SITUATIONS", "role_summary"]
