"""JunTeamHeteroG's "dteam" strategy (the only one its takeStep plays), scene by scene, worked out
from its source (docs/teams.md, JunTeamHeteroG). Absolute frame: the rules compare raw angles."""

import cmath
import math

import numpy as np
from scenes import CONFIG, FAR_OPP, FAR_OWN, angle_to, decode, pt, rim_point, same_angle, view

from soccer_env.teams.junteam import JunTeamHeteroG, decide

L, R = CONFIG.half_length, CONFIG.robot_radius
STOPPER = 0


def team() -> JunTeamHeteroG:
    t = JunTeamHeteroG()
    t.reset(CONFIG, np.random.default_rng(0))
    return t


def players(**at):
    """FAR_OWN with some players moved: players(p1=(x, y))."""
    own = list(FAR_OWN)
    for name, p in at.items():
        own[int(name[1])] = p
    return own


def act(own, ball, side=0, opp=FAR_OPP, t=None, **kw):
    return decode((t or team()).act(view(own, ball, opp=opp, side=side, **kw)), side)


def move_behind(me, p, a, side=0):
    """The original's moveBehind(p): 1.8R from p on the line from their goal through it, turned
    90 degrees (by the sine of the raw difference of ``a``, the angle it holds for the vector to p,
    and the back line's angle in [0, 2pi)) when the cosine of that difference is positive."""
    goal = complex(-L if side else L, 0.0)
    back = cmath.phase(pt(p) - goal) % (2 * math.pi)
    delta = abs(a - back)
    if math.cos(delta) > 0:
        back += math.pi / 2 if math.sin(delta) > 0 else -math.pi / 2
    return pt(p) + 1.8 * R * cmath.exp(1j * back)


def lined_up(me, side=0, gap=0.07):
    """A ball ``gap`` from me straight towards the goal I attack: a charge."""
    goal = complex(-L if side else L, 0.0)
    return pt(me) + gap * (goal - pt(me)) / abs(goal - pt(me))


# ------------------------------------------------------------------ the stopper (player 0)
def test_stopper_drives_R_past_the_keepers_rim_and_does_not_back_off_it():
    """playStopper: the keeper is the opponent whose sensed rim point is nearest their goal
    centre; the target is that point moved R towards the goal centre; it avoids collisions only
    when its closest opponent is another one."""
    keeper = (1.25, 0.05)
    opp = [keeper] + FAR_OPP[1:]
    for me in [(0.8, 0.3), (1.25 - R - 0.07, 0.05)]:  # far, then its rim within 1.4R
        rim = rim_point(keeper, me)
        target = rim + R * (complex(L, 0) - rim) / abs(complex(L, 0) - rim)
        h, s, _ = act(players(p0=me), (0.0, 0.0), opp=opp)
        assert same_angle(h[STOPPER], angle_to(me, target)) and s[STOPPER] == 1.0


def test_stopper_backs_away_from_another_opponent_too_close_and_never_kicks():
    me = (1.0, 0.3)
    other = (1.0, 0.3 + R + 0.07)  # its rim 0.07 away, under 1.4R
    opp = [(1.25, 0.05), other] + FAR_OPP[2:]
    h, s, k = act(players(p0=me), (1.05, 0.28), opp=opp, can_kick=range(5))
    assert same_angle(h[STOPPER], angle_to(other, me)) and s[STOPPER] == 1.0
    assert not k[STOPPER]  # it never sets its kick flag


# ------------------------------------------------------------------ the centres (players 1, 2)
def test_a_centre_not_closest_to_the_ball_gets_behind_a_spot_4R_on_its_own_side():
    """playCenter: the spot is (-4R, 0) for the west team, (+4R, 0) for the east; from behind it,
    moveBehind aims 1.8R further from their goal. Player 2 sits by the ball, nearer than player 1."""
    for side in (0, 1):
        s = -1 if side else 1  # the east team's scene is the west's mirror image
        me, ball = (-0.8 * s, 0.3), (-0.9 * s, -0.5)
        own = [(s * x, y) for x, y in players(p1=(-0.8, 0.3), p2=(-0.9, -0.65))]
        opp = [(s * x, y) for x, y in FAR_OPP]
        h, sp, _ = act(own, ball, side=side, opp=opp)
        assert same_angle(h[1], angle_to(me, (-s * (4 * R + 1.8 * R), 0.0))) and sp[1] == 1.0


