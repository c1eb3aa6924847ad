"""SchemaNewHetero's state and assemblages, scene by scene, worked out from its source
(docs/teams.md, SchemaNewHetero). Own frame (the rules are mirror-symmetric): their goal at +x.

Its Clay state is i_Merge_ba of (closest, close, behind), the first the most significant bit:
state = 4 closest + 2 close + behind. Player 0 selects get-behind for the even states, backfield for
1 and 3, the sweet spot for 5 and 7; the others get-behind for the even states, the sweet spot for 1,
3 and 5, downfield for 7."""

import math

import numpy as np
from scenes import CONFIG, GOAL, OWN_GOAL, R, bearing, decide, same_angle, unit, view

from soccer_env.teams.schemanew import decide as kernel

#: Teammates parked in the west corners (player 0 among them) and opponents in the east ones; a test
#: moves the players it looks at.
PARKED = [-1.25 - 0.65j, -1.25 + 0.65j, -1.0 - 0.65j, -1.0 + 0.65j, -0.75 - 0.65j]
FAR_OPP = [1.25 + 0.65j, 1.25 - 0.65j, 1.0 + 0.65j, 1.0 - 0.65j, 0.75 + 0.65j]


def avoid(me, robots, safety, sphere):
    """Clay's AvoidArray from me on the robots (their rims), summed; a sum over 1 cut to the
    largest term."""
    parts = []
    for c in robots:
        if c == me:
            continue
        rim = abs(me - c) - R
        size = 1e14 if rim < safety else (sphere - rim) / (sphere - safety) if rim < sphere else 0.0
        parts.append(size * unit(me - c))
    total = sum(parts, 0j)
    return unit(total) * max(abs(p) for p in parts) if abs(total) > 1 else total


def pull(me, target):
    """LinearAttraction(0.3, 0.2): zero within 0.2 of the target, full beyond 0.3."""
    d = abs(target - me)
    return 0j if d < 0.2 else min((d - 0.2) / 0.1, 1.0) * unit(target - me)


def clip(v: complex) -> complex:
    return v / abs(v) if abs(v) > 1 else v


def check(out, expected: complex, kick: bool):
    heading, speed, kicked = out
    assert same_angle(heading, bearing(expected), tol=1e-6)
    assert math.isclose(speed, abs(expected), rel_tol=1e-6)
    assert kicked == kick


def sweet_spot(ball: complex) -> complex:
    return ball + R * unit(ball - GOAL)


def test_behind_the_ball_a_field_player_makes_for_the_sweet_spot_avoiding_teammates():
    """State 1 (behind, neither close nor closest: player 2 is nearer the ball)."""
    ball = 0.4 + 0.1j
    own = list(PARKED)
    own[1], own[2] = 0.0 + 0.0j, 0.35 + 0.0j
    out = decide("schemanew", view(own, ball, opp=FAR_OPP, can_kick=[1]))
    expected = clip(0.8 * avoid(own[1], own, R + 0.1, 1.0) + unit(sweet_spot(ball) - own[1]))
    check(out[1], expected, kick=True)


def test_behind_the_ball_the_goalie_goes_at_it_on_a_leash_unless_closest():
    """State 1 for player 0: backfield, a unit pull to the ball plus 1.2 times the pull to its own
    goal (no avoidance); state 5 (closest): the sweet spot with avoidance, as a field player."""
    ball = -0.6 + 0.0j
    own = list(PARKED)
    own[0], own[3] = -1.1 + 0.1j, -0.65 + 0.05j  # player 3 nearer the ball
    out = decide("schemanew", view(own, ball, opp=FAR_OPP))
    check(out[0], clip(unit(ball - own[0]) + 1.2 * pull(own[0], OWN_GOAL)), kick=False)
    own[3] = -0.65 - 0.6j  # now player 0 is the closest
    out = decide("schemanew", view(own, ball, opp=FAR_OPP))
    expected = clip(0.8 * avoid(own[0], own, R + 0.1, 1.0) + unit(sweet_spot(ball) - own[0]))
    check(out[0], expected, kick=False)


