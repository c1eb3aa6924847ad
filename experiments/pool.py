"""Running tasks in parallel: in this process, in worker processes, or on a Ray cluster.

A ``Task`` is a key, a picklable function and its arguments. ``run_tasks`` runs them all and
yields each one's outcome as it finishes (``Workers`` keeps the processes for many such runs), taking tasks from its iterable only as workers free up
(so a billion tasks cost no memory up front). What is promised, whichever way they run:

- a task that raises, or whose worker process dies, is tried again on a fresh worker, up to
  ``retries`` times, and then yielded as a ``Failure``; the other tasks go on. A dead worker takes
  every task in flight down with it: those are played again one at a time, so a crash is charged
  only to the task that causes it.
- worker processes die with the process that started them, even under ``kill -9``
  (``die_with_parent``); they are spawned, not forked, so each starts clean.
- more workers than the machine can hold are not started: ``worker_cap`` says how many, and why.
- a Ray address that does not answer as a Ray cluster is one clear error naming it within
  ``RAY_TIMEOUT`` seconds (``connect_ray``).
"""

from __future__ import annotations

import contextlib
import ctypes
import itertools
import logging
import os
import signal
import socket
import sys
import tempfile
import threading
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from multiprocessing import get_context
from typing import NamedTuple

WORKER_MEMORY = 250 * 2**20
"""What one worker process holds, with numba's kernels and a game in it (measured: about 170 MB)."""
RAY_TIMEOUT = 25.0
"""Seconds a Ray address may take to answer."""


@dataclass(frozen=True)
class Task:
    key: str
    fn: Callable
    args: tuple = ()


@dataclass(frozen=True)
class Failure:
    """A task that failed every attempt: the last error."""

    error: str
    attempts: int


class Done(NamedTuple):
    """A finished task: its result (or a ``Failure``) and how many times it was tried again."""

    task: Task
    value: object
    retried: int = 0


