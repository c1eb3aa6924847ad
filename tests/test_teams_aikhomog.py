"""AIKHomoG's rules (docs/teams.md, AIKHomoG) on hand-built scenes: who chases, the free direction with
the original's obstacle list, the kick position, the chaser's kick rule and the field players'
potential field, including the quirks that make the two ends play differently."""

import math

import numpy as np
import pytest
from scenes import CONFIG, FAR_OPPONENTS, GOAL, R, bearing, decide, same_angle, unit, view

from soccer_env.teams.aikhomog import free_direction, goalie_spot, kick_position

D = 2 * R + 0.02  # 0.14: a robot this close blocks 99 degrees either side of it
ANCHOR = complex(R - CONFIG.half_length, 0.0)  # (-1.31, 0): the goalie spot's x and reference
STRIKERS = [complex(0.4 * 2 * CONFIG.half_length, s * (CONFIG.goal_half_width + R)) for s in (1, -1)]


def fd(g, *others, reach=0.3):
    return free_direction(complex(g), np.array(others, dtype=np.complex128), R, reach)


def deg(z: complex) -> float:
    return math.degrees(bearing(z))


def test_free_direction_is_the_target_direction_when_nothing_blocks():
    assert fd(1 + 0.2j) == pytest.approx(bearing(1 + 0.2j))
    assert fd(1 + 0j, 0.5 + 0.05j) == 0.0  # beyond the range of 0.3
    assert fd(1 + 0j, -0.2 + 0j) == 0.0  # behind me: not nearer the target than I am


def test_a_touching_robot_blocks_99_degrees_either_side_and_the_nearer_edge_wins():
    g = complex(math.cos(math.radians(30)), math.sin(math.radians(30)))
    assert math.degrees(fd(g, 0.13 + 0j)) == pytest.approx(99.0)  # 69 degrees left, 129 right
    behind = 0.13 * complex(math.cos(math.radians(97)), math.sin(math.radians(97)))
    assert math.degrees(fd(1 + 0j, behind)) == pytest.approx(97 - 99)  # touching, behind my side


def test_a_far_robot_blocks_from_0_14_beside_it_to_0_14_short_of_it():
    p = 0.25 + 0.05j  # left of the target line (cross product >= 0)
    left, right = deg(p - D), deg(p - D * 1j)  # 0.14 short of it, and 0.14 to its right
    assert right == pytest.approx(-19.8, abs=0.1) and left == pytest.approx(24.4, abs=0.1)
    assert math.degrees(fd(1 + 0j, p)) == pytest.approx(right)  # the nearer edge
    q = p.conjugate()  # right of the line: the mirror image
    assert math.degrees(fd(1 + 0j, q)) == pytest.approx(deg(q + D * 1j))
    # a robot dead ahead has its left edge exactly on the line, which a strict test leaves free
    assert fd(1 + 0j, 0.25 + 0j) == 0.0


def test_only_the_first_obstacle_of_the_list_can_turn_the_heading():
    ahead = 0.2 - 0.05j  # blocks the straight line from -39.8 to 24.2 degrees
    aside = 0.1 + 0.27j  # blocks 52.4 to 98.4 degrees: left of the first, clear of the line
    assert fd(1 + 0j, ahead) != 0.0
    # listed left to right [aside, ahead]: the span covers the line, aside does not: no turn
    assert fd(1 + 0j, aside, ahead) == 0.0
    assert fd(1 + 0j, ahead, aside) == 0.0  # whichever was sensed first
    # the mirror image lists ahead first: it turns the heading
    assert fd(1 + 0j, aside.conjugate(), ahead.conjugate()) != 0.0


