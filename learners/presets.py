"""Tilings for common state layouts, described by variable kinds and index positions only."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learners.tiles import TileCoderConfig, TilingGroup


@dataclass(frozen=True)
class StateLayout:
    """Where each kind of variable sits in a state vector. The defaults are the paper's 33 values.

    Indices 0..23 are 12 (distance, angle) pairs; 24..31 are non-negative costs; 32 is a category
    (an index in 0..n_categories-1). Distances are in [0, max_distance], angles in radians in [-pi, pi].
    """

    n_inputs: int = 33
    distances: tuple[int, ...] = tuple(range(0, 24, 2))
    angles: tuple[int, ...] = tuple(range(1, 24, 2))  # angles[i] belongs to the object of distances[i]
    costs: tuple[int, ...] = tuple(range(24, 32))
    categories: tuple[int, ...] = (32,)
    max_distance: float = 3.2
    max_cost: float = 20.0
    n_categories: int = 4

    def __post_init__(self):
        if len(self.distances) != len(self.angles):
            raise ValueError(
                f"angles: expected one per distance ({len(self.distances)}), got {len(self.angles)}"
            )
        used = [*self.distances, *self.angles, *self.costs, *self.categories]
        if len(set(used)) != len(used) or min(used) < 0 or max(used) >= self.n_inputs:
            raise ValueError(f"layout: expected distinct indices in [0, {self.n_inputs}), got {sorted(used)}")


# kind -> (tilings per (distance, angle) pair, distance bands over [0, max_distance], angle tiles per turn,
#          tilings per cost, cost bands over [0, max_cost])
_KINDS = {
    "paper": (1, 4, 4, 1, 4),  # CLOSE / NEAR / FAR / TOO FAR, quadrants, four cost bands: one tiling each
    "fine": (8, 6.4, 8, 8, 8),  # 0.5 m x 45 degree tiles and 2.5-unit cost tiles, 8 offset tilings each
}


def paper_tiling(kind: str = "fine", layout: StateLayout = StateLayout()) -> TileCoderConfig:
    """The tile coder for a layout of (distance, angle) pairs, costs and categories.

    "paper": the paper's quantisation, one tiling per group: each object's distance in four bands
    (CLOSE, NEAR, FAR, TOO FAR, the last open-ended) crossed with the angle's quadrant; each cost in
    four bands; each category on its own. "fine" (the default): each pair in 8 tilings of
    0.5 m x 45 degree tiles (resolution 6 cm x 6 degrees), each cost in 8 tilings of 2.5-unit tiles,
    each category on its own.
    """
    if kind not in _KINDS:
        raise ValueError(f"kind: expected one of {sorted(_KINDS)}, got {kind!r}")
    pair_tilings, bands, turn_tiles, cost_tilings, cost_bands = _KINDS[kind]
    groups = [
        TilingGroup(
            variables=(r, a),
            tile_widths=(layout.max_distance / bands, 2 * np.pi / turn_tiles),
            low=(0.0, -np.pi),
            high=(layout.max_distance, np.pi),
            wrap=(False, True),
            tilings=pair_tilings,
        )
        for r, a in zip(layout.distances, layout.angles)
    ]
    groups += [
        TilingGroup(
            variables=(c,),
            tile_widths=(layout.max_cost / cost_bands,),
            low=(0.0,),
            high=(layout.max_cost,),
            tilings=cost_tilings,
        )
        for c in layout.costs
    ]
    # integers sit mid-tile, and one tiling suffices: offsets below one tile never change a category
    groups += [
        TilingGroup(
            variables=(c,), tile_widths=(1.0,), low=(-0.5,), high=(layout.n_categories - 0.5,), tilings=1
        )
        for c in layout.categories
    ]
    return TileCoderConfig(n_inputs=layout.n_inputs, groups=tuple(groups))


def per_variable_tiling(low, high, tiles: int = 8, tilings: int = 8) -> TileCoderConfig:
    """Each variable tiled on its own over [low, high] with `tiles` tiles across (keepaway's layout)."""
    low, high = np.asarray(low, dtype=np.float64).ravel(), np.asarray(high, dtype=np.float64).ravel()
    if low.shape != high.shape or not (
        np.isfinite(low).all() and np.isfinite(high).all() and (high > low).all()
    ):
        raise ValueError(
            f"low/high: expected finite bounds of equal shape with low < high, got {low} and {high}"
        )
    groups = tuple(
        TilingGroup(variables=(i,), tile_widths=((hi - lo) / tiles,), low=(lo,), high=(hi,), tilings=tilings)
        for i, (lo, hi) in enumerate(zip(low.tolist(), high.tolist()))
    )
    return TileCoderConfig(n_inputs=len(low), groups=groups)
