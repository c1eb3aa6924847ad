"""The PettingZoo loop on environments no one here wrote, and on a small masked one written to check masks."""

import numpy as np
import pettingzoo
import pytest
from gymnasium import spaces
from pettingzoo import ParallelEnv

from learners import QLambdaConfig, make_agents, per_variable_tiling, run_episode


class MaskedEnv(ParallelEnv):
    """Two agents; random masks in infos; Discrete(3, start=1); `b` terminates early, `a` is truncated."""

    metadata = {"name": "masked_v0"}
    possible_agents = ["a", "b"]

    # one space object per agent and call, as PettingZoo's tests expect
    _observation_space = spaces.Box(0.0, 1.0, (2, 1), np.float32)
    _action_space = spaces.Discrete(3, start=1)

    def observation_space(self, agent):
        return self._observation_space

    def action_space(self, agent):
        return self._action_space

    def _infos(self):
        self.masks = {
            a: self.rng.permutation(np.array([1, 0, self.rng.integers(2)], dtype=np.int8))
            for a in self.agents
        }
        return {a: {"action_mask": self.masks[a]} for a in self.agents}

    def _obs(self):
        return {a: self.rng.uniform(0, 1, (2, 1)).astype(np.float32) for a in self.agents}

    def reset(self, seed=None, options=None):
        self.rng, self.t, self.agents = np.random.default_rng(seed), 0, self.possible_agents[:]
        self.taken = []
        return self._obs(), self._infos()

    def step(self, actions):
        assert set(actions) == set(self.agents)
        for agent, action in actions.items():
            assert self.masks[agent][action - 1] == 1, "a masked action was taken"
            self.taken.append(action)
        self.t += 1
        terminations = {a: a == "b" and self.t == 10 for a in self.agents}
        truncations = {a: self.t == 30 for a in self.agents}
        rewards = {a: float(actions[a]) for a in self.agents}
        obs = self._obs()
        self.agents = [a for a in self.agents if not (terminations[a] or truncations[a])]
        return obs, rewards, terminations, truncations, self._infos()


def test_masks_from_infos_are_honoured_and_agents_leave_when_done():
    env = MaskedEnv()
    agents = make_agents(env, config=QLambdaConfig(epsilon=0.5), rng=0)
    for seed in range(5):
        returns = run_episode(env, agents, seed=seed)
        assert set(returns) == {"a", "b"} and len(env.taken) == 30 + 10
        assert set(env.taken) <= {1, 2, 3} and len(set(env.taken)) > 1
    assert agents["a"].weights is agents["b"].weights and agents["a"].weights.any()
    frozen = agents["a"].weights.copy()
    run_episode(env, agents, seed=9, learn=False)
    assert np.array_equal(frozen, agents["a"].weights)


def test_agents_can_own_their_tables_and_seeding_repeats_a_run():
    def run():
        env = MaskedEnv()
        agents = make_agents(env, config=QLambdaConfig(epsilon=0.5), rng=1, shared=False)
        run_episode(env, agents, seed=3)
        return agents, env.taken

    (first, taken), (again, taken_again) = run(), run()
    assert first["a"].weights is not first["b"].weights
    assert taken == taken_again and np.array_equal(first["a"].weights, again["a"].weights)


def test_mpe2_simple_spread_runs_unchanged():
    from mpe2 import simple_spread_v3 as simple_spread  # a test extra

    env = simple_spread.parallel_env(max_cycles=25)
    with pytest.raises(ValueError, match="unbounded"):
        make_agents(env, rng=0)
    n_obs = env.observation_space(env.possible_agents[0]).shape[0]
    agents = make_agents(env, per_variable_tiling(np.full(n_obs, -2.0), np.full(n_obs, 2.0)), rng=0)
    returns = [run_episode(env, agents, seed=s) for s in range(3)]
    assert all(set(r) == set(env.possible_agents) for r in returns)
    assert agents[env.possible_agents[0]].weights.any()


def test_pettingzoos_own_pursuit_runs_unchanged(monkeypatch):
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    env = pettingzoo.make("parallel", "sisl/pursuit-v5", max_cycles=15, n_evaders=5, n_pursuers=4)
    agents = make_agents(env, rng=0, tiles=4, tilings=2)  # the Box is bounded: tiled over its own bounds
    returns = run_episode(env, agents, seed=0)
    assert set(returns) == set(env.possible_agents)
    assert agents[env.possible_agents[0]].coder.n_inputs == 7 * 7 * 3


def test_spaces_that_do_not_fit_are_refused():
    class DictEnv(MaskedEnv):
        def observation_space(self, agent):
            return spaces.Dict({"x": spaces.Box(0, 1, (2,))})

    with pytest.raises(ValueError, match="expected a Box observation space"):
        make_agents(DictEnv(), rng=0)
    env = MaskedEnv()
    agents = make_agents(env, rng=0)
    del agents["b"]
    with pytest.raises(ValueError, match=r"missing \['b'\]"):
        run_episode(env, agents, seed=0)
