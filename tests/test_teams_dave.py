"""DaveHeteroG's rules, scene by scene, each worked out from its source (docs/teams.md).

Scenes are written in the own frame (own goal at -x) and played from both ends; the offender's
turn to kick is anticlockwise in absolute terms, so it differs between the ends."""

import math

import numpy as np
import pytest
from scenes import CONFIG, FAR_OPP, FAR_OWN, angle_to, decode, pt, rim_point, same_angle, unit, view

from soccer_env.teams.dave import PI, DaveHeteroG, decide

L, R = CONFIG.half_length, CONFIG.robot_radius
GOAL = complex(L, 0.0)
GOALIE, OFFENDER = 0, 3
BOTH_ENDS = pytest.mark.parametrize("side", [0, 1])


def team(seed=0) -> DaveHeteroG:
    t = DaveHeteroG()
    t.reset(CONFIG, np.random.default_rng(seed))
    return t


def placed(**at):
    """FAR_OWN (in the own frame: the west corners) with some players moved: placed(p3=(x, y))."""
    own = list(FAR_OWN)
    for key, p in at.items():
        own[int(key[1:])] = p
    return own


def act(own, ball, side=0, t=None, opp=FAR_OPP, **kw):
    """(headings, speeds, kicks) in the own frame, for a scene given in the own frame."""
    out = (t or team()).act(view(own, ball, opp=opp, side=side, frame="own", **kw))
    return decode(out, side, frame="own")


def spot(ball) -> complex:
    """The offender's spot: 0.9R behind the ball on the line from their goal centre through it."""
    return pt(ball) - 0.9 * R * unit(GOAL - pt(ball))


# ------------------------------------------------------------------ the offender
@BOTH_ENDS
def test_the_offender_drives_for_its_spot_behind_the_ball(side):
    me, ball = (-0.5, 0.1), (0.0, 0.2)
    h, s, _ = act(placed(p3=me), ball, side)
    assert same_angle(h[OFFENDER], angle_to(me, spot(ball))) and s[OFFENDER] == 1.0


@BOTH_ENDS
@pytest.mark.parametrize("y, shift", [(0.1, R), (-0.1, -R)])
def test_with_its_spot_behind_it_the_offender_aims_r_beside_the_spot_towards_itself(side, y, shift):
    me, ball = (0.2, y), (0.0, 0.0)
    h, _, _ = act(placed(p3=me), ball, side)
    assert same_angle(h[OFFENDER], angle_to(me, spot(ball) + 1j * shift))


@BOTH_ENDS
def test_on_its_spot_unable_to_kick_it_stops_and_turns_45_degrees_anticlockwise_absolute(side):
    ball = (0.3, 0.2)
    me = spot(ball) - (0.004 + 0.003j)
    h, s, k = act(placed(p3=me), ball, side)
    # the original's turn: 3.141 / 4 anticlockwise of the ball-to-goal direction, absolute; in the
    # east team's own frame that is clockwise
    turn = angle_to(ball, GOAL) + (PI / 4 if side == 0 else -PI / 4)
    assert same_angle(h[OFFENDER], turn) and s[OFFENDER] == 0.0 and not k[OFFENDER]


@BOTH_ENDS
def test_on_its_spot_able_to_kick_it_kicks_and_keeps_its_last_heading_and_speed(side):
    t = team()
    ball = (0.3, 0.2)
    away = (-0.2, 0.4)
    h0, s0, _ = act(placed(p3=away), ball, side, t=t)
    h, s, k = act(placed(p3=spot(ball) - (0.004 + 0.003j)), ball, side, t=t, can_kick=[OFFENDER])
    assert k[OFFENDER] and same_angle(h[OFFENDER], h0[OFFENDER]) and s[OFFENDER] == s0[OFFENDER] == 1.0
    # a fresh team still asks for what the original's robots start with: heading 0, speed 0
    h, s, k = act(placed(p3=spot(ball) - (0.004 + 0.003j)), ball, side, can_kick=[OFFENDER])
    assert k[OFFENDER] and same_angle(h[OFFENDER], 0.0 if side == 0 else math.pi) and s[OFFENDER] == 0.0


@BOTH_ENDS
def test_the_offender_slows_near_its_spot_only_by_its_own_goal_line(side):
    ball = (-1.2, 0.1)
    me = spot(ball) - (0.026 - 0.02j)  # 0.033 short of its spot
    _, s, _ = act(placed(p3=me), ball, side)
    assert s[OFFENDER] == pytest.approx(abs(spot(ball) - me) / R, abs=1e-6)
    ball = (0.2, 0.1)
    _, s, _ = act(placed(p3=spot(ball) - (0.026 - 0.02j)), ball, side)
    assert s[OFFENDER] == 1.0


# ------------------------------------------------------------------ the goalie
@BOTH_ENDS
def test_the_goalie_runs_to_r_off_its_goal_line_at_the_balls_height_within_0_27(side):
    me = (-1.0, 0.0)
    for ball_y, y in ((0.5, 0.27), (-0.1, -0.1)):
        h, s, _ = act(placed(p0=me), (0.5, ball_y), side)
        assert same_angle(h[GOALIE], angle_to(me, (-L + R, y))) and s[GOALIE] == 1.0


