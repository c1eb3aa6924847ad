"""The classic teams: they beat idle, keep playing, play either end alike, and replay from a seed."""

import dataclasses
import itertools

import numpy as np
import pytest

from soccer_env import FieldConfig, make_field
from soccer_env.field import EAST, WEST
from soccer_env.geometry import wrap
from soccer_env.match import play_match
from soccer_env.sensing import team_view
from soccer_env.teams import Team, list_teams, make_team
from soccer_env.teams.base import motor
from soccer_env.teams.riy import HAND_SET, RIYTeam, RIYWeights
from soccer_env.teams.skills import approach, points, slide

from experiments.tournament import round_robin

#: The scripted teams that play to win: the TeamBots league and the paper's opponents.
CLASSIC = sorted({*list_teams("classic"), *list_teams("paper")})
BASELINES = sorted(list_teams("baseline"))
FULL_GAME = 12_000
STILL_FOR = 60.0
#: Players whose rule lets them wait: DTeam's and Kechze's goalies (Kechze's centre waiter waits only
#: while the ball is far out), FemmeBotsHeteroG's goalie (level with the ball) and defender (on its
#: spot).
MAY_WAIT = {"dteam": {0}, "kechze": {0}, "femmebots": {0, 1}}
#: Goals they concede to idle, from the field's squeezed ball (the ball a robot pushes into a wall
#: or a corner leaves faster than any kick: see docs/teams.md) and, for BasicTeam, its own rule
#: (it kicks whenever it can, towards its own goal too).
# BasicTeam's rule, kick whenever you can, kicks towards its own goal too (docs/teams.md)
#: GoToBall's five drive straight at the ball from whichever side they are on (docs/teams.md): when
#: the stall rule puts the ball back on the centre spot behind them, they run it into their own goal.
AT_THE_BALL = "all five drive straight at the ball from any side: put back behind them, into their goal"
CONCEDES_TO_IDLE = {
    "basic": "kicks whenever it can, own goal included",
    "comm": "BasicTeam's rule: kicks whenever it can, own goal included",
    "gotoball": AT_THE_BALL,
}
#: Teams without opponent avoidance whose players drive on into a standing idle robot in their
#: way: SoccerBots robots do not slide, so the move is cancelled every step for the rest of the game.
PINNED = "no opponent avoidance: pinned against an idle robot (robots do not slide)"
#: AIKHomoG's two chasers, touching at the ball, each block the other's arc of 99 degrees either
#: side and swing between two headings without moving (docs/teams.md).
LOCKED = "two chasers locked at the ball, each blocking the other's free directions"
#: DTeam's blocker (player 2) drives into the opposing goalie and never backs off it (docs/teams.md,
#: DTeam: the roles);
#: BrianTeam's player 3, seed 0, swerves north into idle's player 3 beside the centre spot, its
#: move cancelled every step (SoccerBots' order; both measured on the rules of this field).
#: Two players that both take themselves for the one to play the ball head for the same spot by the
#: ball at rest on the centre spot and stop each other's moves for good (robots do not slide, and
#: idle never moves the ball): MattiHetero's and LoneForwardTeamHomoG's "closest" lets several be
#: closest; FemmeBotsHeteroG's attackers, level either side of the ball after the kick-off, both run
#: for the kick spot (docs/teams.md).
JAMMED = "two players blocking each other on their way to one spot by the ball at rest (robots do not slide)"
STANDS_AGAINST_IDLE = {
    "basic": PINNED,
    "schema": PINNED,
    "aikhomog": LOCKED,
    "dteam": "its blocker stays on the standing goalie, as the original's rule says",
    "brian": "a player pinned against an idle robot beside the centre spot (robots do not slide)",
    "comm": PINNED,
    "gotoball": "all five jammed round the ball at rest on the centre spot (robots do not slide)",
    "matti": JAMMED,
    "loneforward": JAMMED,
    "femmebots": JAMMED + "; and its centre pinned against an idle robot",
    "sib": PINNED,
    # PermHomoG, seed 0: after its goal at 4.8 s the ball waits at the centre; the players on the
    # defending and back spots stop there by rule, the goalie presses on its unreachable goal line
    # spot, and the two sent for the kick and block spots are pinned behind idle's robots (its
    # 22.5 degree swerve does not clear them)
    "perm": "players on their spots stop by rule; the rest pinned against idle robots (robots do not slide)",
    # DaveHeteroG, seed 0: within its first 10 s the offender, going round behind the ball at the
    # centre, and its marker on player 2 block each other's moves, and player 4 is pinned against
    # the idle robot it marks
    "dave": "its offender and a marker block each other by the centre spot (robots do not slide)",
}
#: BasicTeam against idle, seed 0: 1-3, with two players pinned and the rest kicking both ways.
#: CommTeam plays BasicTeam's games; GoToBall, seed 0: 1-5, conceding every 12 s (each time the
#: ball, come to rest short of idle's goal, is put back behind them) until they jam round the centre
#: spot at 65 s. DaveHeteroG 0-0, blocked by the centre spot within its first 10 s
#: (STANDS_AGAINST_IDLE).
LOSES_TO_IDLE = {
    "basic": "pinned players, and it kicks whenever it can, own goal included",
    "comm": "BasicTeam's rule: pinned players, and it kicks whenever it can, own goal included",
    "gotoball": AT_THE_BALL,
    "dave": "its offender and a marker block each other by the centre spot from its first seconds on",
}


