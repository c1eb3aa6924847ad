"""Both physics behind one Field: PettingZoo's suites, the same interface and the same restart rules.

Nothing above the field knows which engine runs, so the envs, play_match and the teams must work
unchanged on either; the two asymmetries of SoccerBots are options of the config.
"""

import numpy as np
import pytest
from pettingzoo.test import api_test, parallel_api_test

import soccer_env
from soccer_env import FieldConfig, play_match
from soccer_env.engines import make_field

import market

PHYSICS = ["soccerbots", "rigid"]


@pytest.mark.parametrize("physics", PHYSICS)
def test_the_field_env_passes_pettingzoos_suites_on_each_physics(physics):
    config = FieldConfig(physics=physics)
    parallel_api_test(soccer_env.parallel_env(max_cycles=300, field_config=config), num_cycles=300)
    parallel_api_test(
        soccer_env.parallel_env(opponent=None, home_side="east", field_config=config), num_cycles=200
    )
    api_test(soccer_env.env(max_cycles=200, field_config=config), num_cycles=200)


@pytest.mark.parametrize("physics", PHYSICS)
def test_the_market_env_passes_pettingzoos_suites_on_each_physics(physics):
    env = market.parallel_env(opponent="chaser", max_cycles=60, field_config=FieldConfig(physics=physics))
    parallel_api_test(env, num_cycles=100)


@pytest.mark.parametrize("physics", PHYSICS)
def test_a_game_on_either_physics_is_seeded_and_keeps_the_score_honest(physics):
    config = FieldConfig(physics=physics)
    a = play_match("aikhomog", "dteam", seed=4, max_cycles=1200, field_config=config)
    b = play_match("aikhomog", "dteam", seed=4, max_cycles=1200, field_config=config)
    assert a.to_dict() == b.to_dict()
    assert sum(a.score) == len(a.goal_times)


@pytest.mark.parametrize("physics", PHYSICS)
def test_snapshot_and_restore_branch_a_game_on_either_physics(physics):
    f = make_field(FieldConfig(physics=physics))
    f.reset(np.random.default_rng(0))
    rng = np.random.default_rng(1)
    commands = [(rng.uniform(-3, 3, 10), rng.random(10), rng.random(10) < 0.5) for _ in range(200)]
    for c in commands[:50]:
        f.step(*c)
    snap = f.snapshot()
    first = [(f.step(*c), f.robot_pos.copy(), f.ball_pos.copy()) for c in commands[50:]]
    f.restore(snap)
    again = [(f.step(*c), f.robot_pos.copy(), f.ball_pos.copy()) for c in commands[50:]]
    for (e1, r1, b1), (e2, r2, b2) in zip(first, again):
        assert e1 == e2
        np.testing.assert_array_equal(r1, r2)
        np.testing.assert_array_equal(b1, b2)


def test_every_bad_config_value_is_refused_with_its_name():
    for bad in [
        dict(dt=float("inf")),
        dict(half_length=1000.0),
        dict(robot_radius=1.0),
        dict(ball_radius=-0.02),
        dict(ball_friction=-1.0),
        dict(max_turn_rate=-1.0),
        dict(stall_decay=float("nan")),
        dict(physics="newton"),
        dict(update_order="east_first"),
        dict(max_cycles=1.5),
        dict(west_end_slip="yes"),
    ]:
        name = next(iter(bad))
        with pytest.raises(ValueError, match=rf"FieldConfig\.{name}: expected "):
            FieldConfig(**bad)
    with pytest.raises(ValueError, match=r"FieldConfig\.kickoff_spots: expected spots on the field"):
        FieldConfig(half_length=1.0)  # the goalie's spot at x = -1.2 would be outside the walls
