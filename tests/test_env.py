"""The PettingZoo face of the field: official suites, determinism, wrappers, bad input."""

import copy
import hashlib
import numbers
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


def test_registered_with_pettingzoo_as_v1():
    assert soccer_env.ENV_ID == "marketsoccer/Soccer-v1"
    with pytest.raises(Exception, match="v1"):  # the pymunk game of v0 is gone: the error says so
        pettingzoo.make("parallel", "marketsoccer/Soccer-v0")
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


def assert_plain_infos(infos: dict) -> None:
    """Every info value is a number, a boolean or a string (or a dict or int array of them):
    nothing that Tianshou's buffer would read as NaN."""

    def plain(v):
        if isinstance(v, dict):
            return all(plain(x) for x in v.values())
        if isinstance(v, np.ndarray):
            return v.dtype.kind in "biu"
        return isinstance(v, (numbers.Number, str, np.bool_)) and not (isinstance(v, float) and np.isnan(v))

    for agent, info in infos.items():
        assert all(plain(v) for v in info.values()), (agent, info)


def test_infos_hold_only_numbers_booleans_and_strings():
    env = soccer_env.parallel_env(opponent="idle", max_cycles=100)
    _, infos = env.reset(seed=0)
    assert_plain_infos(infos)
    assert infos["blue_0"]["goal"] == "" and infos["blue_0"]["last_toucher"] == ""  # the sentinels
    env.field.place_ball((1.2, 0.15), (0.5, 0.0))
    seen = set()
    while env.agents:
        _, _, _, _, infos = env.step({})
        assert_plain_infos(infos)
        seen.add(infos["blue_0"]["goal"])
    assert seen == {"", "blue"}


def test_robots_removed_from_the_game_keep_every_observation_in_its_space():
    env = soccer_env.parallel_env(opponent=None, max_cycles=50)
    obs, _ = env.reset(seed=3)
    env.unwrapped.field.disable(3, remove=True)  # blue_3, west
    env.unwrapped.field.disable(7, remove=True)  # red_2, east: the bench mirrors into its frame
    for _ in range(20):
        obs, *_ = env.step({a: env.action_space(a).sample() for a in env.agents})
        assert all(env.observation_space(a).contains(obs[a]) for a in env.agents)
        assert env.state_space.contains(env.state())
    assert obs["blue_3"][25] < -env.unwrapped.field_config.half_width  # it is on the bench, not the field
    with pytest.raises(ValueError, match="removed"):
        env.unwrapped.field.place_robot(3, (0.0, 0.0), 0.0)


def test_observation_layout_matches_the_geometry():
    env = soccer_env.parallel_env(opponent="idle", home_side="east")
    obs, _ = env.reset(seed=0)
    c = env.field_config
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
@pytest.mark.parametrize(
    "action, what",
    [
        (np.zeros(2, np.float32), "shape"),
        (np.array([0, np.nan, 0], np.float32), "nan"),
        (np.array([0, np.inf, 0], np.float32), "inf"),
        ("fast", "not numbers"),
        (np.array([0, 1j, 0]), "complex"),
        ([0, [1, 2], 0], "ragged"),
        (None, "none"),
        (np.zeros((1, 3), np.float32), "a row"),
    ],
)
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


def test_out_of_range_actions_are_clipped_by_default_and_refused_when_strict():
    def play(strict, action):
        env = soccer_env.parallel_env(opponent="idle", max_cycles=50, strict_actions=strict)
        env.reset(seed=0)
        for _ in range(10):
            env.step({"blue_1": action})
        return env.state()

    over = np.array([1 + 1e-7, 1.5, -3.0], np.float32)  # what RLlib or DDPG may send
    np.testing.assert_array_equal(play(False, over), play(False, np.array([1.0, 1.0, 0.0], np.float32)))
    assert not np.array_equal(play(False, over), play(False, np.zeros(3, np.float32)))
    with pytest.raises(ValueError, match="blue_1.*inside"):
        play(True, over)
    play(True, np.array([1.0, 1.0, 0.0], np.float32))  # in range: strict accepts it


def test_all_agents_with_a_row_each_are_refused_like_one():
    env = soccer_env.parallel_env(max_cycles=50)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"blue_0.*shape \(3,\)"):
        env.step({a: np.zeros((1, 3), np.float32) for a in env.agents})


