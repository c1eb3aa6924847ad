"""The rigid-body physics, ``FieldConfig(physics="rigid")``: SoccerBots' numbers in real pymunk,
and its invariants."""

import math

import numpy as np
import pytest
from fields import parked_field, run

from soccer_env import FieldConfig
from soccer_env.engines import make_field
from soccer_env.field import EAST, WEST
from soccer_env.rigid import outline, penetration

CFG = FieldConfig(physics="rigid")
N = CFG.n_players


def open_field(config=CFG, seed=0):
    return parked_field(config, seed)


def test_kick_rolls_1_25_m_and_stops_after_5_s():
    f = open_field(CFG.replace(kick_noise=0.0))
    f.place_robot(0, (-0.8, 0.0), 0.0)
    f.place_ball((-0.8 + CFG.robot_radius + 0.01, 0.0))
    kick = np.zeros(2 * N, bool)
    kick[0] = True
    start = f.ball_pos[0]
    events = run(f, 1, kick=kick)
    assert events[0].kicker == 0
    assert math.hypot(*f.ball_vel) == pytest.approx(CFG.kick_speed, rel=0.02)
    f.place_robot(0, (-1.2, 0.4), 0.0)  # out of the ball's way
    steps = 1
    while np.any(f.ball_vel != 0) and steps < 400:
        run(f, 1)
        steps += 1
    assert f.ball_pos[0] - start == pytest.approx(1.25, rel=0.10)
    assert steps * CFG.dt == pytest.approx(5.0, rel=0.10)
    assert abs(f.ball_pos[1]) < 1e-9  # no noise configured, so dead straight


def test_robot_covers_1_m_in_3_33_s_at_full_speed():
    f = open_field()
    f.place_robot(3, (-0.6, 0.3), 0.0)
    speed = np.zeros(2 * N)
    speed[3] = 1.0
    run(f, round(1.0 / CFG.max_speed / CFG.dt), speed=speed)
    assert f.robot_pos[3, 0] - (-0.6) == pytest.approx(1.0, rel=0.05)


def test_half_turn_takes_at_least_half_a_second():
    f = open_field()
    heading = f.heading.copy()
    heading[2] = math.pi - 1e-9
    steps = 0
    while abs(f.heading[2]) < math.pi - 1e-6:
        run(f, 1, heading=heading)
        steps += 1
    assert steps * CFG.dt >= 0.5 - 1e-9
    assert steps * CFG.dt == pytest.approx(0.5, abs=CFG.dt)


def test_robot_moves_only_along_its_heading():
    f = open_field()
    f.place_robot(4, (0.0, 0.2), math.radians(30))
    speed = np.zeros(2 * N)
    speed[4] = 1.0
    run(f, 10, speed=speed)
    d = f.robot_pos[4] - np.array([0.0, 0.2])
    assert math.degrees(math.atan2(d[1], d[0])) == pytest.approx(30, abs=0.5)


@pytest.mark.parametrize("y, scores", [(0.1, True), (-0.2, True), (0.35, False), (-0.6, False)])
def test_goal_counts_only_inside_the_mouth(y, scores):
    f = open_field(CFG.replace(kick_noise=0.0))
    f.place_ball((1.1, y), (0.5, 0.0))
    events = run(f, 30)
    goals = [e.goal for e in events if e.goal is not None]
    assert goals == ([WEST] if scores else [])
    if not scores:
        assert f.ball_vel[0] < 0  # bounced back off the end wall, elastically
        assert abs(f.ball_vel[0]) == pytest.approx(0.5 - CFG.ball_friction * f.cycle * CFG.dt, abs=0.02)


def test_kick_off_after_a_goal_the_conceding_team_kicking_off():
    f = open_field()
    f.place_ball((-1.2, 0.0), (-0.5, 0.0))  # into the west goal: east scores, west kicks off
    events = run(f, 20)
    assert [e.goal for e in events if e.goal is not None] == [EAST]
    assert f.score.tolist() == [0, 1]
    west = f.robot_pos[:N]
    east = f.robot_pos[N:]
    np.testing.assert_allclose(west, np.array(CFG.kickoff_spots), atol=1e-9)
    np.testing.assert_allclose(east, np.array(CFG.receive_spots) * [-1, 1], atol=1e-9)
    goal_x = np.repeat([CFG.half_length, -CFG.half_length], N)  # facing the goal each attacks
    aim = np.arctan2(-f.robot_pos[:, 1], goal_x - f.robot_pos[:, 0])
    np.testing.assert_allclose(np.cos(f.heading - aim), 1.0)
    np.testing.assert_allclose(f.ball_pos, [0.0, 0.0])


