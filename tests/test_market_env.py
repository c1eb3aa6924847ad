"""MarketCoordinator: PettingZoo suites, the 33-variable state, overrides, the semi-MDP option, and
equivalence with MarketTeam."""

from __future__ import annotations

import copy
import math
import pickle

import numpy as np
import pettingzoo
import pytest
from pettingzoo.test import api_test, max_cycles_test, parallel_api_test, render_test
from pettingzoo.utils.conversions import parallel_to_aec

from soccer_env import SoccerEnv, play_match

import market
from market import CommConfig, MarketConfig, MarketCoordinator, MarketTeam, Role
from tests.test_env import assert_plain_infos


def test_parallel_api():
    parallel_api_test(market.parallel_env(opponent="chaser", max_cycles=60), num_cycles=100)


def test_aec_api():
    api_test(parallel_to_aec(market.parallel_env(opponent="chaser", max_cycles=60)), num_cycles=100)


def test_render():
    render_test(lambda render_mode=None: market.env(opponent="chaser", render_mode=render_mode))


def test_max_cycles():
    max_cycles_test(market)


def test_registered_and_picklable():
    assert market.ENV_ID == "marketsoccer/MarketSoccer-v1"
    env = pettingzoo.make("parallel", market.ENV_ID, opponent="chaser", max_cycles=5)
    assert isinstance(env.unwrapped, MarketCoordinator)
    clone = pickle.loads(pickle.dumps(env.unwrapped))
    assert clone.possible_agents == ["blue_1", "blue_2", "blue_3", "blue_4"]


def test_state_layout_masks_and_overrides():
    env = market.parallel_env(opponent="chaser", max_cycles=200)
    obs, infos = env.reset(seed=4)
    for _ in range(200):
        view = env.view()
        perceptual = env.env._observations()
        attackers = [a for a in env.agents if infos[a]["role"] == Role.ATTACKER]
        assert len(attackers) == 1  # the market always has one primary attacker among four
        for a in env.agents:
            k = int(a[5:])
            o = obs[a]
            assert o.shape == (33,) and o.dtype == np.float32 and env.observation_space(a).contains(o)
            np.testing.assert_array_equal(o[:24], perceptual[a][:24])
            box = env.market.radio.mailboxes[k]
            np.testing.assert_allclose(o[24:28], box.c_es[1:], rtol=1e-6)
            np.testing.assert_allclose(o[28:32], box.c_defender[1:], rtol=1e-6)
            nearest = 1 + np.argmin(np.hypot(*(view.own_pos[1:] - view.ball).T))
            assert o[32] == nearest
            mask = infos[a]["action_mask"]
            assert mask.dtype == np.int8
            assert infos[a]["overridden"] == (a in attackers)
            assert mask.tolist() == ([1, 0, 0, 0] if a in attackers else [1, 1, 1, 1])
        obs, rewards, terms, truncs, infos = env.step({a: Role.DEFENDER for a in env.agents})
    assert not env.agents


def test_every_passive_player_plays_the_role_it_chose():
    env = market.parallel_env(opponent="chaser", max_cycles=30)
    env.reset(seed=2)
    played = []
    original = env.market.act

    def spy(view, decision, roles):
        played.append((list(decision.roles), list(roles)))
        return original(view, decision, roles)

    env.market.act = spy
    for _ in range(30):
        env.step({a: Role.THIRD for a in env.agents})
    for market_roles, roles in played:
        assert roles[0] == Role.GOALIE
        for k in range(1, 5):
            assert roles[k] == (Role.ATTACKER if market_roles[k] == Role.ATTACKER else Role.THIRD)


def test_semi_mdp_decides_every_k_steps():
    env = market.parallel_env(opponent="chaser", decision_interval=5, max_cycles=7)
    env.reset(seed=0)
    steps = []
    while env.agents:
        *_, truncs, infos = env.step({a: 1 for a in env.agents})
        steps.append(infos["blue_1"]["steps"])
    assert steps == [5] * 7 and env.env.field.cycle == 35
    with pytest.raises(ValueError):
        market.parallel_env(opponent="chaser", decision_interval=0)


@pytest.mark.parametrize(
    "bad", [4, -1, 1.5, math.inf, math.nan, "x", 1j, None, np.array([1, 2]), np.array([1]), [1]]
)
def test_bad_roles_are_refused_naming_the_agent(bad):
    env = market.parallel_env(opponent="chaser", max_cycles=5)
    env.reset(seed=0)
    before = env.state()
    with pytest.raises(ValueError, match=r"blue_2.*role 0\.\.3"):
        env.step({"blue_1": 1, "blue_2": bad})
    np.testing.assert_array_equal(env.state(), before)  # nothing applied
    with pytest.raises(ValueError, match="unknown agent 'blue_0'"):
        env.step({"blue_0": 1})
    env.step({"blue_1": np.int64(2), "blue_2": 3.0, "blue_3": np.array(1)})  # whole numbers of any type


@pytest.mark.parametrize(
    "name, bad",
    [
        ("max_cycles", 0),
        ("max_cycles", math.inf),
        ("max_cycles", 1.7),
        ("decision_interval", 0),
        ("decision_interval", math.nan),
    ],
)
def test_max_cycles_and_interval_must_be_whole_numbers(name, bad):
    with pytest.raises(ValueError, match=name):
        market.parallel_env(opponent="chaser", **{name: bad})


@pytest.mark.parametrize(
    "field, bad",
    [
        ("mu_1", math.nan),
        ("mu_7", -1.0),
        ("mu_3", math.inf),
        ("role_inertia", math.nan),
        ("aim_points", 0),
        ("aim_points", 2.5),
        ("aim_span", 1.5),
        ("pass_range", 0.0),
        ("lane_margin", -0.1),
        ("pass_lead", math.inf),
        ("comm", "perfect"),
        ("mu_2", True),
    ],
)
def test_market_config_validates_every_field(field, bad):
    with pytest.raises(ValueError, match=rf"MarketConfig\.{field}: expected "):
        MarketConfig(**{field: bad})


