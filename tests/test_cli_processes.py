"""The command as an operator meets it, in real processes: a worker killed mid-training, Ctrl-C,
special files and addresses that do not answer, bounds on what a command may start or keep, and
one error line for every refusal (docs/training.md, "When something goes wrong")."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from stops import Interrupted, stop_after
from typer.testing import CliRunner

from cli.main import app
from marketql.train import TrainConfig, checkpoint_path, checkpoints, train

ROOT = Path(__file__).resolve().parent.parent
runner = CliRunner()
EVAL = ["eval", "--team", "chaser", "--opponent", "idle", "--minutes", "0.25", "--games", "2"]


def cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "cli.main", *map(str, args)]


def environment() -> dict:
    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}


def children(pid: int) -> list[int]:
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            found.append(int(stat.parent.name))
    return found


def wait_for(condition, limit: float = 120.0) -> None:
    deadline = time.monotonic() + limit
    while not condition():
        assert time.monotonic() < deadline, "the condition never came"
        time.sleep(0.05)


# ---------------------------------------------------------------------- a worker killed in training
@pytest.mark.slow
def test_a_worker_killed_mid_training_costs_only_a_replay(tmp_path):
    """kill -9 of a worker while a round is in flight: the round's games are played again on fresh
    workers, the run finishes, and its weights are those of a run nobody disturbed."""
    out = tmp_path / "run"
    args = ["train", "--out", out, "--games", 4, "--seeds", 1, "--round-games", 2, "--minutes", 0.5]
    proc = subprocess.Popen(
        cli(*args, "--workers", 2, "--eval-games", 0, "--json"),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=environment(),
    )
    # the two workers and multiprocessing's resource tracker
    wait_for(lambda: len(children(proc.pid)) >= 3 and (out / "seed_0" / "checkpoints").is_dir())
    workers = [
        p for p in children(proc.pid) if "resource_tracker" not in Path(f"/proc/{p}/cmdline").read_text()
    ]
    os.kill(workers[0], signal.SIGKILL)
    stdout, stderr = proc.communicate(timeout=300)
    assert proc.returncode == 0, stderr
    assert "Traceback" not in stderr and json.loads(stdout)["games"] == 4
    fresh = tmp_path / "fresh"
    train(TrainConfig(games=4, seeds=1, round_games=2, minutes=0.5, eval_games=0), fresh, processes=1)
    with np.load(checkpoint_path(out, 0, 4)) as a, np.load(checkpoint_path(fresh, 0, 4)) as b:
        np.testing.assert_array_equal(a["weights"], b["weights"])


# ---------------------------------------------------------------------- Ctrl-C
@pytest.mark.slow
def test_ctrl_c_says_what_was_kept_and_how_to_resume(tmp_path):
    results = tmp_path / "games.jsonl"
    proc = subprocess.Popen(
        cli(
            "eval",
            "--team",
            "chaser",
            "--opponent",
            "idle",
            "--games",
            40,
            "--minutes",
            1,
            "--workers",
            2,
            "--results",
            results,
        ),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=environment(),
        start_new_session=True,  # its own process group, as a terminal's job is
    )
    wait_for(lambda: results.exists() and results.read_text().count("\n") >= 2)
    os.killpg(proc.pid, signal.SIGINT)  # what a terminal sends on Ctrl-C: the workers get it too
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130
    assert f"interrupted: {results} holds the games played; run the same command again to resume" in " ".join(
        stderr.split()
    )
    assert "Traceback" not in stderr and "KeyboardInterrupt" not in stderr


# ---------------------------------------------------------------------- special files and addresses
@pytest.mark.parametrize("path", ["/dev/zero", "/dev/full", "/dev/null", "fifo"])
def test_a_special_file_as_results_is_one_line_naming_it(tmp_path, path):
    if path == "fifo":
        path = tmp_path / "fifo"
        os.mkfifo(path)
    started = time.monotonic()
    refused = runner.invoke(app, [*EVAL, "--results", str(path)])
    assert time.monotonic() - started < 30
    assert refused.exit_code == 2 and str(path) in refused.output and "regular file" in refused.output
    assert len(refused.output.strip().splitlines()) == 1


@pytest.fixture
def silent_service():
    """A TCP port where something listens and accepts, but never speaks Ray."""
    server = socket.create_server(("127.0.0.1", 0))
    accepted = []
    stop = threading.Event()

    def serve():
        server.settimeout(0.2)
        while not stop.is_set():
            try:
                accepted.append(server.accept()[0])
            except OSError:
                continue

    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    yield f"127.0.0.1:{server.getsockname()[1]}"
    stop.set()
    thread.join()
    for conn in accepted:
        conn.close()
    server.close()


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["a silent service", "ray:// nobody"])
def test_a_ray_address_that_does_not_answer_is_one_line_within_30_s(kind, silent_service):
    address = silent_service if kind == "a silent service" else "ray://127.0.0.1:1"
    started = time.monotonic()
    refused = subprocess.run(
        cli(*EVAL, "--ray-address", address), capture_output=True, text=True, env=environment()
    )
    assert time.monotonic() - started < 30 + 15  # 30 s for Ray, the rest for starting Python and Ray
    assert refused.returncode == 2 and address in refused.stderr and "Traceback" not in refused.stderr
    ours = [
        line for line in refused.stderr.strip().splitlines() if not line.startswith("marketsoccer: compiling")
    ]
    assert len(ours) == 1, refused.stderr


# ---------------------------------------------------------------------- bounds
def test_more_workers_than_the_machine_holds_is_one_note(tmp_path):
    cores = os.cpu_count() or 1
    done = runner.invoke(app, [*EVAL, "--workers", str(cores + 7), "--json"])
    assert done.exit_code == 0, done.output
    assert f"--workers {cores + 7}: {cores + 7} workers asked" in done.output and "started" in done.output


def test_a_long_series_is_read_as_it_is_played():
    """play_games takes specs from its iterable only as games finish: a series of any length
    costs the games in flight, not a list of all of them."""
    from experiments.runner import GameSpec, play_games

    taken = []

    def specs():
        for seed in range(10**12):
            taken.append(seed)
            yield GameSpec("chaser", "idle", seed=seed, max_cycles=20)

    stream = play_games(specs(), workers=1)
    first = [next(stream) for _ in range(3)]
    assert [f.spec.seed for f in first] == [0, 1, 2] and len(taken) <= 4


def test_training_keeps_only_the_newest_checkpoints_and_the_curves(tmp_path):
    config = TrainConfig(
        games=7, seeds=1, round_games=1, minutes=0.05, eval_games=0, eval_every=3, keep_checkpoints=2
    )
    train(config, tmp_path / "run")
    kept = [int(p.stem.split("_")[1]) for p in checkpoints(tmp_path / "run", 0)]
    assert kept == [0, 3, 6, 7]  # the curve's points 0, 3, 6 and 7; the newest two, 6 and 7


# ---------------------------------------------------------------------- one error style
@pytest.mark.parametrize(
    "args, message",
    [
        ([*EVAL, "--games", "0"], "--games: expected a whole number >= 1 and <= 1e+12, got 0"),
        ([*EVAL[:-4], "--minutes", "nan", "--games", "2"], "--minutes: expected"),
        ([*EVAL, "--workers", "0"], "--workers: expected a whole number >= 1 and <= 4096, got 0"),
        (["train", "--minutes", "1e-9"], "TrainConfig.minutes: expected a finite number >= 0.05"),
        (["train", "--opponents", "nosuch"], "unknown team 'nosuch'"),
    ],
)
def test_every_refusal_is_one_error_line(tmp_path, args, message):
    refused = runner.invoke(app, [*args, *(["--out", str(tmp_path / "run")] if args[0] == "train" else [])])
    assert refused.exit_code == 2 and message in refused.output, refused.output
    lines = refused.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), refused.output
    assert not (tmp_path / "run").exists()  # nothing written for a run that never started


def test_a_damaged_metrics_line_names_the_file_and_the_way_out(tmp_path):
    run = tmp_path / "run"
    config = TrainConfig(games=3, seeds=1, round_games=1, minutes=0.05, eval_games=0)
    with pytest.raises(Interrupted):
        train(config, run, on_game=stop_after(2))
    metrics = run / "seed_0" / "metrics.jsonl"
    metrics.write_text(metrics.read_text().splitlines()[0] + "\n{garbage\n")
    refused = runner.invoke(app, ["train", "--resume", "--out", str(run)])
    assert refused.exit_code == 2
    assert f"{metrics} line 2 is damaged: delete the line" in " ".join(refused.output.split())
