"""SchemaDemo's schemas and assemblages (docs/teams.md, SchemaDemo) on hand-built scenes."""

import math

from scenes import GOAL, OWN_GOAL, R, bearing, decide, same_angle, unit, view

#: Teammates parked at the west end, beyond the avoidance sphere (rim 1.0) of a player east of
#: x = 0 (a test moves the players it looks at).
PARKED = [-1.25 - 0.65j, -1.25 + 0.65j, -1.0 - 0.3j, -1.0 + 0.3j, -1.25 + 0j]


def clip(v: complex) -> complex:
    return v / abs(v) if abs(v) > 1 else v


def check(out, expected: complex):
    heading, speed, kick = out
    assert same_angle(heading, bearing(expected), tol=1e-6)
    assert math.isclose(speed, abs(expected), rel_tol=1e-6)
    assert kick


def test_not_behind_the_ball_far_from_it_heads_for_halfway_at_full_length():
    ball = 0.5 + 0j
    own = list(PARKED)
    own[1] = 0.9 + 0.1j  # beyond the ball: not behind it; 0.41 from it, the swirl weak
    halfway = (OWN_GOAL + ball) / 2
    out = decide("schema", view(own, ball))
    d = abs(ball - own[1])
    delta = math.remainder(bearing(halfway - own[1]) - bearing(ball - own[1]), 2 * math.pi)
    turn = 1j if delta >= 0 else -1j
    swirl = (0.5 - d) / 0.5 * turn * unit(ball - own[1])
    check(out[1], clip(1.2 * swirl + unit(halfway - own[1])))


def test_the_swirl_is_off_when_halfway_is_more_than_90_degrees_from_the_ball():
    ball = 0.9 + 0.6j
    own = list(PARKED)
    own[2] = 0.9 + 0.5j  # below the ball, level in x: halfway lies 100 degrees round from it
    halfway = (OWN_GOAL + ball) / 2
    out = decide("schema", view(own, ball))
    check(out[2], unit(halfway - own[2]))  # only the unit pull to halfway


def test_the_swirl_turns_towards_halfway_and_is_not_full_strength_at_contact():
    ball = 0j
    me = 0.06 + 0.05j  # in front of the ball, a touch north: halfway is clockwise from the ball
    own = list(PARKED)
    own[3] = me
    halfway = (OWN_GOAL + ball) / 2
    d = abs(ball - me)
    swirl = (0.5 - d) / 0.5 * -1j * unit(ball - me)  # turned -90 degrees; 0.84 long at 0.078
    expected = clip(1.2 * swirl + unit(halfway - me))
    check(decide("schema", view(own, ball))[3], expected)
    assert bearing(swirl) > math.pi / 2  # round the north side of the ball


def test_a_teammate_inside_the_safety_zone_makes_a_player_flee_at_full_speed():
    ball = 0.3 + 0j
    own = list(PARKED)
    own[1], own[2] = 0.1 + 0j, 0.1 + 0.2j  # rims 0.08 apart, under the safety distance 0.16
    out = decide("schema", view(own, ball))
    assert same_angle(out[1][0], -math.pi / 2, tol=1e-6)  # straight away from player 2
    assert same_angle(out[2][0], math.pi / 2, tol=1e-6)
    assert out[1][1] == 1.0 and out[2][1] == 1.0


def test_avoidance_longer_than_one_is_cut_to_the_largest_contribution():
    ball = 0.5 + 0j
    me = 0.0 + 0j  # behind the ball: 0.8 avoid + 1.0 unit(kick spot)
    own = [-1.25 - 0.65j, me, -0.3 + 0.0j, -0.1 + 0.25j, 1.25 + 0.65j]
    out = decide("schema", view(own, ball))
    parts = []
    for mate in (own[2], own[3], own[0]):
        rim = abs(me - mate) - R
        parts.append(max(1.0 - rim, 0.0) / (1.0 - 0.16) * unit(me - mate) if rim < 1.0 else 0j)
    total = sum(parts)
    assert abs(total) > 1.0
    avoid = unit(total) * max(abs(p) for p in parts)
    spot = ball + R * unit(ball - GOAL)
    check(out[1], clip(0.8 * avoid + unit(spot - me)))


def test_the_goalie_behind_the_ball_goes_at_it_on_a_leash_without_avoiding():
    ball = 0.0 + 0j
    own = list(PARKED)
    own[0] = -1.0 + 0j  # 0.37 from its goal: the leash pulls at full length 1.2
    own[1] = -1.0 + 0.15j  # rim 0.09 from the goalie: the goalie does not avoid
    out = decide("schema", view(own, ball))
    check(out[0], unit(ball - own[0]) + 1.2 * unit(OWN_GOAL - own[0]))  # (-0.2, 0): backwards
    own[0] = -1.2 + 0.05j  # 0.18 from its goal: no pull
    own[1] = -1.2 + 0.25j
    check(decide("schema", view(own, ball))[0], unit(ball - own[0]))
    own[0] = -1.12 + 0j  # 0.25 from its goal: half the pull
    check(decide("schema", view(own, ball))[0], clip(unit(ball - own[0]) + 0.6 * unit(OWN_GOAL - own[0])))


def test_a_forward_behind_the_ball_makes_for_the_kick_spot_at_full_length_to_the_end():
    ball = 0.3 + 0.1j
    spot = ball + R * unit(ball - GOAL)
    own = list(PARKED)
    own[2] = spot - 0.01  # 1 cm behind the spot: the pull does not fade
    check(decide("schema", view(own, ball))[2], unit(spot - own[2]))


def test_the_first_step_every_robot_drives_east_at_full_speed():
    own = [-1.2 + 0j, -0.5 + 0j, -0.15 + 0.5j, -0.15 + 0j, -0.15 - 0.5j]
    for side, east in ((0, 0.0), (1, math.pi)):  # absolute east, in the team's own frame
        for heading, speed, _ in decide("schema", view(own, 0j, time=0.0, side=side, frame="own")):
            assert same_angle(heading, east, tol=1e-6) and speed == 1.0
