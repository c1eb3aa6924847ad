"""The PettingZoo face of the field: official suites, determinism, wrappers, bad input."""

import hashlib
import pickle
import subprocess
import sys

import numpy as np
import pettingzoo
import pytest
from pettingzoo.test import api_test, max_cycles_test, parallel_api_test, render_test

import soccer_env
from soccer_env import FieldConfig, make_team


def test_parallel_api():
    parallel_api_test(soccer_env.parallel_env(max_cycles=400), num_cycles=400)


def test_parallel_api_self_play_from_the_east():
    parallel_api_test(soccer_env.parallel_env(opponent=None, home_side="east"), num_cycles=300)


def test_aec_api_checks_observations_lie_in_their_spaces():
    api_test(soccer_env.env(max_cycles=300), num_cycles=300)


def test_render():
    render_test(lambda render_mode=None: soccer_env.env(render_mode=render_mode, max_cycles=50))


def test_max_cycles_is_exact():
    max_cycles_test(soccer_env)
    env = soccer_env.parallel_env(max_cycles=7)
    env.reset(seed=0)
    for step in range(1, 8):
        _, _, term, trunc, _ = env.step({})
        assert all(trunc.values()) == (step == 7) and not any(term.values())
    assert env.agents == []
    with pytest.raises(RuntimeError, match="reset"):
        env.step({})


def test_registered_with_pettingzoo():
    par = pettingzoo.make("parallel", soccer_env.ENV_ID, max_cycles=5)
    aec = pettingzoo.make("aec", soccer_env.ENV_ID, max_cycles=5)
    assert isinstance(par, soccer_env.SoccerEnv)
    par.reset(seed=1)
    aec.reset(seed=1)
    assert aec.agents == par.agents == [f"blue_{k}" for k in range(5)]


def test_spaces_are_identical_objects_and_observations_fit():
    env = soccer_env.parallel_env(opponent=None)
    obs, infos = env.reset(seed=3)
    assert env.agents == [f"blue_{k}" for k in range(5)] + [f"red_{k}" for k in range(5)]
    for a in env.agents:
        assert env.observation_space(a) is env.observation_space(a)
        assert env.action_space(a) is env.action_space(a)
        assert obs[a].dtype == np.float32 and env.observation_space(a).contains(obs[a])
    assert env.state_space.contains(env.state())
    assert set(infos["blue_2"]) == {"score", "time", "goal", "last_toucher", "can_kick"}


def test_robots_removed_from_the_game_keep_every_observation_in_its_space():
    env = soccer_env.parallel_env(opponent=None, max_cycles=50)
    obs, _ = env.reset(seed=3)
    env.unwrapped.field.disable(3, remove=True)  # blue_3, west
    env.unwrapped.field.disable(7, remove=True)  # red_2, east: the bench mirrors into its frame
    for _ in range(20):
        obs, *_ = env.step({a: env.action_space(a).sample() for a in env.agents})
        assert all(env.observation_space(a).contains(obs[a]) for a in env.agents)
        assert env.state_space.contains(env.state())
    assert obs["blue_3"][25] < -env.unwrapped.config.half_width  # it is on the bench, not the field
    with pytest.raises(ValueError, match="removed"):
        env.unwrapped.field.place_robot(3, (0.0, 0.0), 0.0)


def test_observation_layout_matches_the_geometry():
    env = soccer_env.parallel_env(opponent="idle", home_side="east")
    obs, _ = env.reset(seed=0)
    c = env.config
    # blue plays from the east, but sees its own goal at -x: blue_0 stands on it, facing +x
    o = obs["blue_0"]
    own_x = -(c.half_length - 0.17)  # the goalie's kick-off spot, 1.2 from the centre
    np.testing.assert_allclose(o[24:26], [own_x, 0.0], atol=1e-6)
    np.testing.assert_allclose(o[26:28], [1.0, 0.0], atol=1e-6)
    np.testing.assert_allclose(o[0:2], [1.2, 0.0], atol=1e-6)  # ball at the centre, straight ahead
    np.testing.assert_allclose(o[2:4], [2 * c.half_length - 0.17, 0.0], atol=1e-5)  # opponents' goal
    assert o[4] == pytest.approx(0.17, abs=1e-5) and abs(o[5]) == pytest.approx(np.pi)  # own goal, behind
    # blue_1 stands on its kick-off or its receiving spot, whichever side drew the kick-off
    expected = []
    for spots in (c.kickoff_spots, c.receive_spots):
        mate1 = np.array(spots[1]) - np.array([own_x, 0.0])
        expected.append([np.hypot(*mate1) - c.robot_radius, np.arctan2(mate1[1], mate1[0])])
    assert any(np.allclose(o[6:8], e, atol=1e-5) for e in expected)
    assert o[30] == 0.0 and obs["blue_4"][30] == 1.0


