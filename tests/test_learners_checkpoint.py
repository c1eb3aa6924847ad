"""Checkpoints: round trip, what they carry, atomic writes, and loud refusal of a mismatched agent."""

import dataclasses
import json
from importlib.metadata import version

import numpy as np
import pytest

from learners import QLambdaAgent, QLambdaConfig, TileCoder, paper_tiling
from learners import checkpoint as ckpt

CONFIG = QLambdaConfig(algorithm="peng", lambda_=0.8, epsilon=0.2)


def trained_agent(kind="paper", config=CONFIG, seed=0):
    agent = QLambdaAgent(TileCoder(paper_tiling(kind)), 4, config, rng=seed)
    rng = np.random.default_rng(seed)
    agent.begin_episode(rng.uniform(0, 1, 33))
    for _ in range(50):
        agent.step(rng.normal(), rng.uniform(0, 1, 33))
    return agent


def test_round_trip_restores_weights_and_schedule(tmp_path):
    agent = trained_agent()
    path = tmp_path / "agent.npz"
    agent.save(path)
    fresh = QLambdaAgent(TileCoder(paper_tiling("paper")), 4, CONFIG, rng=1)
    teammate = fresh.teammate(rng=2)
    fresh.load(path)
    assert np.array_equal(fresh.weights, agent.weights) and agent.weights.any()
    assert teammate.weights is fresh.weights and fresh.decisions == agent.decisions == 51
    rebuilt = QLambdaAgent.from_checkpoint(path, rng=3)
    assert rebuilt.config == CONFIG and rebuilt.coder.config == agent.coder.config
    x = np.linspace(0, 1, 33)
    assert np.array_equal(rebuilt.q_values(x), agent.q_values(x))
    greedy = QLambdaAgent.from_checkpoint(path, rng=3, config=dataclasses.replace(CONFIG, epsilon=0.0))
    assert greedy.epsilon == 0.0


def test_the_file_is_plain_numpy_and_carries_the_configuration(tmp_path):
    path = tmp_path / "agent.npz"
    trained_agent().save(path)
    with np.load(path, allow_pickle=False) as data:
        meta = json.loads(str(data["meta"]))
        assert data["weights"].shape == (TileCoder(paper_tiling("paper")).n_features, 4)
    assert meta["package_version"] == version("marketsoccer")
    assert meta["qlambda"] == dataclasses.asdict(CONFIG) and meta["n_actions"] == 4
    assert meta["tile_coder"] == json.loads(json.dumps(paper_tiling("paper").to_dict()))


def test_writes_are_atomic(tmp_path, monkeypatch):
    path = tmp_path / "agent.npz"
    agent = trained_agent()
    agent.save(path)
    before = path.read_bytes()

    def fail(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(ckpt.np, "savez", fail)
    with pytest.raises(OSError, match="disk full"):
        trained_agent(seed=5).save(path)
    assert path.read_bytes() == before and [p.name for p in tmp_path.iterdir()] == ["agent.npz"]


@pytest.mark.parametrize("other, field", [
    (lambda: QLambdaAgent(TileCoder(paper_tiling("fine")), 4, CONFIG, rng=0), r"tile_coder\.groups\[0\]\.tile_widths"),
    (lambda: QLambdaAgent(TileCoder(paper_tiling("paper")), 4, dataclasses.replace(CONFIG, lambda_=0.9), rng=0),
     r"qlambda\.lambda_: 0\.8 in the checkpoint, 0\.9 here"),
    (lambda: QLambdaAgent(TileCoder(paper_tiling("paper")), 3, CONFIG, rng=0), r"n_actions: 4 in the checkpoint, 3 here"),
])
def test_a_mismatched_agent_refuses_the_checkpoint(tmp_path, other, field):
    path = tmp_path / "agent.npz"
    trained_agent().save(path)
    agent = other()
    with pytest.raises(ValueError, match=field):
        agent.load(path)
    assert not agent.weights.any()


def test_a_checkpoint_from_before_a_new_hyperparameter_loads_with_its_default(tmp_path):
    path, old = tmp_path / "agent.npz", tmp_path / "old.npz"
    saved = trained_agent()
    saved.save(path)
    arrays, meta = ckpt.read(path)
    del meta["qlambda"]["heuristic_weight"]  # as written before HAQL existed
    ckpt.write(old, arrays, meta)
    agent = QLambdaAgent(TileCoder(paper_tiling("paper")), 4, CONFIG, rng=0)
    agent.load(old)
    assert np.array_equal(agent.weights, saved.weights)
    assert QLambdaAgent.from_checkpoint(old, rng=0).config == CONFIG
    heuristic = QLambdaAgent(TileCoder(paper_tiling("paper")), 4, dataclasses.replace(CONFIG, heuristic_weight=1.0), rng=0)
    with pytest.raises(ValueError, match=r"qlambda\.heuristic_weight: 0\.0 in the checkpoint, 1\.0 here"):
        heuristic.load(old)


def test_a_foreign_npz_is_refused(tmp_path):
    path = tmp_path / "other.npz"
    np.savez(path, weights=np.zeros(3))
    with pytest.raises(ValueError, match="'meta'"):
        QLambdaAgent.from_checkpoint(path, rng=0)


def test_extra_metadata_travels_with_the_checkpoint(tmp_path):
    agent = trained_agent()
    path = tmp_path / "agent.npz"
    agent.save(path, extra={"run": {"opponent": "riy", "games": 3}})
    assert ckpt.read(path)[1]["extra"] == {"run": {"opponent": "riy", "games": 3}}
    agent.save(path)
    assert ckpt.read(path)[1]["extra"] == {}
