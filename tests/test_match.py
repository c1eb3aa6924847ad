"""play_match, the one function every evaluation uses, and its agreement with the env."""

import json
import subprocess
import sys

import pytest
from typer.testing import CliRunner

import soccer_env
from soccer_env import make_team, play_match

from cli.main import app


def test_same_seed_same_game_and_seeds_differ():
    a = play_match("chaser", "chaser", seed=3, max_cycles=3000)
    assert a.to_dict() == play_match("chaser", "chaser", seed=3, max_cycles=3000).to_dict()
    others = {tuple(play_match("chaser", "chaser", seed=s, max_cycles=3000).goal_times) for s in range(4, 8)}
    assert len(others) > 1


def test_chaser_beats_idle_from_either_end():
    for side in ("west", "east"):
        r = play_match("chaser", "idle", seed=1, max_cycles=6000, home_side=side)
        assert r.outcome == "W" and r.score[0] >= 3 and r.kicks[1] == 0
        assert [who for _, who in r.goal_times].count("home") == r.score[0]


@pytest.mark.parametrize("side", ["west", "east"])
def test_a_team_driving_the_env_replays_play_match(side):
    """The env with a scripted opponent, its agents driven by a scripted team from env.view(),
    plays exactly play_match's game: one field, one seeding, two faces."""
    steps = 2000
    expected = play_match("chaser", "chaser", seed=9, max_cycles=steps, home_side=side)
    env = soccer_env.parallel_env(opponent="chaser", home_side=side, max_cycles=steps)
    env.reset(seed=9)
    home = make_team("chaser")
    home.reset(env.field_config, env.home_rng)
    goals = []
    while env.agents:
        _, _, _, _, infos = env.step(dict(zip(env.agents, home.act(env.view()))))
        if infos["blue_0"]["goal"]:
            goals.append((infos["blue_0"]["time"], "home" if infos["blue_0"]["goal"] == "blue" else "away"))
    score = infos["blue_0"]["score"]
    assert (score["blue"], score["red"]) == expected.score
    assert goals == expected.goal_times


def test_on_step_sees_every_step_and_every_event():
    seen = {"steps": 0, "stalled": 0, "goals": 0}

    def watch(field, events):
        seen["steps"] += 1
        seen["stalled"] += events.ball_reset == "stalled"
        seen["goals"] += events.goal is not None

    result = play_match("chaser", "basic", seed=2, max_cycles=3000, on_step=watch)
    assert seen["steps"] == 3000
    assert seen["stalled"] == result.stalled_resets
    assert seen["goals"] == sum(result.score) > 0
    assert play_match("chaser", "basic", seed=2, max_cycles=3000) == result  # watching changes nothing


def test_bad_arguments():
    with pytest.raises(ValueError, match="home_side"):
        play_match("idle", "idle", home_side="up")
    with pytest.raises(ValueError, match="max_cycles"):
        play_match("idle", "idle", max_cycles=0)
    with pytest.raises(ValueError, match="unknown team 'zz'"):
        play_match("zz", "idle")


runner = CliRunner()


def test_cli_match_json_and_table():
    out = runner.invoke(app, ["match", "chaser", "idle", "--minutes", "2", "--seed", "1", "--json"])
    assert out.exit_code == 0, out.output
    result = json.loads(out.stdout)
    assert result["steps"] == 2400 and result["score"][0] > result["score"][1]
    table = runner.invoke(app, ["match", "chaser", "idle", "--minutes", "0.5"])
    assert table.exit_code == 0 and "outcome for chaser" in table.stdout


def test_cli_errors_are_one_line():
    out = runner.invoke(app, ["match", "chaser", "nosuch", "--minutes", "0.1"])
    assert out.exit_code == 2
    assert "unknown team 'nosuch'" in out.output and "Traceback" not in out.output


def test_cli_teams_lists_the_registry():
    out = runner.invoke(app, ["teams"])
    assert out.exit_code == 0 and "chaser" in out.stdout and "idle" in out.stdout


def test_console_script_runs_in_a_real_process():
    exe = [sys.executable, "-m", "cli.main"]
    out = subprocess.run(
        exe + ["match", "chaser", "idle", "--minutes", "0.5", "--json"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert json.loads(out.stdout)["home"] == "chaser"
    bad = subprocess.run(
        exe + ["match", "chaser", "idle", "--home-side", "north"], capture_output=True, text=True
    )
    assert bad.returncode == 2 and "home_side" in bad.stderr
