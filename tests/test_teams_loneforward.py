"""LoneForwardTeamHomoG's rules, scene by scene, from its source (docs/teams.md; absolute frame).

Vectors below are the original's: egocentric (from the robot), in absolute axes. B ball, M me, G
their goal centre, H mine; K = B + R (B - G)^ the kick spot, F = B - 2R (B - G)^ the point in front.
"""

import math

import numpy as np
import pytest
from scenes import CONFIG, FAR_OPP, FAR_OWN, angle_to, decode, pt, rim_point, same_angle, view

from soccer_env.teams.loneforward import LoneForward, decide

L, R = CONFIG.half_length, CONFIG.robot_radius
ME = 1
CHASER = 3  # parked on the ball in the defending scenes, so that ME is not the closest


def team() -> LoneForward:
    t = LoneForward()
    t.reset(CONFIG, np.random.default_rng(0))
    return t


def placed(me, **others):
    """FAR_OWN with player 1 at ``me`` and others by number: placed(me, p3=(x, y))."""
    own = list(FAR_OWN)
    own[ME] = me
    for key, p in others.items():
        own[int(key[1:])] = p
    return own


def act(own, ball, side=0, opp=FAR_OPP, **kw):
    return decode(team().act(view(own, ball, opp=opp, side=side, **kw)), side)


def goal(side=0) -> complex:
    return complex(-L if side else L, 0.0)


def line(ball, side=0) -> complex:
    """(B - G)^: from their goal centre through the ball."""
    v = pt(ball) - goal(side)
    return v / abs(v)


# ------------------------------------------------------------------ the forward
@pytest.mark.parametrize("me, swirl", [((0.3, 0.1), +1), ((0.3, 0.05), -1), ((0.3, -0.02), -1)])
def test_on_the_goal_side_of_the_ball_the_forward_swirls_2R_north_or_south_of_it(me, swirl):
    """|K - M| > |F - M|: it is in front of the ball. It heads for B + (0, 2R) when the ball is
    south of it (ball.y < 0 in its own vector), else for B - (0, 2R): a ball level with it
    (ball.y = 0) sends it south of the ball."""
    ball = (0.2, 0.05)
    k = pt(ball) + R * line(ball)
    f = pt(ball) - 2 * R * line(ball)
    assert abs(k - pt(me)) > abs(f - pt(me))
    north_of_me = pt(ball).imag - pt(me).imag < 0
    target = pt(ball) + (2j * R if north_of_me else -2j * R)
    assert (1 if north_of_me else -1) == swirl
    h, s, k_ = act(placed(me), ball, can_kick=range(5))
    assert same_angle(h[ME], angle_to(me, target)) and s[ME] == 1.0 and not k_[ME]


@pytest.mark.parametrize("side", [0, 1])
def test_behind_the_ball_the_forward_heads_for_the_kick_spot_R_behind_it(side):
    sx = -1 if side else 1
    me, ball = (sx * -0.1, 0.0), (sx * 0.2, 0.1)
    h, s, _ = act(placed(me), ball, side=side)
    assert same_angle(h[ME], angle_to(me, pt(ball) + R * line(ball, side))) and s[ME] == 1.0


@pytest.mark.parametrize("ball_x, kicks", [(0.6, True), (-0.2, False)])
def test_on_the_kick_spot_it_drives_at_the_ball_and_kicks_only_within_1m_of_their_goal(ball_x, kicks):
    """Within 0.1R of K: result = the ball, and kick() when canKick and |G - M| <= 1."""
    ball = (ball_x, 0.05)
    me = pt(ball) + R * line(ball) + 0.004j
    assert (abs(goal() - me) <= 1.0) == kicks
    h, s, k = act(placed(me), ball, can_kick=range(5))
    assert same_angle(h[ME], angle_to(me, ball)) and s[ME] == 1.0
    assert k[ME] == kicks
    _, _, k = act(placed(me), ball)
    assert not k[ME]  # never without canKick


def test_a_teammate_nearer_the_ball_by_under_5_percent_leaves_me_the_forward():
    """Not closest only when 0.95 |B - M| > the least |B - rim point| over the teammates."""
    me, ball = (0.0, 0.0), (0.3, 0.0)
    mate = (0.3 + 0.96 * 0.3 + R, 0.0)  # beyond the ball: its rim point 0.96 x 0.3 from it
    assert abs(rim_point(mate, me) - pt(ball)) == pytest.approx(0.96 * 0.3)
    h, _, _ = act(placed(me, p3=mate), ball)
    assert same_angle(h[ME], angle_to(me, pt(ball) + R * line(ball)))
    mate = (0.3, 0.2)
    assert abs(rim_point(mate, me) - pt(ball)) < 0.95 * 0.3
    h, _, _ = act(placed(me, p3=mate), ball)
    assert same_angle(h[ME], angle_to(me, pt(me) + defending_target(me, ball)))


