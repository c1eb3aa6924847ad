"""Checkpoint files: numpy's .npz with the arrays and one JSON metadata string, written atomically.

Every error reading one is a ValueError (FileNotFoundError for a missing file) that names the file.
"""

from __future__ import annotations

import json
import os
import tempfile
import zipfile
from pathlib import Path

import numpy as np

FORMAT = "marketsoccer.learners.checkpoint/1"
TEMP_SUFFIX = ".tmp"
"""Temporary files are ``.NAME.XXXX.tmp`` beside the checkpoint ``NAME`` until renamed over it."""


def write(path, arrays: dict[str, np.ndarray], meta: dict) -> None:
    """Write to a temporary file beside `path`, then rename it over `path` (no half-written file)."""
    path = Path(path)
    meta = {"format": FORMAT, **meta}
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=TEMP_SUFFIX)
    try:
        with os.fdopen(fd, "wb") as f:
            np.savez(f, meta=np.array(json.dumps(meta, sort_keys=True)), **arrays)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def remove_temporary(folder) -> list[Path]:
    """Delete the temporary files that saves interrupted by a crash left in ``folder``; return them."""
    left = sorted(Path(folder).glob(f".*.npz.*{TEMP_SUFFIX}"))
    for tmp in left:
        tmp.unlink(missing_ok=True)
    return left


def read(path) -> tuple[dict[str, np.ndarray], dict]:
    """The arrays and metadata of checkpoint ``path``."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"checkpoint {path} not found")
    try:
        if not zipfile.is_zipfile(path):  # numpy would try it as a pickle
            raise zipfile.BadZipFile("no zip directory at its end")
        with np.load(path, allow_pickle=False) as data:
            if "meta" not in data.files:
                raise ValueError(
                    f"checkpoint {path}: expected a 'meta' entry written by learners, found {data.files}"
                )
            meta = json.loads(str(data["meta"]))
            arrays = {k: data[k] for k in data.files if k != "meta"}
    except (OSError, EOFError, zipfile.BadZipFile, json.JSONDecodeError, UnicodeDecodeError) as err:
        size = path.stat().st_size
        raise ValueError(
            f"checkpoint {path}: unreadable: cut short, or not a learners checkpoint "
            f"({size} bytes; {type(err).__name__}: {err})"
        ) from None
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        found = meta.get("format") if isinstance(meta, dict) else meta
        raise ValueError(f"checkpoint {path}: format: expected {FORMAT!r}, got {found!r}")
    return arrays, meta


def weights(path, arrays: dict[str, np.ndarray], shape: tuple[int, ...]) -> np.ndarray:
    """The checkpoint's ``weights`` array, refused unless float, of ``shape`` and finite everywhere."""
    found = arrays.get("weights")
    if found is None:
        raise ValueError(f"checkpoint {path}: no 'weights' array (found {sorted(arrays)})")
    if found.shape != tuple(shape) or found.dtype.kind != "f":
        raise ValueError(
            f"checkpoint {path}: weights: expected floats of shape {tuple(shape)}, "
            f"got {found.dtype} {found.shape}"
        )
    bad = np.count_nonzero(~np.isfinite(found))
    if bad:
        raise ValueError(f"checkpoint {path}: weights: {bad} values are NaN or infinite")
    return found


def first_difference(expected, got, where: str = "") -> str | None:
    """The path of the first field where two JSON-like values differ, or None when equal."""
    if isinstance(expected, dict) and isinstance(got, dict):
        for key in sorted(set(expected) | set(got)):
            found = first_difference(expected.get(key), got.get(key), f"{where}.{key}" if where else key)
            if found:
                return found
        return None
    if isinstance(expected, (list, tuple)) and isinstance(got, (list, tuple)) and len(expected) == len(got):
        for i, (a, b) in enumerate(zip(expected, got)):
            found = first_difference(a, b, f"{where}[{i}]")
            if found:
                return found
        return None
    return None if expected == got else f"{where}: {got!r} in the checkpoint, {expected!r} here"
