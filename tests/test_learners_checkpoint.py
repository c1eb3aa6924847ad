"""Checkpoints: round trip, what they carry, atomic writes, and loud refusal of a mismatched agent
or a damaged file (every error names the file)."""

import dataclasses
import json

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
    assert "package_version" not in meta  # learners stands alone: its callers record versions in extra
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


@pytest.mark.parametrize(
    "other, field",
    [
        (
            lambda: QLambdaAgent(TileCoder(paper_tiling("fine")), 4, CONFIG, rng=0),
            r"tile_coder\.groups\[0\]\.tile_widths",
        ),
        (
            lambda: QLambdaAgent(
                TileCoder(paper_tiling("paper")), 4, dataclasses.replace(CONFIG, lambda_=0.9), rng=0
            ),
            r"qlambda\.lambda_: 0\.8 in the checkpoint, 0\.9 here",
        ),
        (
            lambda: QLambdaAgent(TileCoder(paper_tiling("paper")), 3, CONFIG, rng=0),
            r"n_actions: 4 in the checkpoint, 3 here",
        ),
    ],
)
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
    heuristic = QLambdaAgent(
        TileCoder(paper_tiling("paper")), 4, dataclasses.replace(CONFIG, heuristic_weight=1.0), rng=0
    )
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


@pytest.mark.parametrize("damage", ["empty", "cut", "garbage"])
def test_a_damaged_file_is_one_error_naming_it(tmp_path, damage):
    path = tmp_path / "agent.npz"
    trained_agent().save(path)
    data = path.read_bytes()
    path.write_bytes({"empty": b"", "cut": data[: len(data) // 2], "garbage": b"\x00\xff" * 100}[damage])
    agent = QLambdaAgent(TileCoder(paper_tiling("paper")), 4, CONFIG, rng=0)
    for load in (agent.load, lambda p: QLambdaAgent.from_checkpoint(p, rng=0), ckpt.read):
        with pytest.raises(ValueError, match=f"checkpoint {path}: unreadable"):
            load(path)
    with pytest.raises(FileNotFoundError, match=str(tmp_path / "none.npz")):
        ckpt.read(tmp_path / "none.npz")


@pytest.mark.parametrize(
    "weights, message",
    [
        (
            lambda w: np.where(np.arange(w.size).reshape(w.shape) == 7, np.nan, w),
            "1 values are NaN or infinite",
        ),
        (lambda w: np.full_like(w, np.inf), "are NaN or infinite"),
        (lambda w: w[:-1], "expected floats of shape"),
        (lambda w: w.astype(np.int64), "expected floats of shape"),
    ],
)
def test_bad_weights_are_refused_at_load(tmp_path, weights, message):
    path = tmp_path / "agent.npz"
    saved = trained_agent()
    saved.save(path)
    arrays, meta = ckpt.read(path)
    ckpt.write(path, {"weights": weights(arrays["weights"])}, meta)
    agent = QLambdaAgent(TileCoder(paper_tiling("paper")), 4, CONFIG, rng=0)
    with pytest.raises(ValueError, match=f"checkpoint {path}: weights: .*{message}"):
        agent.load(path)
    with pytest.raises(ValueError, match=message):
        QLambdaAgent.from_checkpoint(path, rng=0)
    assert not agent.weights.any()


def test_temporary_files_of_interrupted_saves_are_removed(tmp_path):
    trained_agent().save(tmp_path / "agent.npz")
    left = tmp_path / ".agent.npz.k2j3h.tmp"
    left.write_bytes(b"half a checkpoint")
    (tmp_path / "notes.tmp").write_text("not ours")
    assert ckpt.remove_temporary(tmp_path) == [left]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["agent.npz", "notes.tmp"]
