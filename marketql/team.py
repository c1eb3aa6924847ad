"""``MarketQLTeam``: the paper's MarketQL, a trained checkpoint playing as a soccer_env team.

It plays the market exactly as ``market.MarketCoordinator`` does in training: the market keeps the
goalie and the primary attacker (with its pass auction) every step, and every ``decision_interval``
steps the learned Q(lambda) agent chooses, greedily, the role of each passive field player from
``market_state``, with the training's action mask (the primary attacker may only attack). Registered
as ``"marketql"``: ``make_team("marketql", checkpoint="runs/marketql/checkpoints/games_00020.npz")``.

``stats()`` tells how the roles were used in the game: how often two passive players took the
same role (the paper's point: the market never does that), with the ball in the opponents' half
("attack") and in the own half ("defence"), and how often each role was chosen.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams import Team

from learners import QLambdaAgent, checkpoint
from market.config import VARIANTS, MarketConfig
from market.coordinator import ATTACKER_ONLY, MARKET_ROLES, cost_high, market_state, played_roles
from market.engine import Market
from market.roles import N_ACTIONS, Role, as_action
from marketql.roles import ROLE_NAMES, SITUATIONS
from marketql.train import TrainConfig


def load_policy(path) -> tuple[QLambdaAgent, TrainConfig]:
    """The greedy agent of a MarketQL training checkpoint and the run's TrainConfig; a clear
    FileNotFoundError or ValueError (naming the path and the field) for anything else."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(
            f"MarketQL checkpoint {path} not found (`marketsoccer train` writes "
            f"them to RUN/seed_K/checkpoints/games_NNNNN.npz)"
        )
    _, meta = checkpoint.read(path)  # its errors name the file
    stored = meta.get("extra", {}).get("train_config")
    if stored is None:
        raise ValueError(
            f"checkpoint {path}: extra.train_config is missing: not a MarketQL training checkpoint"
        )
    known = {f.name for f in dataclasses.fields(TrainConfig)}
    unknown = sorted(set(stored) - known)
    if unknown:
        raise ValueError(f"checkpoint {path}: extra.train_config.{unknown[0]} is not a TrainConfig field")
    try:
        train_config = TrainConfig(**stored)
    except ValueError as err:
        raise ValueError(f"checkpoint {path}: extra.train_config: {err}") from err
    expected = json.loads(
        json.dumps({"tile_coder": train_config.tile_coder().to_dict(), "n_actions": N_ACTIONS})
    )
    found = checkpoint.first_difference(expected, {key: meta.get(key) for key in expected})
    if found:
        raise ValueError(f"checkpoint {path} does not match MarketQL's state and roles: {found}")
    plays = json.loads(json.dumps(dataclasses.asdict(VARIANTS["paper"])))
    found = checkpoint.first_difference(plays, meta["extra"].get("plays"))
    if found:
        raise ValueError(
            f"checkpoint {path} was trained with other plays than MarketTeam's ({found}): "
            f"its roles would be played by other motions; train it again"
        )
    agent = QLambdaAgent.from_checkpoint(
        path, rng=0, config=dataclasses.replace(train_config.qlambda(), epsilon=0.0)
    )
    return agent, train_config


class MarketQLTeam(Team):
    """MarketQL: the market team with its passive players' roles learned by Q(lambda) (needs
    checkpoint=)."""

    name = "marketql"
    tags = ("market",)

    def __init__(self, checkpoint: str):
        self.agent, self.train_config = load_policy(checkpoint)
        self.interval = self.train_config.decision_interval

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        n = field_config.n_players
        self.market = Market(field_config, MarketConfig())
        self.market.reset(rng)
        # one agent per field player on the shared table, each breaking its own ties
        self.agents = [self.agent.teammate(r) for r in rng.spawn(n - 1)]
        self.cost_high = cost_high(field_config, self.market.market_config)
        self.steps = 0
        self.chosen: list[Role | None] = [None] * n
        self.decisions = dict.fromkeys(SITUATIONS, 0)
        self.shared_role = dict.fromkeys(SITUATIONS, 0)
        self.doubled = {s: dict.fromkeys(ROLE_NAMES, 0) for s in SITUATIONS}
        self.roles = {s: dict.fromkeys(ROLE_NAMES, 0) for s in SITUATIONS}
        self.market_role = dict.fromkeys(SITUATIONS, 0)
        self.q_spread = dict.fromkeys(SITUATIONS, 0.0)

    def act(self, view: TeamView) -> np.ndarray:
        decision = self.market.decide(view)
        if self.steps % self.interval == 0:
            self._choose(view, decision.roles)
        self.steps += 1
        roles = played_roles(decision.roles, {k: r for k, r in enumerate(self.chosen) if r is not None})
        return self.market.act(view, decision, roles)

    def _choose(self, view: TeamView, market_roles: list[Role]) -> None:
        """Every field player's role for the next decision, and the game's role statistics."""
        states = market_state(view, self.market, self.cost_high)
        passive = []
        situation = SITUATIONS[0] if view.ball[0] > 0 else SITUATIONS[1]
        for k, (agent, state) in enumerate(zip(self.agents, states), start=1):
            primary = market_roles[k] == Role.ATTACKER
            q = agent.q_values(state)
            self.chosen[k] = Role(
                agent.greedy_action(state, ATTACKER_ONLY if primary else None, as_action(market_roles[k]))
            )
            if market_roles[k] not in MARKET_ROLES:
                passive.append(self.chosen[k].name)
                self.market_role[situation] += self.chosen[k] == market_roles[k]
                self.q_spread[situation] += float(q.max() - q.min())
        self.decisions[situation] += 1
        self.shared_role[situation] += len(passive) != len(set(passive))
        for role in set(passive):
            self.doubled[situation][role] += passive.count(role) > 1
        for role in passive:
            self.roles[situation][role] += 1

    def stats(self) -> dict:
        """Counts over this game's decisions, by situation: ``decisions``; ``shared_role``, those in
        which two or more passive players took one role; ``doubled``, those in which a given role
        was taken by two or more; ``roles``, the passive players' choices of each role;
        ``market_role``, the passive choices that were the market's own role (a learner that only
        copies the market makes all of them so); ``q_spread``, the sum over passive choices of the
        spread of Q between the roles (how much the learner cares)."""
        return {
            "decisions": dict(self.decisions),
            "shared_role": dict(self.shared_role),
            "doubled": {s: dict(v) for s, v in self.doubled.items()},
            "roles": {s: dict(v) for s, v in self.roles.items()},
            "market_role": dict(self.market_role),
            "q_spread": dict(self.q_spread),
        }


__all__ = ["MarketQLTeam", "load_policy"]