@pytest.mark.parametrize("field, bad", [("loss", math.nan), ("loss", 1.0), ("latency", -1), ("latency", 1.5)])
def test_comm_config_validates_every_field(field, bad):
    with pytest.raises(ValueError, match=rf"CommConfig\.{field}: expected "):
        CommConfig(**{field: bad})


def test_state_before_reset_says_to_reset():
    with pytest.raises(RuntimeError, match="reset"):
        market.parallel_env(opponent="chaser").state()


def test_infos_hold_only_numbers_booleans_and_strings():
    env = market.parallel_env(opponent="chaser", max_cycles=200)
    _, infos = env.reset(seed=1)
    while env.agents:
        assert_plain_infos(infos)
        *_, infos = env.step({a: 1 for a in env.agents})
    assert infos["blue_1"]["goal"] in ("", "blue", "red")


def test_mask_in_observation_is_pettingzoos_dict_form():
    env = market.parallel_env(opponent="chaser", max_cycles=100, mask_in_observation=True)
    parallel_api_test(env, num_cycles=100)
    api_test(market.env(opponent="chaser", max_cycles=60, mask_in_observation=True), num_cycles=60)
    space = env.observation_space("blue_1")
    assert set(space.spaces) == {"observation", "action_mask"}
    assert space["action_mask"].dtype == np.int8
    plain = market.parallel_env(opponent="chaser", max_cycles=100)
    obs, infos = env.reset(seed=2)
    flat, _ = plain.reset(seed=2)
    for _ in range(100):
        for a in env.agents:
            assert space.contains(obs[a])
            np.testing.assert_array_equal(obs[a]["action_mask"], infos[a]["action_mask"])
            np.testing.assert_array_equal(obs[a]["observation"], flat[a])
        assert sum(obs[a]["action_mask"].sum() == 1 for a in env.agents) == 1  # the attacker's
        actions = {a: 3 for a in env.agents}
        obs, _, _, _, infos = env.step(actions)
        flat, *_ = plain.step(actions)


def roles_run(env, moves):
    out = []
    for roles in moves:
        obs, rewards, _, truncs, infos = env.step(roles)
        out.append(
            (
                [obs[a].copy() for a in sorted(obs)],
                rewards,
                truncs,
                {a: {k: v for k, v in i.items() if k != "action_mask"} for a, i in infos.items()},
                env.state(),
            )
        )
    return out


def test_snapshot_restore_and_copies_replay_the_same_game():
    env = market.parallel_env(
        opponent="aikhomog", max_cycles=400, market_config=MarketConfig(comm=CommConfig(loss=0.3, latency=2))
    )  # a lossy radio: the market's generator and mailboxes matter
    env.reset(seed=6)
    rng = np.random.default_rng(2)
    moves = [{a: int(rng.integers(4)) for a in env.agents} for _ in range(300)]
    roles_run(env, moves[:80])
    snap = env.snapshot()
    clone = copy.deepcopy(env)
    first = roles_run(env, moves[80:])
    env.restore(pickle.loads(pickle.dumps(snap)))
    for other in (env, clone):
        again = roles_run(other, moves[80:])
        for (oa, ra, ta, ia, sa), (ob, rb, tb, ib, sb) in zip(first, again):
            assert all(np.array_equal(x, y) for x, y in zip(oa, ob)) and ra == rb and ta == tb and ia == ib
            np.testing.assert_array_equal(sa, sb)
    with pytest.raises(ValueError, match="decision_interval or market_config"):
        market.parallel_env(opponent="aikhomog", max_cycles=400).restore(snap)


@pytest.mark.parametrize("remove", [False, True])
def test_disabled_player_drops_out_and_the_rest_reassign(remove):
    env = market.parallel_env(opponent="chaser", max_cycles=300)
    obs, infos = env.reset(seed=5)
    for t in range(300):
        if t == 100:
            env.disable(3, remove)
        obs, rewards, terms, truncs, infos = env.step({a: infos[a]["role"] % 4 for a in env.agents})
        roles = {int(a[5:]): infos[a]["role"] for a in infos}
        if t >= 100:
            assert roles[3] == Role.OUT
            assert sorted(roles[k] for k in (1, 2, 4)) == [Role.ATTACKER, Role.SECOND, Role.DEFENDER]
            assert obs["blue_1"][24 + 2] == env.observation_space("blue_1").high[24 + 2]
            assert all(env.observation_space(a).contains(obs[a]) for a in obs)  # a benched robot too


def test_market_roles_reproduce_market_team_exactly():
    """The coordinator, driven by the market's own roles, plays MarketTeam's game step for step."""
    seed, steps = 11, 1500
    coordinator = market.parallel_env(opponent="chaser", max_cycles=steps)
    obs, infos = coordinator.reset(seed=seed)

    env = SoccerEnv(opponent="chaser", max_cycles=steps)
    env.reset(seed=seed)
    team = MarketTeam()
    team.reset(env.field_config, env.np_random.spawn(1)[0])
    for _ in range(steps):
        motors = team.act(env.view())
        env.step({f"blue_{k}": motors[k] for k in range(5)})
        *_, infos = coordinator.step({a: int(infos[a]["role"]) for a in coordinator.agents})
        np.testing.assert_array_equal(coordinator.state(), env.state())
    # and it is play_match's game too (chaser draws nothing from its generator)
    result = play_match("market", "chaser", seed=seed, max_cycles=steps)
    assert result.score == (int(coordinator.env.field.score[0]), int(coordinator.env.field.score[1]))
