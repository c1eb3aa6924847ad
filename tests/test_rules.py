"""SoccerBots' rules on the default field, each worked from docs/rules.md, not from our code.

The numbers below come from that page: what its stall rule does (The stall rule) and every rule
with a number (One step to Restarts). Section names are the page's.
"""

import math

import numpy as np
import pytest
from fields import parked_field, run

from soccer_env import FieldConfig, play_match
from soccer_env.engines import make_field
from soccer_env.field import EAST, WEST, Ball, Commands, Field, Robots
from soccer_env.rules import RulesField, ball_update, robots_update

CFG = FieldConfig()
QUIET = CFG.replace(kick_noise=0.0, push_noise=0.0)
N = CFG.n_players


def open_field(config=QUIET, seed=0, stall_sum=1.0):
    """A field with the robots parked, and a stall average high enough that the ball is not put
    back while a test sets up (unless a test asks)."""
    f = parked_field(config, seed)
    f.place_ball((0.0, 0.3), stall_sum=stall_sum)
    return f


def one(robot, value, default=0.0, dtype=float):
    a = np.full(2 * N, default, dtype=dtype)
    a[robot] = value
    return a


def test_the_default_field_is_the_rule_engine_and_rigid_is_an_option():
    assert type(make_field(CFG)) is RulesField
    assert isinstance(make_field(CFG.replace(physics="rigid")), Field)
    assert type(make_field(CFG.replace(physics="rigid"))).__name__ == "RigidField"


# ------------------------------------------------------------------ the ball (docs/rules.md, The ball)
def test_a_kick_from_rest_rolls_1_2625_m_stops_after_100_steps_and_is_put_back_at_step_109():
    f = open_field(stall_sum=0.0)
    f.place_robot(0, (-0.76, 0.3), 0.0)
    f.place_ball((-0.7, 0.3))  # on the rim, straight ahead: on the kick spot
    assert f.kickable[0]
    events = run(f, 1, kick=one(0, True, False, bool))
    assert events[0].kicker == 0 and events[0].kicks == 1
    events += run(f, 98)
    assert np.hypot(*f.ball_vel) > 0  # still rolling after 99 steps
    events += run(f, 1)
    assert np.hypot(*f.ball_vel) == 0.0  # stopped after the 100th
    assert f.ball_pos[0] == pytest.approx(-0.7 + 1.2625, abs=1e-9)
    events += run(f, 9)
    resets = [k + 1 for k, e in enumerate(events) if e.ball_reset == "stalled"]
    assert resets == [109]
    np.testing.assert_array_equal(f.ball_pos, [0.0, 0.0])


def test_a_held_ball_from_a_015_goes_back_after_26_steps():
    """A ball pushed against the side wall by a robot bounces off the wall into the robot and
    back, its move dropped every step: d = 0, so the stall average decays from 0.15 to under 0.01
    in ln(0.01/0.15)/ln(0.9) = 25.7 steps, while the ball keeps its speed."""
    f = open_field()
    f.place_robot(0, (0.0, 0.68), math.pi / 2)
    f.place_ball((0.0, 0.75), stall_sum=0.15)
    events = run(f, 40, speed=one(0, 1.0))
    resets = [k + 1 for k, e in enumerate(events) if e.ball_reset == "stalled"]
    assert resets[0] == 26
    assert events[24].pusher is None and f.robot_pos[0, 1] == pytest.approx(0.695)


@pytest.mark.parametrize("speed, undone", [(0.5, True), (0.6, True), (0.7, False), (1.0, False)])
def test_a_first_push_slower_than_about_02_m_s_is_undone_at_the_centre(speed, undone):
    """At the start the stall average is 0: the ball's own next move after a push must be at
    least 1 cm, or it snaps back to the centre (docs/rules.md, The stall rule: about 0.2 m/s,
    2/3 of top speed).
    The average then keeps that move, so a second slow push gets the ball away (docs/env.md)."""
    f = open_field(stall_sum=0.0)
    f.place_ball((0.0, 0.0))
    f.place_robot(0, (-0.065, 0.0), 0.0)
    events = run(f, 2, speed=one(0, speed))
    assert events[0].pusher == 0 and events[0].ball_reset is None
    assert (events[1].ball_reset == "stalled") == undone


