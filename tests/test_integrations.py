"""The libraries RL users bring, each run for a few hundred CPU steps on our envs: RLlib PPO,
Tianshou's collector with the masked Dict observation, SB3 PPO through SuperSuit and through the
single-agent face. docs/env.md's "Use it from" section shows the same calls."""

from __future__ import annotations

import numpy as np
import pytest
from pettingzoo.utils.conversions import parallel_to_aec

import market
import soccer_env

pytestmark = pytest.mark.slow


def test_rllib_ppo_trains_one_iteration_on_the_field():
    ray = pytest.importorskip("ray")
    from ray.rllib.algorithms.ppo import PPOConfig
    from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv
    from ray.tune.registry import register_env

    register_env("marketsoccer_soccer", lambda cfg: ParallelPettingZooEnv(
        soccer_env.parallel_env(opponent="chaser", max_cycles=100)))
    ray.init(num_cpus=1, include_dashboard=False, log_to_driver=False)
    try:
        config = (PPOConfig().environment("marketsoccer_soccer")
                  .env_runners(num_env_runners=0, rollout_fragment_length=40)
                  .training(train_batch_size=200, minibatch_size=100, num_epochs=1)
                  .multi_agent(policies={"team"}, policy_mapping_fn=lambda agent_id, *a, **k: "team")
                  .debugging(seed=0))
        algo = config.build_algo()
        result = algo.train()
        algo.stop()
    finally:
        ray.shutdown()
    assert result["training_iteration"] == 1
    assert result["num_env_steps_sampled_lifetime"] >= 200


def test_tianshou_collector_reads_the_market_mask_from_the_dict_observation():
    torch = pytest.importorskip("torch")
    from tianshou.algorithm.modelfree.dqn import DiscreteQLearningPolicy
    from tianshou.algorithm.multiagent.marl import MultiAgentPolicy
    from tianshou.data import Collector, VectorReplayBuffer
    from tianshou.env import DummyVectorEnv, PettingZooEnv
    from tianshou.utils.net.common import Net

    def make():
        return PettingZooEnv(parallel_to_aec(
            market.parallel_env(opponent="chaser", max_cycles=60, mask_in_observation=True)))

    env = make()
    torch.manual_seed(0)
    shape = env.observation_space["observation"].shape
    policy = MultiAgentPolicy({a: DiscreteQLearningPolicy(
        model=Net(state_shape=shape, action_shape=4, hidden_sizes=[32]), action_space=env.action_space,
        eps_training=0.5) for a in env.agents})
    policy.agent_idx = env.agent_idx
    buffer = VectorReplayBuffer(1000, 1)
    collector = Collector(policy, DummyVectorEnv([make]), buffer, exploration_noise=True)
    collector.reset()  # its NaN check on the buffer would abort on a None in the infos
    assert collector.collect(n_step=300).n_collected_steps == 300
    data = buffer[np.arange(len(buffer))]
    mask, act = np.asarray(data.obs.mask), np.asarray(data.act)
    assert (mask.sum(axis=1) == 1).sum() > 0  # the primary attacker's turns: ATTACKER only
    assert mask[np.arange(len(act)), act].all()  # greedy and random actions both kept to the mask


def test_sb3_ppo_through_supersuit():
    torch = pytest.importorskip("torch")
    import supersuit as ss
    from stable_baselines3 import PPO

    torch.manual_seed(0)  # not PPO(seed=...): it calls venv.seed(), which SuperSuit's vec env lacks
    venv = ss.pettingzoo_env_to_vec_env_v1(soccer_env.parallel_env(opponent="chaser", max_cycles=100))
    venv = ss.concat_vec_envs_v1(venv, 1, num_cpus=0, base_class="stable_baselines3")
    model = PPO("MlpPolicy", venv, n_steps=64, batch_size=160, n_epochs=1, device="cpu")
    model.learn(total_timesteps=640)  # 64 steps of 5 agents, twice
    assert model.num_timesteps >= 640
    venv.close()


def test_sb3_ppo_through_the_single_agent_face():
    pytest.importorskip("stable_baselines3")
    import gymnasium
    from stable_baselines3 import PPO

    env = gymnasium.make("marketsoccer/SoccerTeam-v0", opponent="riy", max_cycles=100)
    model = PPO("MlpPolicy", env, n_steps=128, batch_size=64, n_epochs=1, seed=0, device="cpu")
    model.learn(total_timesteps=256)
    assert model.num_timesteps == 256
    action, _ = model.predict(env.reset(seed=0)[0], deterministic=True)
    assert action.shape == (15,)  # SB3 clips to the space itself; the env would clip it too
    obs, reward, terminated, truncated, info = env.step(action)
    assert env.observation_space.contains(obs) and not terminated and isinstance(info["goal"], str)
