"""Every benchmark runs, at a tiny size, and ends with its JSON line: none can rot unnoticed.
The figures are not judged here (a benchmark measures; docs/benchmarks.md says what)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
TINY = {
    "ball_statistics.py": ["--minutes", "0.05", "--workers", "1"],
    "env_throughput.py": ["--steps", "200"],
    "goalie_shots.py": ["--seeds", "1"],
    "learner_throughput.py": ["--decisions", "300"],
    "league.py": ["--play", "--seeds", "1", "--minutes", "0.05", "--workers", "1", "--resamples", "3"],
    "market_goals.py": ["--games", "2", "--minutes", "0.05", "--workers", "1"],
    "market_overhead.py": ["--steps", "100"],
    "mountain_car.py": ["--seeds", "1", "--episodes", "100"],
    "random_play.py": ["--games", "1", "--minutes", "0.02"],
    "restarts.py": ["--games", "2", "--minutes", "0.05"],
    "robustness.py": ["--games", "2", "--minutes", "0.05", "--workers", "1"],
    "round_robin.py": ["--seeds", "1", "--minutes", "0.02", "--workers", "1"],
    "soak.py": ["--steps", "100"],
    "team_decisions.py": ["--minutes", "0.02"],
    "training_designs.py": [
        *("--designs", "paper", "--games", "1", "--seeds", "1", "--minutes", "0.05"),
        *("--eval-every", "1", "--workers", "1"),
    ],
    "training_throughput.py": ["--minutes", "0.05"],
}
"""Each benchmark's arguments for a run of seconds."""
OUT = {"league.py": "--results", "training_designs.py": "--out"}
"""Benchmarks that write: the option that names where (a file or folder under the test's tmp)."""


def test_every_benchmark_has_a_tiny_run():
    assert sorted(TINY) == sorted(p.name for p in (ROOT / "benchmarks").glob("*.py"))


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(TINY))
def test_the_benchmark_runs_and_ends_with_json(name, tmp_path):
    args = list(TINY[name])
    if name in OUT:
        args += [OUT[name], str(tmp_path / ("league.jsonl" if name == "league.py" else "out"))]
    env = {**os.environ, "SDL_VIDEODRIVER": "dummy", "PYTHONPATH": str(ROOT)}
    done = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / name), *args],
        capture_output=True,
        text=True,
        env=env,
        cwd=tmp_path,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    last = done.stdout.strip().splitlines()[-1]
    assert isinstance(json.loads(last), dict), last
