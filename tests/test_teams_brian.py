"""BrianTeam's rules, scene by scene, from docs/teams.md, BrianTeam."""

import math

import numpy as np
import pytest
from scenes import (
    CONFIG,
    FAR_OPP,
    FAR_OWN,
    angle_to,
    decode,
    pt,
    rim_point,
    same_angle,
    view,
)

from soccer_env.teams.brian import BrianTeam

L, R = CONFIG.half_length, CONFIG.robot_radius
ME = 1  # the player each scene is about; the others are parked far away unless placed


def act(me, ball, others=None, opp=FAR_OPP, side=0, **kw):
    """Player 1 at ``me``, the others at FAR_OWN or ``others`` {player: position}."""
    own = list(FAR_OWN)
    own[ME] = me
    for i, p in (others or {}).items():
        own[i] = p
    team = BrianTeam()
    team.reset(CONFIG, np.random.default_rng(0))
    h, s, k = decode(team.act(view(own, ball, opp=opp, side=side, **kw)), side)
    assert list(s) == [1.0] * 5  # always full speed
    return h[ME], k[ME]


def approach(me, ball) -> float:
    """The chaser's heading to 0.08 behind the ball in x (west team)."""
    return angle_to(me, pt(ball) - 0.08)


# ------------------------------------------------------------------ having the ball
def test_with_the_ball_inside_its_post_wedge_it_drives_at_the_ball_not_the_goal():
    me, ball = (0.0, 0.0), (0.1, 0.01)  # bearing 0.0997; posts at +-0.152
    h, k = act(me, ball, can_kick=range(5))
    assert same_angle(h, angle_to(me, ball)) and not k


def test_a_near_ball_outside_the_post_wedge_is_not_had_and_the_chaser_swerves():
    me, ball = (0.0, 0.0), (0.1, 0.03)  # bearing 0.29, outside the wedge
    h, _ = act(me, ball)
    assert same_angle(h, approach(me, ball) - math.pi / 3)


@pytest.mark.parametrize("me, shoots", [((0.585, 0.0), True), ((1.1, 0.0), False)])
def test_it_shoots_only_inside_the_disc_of_0_15_round_half_the_goal(me, shoots):
    """The code tests |G - 2M| < 0.3: from 0.27 in front of the goal it does not shoot."""
    ball = (me[0] + 0.1, 0.0)
    h, k = act(me, ball, can_kick=range(5))
    assert same_angle(h, 0.0) and k == shoots


@pytest.mark.parametrize("x, clears", [(-1.1, True), (-0.9, False)])
def test_it_clears_only_from_its_own_goal_box(x, clears):
    me = (x, 0.3)
    ball = (x + 0.1, 0.3 - 0.1 * math.tan(0.12))  # bearing -0.12, inside the post wedge
    h, k = act(me, ball, can_kick=range(5))
    assert same_angle(h, angle_to(me, ball)) and k == clears


# ------------------------------------------------------------------ the chaser
def test_chaser_runs_to_0_08_behind_the_ball_in_x():
    me, ball = (-0.5, 0.3), (0.0, 0.0)
    h, k = act(me, ball, can_kick=range(5))
    assert same_angle(h, angle_to(me, (-0.08, 0.0))) and not k


@pytest.mark.parametrize(
    "me, swerve", [((0.04, 0.11), math.pi / 3), ((0.04, -0.11), -math.pi / 3), ((0.1, 0.05), -math.pi / 3)]
)
def test_near_but_not_behind_the_ball_the_chaser_swerves_60_degrees_by_its_y(me, swerve):
    ball = (0.0, 0.0)
    h, _ = act(me, ball)
    assert same_angle(h, approach(me, ball) + swerve)


