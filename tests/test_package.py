"""The marketsoccer facade, and the env ids from a fresh process."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pettingzoo
import pytest
import tomllib

import marketsoccer

ROOT = Path(__file__).resolve().parents[1]


def test_facade_has_version_constructors_make_and_the_team_registry():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert project["tool"]["setuptools"]["dynamic"]["version"]["attr"] == "marketsoccer.__version__"
    assert marketsoccer.__version__.count(".") == 2
    assert isinstance(marketsoccer.soccer(max_cycles=5), marketsoccer.SoccerEnv)
    assert isinstance(marketsoccer.market_soccer(opponent="riy"), marketsoccer.MarketCoordinator)
    assert isinstance(marketsoccer.soccer_team(), marketsoccer.SoccerTeamEnv)
    assert {"chaser", "riy", "aikhomog", "market"} <= set(marketsoccer.list_teams())
    assert marketsoccer.make_team("market").name == "market"


@pytest.mark.parametrize(
    "env_id, api, cls",
    [
        ("Soccer-v1", None, "SoccerEnv"),
        ("marketsoccer/Soccer-v1", "aec", "SoccerEnv"),
        ("MarketSoccer-v1", None, "MarketCoordinator"),
        ("SoccerTeam-v0", None, "SoccerTeamEnv"),
    ],
)
def test_make_builds_every_env_by_id(env_id, api, cls):
    env = marketsoccer.make(env_id, api=api, max_cycles=5)
    assert type(env.unwrapped).__name__ == cls
    env.reset(seed=0)


def test_make_refuses_unknown_ids_and_apis():
    with pytest.raises(ValueError, match="unknown env id 'Soccer-v0'.*Soccer-v1"):
        marketsoccer.make("Soccer-v0")
    with pytest.raises(ValueError, match="gymnasium env"):
        marketsoccer.make("SoccerTeam-v0", api="aec")


def run(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT / "docs")


def test_fresh_process_gymnasium_imports_the_module_before_the_colon():
    out = run(
        "import gymnasium;"
        "e = gymnasium.make('marketsoccer:marketsoccer/SoccerTeam-v0', opponent='riy');"
        "print(e.reset(seed=0)[0].shape)"
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "(155,)"


def test_fresh_process_pettingzoo_needs_the_import_that_registers():
    bare = run("import pettingzoo; pettingzoo.make('parallel', 'marketsoccer/Soccer-v1')")
    assert bare.returncode != 0 and "marketsoccer" in bare.stderr  # PettingZoo has no plugin hook
    after = run(
        "import pettingzoo, marketsoccer;"
        "e = pettingzoo.make('parallel', 'marketsoccer/MarketSoccer-v1'); print(e.possible_agents)"
    )
    assert after.returncode == 0, after.stderr
    assert "blue_4" in after.stdout


def test_pettingzoo_registry_holds_both_ids():
    assert {"marketsoccer/Soccer-v1", "marketsoccer/MarketSoccer-v1"} <= set(pettingzoo.parallel_registry)
