"""The inner loops, in numpy and (when numba is installed) compiled; both give the same numbers.

Traces: a dense trace vector `e` (one entry per weight) and a buffer `live` whose first `n` entries
list exactly the weights with a nonzero trace; the operations that change the traces return the
new count `n`.
Why numba: for the paper's state (fine preset, 161 active features) the numpy path spends about
25 us per decision coding tiles and 5 us per Q sum, a dozen small array operations each, and runs
at about 15,000 decisions per second; the same loops compiled take about 2 us and 1 us, and the
whole decision runs at 60,000-80,000 per second (benchmarks/learner_throughput.py).
"""

from __future__ import annotations

import numpy as np

try:
    import numba
except ImportError:  # numba is optional: the numpy kernels are complete on their own
    numba = None

# splitmix64's constants: a fixed hash, the same in every process (unlike Python's salted hash)
MIX = (np.uint64(0xBF58476D1CE4E5B9), np.uint64(0x94D049BB133111EB))
DIM_MULTIPLIERS = np.array(
    [
        0x9E3779B97F4A7C15,
        0xC2B2AE3D27D4EB4F,
        0x165667B19E3779F9,
        0xD6E8FEB86659FD93,
        0xFF51AFD7ED558CCD,
        0xC4CEB9FE1A85EC53,
        0x27D4EB2F165667C5,
        0x85EBCA77C2B2AE63,
    ],
    dtype=np.uint64,
)


def q_numpy(w2, idx):
    """Q(s, .) as the sum of the active features' weight rows."""
    return w2[idx].sum(axis=0)


def replace_numpy(e, live, n, idx, action, n_actions, repeats_possible):
    """Replacing traces: the taken action's features get their count, the other actions' are cleared."""
    taken = idx * n_actions + action
    new = taken[e[taken] == 0.0]  # not yet live (live <=> nonzero holds between operations)
    e[(idx[:, None] * n_actions + np.arange(n_actions)).ravel()] = 0.0
    if repeats_possible:
        new = np.unique(new)
        np.add.at(e, taken, 1.0)
    else:
        e[taken] = 1.0
    live[n : n + len(new)] = new
    return n + len(new)


def apply_numpy(w, e, live, n, step):
    """w += step * e over the live traces."""
    on = live[:n]
    w[on] += step * e[on]


def decay_numpy(e, live, n, factor, cutoff):
    """e *= factor, dropping the traces that fall under the cut-off."""
    on = live[:n]
    v = e[on] * factor
    keep = v >= cutoff
    e[on] = np.where(keep, v, 0.0)
    kept = on[keep]
    live[: len(kept)] = kept
    return len(kept)


def clear_numpy(e, live, n):
    e[live[:n]] = 0.0
    return 0


def add_numpy(w, idx, action, n_actions, step):
    """w[features of the taken action] += step, once per repeat of a repeated feature."""
    np.add.at(w, idx * n_actions + action, step)


def _q_loop(w2, idx):
    q = np.zeros(w2.shape[1])
    for i in idx:
        for b in range(w2.shape[1]):
            q[b] += w2[i, b]
    return q


def _replace_loop(e, live, n, idx, action, n_actions, repeats_possible):
    for i in idx:  # list the taken action's features that are not live yet; mark them so repeats list once
        f = i * n_actions + action
        if e[f] == 0.0:
            live[n] = f
            n += 1
            e[f] = -1.0
    for i in idx:
        for b in range(n_actions):
            e[i * n_actions + b] = 0.0
    for i in idx:
        e[i * n_actions + action] += 1.0
    return n


def _apply_loop(w, e, live, n, step):
    for j in range(n):
        w[live[j]] += step * e[live[j]]


def _decay_loop(e, live, n, factor, cutoff):
    m = 0
    for j in range(n):
        f = live[j]
        v = e[f] * factor
        if v >= cutoff:
            e[f] = v
            live[m] = f
            m += 1
        else:
            e[f] = 0.0
    return m


def _clear_loop(e, live, n):
    for j in range(n):
        e[live[j]] = 0.0
    return 0


def _add_loop(w, idx, action, n_actions, step):
    for i in idx:
        w[i * n_actions + action] += step


def _indices_loop(x, real, ints, rows):
    """TileCoder.indices for one input vector, row by row (the same arithmetic as its numpy code)."""
    out = np.empty(rows.shape[0], dtype=np.int64)
    for r in range(rows.shape[0]):
        idx = rows[r, 0]
        h = np.uint64(rows[r, 2]) * DIM_MULTIPLIERS[-1]
        for d in range(real.shape[1]):
            q = np.floor((x[ints[r, d, 0]] - real[r, d, 0]) * real[r, d, 1] + real[r, d, 2])
            n = ints[r, d, 1]
            if ints[r, d, 3]:
                q -= n * np.floor(q / n)
            else:
                q = min(max(q, 0.0), n - 1.0)
            qi = np.int64(q)
            idx += qi * ints[r, d, 2]
            h += np.uint64(qi) * DIM_MULTIPLIERS[d]
        if rows[r, 1] > 0:
            h ^= h >> np.uint64(30)
            h *= MIX[0]
            h ^= h >> np.uint64(27)
            h *= MIX[1]
            h ^= h >> np.uint64(31)
            idx = rows[r, 0] + np.int64(h % np.uint64(rows[r, 1]))
        out[r] = idx
    return out


_LOOPS = dict(
    q=_q_loop,
    replace=_replace_loop,
    apply=_apply_loop,
    decay=_decay_loop,
    clear=_clear_loop,
    add=_add_loop,
    indices=_indices_loop,
)
NUMPY = dict(
    q=q_numpy,
    replace=replace_numpy,
    apply=apply_numpy,
    decay=decay_numpy,
    clear=clear_numpy,
    add=add_numpy,
    indices=None,
)  # the tile coder's own numpy code computes indices
NUMBA = (
    None if numba is None else {name: numba.njit(cache=True, nogil=True)(fn) for name, fn in _LOOPS.items()}
)


def kernels(backend: str = "auto") -> dict:
    """The kernels for "numpy", "numba", or "auto" (numba when installed)."""
    if backend == "auto":
        backend = "numpy" if NUMBA is None else "numba"
    if backend == "numpy":
        return NUMPY
    if backend == "numba":
        if NUMBA is None:
            raise ValueError("backend: 'numba' requested but numba is not installed; use 'numpy' or 'auto'")
        return NUMBA
    raise ValueError(f"backend: expected 'auto', 'numpy' or 'numba', got {backend!r}")
