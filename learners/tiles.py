"""CMAC tile coding: tilings over groups of input variables, indices computed for all at once."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from learners.kernels import DIM_MULTIPLIERS, MIX, kernels


@dataclass(frozen=True)
class TilingGroup:
    """Tilings laid over one group of input variables (one variable, or e.g. an object's distance and angle).

    Inputs outside [low, high] fall into the edge tiles. A wrapped variable (an angle) is periodic with
    period high - low, which must be a whole number of tile widths. Tiling t is shifted by
    t * (2i + 1) / tilings of a tile along the group's i-th variable (asymmetric offsets, as in
    Sutton's tile coder). With `memory`, the group's tiles are hashed into that many features instead
    of one feature per grid cell (for groups of many variables); collisions then give repeated indices.
    """

    variables: tuple[int, ...]
    tile_widths: tuple[float, ...]
    low: tuple[float, ...]
    high: tuple[float, ...]
    tilings: int = 8
    wrap: tuple[bool, ...] = ()  # empty means no variable wraps
    memory: int | None = None

    def __post_init__(self):
        for name in ("variables", "tile_widths", "low", "high", "wrap"):
            object.__setattr__(self, name, tuple(getattr(self, name)))
        if not self.wrap:
            object.__setattr__(self, "wrap", (False,) * len(self.variables))
        k = len(self.variables)
        if k == 0 or k > len(DIM_MULTIPLIERS):
            raise ValueError(f"variables: expected 1 to {len(DIM_MULTIPLIERS)} input indices, got {k}")
        for name in ("tile_widths", "low", "high", "wrap"):
            if len(getattr(self, name)) != k:
                raise ValueError(
                    f"{name}: expected {k} values (one per variable), got {len(getattr(self, name))}"
                )
        if self.tilings < 1:
            raise ValueError(f"tilings: expected a positive integer, got {self.tilings}")
        if self.memory is not None and self.memory < 1:
            raise ValueError(f"memory: expected a positive integer or None, got {self.memory}")
        for w, lo, hi, wr in zip(self.tile_widths, self.low, self.high, self.wrap):
            if not (w > 0 and np.isfinite(lo) and np.isfinite(hi) and hi > lo):
                raise ValueError(
                    f"tile_widths/low/high: expected width > 0 and finite low < high, got {w}, {lo}, {hi}"
                )
            if wr and abs((hi - lo) / w - round((hi - lo) / w)) > 1e-9:
                raise ValueError(
                    f"tile_widths: a wrapped variable's period {hi - lo} must be a whole number "
                    f"of tiles, got width {w}"
                )

    def tiles_per_variable(self) -> np.ndarray:
        span = (np.array(self.high) - np.array(self.low)) / np.array(self.tile_widths)
        max_offset = max(self.tilings - 1, 0) / self.tilings  # the largest shift makes room for one more tile
        return np.where(self.wrap, np.round(span), np.ceil(span + max_offset - 1e-9)).astype(np.int64)

    def offsets(self) -> np.ndarray:
        """(tilings, variables) shifts in fractions of a tile."""
        t = np.arange(self.tilings)[:, None]
        return (t * (2 * np.arange(len(self.variables)) + 1) / self.tilings) % 1.0

    def features(self) -> int:
        return (
            self.memory if self.memory is not None else self.tilings * int(np.prod(self.tiles_per_variable()))
        )


@dataclass(frozen=True)
class TileCoderConfig:
    """A tile coder's layout: the number of input variables and the groups tiled over them."""

    n_inputs: int
    groups: tuple[TilingGroup, ...]

    def __post_init__(self):
        object.__setattr__(
            self, "groups", tuple(TilingGroup(**g) if isinstance(g, dict) else g for g in self.groups)
        )
        if not self.groups:
            raise ValueError("groups: expected at least one TilingGroup")
        for g in self.groups:
            if min(g.variables) < 0 or max(g.variables) >= self.n_inputs:
                raise ValueError(f"variables: expected indices in [0, {self.n_inputs}), got {g.variables}")

    def to_dict(self) -> dict:
        return asdict(self)


class TileCoder:
    """Maps an input vector to one active feature index per tiling of every group.

    Each active row (one tiling of one group) is precomputed as a row of padded (rows, variables)
    arrays, so an input is coded by a few array operations with no loop over tilings or variables.
    With numba installed ("auto" or "numba"), one input vector is coded by a compiled loop instead.
    """

    def __init__(self, config: TileCoderConfig, backend: str = "auto"):
        self.config = config
        self._loop = kernels(backend)["indices"]  # None: the numpy code in `indices`
        width = max(len(g.variables) for g in config.groups)
        real, ints, rows, base = [], [], [], 0
        for g in config.groups:
            n, pad = g.tiles_per_variable(), width - len(g.variables)
            stride = np.cumprod(np.concatenate([[1], n[:-1]])) * (g.memory is None)  # hashed groups: no grid
            for t, offset in enumerate(g.offsets()):
                real.append(np.pad([g.low, 1.0 / np.array(g.tile_widths), offset], ((0, 0), (0, pad))).T)
                ints.append(np.pad([g.variables, n, stride, g.wrap], ((0, 0), (0, pad))).T)
                rows.append((base + (0 if g.memory else t * int(np.prod(n))), g.memory or 0, t))
            base += g.features()
        # packed per active row: (low, 1 / width, offset) and (variable, tiles, stride, wrap) per variable
        # slot (padding slots have width 0 and stride 0), and (base index, hash memory or 0, tiling)
        self._real, self._int = np.array(real, dtype=np.float64), np.array(ints, dtype=np.int64)
        self._int[:, :, 1] = np.maximum(self._int[:, :, 1], 1)  # a padding slot is one tile wide
        self._rows = np.array(rows, dtype=np.int64)
        self.n_features, self.n_active = base, len(rows)
        self.repeats_possible = bool(self._rows[:, 1].any())  # hashing can put two tilings on one feature

    @property
    def n_inputs(self) -> int:
        return self.config.n_inputs

    def indices(self, x) -> np.ndarray:
        """Active feature indices, shape (..., n_active), for inputs of shape (..., n_inputs)."""
        x = np.asarray(x, dtype=np.float64)
        if x.shape[-1:] != (self.n_inputs,):
            raise ValueError(f"observation: expected shape (..., {self.n_inputs}), got {x.shape}")
        if self._loop is not None and x.ndim == 1:
            return self._loop(x, self._real, self._int, self._rows)
        low, inv_w, offset = self._real.transpose(2, 0, 1)
        var, n, stride, wrap = self._int.transpose(2, 0, 1)
        base, memory, tiling = self._rows.T
        q = np.floor((x[..., var] - low) * inv_w + offset)  # floor, not truncation
        q = np.where(wrap, np.mod(q, n), np.clip(q, 0, n - 1)).astype(np.int64)
        idx = base + (q * stride).sum(axis=-1)
        if self.repeats_possible:  # tilings of a hashed group hash apart through the tiling's salt
            h = (q.astype(np.uint64) * DIM_MULTIPLIERS[: q.shape[-1]]).sum(axis=-1, dtype=np.uint64)
            h += tiling.astype(np.uint64) * DIM_MULTIPLIERS[-1]
            h ^= h >> np.uint64(30)
            h *= MIX[0]
            h ^= h >> np.uint64(27)
            h *= MIX[1]
            h ^= h >> np.uint64(31)
            idx = np.where(
                memory > 0, base + (h % np.maximum(memory, 1).astype(np.uint64)).astype(np.int64), idx
            )
        return idx