def worker_cap(requested: int) -> tuple[int, str | None]:
    """How many worker processes to start for ``requested``: at most one a core and as many as the
    free memory holds; with the reason when that is fewer."""
    cores = os.cpu_count() or 1
    try:
        free = os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):  # not on every platform
        free = requested * WORKER_MEMORY
    memory = max(1, free // WORKER_MEMORY)
    cap = max(1, min(requested, cores, memory))
    if cap == requested:
        return cap, None
    why = (
        f"{cores} cores"
        if cap == cores
        else f"{free / 2**30:.1f} GB free at {WORKER_MEMORY // 2**20} MB a worker"
    )
    return cap, f"{requested} workers asked, {cap} started: the machine has {why}"


def run_tasks(
    tasks: Iterable[Task], workers: int = 1, retries: int = 1, ray_address: str | None = None
) -> Iterator[Done]:
    """Run every task; yield each one ``Done`` in the order they finish. At most
    ``worker_cap(workers)`` processes run (a command says so when that is fewer)."""
    with Workers(workers, retries, ray_address) as pool:
        yield from pool.run(tasks)


class Workers:
    """Worker processes kept from one ``run`` to the next (a training's rounds start none anew),
    replaced when one dies; closed with the ``with`` block. One worker runs tasks in this process;
    a Ray address runs them on that cluster."""

    def __init__(self, workers: int = 1, retries: int = 1, ray_address: str | None = None):
        self.workers, self.retries, self.ray_address = worker_cap(workers)[0], retries, ray_address
        self._pool: ProcessPoolExecutor | None = None

    def __enter__(self) -> Workers:
        return self

    def __exit__(self, kind, error, trace) -> None:
        if self._pool is None:
            return
        if kind is not None:  # a Ctrl-C or an error: the games in flight are not waited for
            for process in list((getattr(self._pool, "_processes", None) or {}).values()):
                process.kill()
        self._pool.shutdown(wait=kind is None, cancel_futures=True)
        self._pool = None

    def run(self, tasks: Iterable[Task]) -> Iterator[Done]:
        """Each task ``Done``, in the order they finish; tasks are read only as workers free up."""
        if self.ray_address is not None:
            yield from _on_ray(tasks, self.ray_address, self.retries, max(self.workers, 2))
        elif self.workers == 1:
            yield from _here(tasks, self.retries)
        else:
            yield from self._in_processes(_Refill(iter(tasks)))

    def _in_processes(self, pending: _Refill) -> Iterator[Done]:
        attempts: dict[str, int] = {}
        while True:
            if self._pool is None:
                self._pool = worker_pool(self.workers)
            running: dict = {}
            lost: list[Task] = []
            try:
                while True:
                    while not lost and len(running) < 2 * self.workers and pending:
                        task = pending.take()
                        running[self._pool.submit(task.fn, *task.args)] = task
                    if not running:
                        break
                    finished, _ = wait(running, return_when=FIRST_COMPLETED)
                    for future in finished:
                        task = running.pop(future)
                        try:
                            result = future.result()
                        except BrokenProcessPool:
                            lost.append(task)
                            continue
                        except Exception as err:  # noqa: BLE001  (retried, then reported)
                            attempts[task.key] = attempts.get(task.key, 0) + 1
                            if attempts[task.key] <= self.retries:
                                pending.again(task)
                                continue
                            error = f"{type(err).__name__}: {err}"
                            yield Done(task, Failure(error, attempts[task.key]), self.retries)
                            continue
                        yield Done(task, result, attempts.get(task.key, 0))
                    if lost:  # the pool is gone: everything still running is lost with it
                        lost.extend(running.values())
                        running.clear()
            finally:
                for future in running:  # abandoned by the caller: nothing left queued
                    future.cancel()
            if lost:
                self._pool.shutdown(wait=False)
                self._pool = None
            for task in lost:  # one at a time, so a crash is charged to the task that causes it
                yield from _alone(task, attempts, self.retries)
            if not pending:
                return


def _here(tasks: Iterable[Task], retries: int) -> Iterator[Done]:
    for task in tasks:
        for attempt in itertools.count(1):
            try:
                result = task.fn(*task.args)
                break
            except Exception as err:  # noqa: BLE001  (reported, and the other tasks go on)
                if attempt > retries:
                    result = Failure(f"{type(err).__name__}: {err}", attempt)
                    break
        yield Done(task, result, attempt - 1)


def _alone(task: Task, attempts: dict[str, int], retries: int) -> Iterator[Done]:
    attempts[task.key] = attempts.get(task.key, 0) + 1  # it was in flight when its pool broke
    while True:
        with worker_pool(1) as pool:
            try:
                result = pool.submit(task.fn, *task.args).result()
            except BrokenProcessPool:
                error = "its worker process died"
            except Exception as err:  # noqa: BLE001
                error = f"{type(err).__name__}: {err}"
            else:
                yield Done(task, result, attempts[task.key])
                return
        if attempts[task.key] > retries:
            yield Done(task, Failure(error, attempts[task.key]), attempts[task.key] - 1)
            return
        attempts[task.key] += 1


class _Refill:
    """The tasks still to run: retries first, then the iterable, read lazily."""

    def __init__(self, tasks: Iterator[Task]):
        self.tasks, self.retry, self.next = tasks, [], None

    def __bool__(self) -> bool:
        if self.retry or self.next is not None:
            return True
        self.next = next(self.tasks, None)
        return self.next is not None

    def take(self) -> Task:
        if self.retry:
            return self.retry.pop(0)
        task, self.next = self.next, None
        return task

    def again(self, task: Task) -> None:
        self.retry.append(task)


def _on_ray(tasks: Iterable[Task], address: str, retries: int, in_flight: int) -> Iterator[Done]:
    ray = connect_ray(address)
    remote = ray.remote(max_retries=retries, retry_exceptions=True)(_call)
    tasks = iter(tasks)
    refs: dict = {}
    while True:
        for task in itertools.islice(tasks, max(0, in_flight - len(refs))):
            refs[remote.remote(task.fn, task.args)] = task
        if not refs:
            return
        ready, _ = ray.wait(list(refs), num_returns=1)
        task = refs.pop(ready[0])
        try:
            result = ray.get(ready[0])
        except Exception as err:  # noqa: BLE001  (Ray already retried it)
            result = Failure(f"{type(err).__name__}: {err}", retries + 1)
        yield Done(task, result)  # Ray does not say how often it retried


def _call(fn, args):
    return fn(*args)


def connect_ray(address: str):
    """Ray, connected to the cluster at ``address`` ("auto", "host:port" or "ray://host:port");
    a RuntimeError naming the address if it does not answer as one within ``RAY_TIMEOUT``."""
    try:
        import ray
    except ImportError as err:
        raise RuntimeError("--ray-address needs Ray: pip install 'marketsoccer[ray]'") from err
    if ray.is_initialized():
        return ray
    check_ray_address(address)
    failure: list[BaseException] = []

    def connect() -> None:
        try:
            ray.init(address=address, log_to_driver=False, logging_level=logging.ERROR)
        except BaseException as err:  # noqa: BLE001  (handed to the caller below)
            failure.append(err)

    thread = threading.Thread(target=connect, name="ray-connect", daemon=True)
    with _stderr_aside():  # Ray's C++ client logs every retry there; the outcome is our one line
        thread.start()
        thread.join(RAY_TIMEOUT)
    if thread.is_alive():
        raise RuntimeError(f"no Ray cluster answers at {address} within {RAY_TIMEOUT:.0f} s")
    if failure:
        raise RuntimeError(f"no Ray cluster at {address}: {failure[0]}") from None
    return ray


@contextlib.contextmanager
def _stderr_aside():
    """File descriptor 2 pointed at a scratch file for the block (what native code writes too)."""
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as scratch:
        os.dup2(scratch.fileno(), 2)
        try:
            yield
        finally:
            sys.stderr.flush()
            os.dup2(saved, 2)
            os.close(saved)


def check_ray_address(address: str, timeout: float = 5.0) -> None:
    """A host:port address must accept a connection within ``timeout`` seconds: a RuntimeError
    naming the address. "auto" and ray:// addresses are Ray's to resolve."""
    if address == "auto" or "://" in address:
        return
    host, sep, port = address.rpartition(":")
    if not sep or not port.isdigit():
        raise ValueError(f"--ray-address {address!r}: expected auto, host:port or ray://host:port")
    try:
        socket.create_connection((host, int(port)), timeout=timeout).close()
    except OSError as err:
        raise RuntimeError(f"no Ray cluster answers at {address}: {err.strerror or err}") from None


PR_SET_PDEATHSIG = 1  # linux/prctl.h


def die_with_parent(parent: int) -> None:
    """Make this (worker) process end when process ``parent`` does, even under ``kill -9``, and leave
    Ctrl-C to the parent: on Linux
    the kernel sends SIGKILL at the parent's death (prctl PR_SET_PDEATHSIG); everywhere a watcher
    thread exits as soon as the parent is gone (the process is re-parented)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # a Ctrl-C is the parent's to handle, not a traceback each
    if sys.platform.startswith("linux"):
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    if os.getppid() != parent:  # the parent died before the line above took effect
        os._exit(1)

    def watch() -> None:
        while os.getppid() == parent:
            threading.Event().wait(1.0)
        os._exit(1)

    threading.Thread(target=watch, name="parent-watch", daemon=True).start()


def worker_pool(workers: int) -> ProcessPoolExecutor:
    """A pool of ``workers`` processes that die with this one. Spawned, not forked: a worker starts
    clean whatever the parent has imported or opened."""
    return ProcessPoolExecutor(
        max_workers=workers,
        mp_context=get_context("spawn"),
        initializer=die_with_parent,
        initargs=(os.getpid(),),
    )


__all__ = [
    "Done",
    "Failure",
    "Task",
    "Workers",
    "connect_ray",
    "die_with_parent",
    "run_tasks",
    "worker_cap",
    "worker_pool",
]
