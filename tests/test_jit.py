"""Compiled kernels cannot run old code: an edit of a callee in another file, or another package,
reaches every cached caller (soccer_env/jit.py)."""

from __future__ import annotations

import ast
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from soccer_env import jit

ROOT = Path(__file__).resolve().parent.parent

# the chaser's kernel (teams/simple.py) and the market's plays kernel (market/kernels.py) both
# encode headings with geometry.heading_command, a kernel of another file
PROBE = """
import numpy as np
from soccer_env import FieldConfig, make_field, make_team
from soccer_env.sensing import team_view
from market.team import MarketTeam

field = make_field(FieldConfig())
field.reset(np.random.default_rng(0))
for team in (make_team("chaser"), MarketTeam()):
    team.reset(field.config, np.random.default_rng(0))
    print(team.act(team_view(field, 0))[:, 0].round(6).tolist())
"""


NOTE = "marketsoccer: compiling kernels for these sources on first use"


def run_probe(packages: Path, cache: Path) -> tuple[list[str], str]:
    env = {**os.environ, "PYTHONPATH": str(packages), "MARKETSOCCER_CACHE_DIR": str(cache)}
    env["NUMBA_DEBUG_CACHE"] = "1"  # numba says which kernels it loaded from the cache
    out = subprocess.run(
        [sys.executable, "-c", PROBE], cwd=packages, env=env, capture_output=True, text=True, check=True
    )
    lines = [line for line in out.stdout.splitlines() if line.startswith("[")]
    results = [line for line in lines if not line.startswith("[cache]")]
    return results, out.stdout + out.stderr


@pytest.mark.slow
def test_an_edited_callee_reaches_its_cached_callers_in_other_files_and_packages(tmp_path):
    packages = tmp_path / "src"
    for package in ("soccer_env", "market"):
        shutil.copytree(ROOT / package, packages / package, ignore=shutil.ignore_patterns("__pycache__"))
    cache = tmp_path / "cache"

    first, cold = run_probe(packages, cache)
    again, log = run_probe(packages, cache)
    assert again == first
    assert "data loaded" in log  # the second run took its kernels from the cache
    assert cold.count(NOTE) == 1 and NOTE not in log  # the wait is announced once, when it comes

    geometry = packages / "soccer_env" / "geometry.py"
    source = geometry.read_text()
    edited = source.replace("return (heading + math.pi) % TAU / math.pi - 1.0", "return 0.25")
    assert edited != source
    geometry.write_text(edited)
    after, edited_log = run_probe(packages, cache)
    assert after != first and NOTE in edited_log
    assert all(value == 0.25 for line in after for value in ast.literal_eval(line))


def test_the_cache_directory_is_named_by_the_sources_of_the_field_and_the_kernels_package(tmp_path):
    here = jit.source_hash("soccer_env", "market")
    assert here == jit.source_hash("market", "soccer_env")
    assert here != jit.source_hash("soccer_env", "learners")
    assert Path(jit.cache_dir("market")).name == f"market-{here}"


def test_old_cache_directories_are_pruned_to_the_newest_few(tmp_path):
    for k in range(jit.KEEP + 3):
        old = tmp_path / f"market-{k:016x}"
        old.mkdir()
        os.utime(old, (k, k))
    (tmp_path / "soccer_env-0").mkdir()
    jit.prune(tmp_path, "market")
    kept = sorted(p.name for p in tmp_path.glob("market-*"))
    assert kept == [f"market-{k:016x}" for k in range(3, jit.KEEP + 3)]
    assert (tmp_path / "soccer_env-0").exists()  # another package's are its own
