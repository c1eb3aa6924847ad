"""MattiHetero's rules, scene by scene, from its source (docs/teams.md; absolute frame).

Vectors are the original's, egocentric. B ball, M me, H my goal centre, G' = (+-1.31, 0) the point R
in front of their goal line that it takes for their goal, its posts G' +- (0, 0.18). "Behind" is
the vector from the ball to the spot behind it: R (B - G')^, or 1.5R (H - B)^ with the ball within
0.6 of H. "Closest" holds when every teammate's rim point is farther than 0.9 of my distance from
the ball, or from the point P = B + 2R behind^.
"""

import math

import numpy as np
import pytest
from scenes import CONFIG, FAR_OPP, FAR_OWN, angle_to, decode, pt, rim_point, same_angle, view

from soccer_env.teams.matti import Matti, decide

L, R = CONFIG.half_length, CONFIG.robot_radius
GOALIE, BACK, LEFT, MIDDLE, RIGHT = range(5)


def team() -> Matti:
    t = Matti()
    t.reset(CONFIG, np.random.default_rng(0))
    return t


def placed(**at):
    """FAR_OWN with some players moved: placed(p1=(x, y))."""
    own = list(FAR_OWN)
    for key, p in at.items():
        own[int(key[1:])] = p
    return own


def act(own, ball, side=0, opp=FAR_OPP, **kw):
    return decode(team().act(view(own, ball, opp=opp, side=side, **kw)), side)


def wrap(a: float) -> float:
    return math.remainder(a, 2 * math.pi)


def behind(ball, side=0) -> complex:
    sx = -1 if side else 1
    b, aim, home = pt(ball), complex(sx * (L - R), 0.0), complex(-sx * L, 0.0)
    if abs(home - b) > 0.6:
        return R * (b - aim) / abs(b - aim)
    return 1.5 * R * (home - b) / abs(home - b)


def round_ball(me, ball, side=0) -> float:
    """find_around_ball's heading when it does not dribble: to the spot 0.3R behind the ball,
    turned 1.2 asin(R / |B - M|) further off the ball's bearing while on the wrong side."""
    m, b, v = pt(me), pt(ball), behind(ball, side)
    spot = b + 0.3 * R * v / abs(v) - m
    if abs(wrap(math.atan2(v.imag, v.real) - angle_to(ball, me))) <= math.pi / 2:
        return math.atan2(spot.imag, spot.real)
    turn = 1.2 * math.asin(min(1.0, R / abs(b - m)))
    side_of = wrap(math.atan2(spot.imag, spot.real) - angle_to(me, ball)) > 0
    return math.atan2(spot.imag, spot.real) + (turn if side_of else -turn)


# ------------------------------------------------------------------ the closest players
def test_behind_the_ball_the_closest_heads_for_the_spot_0_3R_behind_it():
    me, ball = (-0.3, 0.05), (0.0, 0.0)  # the ball's bearing is off the posts: no shot
    h, s, _ = act(placed(p1=me), ball)
    assert same_angle(h[BACK], angle_to(me, pt(ball) + 0.3 * behind(ball)))
    assert s[BACK] == 1.0


@pytest.mark.parametrize("me", [(0.2, 0.1), (0.2, -0.1), (0.05, 0.08)])
def test_on_the_wrong_side_it_turns_1_2_times_the_balls_angular_radius_off_the_spot(me):
    ball = (0.0, 0.0)
    h, _, _ = act(placed(p1=me), ball)
    assert same_angle(h[BACK], round_ball(me, ball))
    assert not same_angle(h[BACK], angle_to(me, pt(ball) + 0.3 * behind(ball)))


def test_with_the_ball_within_0_6_of_its_goal_behind_is_towards_that_goal():
    ball = (-1.0, 0.2)
    me = (-0.8, 0.3)  # on the wrong side of the ball for the defensive spot
    h, _, _ = act(placed(p1=me), ball)
    assert behind(ball) == pytest.approx(
        1.5 * R * (complex(-L, 0) - pt(ball)) / abs(complex(-L, 0) - pt(ball))
    )
    assert same_angle(h[BACK], round_ball(me, ball))


