"""PermHomoG's rules, scene by scene, each worked out from its source (docs/teams.md).

Scenes are written in the own frame (own goal at -x); the swerve and the blocking test are
absolute (a clockwise turn, raw angle differences), so some scenes play differently at the two
ends."""

import itertools
import math

import numpy as np
import pytest
from scenes import CONFIG, FAR_OPP, FAR_OWN, angle_to, decode, pt, rim_point, same_angle, unit, view

from soccer_env.teams.perm import BACK, KICK, SWERVE, PermHomoG, assignments, decide

L, R = CONFIG.half_length, CONFIG.robot_radius
GOAL, OWN_GOAL = complex(L, 0.0), complex(-L, 0.0)
FILE_ORDER = (1, 2, 3, 4, 0)
BOTH_ENDS = pytest.mark.parametrize("side", [0, 1])


def team() -> PermHomoG:
    t = PermHomoG()
    t.reset(CONFIG, np.random.default_rng(0))
    return t


def act(own, ball, side=0, opp=FAR_OPP, **kw):
    """(headings, speeds, kicks) in the own frame, for a scene given in the own frame."""
    out = team().act(view(own, ball, opp=opp, side=side, frame="own", **kw))
    return decode(out, side, frame="own")


def spots(me, ball, opp):
    """The five spots of the original, as points: kick, defend, block, goalie, back."""
    b = pt(ball)
    rims = [rim_point(opp[j], me) for j in FILE_ORDER]
    danger = min(rims, key=lambda r: abs(r - b))
    return [
        b + R * unit(b - GOAL),
        (b + OWN_GOAL) / 2,
        (b + danger) / 2,
        complex(-L, b.imag),
        b + 5 * R * unit(b - GOAL),
    ]


def cheapest(i, own, ball, opp):
    """(spot index, assignment row) of player ``i``, by brute force over every way of giving the
    spots to it and its teammates' rim points (nearest it), the first of equal cost in the
    original's order."""
    me = own[i]
    team_pts = [pt(me)] + [rim_point(own[j], me) for j in FILE_ORDER if j != i]
    s = spots(me, ball, opp)
    cost = {
        row: sum(abs(team_pts[p] - s[row[p]]) for p in range(5)) for row in itertools.permutations(range(5))
    }
    best = min(cost.values())
    rows = [tuple(r) for r in assignments()]
    row = next(r for r in rows if cost[r] == best)
    return row[0], rows.index(row)


# ------------------------------------------------------------------ the assignments
def test_the_assignments_run_in_the_originals_order():
    table = assignments()
    assert table.shape == (120, 5)
    # its first rows, the first with player 0 off the kick spot, and its last
    assert table[:4].tolist() == [[0, 1, 2, 3, 4], [0, 1, 2, 4, 3], [0, 1, 3, 2, 4], [0, 1, 4, 2, 3]]
    assert table[24].tolist() == [1, 0, 2, 3, 4] and table[119].tolist() == [4, 3, 2, 1, 0]
    # every row gives each player its own spot
    assert all(sorted(row) == list(range(5)) for row in table.tolist())


@pytest.mark.parametrize("seed", range(6))
def test_each_player_drives_for_its_spot_in_the_cheapest_assignment(seed):
    rng = np.random.default_rng(seed)
    own = [complex(*p) for p in rng.uniform([-1.2, -0.6], [1.2, 0.6], (5, 2))]
    opp = [complex(*p) for p in rng.uniform([-1.2, -0.6], [1.2, 0.6], (5, 2))]
    ball = complex(*rng.uniform([-0.9, -0.5], [0.9, 0.5]))
    h, s, _ = act(own, ball, opp=opp)
    checked = 0
    for i in range(5):
        k, _ = cheapest(i, own, ball, opp)
        target = spots(own[i], ball, opp)[k]
        clear = all(abs(p - own[i]) > 3 * R for p in own + opp if p != own[i]) and abs(ball - own[i]) > 2 * R
        if clear and abs(target - own[i]) > R / 2:  # no swerve, not on its spot
            assert same_angle(h[i], angle_to(own[i], target), tol=1e-6) and s[i] == 1.0
            checked += 1
    assert checked >= 2


#: Opponents for the scenes below: player 1 nearest the ball (0.5, 0.4) off it, the rest far away.
def opponents(ball):
    return [(1.3, 0.65), pt(ball) + (0.5 + 0.4j), (1.3, -0.65), (0.9, -0.65), (1.25, 0.0)]


def posted(ball, me, i=3):
    """Player ``i`` at ``me``; the others next to the spots but the kick spot: the goalie on the
    goal line's, then the defending, back and blocking spots (seen from the centre spot)."""
    s = spots(0j, ball, opponents(ball))
    own = [complex(-1.25, s[3].imag), s[1] + 0.05j, s[4] - 0.05j, 0j, s[2] + (0.03 + 0.03j)]
    own[i] = pt(me)
    return own