def test_a_ball_running_into_a_standing_robot_reflects_at_full_speed():
    f = open_field()
    f.place_robot(0, (0.3, 0.3), 0.0)
    f.place_ball((0.0, 0.3), (0.4, 0.0))
    events = run(f, 20)
    assert all(e.pusher is None for e in events)  # the ball is never within the robot's disc
    assert f.ball_vel[0] < 0 and f.ball_vel[1] == pytest.approx(0.0, abs=1e-12)
    assert np.hypot(*f.ball_vel) == pytest.approx(0.4 - 20 * CFG.ball_friction * CFG.dt, abs=1e-12)


def test_a_reflection_off_a_robot_is_specular_and_drops_the_steps_move():
    f = open_field()
    f.place_robot(0, (0.3, 0.3), 0.0)
    q = np.array([0.3, 0.3]) + 0.059 * np.array([-math.cos(0.5), math.sin(0.5)])  # one step away
    v = np.array([0.4, 0.0])
    f.place_ball(q - v * CFG.dt, v)
    start = f.ball_pos.copy()
    run(f, 1)
    np.testing.assert_allclose(f.ball_pos, start, atol=1e-15)  # the move was dropped
    n = np.array([math.cos(0.5), -math.sin(0.5)])  # from the proposed centre to the robot's
    expected = v - 2 * (v @ n) * n
    expected *= (0.4 - CFG.ball_friction * CFG.dt) / 0.4
    np.testing.assert_allclose(f.ball_vel, expected, atol=1e-12)


def test_walls_reflect_the_ball_from_its_old_position_elastically():
    f = open_field()
    f.place_ball((0.5, 0.73), (0.0, 0.4))  # its next centre would be within 0.02 of the wall
    run(f, 1)
    assert f.ball_pos[1] == pytest.approx(0.73 - 0.02, abs=1e-12)
    assert f.ball_vel[1] == pytest.approx(-(0.4 - 0.005), abs=1e-12)


@pytest.mark.parametrize(
    "y, scores", [(0.0, True), (0.249, True), (-0.24, True), (0.26, False), (-0.6, False)]
)
def test_the_whole_mouth_is_open_and_beside_it_the_end_wall_reflects(y, scores):
    f = open_field()
    f.place_ball((1.2, y), (0.5, 0.0))
    events = run(f, 20)
    goals = [e.goal for e in events if e.goal is not None]
    assert goals == ([WEST] if scores else [])
    if not scores:
        assert f.ball_vel[0] < 0
        assert f.ball_pos[0] < CFG.half_length - CFG.ball_radius


@pytest.mark.parametrize("slip, limit", [(False, -1.35), (True, -1.39)])
def test_the_west_end_walls_sign_slip_is_an_option(slip, limit):
    """SoccerBots' west wall test adds the ball's radius where it should subtract it (docs/rules.md,
    The ball's walls)."""
    f = open_field(QUIET.replace(west_end_slip=slip))
    f.place_ball((-1.2, 0.5), (-0.5, 0.0))
    deepest = 0.0
    for _ in range(20):
        run(f, 1)
        deepest = min(deepest, f.ball_pos[0])
    assert limit < deepest < limit + 0.026  # reflected from its old position, up to a step early
    assert f.ball_vel[0] > 0


def test_corners_reflect_the_balls_centre_off_a_circle_of_radius_1():
    f = open_field()
    cx, cy = CFG.corner_centre
    f.place_ball((1.2, 0.5), (0.3, 0.3))
    for _ in range(30):
        run(f, 1)
        assert math.hypot(f.ball_pos[0] - cx, f.ball_pos[1] - cy) > CFG.corner_radius
    assert f.ball_vel[0] < 0 or f.ball_vel[1] < 0


def test_friction_is_5_mm_s_a_step_and_keeps_the_direction():
    f = open_field()
    f.place_ball((0.0, 0.3), (0.3, 0.1))
    run(f, 10)
    speed = math.hypot(0.3, 0.1) - 10 * 0.005
    np.testing.assert_allclose(f.ball_vel, np.array([0.3, 0.1]) / math.hypot(0.3, 0.1) * speed, atol=1e-12)


