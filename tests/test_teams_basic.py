"""BasicTeam's rules (docs/teams.md, BasicTeam) on hand-built scenes: targets by player number and
distance, the teammate turn-away, full speed, kick whenever it can."""

import math

from scenes import GOAL, OWN_GOAL, R, bearing, decide, same_angle, unit, view

BALL = 0.2 + 0.4j
K = BALL + R * unit(BALL - GOAL)  # the kick spot
P = BALL + 5 * R * unit(BALL - GOAL)  # the back spot


def test_far_from_the_ball_each_keeps_its_post_and_the_wings_leave_the_field():
    # every player more than 0.5 from the ball and no teammate's rim within 0.3 of another
    own = [-1.2 + 0j, -0.6 - 0.3j, 0.9 - 0.5j, -0.4 + 0.5j, -0.8 + 0.6j]
    out = decide("basic", view(own, BALL))
    north, south = P + 0.7j, P - 0.7j
    assert north.imag > 0.7625  # the original does not clip the posts to the field
    expected = [(OWN_GOAL + BALL) / 2, P, north, K, south]  # player 3 goes for the kick spot
    for (heading, speed, kick), me, target in zip(out, own, expected):
        assert same_angle(heading, bearing(target - me), tol=1e-6)
        assert speed == 1.0 and kick


def test_near_the_ball_it_drives_straight_at_the_kick_spot_from_either_side():
    # player 1 in front of the ball, 0.4 from it (between 0.3 and 0.5): straight through the ball
    # towards the spot behind it, pushing the ball back at its own goal (no curling round)
    own = [-1.2 + 0j, BALL + 0.4, -0.9 - 0.6j, -0.6 - 0.2j, 0.8 - 0.7j]
    heading, speed, kick = decide("basic", view(own, BALL))[1]
    assert same_angle(heading, bearing(K - own[1]), tol=1e-6)
    assert abs(math.remainder(heading - math.pi, 2 * math.pi)) < 0.05  # back towards its own goal
    assert speed == 1.0 and kick


def test_distance_thresholds_by_player():
    ball = 0.0 + 0.0j
    k = ball + R * unit(ball - GOAL)
    cases = [  # (player, distance from the ball, target)
        (0, 0.51, (OWN_GOAL + ball) / 2),
        (0, 0.5, k),
        (0, 0.11, k),
        (0, 0.1, ball),
        (1, 0.31, k),
        (1, 0.3, ball),
        (3, 0.9, k),
        (3, 0.31, k),
        (3, 0.3, ball),
    ]
    for player, d, target in cases:
        own = [-1.25 + 0.6j, 0.9 + 0.6j, 0.9 - 0.6j, -1.25 + 0.2j, 0.3 + 0.7j]  # out of the way
        own[player] = -d * complex(math.cos(0.6), math.sin(0.6))  # south-west of the ball
        heading, _, _ = decide("basic", view(own, ball))[player]
        assert same_angle(heading, bearing(target - own[player]), tol=1e-6), (player, d)


def test_a_teammate_within_0_3_turns_every_player_but_the_lead_forward_away():
    # players 1 and 3 side by side at the ball, their rims 0.2 apart
    own = [-1.2 + 0j, 0.1 - 0.05j, 0.7 + 0.7j, -0.1 + 0.05j, 0.7 - 0.7j]
    ball = -0.1 + 0.13j
    out = decide("basic", view(own, ball))
    assert same_angle(out[1][0], bearing(own[1] - own[3]), tol=1e-6)  # away, even at the ball
    assert same_angle(out[3][0], bearing(ball - own[3]), tol=1e-6)  # the lead forward: at the ball
    assert out[1][1] == 1.0


def test_the_first_step_sees_no_teammates():
    # the kick-off: player 1's rim is 0.29 from player 3's, yet at time 0 it sees nobody
    own = [-1.2 + 0j, -0.5 + 0j, -0.15 + 0.5j, -0.15 + 0j, -0.15 - 0.5j]
    ball = 0j
    k = ball + R * unit(ball - GOAL)
    first = decide("basic", view(own, ball, time=0.0))[1]
    later = decide("basic", view(own, ball, time=0.05))[1]
    assert same_angle(first[0], bearing(k - own[1]), tol=1e-6)
    assert same_angle(later[0], math.pi, tol=1e-6)  # away from player 3, straight back
