"""Kechze's rules, scene by scene, from docs/teams.md, Kechze."""

import cmath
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

from soccer_env.teams.kechze import Kechze

L, R = CONFIG.half_length, CONFIG.robot_radius
GOALIE, ME, BLOCKER = 0, 1, 4
AIM = complex(L, -0.12)  # GoBehindBall's line runs from here through the ball
NO_KEEPER = [(0.9, 0.65), (0.9, -0.65), (0.6, 0.65), (0.6, -0.65), (0.3, 0.65)]


def team() -> Kechze:
    t = Kechze()
    t.reset(CONFIG, np.random.default_rng(0))
    return t


def placed(me=None, **others):
    """FAR_OWN with player 1 at ``me`` and others by number: placed(me, p0=(x, y))."""
    own = list(FAR_OWN)
    if me is not None:
        own[ME] = me
    for key, p in others.items():
        own[int(key[1:])] = p
    return own


def act(own, ball, t=None, side=0, opp=FAR_OPP, **kw):
    return decode((t or team()).act(view(own, ball, opp=opp, side=side, **kw)), side)


def line(ball) -> complex:
    """The unit vector from the aim point (G.x, -0.12) through the ball."""
    w = pt(ball) - AIM
    return w / abs(w)


# ------------------------------------------------------------------ GoBehindBall
def test_straight_behind_the_ball_it_heads_for_the_kick_spot_on_the_line_to_y_minus_0_12():
    ball = (0.0, 0.0)
    me = pt(ball) + 0.3 * line(ball)
    h, s, _ = act(placed(me), ball)
    assert same_angle(h[ME], angle_to(me, AIM)) and s[ME] == 1.0  # through K = B + R u


def test_more_than_30_degrees_off_the_goal_bearing_it_heads_for_the_point_1_5R_behind():
    me, ball = (-0.2, 0.2), (0.0, 0.0)
    h, _, _ = act(placed(me), ball)
    assert same_angle(h[ME], angle_to(me, pt(ball) + 1.5 * R * line(ball)))


@pytest.mark.parametrize("me, turn", [((0.3, 0.1), -1), ((0.3, -0.1), +1)])
def test_in_front_of_the_ball_it_goes_round_it_on_its_own_side(me, turn):
    ball = (0.0, 0.0)
    target = pt(ball) + 2 * R * line(ball) * cmath.exp(1j * turn * math.pi / 2)
    assert math.copysign(1, target.imag) == math.copysign(1, me[1])
    h, _, _ = act(placed(me), ball)
    assert same_angle(h[ME], angle_to(me, target))


def test_east_raw_angle_test_picks_the_point_behind_where_the_west_mirror_picks_the_kick_spot():
    """Ball and goal bearings on either side of +-pi: their raw difference is nearly 2pi."""
    me, ball = (0.3, 0.05), (0.0, 0.1)
    aim = complex(-L, -0.12)
    u = (pt(ball) - aim) / abs(pt(ball) - aim)
    h, _, _ = act(placed(me), ball, side=1)
    assert same_angle(h[ME], angle_to(me, pt(ball) + 1.5 * R * u))
    west_me, west_ball = (-0.3, 0.05), (0.0, 0.1)
    h, _, _ = act(placed(west_me), west_ball)
    assert same_angle(h[ME], angle_to(west_me, pt(west_ball) + R * line(west_ball)))


# ------------------------------------------------------------------ having the ball, kicking
def test_behind_the_ball_on_the_wing_it_does_not_have_it_the_polar_angle_test():
    """The ball 0.08 ahead, its bearing inside my post wedge, but the line from the field centre
    through it misses the wedge: not had. With a teammate nearer the ball, I do not run
    GoBehindBall but back away from that teammate."""
    me, ball, mate = (0.42, 0.3), (0.5, 0.28), (0.56, 0.22)
    bearing = angle_to(me, ball)
    assert angle_to(me, (L, -0.2)) < bearing < angle_to(me, (L, 0.2))
    h, _, _ = act(placed(me, p2=mate), ball)
    assert same_angle(h[ME], angle_to(mate, me))


@pytest.mark.parametrize("y, shoots", [(0.05, True), (0.12, False)])
def test_near_their_goal_it_shoots_only_from_the_strip_of_y_within_0_1(y, shoots):
    me, ball = (1.1, y), (1.18, y)
    assert abs(complex(L, 0) - pt(me)) < 0.35
    h, _, k = act(placed(me), ball, can_kick=range(5))
    assert k[ME] == shoots
    assert same_angle(h[ME], 0.0) == shoots  # shooting: straight at the ball; else GoBehindBall


