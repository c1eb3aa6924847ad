"""DTeam's rules, scene by scene, from docs/teams.md, DTeam (absolute frame)."""

import cmath
import math

import numpy as np
import pytest
from scenes import (
    CONFIG,
    FAR_OPP,
    FAR_OWN,
    angle_to,
    decode,
    pt,
    rim_point,
    same_angle,
    view,
)

from soccer_env import make_field, make_team
from soccer_env.sensing import team_view
from soccer_env.teams.dteam import DTeam, get_behind

L, R = CONFIG.half_length, CONFIG.robot_radius
GOALIE, BACKUP, BLOCKER, DRIVER, CENTRE = range(5)


def team() -> DTeam:
    t = DTeam()
    t.reset(CONFIG, np.random.default_rng(0))
    return t


def players(**at):
    """FAR_OWN with some players moved: players(driver=(x, y))."""
    own = list(FAR_OWN)
    for name, p in at.items():
        own[["goalie", "backup", "blocker", "driver", "centre"].index(name)] = p
    return own


def act(own, ball, side=0, opp=FAR_OPP, **kw):
    return decode(team().act(view(own, ball, opp=opp, side=side, **kw)), side)


def beside(ball, turn: int, side: int = 0) -> complex:
    """The point 1.8R from the ball, 90 degrees anticlockwise (+1) or clockwise (-1) from the
    direction from the attacked goal through the ball."""
    goal = (-L, 0.0) if side else (L, 0.0)
    return pt(ball) + 1.8 * R * cmath.exp(1j * (angle_to(goal, ball) + turn * math.pi / 2))


# ------------------------------------------------------------------ the goalie
def test_goalie_charges_a_ball_behind_it_and_kicks_whatever_way_it_faces():
    own = players(goalie=(-1.25, 0.0))
    h, s, k = act(own, (-1.3, 0.1), heading=[math.pi / 2] * 5, can_kick=range(5))
    assert same_angle(h[GOALIE], angle_to((-1.25, 0.0), (-1.3, 0.1))) and s[GOALIE] == 1.0
    assert k[GOALIE]


def test_goalie_out_of_its_box_heads_for_the_goal_centre_without_kicking():
    own = players(goalie=(-1.0, 0.3))
    h, s, k = act(own, (0.5, 0.0), can_kick=range(5))
    assert same_angle(h[GOALIE], angle_to((-1.0, 0.3), (-L, 0.0))) and s[GOALIE] == 1.0
    assert not k[GOALIE]


@pytest.mark.parametrize(
    "side, x, ball_y, lean",
    [
        (0, -1.30, 0.3, math.atan2(7, -1)),
        (0, -1.30, -0.3, math.atan2(-7, -1)),
        (1, 1.30, 0.3, math.atan2(7, 1)),
        (1, 1.30, -0.3, math.atan2(-7, 1)),
    ],
)
def test_goalie_in_its_box_shuffles_leaning_towards_its_goal_line(side, x, ball_y, lean):
    own = players(goalie=(x, 0.0))
    h, s, _ = act(own, (-x / 3, ball_y), side=side)
    assert same_angle(h[GOALIE], lean) and s[GOALIE] == 1.0


def test_goalie_stands_when_level_with_the_ball_within_0_009():
    own = players(goalie=(-1.30, 0.05))
    _, s, _ = act(own, (0.2, 0.05 + 0.008))
    assert s[GOALIE] == 0.0
    _, s, _ = act(own, (0.2, 0.05 + 0.010))
    assert s[GOALIE] == 1.0


# ------------------------------------------------------------------ the driver's charge and kick
def test_west_driver_charges_and_kicks_from_south_of_the_goal_line():
    me = (0.7, -0.1)
    h, s, k = act(players(driver=me), (0.8, -0.085), heading=[0.1] * 5, can_kick=range(5))
    assert same_angle(h[DRIVER], angle_to(me, (L, 0))) and s[DRIVER] == 1.0
    assert k[DRIVER]