class Recorder(Team):
    """Plays a registered team and keeps what it saw and did."""

    def __init__(self, team: str):
        self.team = make_team(team)
        self.name = self.team.name
        self.positions, self.commands = [], []

    def reset(self, config, rng):
        self.team.reset(config, rng)

    def act(self, view):
        out = self.team.act(view)
        self.positions.append(view.own_pos.copy())
        self.commands.append(out.copy())
        return out


_games = {}


def game_against_idle(team: str):
    if team not in _games:
        rec = Recorder(team)
        _games[team] = rec, play_match(rec, "idle", seed=0, max_cycles=FULL_GAME)
    return _games[team]


def longest_still(positions: np.ndarray, dt: float) -> np.ndarray:
    """(n,) the longest time each player stood still (moved under 1 mm a step), seconds."""
    moved = np.hypot(*np.diff(positions, axis=0).transpose(2, 0, 1)) > 1e-3
    longest = np.zeros(moved.shape[1])
    run = np.zeros(moved.shape[1])
    for step in moved:
        run = np.where(step, 0.0, run + 1)
        longest = np.maximum(longest, run)
    return longest * dt


def test_the_teams_are_registered():
    assert {"aikhomog", "riy", "idle", "chaser", "random"} <= set(CLASSIC + BASELINES)


def expected_failures(reasons: dict[str, str]) -> list:
    """CLASSIC, with the teams in ``reasons`` as strict expected failures."""
    return [
        pytest.param(t, marks=pytest.mark.xfail(strict=True, reason=reasons[t])) if t in reasons else t
        for t in CLASSIC
    ]


@pytest.mark.slow
@pytest.mark.parametrize("team", expected_failures(LOSES_TO_IDLE))
def test_scores_against_idle_in_a_full_game(team):
    _, result = game_against_idle(team)
    assert result.score[0] > 0
    assert result.score[0] > result.score[1]


@pytest.mark.slow
@pytest.mark.parametrize("team", expected_failures(CONCEDES_TO_IDLE))
def test_concedes_nothing_to_idle(team):
    _, result = game_against_idle(team)
    assert result.score[1] == 0


@pytest.mark.slow
@pytest.mark.parametrize("team", expected_failures(STANDS_AGAINST_IDLE))
def test_keeps_playing(team):
    rec, _ = game_against_idle(team)
    still = longest_still(np.array(rec.positions), 0.05)
    waiting = [i for i, s in enumerate(still) if s > STILL_FOR]
    assert set(waiting) <= MAY_WAIT.get(team, set()), f"stood still: {still.round(0)} s"


def test_random_team_moves_and_draws_from_its_generator():
    a, b, c = Recorder("random"), Recorder("random"), Recorder("random")
    play_match(a, "idle", seed=1, max_cycles=600)
    play_match(b, "idle", seed=1, max_cycles=600)
    play_match(c, "idle", seed=2, max_cycles=600)
    assert np.array_equal(np.array(a.commands), np.array(b.commands))
    assert not np.array_equal(np.array(a.commands), np.array(c.commands))
    assert longest_still(np.array(a.positions), 0.05).max() < STILL_FOR


def mirror_rows(rows: np.ndarray) -> np.ndarray:
    """(10, ...) per-robot rows of a scene seen from the other end: the two teams swapped."""
    return np.concatenate([rows[5:], rows[:5]])


# AIKHomoG is left out: its original orders its obstacle list in absolute terms, so the two ends
# play a scene differently (tests/test_teams_aikhomog.py)
# RIYTeam's potential fields are smooth; a team that branches on a contact distance (the chaser's
# slide) lets the mirror's last-bit rounding pick the branch, and the games part after a while
@pytest.mark.parametrize("home, away", [("riy", "riy"), ("riy", "idle")])
def test_the_mirror_image_of_a_scene_plays_the_mirror_image_game(home, away):
    """Neither end is favoured: with the kick and push noise off (SoccerBots turns both
    counter-clockwise, which a mirror reverses), a scene and its mirror image (x negated, the
    teams swapped, the update order swapped with them, which the alternate order allows) play
    mirror-image games, step for step."""
    config = FieldConfig(kick_noise=0.0, push_noise=0.0, update_order="alternate")
    rng = np.random.default_rng(2)
    a, b = make_field(config), make_field(config)
    a.reset(np.random.default_rng(0))
    b.reset(np.random.default_rng(0))
    pos = a.robot_pos + rng.uniform(-0.05, 0.05, (10, 2))
    heading = rng.uniform(-3.0, 3.0, 10)  # no robot turns through exactly pi: its sense would be a tie
    for i in range(10):
        a.place_robot(i, pos[i], heading[i])
        b.place_robot(i, mirror_rows(pos * [-1, 1])[i], mirror_rows(np.pi - heading)[i])
    a.place_ball((0.05, 0.03))
    b.place_ball((-0.05, 0.03))
    b.cycle = 1  # "alternate": the east team, here the home team, moves first
    teams = [make_team(name) for name in (home, away, home, away)]
    for team in teams:
        team.reset(config, np.random.default_rng(1))
    farthest = 0.0
    for step in range(600):
        farthest = max(farthest, abs(a.ball_pos[0]))
        np.testing.assert_allclose(
            b.robot_pos, mirror_rows(a.robot_pos * [-1, 1]), atol=1e-9, err_msg=f"step {step}"
        )
        np.testing.assert_allclose(b.ball_pos, a.ball_pos * [-1, 1], atol=1e-9, err_msg=f"step {step}")
        a.step_teams(teams[0].act(team_view(a, WEST)), teams[1].act(team_view(a, EAST)))
        b.step_teams(teams[3].act(team_view(b, WEST)), teams[2].act(team_view(b, EAST)))
    assert a.score.tolist() == b.score[::-1].tolist()
    assert farthest > 0.3  # the ball was played


