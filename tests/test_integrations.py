"""The libraries RL users bring, as docs/env.md's "Use it from" shows them: each block runs as
written, a few hundred CPU steps (RLlib PPO, Tianshou's collector with the market's masked Dict
observation, SB3 PPO through the single-agent face and through SuperSuit, a CleanRL-style loop),
and then what it left behind is checked."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

pytestmark = pytest.mark.slow

DOC = (Path(__file__).parents[1] / "docs" / "env.md").read_text()
USE = DOC[DOC.index("## Use it from") :]
BLOCKS = dict(re.findall(r"### ([^\n(]+?)\s*(?:\([^\n]*\))?\n```python\n(.*?)```", USE, re.S))


def run(name: str) -> dict:
    namespace: dict = {}
    exec(compile(BLOCKS[name], f"docs/env.md ({name})", "exec"), namespace)
    return namespace


def test_the_section_has_a_block_per_library():
    assert set(BLOCKS) == {
        "RLlib",
        "Tianshou",
        "Stable-Baselines3",
        "Stable-Baselines3 in worker processes",
        "SuperSuit",
        "A CleanRL-style loop",
    }


def test_rllib_ppo_trains_one_iteration():
    result = run("RLlib")["result"]
    assert result["training_iteration"] == 1
    assert result["num_env_steps_sampled_lifetime"] >= 200


def test_tianshou_collector_reads_the_market_mask_from_the_dict_observation():
    ns = run("Tianshou")  # its NaN check on the buffer would abort on a None in the infos
    assert ns["stats"].n_collected_steps == 300
    buffer = ns["buffer"]
    data = buffer[np.arange(len(buffer))]
    mask, act = np.asarray(data.obs.mask), np.asarray(data.act)
    assert (mask.sum(axis=1) == 1).sum() > 0  # the primary attacker's turns: ATTACKER only
    assert mask[np.arange(len(act)), act].all()  # greedy and random actions both kept to the mask


def test_sb3_ppo_through_the_single_agent_face():
    ns = run("Stable-Baselines3")
    assert ns["model"].num_timesteps == 256
    env = ns["env"]
    action, _ = ns["model"].predict(env.reset(seed=0)[0], deterministic=True)
    obs, reward, terminated, truncated, info = env.step(action)
    assert env.observation_space.contains(obs) and not terminated and isinstance(info["goal"], str)


def test_sb3_subproc_workers_find_the_id_through_its_module():
    """Each SubprocVecEnv worker is a fresh process: the colon id imports marketsoccer there."""
    ns = run("Stable-Baselines3 in worker processes")
    assert ns["model"].num_timesteps == 128


def test_sb3_ppo_through_supersuit():
    assert run("SuperSuit")["model"].num_timesteps >= 640


def test_a_cleanrl_style_loop():
    ns = run("A CleanRL-style loop")
    assert ns["obs"].shape == (2, 155) and np.isfinite(ns["returns"]).all()
