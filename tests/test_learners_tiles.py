"""Tile coder: ranges, one index per tiling and group, flooring, generalisation, wrap, stable hashing."""

import subprocess
import sys

import numpy as np
import pytest

from learners import StateLayout, TileCoder, TileCoderConfig, TilingGroup, paper_tiling, per_variable_tiling
from learners.kernels import NUMBA

BACKENDS = ["numpy"] + (["numba"] if NUMBA is not None else [])


def hashed_config(memory=64):
    return TileCoderConfig(
        n_inputs=4,
        groups=(
            TilingGroup(
                variables=(0, 1, 2, 3),
                tile_widths=(0.5,) * 4,
                low=(-2.0,) * 4,
                high=(2.0,) * 4,
                tilings=16,
                memory=memory,
            ),
            TilingGroup(variables=(1,), tile_widths=(1.0,), low=(-2.0,), high=(2.0,), tilings=4),
        ),
    )


def paper_inputs(rng, n):
    layout = StateLayout()
    x = np.empty((n, layout.n_inputs))
    x[:, layout.distances] = rng.uniform(-0.5, 5.0, (n, len(layout.distances)))  # some outside [0, 3.2]
    x[:, layout.angles] = rng.uniform(-np.pi, np.pi, (n, len(layout.angles)))
    x[:, layout.costs] = rng.uniform(0.0, 30.0, (n, len(layout.costs)))
    x[:, layout.categories] = rng.integers(0, layout.n_categories, (n, len(layout.categories)))
    return x


@pytest.fixture(params=BACKENDS)
def backend(request):
    return request.param


@pytest.mark.parametrize("kind", ["paper", "fine"])
def test_indices_in_range_and_one_per_tiling_of_every_group(kind, backend):
    coder = TileCoder(paper_tiling(kind), backend=backend)
    x = paper_inputs(np.random.default_rng(0), 500)
    idx = np.array([coder.indices(row) for row in x])
    assert idx.shape == (500, sum(g.tilings for g in coder.config.groups)) == (500, coder.n_active)
    assert idx.min() >= 0 and idx.max() < coder.n_features
    # each row of the active set (one tiling of one group) owns its indices: no two rows ever share one
    owner = {}
    for r in range(coder.n_active):
        for i in np.unique(idx[:, r]):
            assert owner.setdefault(i, r) == r
    # and each row is a real partition, not one constant tile
    assert all(len(np.unique(idx[:, r])) > 1 for r in range(coder.n_active - 1))


def test_preset_sizes_and_the_papers_bands():
    paper, fine = TileCoder(paper_tiling("paper")), TileCoder(paper_tiling("fine"))
    assert paper.n_active == 12 + 8 + 1 and fine.n_active == 12 * 8 + 8 * 8 + 1
    base = np.zeros(33)

    def ball_tile(r, theta):
        x = base.copy()
        x[0], x[1] = r, theta
        return paper.indices(x)[0]

    bands = [ball_tile(r, 0.3) for r in (0.1, 0.7, 0.9, 1.7, 2.5, 3.2, 9.0)]
    assert bands[0] == bands[1] != bands[2] != bands[3] != bands[4]  # CLOSE, NEAR, FAR, TOO FAR
    assert bands[4] == bands[5] == bands[6]  # TOO FAR is open-ended
    quadrants = [ball_tile(1.0, a) for a in (0.1, 1.5, 1.6, 3.1, -3.1, -1.6, -1.5, -0.1)]
    assert quadrants[0] == quadrants[1] and quadrants[2] == quadrants[3] and quadrants[4] == quadrants[5]
    assert len(set(quadrants)) == 4
    categories = []
    for k in range(4):
        x = base.copy()
        x[32] = k
        categories.append(paper.indices(x)[-1])
    assert len(set(categories)) == 4


def test_layout_is_checked():
    with pytest.raises(ValueError, match="angles"):
        StateLayout(angles=(1, 3))
    with pytest.raises(ValueError, match="layout"):
        StateLayout(costs=tuple(range(24, 33)))
    with pytest.raises(ValueError, match="kind"):
        paper_tiling("coarse")