# ------------------------------------------------------------------ pushes (docs/rules.md, Pushes)
def test_a_glancing_push_gives_the_pushers_full_speed_radially_from_its_intended_centre():
    f = open_field()
    f.place_robot(0, (0.0, 0.3), 0.0)
    bearing = math.radians(60)
    ball = np.array([0.0, 0.3]) + 0.065 * np.array([math.cos(bearing), math.sin(bearing)])
    f.place_ball(ball)
    events = run(f, 1, speed=one(0, 1.0))
    intended = np.array([0.015, 0.3])
    u = (ball - intended) / np.linalg.norm(ball - intended)
    assert events[0].pusher == 0
    np.testing.assert_allclose(f.ball_pos, intended + CFG.robot_radius * u, atol=1e-12)
    np.testing.assert_allclose(f.ball_vel, CFG.max_speed * u, atol=1e-12)  # not the normal component


def test_a_robot_whose_move_is_cancelled_still_pushes_from_its_intended_centre():
    f = open_field()
    f.place_robot(0, (0.0, 0.3), 0.0)
    f.place_robot(1, (0.125, 0.3), math.pi)  # 0.125 apart: a move of 0.015 would overlap
    f.place_ball((0.06, 0.27))
    run(f, 1, speed=one(0, 1.0))
    np.testing.assert_allclose(f.robot_pos[0], [0.0, 0.3])  # the whole move cancelled
    intended = np.array([0.015, 0.3])
    assert np.linalg.norm(f.ball_pos - intended) == pytest.approx(CFG.robot_radius, abs=1e-12)
    assert np.hypot(*f.ball_vel) == pytest.approx(CFG.max_speed, abs=1e-12)


def test_a_standing_robot_stops_a_ball_that_was_pushed_into_it():
    f = open_field()
    f.place_robot(0, (0.0, 0.3), 0.0)
    f.place_ball((0.03, 0.3), (0.3, 0.0))  # inside its disc
    run(f, 1)
    assert np.hypot(*f.ball_vel) == 0.0
    assert np.linalg.norm(f.ball_pos - [0.0, 0.3]) == pytest.approx(CFG.robot_radius, abs=1e-12)


def test_a_push_never_scores_the_balls_own_next_move_does():
    f = open_field()
    f.place_robot(0, (1.29, 0.0), 0.0)
    f.place_ball((1.36, 0.0))
    first = run(f, 1, speed=one(0, 1.0))[0]
    assert first.pusher == 0 and first.goal is None
    assert f.ball_pos[0] == pytest.approx(1.305 + CFG.robot_radius) and f.ball_pos[0] <= CFG.half_length
    second = run(f, 1)[0]
    assert second.goal == WEST


def test_push_and_kick_noise_turn_counter_clockwise_by_up_to_01_rad():
    angles = []
    for seed in range(40):
        f = open_field(CFG, seed=seed)
        f.place_robot(0, (0.0, 0.3), 0.0)
        f.place_ball((0.07, 0.3))
        run(f, 1, speed=one(0, 1.0))
        angles.append(math.atan2(f.ball_vel[1], f.ball_vel[0]))
    angles = np.array(angles)
    assert angles.min() >= 0.0 and angles.max() < 0.1
    assert 0.03 < angles.mean() < 0.07 and angles.std() > 0.02


def test_dribbling_keeps_the_ball_in_front_at_the_robots_speed():
    f = open_field()
    f.place_robot(0, (-0.5, 0.3), 0.0)
    f.place_ball((-0.44, 0.3))
    run(f, 60, speed=one(0, 1.0))
    gap = f.ball_pos[0] - f.robot_pos[0, 0]
    assert CFG.robot_radius - 1e-9 <= gap < CFG.robot_radius + 0.02
    assert f.robot_pos[0, 0] == pytest.approx(-0.5 + 60 * 0.015, abs=1e-9)


# ------------------------------------------------------------------ the kick (docs/rules.md, The kick)
@pytest.mark.parametrize(
    "degrees, kickable",
    [(0.0, True), (19.0, True), (-19.0, True), (19.4, False), (-19.4, False), (45.0, False)],
)
def test_can_kick_holds_for_a_ball_on_the_rim_within_1919_degrees_of_the_heading(degrees, kickable):
    f = open_field()
    f.place_robot(0, (0.0, 0.3), 0.3)
    a = 0.3 + math.radians(degrees)
    f.place_ball((CFG.robot_radius * math.cos(a), 0.3 + CFG.robot_radius * math.sin(a)))
    assert bool(f.kickable[0]) == kickable