# ------------------------------------------------------------------ markers
def marking_heading(me, own, opp, ball, mark):
    """The original's marker: 1.9R from the rim (nearest me) of its opponent towards the ball,
    pushed off every teammate (3R / r) and opponent (R / r), r to the rim, the push scaled by 2R."""
    m, b = pt(me), pt(ball)
    rim = rim_point(mark, me)
    target = rim - m + 1.9 * R * unit(b - rim)
    push = 0j
    for p, gain in [(p, 3 * R) for p in own if p != me] + [(p, R) for p in opp]:
        v = rim_point(p, me) - m
        push -= gain / abs(v) * unit(v)
    return math.atan2((target + 2 * R * push).imag, (target + 2 * R * push).real)


@BOTH_ENDS
def test_each_opponent_in_order_of_nearness_to_the_ball_is_marked_by_the_nearest_free_player(side):
    # player 3 (nearest the ball) and player 0 (nearest our goal) are taken already; opponent 1
    # (nearest the ball) goes to player 1, opponent 2 to player 2, and opponent 3 to player 4,
    # the only one left
    ball = (0.3, 0.0)
    own = [(-1.25, 0.0), (0.6, 0.3), (0.0, 0.5), (0.2, 0.0), (0.0, -0.6)]
    opp = [(1.0, 0.6), (0.5, 0.1), (0.1, 0.4), (0.1, -0.45), (1.25, 0.0)]
    h, s, _ = act(own, ball, side, opp=opp)
    for player, mark in ((1, 1), (2, 2), (4, 3)):
        assert same_angle(h[player], marking_heading(own[player], own, opp, ball, opp[mark]), tol=1e-6)
        assert s[player] == 1.0


@BOTH_ENDS
def test_a_teammate_nearest_both_the_ball_and_our_goal_counts_twice_and_leaves_a_player_idle(side):
    # the goalie is nearest the ball and nearest our goal: it is taken once but counted twice, so
    # the allocation stops after three opponents, each nearer a teammate than player 4
    ball = (-1.15, 0.1)
    own = [(-1.2, 0.05), (-0.95, 0.42), (-0.8, -0.38), (-0.4, 0.0), (0.8, 0.6)]
    opp = [(1.2, 0.0), (-1.0, 0.3), (-0.9, -0.3), (-0.5, 0.13), (1.0, -0.6)]
    t = team(seed=4)
    u = np.random.default_rng(4).random(5)  # the team's first draws, one a player
    h, s, _ = act(own, ball, side, t=t, opp=opp)
    wander = 2 * PI * u[4] if side == 0 else math.pi - 2 * PI * u[4]
    assert same_angle(h[4], wander) and s[4] == 1.0


@BOTH_ENDS
def test_on_the_first_step_seeing_nobody_all_but_the_offender_and_the_goalie_wander(side):
    own, ball = [(-1.2, 0.0), (-0.5, 0.0), (-0.15, 0.5), (-0.15, 0.0), (-0.15, -0.5)], (0.0, 0.0)
    u = np.random.default_rng(2).random(5)
    h, s, _ = act(own, ball, side, t=team(seed=2), time=0.0)
    for i in (1, 2, 4):
        wander = 2 * PI * u[i] if side == 0 else math.pi - 2 * PI * u[i]
        assert same_angle(h[i], wander) and s[i] == 1.0
    assert same_angle(h[OFFENDER], angle_to(own[OFFENDER], spot(ball)))
    assert same_angle(h[GOALIE], angle_to(own[GOALIE], (-L + R, 0.0)))


# ------------------------------------------------------------------ the kernel
def test_the_compiled_kernel_does_what_its_python_source_says():
    rng = np.random.default_rng(8)
    t = team()
    lasts = [np.zeros((5, 2)), np.zeros((5, 2))]
    for _ in range(400):
        own = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
        opp = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
        ball = own[rng.integers(5)] + rng.normal(0, 0.1, 2)
        if rng.random() < 0.3:  # the offender on its spot
            to_goal = np.array([L, 0.0]) - ball
            own[OFFENDER] = ball - 0.9 * R * to_goal / np.hypot(*to_goal) + rng.normal(0, 0.003, 2)
        can_kick, draws = rng.random(5) < 0.5, rng.random(5)
        sx, alone = float(rng.choice([-1.0, 1.0])), bool(rng.random() < 0.05)
        outs = []
        for fn, last in zip((decide, decide.py_func), lasts):
            out = np.empty((5, 3), np.float32)
            fn(own, opp, ball, sx, alone, draws, last, can_kick, t.order, R, t.constants, out)
            outs.append(out)
        np.testing.assert_allclose(*outs, atol=1e-6)  # rounding apart
        np.testing.assert_allclose(*lasts, atol=1e-12)