def test_the_kick_position_lies_0_0424_behind_the_ball_or_square_to_my_line_of_sight():
    ball, target = 0.3 + 0j, 1.67 + 0j
    assert kick_position(ball, target, R) == pytest.approx(ball - R / math.sqrt(2))
    # ball on the target's side of me: the offset turns square to my line of sight, still 0.0424
    # from the ball; exactly in line it turns clockwise (the cross product is not > 0)
    ahead = kick_position(-0.2 + 0j, target, R)
    assert ahead == pytest.approx(-0.2 + R / math.sqrt(2) * 1j)
    ball = -0.2 + 0.05j
    kp = kick_position(ball, target, R)
    assert abs(kp - ball) == pytest.approx(R / math.sqrt(2))
    assert abs(((kp - ball) * ball.conjugate()).real) < 1e-12  # square to the ball's bearing


def test_the_goalie_spot_follows_the_ball_seen_from_the_anchor_or_goes_to_a_post():
    def spot(ball, fwd=1.0):
        return goalie_spot(ball, fwd, R, CONFIG.half_length, CONFIG.goal_half_width)

    ball = -1.2 + 0.1j  # from the anchor (-1.31, 0): sine 0.67; from the goal centre it would be 0.51
    assert spot(ball) == pytest.approx(complex(ANCHOR.real, 0.25 * 0.1 / abs(ball - ANCHOR)))
    assert spot(-1.34 + 0.05j) == pytest.approx(complex(ANCHOR.real, 0.25))  # beyond the anchor
    assert spot(-1.34 - 0.05j) == pytest.approx(complex(ANCHOR.real, -0.25))
    east = 1.2 + 0.1j  # the east team's anchor is (1.31, 0)
    assert spot(east, -1.0) == pytest.approx(complex(-ANCHOR.real, 0.25 * 0.1 / abs(east + ANCHOR)))


#: Five players, each far from the others, the ball and the spots, unless a test moves one.
SPREAD = [-0.6 - 0.6j, -0.9 + 0.5j, 0.2 + 0.6j, 0.3 - 0.6j, -0.2 + 0j]


def chasers(out):
    return [i for i, (_, speed, _) in enumerate(out) if speed == 1.0]


def test_who_chases():
    ball = 0.5 + 0j
    own = list(SPREAD)
    own[3] = 0.5 - 0.25j  # the nearest, within 0.3
    own[2] = 0.5 + 0.28j  # within 0.3 too: it chases although player 3 is nearer
    assert chasers(decide("aikhomog", view(own, ball))) == [2, 3]
    own[2] = 0.5 + 0.5j  # 0.5 away, 0.25 further than player 3: it leaves the ball to it
    own[4] = 0.5 - 0.515j  # 0.515 away, under 0.02 further than player 2's 0.5: chases too
    own[3] = 1.2 + 0.6j
    assert chasers(decide("aikhomog", view(own, ball))) == [2, 4]


def test_a_teammate_behind_the_ball_covers_a_ball_behind_me():
    ball = -0.5 + 0j
    own = list(SPREAD)
    own[4] = -0.4 + 0.05j  # 0.11 from the ball, but the ball is behind it in x
    own[1] = -0.75 + 0.1j  # 0.27 from the ball, on its own-goal side
    out = decide("aikhomog", view(own, ball))
    assert 4 not in chasers(out) and 1 in chasers(out)
    own[1] = -0.85 + 0.1j  # 0.36 from the ball: it covers nothing, and player 4 is nearest
    out = decide("aikhomog", view(own, ball))
    assert 4 in chasers(out)


def kp(b: complex, target: complex) -> complex:
    """The kick position (docs/teams.md, AIKHomoG: the kick position), written out from the specification."""
    o = R / math.sqrt(2) * -unit(target - b)
    alpha = math.acos((b.real * o.real + b.imag * o.imag) / (abs(b) * abs(o)))
    if alpha < math.pi / 2:
        turn = math.pi / 2 - alpha
        o *= complex(math.cos(turn), math.sin(turn if b.real * o.imag - b.imag * o.real > 0 else -turn))
    return b + o