def test_a_teammate_a_little_farther_than_me_takes_the_ball_by_its_rim_point():
    """0.05 margin, but a teammate's rim point nearest me is up to 0.06 nearer than its centre."""
    me, ball = (-0.3, 0.1), (0.0, 0.0)
    farther = (0.32, 0.0)  # centre 0.004 farther from the ball than mine
    assert abs(pt(farther)) > abs(pt(me)) and abs(rim_point(farther, me)) < abs(pt(me)) - 0.05
    h, _ = act(me, ball, {2: farther})
    assert same_angle(h, angle_to(me, ball))  # not the chaser: it heads for the ball
    h, _ = act(me, ball, {2: (0.33, 0.0)})
    assert same_angle(h, angle_to(me, (-0.08, 0.0)))  # that one does not: I chase


# ------------------------------------------------------------------ the others
UPFIELD = {0: (0.9, 0.1), 2: (0.8, -0.4), 3: (0.7, 0.5), 4: (0.6, -0.6)}


@pytest.mark.parametrize("side", [0, 1])
def test_an_upfield_player_closest_to_its_own_goal_returns_to_the_centre_spot(side):
    flip = -1 if side else 1
    me, ball = (0.2 * flip, 0.3), (1.0 * flip, 0.0)
    others = {i: (x * flip, y) for i, (x, y) in UPFIELD.items()}
    h, _ = act(me, ball, others, side=side)
    assert same_angle(h, angle_to(me, (0.0, 0.0)))


def test_in_its_own_half_the_player_closest_to_its_goal_heads_for_the_ball():
    me, ball = (-0.2, 0.3), (1.0, 0.0)
    h, _ = act(me, ball, UPFIELD)
    assert same_angle(h, angle_to(me, ball))


def test_it_flees_a_close_opponent_before_a_close_teammate():
    me, ball = (-0.5, 0.0), (0.8, 0.5)
    chaser = {2: (0.7, 0.4)}
    opponent = (-0.5 - R - 0.10, 0.0)  # its rim 0.10 away, under 2R
    mate = (-0.5, R + 0.20)  # its rim 0.20 away, under 4R
    opp = [opponent] + FAR_OPP[1:]
    h, _ = act(me, ball, {**chaser, 3: mate}, opp=opp)
    assert same_angle(h, angle_to(opponent, me))
    h, _ = act(me, ball, {**chaser, 3: mate})
    assert same_angle(h, angle_to(mate, me))
    h, _ = act(me, ball, {**chaser, 3: (-0.5, R + 0.25)})
    assert same_angle(h, angle_to(me, ball))


def test_on_the_first_step_it_sees_no_teammates_and_everyone_chases():
    me, ball = (-0.3, 0.1), (0.0, 0.0)
    nearer = {2: (-0.2, 0.0)}  # a teammate nearer the ball, its rim 0.08 from mine
    h, _ = act(me, ball, nearer, time=0.0)
    assert same_angle(h, angle_to(me, (-0.08, 0.0)))
    h, _ = act(me, ball, nearer, time=0.05)
    assert same_angle(h, angle_to(nearer[2], me))  # not the chaser: it backs away from it


def test_the_east_team_plays_the_mirror_image():
    own = [(-1.0, 0.2), (0.0, 0.0), (0.3, -0.2), (0.5, 0.35), (0.62, 0.0)]
    opp = [(1.2, 0.0), (0.75, 0.05), (0.2, 0.5), (-0.3, -0.3), (0.12, -0.05)]
    ball = (0.7, 0.0)
    team = BrianTeam()
    team.reset(CONFIG, np.random.default_rng(0))
    west = decode(team.act(view(own, ball, opp=opp, can_kick=range(5))))
    mirror = [(-x, y) for x, y in own], [(-x, y) for x, y in opp], (-ball[0], ball[1])
    east = decode(
        team.act(view(mirror[0], mirror[2], opp=mirror[1], side=1, heading=[math.pi] * 5, can_kick=range(5))),
        1,
    )
    assert all(same_angle(e, math.pi - w) for w, e in zip(west[0], east[0]))
    assert list(west[2]) == list(east[2])
