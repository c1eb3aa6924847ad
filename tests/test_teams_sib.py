"""SibHeteroG's rules, scene by scene, each worked out from its source (docs/teams.md).

Every rule is mirror-symmetric, so scenes are written in the own frame (own goal at -x) and played
from both ends."""

import math

import numpy as np
import pytest
from scenes import CONFIG, FAR_OPP, FAR_OWN, angle_to, decode, pt, same_angle, unit, view

from soccer_env.teams.sib import SibHeteroG, decide

L, R = CONFIG.half_length, CONFIG.robot_radius
GOAL = complex(L, 0.0)
GOALIE, CHERRY, NORTH, LEAD, SOUTH = range(5)
BOTH_ENDS = pytest.mark.parametrize("side", [0, 1])


def team() -> SibHeteroG:
    t = SibHeteroG()
    t.reset(CONFIG, np.random.default_rng(0))
    return t


def placed(**at):
    """FAR_OWN (in the own frame: the west corners) with some players moved: placed(p3=(x, y))."""
    own = list(FAR_OWN)
    for key, p in at.items():
        own[int(key[1:])] = p
    return own


def act(own, ball, side=0, **kw):
    """(headings, speeds, kicks) in the own frame, for a scene given in the own frame."""
    out = team().act(view(own, ball, opp=FAR_OPP, side=side, frame="own", **kw))
    return decode(out, side, frame="own")


def spot(ball, behind) -> complex:
    """The point ``behind`` from the ball on the line from their goal centre through it."""
    return pt(ball) + behind * unit(pt(ball) - GOAL)


# ------------------------------------------------------------------ the goalie
@BOTH_ENDS
def test_far_from_the_ball_the_goalie_runs_to_its_goal_line_at_the_balls_height(side):
    # ball.r > 0.5: goaliepos = (ourgoal.x, ball.y), a vector from me: the goal line at B.y
    me, ball = (-1.2, 0.05), (0.2, 0.15)
    h, s, _ = act(placed(p0=me), ball, side)
    assert same_angle(h[GOALIE], angle_to(me, (-L, 0.15))) and s[GOALIE] == 1.0


@BOTH_ENDS
def test_beyond_a_post_the_goalie_heads_straight_for_its_line_when_the_ball_is_farther_out(side):
    # ball.y > 0 and mypos.y > 0.2: the vector's y becomes 0, straight at the goal line
    me, ball = (-1.2, 0.3), (0.3, 0.5)
    h, _, _ = act(placed(p0=me), ball, side)
    assert same_angle(h[GOALIE], math.pi)


@BOTH_ENDS
def test_near_the_ball_the_goalie_goes_for_the_kick_spot_and_within_1_1r_for_the_ball(side):
    me = (-1.0, 0.0)
    ball = (-0.7, 0.2)  # 0.36 away: within 0.5, beyond 1.1R
    h, _, _ = act(placed(p0=me), ball, side)
    assert same_angle(h[GOALIE], angle_to(me, spot(ball, R)))
    ball = (-0.94, 0.02)  # 0.063 away
    h, _, _ = act(placed(p0=me), ball, side)
    assert same_angle(h[GOALIE], angle_to(me, ball))


# ------------------------------------------------------------------ the cherry picker
@BOTH_ENDS
def test_player_1_waits_beside_the_centre_spot_on_its_own_side(side):
    # cherry = (-0.2, 0) for the west team, (0.2, 0) for the east: (-0.2, 0) in the own frame
    me = (-0.6, 0.4)
    h, s, _ = act(placed(p1=me), (0.5, -0.3), side)
    assert same_angle(h[CHERRY], angle_to(me, (-0.2, 0.0))) and s[CHERRY] == 1.0


@BOTH_ENDS
def test_player_1_attacks_only_with_itself_and_the_ball_within_5r_of_the_centre(side):
    ball = (0.1, 0.1)  # within 5R of player 1 in both scenes
    near = (-0.1, 0.05)  # 0.11 from the centre
    h, _, _ = act(placed(p1=near), ball, side)
    assert same_angle(h[CHERRY], angle_to(near, spot(ball, R)))
    off = (-0.05, 0.32)  # 0.324 from the centre: it keeps its post
    assert abs(pt(ball) - pt(off)) < 5 * R
    h, _, _ = act(placed(p1=off), ball, side)
    assert same_angle(h[CHERRY], angle_to(off, (-0.2, 0.0)))


