"""The team skills against hand-worked geometry (own frame: the opponents' goal at +x)."""

import math

import numpy as np
import pytest

from soccer_env.config import FieldConfig
from soccer_env.teams import skills as S

C = FieldConfig()
R = C.robot_radius
GOAL = complex(C.half_length, 0.0)
MOUTH = (C.half_length, C.goal_half_width)
GAP = C.max_speed * C.dt  # a step's travel: how near a robot must be to slide along it


def test_points_and_coordinates_round_trip():
    xy = np.array([[0.1, -0.2], [0.3, 0.4]])
    assert S.points(xy).tolist() == [0.1 - 0.2j, 0.3 + 0.4j]
    assert np.array_equal(S.coordinates(S.points(xy)), xy)


def test_kick_spot_lies_behind_the_ball_on_the_line_from_the_aim():
    assert S.kick_spot(0.2 + 0j, GOAL, 0.06) == pytest.approx(0.14 + 0j)
    aim = complex(0.2, 0.1 + 1.0)  # aiming straight up: the spot is straight below
    assert S.kick_spot(0.2 + 0.1j, aim, 0.05) == pytest.approx(0.2 + 0.05j)


def test_behind_the_ball_x_test():
    ball = 0j
    assert S.behind_ball_in_x(-0.05 + 0.3j, ball, R / 2)  # 5 cm behind in x, wherever in y
    assert not S.behind_ball_in_x(-0.02 + 0j, ball, R / 2)  # less than R/2


def test_curl_behind_goes_straight_from_behind_and_round_from_in_front():
    ball = 0j
    assert S.curl_behind(-0.3 + 0j, ball, GOAL, 0.04, 0.1, math.pi / 2) == pytest.approx(-0.04)
    # just in front of the ball, a touch to the left: circle round the left, a quarter turn on
    left = S.curl_behind(0.3 + 0.01j, ball, GOAL, 0.04, 0.1, math.pi / 2)
    assert left.imag == pytest.approx(0.1, abs=0.005) and abs(left.real) < 0.005
    right = S.curl_behind(0.3 - 0.01j, ball, GOAL, 0.04, 0.1, math.pi / 2)
    assert right.imag == pytest.approx(-0.1, abs=0.005)
    # a 60-degree swing from 90 degrees off: 30 degrees off behind, on the circle
    p = S.curl_behind(0.3j, ball, GOAL, 0.04, 0.1, math.radians(60))
    assert p == pytest.approx(0.1 * complex(-math.cos(math.radians(30)), math.sin(math.radians(30))))


def test_goalie_spot_follows_the_ball_bearing_across_the_mouth():
    spot = S.goalie_spot(complex(0.3 - C.half_length, 0.3), *MOUTH, R)  # 45 degrees up from the goal
    assert spot == pytest.approx(complex(R - C.half_length, C.goal_half_width * math.sqrt(0.5)))
    assert S.goalie_spot(0j, *MOUTH, R).imag == pytest.approx(0.0)
    beside = S.goalie_spot(complex(-C.half_length, -0.5), *MOUTH, R)  # level with the goal line
    assert beside.imag == pytest.approx(-C.goal_half_width)


def _free(robots, reach=0.3):
    out = S.free_direction(np.array([0j]), 1 + 0j, np.array(robots), R, C.touching, R + C.kick_zone, reach)
    return math.degrees(out[0])


def test_free_direction_is_straight_when_nothing_blocks():
    assert _free([0j]) == pytest.approx(0.0)  # the player itself does not block
    assert _free([0.5 + 0j]) == pytest.approx(0.0)  # beyond reach
    assert _free([-0.2 + 0j]) == pytest.approx(0.0)  # behind, not touching


def test_free_direction_passes_the_edge_of_a_blocking_robot():
    half = math.degrees(math.asin(C.touching / 0.2))  # 17.5 degrees: the ball is a point to robots
    assert abs(_free([0.2 + 0j])) == pytest.approx(half)
    # a second robot covering the left edge: the free direction is the right one
    second = 0.2 * complex(math.cos(math.radians(30)), math.sin(math.radians(30)))
    assert _free([0.2 + 0j, second]) == pytest.approx(-half)


def _at(degrees, d=0.2):
    return d * complex(math.cos(math.radians(degrees)), math.sin(math.radians(degrees)))


def test_free_direction_counts_touching_robots_even_behind():
    half = math.degrees(math.asin(C.touching / 0.2))
    ahead = [_at(a) for a in (0, 30, 60, -30, -60, -85)]  # blocked from -85 - half to 60 + half
    assert _free(ahead) == pytest.approx(60 + half)
    assert _free(ahead + [_at(100, 0.25)]) == pytest.approx(60 + half)  # behind, not touching
    touching = _at(100, 2 * R)  # behind but touching: covers 100 +- 30 degrees
    assert _free(ahead + [touching]) == pytest.approx(-85 - half)