def test_at_the_spot_with_the_ball_it_dribbles_0_5_rad_off_it():
    """Within R of the spot, closest and their goal within 90 degrees of the ball's bearing: it
    "has the ball" and turns 0.5 rad off the spot, to the side the spot lies of the ball. An
    opponent on the line behind it makes the shot worthless, so it does not drive at the ball."""
    ball = (0.3, 0.5)
    u = behind(ball) / R
    me = pt(ball) + 0.065 * u + 0.01j * u
    spot = pt(ball) + 0.3 * R * u - me
    assert abs(spot) < R
    bearing = angle_to(me, ball)
    opponent = me - (0.3 + R) * complex(math.cos(bearing), math.sin(bearing))
    h, _, _ = act(placed(p1=me), ball, opp=[opponent] + FAR_OPP[1:])
    turn = 0.5 if wrap(math.atan2(spot.imag, spot.real) - bearing) > 0 else -0.5
    assert same_angle(h[BACK], math.atan2(spot.imag, spot.real) + turn)


@pytest.mark.parametrize("side", [0, 1])
def test_dribbling_on_the_axis_it_turns_north_at_both_ends_by_the_vectors_rounding(side):
    """Ball on the centre spot, me touching it from behind on the x axis, an opponent ahead on the
    axis (no shot). The spot and the ball have the same bearing; which way the dribble turns
    comes from the original's polar vectors: R along pi has y = R sin(pi) > 0 at the west end, so
    it turns +0.5; R along 0 has y = 0 at the east end, so it turns -0.5 from pi. Both are
    north (the port rebuilds its vectors the same way, skills.set_length)."""
    sx = -1 if side else 1
    me, ball = (sx * -0.07, 0.0), (0.0, 0.0)
    h, _, _ = act(placed(p1=me), ball, side=side, opp=[(sx * 0.5, 0.0)] + FAR_OPP[1:])
    assert same_angle(h[BACK], 0.5 if side == 0 else math.pi - 0.5)


def test_with_a_shot_along_the_balls_bearing_worth_taking_it_drives_at_the_ball_and_kicks():
    me, ball = (0.0, 0.0), (0.2, 0.02)  # the ball's bearing between the posts seen from me
    h, s, k = act(placed(p1=me), ball, can_kick=[BACK])
    assert same_angle(h[BACK], angle_to(me, ball)) and s[BACK] == 1.0 and k[BACK]


def test_an_opponent_within_R_of_the_line_behind_it_makes_the_kick_worthless():
    """|sin(opponent bearing - heading)| x its rim distance < R, at any bearing: ahead or behind."""
    me, ball = (0.0, 0.0), (0.07, 0.0)
    opponent = (-0.5, 0.03)
    h, _, k = act(placed(p1=me), ball, can_kick=[BACK], opp=[opponent] + FAR_OPP[1:])
    assert not k[BACK]
    assert not same_angle(h[BACK], 0.0)  # nor is the drive at the ball worth it
    _, _, k = act(placed(p1=me), ball, can_kick=[BACK])
    assert k[BACK]


def test_a_teammate_within_0_4_just_left_of_the_heading_makes_a_pass_worth_kicking():
    """On the wing the ball's bearing misses the posts: no goal value. A teammate on the goal's
    left, its rim 0.3 away and 0.3 rad left of the heading (more than R / 0.3): 1 - 0.3 / (pi/6)."""
    me, ball = (0.0, 0.5), (0.07, 0.5)
    mate = pt(me) + (0.3 + R) * complex(math.cos(0.3), math.sin(0.3))
    _, _, k = act(placed(p1=me), ball, can_kick=[BACK])
    assert not k[BACK]
    _, _, k = act(placed(p1=me, p3=mate), ball, can_kick=[BACK])
    assert k[BACK]


