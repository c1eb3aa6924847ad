"""DoogHomoG's and DoogHeteroG's rules, scene by scene, each worked out from their sources
(docs/teams.md). The two share one kernel: DoogHeteroG is DoogHomoG with player 4 crashing the
opponents' goalie and a stuck limit of 100 steps instead of 50.

Scenes are written in the own frame (own goal at -x) and played from both ends where the rule is
mirror-symmetric."""

import math

import numpy as np
import pytest
from scenes import CONFIG, FAR_OPP, FAR_OWN, angle_to, decode, pt, rim_point, same_angle, unit, view

from soccer_env.teams.doog import DoogHeteroG, DoogHomoG, decide

L, R = CONFIG.half_length, CONFIG.robot_radius
GOAL, OWN_GOAL = complex(L, 0.0), complex(-L, 0.0)
BOTH_ENDS = pytest.mark.parametrize("side", [0, 1])
BOTH_TEAMS = pytest.mark.parametrize("cls", [DoogHomoG, DoogHeteroG], ids=["homo", "hetero"])


def team(cls=DoogHomoG, seed=0):
    t = cls()
    t.reset(CONFIG, np.random.default_rng(seed))
    return t


def placed(**at):
    """FAR_OWN (in the own frame: the west corners) with some players moved: placed(p3=(x, y))."""
    own = list(FAR_OWN)
    for key, p in at.items():
        own[int(key[1:])] = p
    return own


def act(own, ball, side=0, t=None, opp=FAR_OPP, cls=DoogHomoG, **kw):
    """(headings, speeds, kicks) in the own frame, for a scene given in the own frame."""
    out = (t or team(cls)).act(view(own, ball, opp=opp, side=side, frame="own", **kw))
    return decode(out, side, frame="own")


def attack_spot(me, ball) -> complex:
    """R behind the ball on the line from (G.x, +-0.18), on my side of the x axis, through it."""
    aim = GOAL + 0.18j * np.sign(pt(me).imag)
    return pt(ball) + R * unit(pt(ball) - aim)


# ------------------------------------------------------------------ attacking
@BOTH_ENDS
@pytest.mark.parametrize("y", [0.2, -0.2])
def test_the_player_nearest_the_ball_attacks_from_a_point_off_their_goal_centre_on_its_side(side, y):
    me, ball = (0.0, y), (0.3, 0.1)
    h, s, _ = act(placed(p3=me), ball, side)
    assert same_angle(h[3], angle_to(me, attack_spot(me, ball))) and s[3] == 1.0


@BOTH_ENDS
def test_the_attacker_kicks_whenever_it_can_within_1_of_their_goal_centre(side):
    ball = (0.5, 0.1)
    _, _, k = act(placed(p3=(0.4, 0.2)), ball, side, can_kick=[3], heading=[math.pi] * 5)
    assert k[3]  # 0.99 from the goal centre, facing its own goal: it kicks all the same
    _, _, k = act(placed(p3=(0.35, 0.2)), ball, side, can_kick=[3])
    assert not k[3]  # 1.04 away


@BOTH_ENDS
def test_two_players_level_with_the_ball_each_see_the_other_nearer_and_neither_attacks(side):
    # each one's rim point, R nearer than its centre, beats the other's centre for nearness
    ball = (0.3, 0.0)
    own = placed(p1=(0.1, 0.1), p2=(0.1, -0.1))
    h, _, _ = act(own, ball, side)
    for i in (1, 2):
        assert not same_angle(h[i], angle_to(own[i], attack_spot(own[i], ball)))


@BOTH_ENDS
def test_a_player_keeps_its_kick_flag_after_it_stops_attacking(side):
    t = team()
    act(placed(p3=(0.4, 0.2)), (0.5, 0.1), side, t=t)  # attacking within range: the flag goes up
    # the ball is away at the other end now and player 4 has it; player 3 can kick an opponent's
    # ball... or whatever lies at its kick spot: it still kicks
    own = placed(p3=(0.4, 0.2), p4=(-0.5, -0.5))
    _, _, k = act(own, (-0.45, -0.45), side, t=t, can_kick=[3])
    assert k[3]
    _, _, k = act(own, (-0.45, -0.45), side, can_kick=[3])  # a fresh team never attacked
    assert not k[3]