@pytest.mark.parametrize("memory", [None, 1 << 20])
def test_negative_inputs_floor(memory, backend):
    group = TilingGroup(
        variables=(0,), tile_widths=(1.0,), low=(-4.0,), high=(4.0,), tilings=1, memory=memory
    )
    coder = TileCoder(TileCoderConfig(n_inputs=1, groups=(group,)), backend=backend)
    tile = {v: coder.indices(np.array([v]))[0] for v in (-1.5, -1.0, -0.9, -0.5, -0.01, 0.0, 0.5)}
    assert tile[-1.0] == tile[-0.9] == tile[-0.5] == tile[-0.01]  # [-1, 0) is one tile
    assert tile[-0.01] != tile[0.0] == tile[0.5]
    assert tile[-1.5] != tile[-1.0]


def test_nearby_inputs_share_most_tiles_and_distant_ones_few(backend):
    coder = TileCoder(paper_tiling("fine"), backend=backend)
    rng = np.random.default_rng(1)
    x = paper_inputs(rng, 200)
    x[:, StateLayout().distances] = rng.uniform(0.0, 3.0, (200, 12))
    x[:, StateLayout().costs] = rng.uniform(0.0, 19.0, (200, 8))
    near = x.copy()
    near[:, :32] += 0.01  # a fiftieth of the narrowest tile
    shared_near = np.mean([np.isin(coder.indices(a), coder.indices(b)).mean() for a, b in zip(x, near)])
    shared_far = np.mean([np.isin(coder.indices(a), coder.indices(b)).mean() for a, b in zip(x, x[::-1])])
    assert shared_near > 0.9 and shared_far < 0.3


def test_angles_wrap_around(backend):
    group = TilingGroup(
        variables=(0,), tile_widths=(np.pi / 4,), low=(-np.pi,), high=(np.pi,), tilings=8, wrap=(True,)
    )
    coder = TileCoder(TileCoderConfig(n_inputs=1, groups=(group,)), backend=backend)
    at = lambda a: coder.indices(np.array([a]))  # noqa: E731
    assert np.array_equal(at(np.pi), at(-np.pi))
    assert np.array_equal(at(0.5), at(0.5 + 2 * np.pi))
    assert np.isin(at(np.pi - 0.01), at(-np.pi + 0.01)).mean() >= 0.75
    assert coder.n_features == 8 * 8
    with pytest.raises(ValueError, match="whole number"):
        TilingGroup(variables=(0,), tile_widths=(1.0,), low=(-np.pi,), high=(np.pi,), wrap=(True,))


def test_hashing_stays_in_memory_and_agrees_between_backends_and_batches():
    config = hashed_config(memory=64)
    x = np.random.default_rng(2).uniform(-3, 3, (300, 4))
    batch = TileCoder(config, backend="numpy").indices(x)
    assert batch.shape == (300, 20)
    assert batch[:, :16].min() >= 0 and batch[:, :16].max() < 64 and batch[:, 16:].min() >= 64
    assert (np.array([len(set(row[:16])) for row in batch]) < 16).any()  # a small memory does collide
    for backend in BACKENDS:
        coder = TileCoder(config, backend=backend)
        assert coder.repeats_possible
        assert np.array_equal(np.array([coder.indices(row) for row in x]), batch)


def test_hashing_is_the_same_in_every_process():
    code = (
        "import numpy as np; from tests.test_learners_tiles import hashed_config; from learners import TileCoder;"
        "x = np.linspace(-2.5, 2.5, 40).reshape(10, 4);"
        "print(TileCoder(hashed_config(1 << 16), backend='numpy').indices(x).sum())"
    )
    sums = {
        subprocess.run(
            [sys.executable, "-c", code],
            capture_output=True,
            text=True,
            check=True,
            env={"PYTHONHASHSEED": seed, "PATH": ""},
        ).stdout.strip()
        for seed in ("1", "2")
    }
    x = np.linspace(-2.5, 2.5, 40).reshape(10, 4)
    assert sums == {str(TileCoder(hashed_config(1 << 16), backend="numpy").indices(x).sum())}


def test_bad_input_names_the_field():
    coder = TileCoder(paper_tiling("paper"))
    with pytest.raises(ValueError, match=r"observation: expected shape \(\.\.\., 33\)"):
        coder.indices(np.zeros(32))
    with pytest.raises(ValueError, match="tile_widths"):
        TilingGroup(variables=(0, 1), tile_widths=(1.0,), low=(0, 0), high=(1, 1))
    with pytest.raises(ValueError, match="variables"):
        TileCoderConfig(
            n_inputs=2, groups=(TilingGroup(variables=(2,), tile_widths=(1.0,), low=(0,), high=(1,)),)
        )
    with pytest.raises(ValueError, match="low/high"):
        per_variable_tiling([0.0, -np.inf], [1.0, 1.0])