def test_a_kick_uses_the_heading_before_the_steps_turn():
    f = open_field()
    f.place_robot(0, (0.0, 0.3), 0.0)
    f.place_ball((0.06, 0.3))
    run(f, 1, heading=one(0, 1.0, 0.0), kick=one(0, True, False, bool))
    assert f.heading[0] == pytest.approx(2 * math.pi * CFG.dt)  # it turned after kicking
    v = f.ball_vel / np.hypot(*f.ball_vel)
    np.testing.assert_allclose(v, [1.0, 0.0], atol=1e-12)
    assert np.hypot(*f.ball_vel) == pytest.approx(0.5 - 0.005)


def test_after_a_kick_the_kicker_cannot_catch_the_ball():
    f = open_field()
    f.place_robot(0, (0.0, 0.3), 0.0)
    f.place_ball((0.06, 0.3))
    events = run(f, 1, speed=one(0, 1.0), kick=one(0, True, False, bool))
    events += run(f, 5, speed=one(0, 1.0))
    assert all(e.pusher is None for e in events)


@pytest.mark.parametrize("order, winners", [("west_first", [7, 7]), ("alternate", [7, 2])])
def test_contested_kicks_go_to_the_team_updated_last(order, winners):
    """SoccerBots updates the west team, then the east: east wins a contested kick (docs/rules.md,
    Quirks of the original); with the alternate order the west team is updated last on odd steps."""
    f = open_field(QUIET.replace(update_order=order))
    kick = np.zeros(2 * N, bool)
    kick[[2, 7]] = True
    for winner in winners:
        f.place_robot(2, (-0.06, 0.3), 0.0)
        f.place_robot(7, (0.06, 0.3), math.pi)
        f.place_ball((0.0, 0.3))
        e = run(f, 1, kick=kick)[0]
        assert e.kicks == 2 and e.kicker == winner


# ------------------------------------------------------------------ robots (docs/rules.md, Robots)
def test_a_robot_turns_at_most_0314_rad_a_step_and_a_half_turn_takes_10_steps():
    f = open_field()
    f.place_robot(0, (0.0, 0.3), 0.0)
    heading = one(0, math.pi - 1e-9)
    run(f, 1, heading=heading)
    assert f.heading[0] == pytest.approx(2 * math.pi * CFG.dt)
    run(f, 9, heading=heading)
    assert abs(f.heading[0]) == pytest.approx(math.pi, abs=1e-6)


@pytest.mark.parametrize(
    "start, command, direction",
    [(0.0, math.pi, 1), (math.pi, 0.0, -1), (0.5, 0.5 + math.pi, 1), (0.5 + math.pi, 0.5, -1)],
)
def test_a_half_turn_goes_the_way_soccerbots_turns_it(start, command, direction):
    """SoccerBots takes both angles into [0, 2pi) and turns by their difference unless it is more
    than pi either way: a turn of exactly +pi is counter-clockwise, -pi clockwise (docs/rules.md, Turning)."""
    f = open_field()
    f.place_robot(0, (0.0, 0.3), start)
    run(f, 1, heading=one(0, command))
    turned = (f.heading[0] - start + math.pi) % (2 * math.pi) - math.pi
    assert turned == pytest.approx(direction * 2 * math.pi * CFG.dt)


def test_a_robot_moves_15_mm_a_step_along_its_new_heading():
    f = open_field()
    f.place_robot(0, (0.0, 0.3), 0.0)
    run(f, 1, heading=one(0, 1.0), speed=one(0, 1.0))
    a = 2 * math.pi * CFG.dt  # the heading after this step's turn, at most 0.314 rad
    np.testing.assert_allclose(f.robot_pos[0], [0.015 * math.cos(a), 0.3 + 0.015 * math.sin(a)], atol=1e-12)


def test_a_wall_drops_the_offending_axis_of_the_move_and_the_robot_slides():
    f = open_field()
    f.place_robot(0, (0.0, 0.70), math.radians(45))
    run(f, 1, speed=one(0, 1.0))
    step = 0.015 / math.sqrt(2)
    np.testing.assert_allclose(f.robot_pos[0], [step, 0.70], atol=1e-12)  # y dropped, x kept


def test_robots_never_enter_a_goal():
    f = open_field()
    f.place_robot(0, (1.2, 0.0), 0.0)
    run(f, 30, speed=one(0, 1.0))
    assert f.robot_pos[0, 0] <= 1.31 + 1e-12
    assert f.robot_pos[0, 0] > 1.31 - 0.015