# ------------------------------------------------------------------ keeping goal
@BOTH_ENDS
def test_the_player_nearest_its_goal_goes_back_to_the_goal_centre_first(side):
    me = (-1.0, 0.2)  # |x| < 0.9 L
    h, s, _ = act(placed(p0=me), (0.5, 0.0), side)
    assert same_angle(h[0], angle_to(me, OWN_GOAL)) and s[0] == 1.0


@BOTH_ENDS
@pytest.mark.parametrize(
    "y, ball_y, heading",
    [
        (0.0, 0.3, math.pi / 2),  # after the ball, up
        (0.1, -0.3, -math.pi / 2),  # and down
        (0.25, 0.5, -math.pi / 2),  # above the top post with the ball higher: back towards y = 0
        (-0.25, -0.5, math.pi / 2),
    ],
)
def test_in_goal_the_keeper_runs_up_and_down_after_the_ball_inside_the_posts(side, y, ball_y, heading):
    me = (-1.25, y)
    h, s, _ = act(placed(p0=me), (0.3, ball_y), side)
    assert same_angle(h[0], heading) and s[0] == 1.0


# ------------------------------------------------------------------ goons
def goon_scene(cover: bool):
    """Player 2 at the centre, not nearest the ball (player 4 is) nor its goal (player 0); opponent
    3 near, opponent 1 farther; with ``cover``, player 1 next to opponent 3."""
    own = placed(p0=(-1.25, 0.0), p2=(0.0, 0.3), p4=(-0.6, -0.5), p1=(0.45, 0.45) if cover else (-1.0, 0.65))
    opp = [(1.3, 0.65), (0.0, -0.5), (1.3, -0.65), (0.32, 0.4), (1.0, 0.65)]
    return own, opp


@BOTH_ENDS
def test_a_goon_drives_into_the_nearest_opponent_no_teammate_covers(side):
    ball = (-0.55, -0.45)
    own, opp = goon_scene(cover=False)
    h, s, _ = act(own, ball, side, opp=opp)
    assert same_angle(h[2], angle_to(own[2], opp[3])) and s[2] == 1.0
    own, opp = goon_scene(cover=True)
    # player 1's rim point is within 2R + 0.03 of opponent 3's (both as seen from player 2)
    assert abs(rim_point(opp[3], own[2]) - rim_point(own[1], own[2])) < 2 * R + 0.03
    h, _, _ = act(own, ball, side, opp=opp)
    assert same_angle(h[2], angle_to(own[2], opp[1]))


@BOTH_ENDS
def test_with_every_opponent_covered_a_goon_heads_absolute_east_towards_either_goal(side):
    ball = (-0.55, -0.45)
    own = placed(p0=(-1.25, 0.0), p1=(0.5, 0.4), p2=(0.0, 0.0), p3=(0.5, -0.4), p4=(-0.6, -0.5))
    opp = [(0.5, 0.53), (0.63, 0.4), (0.5, -0.53), (0.63, -0.4), (-0.6, -0.63)]
    h, _, _ = act(own, ball, side, opp=opp)
    # the original's placeholder vector (99999, 0) points absolute east: at the east end that is
    # towards its own goal
    assert same_angle(h[2], 0.0 if side == 0 else math.pi)


# ------------------------------------------------------------------ DoogHeteroG's player 4
def their_goalie_by_the_original(me, own, opp):
    """The original's TocchetMode: the last opponent o, in the sensors' order (players 1-4, then
    0), whose vector from me (to its rim) beats o + v for every teammate vector v, for nearness to
    their goal centre."""
    mates = [rim_point(p, me) - pt(me) for p in own if p != me]
    pick = None
    for o in [opp[j] for j in (1, 2, 3, 4, 0)]:
        ov = rim_point(o, me) - pt(me)
        if all(abs(v + ov - GOAL) > abs(ov - GOAL) for v in mates):
            pick = o
    return pick


