"""A run folder's bookkeeping, shared by training and tuning: files replaced whole or not at all,
the configuration a run was started with (``config.json``), and what a resume may not change.

``open_run`` is the one door: a new run refuses a folder that holds one and writes its config only
once the config (and whatever ``check`` tests, such as its teams) is known good; a resumed run
takes the stored config and refuses a given one that contradicts it, but for the ``free`` fields
(those that change no result, such as a worker count), which it takes from the given one.
"""

from __future__ import annotations

import dataclasses
import json
import os
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path


def write_atomically(path: Path, text: str) -> None:
    """``path`` replaced whole or not at all: a kill while writing leaves the old file."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def stored_config(cls, run: Path, noun: str):
    """The ``cls`` a run folder was started with; FileNotFoundError if it holds none, a ValueError
    naming the file if it cannot be read as one."""
    path = Path(run) / "config.json"
    try:
        return cls(**json.loads(path.read_text()))
    except FileNotFoundError:
        raise FileNotFoundError(f"no {noun} run to resume in {run} ({path.name} is missing)") from None
    except (OSError, ValueError, TypeError) as err:
        raise ValueError(f"{path}: not a {noun} configuration ({err})") from None


def contradictions(stored, config, free: Iterable[str] = ()) -> list[tuple[str, object, object]]:
    """(field, stored value, given value) wherever ``config`` differs from the run's ``stored`` one,
    but for the ``free`` fields."""
    names = [f.name for f in dataclasses.fields(stored) if f.name not in set(free)]
    pairs = [(n, getattr(stored, n), getattr(config, n)) for n in names]
    return [(n, was, now) for n, was, now in pairs if was != now]


def open_run(
    cls,
    config,
    run: Path,
    resume: bool,
    noun: str,
    free: Iterable[str] = (),
    check: Callable[[object], None] = lambda config: None,
):
    """The run's config: the stored one on ``resume`` (with ``config``'s ``free`` fields), else
    ``config``, written to ``run/config.json`` after ``check(config)`` passes."""
    run = Path(run)
    if resume:
        stored = stored_config(cls, run, noun)
        if config is not None:
            differ = contradictions(stored, config, free)
            if differ:
                listed = "; ".join(f"{n} {was!r}, not {now!r}" for n, was, now in differ)
                raise ValueError(
                    f"{run} holds a {noun} run with another configuration ({listed}): "
                    f"resume it with its own, or use another folder"
                )
            stored = dataclasses.replace(stored, **{n: getattr(config, n) for n in free})
        check(stored)
        return stored
    if config is None:
        raise ValueError(f"a new {noun} run needs a {cls.__name__}")
    if (run / "config.json").exists():
        raise FileExistsError(f"{run} already holds a {noun} run: use --resume, or another --out")
    check(config)
    run.mkdir(parents=True, exist_ok=True)
    write_atomically(run / "config.json", json.dumps(dataclasses.asdict(config), indent=2) + "\n")
    return config


__all__ = ["contradictions", "open_run", "stored_config", "write_atomically"]
