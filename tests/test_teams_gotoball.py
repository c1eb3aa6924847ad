"""GoToBall: every player at the ball, full speed, kicking whenever it can (docs/teams.md, GoToBall)."""

import math

import numpy as np
from scenes import CONFIG, FAR_OPP, angle_to, decode, same_angle, view

from soccer_env.teams.gotoball import GoToBall, decide


def act(own, ball, side=0, **kw):
    t = GoToBall()
    t.reset(CONFIG, np.random.default_rng(0))
    return decode(t.act(view(own, ball, opp=FAR_OPP, side=side, **kw)), side)


def test_every_player_heads_for_the_balls_centre_at_full_speed_from_either_end():
    """setSteerHeading(ball.t), setSpeed(1.0), whatever the player number, also on the first step
    (the ball sensor has no cache)."""
    own = [(-1.2, 0.0), (-0.5, 0.3), (0.2, -0.4), (0.9, 0.6), (1.3, -0.7)]
    ball = (0.1, 0.2)
    for side in (0, 1):
        for time in (0.0, 1.0):
            h, s, _ = act(own, ball, side=side, time=time)
            for i, p in enumerate(own):
                assert same_angle(h[i], angle_to(p, ball)) and s[i] == 1.0


def test_it_kicks_whenever_it_can_whichever_way_it_faces():
    """Its kick flag is always up, facing its own goal too: the field kicks whoever can."""
    own = [(-1.2, 0.0), (-0.5, 0.3), (0.2, -0.4), (0.9, 0.6), (1.3, -0.7)]
    for can_kick in ([], [1, 3]):
        _, _, k = act(own, (0.0, 0.0), heading=[math.pi] * 5, can_kick=can_kick)
        assert list(k) == [True] * 5


def test_the_compiled_kernel_does_what_its_python_source_says():
    rng = np.random.default_rng(8)
    for _ in range(100):
        own, ball = rng.uniform(-1.3, 1.3, (5, 2)), rng.uniform(-1.3, 1.3, 2)
        outs = [np.empty((5, 3), dtype=np.float32) for _ in range(2)]
        decide(own, ball, outs[0])
        decide.py_func(own, ball, outs[1])
        np.testing.assert_array_equal(outs[0], outs[1])