def test_shot_clock_puts_the_ball_back_at_the_centre():
    cfg = CFG.replace(shot_clock=2.0, ball_friction=0.0)
    f = open_field(cfg)
    f.place_ball((0.3, 0.0), (0.0, 0.2))  # bounces between the side walls forever
    events = run(f, 60)
    resets = [i for i, e in enumerate(events) if e.ball_reset == "shot_clock"]
    # SoccerBots: the ball goes back in the first update after more than shot_clock seconds of them
    assert resets and resets[0] + 1 == round(cfg.shot_clock / cfg.dt) + 1
    assert all(e.goal is None for e in events)


def test_stalled_ball_is_put_back_at_the_centre():
    f = open_field()
    f.place_ball((0.6, 0.3), stall_sum=0.1)  # as if it had just rolled 1 cm a step
    events = run(f, 40)
    stalled = [i for i, e in enumerate(events) if e.ball_reset == "stalled"]
    # a still ball adds nothing, so the average decays until it is under the threshold
    decays = math.ceil(math.log(CFG.stall_threshold / 0.1) / math.log(CFG.stall_decay))
    assert stalled == [decays - 1]
    np.testing.assert_allclose(f.ball_pos, [0.0, 0.0])


def test_a_moving_robot_pushes_the_ball_no_faster_than_itself():
    f = open_field()
    f.place_robot(1, (-0.5, 0.0), 0.0)
    f.place_ball((-0.5 + CFG.robot_radius + CFG.ball_radius + 0.01, 0.0))
    speed = np.zeros(2 * N)
    speed[1] = 1.0
    peak = 0.0
    for _ in range(40):
        run(f, 1, speed=speed)
        peak = max(peak, math.hypot(*f.ball_vel))
    assert f.ball_pos[0] > 0.0  # it was pushed along
    assert peak <= CFG.max_speed * 1.02


def test_a_standing_robot_stops_the_ball_dead():
    f = open_field(CFG.replace(kick_noise=0.0))
    f.place_robot(2, (0.5, 0.0), math.pi)
    f.place_ball((0.0, 0.0), (0.4, 0.0))
    run(f, 40)
    assert abs(f.ball_vel[0]) < 0.02
    assert f.ball_pos[0] < 0.5


def test_corner_arcs_keep_the_ball_out_of_the_corner():
    f = open_field(CFG.replace(ball_friction=0.0))
    f.place_ball((1.0, 0.4), (0.3, 0.3))  # straight at the north-east corner
    for _ in range(60):
        run(f, 1)
        cx, cy = CFG.corner_centre
        assert (
            math.hypot(f.ball_pos[0] - cx, f.ball_pos[1] - cy) >= CFG.corner_radius + CFG.ball_radius - 0.003
        )


@pytest.mark.parametrize("seed", range(4))
def test_invariants_over_random_play(seed):
    """25,000 random-action steps per seed (100,000 in all): no NaN, the ball stays on the field
    except into a goal, robots never overlap by more than 5 mm."""
    c = CFG
    f = make_field(c)
    rng = np.random.default_rng(seed)
    f.reset(np.random.default_rng(100 + seed))
    i, j = np.triu_indices(2 * N, 1)
    heading = rng.uniform(-np.pi, np.pi, 2 * N)
    speed = rng.uniform(0, 1, 2 * N)
    worst = 0.0
    for step in range(25_000):
        if step % 20 == 0:  # hold a command for a second, so robots really drive into things
            heading = rng.uniform(-np.pi, np.pi, 2 * N)
            speed = rng.uniform(0, 1, 2 * N)
        if step % 250 == 0:  # and fire the ball about, into walls, corners and goal mouths
            angle = rng.uniform(-np.pi, np.pi)
            f.place_ball(
                rng.uniform([-1.0, -0.5], [1.0, 0.5]), 0.5 * np.array([np.cos(angle), np.sin(angle)])
            )
        f.step(heading, speed, rng.uniform(size=2 * N) < 0.3)
        assert np.all(np.isfinite(f.robot_pos)) and np.all(np.isfinite(f.ball_pos))
        x, y = f.ball_pos
        in_goal = abs(y) < c.goal_half_width and abs(x) <= c.half_length + c.goal_depth
        assert (abs(x) <= c.half_length + 1e-3 and abs(y) <= c.half_width + 1e-3) or in_goal
        d = np.hypot(*(f.robot_pos[i] - f.robot_pos[j]).T)
        worst = max(worst, 2 * c.robot_radius - d.min())
    assert worst <= 0.005
    assert f.score.sum() > 0  # goals (and so kick-offs) were exercised


