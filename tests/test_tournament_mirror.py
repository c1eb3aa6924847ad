"""Mirror games in the round robin: each team against itself once a seed, kept out of the
standings."""

import json

from typer.testing import CliRunner

from cli.main import app
from experiments.tournament import round_robin


def test_mirror_games_are_played_and_kept_apart_from_the_standings():
    teams = ["chaser", "basic"]
    plain = round_robin(teams, [0, 1], minutes=0.25)
    both = round_robin(teams, [0, 1], minutes=0.25, mirror=True)
    assert len(both.games) == len(plain.games) + 2 * len(teams)  # each team once a seed
    assert [r.__dict__ for r in both.table] == [r.__dict__ for r in plain.table]
    assert plain.mirror == {}
    for team in teams:
        own = [g for g in both.games if g.home == g.away == team]
        r = both.mirror[team]
        assert r.played == len(own) == 2 and sorted(g.seed for g in own) == [0, 1]
        assert r.goals_for + r.goals_against == sum(sum(g.score) for g in own)
        assert r.goals_per_game == sum(sum(g.score) for g in own) / 2
    assert both.to_dict()["basic"]["mirror"]["played"] == 2


def test_the_tournament_command_offers_mirror_games():
    out = CliRunner().invoke(
        app, ["tournament", "--teams", "chaser,idle", "--minutes", "0.1", "--json", "--mirror"]
    )
    assert out.exit_code == 0, out.output
    standings = json.loads(out.stdout)
    assert standings["chaser"]["won"] + standings["chaser"]["tied"] + standings["chaser"]["lost"] == 2
    assert standings["idle"]["mirror"]["played"] == 1
    assert standings["idle"]["mirror"]["goals_per_game"] == 0.0  # idle never scores
