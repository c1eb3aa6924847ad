"""Many games: parallel equals serial, resume without replaying, a crash costs only its game, a
damaged results file costs only its bad lines, and no worker outlives its parent."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from experiments.pool import check_ray_address
from experiments.runner import GameSpec, play_game, run_games

ROOT = Path(__file__).resolve().parent.parent

SHORT = 600  # 30 s games: the runner is under test here, not the teams


def specs(n=6):
    return [
        GameSpec(
            "chaser",
            "idle" if s % 2 else "chaser",
            seed=s,
            home_side=("west", "east")[s % 2],
            max_cycles=SHORT,
        )
        for s in range(n)
    ]


def crashing_game(spec: GameSpec):
    """Kills its worker process the first time it sees seed 3 (or always, for seed 4)."""
    marker = Path(os.environ["MARKETSOCCER_TEST_MARKER"])
    if spec.seed == 4:
        os._exit(1)
    if spec.seed == 3 and not marker.exists():
        marker.touch()
        os._exit(1)
    return play_game(spec)


def raising_game(spec: GameSpec):
    if spec.seed == 2:
        raise RuntimeError("a bug in one team")
    return play_game(spec)


def test_parallel_equals_serial():
    serial = run_games(specs(), workers=1)
    parallel = run_games(specs(), workers=2)
    assert [r.to_dict() for r in serial.results] == [r.to_dict() for r in parallel.results]
    assert not serial.failed and not parallel.failed


def test_interrupted_run_resumes_without_replaying(tmp_path):
    path = tmp_path / "games.jsonl"
    first = run_games(specs()[:3], results_path=path)
    assert len(path.read_text().splitlines()) == 3
    with path.open("a") as f:
        f.write('{"key": "cut short by a cra')  # a crash in the middle of writing a line
    played, heard = [], []

    def counted(spec):
        played.append(spec.seed)
        return play_game(spec)

    again = run_games(
        specs(), results_path=path, game=counted, on_result=lambda spec, r: heard.append(spec.seed)
    )
    assert again.resumed == 3 and sorted(played) == [3, 4, 5] and sorted(heard) == list(range(6))
    assert [r.to_dict() for r in again.results[:3]] == [r.to_dict() for r in first.results]
    assert [r.to_dict() for r in again.results] == [r.to_dict() for r in run_games(specs()).results]
    keys = [json.loads(line)["key"] for line in path.read_text().splitlines() if line.endswith("}")]
    assert len(keys) == len(set(keys)) == 6


@pytest.mark.slow
def test_a_dead_worker_costs_only_its_game(tmp_path, monkeypatch):
    monkeypatch.setenv("MARKETSOCCER_TEST_MARKER", str(tmp_path / "crashed"))
    report = run_games(specs(), workers=2, game=crashing_game, retries=1)
    by_seed = {spec.seed: r for spec, r in zip(specs(), report.results)}
    assert by_seed[4] is None and list(report.failed) == [specs()[4].key]
    assert all(by_seed[s] is not None for s in (0, 1, 2, 3, 5))
    assert report.retried[specs()[3].key] >= 1  # replayed after its worker died, then it finished
    assert by_seed[3].to_dict() == play_game(specs()[3]).to_dict()


def test_an_exception_is_retried_then_reported_serially_too():
    report = run_games(specs(4), workers=1, game=raising_game, retries=2)
    assert report.results[2] is None and "a bug in one team" in report.failed[specs(4)[2].key]
    assert all(report.results[i] is not None for i in (0, 1, 3))


@pytest.mark.slow
def test_ray_runs_the_same_games():
    """Against a local Ray instance (the optional extra marketsoccer[ray], part of the test extras)."""
    import ray

    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        report = run_games(specs(4), ray_address="auto")
    finally:
        ray.shutdown()
    assert [r.to_dict() for r in report.results] == [r.to_dict() for r in run_games(specs(4)).results]


def damaged(lines: list[bytes], kind: str) -> tuple[list[bytes], int]:
    """The results file's lines with one damage; the line number (1-based) that is bad."""
    row = json.loads(lines[1])
    if kind == "missing field":
        del row["result"]["kicks"]
    elif kind == "extra field":
        row["result"]["colour"] = "blue"
    elif kind.startswith("score "):
        row["result"]["score"] = json.loads(kind[len("score ") :])
    elif kind == "goal times that are not the score's":
        row["result"]["goal_times"] = []
        row["result"]["score"] = [3, 0]
    edited = json.dumps(row).encode()
    return {
        "garbage": ([lines[0], b"no game here", *lines[1:]], 2),
        "blank": ([lines[0], b"", *lines[1:]], 2),
        "binary": ([lines[0], b"\x00\x9f\xff\xfe", *lines[1:]], 2),
        "cut mid-file": ([lines[0], lines[1][: len(lines[1]) // 2], lines[2]], 2),
        "missing field": ([lines[0], edited, lines[2]], 2),
        "extra field": ([lines[0], edited, lines[2]], 2),
    }.get(kind, ([lines[0], edited, lines[2]], 2))


VALUES = ['score "ab"', "score [1]", "score [null, null]", "score [1e308, NaN]", "score [-5, 2]"]


@pytest.mark.parametrize(
    "kind",
    ["garbage", "blank", "binary", "cut mid-file", "missing field", "extra field", *VALUES]
    + ["goal times that are not the score's"],
)
def test_a_damaged_results_line_is_skipped_and_its_game_replayed(tmp_path, kind):
    path = tmp_path / "games.jsonl"
    run_games(specs()[:3], results_path=path)
    lines, bad = damaged(path.read_bytes().splitlines(), kind)
    path.write_bytes(b"".join(line + b"\n" for line in lines))
    played = []

    def counted(spec):
        played.append(spec.seed)
        return play_game(spec)

    again = run_games(specs(4), results_path=path, game=counted)
    lost = [] if kind in ("garbage", "blank", "binary") else [1]
    assert sorted(played) == sorted(lost + [3]) and again.resumed == 4 - len(played)
    assert len(again.skipped) == 1 and f"{path} line {bad}: " in again.skipped[0]
    assert "played again" in again.skipped[0]
    assert [r.to_dict() for r in again.results] == [r.to_dict() for r in run_games(specs(4)).results]
    kept = path.read_bytes().splitlines()
    assert kept[: len(lines)] == lines  # nothing that was there is lost, the bad line included
    assert len(kept) == len(lines) + len(played)


def test_a_line_that_holds_another_games_result_is_not_taken_for_its_game(tmp_path):
    path = tmp_path / "games.jsonl"
    run_games(specs()[:2], results_path=path)
    lines = path.read_bytes().splitlines()
    row = json.loads(lines[1])
    row["result"]["seed"] = 7  # a line copied from another game under this game's key
    path.write_bytes(lines[0] + b"\n" + json.dumps(row).encode() + b"\n")
    again = run_games(specs(2), results_path=path)
    assert again.resumed == 1 and "holds another game's result" in again.skipped[0]
    assert again.results[1].to_dict() == run_games(specs(2)).results[1].to_dict()


def test_a_cut_last_line_is_removed_and_a_whole_one_without_newline_kept(tmp_path):
    path = tmp_path / "games.jsonl"
    run_games(specs()[:2], results_path=path)
    text = path.read_bytes()
    path.write_bytes(text[:-1])  # the second line lost only its newline
    again = run_games(specs(3), results_path=path)
    assert again.resumed == 2 and not again.skipped
    assert [json.loads(line)["spec"]["seed"] for line in path.read_bytes().splitlines()] == [0, 1, 2]


@pytest.mark.parametrize(
    "where, message",
    [
        (lambda tmp: tmp, "is a folder: expected a file"),
        (lambda tmp: tmp / "afile" / "games.jsonl", "afile is a file, not a folder"),
        (lambda tmp: Path("/proc/marketsoccer-test/games.jsonl"), "cannot be written"),
    ],
)
def test_an_unwritable_results_file_fails_before_any_game(tmp_path, where, message):
    (tmp_path / "afile").write_text("")
    played = []
    with pytest.raises(ValueError, match=f"results file {where(tmp_path)}.*{message}"):
        run_games(specs(2), results_path=where(tmp_path), game=lambda spec: played.append(spec))
    assert played == []


def test_an_unreachable_ray_address_fails_at_once_naming_it():
    with pytest.raises(RuntimeError, match="no Ray cluster answers at 127.0.0.1:1"):
        run_games(specs(1), ray_address="127.0.0.1:1")
    with pytest.raises(ValueError, match="'nowhere'"):
        check_ray_address("nowhere")


def state(pid: int) -> str | None:
    """A process's state letter (Z: dead, not yet reaped), or None when it is gone."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return None


def wait_dead(pids: list[int], limit: float = 60.0) -> list[int]:
    """The processes of ``pids`` still alive after up to ``limit`` seconds of waiting."""
    deadline = time.monotonic() + limit
    while time.monotonic() < deadline and any(state(p) not in (None, "Z") for p in pids):
        time.sleep(0.1)
    return [p for p in pids if state(p) not in (None, "Z")]


def python_env() -> dict:
    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}


@pytest.mark.parametrize(
    "command",
    [
        [
            "games=1",
            "eval",
            "--team",
            "chaser",
            "--opponent",
            "idle",
            "--games",
            "6",
            "--minutes",
            "0.5",
            "--workers",
            "2",
        ],
        ["training=2", "train", "--games", "6", "--minutes", "0.05", "--workers", "2", "--eval-games", "0"],
    ],
)
def test_workers_die_with_their_parent_under_kill_9(tmp_path, command):
    where, *args = command
    if args[0] == "train":
        args += ["--out", str(tmp_path / "run")]
    pids = tmp_path / "pids"
    with (tmp_path / "out").open("w") as out:  # not a pipe: a surviving worker would hold it open
        proc = subprocess.run(
            [sys.executable, str(ROOT / "tests" / "kill_hook.py"), where, str(pids), *args],
            stdout=out,
            stderr=out,
            env=python_env(),
        )
    assert proc.returncode == -signal.SIGKILL, (tmp_path / "out").read_text()
    children = [int(p) for p in pids.read_text().split()]
    assert len(children) >= 2  # the two workers (and multiprocessing's resource tracker)
    assert wait_dead(children) == []


def test_a_worker_whose_parent_is_gone_exits(tmp_path):
    """The watcher thread alone (as on systems without prctl): the parent exits, the worker follows."""
    worker = (
        "import sys, time; from experiments.pool import die_with_parent; sys.platform = 'other'; "
        "die_with_parent(int(sys.argv[1])); print('ready', flush=True); time.sleep(120)"
    )
    parent = (
        "import os, subprocess, sys; "
        f"p = subprocess.Popen([sys.executable, '-c', {worker!r}, str(os.getpid())], "
        "stdout=subprocess.PIPE); "
        "assert p.stdout.readline() == b'ready\\n'; print(p.pid, flush=True)"
    )
    out = subprocess.run(
        [sys.executable, "-c", parent], capture_output=True, text=True, env=python_env(), check=True
    )
    assert wait_dead([int(out.stdout)]) == []


def worker_pid(_):
    return os.getpid()


def test_workers_are_kept_from_one_run_to_the_next():
    """A training's rounds reuse the processes (no spawn and kernel load a round); a death in one
    run costs the next nothing."""
    from experiments.pool import Task, Workers

    with Workers(2) as workers:
        first = {done.value for done in workers.run(Task(str(i), worker_pid, (i,)) for i in range(6))}
        second = {done.value for done in workers.run(Task(str(i), worker_pid, (i,)) for i in range(6))}
        assert first & second and os.getpid() not in first
        dead = list(workers.run([Task("dies", os._exit, (1,))]))
        assert [type(done.value).__name__ for done in dead] == ["Failure"]
        after = list(workers.run(Task(str(i), worker_pid, (i,)) for i in range(2)))
        assert all(isinstance(done.value, int) for done in after)
