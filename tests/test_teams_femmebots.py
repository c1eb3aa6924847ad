"""FemmeBotsHeteroG's rules, scene by scene, from its source (docs/teams.md; absolute frame).

Vectors are the original's, egocentric. B ball, M me, G their goal centre, H mine; K = B + R (B - G)^
the kick spot. "Closest" means no robot of either team has its rim point (nearest me) nearer the
ball than my centre.
"""

import math

import numpy as np
import pytest
from scenes import CONFIG, FAR_OPP, FAR_OWN, angle_to, decode, pt, same_angle, view

from soccer_env.teams.femmebots import FemmeBots, decide

L, R = CONFIG.half_length, CONFIG.robot_radius
GOALIE, DEFENDER, NORTH, CENTRE, SOUTH = range(5)


def team() -> FemmeBots:
    t = FemmeBots()
    t.reset(CONFIG, np.random.default_rng(0))
    return t


def placed(**at):
    """FAR_OWN with some players moved: placed(p1=(x, y))."""
    own = list(FAR_OWN)
    for key, p in at.items():
        own[int(key[1:])] = p
    return own


def act(own, ball, t=None, side=0, opp=FAR_OPP, **kw):
    return decode((t or team()).act(view(own, ball, opp=opp, side=side, **kw)), side)


def kick_spot(ball, side=0) -> complex:
    v = pt(ball) - complex(-L if side else L, 0.0)
    return pt(ball) + R * v / abs(v)


# ------------------------------------------------------------------ the goalie
def test_the_goalie_charges_a_ball_behind_it_and_kicks_it_whatever_way_it_faces():
    me, ball = (-1.2, 0.1), (-1.25, 0.2)
    h, s, k = act(placed(p0=me), ball, can_kick=range(5), heading=[math.pi / 2] * 5)
    assert same_angle(h[GOALIE], angle_to(me, ball)) and s[GOALIE] == 1.0 and k[GOALIE]


def test_out_of_its_box_the_goalie_heads_for_its_goal_centre_or_away_from_a_close_teammate():
    me, ball = (-1.0, 0.3), (0.5, 0.0)
    h, s, _ = act(placed(p0=me), ball)
    assert same_angle(h[GOALIE], angle_to(me, (-L, 0.0))) and s[GOALIE] == 1.0
    mate = (-1.0 + R + 0.07, 0.3)  # rim 0.07 away, within 1.5R
    h, _, _ = act(placed(p0=me, p1=mate), ball)
    assert same_angle(h[GOALIE], math.pi)


@pytest.mark.parametrize("side", [0, 1])
@pytest.mark.parametrize("ball_y", [0.3, -0.3])
def test_in_its_box_the_goalie_shuffles_along_its_line_leaning_towards_it(side, ball_y):
    sx = -1 if side else 1
    me = (sx * -1.3, 0.0)
    h, s, _ = act(placed(p0=me), (sx * -0.5, ball_y), side=side)
    assert same_angle(h[GOALIE], math.atan2(math.copysign(7, ball_y), -sx)) and s[GOALIE] == 1.0
    _, s, _ = act(placed(p0=me), (sx * -0.5, 0.005), side=side)
    assert s[GOALIE] == 0.0  # level with the ball within 0.1R: it stands


# ------------------------------------------------------------------ the defender
@pytest.mark.parametrize("side", [0, 1])
def test_the_defender_guards_3R_east_and_2R_north_of_its_goal_centre_at_either_end(side):
    """Its spot is H + (3R, 2R) in absolute axes: (-1.19, 0.12) at the west end, (1.55, 0.12),
    outside the field behind its goal line, at the east end."""
    sx = -1 if side else 1
    me, ball = (sx * -0.6, -0.2), (sx * 0.3, 0.3)  # |G - B| < 2 |H - B|
    h, s, _ = act(placed(p1=me), ball, side=side)
    assert same_angle(h[DEFENDER], angle_to(me, (-sx * L + 3 * R, 2 * R))) and s[DEFENDER] == 1.0


def test_the_defender_stops_within_2R_of_its_spot_keeping_its_last_heading():
    t = team()
    ball = (0.3, 0.3)
    h0, _, _ = act(placed(p1=(-0.6, -0.2)), ball, t)
    h, s, _ = act(placed(p1=(-1.19 + 0.1, 0.12)), ball, t)
    assert s[DEFENDER] == 0.0 and same_angle(h[DEFENDER], h0[DEFENDER])


def test_with_the_ball_deep_in_its_half_the_defender_stands_halfway_between_goal_and_ball():
    me, ball = (-0.6, -0.3), (-0.9, 0.3)
    h, _, _ = act(placed(p1=me), ball)
    assert same_angle(h[DEFENDER], angle_to(me, (pt(ball) - L) / 2))
    h, _, k = act(placed(p1=me), (-0.6 + R, -0.3), can_kick=range(5))
    assert same_angle(h[DEFENDER], angle_to(me, (L, 0.0))) and k[DEFENDER]  # within R: at their goal


# ------------------------------------------------------------------ the centre and the attackers
@pytest.mark.parametrize("player", [NORTH, CENTRE, SOUTH])
def test_the_closest_centre_or_attacker_heads_for_the_kick_spot(player):
    me, ball = (-0.3, 0.1), (0.0, 0.0)
    h, s, _ = act(placed(**{f"p{player}": me}), ball)
    assert same_angle(h[player], angle_to(me, kick_spot(ball))) and s[player] == 1.0


