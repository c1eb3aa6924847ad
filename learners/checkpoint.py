"""Checkpoint files: numpy's .npz with the arrays and one JSON metadata string, written atomically."""

from __future__ import annotations

import json
import os
import tempfile
from importlib.metadata import version
from pathlib import Path

import numpy as np

FORMAT = "marketsoccer.learners.checkpoint/1"


def write(path, arrays: dict[str, np.ndarray], meta: dict) -> None:
    """Write to a temporary file beside `path`, then rename it over `path` (no half-written file)."""
    path = Path(path)
    meta = {"format": FORMAT, "package_version": version("marketsoccer"), **meta}
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            np.savez(f, meta=np.array(json.dumps(meta, sort_keys=True)), **arrays)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def read(path) -> tuple[dict[str, np.ndarray], dict]:
    with np.load(path, allow_pickle=False) as data:
        if "meta" not in data.files:
            raise ValueError(f"checkpoint {path}: expected a 'meta' entry written by learners, found {data.files}")
        meta = json.loads(str(data["meta"]))
        if meta.get("format") != FORMAT:
            raise ValueError(f"checkpoint {path}: format: expected {FORMAT!r}, got {meta.get('format')!r}")
        return {k: data[k] for k in data.files if k != "meta"}, meta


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