def test_the_player_with_the_ball_closest_to_its_own_goal_clears_it():
    """The polar test also holds for a ball whose line through the centre points backwards."""
    me, ball = (-1.0, 0.1), (-0.92, 0.1)
    h, _, k = act(placed(me, p0=(-0.5, 0.5)), ball, can_kick=range(5))
    assert k[ME] and same_angle(h[ME], 0.0)
    h, _, k = act(placed(me, p0=(-1.25, 0.0)), ball, can_kick=range(5))
    assert not k[ME]  # the goalie is nearer the goal: it keeps the ball instead


# ------------------------------------------------------------------ who chases
def test_a_teammate_nearer_by_any_margin_even_the_goalie_takes_the_ball():
    me, ball, goalie = (-0.8, 0.3), (-1.0, 0.3), (-1.2, 0.45)
    rim = rim_point(goalie, me)  # nearer the ball than my centre, by less than BrianTeam's 0.05
    assert abs(pt(me) - pt(ball)) - 0.05 < abs(rim - pt(ball)) < abs(pt(me) - pt(ball))
    t = team()
    act(placed(me, p0=goalie), ball, t, time=0.05)
    h, _, _ = act(placed(me, p0=goalie), ball, t, time=0.10)
    assert same_angle(h[ME], angle_to(me, (0.0, 0.0)))  # the swarm, on a still ball: the centre


def test_on_the_first_step_everyone_runs_go_behind_ball():
    ball = (0.0, 0.0)
    me = pt(ball) + 0.3 * line(ball)
    nearer = pt(ball) + 0.2 * line(ball) + 0.13j
    h, _, _ = act(placed(me, p2=nearer), ball, time=0.0)
    assert same_angle(h[ME], angle_to(me, AIM))


# ------------------------------------------------------------------ the swarm and the waiter
def test_the_others_run_at_the_ball_predicted_600_ms_ahead():
    me, chaser = (-0.6, -0.3), (0.15, 0.05)
    t = team()
    own = placed(me, p2=chaser)
    act(own, (0.2, 0.1), t, time=0.05)
    h, s, _ = act(own, (0.21, 0.1), t, time=0.10)
    assert same_angle(h[ME], angle_to(me, (0.21 + 12 * 0.01, 0.1))) and s[ME] == 1.0


def test_a_ball_that_has_not_moved_is_predicted_back_at_the_centre():
    me, chaser = (-0.6, -0.3), (0.15, 0.05)
    t = team()
    own = placed(me, p2=chaser)
    act(own, (0.2, 0.1), t, time=0.05)
    h, _, _ = act(own, (0.2, 0.1), t, time=0.10)
    assert same_angle(h[ME], angle_to(me, (0.0, 0.0)))


def test_the_others_flee_a_close_opponent_before_a_close_teammate():
    me, ball = (-0.5, 0.0), (0.8, 0.5)
    chaser = (0.7, 0.4)
    opponent, mate = (-0.5 - R - 0.10, 0.0), (-0.5, R + 0.20)  # rims 0.10 and 0.20 away
    h, _, _ = act(placed(me, p2=chaser, p3=mate), ball, opp=[opponent] + FAR_OPP[1:])
    assert same_angle(h[ME], angle_to(opponent, me))
    h, _, _ = act(placed(me, p2=chaser, p3=mate), ball)
    assert same_angle(h[ME], angle_to(mate, me))


@pytest.mark.parametrize(
    "me, heading, speed",
    [
        ((-0.05, 0.0), 0.0, 0.2),  # facing away from its spot, 0.05 away: the slowest, 0.2
        ((-0.05, 0.0), math.pi, 0.2 + 10 * 0.05),  # facing it
        ((-0.05, 0.0), math.pi / 2, 0.2 + 10 * 0.05 / 2),  # at right angles: half as fast
        ((0.0, 0.05), math.atan2(-0.05, -0.1), 1.0),
    ],
)  # facing it, 0.11 away: 0.2 + 10 r > 1
def test_with_the_ball_far_out_the_player_nearest_the_centre_eases_to_0_1_behind_it(me, heading, speed):
    ball = (1.2, 0.65)  # 1.36 from the centre
    own = placed(me, p2=(1.1, 0.6))
    h, s, _ = act(own, ball, heading=[heading] * 5)
    assert same_angle(h[ME], angle_to(me, (-0.1, 0.0))) and s[ME] == pytest.approx(speed, abs=1e-6)


def test_on_the_waiting_spot_it_stops_facing_their_goal():
    own = placed((-0.105, 0.0), p2=(1.1, 0.6))
    h, s, _ = act(own, (1.2, 0.65), heading=[2.0] * 5)
    assert same_angle(h[ME], 0.0) and s[ME] == 0.0