def rollout(seed, steps, opponent="chaser"):
    env = soccer_env.parallel_env(opponent=opponent, max_cycles=steps)
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    digest = hashlib.sha256()
    while env.agents:
        actions = {a: rng.uniform([-1, 0, 0], [1, 1, 1]).astype(np.float32) for a in env.agents}
        obs, rewards, _, _, infos = env.step(actions)
        for a in sorted(obs):
            digest.update(obs[a].tobytes())
        digest.update(env.state().tobytes())
    return digest.hexdigest(), infos["blue_0"]["score"]


@pytest.mark.slow
def test_same_seed_same_actions_same_game_bit_for_bit():
    first = rollout(seed=11, steps=12_000)
    assert rollout(seed=11, steps=12_000) == first
    assert rollout(seed=12, steps=12_000)[0] != first[0]


@pytest.mark.slow
def test_determinism_holds_in_a_fresh_process():
    code = "from tests.test_env import rollout; print(rollout(5, 3000)[0])"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == rollout(5, 3000)[0]


def test_reset_without_seed_continues_the_generator():
    env = soccer_env.parallel_env(max_cycles=50)
    env.reset(seed=4)
    kick_offs = {env.reset()[1]["blue_0"]["score"]["blue"] for _ in range(3)}
    assert kick_offs == {0}


def test_env_pickles_and_copies_into_workers():
    env = soccer_env.parallel_env(opponent="idle", max_cycles=20)
    clone = pickle.loads(pickle.dumps(env))
    a, _ = env.reset(seed=2)
    b, _ = clone.reset(seed=2)
    np.testing.assert_array_equal(a["blue_3"], b["blue_3"])


def test_supersuit_vector_env_steps():
    import supersuit as ss  # a test extra, installed by make test
    env = soccer_env.parallel_env(max_cycles=30)
    venv = ss.pettingzoo_env_to_vec_env_v1(env)
    venv = ss.concat_vec_envs_v1(venv, 2, num_cpus=0, base_class="gymnasium")
    obs, _ = venv.reset(seed=0)
    assert obs.shape == (10, 31)
    for _ in range(35):  # past the end of an episode, so the auto-reset is exercised
        obs, rew, term, trunc, _ = venv.step(np.tile([[0.0, 1.0, 1.0]], (10, 1)).astype(np.float32))
    assert obs.shape == (10, 31) and rew.shape == (10,)
    venv.close()


def test_a_goal_rewards_the_scorers_and_fines_the_conceders():
    env = soccer_env.parallel_env(opponent="idle", max_cycles=100)
    env.reset(seed=0)
    env.field.place_ball((1.2, 0.15), (0.5, 0.0))  # blue (west) shoots past the east goalie into the goal
    for _ in range(10):
        _, rewards, _, _, infos = env.step({})
        if infos["blue_0"]["goal"]:
            break
    assert infos["blue_0"]["goal"] == "blue" and infos["blue_3"]["score"] == {"blue": 1, "red": 0}
    assert all(r == 1.0 for r in rewards.values())


def test_ball_progress_shaping_is_off_by_default_and_signed_when_on():
    for weight, expect in [(0.0, 0.0), (2.0, 2.0 * 0.5 * 0.05)]:
        env = soccer_env.parallel_env(opponent="idle", home_side="east", ball_progress_reward=weight)
        env.reset(seed=0)
        env.field.place_ball((0.0, 0.6), (-0.5, 0.0))  # towards the west goal: blue's attack
        _, rewards, _, _, _ = env.step({})
        assert rewards["blue_1"] == pytest.approx(expect, rel=0.05)


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize("action, what", [
    (np.zeros(2, np.float32), "shape"),
    (np.array([0, np.nan, 0], np.float32), "nan"),
    (np.array([0, 1.5, 0], np.float32), "outside"),
    ("fast", "not numbers"),
])
def test_bad_actions_name_the_agent_and_apply_nothing(action, what):
    env = soccer_env.parallel_env(max_cycles=50)
    env.reset(seed=0)
    before = env.state()
    with pytest.raises(ValueError, match=r"blue_2.*shape \(3,\)"):
        env.step({"blue_1": np.array([0, 1, 0], np.float32), "blue_2": action})
    assert env.field.cycle == 0
    np.testing.assert_array_equal(env.state(), before)


def test_unknown_agent_and_unknown_team():
    env = soccer_env.parallel_env(max_cycles=50)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="unknown agent 'red_0'"):
        env.step({"red_0": np.zeros(3, np.float32)})
    with pytest.raises(ValueError, match="unknown team 'nosuch'.*chaser"):
        soccer_env.parallel_env(opponent="nosuch")
    with pytest.raises(ValueError, match="unknown team"):
        make_team("nosuch")
    with pytest.raises(ValueError, match="home_side"):
        soccer_env.parallel_env(home_side="north")
    with pytest.raises(ValueError, match="FieldConfig.*half_length"):
        FieldConfig(half_length=-1)