@pytest.mark.parametrize("bad", [0, -1, 1.7, float("inf"), float("nan"), "10", True])
def test_max_cycles_must_be_a_whole_number(bad):
    with pytest.raises(ValueError, match="max_cycles"):
        soccer_env.parallel_env(max_cycles=bad)
    assert soccer_env.parallel_env(max_cycles=600.0).max_cycles == 600


def test_state_before_reset_says_to_reset():
    env = soccer_env.parallel_env()
    with pytest.raises(RuntimeError, match="reset"):
        env.state()
    with pytest.raises(RuntimeError, match="reset"):
        env.snapshot()
    with pytest.raises(RuntimeError, match="reset"):
        env.view()


def play_on(env, actions):
    """Observations, rewards and states of a run of action dicts, as one list to compare."""
    out = []
    for step in actions:
        obs, rewards, _, truncs, infos = env.step(step)
        out.append(([obs[a].copy() for a in sorted(obs)], rewards, truncs, infos, env.state()))
    return out


def same_trajectory(a, b):
    assert len(a) == len(b)
    for (oa, ra, ta, ia, sa), (ob, rb, tb, ib, sb) in zip(a, b):
        assert all(np.array_equal(x, y) for x, y in zip(oa, ob))
        assert ra == rb and ta == tb and ia == ib
        np.testing.assert_array_equal(sa, sb)


RIGID_DRIFT = pytest.mark.xfail(
    strict=True,
    reason="pymunk keeps solver state a copied space does not carry (viblo/pymunk#181): this game's "
    "restored branch drifts (the ball's velocity, 76 steps on); docs/env.md, 'Branching a game'",
)


@pytest.mark.parametrize(
    "physics, opponent",
    [("soccerbots", "aikhomog"), ("rigid", "riy-hand"), pytest.param("rigid", "riy", marks=RIGID_DRIFT)],
)
def test_restoring_a_snapshot_replays_the_same_trajectory(physics, opponent):
    env = soccer_env.parallel_env(
        opponent=opponent, max_cycles=400, field_config=FieldConfig(physics=physics)
    )
    env.reset(seed=3)
    rng = np.random.default_rng(0)
    moves = [
        {a: rng.uniform([-1, 0, 0], [1, 1, 1]).astype(np.float32) for a in env.agents} for _ in range(300)
    ]
    play_on(env, moves[:100])
    snap = env.snapshot()
    first = play_on(env, moves[100:])
    env.restore(snap)
    same_trajectory(play_on(env, moves[100:]), first)
    # the snapshot pickles, and restores into a fresh env built with the same arguments
    fresh = soccer_env.parallel_env(
        opponent=opponent, max_cycles=400, field_config=FieldConfig(physics=physics)
    )
    fresh.restore(pickle.loads(pickle.dumps(snap)))
    same_trajectory(play_on(fresh, moves[100:]), first)
    # and a reset without a seed after restoring continues the same generator
    env.restore(snap)
    fresh.restore(snap)
    np.testing.assert_array_equal(env.reset()[0]["blue_1"], fresh.reset()[0]["blue_1"])
    with pytest.raises(ValueError, match="different env"):
        soccer_env.parallel_env(opponent="idle", max_cycles=400).restore(snap)


@pytest.mark.parametrize("how", [copy.copy, copy.deepcopy, lambda e: pickle.loads(pickle.dumps(e))])
def test_copies_of_a_live_env_play_on_from_the_same_moment(how):
    env = soccer_env.parallel_env(opponent="aikhomog", max_cycles=300)
    env.reset(seed=8)
    rng = np.random.default_rng(1)
    moves = [
        {a: rng.uniform([-1, 0, 0], [1, 1, 1]).astype(np.float32) for a in env.agents} for _ in range(200)
    ]
    play_on(env, moves[:50])
    clone = how(env)
    assert clone is not env and clone.field is not env.field
    np.testing.assert_array_equal(clone.state(), env.state())
    same_trajectory(play_on(clone, moves[50:]), play_on(env, moves[50:]))
    fresh = how(soccer_env.parallel_env(max_cycles=30))  # never reset: a fresh env
    with pytest.raises(RuntimeError, match="reset"):
        fresh.state()
