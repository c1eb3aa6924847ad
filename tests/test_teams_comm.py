"""CommTeam: BasicTeam's source plus messages that no decision reads (docs/teams.md, CommTeam)."""

import numpy as np
from scenes import CONFIG, view

from soccer_env.match import play_match
from soccer_env.teams import Team, list_teams, make_team
from soccer_env.teams.basic import BasicTeam
from soccer_env.teams.comm import CommTeam


class Recorder(Team):
    """Every command a team gave in a game."""

    def __init__(self, team):
        self.team, self.name, self.commands = team, team.name, []

    def reset(self, config, rng):
        self.team.reset(config, rng)

    def act(self, view):
        out = self.team.act(view)
        self.commands.append(out.copy())
        return out


def test_it_is_registered_as_a_classic_team_of_its_own():
    assert isinstance(make_team("comm"), CommTeam) and make_team("comm").name == "comm"
    assert list_teams("classic")["comm"].startswith("CommTeam:")


def test_it_plays_basicteams_games_move_for_move():
    """The original league has CommTeam and BasicTeam lose to SchemaDemo by the same scores, move for
    move: its messages ("3 can kick", sent by player 3 to robot 2 when it can kick, and printed by
    whoever receives them) change no decision."""
    for side in ("west", "east"):
        runs = []
        for team in (CommTeam(), BasicTeam()):
            rec = Recorder(team)
            runs.append((rec, play_match(rec, "schema", seed=3, max_cycles=1500, home_side=side)))
        (comm, a), (basic, b) = runs
        assert a.score == b.score and a.kicks == b.kicks
        assert np.array_equal(np.array(comm.commands), np.array(basic.commands))


def test_a_fresh_team_decides_as_basicteam_on_random_scenes():
    rng = np.random.default_rng(2)
    comm, basic = CommTeam(), BasicTeam()
    for t in (comm, basic):
        t.reset(CONFIG, np.random.default_rng(0))
    for _ in range(50):
        own = [tuple(p) for p in rng.uniform([-1.3, -0.7], [1.3, 0.7], (5, 2))]
        scene = view(own, tuple(rng.uniform([-1.3, -0.7], [1.3, 0.7])), side=int(rng.integers(2)))
        np.testing.assert_array_equal(comm.act(scene), basic.act(scene))