def test_a_centre_closest_to_the_ball_dribbles_and_charges_when_lined_up():
    me = (-0.3, 0.1)
    h, s, _ = act(players(p1=me), lined_up(me))
    assert same_angle(h[1], angle_to(me, (L, 0.0))) and s[1] == 1.0


def test_against_itself_the_west_centres_use_the_east_teams_spot():
    """The static side is the last one configured, the east team's: the west centre's spot is
    then (+4R, 0), in the opponents' half; seen from behind it, 1.8R short of it."""
    west, east, game = team(), team(), {}
    me, ball = (-0.8, 0.3), (-0.9, -0.5)
    own = players(p1=me, p2=(-0.9, -0.65))
    west.act(view(own, ball, opp=FAR_OPP, time=0.0, statics=game))
    east.act(view([(-x, y) for x, y in FAR_OWN], ball, opp=FAR_OPP, side=1, time=0.0, statics=game))
    h, _, _ = decode(west.act(view(own, ball, opp=FAR_OPP, time=0.05, statics=game)))
    assert same_angle(h[1], angle_to(me, (4 * R - 1.8 * R, 0.0)))


# ------------------------------------------------------------------ players 3 and 4
def test_players_3_and_4_are_centres_when_closest_to_the_centre_only_else_dribblers():
    """dteam(): player 3, nearest the field's centre but not the ball, plays centre; player 4,
    nearest the ball, dribbles (lined up: it charges the goal)."""
    p3, p4 = (-0.5, 0.05), (0.6, 0.38)
    ball = (0.65, 0.37)  # bearings: ball -0.20, goal -0.46 rad: within 18 degrees, under 0.24
    h, s, _ = act(players(p3=p3, p4=p4), ball)
    assert same_angle(h[3], angle_to(p3, (-4 * R - 1.8 * R, 0.0)))
    assert same_angle(h[4], angle_to(p4, (L, 0.0)))
    # player 3 nearest the ball too: it dribbles (not lined up, from behind: 1.8R behind the ball)
    ball = (-0.45, 0.15)
    h, _, _ = act(players(p3=p3, p4=p4), ball)
    b = complex(*ball)
    assert same_angle(h[3], angle_to(p3, move_behind(p3, b, cmath.phase(b - complex(*p3)))))


def test_a_player_4_closest_to_nothing_dribbles_rather_than_waiting():
    p4, ball = (-0.6, -0.65), (0.65, 0.37)
    own = players(p3=(0.6, 0.38))  # nearer both the ball and the centre
    h, s, _ = act(own, ball)
    b = complex(*ball)
    assert same_angle(h[4], angle_to(p4, move_behind(p4, b, cmath.phase(b - complex(*p4)))))
    assert s[4] == 1.0


# ------------------------------------------------------------------ kicking
def test_a_dribblers_first_shot_leaves_it_kicking_whenever_it_can():
    """kickBall() sets attemptkick, which nothing clears: player 1, having shot as a dribbler,
    kicks at its next chance as a centre, facing its own goal, far from theirs."""
    t = team()
    me = (0.6, -0.05)  # south of the goal's line: its heading in [0, 2pi) can match the bearing
    goal = angle_to(me, (L, 0.0))
    _, _, k = act(players(p1=me), lined_up(me), t=t, heading=[goal] * 5, can_kick=[1])
    assert k[1]
    centre, ball = (-0.8, 0.3), (-0.9, -0.5)
    later = dict(heading=[math.pi] * 5, can_kick=[1])
    _, _, k = act(players(p1=centre, p2=(-0.9, -0.65)), ball, t=t, **later)
    assert k[1]
    _, _, k = act(players(p1=centre, p2=(-0.9, -0.65)), ball, **later)  # a fresh team: no
    assert not k[1]


def test_a_west_dribbler_shoots_only_within_15R_facing_the_goal_within_22_5_degrees():
    me = (0.3, -0.05)  # 1.07 from the goal centre: too far
    goal = angle_to(me, (L, 0.0))
    _, _, k = act(players(p1=me), lined_up(me), heading=[goal] * 5, can_kick=[1])
    assert not k[1]
    me = (0.6, -0.05)
    goal = angle_to(me, (L, 0.0))
    _, _, k = act(players(p1=me), lined_up(me), heading=[goal + 0.45] * 5, can_kick=[1])
    assert not k[1]  # 25.8 degrees off


