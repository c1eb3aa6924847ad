"""The market's plays: each role as we read the paper (market/plays.py), the old field's variant,
and the compiled plays against the same functions run as plain Python."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from test_market import PARKED_OPP, PARKED_OWN, TOUCHING, view

from soccer_env import FieldConfig, make_field

from market import Market, MarketConfig, Role
from market.config import VARIANTS, PlaysConfig

FIELD = FieldConfig()
G, A, D, S, T = Role.GOALIE, Role.ATTACKER, Role.DEFENDER, Role.SECOND, Role.THIRD
ROLES = [G, A, D, S, T]


def play(roles, own, ball, kickers=(), opp=PARKED_OPP, heading=None, plays=None):
    """The plays' motor commands for ``roles``, every robot facing +x unless ``heading`` says
    otherwise; ``kickers`` can kick."""
    scene = view(own, opp, ball, heading)
    scene.can_kick[list(kickers)] = True
    config = MarketConfig(plays=plays or PlaysConfig())
    return Market(FIELD, config).plays.motors(scene, list(roles), np.zeros((5, 2)), None)


TEN_DEGREES = math.radians(10)


def heads(command, target, me, tol=TEN_DEGREES) -> bool:
    """Whether a motor command's heading points from ``me`` at ``target``."""
    want = math.atan2(target[1] - me[1], target[0] - me[0])
    return abs(math.remainder(command[0] * math.pi - want, 2 * math.pi)) < tol


# ------------------------------------------------------------------ the paper's reading (the default)
def test_the_defender_takes_the_defence_point_halfway_from_its_goal_to_the_ball():
    own = PARKED_OWN[:2] + [(-0.9, -0.5)] + PARKED_OWN[3:]
    ball = (0.3, 0.4)
    defender = play(ROLES, own, ball)[2]
    point = ((-FIELD.half_length + ball[0]) / 2, ball[1] / 2)
    assert heads(defender, point, own[2]) and defender[1] > 0.5 and defender[2] == 0.0


def test_the_second_attacker_mirrors_the_ball_in_the_long_axis_a_little_behind_it():
    c = PlaysConfig()
    own = PARKED_OWN[:3] + [(-0.4, 0.0), PARKED_OWN[4]]
    for ball in ((0.5, 0.45), (0.2, -0.55)):
        second = play(ROLES, own, ball)[3]
        spot = (ball[0] - c.second_back, -ball[1])  # the ball's place mirrored, second_back behind
        assert heads(second, spot, own[3]) and second[2] == 0.0
    # with the ball on the axis the mirror would be the ball itself: it keeps second_wide off it
    second = play(ROLES, own, (0.5, 0.05))[3]
    assert heads(second, (0.5 - c.second_back, -c.second_wide), own[3])


def test_the_third_attacker_goes_to_the_ball_and_plays_it_as_the_attacker_does():
    own = PARKED_OWN[:4] + [(-0.3, -0.2)]
    third = play(ROLES, own, (0.4, 0.1))[4]  # far from the ball: it runs for it, behind it
    assert third[1] == 1.0 and third[2] == 0.0 and abs(third[0]) < 0.25
    own = PARKED_OWN[:4] + [(0.0, 0.0)]
    at_ball = play(ROLES, own, (TOUCHING, 0.0), kickers=[4])[4]  # on the ball, facing their goal: it shoots
    assert at_ball[2] == 1.0


def test_the_goalie_plays_the_ball_near_its_goal_and_keeps_its_spot_further_out():
    near = [(-1.2, 0.0)] + PARKED_OWN[1:]
    assert play(ROLES, near, (-1.12, 0.0), kickers=[0])[0, 2] == 1.0  # 0.25 m from its goal: it clears
    out = [(-0.7, 0.0)] + PARKED_OWN[1:]
    goalie = play(ROLES, out, (-0.62, 0.0), kickers=[0])[0]
    assert goalie[2] == 0.0 and abs(abs(goalie[0]) - 1.0) < 0.1  # 0.75 m out: back to its spot


def test_a_disabled_robot_stands():
    out = play([G, A, D, S, Role.OUT], PARKED_OWN, (0.3, 0.0), heading=[0, 0, 0, 0, 1.0])[4]
    assert out[1] == 0.0 and out[2] == 0.0 and out[0] * math.pi == pytest.approx(1.0, abs=1e-6)


