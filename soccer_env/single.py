"""The field as a single-agent Gymnasium env: one team, five players, one agent.

## Description
``SoccerTeamEnv`` is ``SoccerEnv`` with its home team (blue) played by one agent against a
scripted opponent: for SB3, CleanRL and any single-agent learner. Registered with Gymnasium as
``marketsoccer/SoccerTeam-v0`` when ``soccer_env`` (or ``marketsoccer``) is imported; in a fresh
process ``gymnasium.make("marketsoccer:marketsoccer/SoccerTeam-v0")`` imports it first.

## Action space
``Box(shape=(15,), float32)``: the five players' ``SoccerEnv`` actions concatenated, blue_0's
(heading/pi, speed, kick) at 0..2, blue_1's at 3..5, and so on. Out-of-range values are clipped
(``strict_actions=True`` raises); another shape, NaN or infinity raises ValueError.

## Observation space
``Box(shape=(155,), float32)``: the five players' ``SoccerEnv`` observations concatenated, blue_0's
31 values first (each in its own frame, so the same layout repeats five times).

## Rewards, episode end, infos
The team's reward (every blue player's, ``SoccerEnv``'s +-1 per goal plus the shaping). Never
terminated; truncated after ``max_cycles`` steps. ``info`` is blue_0's info: score, time, goal,
last_toucher, can_kick (numbers, booleans and strings only).

## Arguments
As ``SoccerEnv`` (``opponent=None`` is refused: the other team must be scripted), but the
defaults are ``SHORT_GAME``'s, the setting to start learning with: ``max_cycles=1200`` (one minute)
and ``ball_progress_reward=1.0`` (docs/env.md, "Where to start").

## Version History
- v0: first version, on ``SoccerEnv`` v1.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from soccer_env.soccer import SHORT_GAME, SoccerEnv
from soccer_env.teams import Team


class SoccerTeamEnv(gym.Env):
    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 20}

    def __init__(
        self,
        opponent: str | Team = "chaser",
        home_side: str = "west",
        max_cycles: int = SHORT_GAME["max_cycles"],
        render_mode: str | None = None,
        field_config=None,
        ball_progress_reward: float = SHORT_GAME["ball_progress_reward"],
        opponent_kwargs: dict | None = None,
        strict_actions: bool = False,
    ):
        if opponent is None:
            raise ValueError("SoccerTeamEnv needs a scripted opponent (a team name or a Team), not None")
        self.env = SoccerEnv(
            opponent=opponent,
            home_side=home_side,
            max_cycles=max_cycles,
            render_mode=render_mode,
            field_config=field_config,
            ball_progress_reward=ball_progress_reward,
            opponent_kwargs=opponent_kwargs,
            strict_actions=strict_actions,
        )
        self.render_mode = render_mode
        self.players = self.env.possible_agents
        obs, act = self.env.observation_space(self.players[0]), self.env.action_space(self.players[0])
        k = len(self.players)
        self.observation_space = spaces.Box(np.tile(obs.low, k), np.tile(obs.high, k), dtype=np.float32)
        self.action_space = spaces.Box(np.tile(act.low, k), np.tile(act.high, k), dtype=np.float32)

    def _join(self, observations: dict) -> np.ndarray:
        return np.concatenate([observations[a] for a in self.players])

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        observations, infos = self.env.reset(seed=seed, options=options)
        return self._join(observations), infos[self.players[0]]

    def step(self, action):
        try:
            a = np.asarray(action)
        except (TypeError, ValueError):
            a = np.asarray(None)
        if a.dtype.kind not in "biuf" or a.shape != self.action_space.shape:
            raise ValueError(
                f"bad action: expected real numbers of shape {self.action_space.shape} "
                f"(five players' (heading/pi, speed, kick) in a row), got {action!r}"
            )
        rows = a.reshape(len(self.players), -1)
        observations, rewards, terms, truncs, infos = self.env.step(dict(zip(self.players, rows)))
        first = self.players[0]
        return self._join(observations), rewards[first], terms[first], truncs[first], infos[first]

    def snapshot(self) -> dict:
        """``SoccerEnv.snapshot`` of the game underneath."""
        return self.env.snapshot()

    def restore(self, snapshot: dict) -> None:
        self.env.restore(snapshot)

    def render(self):
        return self.env.render()

    def close(self):
        self.env.close()
