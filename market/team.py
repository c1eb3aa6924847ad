"""``MarketTeam``: the paper's market-driven team as a scripted soccer_env team (``"market"``)."""

from __future__ import annotations

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team

from market.config import VARIANTS, CommConfig, MarketConfig, PlaysConfig
from market.engine import Decision, Market
from market.roles import Role


class MarketTeam(Team):
    """The paper's market-driven team: cost-based roles and a pass auction.

    Goalie by number, primary attacker by C_ES, defender by C_defender, secondary and third
    attackers by cost order; the primary attacker auctions the ball (docs/market.md)."""

    name = "market"
    tags = ("market",)

    gains = ("plays", PlaysConfig)
    """What ``marketsoccer tune`` tunes: the plays' potential field (a dict works too)."""

    variant = "paper"
    """The named plays (``market.config.VARIANTS``) the team starts from."""

    def __init__(self, market_config: MarketConfig | None = None, **weights):
        for name, cls in (("plays", PlaysConfig), ("comm", CommConfig)):
            if isinstance(weights.get(name), dict):  # as a game's spec carries them, in JSON
                weights[name] = cls(**weights[name])
        base = market_config or MarketConfig(plays=VARIANTS[self.variant])
        self.market_config = base.replace(**weights)

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        self.market = Market(field_config, self.market_config)
        self.market.reset(rng)

    def act(self, view: TeamView) -> np.ndarray:
        decision = self.market.decide(view)
        return self.market.act(view, decision, decision.roles)

    def annotations(self) -> dict:
        """What ``marketsoccer watch`` draws of the last decision (``SoccerEnv.annotate``)."""
        return annotations(self.market.last, self.market.last_ball)


SHORT_ROLES = {
    Role.ATTACKER: "ATT",
    Role.SECOND: "SEC",
    Role.THIRD: "THD",
    Role.DEFENDER: "DEF",
    Role.GOALIE: "GK",
}


def annotations(decision: Decision | None, ball) -> dict:
    """Each robot's role under it (the auction's winner marked "ATT>k" while it passes to k) and
    the pass's lane, from the ball to the receiver's reception point, in the team's own frame."""
    if decision is None:
        return {}
    labels = {k: SHORT_ROLES.get(r, "OUT") for k, r in enumerate(decision.roles)}
    lines = []
    if decision.receiver is not None:
        labels[decision.auctioneer] = f"ATT>{decision.receiver}"
        lines.append((tuple(ball), tuple(decision.aims[decision.auctioneer])))
    return {"labels": labels, "lines": lines}


class MarketRestart(MarketTeam):
    """MarketTeam with the old field's plays: SECOND waits behind the centre spot, THIRD holds
    midfield.

    A named variant, not a reading of the paper (docs/market.md, "Variants"): the plays our market
    used when a ball pinned in a scrum was put back at the centre many times a game."""

    name = "market-restart"
    variant = "restart"
    gains = None  # the tuner's individuals are PlaysConfig's defaults (the paper's plays) plus genes


__all__ = ["MarketRestart", "MarketTeam"]
