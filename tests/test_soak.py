"""A short soak (benchmarks/soak.py) inside the suite: every play style on both physics, every
invariant checked every step, no violation."""

import importlib.util
from pathlib import Path

import pytest

SOAK = Path(__file__).resolve().parents[1] / "benchmarks" / "soak.py"
spec = importlib.util.spec_from_file_location("soak", SOAK)
soak = importlib.util.module_from_spec(spec)
spec.loader.exec_module(soak)


@pytest.mark.parametrize("physics", ["soccerbots", "rigid"])
def test_every_play_style_keeps_every_invariant(physics):
    steps = soak.SEGMENT * len(soak.STYLES)  # each style once
    result = soak.soak(physics, steps, seed=1, report_every=10 * steps)
    assert result["steps"] == steps
    assert result["violations"] == dict.fromkeys(soak.KINDS, 0), result["first"]


def test_the_checker_sees_a_ball_out_of_the_field_and_a_robot_overlap():
    """The checker itself: a ball put behind a side wall and two robots put on top of each other
    are flagged on either physics, so a clean soak means something."""
    import numpy as np

    import soccer_env
    from soccer_env import FieldConfig

    for physics in ("soccerbots", "rigid"):
        env = soccer_env.parallel_env(opponent=None, field_config=FieldConfig(physics=physics))
        env.reset(seed=0)
        checker = soak.Checker(env)
        obs, rewards, _, _, infos = env.step({})
        env.field.ball_pos[:] = (0.0, env.field_config.half_width + 0.05)
        env.field.robot_pos[1] = env.field.robot_pos[2] + (0.05, 0.0)
        checker.check(0, obs, rewards, infos)
        assert checker.violations["ball_out"] == 1 and checker.violations["robot_overlap"] == 1, physics
        assert np.isfinite(env.state()).all()


def test_the_checker_bounds_the_ball_inside_a_corner_circle_by_one_robot_step():
    """Pushes ignore the corners (SoccerBots' rule): up to max_speed * dt inside a corner circle is
    the rule and reported as the worst depth; deeper is a violation."""
    import numpy as np

    import soccer_env

    env = soccer_env.parallel_env(opponent=None)
    env.reset(seed=0)
    c = env.field_config
    checker = soak.Checker(env)
    obs, rewards, _, _, infos = env.step({})
    towards = -np.array(c.corner_centre) / np.hypot(*c.corner_centre)  # from the NE corner centre inwards
    for depth, flagged in ((0.010, 0), (0.020, 1)):
        env.field.ball_pos[:] = np.array(c.corner_centre) + (c.corner_radius - depth) * towards
        checker.check(1, obs, rewards, infos)
        assert checker.violations["ball_in_corner"] == flagged, depth
    assert checker.worst["ball_in_corner_mm"] == pytest.approx(20.0)