def test_steer_clear_turns_to_the_tangent_of_the_robot_in_the_way():
    robot = np.array([0.2 + 0.05j])
    turned = S.steer_clear(np.array([0j]), np.array([0.0]), robot, R, 0.3, np.array([np.inf]))[0]
    d = abs(robot[0])
    assert turned == pytest.approx(math.atan2(0.05, 0.2) - math.asin(2 * R / d))
    short = S.steer_clear(np.array([0j]), np.array([0.0]), robot, R, 0.3, np.array([0.1]))[0]
    assert short == 0.0  # the target is nearer than the robot: keep going
    aside = S.steer_clear(
        np.array([0j]), np.array([0.0]), np.array([0.2 + 0.2j]), R, 0.3, np.array([np.inf])
    )[0]
    assert aside == 0.0  # clear of the path already


def test_slide_takes_out_the_part_of_a_heading_into_a_touching_robot():
    pos = np.array([0j, 1 + 0j])
    touching = complex(0.0, 2 * R + 0.005)  # just above the first player, within a step's travel
    robots = np.concatenate([pos, [touching]])
    out = S.slide(pos, np.array([math.pi / 4, math.pi / 4]), robots, R, GAP)
    assert out[0] == pytest.approx(0.0)  # up-and-right becomes right, along the robot
    assert out[1] == pytest.approx(math.pi / 4)  # nothing near the second player
    away = S.slide(pos[:1], np.array([-math.pi / 2]), robots, R, GAP)  # away from it: unchanged
    assert away[0] == pytest.approx(-math.pi / 2)
    far = S.slide(pos[:1], np.array([math.pi / 2]), np.array([0j, complex(0, 2 * R + 0.05)]), R, GAP)
    assert far[0] == pytest.approx(math.pi / 2)  # beyond a step's travel it does not count


def test_rim_vectors_reach_the_near_rims_in_the_sensing_order():
    robots = np.array([0j, 1 + 0j, 2j, -3 + 0j])
    out = np.full(4, np.nan + 0j)
    assert S.rim_vectors(0j, robots, np.array([1, 2, 3, 0]), 0, R, out) == 3  # myself skipped
    assert out[:3] == pytest.approx([1 - R, (2 - R) * 1j, R - 3])
    assert np.isnan(out[3])  # nothing written past the count
    assert S.rim_vectors(1j, robots, np.array([3, 1]), -1, R, out) == 2  # none skipped
    assert out[:2] == pytest.approx([(-3 - 1j) * (1 - R / math.sqrt(10)), (1 - 1j) * (1 - R / math.sqrt(2))])


def test_back_away_from_the_nearest_robot_too_close():
    crowded, away = S.back_away(
        np.array([0j, 1 + 0j]), np.array([0j, 0.1 + 0j, 1 + 0j]), R, np.full(3, 1.4 * R)
    )
    assert crowded.tolist() == [True, False]
    assert away[0] == pytest.approx(math.pi)


def test_inverse_square_and_wall_forces():
    pos = np.array([0j])
    push = S.inverse_square(pos, np.array([1 + 0j]), np.ones((1, 1)), 0.0)[0]
    assert push == pytest.approx(-1 + 0j)
    rim = S.inverse_square(pos, np.array([1 + 0j]), np.full((1, 1), -2.0), 0.5)[0]
    assert rim == pytest.approx(8 + 0j)  # attraction 2 / 0.5^2 towards the source
    assert S.wall_forces(pos, C.half_length, C.half_width, 1.0)[0] == pytest.approx(0j)  # balanced
    x = C.half_length - 0.1
    expected = 1 / (x + C.half_length) ** 2 - 1 / 0.1**2
    assert S.wall_forces(np.array([complex(x, 0)]), C.half_length, C.half_width, 1.0)[0] == pytest.approx(
        expected
    )


def test_attraction_lengths():
    assert S.attraction(0j, 1 + 0j, 0.0, 0.5) == pytest.approx(1 + 0j)
    assert S.attraction(0j, 0.25 + 0j, 0.0, 0.5) == pytest.approx(0.5 + 0j)
    assert S.attraction(0j, 0.1j, 0.2, 0.3) == 0j  # inside the dead zone


def test_approach_goes_through_the_ball_from_behind_and_beside_it_from_in_front():
    way = S.approach(np.array([-0.3 + 0j, 0.3 + 0.01j]), 0j, GOAL, R)
    assert way[0] == pytest.approx(0j)  # behind: straight through the ball
    assert way[1] == pytest.approx(complex(-R, 2.5 * R))  # in front: beside the ball, on its side