def test_a_ball_squeezed_into_a_corner_never_outruns_its_pusher():
    """pymunk alone shot a ball squeezed between a robot and the corner out at 1.07 m/s."""
    f = open_field()
    f.place_ball((1.30, 0.60))
    f.place_robot(3, (1.21, 0.55), math.atan2(0.05, 0.09))
    heading, speed = f.heading.copy(), np.zeros(2 * N)
    speed[3] = 1.0
    top = 0.0
    for _ in range(40):
        heading[3] = math.atan2(0.70 - f.robot_pos[3, 1], 1.40 - f.robot_pos[3, 0])
        run(f, 1, heading=heading, speed=speed)
        top = max(top, math.hypot(*f.ball_vel))
    assert top <= CFG.max_speed + 1e-9


def test_a_kick_uses_the_heading_the_robot_sensed_with():
    """A robot told to turn and kick in one step kicks along the heading it had when it saw it
    could kick, so a team never loses a kick it was told it had."""
    f = open_field(CFG.replace(kick_noise=0.0))
    f.place_robot(0, (-0.5, 0.0), 0.0)
    f.place_ball((-0.5 + CFG.robot_radius + 0.01, 0.0))
    heading, kick = f.heading.copy(), np.zeros(2 * N, bool)
    heading[0], kick[0] = 1.0, True  # turn a full slew's worth left while kicking
    events = run(f, 1, heading=heading, kick=kick)
    assert events[0].kicker == 0
    assert math.atan2(f.ball_vel[1], f.ball_vel[0]) == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize("remove", [False, True])
def test_a_failed_robot_stands_as_an_obstacle_or_leaves_the_field(remove):
    f = open_field(CFG.replace(kick_noise=0.0))
    f.place_robot(2, (0.5, 0.0), math.pi)
    f.disable(2, remove=remove)
    f.place_ball((0.0, 0.0), (0.4, 0.0))
    run(f, 40, speed=np.ones(2 * N))  # a disabled robot ignores its commands
    assert not f.active[2] and f.removed[2] == remove
    if remove:
        assert f.ball_pos[0] > 0.6  # rolled through where it stood
        assert f.robot_pos[2, 1] < -CFG.half_width  # on the bench, outside the field
    else:
        assert f.ball_pos[0] < 0.5 and np.allclose(f.robot_pos[2], (0.5, 0.0))
    f.kickoff(WEST)  # a kick-off brings back the obstacle, never the removed robot
    assert (f.robot_pos[2, 1] < -CFG.half_width) == remove


# ---------------------------------------------------------------- invariants under adversarial play
# Each scene below broke an invariant before the fix named in its docstring (docs/env.md, the rigid physics and the soak).

OUTLINE = outline(CFG)


def into_walls(f):
    """How far (m) the deepest robot and the ball reach into the walls of the field's outline."""
    return (
        penetration(OUTLINE, f.robot_pos, CFG.robot_radius).max(),
        penetration(OUTLINE, f.ball_pos[None], CFG.ball_radius)[0],
    )


def overlaps(f):
    """The deepest overlap (m) between two robots, and between the ball and a robot."""
    i, j = np.triu_indices(2 * N, 1)
    robots = 2 * CFG.robot_radius - np.hypot(*(f.robot_pos[i] - f.robot_pos[j]).T).min()
    ball = CFG.robot_radius + CFG.ball_radius - np.hypot(*(f.robot_pos - f.ball_pos).T).min()
    return robots, ball


def chase(f, robots, steps, kick=True):
    """``robots`` drive at the ball at full speed (kicking every step); yields after each step."""
    speed, kicks = np.zeros(2 * N), np.zeros(2 * N, bool)
    speed[robots], kicks[robots] = 1.0, kick
    for _ in range(steps):
        d = f.ball_pos - f.robot_pos
        f.step(np.arctan2(d[:, 1], d[:, 0]), speed, kicks)
        yield