def test_a_chaser_that_cannot_kick_drives_to_the_kick_position():
    ball = 0.3 + 0.1j
    own = list(SPREAD)
    me = own[4] = 0.1 + 0.0j
    heading, speed, kick = decide("aikhomog", view(own, ball))[4]
    assert same_angle(heading, bearing(kp(ball - me, GOAL - me)), tol=1e-6)
    assert speed == 1.0 and not kick


def test_a_chaser_kicks_only_with_the_ball_within_15_degrees_of_the_free_direction():
    own = list(SPREAD)
    me = own[4] = 0.0 + 0.2j
    free = bearing(GOAL - me)  # nothing in the way: -8.3 degrees
    for off, kicks in ((14, True), (16, False)):
        b = 0.08 * complex(math.cos(free + math.radians(off)), math.sin(free + math.radians(off)))
        heading, speed, kick = decide("aikhomog", view(own, me + b, can_kick={4}))[4]
        assert kick == kicks and speed == 1.0
        if kicks:
            assert same_angle(heading, bearing(kp(b, GOAL - me)))
        else:
            assert same_angle(heading, -free, tol=1e-6)  # the free direction reflected in the x-axis


def test_the_kick_aims_along_the_free_direction_even_when_the_aim_fell_back_to_the_goal():
    own = list(SPREAD)
    me = own[4] = 1.1 + 0.4j
    g = GOAL - me  # 56 degrees below forward
    touching = 0.13 * complex(math.cos(math.radians(-40)), math.sin(math.radians(-40)))
    opp = [me + touching, -1.25 + 0.65j, -1.25 - 0.65j, -1.1 + 0.65j, -1.1 - 0.65j]
    free = math.radians(-40 - 99)  # its right edge is the nearer one: 83 against 115 degrees
    b = 0.08 * complex(math.cos(free), math.sin(free))
    heading, _, kick = decide("aikhomog", view(own, me + b, opp=opp, can_kick={4}))[4]
    assert kick
    f = abs(g) * complex(math.cos(free), math.sin(free))
    assert same_angle(heading, bearing(kp(b, f)))
    # without the kick, it drives to the kick position for the goal centre, 139 degrees off f
    heading, _, _ = decide("aikhomog", view(own, me + b, opp=opp))[4]
    assert same_angle(heading, fd(kp(b, g), touching, *(o - me for o in opp[1:])))


def force(me: complex, mates: list[complex], ball: complex) -> complex:
    """The field player's force (docs/teams.md, AIKHomoG: the field players), written out from the
    specification."""
    L, W = CONFIG.half_length, CONFIG.half_width
    f = sum(-(m - me) / abs(m - me) ** 3 for m in mates)
    f += complex(
        1 / (L + me.real) ** 2 - 1 / (L - me.real) ** 2, 1 / (W + me.imag) ** 2 - 1 / (W - me.imag) ** 2
    )
    a = ball - ANCHOR
    k = (1.0 if a.imag >= 0 else -1.0) if a.real < 0 else a.imag / abs(a)
    for spot in [complex(ANCHOR.real, k * CONFIG.goal_half_width)] + STRIKERS:
        if abs(spot - me) < 0.02:
            return 0j
        if all(abs(m - spot) >= 0.02 for m in mates):
            f += 2 * (spot - me) / abs(spot - me) ** 3
    return f


def test_a_field_player_moves_at_half_speed_along_its_force():
    ball = -1.34 + 0.05j  # beyond the anchor in x: the goalie spot goes to the north post
    own = [-0.9 - 0.3j, -1.25 + 0.1j, 0.2 + 0.6j, 0.3 - 0.6j, -0.2 + 0j]
    out = decide("aikhomog", view(own, ball))
    assert chasers(out) == [1]
    f = force(own[0], own[1:], ball)
    assert abs(f) > 1.0
    heading, speed, kick = out[0]
    assert same_angle(heading, bearing(f)) and speed == 0.5 and not kick