def test_the_east_team_never_arms_its_kick():
    """East, the goal's bearing is near +-pi: lined up from the north it is in (-pi, -pi/2), which
    no heading in [0, 2pi) is within 22.5 degrees of (raw); from the south the ball's bearing,
    near +pi, fails the "below 0.24 rad" test, so it does not charge at all."""
    for me in [(-0.6, 0.05), (-0.6, -0.05)]:
        goal = angle_to(me, (-L, 0.0))
        _, _, k = act(players(p1=me), lined_up(me, side=1), side=1, heading=[goal] * 5, can_kick=[1])
        assert not k[1]


def test_against_itself_the_west_team_cannot_shoot_beyond_the_east_teams_near_goal_line():
    """With the east team's static side the west dribbler's "near goal or near centre" veto is the
    east's: x > XMAX/2 = 0.655. At x = 0.7 it does not arm its kick, at x = 0.6 it does; against
    another team both arm."""

    def shot(x, mirror):
        t, game = team(), {}
        me = (x, -0.05)
        if mirror:
            other = team()
            t.act(view(players(p1=me), (0.0, 0.0), opp=FAR_OPP, time=0.0, statics=game))
            other.act(view(FAR_OPP, (0.0, 0.0), opp=FAR_OWN, side=1, time=0.0, statics=game))
        goal = angle_to(me, (L, 0.0))
        scene = view(players(p1=me), lined_up(me), heading=[goal] * 5, can_kick=[1], statics=game)
        return decode(t.act(scene))[2][1]

    assert not shot(0.7, mirror=True) and shot(0.6, mirror=True)
    assert shot(0.7, mirror=False) and shot(0.6, mirror=False)


# ------------------------------------------------------------------ the first step, speed
def test_first_step_sees_no_robots_and_everyone_but_the_stopper_dribbles():
    """At time 0 the sensors return no robots: every closest test holds, so the centre of the
    scene above dribbles, and the stopper, seeing no keeper, heads for the goal centre."""
    me, ball = (-0.8, 0.3), (-0.9, -0.5)
    own = players(p1=me, p2=(-0.9, -0.65), p0=(-1.2, 0.0))
    h, _, _ = act(own, ball, time=0.0)
    b = complex(*ball)
    assert same_angle(h[1], angle_to(me, move_behind(me, b, cmath.phase(b - complex(*me)))))
    assert same_angle(h[STOPPER], angle_to((-1.2, 0.0), (L, 0.0)))


def test_everyone_always_drives_at_full_speed():
    rng = np.random.default_rng(3)
    for _ in range(20):
        own = [tuple(p) for p in rng.uniform([-1.3, -0.7], [1.3, 0.7], (5, 2))]
        opp = [tuple(p) for p in rng.uniform([-1.3, -0.7], [1.3, 0.7], (5, 2))]
        _, s, _ = act(own, tuple(rng.uniform([-1.3, -0.7], [1.3, 0.7])), side=int(rng.integers(2)), opp=opp)
        assert list(s) == [1.0] * 5


# ------------------------------------------------------------------ the kernel
def test_the_compiled_kernel_does_what_its_python_source_says():
    """decide's own Python source, run by the interpreter, on random crowded scenes."""
    rng = np.random.default_rng(5)
    c = team().constants
    for _ in range(300):
        own = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
        opp = rng.uniform([-1.31, -0.7], [1.31, 0.7], (5, 2))
        if rng.random() < 0.5:  # crowd them round the ball
            own, opp = own * 0.3, opp * 0.3
        ball = rng.uniform([-0.3, -0.3], [0.3, 0.3])
        headings = rng.uniform(-math.pi, math.pi, 5)
        args = (-1.0 if rng.random() < 0.5 else 1.0, -1.0 if rng.random() < 0.5 else 1.0, rng.random() < 0.1)
        armed = rng.random(5) < 0.3
        outs, arms = [], []
        for fn in (decide, decide.py_func):
            out, a = np.empty((5, 3), dtype=np.float32), armed.copy()
            fn(own, opp, ball, headings, *args, a, L, R, c, out)
            outs.append(out)
            arms.append(a)
        np.testing.assert_array_equal(outs[0], outs[1])
        np.testing.assert_array_equal(arms[0], arms[1])
