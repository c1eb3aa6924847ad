"""``njit``: how every kernel of the project is compiled, with a cache that cannot go stale.

numba checks a cached kernel only against its own source file ("Notes on caching" in numba's
docs): a kernel that calls a kernel of another file keeps the callee's old machine code after the
callee is edited. So our kernels are cached under a directory named by a hash of every source file
of ``soccer_env`` and of the kernel's own package (the packages a kernel may call into: the field
and its skills, and its own). Any edit of those files names a new directory, and every kernel that
could have inlined the edited code compiles afresh. ``tests/test_jit.py`` edits a skill in a copy
of the packages and sees a market kernel that calls it change.

The cache's root is ``MARKETSOCCER_CACHE_DIR``, else ``NUMBA_CACHE_DIR``/marketsoccer, else
``$XDG_CACHE_HOME/marketsoccer`` (``~/.cache/marketsoccer``); ``python -m soccer_env.jit --clear``
(``make clean``) removes it. Directories of older sources are pruned, the newest few kept. The
first process to find no cache for the current sources says once, on stderr, that it compiles.
With ``NUMBA_DISABLE_JIT=1`` every kernel runs as the plain Python it is written in.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import os
import shutil
import sys
from pathlib import Path

import numba

KEEP = 4
"""Cache directories kept per root: the current sources' and the three before them."""


def cache_root() -> Path:
    """Where the compiled kernels of every version of the sources are kept."""
    if os.environ.get("MARKETSOCCER_CACHE_DIR"):
        return Path(os.environ["MARKETSOCCER_CACHE_DIR"])
    if os.environ.get("NUMBA_CACHE_DIR"):
        return Path(os.environ["NUMBA_CACHE_DIR"]) / "marketsoccer"
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "marketsoccer"


@functools.cache
def source_hash(*packages: str) -> str:
    """A hash of every .py file of the named top-level packages (found beside this one)."""
    root = Path(__file__).resolve().parent.parent
    digest = hashlib.sha256()
    for package in sorted(set(packages)):
        for path in sorted((root / package).rglob("*.py")):
            digest.update(str(path.relative_to(root)).encode())
            digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


@functools.cache
def cache_dir(package: str) -> str:
    """The cache directory of the kernels of ``package``, made (and older ones pruned) once."""
    root = cache_root()
    path = root / f"{package}-{source_hash('soccer_env', package)}"
    fresh = not path.exists()
    path.mkdir(parents=True, exist_ok=True)
    if fresh:
        prune(root, package)
        first_compile_note(root)
    return str(path)


@functools.cache
def first_compile_note(root: Path) -> None:
    """Once a process, when these sources have no cache yet: the wait that follows is numba's."""
    print(
        f"marketsoccer: compiling kernels for these sources on first use (seconds each, once; cached "
        f"in {root}; `marketsoccer compile` does them all ahead)",
        file=sys.stderr,
    )


def prune(root: Path, package: str) -> None:
    """Remove all but the ``KEEP`` newest cache directories of ``package``."""
    old = sorted(root.glob(f"{package}-*"), key=lambda p: p.stat().st_mtime, reverse=True)[KEEP:]
    for path in old:
        shutil.rmtree(path, ignore_errors=True)  # another process may be pruning it too


@contextlib.contextmanager
def _cached_with(fn):
    """numba's cache locator reads ``config.CACHE_DIR`` when a kernel enables its cache: point it
    at ``fn``'s package's directory for that moment."""
    saved = numba.config.CACHE_DIR
    numba.config.CACHE_DIR = cache_dir(fn.__module__.partition(".")[0])
    try:
        yield
    finally:
        numba.config.CACHE_DIR = saved


def njit(fn=None, **options):
    """numba's ``njit`` with ``cache=True`` in the directory of the function's package
    (``cache_dir``): use it as ``@njit`` or ``@njit(nogil=True)``."""
    if fn is None:
        return functools.partial(njit, **options)
    with _cached_with(fn):
        return numba.njit(cache=True, **options)(fn)


def vectorize(signatures, **options):
    """numba's ``vectorize``: a ufunc for arrays and scalars, callable from kernels, cached as
    ``njit`` caches."""

    def decorate(fn):
        with _cached_with(fn):
            return numba.vectorize(signatures, cache=True, **options)(fn)

    return decorate


if __name__ == "__main__":
    if sys.argv[1:] == ["--clear"]:
        shutil.rmtree(cache_root(), ignore_errors=True)
        print(f"removed {cache_root()}")
    else:
        print(cache_root())