def test_on_the_first_step_everyone_is_the_forward():
    ball = (0.2, 0.1)
    own = [(-1.2, 0.0), (-0.5, 0.0), (-0.15, 0.5), (0.15, 0.1), (-0.15, -0.5)]
    h, s, _ = act(own, ball, time=0.0)
    for i in (0, 1, 2, 4):  # all behind the ball: to the kick spot
        assert same_angle(h[i], angle_to(own[i], pt(ball) + R * line(ball)))
    assert all(s == 1.0)


# ------------------------------------------------------------------ the defenders
def defending_target(me, ball, side=0) -> complex:
    """Its goal vector with y := (h.y + q.y / 2) / 2, q = (h + b) / 2, then x := h.x + 0.01 b.x."""
    m, b = pt(me), pt(ball) - pt(me)
    h = -goal(side) - m
    q = (h + b) / 2
    return complex(h.real + 0.01 * b.real, (h.imag + 0.5 * q.imag) / 2)


@pytest.mark.parametrize("side", [0, 1])
def test_the_others_run_to_their_goal_line_at_a_y_following_theirs_and_the_balls(side):
    sx = -1 if side else 1
    me, ball = (sx * 0.5, 0.4), (sx * 0.3, -0.2)
    target = defending_target(me, ball, side)
    # the target point: (H.x + 0.01 (B.x - M.x), B.y / 8 + M.y / 4)
    assert pt(me) + target == pytest.approx(complex(-sx * L + 0.01 * sx * -0.2, -0.2 / 8 + 0.4 / 4))
    h, s, _ = act(placed(me, p3=pt(ball) + 0.07), ball, side=side)
    assert same_angle(h[ME], math.atan2(target.imag, target.real)) and s[ME] == 1.0


@pytest.mark.parametrize("mate_y, heading", [(-0.05, math.pi / 2), (0.05, -math.pi / 2)])
def test_a_defender_with_a_teammate_within_0_08_steps_straight_north_or_south_away(mate_y, heading):
    """With |target.x| < 2 (the target written into the goal vector) and the closest teammate's
    rim within 0.08: target := (0, 1.5 (-mate).y)."""
    me, ball = (-0.8, 0.0), (0.5, 0.1)
    mate = (-0.8 + math.sqrt((R + 0.07) ** 2 - mate_y**2), mate_y)  # its rim 0.07 away
    assert abs(pt(mate) - pt(me)) - R < 0.08
    h, _, _ = act(placed(me, p3=(0.42, 0.1), p2=mate), ball)
    assert same_angle(h[ME], heading)


@pytest.mark.parametrize("side", [0, 1])
def test_a_trapped_defender_by_its_goal_line_turns_to_the_same_absolute_heading_at_both_ends(side):
    """|target.x| < 5R and |(target.y + q.y / 2) / 2| > 3R: x := -500 x, then x := 2 y, so the
    heading is atan2(y, 2y), the same absolute direction (towards +x and north here) at both ends:
    at the east end it points into its own goal line."""
    sx = -1 if side else 1
    me, ball = (sx * -1.2, -0.6), (0.0, 0.0)
    target = defending_target(me, ball, side)
    q = (-goal(side) - pt(me) + pt(ball) - pt(me)) / 2
    assert abs(target.real) < 5 * R and abs((target.imag + q.imag / 2) / 2) > 3 * R
    h, _, _ = act(placed(me, p3=(0.05, 0.0), p0=(sx * -1.25, 0.3)), ball, side=side)
    assert same_angle(h[ME], math.atan2(1.0, 2.0))


# ------------------------------------------------------------------ the kernel
def test_the_kernel_decides_as_its_python():
    t = team()
    rng = np.random.default_rng(3)
    for k in range(300):
        own = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
        opp = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
        ball = rng.uniform([-1.35, -0.74], [1.35, 0.74]) if k % 3 else own[k % 5] + [0.065, 0.0]
        kick = rng.random(5) < 0.5
        side = k % 2
        outs = []
        for fn in (decide, decide.py_func):
            out = np.empty((5, 3), np.float32)
            fn(own, opp, ball, -1.0 if side else 1.0, k % 7 == 0, kick, L, R, t.constants, out)
            outs.append(out)
        np.testing.assert_allclose(outs[0], outs[1], atol=1e-6)
