"""SoccerTeamEnv, one team as one Gymnasium agent: Gymnasium's checker, the registry, the layout."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import soccer_env
from soccer_env import SHORT_GAME, SoccerTeamEnv


def test_passes_gymnasiums_env_checker():
    check_env(SoccerTeamEnv(opponent="riy", max_cycles=50), skip_render_check=False)


def test_registered_with_gymnasium_and_starts_short():
    env = gymnasium.make("marketsoccer/SoccerTeam-v0", opponent="riy")
    assert isinstance(env.unwrapped, SoccerTeamEnv)
    inner = env.unwrapped.env
    assert inner.max_cycles == SHORT_GAME["max_cycles"]
    assert inner.ball_progress_reward == SHORT_GAME["ball_progress_reward"]
    assert type(inner.opponent).__name__ == "RIYTeam"


def test_observations_and_actions_are_the_players_in_a_row():
    single = SoccerTeamEnv(opponent="aikhomog", max_cycles=60, ball_progress_reward=1.0)
    multi = soccer_env.parallel_env(opponent="aikhomog", max_cycles=60, ball_progress_reward=1.0)
    obs, info = single.reset(seed=4)
    mobs, minfos = multi.reset(seed=4)
    for _ in range(60):
        np.testing.assert_array_equal(obs, np.concatenate([mobs[f"blue_{k}"] for k in range(5)]))
        assert info == minfos["blue_0"]
        action = single.action_space.sample()
        obs, reward, terminated, truncated, info = single.step(action)
        mobs, mrew, _, mtrunc, minfos = multi.step({f"blue_{k}": action[3 * k : 3 * k + 3] for k in range(5)})
        assert reward == mrew["blue_0"] and truncated == mtrunc["blue_0"] and not terminated
    assert truncated


@pytest.mark.parametrize("bad", [np.zeros(14), np.zeros((5, 3)), "go", np.full(15, np.nan)])
def test_bad_actions_raise_value_error(bad):
    env = SoccerTeamEnv(max_cycles=10)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="shape|blue_0"):
        env.step(bad)
    with pytest.raises(ValueError, match="scripted opponent"):
        SoccerTeamEnv(opponent=None)


def test_snapshot_restores_the_game_underneath():
    env = SoccerTeamEnv(opponent="riy", max_cycles=200)
    env.reset(seed=1)
    moves = [env.action_space.sample() for _ in range(100)]
    for a in moves[:30]:
        env.step(a)
    snap = env.snapshot()
    first = [env.step(a)[0] for a in moves[30:]]
    env.restore(snap)
    assert all(np.array_equal(x, env.step(a)[0]) for x, a in zip(first, moves[30:]))
