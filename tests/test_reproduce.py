"""``marketsoccer reproduce`` with tiny settings: the page, its numbers, and resuming after a kill."""

import json
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from cli.main import app
from marketql.reproduce import ReproduceConfig
from marketql.train import TrainConfig, checkpoint_path

runner = CliRunner()
ROOT = Path(__file__).resolve().parent.parent
TINY = ["--games", "2", "--minutes", "0.25", "--train-seeds", "1", "--workers", "1", "--json"]
COMPARED = (
    "table1",
    "table2",
    "significance",
    "head_to_head",
    "strongest",
    "roles",
    "training",
    "train_config",
)


def reproduce(out: Path, *args: str) -> dict:
    result = runner.invoke(
        app,
        ["reproduce", *TINY, "--out", str(out / "run"), "--docs", str(out / "docs" / "results.md"), *args],
    )
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


@pytest.mark.slow
def test_reproduce_writes_both_tables_beside_the_papers_numbers(tmp_path):
    report = reproduce(tmp_path, "--train-games", "1")
    page = (tmp_path / "docs" / "results.md").read_text()
    for paper in ("| 20-5-5 | 51:22 |", "| 20-7-3 | 51:17 |", "| 23-4-3 | 81:30 |", "| 24-4-3 | 82:19 |"):
        assert paper in page
    assert "## Table 1" in page and "## Table 2" in page and "marketsoccer reproduce --games 2" in page
    assert (tmp_path / "docs" / "img" / "marketql_learning_curve.png").stat().st_size > 0
    assert "![MarketQL learning curve](img/marketql_learning_curve.png)" in page
    for rows in (*report["table1"].values(), report["table2"]):
        assert {opp: row["games"] for opp, row in rows.items()} == {"aikhomog": 2, "riy": 2}
    assert set(report["table1"]) == {"market", "market-restart"}
    assert report["training"]["0"]["games"] == 1 and report["resumed_games"] == 0
    assert report["roles"]["both"]["all"]["decisions"] == 4 * 300 // TrainConfig().decision_interval
    assert all(0 < sig["p"] <= 1 for sig in report["significance"].values())
    assert set(report["strongest"]["marketql"]) == set(ReproduceConfig().names("strongest"))
    # Table 1 is exactly what `eval` measures for the same games
    row = report["table1"]["market"]["riy"]
    alone = runner.invoke(
        app, ["eval", "--team", "market", "--opponent", "riy", "--games", "2", "--minutes", "0.25", "--json"]
    )
    assert {k: v for k, v in json.loads(alone.stdout).items() if k in row} == {
        k: v for k, v in row.items() if k != "paper"
    }
    line = f"| RIYTeam | {row['wins']} | {row['ties']} | {row['losses']} | {row['goals_for']} | {row['goals_against']} |"
    assert line in page


def test_a_run_folder_refuses_other_options(tmp_path):
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "reproduce.json").write_text(
        json.dumps({"games": 4, "train_games": 1, "minutes": 0.25, "seed": 0, "workers": 1})
    )
    result = runner.invoke(
        app,
        [
            "reproduce",
            *TINY,
            "--train-games",
            "1",
            "--out",
            str(tmp_path / "run"),
            "--docs",
            str(tmp_path / "results.md"),
        ],
    )
    assert result.exit_code == 2 and "--games 4 (not 2)" in result.output and "Traceback" not in result.output
    assert not (tmp_path / "results.md").exists()


@pytest.mark.slow
def test_an_interrupted_reproduce_resumes_where_it_stopped(tmp_path):
    args = ["--train-games", "5"]
    exe = shutil.which("marketsoccer", path=str(Path(sys.executable).parent))
    cli_args = [
        "reproduce",
        *TINY,
        *args,
        "--out",
        str(tmp_path / "cut" / "run"),
        "--docs",
        str(tmp_path / "cut" / "docs" / "results.md"),
    ]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    # SIGKILLed right after the second training game's checkpoint: no chance to tidy up
    killed = subprocess.run(
        [
            sys.executable,
            str(ROOT / "tests" / "kill_hook.py"),
            "training=2",
            str(tmp_path / "pids"),
            *cli_args,
        ],
        capture_output=True,
        text=True,
        env=env,
    )
    assert killed.returncode == -signal.SIGKILL, killed.stderr
    checkpoints = checkpoint_path(tmp_path / "cut" / "run" / "train", 0, 0).parent
    assert [p.name for p in sorted(checkpoints.glob("games_*.npz"))] == ["games_00000.npz", "games_00002.npz"]
    again = subprocess.run([exe, *cli_args], capture_output=True, text=True, check=True)
    resumed = json.loads(again.stdout)
    assert resumed["resumed_games"] == 8  # Table 1, both teams; training went on from its checkpoint
    assert (
        resumed["resumed_training_games"] >= 2
    )  # the killed run's games (after the last checkpoint, played again)
    fresh = reproduce(tmp_path / "fresh", *args)
    assert {k: resumed[k] for k in COMPARED} == {k: fresh[k] for k in COMPARED}
    assert (
        "training games had been played by an earlier one"
        in (tmp_path / "cut" / "docs" / "results.md").read_text()
    )