def test_on_the_first_step_everyone_is_closest():
    own = [(-1.2, 0.0), (-0.5, 0.0), (-0.15, 0.5), (-0.15, 0.0), (-0.15, -0.5)]
    ball = (0.2, 0.3)
    h, _, _ = act(own, ball, time=0.0)
    assert same_angle(h[GOALIE], round_ball(own[GOALIE], ball))  # not its goalie rule
    assert not same_angle(h[GOALIE], angle_to(own[GOALIE], (-L + 0.6 * 1.57 / math.hypot(1.57, 0.3), 0.3)))


# ------------------------------------------------------------------ the goalie
CHASER = {"p3": (0.13, 0.3)}  # on the ball at (0.2, 0.3): the goalie is not closest


@pytest.mark.parametrize(
    "ball, target",
    [
        ((0.2, 0.3), None),  # over 1.2 out in x: 0.6 out from its goal centre, at the ball's y
        ((-0.5, 0.2), None),  # between: out towards the ball by |B - H| - 0.6
        ((-1.0, 0.35), (-L, 0.25)),  # within 0.6: on its goal line, within 0.25 of the centre
    ],
)
def test_the_goalie_keeps_to_its_line_or_the_arc_0_6_out_by_the_balls_distance(ball, target):
    home, b = complex(-L, 0.0), pt(ball)
    v = b - home
    if target is None:
        if v.real > 1.2:
            target = complex((home + 0.6 * v / abs(v)).real, b.imag)
        else:
            target = home + min(abs(v) - 0.6, 0.6) * v / abs(v)
    me = (-1.2, 0.0)
    chaser = {"p3": b - 0.07}
    h, s, _ = act(placed(p0=me, **chaser), ball)
    assert same_angle(h[GOALIE], angle_to(me, target)) and s[GOALIE] == 1.0


def test_the_goalie_nearer_the_ball_than_its_teammates_plays_the_ball_instead():
    me, ball = (-1.2, 0.0), (-0.9, 0.2)
    assert all(abs(rim_point(p, me) - pt(ball)) > 0.9 * abs(pt(ball) - pt(me)) for p in FAR_OWN[1:])
    h, _, _ = act(placed(p0=me), ball)
    assert same_angle(h[GOALIE], round_ball(me, ball))


def test_on_its_spot_with_the_ball_far_the_goalie_slows_to_half_speed():
    """|target| < 0.02 with the ball farther than 2R: speed 0.5."""
    ball = (0.2, 0.3)
    v = pt(ball) + L
    spot = complex((-L + 0.6 * v / abs(v)).real, 0.3)
    _, s, _ = act(placed(p0=spot + 0.01, **CHASER), ball)
    assert s[GOALIE] == 0.5


# ------------------------------------------------------------------ the wingers and the backs
def wing(ball, turn, side=0) -> complex:
    """B + behind + min(|B - G'| / 4 + 0.15, 0.3) along behind turned by ``turn``."""
    sx = -1 if side else 1
    v = behind(ball, side)
    gap = min(abs(pt(ball) - complex(sx * (L - R), 0.0)) / 4 + 0.15, 0.3)
    return pt(ball) + v + gap * v / abs(v) * complex(math.cos(turn), math.sin(turn))


