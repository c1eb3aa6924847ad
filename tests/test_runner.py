"""Many games: parallel equals serial, resume without replaying, a crash costs only its game."""

import json
import os
from pathlib import Path

import pytest

from soccer_env.runner import GameSpec, play_game, run_games

SHORT = 600  # 30 s games: the runner is under test here, not the teams


def specs(n=6):
    return [GameSpec("chaser", "idle" if s % 2 else "chaser", seed=s, home_side=("west", "east")[s % 2],
                     max_cycles=SHORT) for s in range(n)]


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
    played = []
    again = run_games(specs(), results_path=path, on_result=lambda spec, r: played.append(spec.seed))
    assert again.resumed == 3 and sorted(played) == [3, 4, 5]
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