def test_west_driver_north_of_the_goal_line_charges_but_never_kicks():
    """Its heading lies in [0, 2pi) and the goal's bearing is negative: the raw test fails."""
    me = (0.7, 0.1)
    goal = angle_to(me, (L, 0))
    h, _, k = act(players(driver=me), (0.8, 0.085), heading=[goal] * 5, can_kick=range(5))
    assert same_angle(h[DRIVER], goal)
    assert not k[DRIVER]


def test_east_driver_charges_only_from_north_and_never_kicks():
    me = (-0.7, 0.1)
    goal = angle_to(me, (-L, 0))
    h, _, k = act(players(driver=me), (-0.8, 0.085), side=1, heading=[goal] * 5, can_kick=range(5))
    assert same_angle(h[DRIVER], goal) and not k[DRIVER]
    # the mirror image south of the line does not charge: it gets behind the ball instead
    me, ball = (-0.7, -0.1), (-0.8, -0.085)
    h, _, k = act(players(driver=me), ball, side=1, heading=[math.pi] * 5, can_kick=range(5))
    assert not same_angle(h[DRIVER], angle_to(me, (-L, 0)), tol=1e-2) and not k[DRIVER]


def test_west_driver_does_not_charge_when_the_balls_bearing_exceeds_0_24_rad():
    me, ball = (0.0, -0.3), (0.1, -0.27)  # ball bearing 0.29, within 18 degrees of the goal's
    h, _, _ = act(players(driver=me), ball)
    assert not same_angle(h[DRIVER], angle_to(me, (L, 0)), tol=1e-2)


# ------------------------------------------------------------------ get_behind
def test_driver_behind_the_ball_heads_for_the_point_1_8R_behind_it():
    me, ball = (-0.3, 0.2), (0.0, 0.0)
    h, s, _ = act(players(driver=me), ball)
    assert same_angle(h[DRIVER], angle_to(me, (-1.8 * R, 0.0))) and s[DRIVER] == 1.0


@pytest.mark.parametrize("me, turn", [((0.3, 0.1), -1), ((0.3, -0.1), +1)])
def test_west_driver_in_front_of_the_ball_goes_round_on_its_own_side(me, turn):
    ball = (0.0, 0.0)
    h, _, _ = act(players(driver=me), ball)
    target = beside(ball, turn)
    assert math.copysign(1, target.imag) == math.copysign(1, me[1])
    assert same_angle(h[DRIVER], angle_to(me, target))


@pytest.mark.parametrize("me", [(-0.3, -0.1), (-0.3, 0.2)])
def test_east_driver_in_front_of_a_ball_north_of_the_axis_always_goes_round_to_the_north(me):
    """The raw angle difference: from the south it crosses in front of the ball."""
    ball = (0.0, 0.05)
    h, _, _ = act(players(driver=me), ball, side=1)
    target = beside(ball, +1, side=1)  # anticlockwise from the goal's line: north of the ball
    assert target.imag > ball[1]
    assert same_angle(h[DRIVER], angle_to(me, target))


def test_west_mirror_image_of_that_scene_goes_round_on_its_own_side():
    me, ball = (0.3, -0.1), (0.0, 0.05)
    h, _, _ = act(players(driver=me), ball)
    target = beside(ball, +1)  # anticlockwise from the goal's line, which here is south
    assert target.imag < ball[1]
    assert same_angle(h[DRIVER], angle_to(me, target))


def test_get_behind_a_point_exactly_on_the_goal_centre_does_not_divide_by_zero():
    """The original's zero vector (point minus goal) keeps the goal's angle, flipped: the spot
    1.8R from the point towards me."""
    g = complex(0.87, -0.2)  # the goal seen from me
    spot = get_behind(g, cmath.phase(g), g, 1.8 * R)
    assert abs(spot - (g - 1.8 * R * g / abs(g))) < 1e-12


# ------------------------------------------------------------------ who drives
def test_backup_drives_when_no_teammates_rim_point_is_nearer_the_ball():
    me, ball = (-0.3, 0.1), (0.0, 0.0)
    h, _, _ = act(players(backup=me), ball)
    assert same_angle(h[BACKUP], angle_to(me, (L, 0)))  # lined up: it charges the goal