def test_the_outline_is_the_free_region_of_the_field():
    c = CFG
    inside = [(0.0, 0.0), (c.half_length + 0.5 * c.goal_depth, 0.0), (1.0, c.half_width - 0.001)]
    outside = [
        (0.0, c.half_width + 0.01),
        (c.half_length + 0.01, 0.5),
        (c.half_length - 0.001, c.half_width - 0.001),
    ]
    assert (penetration(OUTLINE, np.array(inside), 0.0) < 0).all()  # the net is inside, the corner not
    assert (penetration(OUTLINE, np.array(outside), 0.0) > 0).all()
    assert penetration(OUTLINE, np.array([(0.0, c.half_width - 0.05)]), 0.06)[0] == pytest.approx(0.01)


@pytest.mark.parametrize("start, heading", [((1.0, 0.0), 0.0), ((1.0, 0.5), 0.3), ((0.0, 0.5), math.pi / 2)])
def test_a_robot_driving_into_a_wall_stops_at_it(start, heading):
    """pymunk moves a body by its velocity before it solves contacts: a robot driven into a wall
    sank 11 mm into it. The drive kernel now stops it at the wall, sliding along it."""
    f = open_field()
    f.place_robot(3, start, heading)
    speed = np.zeros(2 * N)
    speed[3] = 1.0
    deepest = 0.0
    for _ in range(60):
        run(f, 1, speed=speed)
        deepest = max(deepest, penetration(OUTLINE, f.robot_pos[3:4], CFG.robot_radius)[0])
    assert deepest <= 1e-6
    assert penetration(OUTLINE, f.robot_pos[3:4], CFG.robot_radius)[0] > -0.002  # it got there


def test_a_robot_kicking_the_ball_into_the_corner_never_squeezes_it_out():
    """A robot driving the ball into the north-east corner, kicking it every step: with nowhere to
    go the ball sank 9 mm into the robot (with ten robots, below, 57 mm into the wall and out)."""
    f = open_field()
    f.place_ball((1.30, 0.70))
    f.place_robot(6, (1.22, 0.64), math.atan2(0.06, 0.08))
    worst_ball, worst_in = 0.0, 0.0
    for _ in chase(f, [6], 200):
        worst_ball = max(worst_ball, into_walls(f)[1])
        worst_in = max(worst_in, overlaps(f)[1])
    assert worst_ball <= 1e-6 and worst_in <= 1e-6


@pytest.mark.parametrize("offset", np.linspace(0.0, 0.025, 6))
def test_a_fast_ball_never_ends_a_step_inside_a_wall(offset):
    """pymunk has no continuous collision detection: a ball at kick speed ended a step up to a
    sub-step's move (6 mm) inside the wall it was bouncing off."""
    f = open_field(CFG.replace(ball_friction=0.0))
    f.place_ball((0.3 + offset, 0.2 + offset), (0.0, CFG.kick_speed))
    deepest = 0.0
    for _ in range(40):
        run(f, 1)
        deepest = max(deepest, into_walls(f)[1])
    assert deepest <= 1e-6
    assert f.ball_vel[1] == pytest.approx(-CFG.kick_speed) or f.ball_vel[1] == pytest.approx(CFG.kick_speed)


def test_two_robots_kicking_the_ball_at_each_other_keep_it_outside_both():
    """Two robots with the ball between them, both driving at it and kicking it every step: each
    kick drove the ball 6 mm into the other robot before pymunk looked, 13 mm deep in the end."""
    f = open_field()
    f.place_robot(2, (-0.1, 0.0), 0.0)
    f.place_robot(7, (0.1, 0.03), math.pi)
    f.place_ball((0.0, 0.01), stall_sum=1.0)
    worst = 0.0
    for _ in chase(f, [2, 7], 300):
        if f.ball_pos.any():  # not put on the centre spot by a restart (robots or not)
            worst = max(worst, overlaps(f)[1])
    assert worst <= 1e-6


@pytest.mark.parametrize("seed", [3, 4])
def test_ten_robots_at_the_ball_kicking_every_step_keep_every_invariant(seed):
    """All ten robots driving at the ball and kicking every step (the soak of issue 11): the ball
    left the field, robots went 11 mm into walls and overlapped each other by up to 8 mm."""
    f = make_field(CFG)
    f.reset(np.random.default_rng(seed))
    worst = np.zeros(4)
    for _ in chase(f, list(range(2 * N)), 4000):
        placed = not f.ball_pos.any()  # a restart puts the ball on the centre spot, robots or not
        robots, ball = overlaps(f)
        worst = np.maximum(worst, [*into_walls(f), robots, 0.0 if placed else ball])
    assert (worst <= 0.001).all(), worst
