"""CDTeamHetero's rules, scene by scene, from its source (docs/teams.md; own frame).

Vectors are the original's, egocentric. B ball, M me, G their goal centre, H mine; K = B + R (B - G)^
the kick spot; V = H - (0.4, 0) the anchor of the chain, 0.4 behind my goal centre.
"""

import math

import numpy as np
import pytest
from scenes import CONFIG, FAR_OWN, angle_to, decode, pt, same_angle, view

from soccer_env.teams.cdteam import CDTeam, decide

L, R = CONFIG.half_length, CONFIG.robot_radius
GOALIE, BACK, MIDDLE, HELPER, FORWARD = range(5)
CENTRE = complex(-0.09, 0.0)  # the centre spot's stand-in: 1.5R short of it from my goal
ANCHOR = complex(-L - 0.4, 0.0)
#: Opponents parked in the far corners of the attacked half, away from every scene below.
AWAY = [(1.3, 0.7), (1.3, -0.7), (1.1, 0.7), (1.1, -0.7), (0.9, 0.7)]


def team() -> CDTeam:
    t = CDTeam()
    t.reset(CONFIG, np.random.default_rng(0))
    return t


def placed(**at):
    """FAR_OWN with some players moved: placed(p1=(x, y))."""
    own = list(FAR_OWN)
    for key, p in at.items():
        own[int(key[1:])] = p
    return own


def act(own, ball, side=0, opp=AWAY, **kw):
    return decode(team().act(view(own, ball, opp=opp, side=side, frame="own", **kw)), side, "own")


def kick_spot(ball, back=R) -> complex:
    v = pt(ball) - L
    return pt(ball) + back * v / abs(v)


def chain(ball, reach) -> complex:
    v = pt(ball) - ANCHOR
    return ANCHOR + reach * v / abs(v)


# ------------------------------------------------------------------ the player closest to the ball
@pytest.mark.parametrize("side", [0, 1])
def test_the_closest_player_heads_for_the_kick_spot_at_full_speed_and_kicks_whenever_it_can(side):
    me, ball = (-0.3, 0.2), (0.0, 0.0)
    h, s, k = act(placed(p2=me), ball, side=side, can_kick=range(5))
    assert same_angle(h[MIDDLE], angle_to(me, kick_spot(ball))) and s[MIDDLE] == 1.0
    assert k.all()  # every player that can kick does, whatever it faces


def test_within_0_1_of_the_ball_behind_it_the_closest_player_slows_to_half_speed():
    ball = (0.0, 0.0)
    me = kick_spot(ball, 0.09)
    h, s, _ = act(placed(p2=me), ball)
    assert same_angle(h[MIDDLE], angle_to(me, kick_spot(ball))) and s[MIDDLE] == 0.5


@pytest.mark.parametrize("y, heading", [(0.05, -math.pi / 2), (-0.05, math.pi / 2)])
def test_with_the_ball_between_it_and_the_kick_spot_it_steps_aside_in_y(y, heading):
    """|K - M| > |B - M|: result = (0, K.y - M.y - 2R) when M.y > (H - M).y, i.e. M.y > 0, else
    (0, K.y - M.y + 2R): a heading straight south or north."""
    me, ball = (0.25, y), (0.2, y)
    assert abs(kick_spot(ball) - pt(me)) > abs(pt(ball) - pt(me))
    h, s, _ = act(placed(p2=me), ball)
    assert same_angle(h[MIDDLE], heading) and s[MIDDLE] == 0.5


def test_on_the_first_step_everyone_is_closest():
    own = [(-1.2, 0.0), (-0.5, 0.0), (-0.15, 0.5), (-0.15, 0.0), (-0.15, -0.5)]
    ball = (0.0, 0.0)
    h, _, _ = act(own, ball, time=0.0)
    for i in range(5):
        assert same_angle(h[i], angle_to(own[i], kick_spot(ball)))


# ------------------------------------------------------------------ the others, by number
CHASER = {"p3": (0.43, 0.3)}  # closest to the ball at (0.5, 0.3) or (-0.5, 0.3), unless moved


@pytest.mark.parametrize("player, reach", [(BACK, 0.8), (MIDDLE, 1.2)])
def test_players_1_and_2_stand_on_the_chain_0_8_and_1_2_from_its_anchor(player, reach):
    ball = (0.5, 0.3)
    me = (-1.0, -0.4)
    h, s, _ = act(placed(**{f"p{player}": me}, **CHASER), ball)
    assert same_angle(h[player], angle_to(me, chain(ball, reach))) and s[player] == 1.0
    there = chain(ball, reach) + 0.02
    _, s, _ = act(placed(**{f"p{player}": there}, **CHASER), ball)
    assert s[player] == 0.0  # within 0.5R of its place: it stops