def test_a_move_into_another_robot_is_cancelled_whole_and_the_robots_stay_apart():
    f = open_field()
    f.place_robot(0, (0.0, 0.3), 0.0)
    f.place_robot(1, (0.13, 0.32), 0.0)
    run(f, 1, speed=one(0, 1.0))
    np.testing.assert_allclose(f.robot_pos[0], [0.0, 0.3])  # no slide
    run(f, 10, heading=one(0, -math.pi / 2), speed=one(0, 1.0))  # turned away, it can move again
    assert f.robot_pos[0, 1] < 0.3 - 0.05


def test_robots_never_overlap_never_enter_a_corner_and_never_pass_x_131_in_random_play():
    f = make_field(CFG)
    f.reset(np.random.default_rng(5))
    rng = np.random.default_rng(6)
    corners = CFG.corner_centres
    heading = rng.uniform(-math.pi, math.pi, 2 * N)
    for t in range(3000):
        if t % 20 == 0:  # hold each command a second, so robots reach walls, corners and each other
            heading = np.where(
                rng.random(2 * N) < 0.3,
                np.arctan2(*(f.ball_pos - f.robot_pos).T[::-1]),
                rng.uniform(-math.pi, math.pi, 2 * N),
            )
        f.step(heading, np.ones(2 * N), rng.random(2 * N) < 0.5)
        d = np.linalg.norm(f.robot_pos[:, None] - f.robot_pos[None], axis=-1) + np.eye(2 * N)
        assert d.min() >= 2 * CFG.robot_radius - 1e-12
        assert np.abs(f.robot_pos[:, 0]).max() <= 1.31 + 1e-12
        assert np.abs(f.robot_pos[:, 1]).max() <= 0.7025 + 1e-12
        assert (np.linalg.norm(f.robot_pos[:, None] - corners[None], axis=-1) >= 1.06 - 1e-12).all()
        assert abs(f.ball_pos[0]) <= 1.37 + 0.025 and abs(f.ball_pos[1]) <= 0.7625


# ------------------------------------------------------------------ restarts
# (docs/rules.md, Kick-off spots, Restarts)
def test_the_first_kick_off_is_the_west_teams_and_robots_face_the_goal_they_attack():
    f = make_field(CFG)
    f.reset(np.random.default_rng(0))
    np.testing.assert_allclose(f.robot_pos[:N], CFG.kickoff_spots)
    np.testing.assert_allclose(f.robot_pos[N:], np.array(CFG.receive_spots) * [-1, 1])
    west = np.array([0, 0, -0.3178, 0, 0.3178])
    # east = pi - west (docs/rules.md, Kick-off spots)
    east = np.pi - np.array([0, -0.1329, -0.3178, 0.1329, 0.3178])
    np.testing.assert_allclose(np.cos(f.heading), np.cos(np.concatenate([west, east])), atol=1e-4)
    np.testing.assert_allclose(np.sin(f.heading), np.sin(np.concatenate([west, east])), atol=1e-4)
    np.testing.assert_array_equal(f.ball_pos, [0.0, 0.0])
    assert f.stall_sum == 0.0 and f.clock_steps == 0


def test_after_a_goal_the_conceding_team_kicks_off_and_the_stall_average_jumps():
    f = open_field()
    f.place_ball((-1.2, 0.0), (-0.5, 0.0), stall_sum=0.0)  # into the west goal: east scores
    events = []
    while not events or events[-1].goal is None:
        events += run(f, 1)
    assert events[-1].goal == EAST and len(events) == 8
    assert f.score.tolist() == [0, 1]
    np.testing.assert_allclose(f.robot_pos[:N], CFG.kickoff_spots, atol=1e-9)  # west kicks off
    np.testing.assert_allclose(f.robot_pos[N:], np.array(CFG.receive_spots) * [-1, 1], atol=1e-9)
    np.testing.assert_array_equal(f.ball_pos, [0.0, 0.0])
    # the goal's teleport counts (docs/rules.md, After a goal): slow pushes are fine a while
    assert 1.37 < f.stall_sum < 1.6