# ------------------------------------------------------------------ the goalie
def goalie_act(ball_before, ball_now, goalie=(-1.28, 0.3), heading=-math.pi / 2):
    t = team()
    own = placed(None, p0=goalie)
    act(own, ball_before, t, time=0.05, heading=[heading] * 5)
    return act(own, ball_now, t, time=0.10, heading=[heading] * 5)


def test_goalie_steps_out_just_goal_side_of_a_ball_predicted_inside_its_ellipse():
    h, s, _ = goalie_act((-1.1, 0.1), (-1.12, 0.1))  # predicted 200 ms ahead: (-1.2, 0.1)
    target = (-1.2 - R - 0.02, 0.1)
    assert same_angle(h[GOALIE], angle_to((-1.28, 0.3), target))
    assert s[GOALIE] == pytest.approx(1.0)


def test_goalie_far_ball_keeps_its_line_at_half_the_predicted_y():
    h, s, _ = goalie_act((-1.02, 0.3), (-1.0, 0.3), heading=math.pi / 2)  # predicted (-0.92, 0.3)
    target = complex(-L + 0.9 * R, 0.15)
    me = complex(-1.28, 0.3)
    assert same_angle(h[GOALIE], angle_to(me, target))
    off = abs((math.pi / 2 - cmath.phase(target - me) + math.pi) % (2 * math.pi) - math.pi)
    assert s[GOALIE] == pytest.approx(min(1.0, 0.2 + 10 * abs(target - me) * (math.pi - off) / math.pi))


def test_goalie_ignores_a_still_ball_near_its_goal_it_is_predicted_at_the_centre():
    h, _, _ = goalie_act((-1.0, 0.3), (-1.0, 0.3))
    assert same_angle(h[GOALIE], angle_to((-1.28, 0.3), (-L + 0.9 * R, 0.0)))


def test_goalie_y_is_clamped_to_the_posts_plus_R():
    h, _, _ = goalie_act((-0.5, 0.6), (-0.5, 0.7))  # predicted y 1.1, half is 0.55
    assert same_angle(h[GOALIE], angle_to((-1.28, 0.3), (-L + 0.9 * R, 0.2 + R)))


def test_goalie_heads_for_its_goal_centre_on_the_first_step():
    own = placed(None, p0=(-1.2, 0.0))
    h, s, _ = act(own, (0.0, 0.0), time=0.0, heading=[0.0] * 5)
    assert same_angle(h[GOALIE], math.pi) and s[GOALIE] == pytest.approx(0.2)


# ------------------------------------------------------------------ the blocker
def test_blocker_shoves_along_their_goal_line_while_it_sees_a_goalie_most_of_the_time():
    keeper = [(1.25, 0.0)] + FAR_OPP[1:]
    t = team()
    me = (0.5, -0.1)
    own = placed(None, p4=me)
    ball = (-0.5, 0.3)
    act(own, ball, t, time=0.0, opp=keeper)  # sees no robots: the average starts at 0
    for step in (1, 2):  # 1/2, then 2/3 of the steps: not yet above 0.7
        h, _, _ = act(own, ball, t, time=0.05 * step, opp=keeper)
        assert not same_angle(h[BLOCKER], angle_to(me, (L, -0.38)), tol=1e-3)
    h, s, _ = act(own, ball, t, time=0.15, opp=keeper)  # 3/4
    assert same_angle(h[BLOCKER], angle_to(me, (L, -0.38))) and s[BLOCKER] == 1.0
    near_line = (L - 0.07, -0.3)
    h, _, _ = act(placed(None, p4=near_line), ball, t, time=0.2, opp=keeper)  # 4/5
    assert same_angle(h[BLOCKER], angle_to(near_line, (L, 0.2)))  # sweeping up to the top post
    h, _, _ = act(own, ball, t, time=0.25, opp=NO_KEEPER)  # 4/5 * 5/6 = 0.67: it stops blocking
    assert not same_angle(h[BLOCKER], angle_to(me, (L, -0.38)), tol=1e-3)


def test_reset_forgets_the_goalie_average_and_the_ball():
    keeper = [(1.25, 0.0)] + FAR_OPP[1:]
    t = team()
    me = (0.5, -0.1)
    own = placed(None, p4=me)
    for step in range(1, 6):
        act(own, (-0.5, 0.3), t, time=0.05 * step, opp=keeper)
    t.reset(CONFIG, np.random.default_rng(0))
    assert t.ratio == 0.0 and t.steps == 0 and t.last_time == 0.0
    assert not t.last_ball.any()