def test_the_goalie_stands_0_44_from_the_anchor_and_0_68_when_the_opponent_it_picks_is_within_2R():
    """The original picks as "the closest opponent" the last one, in the order the robots are
    sensed (players 1, 2, 3, 4, 0), whose rim is nearer than the closest teammate's."""
    me, ball = (-1.2, 0.0), (0.5, 0.3)
    mate = (-1.2, 0.4)  # the closest teammate: its rim 0.34 away
    near = (-1.2 + R + 0.07, 0.0)  # an opponent's rim 0.07 away: within 2R
    farther = (-1.2, -0.3)  # another's rim 0.24 away: nearer than the teammate's too
    own = placed(p0=me, p1=mate, **CHASER)
    h, _, _ = act(own, ball, opp=[AWAY[0], near, farther] + AWAY[3:])
    assert same_angle(h[GOALIE], angle_to(me, chain(ball, 1.1 * 0.4)))  # opponent 2 is picked
    h, _, _ = act(own, ball, opp=[AWAY[0], farther, near] + AWAY[3:])
    assert same_angle(h[GOALIE], angle_to(me, chain(ball, 1.7 * 0.4)))  # opponent 2 is picked
    h, _, _ = act(own, ball, opp=[near, farther] + AWAY[2:])
    assert same_angle(h[GOALIE], angle_to(me, chain(ball, 1.7 * 0.4)))  # 0 is sensed last


@pytest.mark.parametrize("ball_x, target_of", [(0.5, "spot"), (-0.5, "centre")])
def test_player_4_attacks_3R_below_the_kick_spot_or_waits_by_the_centre_spot(ball_x, target_of):
    ball = (ball_x, 0.3)
    me = (0.3, -0.5)
    chaser = {"p3": (ball_x - 0.07, 0.3)}
    target = kick_spot(ball) - 3j * R if target_of == "spot" else CENTRE
    h, s, _ = act(placed(p4=me, **chaser), ball)
    assert same_angle(h[FORWARD], angle_to(me, target)) and s[FORWARD] == 1.0
    if target_of == "centre":
        _, s, _ = act(placed(p4=CENTRE + 0.02, **chaser), ball)
        assert s[FORWARD] == 0.0


@pytest.mark.parametrize("ball_x, target_of", [(0.5, "back"), (-0.5, "below")])
def test_player_3_backs_up_3_5R_behind_the_ball_or_waits_6R_below_the_centre_spot(ball_x, target_of):
    ball = (ball_x, 0.3)
    me = (0.0, -0.5)
    chaser = {"p4": (ball_x - 0.07, 0.3)}
    target = kick_spot(ball, 3.5 * R) if target_of == "back" else CENTRE - 6j * R
    h, s, _ = act(placed(p3=me, **chaser), ball)
    assert same_angle(h[HELPER], angle_to(me, target)) and s[HELPER] == 1.0


# ------------------------------------------------------------------ turning away
def test_a_player_turns_straight_away_from_a_teammate_within_0_10_keeping_its_speed():
    me, ball = (-1.0, -0.4), (0.5, 0.3)
    mate = (-1.0 + R + 0.08, -0.4)  # rim 0.08 away
    h, s, _ = act(placed(p1=me, p2=mate, **CHASER), ball)
    assert same_angle(h[BACK], math.pi) and s[BACK] == 1.0


def test_field_players_but_not_the_goalie_turn_away_from_the_opponent_they_pick():
    ball = (0.5, 0.3)
    me, goalie = (-0.6, -0.4), (-1.2, 0.0)
    # rims 0.08 from the goalie and from player 1; each is the one they pick (the goalie's is
    # sensed last, and the other is nearer than player 1's closest teammate)
    opp = [(-1.2 + R + 0.08, 0.0), (-0.6, -0.4 + R + 0.08)] + AWAY[2:]
    h, _, _ = act(placed(p1=me, p0=goalie, **CHASER), ball, opp=opp)
    assert same_angle(h[BACK], -math.pi / 2)
    assert same_angle(h[GOALIE], angle_to(goalie, chain(ball, 1.7 * 0.4)))


# ------------------------------------------------------------------ the kernel
def test_the_kernel_decides_as_its_python():
    t = team()
    rng = np.random.default_rng(4)
    for k in range(300):
        own = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
        opp = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
        if k % 2:  # crowd them, so the turning-away rules come up
            own, opp = own * 0.2, opp * 0.2
        ball = rng.uniform([-1.35, -0.74], [1.35, 0.74]) * (0.2 if k % 2 else 1.0)
        outs = []
        for fn in (decide, decide.py_func):
            out = np.empty((5, 3), np.float32)
            fn(own, opp, ball, k % 7 == 0, t.order, R, L, t.constants, out)
            outs.append(out)
        np.testing.assert_allclose(outs[0], outs[1], atol=1e-6)
