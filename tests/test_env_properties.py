"""Property-based (Hypothesis): random configs, action dicts and actions thrown at both envs give
a clear ValueError or a valid step, never another exception, never an observation outside its
space."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import soccer_env
from soccer_env import FieldConfig

import market
from market import MarketConfig

SETTINGS = settings(
    max_examples=40,
    deadline=None,
    database=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)

odd = st.sampled_from([math.nan, math.inf, -math.inf, -1.0, 0.0, 1e9, 1e-9])
real = st.floats(allow_nan=True, allow_infinity=True, width=32)


def number(lo, hi):
    """Mostly sensible values, sometimes hostile ones."""
    sane = st.floats(lo, hi)
    return st.one_of(sane, sane, sane, sane, sane, odd)


field_configs = st.fixed_dictionaries(
    {},
    optional={
        "physics": st.sampled_from(["soccerbots", "rigid", "nosuch"]),
        "update_order": st.sampled_from(["alternate", "west_first"]),
        "dt": number(0.01, 0.2),
        "robot_radius": number(0.03, 0.1),
        "ball_radius": number(0.01, 0.04),
        "max_speed": number(0.1, 1.0),
        "kick_speed": number(0.1, 2.0),
        "ball_friction": number(0.0, 1.0),
        "max_turn_rate": number(0.5, 10.0),
        # from 1.3 m: the default kick-off spots stand 1.2 m out, and FieldConfig does not yet refuse
        # a field too short for them (a goalie outside the walls: reported to the field's owner)
        "half_length": number(1.3, 2.0),
    },
)

soccer_action = st.one_of(
    st.lists(real, min_size=3, max_size=3).map(lambda v: np.array(v, np.float32)),
    st.lists(st.floats(-2, 2), min_size=3, max_size=3),
    st.lists(real, min_size=0, max_size=5),
    st.sampled_from(
        [
            "kick",
            None,
            1j,
            np.zeros((1, 3)),
            np.zeros((3, 1)),
            [[0, 1, 0]],
            (0.0, 1.0, 1.0),
            np.array([0, 1, 1j]),
            5,
        ]
    ),
)


def check_step(env, actions, spaces_of):
    try:
        obs, rewards, terms, truncs, infos = env.step(actions)
    except ValueError:
        return False
    for a, o in obs.items():
        assert spaces_of(a).contains(o), (a, o)
    assert all(np.isfinite(r) for r in rewards.values())
    assert env.state_space.contains(env.state())
    return True


@SETTINGS
@given(
    config=field_configs,
    opponent=st.sampled_from(["chaser", "riy", None]),
    strict=st.booleans(),
    data=st.data(),
)
def test_soccer_env_steps_or_refuses_clearly(config, opponent, strict, data):
    try:
        env = soccer_env.parallel_env(
            opponent=opponent, max_cycles=20, strict_actions=strict, field_config=FieldConfig(**config)
        )
    except ValueError:
        return
    env.reset(seed=data.draw(st.integers(0, 2**31 - 1)))
    names = env.possible_agents + ["red_9", "nobody"]
    for _ in range(8):
        if not env.agents:
            break
        keys = data.draw(st.lists(st.sampled_from(names), max_size=6, unique=True))
        actions = {k: data.draw(soccer_action) for k in keys}
        check_step(env, actions, env.observation_space)


market_configs = st.fixed_dictionaries(
    {},
    optional={f"mu_{k}": number(0.0, 3.0) for k in range(1, 8)}
    | {
        "role_inertia": number(0.0, 2.0),
        "pass_range": number(0.1, 2.0),
        "aim_points": st.integers(-1, 9),
        "aim_span": number(0.0, 1.0),
    },
)

role = st.one_of(
    st.integers(-2, 5),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(["2", None, 1j, np.array([1, 2]), np.int64(3), np.float32(1.0), [1]]),
)


@SETTINGS
@given(config=market_configs, mask=st.booleans(), interval=st.sampled_from([1, 3, 0, 2.5]), data=st.data())
def test_market_env_steps_or_refuses_clearly(config, mask, interval, data):
    try:
        env = market.parallel_env(
            opponent="riy",
            max_cycles=10,
            decision_interval=interval,
            market_config=MarketConfig(**config),
            mask_in_observation=mask,
        )
    except ValueError:
        return
    env.reset(seed=data.draw(st.integers(0, 2**31 - 1)))
    for _ in range(6):
        if not env.agents:
            break
        keys = data.draw(st.lists(st.sampled_from(env.possible_agents + ["blue_0"]), max_size=5, unique=True))
        check_step(env, {k: data.draw(role) for k in keys}, env.observation_space)


def test_the_properties_can_fail():
    """The check above is not vacuous: an observation outside its space is caught."""
    env = soccer_env.parallel_env(max_cycles=5)
    env.reset(seed=0)
    env.observation_spaces = {
        a: type(s)(s.low, s.low, dtype=s.dtype) for a, s in env.observation_spaces.items()
    }
    with pytest.raises(AssertionError):
        check_step(env, {}, env.observation_space)