@pytest.mark.parametrize(
    "side, player, me, ball, turn",
    [
        (0, LEFT, (-0.2, 0.4), (0.2, 0.1), -math.pi / 2),  # the west's left: north of the ball
        (0, RIGHT, (-0.2, -0.4), (0.2, -0.1), math.pi / 2),
        (1, LEFT, (0.2, -0.4), (-0.2, 0.1), -math.pi / 2),  # the east's left: south of it
        (1, RIGHT, (0.2, 0.4), (-0.2, -0.1), math.pi / 2),
    ],
)
def test_players_2_and_4_run_beside_the_ball_on_its_left_and_right(side, player, me, ball, turn):
    """Left is behind turned clockwise (absolute), so at the east end player 2 runs south of the
    ball, where at the west end it runs north: the rule does not mirror."""
    chaser = {"p3": pt(ball) - (-0.07 if side else 0.07)}
    target = wing(ball, turn, side)
    h, _, _ = act(placed(**{f"p{player}": me}, **chaser), ball, side=side)
    assert same_angle(h[player], angle_to(me, target))
    assert (target.imag > pt(ball).imag) == (player == LEFT and side == 0 or player == RIGHT and side == 1)


def test_with_the_ball_over_to_its_side_the_winger_goes_round_the_ball_instead():
    """Player 2 wings only while B.y - 2 M.y < 0.55 (west): the original subtracts its position
    from the ball's relative vector. Here the ball is 0.5 north of it, and 0.4 north of the axis."""
    me, ball = (-0.2, -0.1), (0.2, 0.4)
    assert pt(ball).imag - 2 * pt(me).imag >= 0.55
    chaser = {"p3": (0.13, 0.4)}
    h, _, _ = act(placed(p2=me, **chaser), ball)
    assert same_angle(h[LEFT], round_ball(me, ball))


def test_a_back_player_goes_round_a_teammate_within_4R_to_its_spot_0_4_behind_the_ball():
    """Spot S = B + behind + (-0.4, 0) (the ball ahead of me in x). The teammate lies between me
    and S (more than 90 degrees between S and me, seen from it): 1.2 asin(1.9R / |mate|) off S, to
    the side S lies of the teammate."""
    me, ball, mate = (-0.5, 0.0), (0.2, 0.1), (-0.3, 0.02)
    spot = pt(ball) + behind(ball) - 0.4 - pt(me)
    to_mate = rim_point(mate, me) - pt(me)
    assert abs(to_mate) < 4 * R
    turn = 1.2 * math.asin(1.9 * R / abs(to_mate))
    s_t, m_t = math.atan2(spot.imag, spot.real), math.atan2(to_mate.imag, to_mate.real)
    h, _, _ = act(placed(p1=me, p2=mate), ball)
    assert same_angle(h[BACK], s_t + (turn if wrap(s_t - m_t) > 0 else -turn))
    h, _, _ = act(placed(p1=me, p2=(-0.3, 0.3)), ball)  # no teammate within 4R: round the ball
    assert same_angle(h[BACK], round_ball(me, ball))


# ------------------------------------------------------------------ speed
@pytest.mark.parametrize("facing, speed", [(math.pi, 0.5), (0.0, 1.0)])
def test_within_2R_of_its_target_and_facing_away_it_slows_to_half_speed(facing, speed):
    me, ball = (-0.1, 0.0), (0.0, 0.0)
    _, s, _ = act(placed(p1=me), ball, heading=[facing] * 5)
    assert s[BACK] == speed


# ------------------------------------------------------------------ the kernel
def test_the_kernel_decides_as_its_python():
    t = team()
    rng = np.random.default_rng(6)
    for k in range(300):
        scale = 0.3 if k % 2 else 1.0  # crowded scenes too
        own = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2)) * scale
        opp = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2)) * scale
        ball = rng.uniform([-1.35, -0.74], [1.35, 0.74]) * scale
        heading = rng.uniform(-math.pi, math.pi, 5)
        kick = rng.random(5) < 0.5
        side = k % 2
        outs = []
        for fn in (decide, decide.py_func):
            out = np.empty((5, 3), np.float32)
            fn(
                own,
                opp,
                ball,
                heading,
                -1.0 if side else 1.0,
                k % 7 == 0,
                kick,
                t.order,
                L,
                R,
                t.constants,
                out,
            )
            outs.append(out)
        np.testing.assert_allclose(outs[0], outs[1], atol=1e-6)