def test_the_shot_clock_expires_on_the_1201st_ball_update_unless_a_stall_reset_restarts_it():
    f = open_field(QUIET.replace(ball_friction=0.0))
    f.place_ball((0.3, 0.0), (0.0, 0.3))  # bounces between the side walls, never stalls
    events = run(f, 1300)
    resets = [k + 1 for k, e in enumerate(events) if e.ball_reset == "shot_clock"]
    assert resets == [1201]
    np.testing.assert_array_equal(f.ball_pos, [0.0, 0.0])
    g = open_field(stall_sum=0.0)
    g.place_ball((0.0, 0.0))  # a ball at rest at the centre is stall-reset every step
    events = run(g, 1300)
    assert not any(e.ball_reset for e in events) and g.clock_steps == 0


def test_the_stall_average_counts_the_balls_own_movement_not_pushes():
    f = open_field()
    f.place_robot(0, (-0.5, 0.3), 0.0)
    f.place_ball((-0.44, 0.3), stall_sum=0.0)
    run(f, 1, speed=one(0, 1.0))  # the push moved the ball 15 mm, its own (zero) move counts 0
    assert f.stall_sum == 0.0


def test_a_game_is_12001_steps():
    assert CFG.max_cycles == 12_001
    r = play_match("idle", "idle", seed=0)
    assert r.steps == 12_001


# ------------------------------------------------------------------ the compiled kernels
def test_the_compiled_kernels_do_what_their_python_source_says():
    """numba compiles ``ball_update`` and ``robots_update``; their own Python source, run by the
    interpreter, is the readable reference they must agree with on random states."""
    rng = np.random.default_rng(11)
    f = make_field(CFG)
    for _ in range(300):
        k = CFG.replace(west_end_slip=bool(rng.random() < 0.5)).constants
        pos = rng.uniform([-1.31, -0.70], [1.31, 0.70], (2 * N, 2))
        ball = pos[rng.integers(2 * N)] + rng.normal(0, 0.05, 2)
        vel = rng.normal(0, 0.3, 2)
        present = rng.random(2 * N) < 0.9
        heading = rng.uniform(-math.pi, math.pi, 2 * N)
        active = rng.random(2 * N) < 0.9
        commands = Commands(rng.uniform(-math.pi, math.pi, 2 * N), rng.random(2 * N))
        noise = rng.random(2 * N)
        states = [
            (
                Robots(pos.copy(), heading.copy(), np.zeros(2 * N), active, present),
                Ball(ball.copy(), vel.copy()),
            )
            for _ in range(2)
        ]
        goals = [fn(b, r, f.order(), k) for fn, (r, b) in zip((ball_update, ball_update.py_func), states)]
        assert goals[0] == goals[1]
        pushers = [
            fn(f.order(), r, commands, b, noise, k)
            for fn, (r, b) in zip((robots_update, robots_update.py_func), states)
        ]
        assert pushers[0] == pushers[1]
        for a, b in zip(states[0][0] + states[0][1], states[1][0] + states[1][1]):
            np.testing.assert_allclose(a, b, atol=1e-14)


@pytest.mark.parametrize("config", [CFG, QUIET], ids=["noise", "quiet"])
def test_two_robots_nose_to_nose_over_the_centre_spot_hold_the_ball_there_for_good(config):
    """docs/rules.md's cancelled move, pushes, obstacles in the ball's way, shot clock and stall rule
    together: robots pressing at full speed at each other over a stalled ball cancel their moves
    (The cancelled move) but push from their intended centres (Pushes), the east one last; the
    ball's own move runs into the west robot and is dropped (Obstacles in the ball's way), so the
    stall average stays under 0.01 and the ball goes back to the spot at every step, which restarts
    the shot clock (The shot clock): a deadlock that lasts as long as the robots keep pressing."""
    f = open_field(config, stall_sum=0.0)
    f.place_robot(0, (-0.0605, 0.0), 0.0)
    f.place_robot(N, (0.0605, 0.002), math.pi)
    f.place_ball((0.0, 0.0))
    heading, speed = f.heading.copy(), one(0, 1.0) + one(N, 1.0)
    events = run(f, 1500, heading=heading, speed=speed)
    np.testing.assert_allclose(f.robot_pos[[0, N]], [[-0.0605, 0.0], [0.0605, 0.002]])
    assert all(e.ball_reset == "stalled" for e in events[1:])
    assert f.clock_steps <= 1 and f.stall_sum < CFG.stall_threshold
    assert np.linalg.norm(f.ball_pos - [0.0605 - 0.015, 0.002]) == pytest.approx(CFG.robot_radius)
