"""The marketsoccer command: through Typer's runner and as a real console script."""

import json
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import imageio.v3 as iio
import pytest
from typer.testing import CliRunner

from cli.main import app

runner = CliRunner()
ROOT = Path(__file__).resolve().parent.parent
EVAL = ["eval", "--team", "chaser", "--opponent", "idle", "--minutes", "0.5"]


def eval_json(*args):
    out = runner.invoke(app, [*EVAL, "--json", *args])
    assert out.exit_code == 0, out.output
    return json.loads(out.stdout)


def test_eval_json_is_the_papers_table():
    table = eval_json("--games", "4")
    assert table["games"] == 4 and table["wins"] + table["ties"] + table["losses"] == 4
    assert table["goals_for"] > table["goals_against"] and table["ci95"][0] <= table["mean_goal_difference"]


@pytest.mark.slow
def test_eval_parallel_equals_serial():
    assert eval_json("--games", "4", "--workers", "2") == eval_json("--games", "4")


def console_script() -> list[str]:
    exe = shutil.which("marketsoccer", path=str(Path(sys.executable).parent))
    assert exe, "the console script is installed beside the interpreter"
    return [exe]


def hooked(*args: str, kill: str, tmp_path: Path) -> None:
    """The real command, SIGKILLed by tests/kill_hook.py after ``kill`` ("games=N" or "training=N")."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    hook = [sys.executable, str(ROOT / "tests" / "kill_hook.py"), kill, str(tmp_path / "pids")]
    with (tmp_path / "hook.out").open("w") as out:
        done = subprocess.run([*hook, *args], stdout=out, stderr=out, env=env, check=False)
    assert done.returncode == -signal.SIGKILL, (tmp_path / "hook.out").read_text()


@pytest.mark.slow
def test_an_interrupted_eval_resumes_without_replaying(tmp_path):
    results = tmp_path / "games.jsonl"
    args = [*EVAL, "--games", "8", "--results", str(results), "--json"]
    hooked(*args, kill="games=3", tmp_path=tmp_path)  # killed right after the third game was saved
    assert len(results.read_text().splitlines()) == 3
    again = subprocess.run(console_script() + args, capture_output=True, text=True, check=True)
    resumed = json.loads(again.stdout)
    assert resumed["resumed"] == 3 and resumed["games"] == 8
    fresh = eval_json("--games", "8")
    assert {k: v for k, v in resumed.items() if k != "resumed"} == {
        k: v for k, v in fresh.items() if k != "resumed"
    }


def test_bad_input_is_one_clear_line():
    for args, message in [
        (["eval", "--team", "nosuch"], "unknown team 'nosuch'"),
        (["eval", "--opponent", "zz", "--team", "chaser"], "unknown team 'zz'"),
        (["watch", "chaser", "idle", "--record", "x.avi"], ".gif or .mp4"),
    ]:
        out = runner.invoke(app, args)
        assert out.exit_code == 2 and message in out.output and "Traceback" not in out.output
    out = runner.invoke(app, [*EVAL, "--games", "0"])
    assert out.exit_code == 2 and "Traceback" not in out.output


def test_watch_records_a_gif_headless(tmp_path):
    path = tmp_path / "game.gif"
    out = runner.invoke(app, ["watch", "chaser", "idle", "--minutes", "0.1", "--record", str(path)])
    assert out.exit_code == 0, out.output
    frames = iio.imread(path, index=None)
    assert frames.shape[0] == 60 and frames.shape[-1] in (3, 4)
    assert frames[0].std() > 0 and not (frames[0] == frames[-1]).all()  # a picture, and it moves


def test_help_teaches():
    out = runner.invoke(app, ["--help"])
    for command in ("eval", "match", "teams", "watch"):
        assert command in out.stdout
    assert "95% confidence interval" in runner.invoke(app, ["eval", "--help"]).stdout


def test_tournament_json_standings_and_resume(tmp_path):
    args = [
        "tournament",
        "--teams",
        "chaser,idle,basic",
        "--minutes",
        "0.25",
        "--json",
        "--results",
        str(tmp_path / "rr.jsonl"),
    ]
    first = runner.invoke(app, args)
    assert first.exit_code == 0, first.output
    standings = json.loads(first.stdout)
    assert set(standings) == {"chaser", "idle", "basic"}
    assert all(r["won"] + r["tied"] + r["lost"] == 4 for r in standings.values())
    assert len((tmp_path / "rr.jsonl").read_text().splitlines()) == 6
    again = runner.invoke(app, args)  # every game is in the file: nothing is played again
    assert json.loads(again.stdout) == standings
    bad = runner.invoke(app, ["tournament", "--teams", "chaser"])
    assert bad.exit_code == 2 and "two or more" in bad.output


def test_a_head_to_head_too_wide_for_the_terminal_is_printed_a_pairing_a_row():
    """The grid of a large league would be cut to dots on an 80-column terminal: one row a pairing
    instead, every goal count readable."""
    teams = [
        "idle",
        "chaser",
        "gotoball",
        "junteam",
        "kechze",
        "sib",
        "brian",
        "femmebots",
        "dteam",
        "random",
    ]
    out = CliRunner().invoke(
        app, ["tournament", "--teams", ",".join(teams), "--minutes", "0.05", "--workers", "1"]
    )
    assert out.exit_code == 0, out.output
    assert "a pairing a row" in out.output and "…" not in out.output
    assert "femmebots" in out.output.split("a pairing a row")[1]  # names whole, not cut
    small = CliRunner().invoke(
        app, ["tournament", "--teams", "idle,chaser", "--minutes", "0.05", "--workers", "1"]
    )
    assert small.exit_code == 0 and "a pairing a row" not in small.output  # a grid that fits stays one