def test_a_player_is_given_the_spot_of_the_cheapest_assignment_not_its_nearest():
    # player 1's nearest spot is the back spot, but player 3 sits just behind it: the pair costs
    # less with player 1 on the kick spot
    ball = 0j
    own = posted(ball, (-0.36, 0.06), i=3)
    own[1] = complex(-0.2, 0.0)
    own[2] = complex(-0.685, 0.05)  # on the defending spot
    opp = opponents(ball)
    near = spots(own[1], ball, opp)
    assert min(range(5), key=lambda k: abs(near[k] - own[1])) == BACK
    k1, _ = cheapest(1, own, ball, opp)
    k3, _ = cheapest(3, own, ball, opp)
    assert (k1, k3) == (KICK, BACK)
    h, _, _ = act(own, ball, opp=opp)
    for i, k in ((1, k1), (3, k3)):
        assert same_angle(h[i], angle_to(own[i], spots(own[i], ball, opp)[k]))


# ------------------------------------------------------------------ on the spot, and swerving
@BOTH_ENDS
def test_within_r_over_2_of_its_spot_a_player_stops_facing_their_goal_centre(side):
    ball = (0.3, 0.1)
    me = pt(ball) + R * unit(pt(ball) - GOAL) + (0.01 + 0.01j)
    own, opp = posted(ball, me), opponents(ball)
    assert cheapest(3, own, ball, opp)[0] == KICK
    h, s, _ = act(own, ball, side, opp=opp)
    assert s[3] == 0.0 and same_angle(h[3], angle_to(me, GOAL))


@BOTH_ENDS
def test_with_the_ball_in_the_way_it_swerves_clockwise_absolute_on_an_even_assignment(side):
    ball = 0j
    me = complex(-0.11, 0.01)  # the ball 0.11 away, 6 degrees off the kick spot's direction
    own, opp = posted(ball, me), opponents(ball)
    k, row = cheapest(3, own, ball, opp)
    assert k == KICK
    target = spots(me, ball, opp)[k]
    turn = -SWERVE if row % 2 == 0 else SWERVE  # absolute
    h, s, _ = act(own, ball, side, opp=opp)
    assert same_angle(h[3], angle_to(me, target) + (turn if side == 0 else -turn)) and s[3] == 1.0


@BOTH_ENDS
def test_the_blocking_test_misses_a_ball_across_the_minus_x_axis_from_the_spot(side):
    # in the own frame the ball lies just below my line to the kick spot, both straight up the
    # field's -x: at the west end their absolute bearings straddle +-pi and their raw difference
    # is nearly 2 pi, so it does not swerve; at the east end the same scene straddles 0 and it does
    ball = complex(0.0, 0.01)
    target = ball + R * unit(ball - GOAL)
    me = complex(0.07, 0.0102)
    assert (target - me).imag > 0 > (ball - me).imag
    own, opp = posted(ball, me), opponents(ball)
    k, row = cheapest(3, own, ball, opp)
    assert k == KICK
    h, _, _ = act(own, ball, side, opp=opp)
    if side == 0:
        assert same_angle(h[3], angle_to(me, target))
    else:
        turn = -SWERVE if row % 2 == 0 else SWERVE
        assert same_angle(h[3], angle_to(me, target) - turn)


# ------------------------------------------------------------------ kicking, and the first step
@BOTH_ENDS
def test_it_kicks_whenever_it_can_with_the_ball_ahead_of_it_in_x(side):
    own = list(FAR_OWN)
    own[3] = complex(-0.5, 0.3)
    _, _, k = act(own, (-0.45, 0.0), side, can_kick=[3], heading=[math.pi] * 5)
    assert k[3]
    _, _, k = act(own, (-0.55, 0.0), side, can_kick=[3])
    assert not k[3]


@BOTH_ENDS
def test_on_the_first_step_it_keeps_the_heading_0_and_speed_0_it_starts_with(side):
    own, ball = [(-1.2, 0.0), (-0.5, 0.0), (-0.15, 0.5), (-0.15, 0.0), (-0.15, -0.5)], (0.0, 0.0)
    h, s, k = act(own, ball, side, time=0.0, can_kick=range(5))
    assert all(same_angle(x, 0.0 if side == 0 else math.pi) for x in h)
    assert not s.any() and not k.any()


# ------------------------------------------------------------------ the kernel
def test_the_compiled_kernel_does_what_its_python_source_says():
    rng = np.random.default_rng(9)
    t = team()
    for _ in range(300):
        own = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
        opp = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
        ball = own[rng.integers(5)] + rng.normal(0, 0.1, 2)
        can_kick, sx = rng.random(5) < 0.5, float(rng.choice([-1.0, 1.0]))
        outs = []
        for fn in (decide, decide.py_func):
            out = np.empty((5, 3), np.float32)
            fn(own, opp, ball, sx, can_kick, t.table, t.order, R, t.constants, out)
            outs.append(out)
        np.testing.assert_allclose(*outs, atol=1e-6)  # rounding apart
