"""``random``: each player drives off in a random direction at a random speed, changes its mind
about once a second, and kicks at random; every draw comes from the generator the game hands it."""

from __future__ import annotations

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team, motor


class RandomTeam(Team):
    """Random headings, speeds and kicks from the seeded generator: each player changes its mind
    about once a second."""

    name = "random"
    tags = ("baseline",)

    CHANGE_EVERY = 1.0
    """Mean seconds between a player's changes of heading and speed."""
    KICK_CHANCE = 0.5

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        n = field_config.n_players
        self.change = field_config.dt / self.CHANGE_EVERY
        self.headings = rng.uniform(-np.pi, np.pi, n)
        self.speeds = rng.uniform(0.0, 1.0, n)

    def act(self, view: TeamView) -> np.ndarray:
        n = len(self.headings)
        change = self.rng.random(n) < self.change
        self.headings = np.where(change, self.rng.uniform(-np.pi, np.pi, n), self.headings)
        self.speeds = np.where(change, self.rng.uniform(0.0, 1.0, n), self.speeds)
        return motor(self.headings, self.speeds, self.rng.random(n) < self.KICK_CHANCE)
