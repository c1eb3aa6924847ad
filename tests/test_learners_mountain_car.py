"""The Mountain Car yardstick, short and seeded: Sutton and Barto's features, epsilon = 0 (so Sarsa)."""

import gymnasium as gym
import numpy as np
import pytest

from learners import QLambdaAgent, QLambdaConfig, TileCoder, TileCoderConfig, TilingGroup

FEATURES = TileCoderConfig(
    n_inputs=2,
    groups=(
        TilingGroup(
            variables=(0, 1), tile_widths=(1.7 / 8, 0.14 / 8), low=(-1.2, -0.07), high=(0.5, 0.07), tilings=8
        ),
    ),
)


def steps_per_episode(algorithm, lambda_, episodes, seed):
    env = gym.make("MountainCar-v0").unwrapped  # the 200-step limit lifted
    config = QLambdaConfig(
        algorithm=algorithm, alpha=0.5, gamma=1.0, lambda_=lambda_, epsilon=0.0
    )  # 0.5 / 8 per tile
    agent = QLambdaAgent(TileCoder(FEATURES), 3, config, rng=seed)
    steps = []
    for episode in range(episodes):
        obs, _ = env.reset(seed=seed * 10_000 + episode)
        action, n = agent.begin_episode(obs), 0
        while action is not None:
            obs, reward, terminated, _, _ = env.step(action)
            action, n = agent.step(reward, obs, terminated), n + 1
        steps.append(n)
    return np.array(steps)


@pytest.mark.parametrize("algorithm", ["watkins", "peng"])
def test_sarsa_lambda_0_9_averages_under_300_steps_over_its_first_50_episodes(algorithm):
    steps = steps_per_episode(algorithm, 0.9, episodes=50, seed=0)
    assert steps.mean() < 300  # reference: about 200-250; this run gives about 250
    assert steps[40:].mean() < 200


def test_one_step_sarsa_gets_to_about_150_steps_within_100_episodes():
    steps = steps_per_episode("watkins", 0.0, episodes=100, seed=0)
    assert steps[90:].mean() < 170  # reference: about 150; this run gives about 130