@BOTH_ENDS
def test_hetero_player_4_crashes_the_cage_where_homo_player_4_attacks(side):
    me, ball = (0.2, -0.2), (0.3, -0.1)  # player 4 nearest the ball
    own = placed(p4=me)
    opp = [(0.9, 0.4), (0.9, -0.4), (1.25, 0.0), (0.6, 0.6), (0.6, -0.6)]
    target = their_goalie_by_the_original(me, own, opp)
    assert target is not None
    h, _, k = act(own, ball, side, opp=opp, cls=DoogHeteroG, can_kick=[4])
    assert same_angle(h[4], angle_to(me, target)) and not k[4]  # it never kicks
    h, _, _ = act(own, ball, side, opp=opp, cls=DoogHomoG)
    assert same_angle(h[4], angle_to(me, attack_spot(me, ball)))


@BOTH_ENDS
def test_on_the_first_step_all_attack_but_the_cage_crasher_which_heads_absolute_east(side):
    own, ball = [(-1.2, 0.0), (-0.5, 0.0), (-0.15, 0.5), (-0.15, 0.0), (-0.15, -0.5)], (0.0, 0.0)
    h, _, _ = act(own, ball, side, cls=DoogHeteroG, time=0.0)
    for i in range(4):
        assert same_angle(h[i], angle_to(own[i], attack_spot(own[i], ball)))
    assert same_angle(h[4], 0.0 if side == 0 else math.pi)


# ------------------------------------------------------------------ stuck players wander
@BOTH_TEAMS
@BOTH_ENDS
def test_a_player_standing_still_past_its_limit_drives_the_generators_random_headings(cls, side):
    limit = cls.STUCK_LIMIT
    t = team(cls, seed=3)
    draws = np.random.default_rng(3)  # the team's generator: one draw a player a step
    me, ball = (0.0, 0.2), (0.3, 0.1)
    own = placed(p3=me)
    scene = view(own, ball, opp=FAR_OPP, side=side, frame="own")
    normal = angle_to(me, attack_spot(me, ball))
    for step in range(2 * limit + 3):
        u = draws.random(5)
        h, _, _ = decode(t.act(scene), side, frame="own")
        # the first step counts as moved (from the original's (0, 0)); then limit steps standing
        wandering = limit + 1 <= step <= 2 * limit + 1
        wander = 2 * math.pi * u[3] if side == 0 else math.pi - 2 * math.pi * u[3]
        assert same_angle(h[3], wander if wandering else normal), step
    moved = view(placed(p3=(0.0, 0.19)), ball, opp=FAR_OPP, side=side, frame="own")
    for _ in range(limit + 1):
        t.act(scene)
    h, _, _ = decode(t.act(moved), side, frame="own")
    assert same_angle(h[3], angle_to((0.0, 0.19), attack_spot((0.0, 0.19), ball)))


# ------------------------------------------------------------------ the kernel
@BOTH_TEAMS
def test_the_compiled_kernel_does_what_its_python_source_says(cls):
    rng = np.random.default_rng(6)
    t = team(cls)
    order, c = t.order, t.constants
    memories = [(np.zeros(5, np.complex128), np.zeros(5, np.int64), np.zeros(5, np.bool_)) for _ in range(2)]
    own = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
    for _ in range(400):
        if rng.random() < 0.7:  # some steps standing still, to run the stuck counters up
            own = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
        opp = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
        ball = own[rng.integers(5)] + rng.normal(0, 0.15, 2)
        can_kick, draws = rng.random(5) < 0.5, rng.random(5)
        sx, alone = float(rng.choice([-1.0, 1.0])), bool(rng.random() < 0.05)
        outs = []
        for fn, memory in zip((decide, decide.py_func), memories):  # last_pos, stuck, kick_it
            out = np.empty((5, 3), np.float32)
            fn(own, opp, ball, sx, alone, cls.HETERO, 3, draws, *memory, can_kick, order, R, c, out)
            outs.append(out)
        np.testing.assert_allclose(*outs, atol=1e-6)  # rounding apart
        for a, b in zip(*memories):
            np.testing.assert_array_equal(a, b)