def test_nobody_drives_when_each_sees_the_others_rim_point_nearer():
    """Backup and centre 0.32 and 0.30 from the ball; each sees the other's near rim nearer."""
    backup, centre, ball = (-0.3, 0.1), (0.05, 0.3), (0.0, 0.0)
    assert abs(rim_point(centre, backup)) < abs(pt(backup))
    assert abs(rim_point(backup, centre)) < abs(pt(centre))
    h, _, _ = act(players(backup=backup, centre=centre), ball)
    # the backup gets behind its spot 3R goal-side of the ball: (-0.18, 0), 1.8R further back
    assert same_angle(h[BACKUP], angle_to(backup, (-0.18 - 1.8 * R, 0.0)))
    # the centre gets behind the field's centre; it is in the attacking half: south of it
    assert same_angle(h[CENTRE], angle_to(centre, (0.0, -1.8 * R)))


def test_east_backup_spot_is_3R_east_of_the_ball():
    backup, ball = (0.6, 0.1), (0.0, 0.0)
    own = players(backup=backup, centre=(-0.05, 0.3), driver=(-0.25, 0.0))
    h, _, _ = act(own, ball, side=1)
    assert same_angle(h[BACKUP], angle_to(backup, (0.18 + 1.8 * R, 0.0)))


# ------------------------------------------------------------------ the centre
@pytest.mark.parametrize(
    "side, me, target",
    [
        (0, (0.4, 0.3), (0.0, -1.8 * R)),
        (0, (0.4, -0.3), (0.0, -1.8 * R)),
        (1, (-0.4, 0.3), (0.0, -1.8 * R)),
        (1, (-0.4, -0.3), (0.0, 1.8 * R)),
        (0, (-0.5, 0.2), (-1.8 * R, 0.0)),
        (1, (0.5, 0.2), (1.8 * R, 0.0)),
    ],
)
def test_centre_gets_behind_the_field_centre(side, me, target):
    """In the attacking half: always south of it for the west team, on the far side of the axis
    for the east team; from its own half: 1.8R behind it."""
    own = players(centre=me, backup=(-0.8 * (1 - 2 * side), -0.5))
    h, s, _ = act(own, (-0.9 * (1 - 2 * side), -0.55), side=side)
    assert same_angle(h[CENTRE], angle_to(me, target)) and s[CENTRE] == 1.0


def test_field_players_never_stop_even_on_their_spot():
    own = players(centre=(-1.8 * R, 0.0))
    _, s, _ = act(own, (-0.9, -0.5))
    assert list(s[1:]) == [1.0, 1.0, 1.0, 1.0]


# ------------------------------------------------------------------ the blocker
def test_blocker_drives_0_06_past_the_opposing_goalies_rim_and_does_not_back_off_it():
    goalie = (1.25, 0.05)
    opp = [goalie] + FAR_OPP[1:]
    for me in [(0.8, 0.3), (1.25 - R - 0.07, 0.05)]:  # far, then its rim within 1.4R
        rim = rim_point(goalie, me)
        target = rim + R * (complex(L, 0) - rim) / abs(complex(L, 0) - rim)
        h, s, _ = decode(team().act(view(players(blocker=me), (0.0, 0.0), opp=opp)))
        assert same_angle(h[BLOCKER], angle_to(me, target)) and s[BLOCKER] == 1.0


def test_blocker_backs_away_from_another_opponent_too_close():
    me = (1.0, 0.3)
    other = (1.0, 0.3 + R + 0.07)  # its rim 0.07 away
    opp = [(1.25, 0.05), other] + FAR_OPP[2:]
    h, _, _ = decode(team().act(view(players(blocker=me), (0.0, 0.0), opp=opp)))
    assert same_angle(h[BLOCKER], angle_to(other, me))