def test_within_5R_of_their_goal_the_closest_heads_at_the_goal_centre():
    me, ball = (1.1, 0.1), (1.2, 0.05)
    h, _, _ = act(
        placed(p3=me), ball, opp=[(0.9, 0.65), (0.9, -0.65), (0.6, 0.65), (0.6, -0.65), (0.3, 0.65)]
    )
    assert same_angle(h[CENTRE], angle_to(me, (L, 0.0)))


def test_any_robot_nearer_the_ball_an_opponent_too_takes_closest_away():
    me, ball = (-0.3, 0.1), (0.0, 0.0)
    opp = [(0.07, 0.0)] + FAR_OPP[1:]
    h, _, _ = act(placed(p3=me), ball, opp=opp)
    assert same_angle(h[CENTRE], angle_to(me, ball))  # only an opponent is nearer: at the ball
    h, _, _ = act(placed(p3=me, p2=(0.07, 0.0)), ball)
    assert same_angle(h[CENTRE], angle_to(me, (0.0, 0.0)))  # a teammate is: to the centre spot


def test_the_centre_waits_on_the_centre_spot_keeping_its_last_heading():
    t = team()
    ball, mate = (0.5, 0.3), {"p2": (0.43, 0.3)}
    h0, _, _ = act(placed(p3=(-0.5, -0.2), **mate), ball, t)
    h, s, _ = act(placed(p3=(0.05, 0.05), **mate), ball, t)
    assert s[CENTRE] == 0.0 and same_angle(h[CENTRE], h0[CENTRE])


@pytest.mark.parametrize("side", [0, 1])
@pytest.mark.parametrize("player, y", [(NORTH, 3 * R), (SOUTH, -3 * R)])
def test_with_the_ball_in_their_own_half_the_attackers_wait_3R_east_of_the_centre_spot(side, player, y):
    """(3R, +-3R) in absolute axes: in the opponents' half at the west end, in its own at the east."""
    sx = -1 if side else 1
    ball, me = (sx * -0.5, 0.3), (sx * -0.3, -0.4 * y / abs(y))
    h, s, _ = act(placed(**{f"p{player}": me}, p3=(sx * -0.57, 0.3)), ball, side=side)
    assert same_angle(h[player], angle_to(me, (3 * R, y))) and s[player] == 1.0


def test_with_the_ball_nearer_their_goal_the_attackers_head_for_the_kick_spot():
    ball, me = (0.5, 0.3), (0.0, -0.4)
    h, _, _ = act(placed(p4=me, p3=(0.43, 0.3)), ball)
    assert same_angle(h[SOUTH], angle_to(me, kick_spot(ball)))


# ------------------------------------------------------------------ kicking
def test_a_player_that_could_kick_a_ball_behind_it_turns_its_back_on_the_ball_instead():
    """kick_it = ball.x * their_goal.x >= 0: the ball ahead of me in x. Otherwise, when it could
    kick, its heading becomes the ball's bearing + pi."""
    me, ball = (0.0, 0.0), (-0.06, 0.0)
    h, _, k = act(placed(p3=me), ball, can_kick=range(5), heading=[math.pi] * 5)
    assert not k[CENTRE] and same_angle(h[CENTRE], 0.0)
    h, _, k = act(placed(p3=me), (0.06, 0.0), can_kick=range(5))
    assert k[CENTRE]


def test_on_the_first_step_the_defender_turns_north_or_south_from_a_zero_vector():
    """No robot is seen, so the nearest teammate is the zero vector, whose length 0 is under 1.5R:
    the command vector's x is set to -0 with its y kept (pointing it north or south), then its y to
    -0 (length 0: the angle stays)."""
    own = [(-1.2, 0.0), (-0.5, 0.0), (-0.15, 0.5), (-0.15, 0.0), (-0.15, -0.5)]
    h, _, _ = act(own, (0.0, 0.0), time=0.0)
    assert same_angle(h[DEFENDER], math.pi / 2)  # its spot (-1.19, 0.12) is north of it
    assert same_angle(h[GOALIE], math.pi)  # the goalie's vector has no length yet: to its goal


# ------------------------------------------------------------------ the kernel
def test_the_kernel_decides_as_its_python():
    t = team()
    rng = np.random.default_rng(5)
    last = rng.uniform(-math.pi, math.pi, 5)
    for k in range(300):
        own = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2)) * (0.3 if k % 2 else 1.0)
        opp = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2)) * (0.3 if k % 2 else 1.0)
        ball = rng.uniform([-1.35, -0.74], [1.35, 0.74]) * (0.3 if k % 2 else 1.0)
        kick = rng.random(5) < 0.5
        side = k % 2
        outs, lasts = [], []
        for fn in (decide, decide.py_func):
            out, memory = np.empty((5, 3), np.float32), last.copy()
            fn(
                own,
                opp,
                ball,
                -1.0 if side else 1.0,
                k % 7 == 0,
                kick,
                memory,
                t.order,
                L,
                R,
                t.constants,
                out,
            )
            outs.append(out)
            lasts.append(memory)
        np.testing.assert_allclose(outs[0], outs[1], atol=1e-6)
        np.testing.assert_allclose(lasts[0], lasts[1], atol=1e-9)
        last = lasts[0]