def test_close_to_the_ball_and_closest_a_field_player_runs_downfield_avoiding_opponents():
    """State 7: 1.0 AvoidOpponents (infinite within a rim of R - 0.01, zero beyond 0.2) plus 1.2 times
    the pull to their goal. The ball's centre within 0.05 of mine: a ball inside my rim, which
    the field allows when a blocked robot pushes from where it meant to go."""
    me = 0.5 + 0.1j
    ball = me + 0.045
    own = list(PARKED)
    own[4] = me
    opp = list(FAR_OPP)
    opp[2] = me + 0.1 + 0.15j  # its rim 0.12 away: a finite push
    out = decide("schemanew", view(own, ball, opp=opp, can_kick=[4]))
    expected = clip(avoid(me, opp, R - 0.01, 0.2) + 1.2 * pull(me, GOAL))
    assert abs(avoid(me, opp, R - 0.01, 0.2)) > 0.1
    check(out[4], expected, kick=True)
    # the goalie in the same spot (state 7): the sweet spot, as in state 5
    own[4], own[0] = PARKED[4], me
    out = decide("schemanew", view(own, ball, opp=opp))
    check(out[0], clip(0.8 * avoid(me, own, R + 0.1, 1.0) + unit(sweet_spot(ball) - me)), kick=False)


def test_close_to_the_ball_but_not_closest_is_state_3_the_sweet_spot():
    """A teammate's rim point (nearest me) 0.02 from the ball, nearer than my centre's 0.045."""
    me = 0.0 + 0.0j
    ball = me + 0.045
    own = list(PARKED)
    own[2], own[3] = me, 0.045 + 0.02 + R + 0j
    out = decide("schemanew", view(own, ball, opp=FAR_OPP))
    expected = clip(0.8 * avoid(me, own, R + 0.1, 1.0) + unit(sweet_spot(ball) - me))
    check(out[2], expected, kick=False)


def test_not_behind_the_ball_everyone_plays_schemademo():
    """The even states select SchemaDemo's get-behind assemblage, built from the same nodes."""
    rng = np.random.default_rng(4)
    for _ in range(20):
        own = [complex(*p) for p in rng.uniform([-1.3, -0.7], [1.3, 0.7], (5, 2))]
        ball = complex(*rng.uniform([-1.3, -0.7], [1.3, 0.7]))
        scene = view(own, ball, opp=FAR_OPP)
        new, demo = decide("schemanew", scene), decide("schema", scene)
        for i, p in enumerate(own):
            if p.real > ball.real - R / 2:  # not behind it
                assert same_angle(new[i][0], demo[i][0], tol=1e-6)
                assert math.isclose(new[i][1], demo[i][1], rel_tol=1e-6)


def test_it_kicks_only_when_it_can_and_is_behind_the_ball():
    ball = 0.2 + 0.0j
    own = list(PARKED)
    own[1], own[2] = 0.2 - 0.08 + 0j, 0.2 + 0.08 + 0.01j  # behind it; in front of it
    out = decide("schemanew", view(own, ball, opp=FAR_OPP, can_kick=[1, 2]))
    assert out[1][2] and not out[2][2]
    own[1] = 0.2 - 0.025 + 0.06j  # less than R/2 behind in x: not behind
    out = decide("schemanew", view(own, ball, opp=FAR_OPP, can_kick=[1, 2]))
    assert not out[1][2]


def test_first_step_every_robot_drives_east_at_full_speed_without_kicking():
    """At time 0 the Clay nodes answer their initial values: the selector's (1, 0), a kick node's
    false."""
    own = list(PARKED)
    for side in (0, 1):
        out = decide(
            "schemanew", view(own, 0j, opp=FAR_OPP, side=side, time=0.0, can_kick=range(5), frame="own")
        )
        for heading, speed, kick in out:
            assert same_angle(heading, 0.0 if side == 0 else math.pi) and speed == 1.0 and not kick


def test_the_compiled_kernel_does_what_its_python_source_says():
    """decide's own Python source, run by the interpreter, on random crowded scenes."""
    from soccer_env.teams.schemanew import SchemaNewHetero

    team = SchemaNewHetero()
    team.reset(CONFIG, np.random.default_rng(0))
    rng = np.random.default_rng(6)
    for _ in range(300):
        own = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2)) * (0.3 if rng.random() < 0.5 else 1.0)
        opp = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2)) * (0.3 if rng.random() < 0.5 else 1.0)
        ball = own[rng.integers(5)] + rng.normal(0, 0.05, 2)
        can_kick = rng.random(5) < 0.5
        outs = []
        for fn in (kernel, kernel.py_func):
            out = np.empty((5, 3), dtype=np.float32)
            fn(own, opp, ball, can_kick, CONFIG.half_length, R, team.constants, out)
            outs.append(out)
        np.testing.assert_array_equal(outs[0], outs[1])