# ------------------------------------------------------------------ avoid_collision
def test_avoid_collision_flees_the_closest_teammate_before_a_closer_opponent():
    me = (-0.5, 0.0)
    mate = (-0.5, R + 0.075)  # its rim 0.075 away
    opp_near = (-0.5 - R - 0.065, 0.0)  # its rim 0.065 away
    own = players(backup=me, blocker=mate)
    opp = [opp_near] + FAR_OPP[1:]
    h, s, _ = decode(team().act(view(own, (0.6, -0.5), opp=opp)))
    assert same_angle(h[BACKUP], angle_to(mate, me)) and s[BACKUP] == 1.0
    own = players(backup=me)
    h, _, _ = decode(team().act(view(own, (0.6, -0.5), opp=opp)))
    assert same_angle(h[BACKUP], angle_to(opp_near, me))


def test_a_charging_driver_does_not_avoid_but_one_getting_behind_does():
    me, ball = (0.7, -0.1), (0.8, -0.085)
    mate = (0.7, -0.1 - R - 0.07)
    h, _, _ = act(players(driver=me, centre=mate), ball)
    assert same_angle(h[DRIVER], angle_to(me, (L, 0)))
    me, ball = (-0.3, 0.2), (0.0, 0.0)
    mate = (-0.3, 0.2 + R + 0.07)
    h, _, _ = act(players(driver=me, centre=mate), ball)
    assert same_angle(h[DRIVER], angle_to(mate, me))


# ------------------------------------------------------------------ the first step and SIDE
def test_first_step_sees_no_robots_and_turns_get_behind_north_or_south():
    me, ball = (-0.5, 0.25), (0.0, 0.0)  # backup's receive spot; its spot is south-east of it
    own = players(backup=me, driver=(-0.15, 0.0))  # the driver nearer the ball
    h, s, _ = act(own, ball, time=0.0)
    assert same_angle(h[BACKUP], -math.pi / 2) and s[BACKUP] == 1.0
    h, _, _ = act(own, ball, time=0.05)
    assert same_angle(h[BACKUP], angle_to(me, (-0.18 - 1.8 * R, 0.0)))


def test_against_itself_the_west_team_plays_with_the_east_teams_side():
    """The original's static SIDE: set by the last DTeam configured, the east one."""
    west, east = team(), team()
    own_w = players(goalie=(-1.30, 0.0))
    own_e = [(-x, y) for x, y in FAR_OWN]
    ball, game = (0.5, 0.3), {}
    west.act(view(own_w, ball, opp=FAR_OPP, time=0.0, statics=game))
    east.act(view(own_e, ball, opp=FAR_OPP, side=1, time=0.0, statics=game))
    h, s, _ = decode(west.act(view(own_w, ball, opp=FAR_OPP, time=0.05, statics=game)))
    assert same_angle(h[GOALIE], angle_to((-1.30, 0.0), ball)) and s[GOALIE] == 1.0  # "behind" it
    alone = team()
    alone.act(view(own_w, ball, opp=FAR_OPP, time=0.0))
    h, _, _ = decode(alone.act(view(own_w, ball, opp=FAR_OPP, time=0.05)))
    assert same_angle(h[GOALIE], math.atan2(7, -1))  # against another team: its own side


def test_games_interleaved_in_one_process_keep_their_own_side():
    """SIDE is shared within a game, not across games: two games with DTeam at opposite ends,
    stepped in turn (as vectorised envs are), play as each does alone."""

    def game(dteam_side: int):
        teams = {dteam_side: make_team("dteam"), 1 - dteam_side: make_team("kechze")}
        for t in teams.values():
            t.reset(CONFIG, np.random.default_rng(1))
        pitch = make_field(CONFIG)
        pitch.reset(np.random.default_rng(2))
        for _ in range(300):
            west, east = (teams[s].act(team_view(pitch, s)) for s in (0, 1))
            pitch.step_teams(west, east)
            yield pitch.robot_pos.copy()

    alone = [list(game(0)), list(game(1))]
    interleaved = list(zip(game(0), game(1)))
    assert np.array_equal(np.array(alone[0]), np.array([w for w, _ in interleaved]))
    assert np.array_equal(np.array(alone[1]), np.array([e for _, e in interleaved]))