# ------------------------------------------------------------------ the wings and the lead forward
@BOTH_ENDS
def test_the_wings_hold_the_back_spot_a_quarter_of_the_fields_width_north_and_south(side):
    ball = (0.4, 0.1)
    back = spot(ball, 5 * R)
    north, south = (-0.5, 0.5), (-0.5, -0.5)
    h, _, _ = act(placed(p2=north, p4=south), ball, side)
    assert same_angle(h[NORTH], angle_to(north, back + 1j * 1.525 / 4))
    assert same_angle(h[SOUTH], angle_to(south, back - 1j * 1.525 / 4))


@BOTH_ENDS
def test_the_lead_forward_goes_for_the_kick_spot_from_anywhere(side):
    me, ball = (-1.0, -0.5), (0.8, 0.4)
    h, s, _ = act(placed(p3=me), ball, side)
    assert same_angle(h[LEAD], angle_to(me, spot(ball, R))) and s[LEAD] == 1.0


@BOTH_ENDS
def test_players_1_2_and_4_turn_away_from_a_teammate_within_2r_but_the_lead_forward_does_not(side):
    ball = (0.0, 0.0)
    # players 1 and 2 are each other's nearest: centres 0.172 apart, rims 0.112 < 2R
    own = placed(p1=(-0.1, 0.05), p2=(-0.1, -0.122), p3=(0.15, -0.3))
    h, _, _ = act(own, ball, side)
    assert same_angle(h[CHERRY], angle_to(own[NORTH], own[CHERRY]))  # straight away from it
    assert same_angle(h[NORTH], angle_to(own[CHERRY], own[NORTH]))
    own[LEAD] = (-0.1, -0.245)  # rim 0.063 from player 2's: it still goes for the kick spot
    h, _, _ = act(own, ball, side)
    assert same_angle(h[LEAD], angle_to(own[LEAD], spot(ball, R)))


def test_on_the_first_step_nobody_turns_away_as_the_original_sees_no_teammates():
    own = placed(p1=(-0.1, 0.05), p2=(-0.1, -0.122))
    h, _, _ = act(own, (0.0, 0.0), time=0.0)
    assert same_angle(h[CHERRY], angle_to(own[CHERRY], spot((0.0, 0.0), R)))


# ------------------------------------------------------------------ kicking
@BOTH_ENDS
def test_field_players_kick_whatever_they_face_but_not_from_their_own_quarter(side):
    ball = (0.0, 0.0)
    own = placed(p3=(-0.3, 0.2), p2=(-0.69, 0.3), p0=(-1.2, 0.0))
    # facing their own goal: it kicks all the same
    _, _, k = act(own, ball, side, heading=[math.pi] * 5, can_kick=range(5))
    assert k[LEAD] and k[GOALIE]  # the goalie kicks anywhere
    assert not k[NORTH]  # x = -0.69 < -L/2
    own[NORTH] = (-0.68, 0.3)
    _, _, k = act(own, ball, side, can_kick=range(5))
    assert k[NORTH]
    _, _, k = act(own, ball, side)
    assert not k.any()  # nobody can kick


# ------------------------------------------------------------------ the kernel
def test_the_compiled_kernel_does_what_its_python_source_says():
    rng = np.random.default_rng(5)
    t = team()
    for _ in range(300):
        own = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
        ball = own[rng.integers(5)] + rng.normal(0, 0.15, 2)
        can_kick, alone = rng.random(5) < 0.5, bool(rng.random() < 0.1)
        outs = []
        for fn in (decide, decide.py_func):
            out = np.empty((5, 3), np.float32)
            fn(own, ball, alone, can_kick, R, t.constants, out)
            outs.append(out)
        np.testing.assert_allclose(*outs, atol=1e-6)  # rounding apart