# ------------------------------------------------------------------ the old field's plays ("restart")
RESTART = VARIANTS["restart"]


def test_restart_third_helps_at_the_ball_and_otherwise_holds_midfield_on_the_balls_far_side():
    own = PARKED_OWN[:3] + [(0.6, -0.3), (0.0, 0.0)]
    for third, kicks in ((4, 1.0), (3, 0.0)):  # the robot at the ball plays it only as THIRD
        roles = [G, A, D, S, S]
        roles[third] = T
        assert play(roles, own, (0.08, 0.0), kickers=[4], plays=RESTART)[4, 2] == kicks
    own = PARKED_OWN[:4] + [(0.4, 0.0)]
    for ball, spot_y in (((0.5, 0.6), -0.31), ((0.5, -0.6), 0.31)):  # 0.6 m off: it holds
        third = play(ROLES, own, ball, plays=RESTART)[4]
        assert heads(third, (-0.274, spot_y), own[4])
        assert third[1] > 0.5 and third[2] == 0.0


def test_restart_second_waits_behind_the_centre_spot_facing_their_goal_and_a_restart_lands_on_its_kicker():
    own = PARKED_OWN[:3] + [(0.6, -0.3), PARKED_OWN[4]]
    back = Market(FIELD, MarketConfig(plays=RESTART)).plays.params.restart_back
    assert back == pytest.approx(TOUCHING + 0.002)  # the ball put back 2 mm ahead of its rim
    second = play(ROLES, own, (0.5, 0.5), plays=RESTART)[3]
    assert heads(second, (-back, 0.0), own[3]) and second[2] == 0.0
    heading = [0.0, 0.0, 0.0, 2.0, 0.0]
    standing = play(
        ROLES, PARKED_OWN[:3] + [(-back, 0.0), PARKED_OWN[4]], (0.5, 0.5), heading=heading, plays=RESTART
    )
    assert standing[3].tolist() == [0.0, 0.0, 0.0]  # heading 0 (their goal), still, no kick
    field = make_field(FIELD)
    field.reset(np.random.default_rng(0))
    field.place_robot(3, (-back, 0.0), 0.0)
    field.centre_ball()  # what the field does with a stalled ball
    assert field.can_kick()[3]
    field.place_robot(3, (-back, 0.0), 2.0)
    assert not field.can_kick()[3]  # facing away, it could not: the heading is part of the play


# ------------------------------------------------------------------ compiled against readable
PROBE = """
import json, sys
import numpy as np
sys.path.insert(0, "tests")
from test_market_plays import random_motors
print(json.dumps(random_motors()))
"""


def random_motors(scenes: int = 150) -> list:
    """The plays' commands on random scenes (crowded round the ball, every role and variant)."""
    rng = np.random.default_rng(7)
    box = np.array([FIELD.half_length, FIELD.half_width]) - FIELD.robot_radius
    out = []
    for k in range(scenes):
        plays = VARIANTS["paper" if k % 2 else "restart"]
        own, opp = rng.uniform(-box, box, (5, 2)), rng.uniform(-box, box, (5, 2))
        ball = own[1] + rng.normal(0.0, 0.1, 2) if k % 3 else rng.uniform(-box, box)
        scene = view(own, opp, ball, rng.uniform(-np.pi, np.pi, 5))
        scene.can_kick[:] = rng.random(5) < 0.5
        roles = rng.integers(0, 6, 5).tolist()
        aims = rng.uniform(-box, box, (5, 2))
        passing = int(rng.integers(-1, 5))
        m = Market(FIELD, MarketConfig(plays=plays)).plays
        out.append(m.motors(scene, roles, aims, None if passing < 0 else passing).tolist())
    return out


def test_the_compiled_plays_do_what_their_python_says():
    """The plays and the skills they call are compiled kernels; run with NUMBA_DISABLE_JIT=1 the
    same functions are plain Python: on random scenes both give the same commands."""
    env = {**os.environ, "NUMBA_DISABLE_JIT": "1"}
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    python = subprocess.run(
        [sys.executable, "-c", PROBE], cwd=here, env=env, capture_output=True, text=True, check=True
    )
    readable = np.array(json.loads(python.stdout.splitlines()[-1]))
    compiled = np.array(random_motors())
    np.testing.assert_allclose(compiled, readable, atol=1e-6)
    assert (compiled[:, :, 2] == 1.0).any() and (compiled[:, :, 1] == 1.0).any()  # kicks and runs came up