def test_a_field_player_on_a_spot_or_under_a_weak_force_stands_facing_the_ball():
    ball = -0.5 + 0.6j
    a = ball - ANCHOR
    goalie = complex(ANCHOR.real, CONFIG.goal_half_width * a.imag / abs(a))
    own = [goalie + 0.01, -0.55 + 0.5j, STRIKERS[0] - 0.015j, STRIKERS[1] + 0.01, 0j]
    out = decide("aikhomog", view(own, ball))
    assert chasers(out) == [1]
    for i in (0, 2, 3):  # each holds a spot
        heading, speed, _ = out[i]
        assert speed == 0.0 and same_angle(heading, bearing(ball - own[i]), tol=1e-6)
    # player 4 where the teammates' and the walls' forces balance under 1.0 (every spot is held)
    grid = [complex(x, y) for x in np.linspace(-0.5, 0.8, 27) for y in np.linspace(-0.6, 0.1, 15)]
    weak = [z for z in grid if abs(force(z, own[:4], ball)) < 0.9 and abs(z - ball) > 0.4]
    assert weak
    own[4] = weak[0]
    heading, speed, _ = decide("aikhomog", view(own, ball))[4]
    assert speed == 0.0 and same_angle(heading, bearing(ball - own[4]), tol=1e-6)


def test_the_first_step_everyone_chases():
    own = [-1.2 + 0j, -0.5 + 0.25j, -0.15 + 0.5j, -0.5 - 0.25j, -0.15 - 0.5j]
    assert chasers(decide("aikhomog", view(own, 0j, time=0.0))) == [0, 1, 2, 3, 4]
    assert len(chasers(decide("aikhomog", view(own, 0j, time=0.05)))) < 5


def test_the_two_ends_play_the_same_scene_differently():
    # player 4 chases towards the goal past two opponents whose arcs the original lists in a
    # counter-clockwise order: at the west end the first arc is clear of the line, at the east
    # end (the same scene in the team's own frame is the mirror image in absolute terms) not
    own = list(SPREAD)
    me = own[4] = 0.4 + 0j
    opp = [me + 0.2 - 0.05j, me + 0.1 + 0.27j, -1.25 + 0.65j, -1.25 - 0.65j, -1.1 + 0.65j]
    ball = me + 0.5 + 0.0j
    west = decide("aikhomog", view(own, ball, opp=opp, can_kick={4}))[4]
    east = decide("aikhomog", view(own, ball, opp=opp, can_kick={4}, side=1, frame="own"))[4]
    assert west[2] and not east[2]  # west kicks along the line; east's free direction turned away


def test_robots_are_sensed_in_file_order_players_1_to_4_then_0():
    # the sensors list each team's robots in description-file order, players 1, 2, 3, 4, then 0
    # (docs/rules.md, What a robot senses), and the free direction's list depends on the order: two touching
    # opponents, 0 just south of me and 3 just north, block 99 degrees either side of each. Their
    # arcs overlap so that each covers both edges of the other, and merging the later-sensed arc
    # into the first hands the first all the later one's edges: the list holds player 0's arc,
    # -187 (i.e. 173) to 11 degrees, whose nearer edge to the straight line is 11 degrees.
    # Sensed in number order, player 3's arc, -6 to 192 degrees, would win and send me to -6.
    own = list(SPREAD)
    me = own[4] = 0.4 + 0j
    p0 = 0.125 * complex(math.cos(math.radians(-88)), math.sin(math.radians(-88)))
    p3 = 0.13 * complex(math.cos(math.radians(93)), math.sin(math.radians(93)))
    opp = [me + p0, FAR_OPPONENTS[1], FAR_OPPONENTS[2], me + p3, FAR_OPPONENTS[4]]
    ball = me + 0.25 + 0.02j
    for side in (0, 1):  # the mirror image at the east end merges the same way
        out = decide("aikhomog", view(own, ball, opp=opp, side=side, frame="own"))
        assert chasers(out) == [4]
        heading, speed, kick = out[4]
        assert same_angle(heading, math.radians(-88 + 99), tol=1e-6) and speed == 1.0 and not kick