@pytest.mark.parametrize("home, away", list(itertools.combinations(CLASSIC + BASELINES, 2)))
def test_a_match_replays_from_its_seed(home, away):
    runs = []
    for _ in range(2):
        rec = Recorder(home)
        runs.append((rec, play_match(rec, away, seed=7, max_cycles=300, home_side="east")))
    (a, first), (b, second) = runs
    assert first.to_dict() == second.to_dict()
    assert np.array_equal(np.array(a.positions), np.array(b.positions))
    assert np.array_equal(np.array(a.commands), np.array(b.commands))


def test_riy_weights_are_one_frozen_parameter_object():
    with pytest.raises(dataclasses.FrozenInstanceError):
        RIYWeights().target = 2.0
    timid = RIYTeam(RIYWeights(target=0.0, mates=0.0, opponents=0.0, walls=0.0))
    assert play_match(timid, "idle", seed=0, max_cycles=600).score == (0, 0)  # no pull, no play
    assert play_match("riy", "idle", seed=0, max_cycles=1200).score[0] > 0


def test_riy_plays_the_tuned_weights_and_riy_hand_the_hand_set_ones():
    assert make_team("riy").weights == RIYWeights() != HAND_SET
    assert make_team("riy-hand").weights == HAND_SET
    assert make_team("riy-hand", weights=RIYWeights()).weights == RIYWeights()  # given weights win
    tuned, hand = (play_match(t, "idle", seed=0, max_cycles=1200) for t in ("riy", "riy-hand"))
    assert tuned.to_dict() != hand.to_dict()


@pytest.mark.slow
def test_round_robin_in_processes_matches_serial():
    teams = ["aikhomog", "basic", "idle"]
    serial = round_robin(teams, [0], minutes=0.25, workers=1)
    parallel = round_robin(teams, [0], minutes=0.25, workers=2)
    assert serial.to_dict() == parallel.to_dict()
    assert [g.to_dict() for g in serial.games] == [g.to_dict() for g in parallel.games]
    assert len(serial.games) == 3 * 2  # every pair from both ends
    for r in serial.table:
        assert r.played == 4
    assert sum(r.goals_for for r in serial.table) == sum(r.goals_against for r in serial.table)
    h2h = serial.head_to_head
    assert h2h["aikhomog"]["idle"].goals_for == h2h["idle"]["aikhomog"].goals_against


def test_the_chasers_kernel_gives_the_commands_of_its_skills():
    """ChaserTeam decides in one numba kernel; its readable form is the skills' composition."""
    config = FieldConfig()
    team = make_team("chaser")
    team.reset(config, np.random.default_rng(0))
    field = make_field(config)
    field.reset(np.random.default_rng(0))
    rng = np.random.default_rng(7)
    for _ in range(200):
        # crowd the robots round the ball so approach's branches and the slide all come up
        field.robot_pos[:] = rng.uniform(-0.3, 0.3, (10, 2))
        field.heading[:] = rng.uniform(-np.pi, np.pi, 10)
        field.ball_pos[:] = rng.uniform(-0.1, 0.1, 2)
        for side in (WEST, EAST):
            view = team_view(field, side)
            view.can_kick[:] = rng.random(5) < 0.5
            goal = complex(config.half_length, 0.0)
            pos = points(view.own_pos)
            target = approach(pos, complex(*view.ball), goal, config.robot_radius)
            robots = np.concatenate([pos, points(view.opp_pos)])
            gap = config.max_speed * config.dt
            heading = slide(pos, np.angle(target - pos), robots, config.robot_radius, gap)
            facing_goal = np.abs(wrap(view.own_heading - np.angle(goal - pos)))
            expected = motor(heading, np.ones(5), view.can_kick & (facing_goal < np.pi / 4))
            np.testing.assert_allclose(team.act(view), expected, atol=1e-6)
