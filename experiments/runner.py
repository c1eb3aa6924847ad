"""Many games at once: in this process, in worker processes, or on a Ray cluster.

A game is a ``GameSpec`` (teams by registered name with their keyword arguments, seed, end, length,
field), so it is fully determined by its spec: results are the same whichever way the games are run.

Nothing finished is lost. With a ``results_path`` every game is appended to a JSON-lines file as it
finishes (flushed and fsynced), and a later run with the same path skips the games already there.
A line of that file that cannot be read (cut by a crash, blank, garbage, a missing or extra field)
is skipped, reported in ``RunReport.skipped`` with its line number, and its game played again;
the file's other lines are kept. A results file that cannot be written fails before any game.
A game that raises, or whose worker process dies, is retried ``retries`` times on a fresh worker;
after that it is reported in ``RunReport.failed`` and the other games go on. Worker processes die
with the process that started them, even under ``kill -9`` (``worker_pool``).
"""

from __future__ import annotations

import ctypes
import dataclasses
import json
import os
import signal
import socket
import sys
import tempfile
import threading
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import asdict, dataclass, field
from multiprocessing import get_context
from pathlib import Path

from soccer_env.config import FieldConfig
from soccer_env.match import MatchResult, play_match


@dataclass(frozen=True)
class GameSpec:
    home: str
    away: str
    seed: int
    home_side: str = "west"
    max_cycles: int | None = None
    home_kwargs: tuple = ()
    """Keyword arguments of the home team, as sorted (name, value) pairs (hashable, JSON-able)."""
    away_kwargs: tuple = ()
    field_config: FieldConfig = dataclasses.field(default_factory=FieldConfig)
    """The field the game is played on (its physics, geometry and rules)."""

    @property
    def key(self) -> str:
        """A stable name of the game, used to resume: every field value is in it, so a game played
        on another field (or physics) is never taken for this one."""
        return json.dumps(
            [
                self.home,
                dict(self.home_kwargs),
                self.away,
                dict(self.away_kwargs),
                self.seed,
                self.home_side,
                self.max_cycles,
                dataclasses.asdict(self.field_config),
            ],
            sort_keys=True,
        )


MAX_MINUTES = 1440.0
"""The longest game anything here plays: a day of simulated time (a bound that catches typos and inf)."""


def kwargs_of(mapping: dict | None) -> tuple:
    """Team keyword arguments in GameSpec's form."""
    return tuple(sorted((mapping or {}).items()))


def series_specs(
    team: str,
    opponent: str,
    games: int,
    seed: int,
    minutes: float,
    team_kwargs: dict | None = None,
    field_config=None,
    opponent_kwargs: dict | None = None,
):
    """The paper's protocol: ``games`` games from both ends, each seed played once from each end."""
    field_config = field_config or FieldConfig()
    steps = field_config.cycles(minutes)
    return [
        GameSpec(
            team,
            opponent,
            seed=seed + i // 2,
            home_side=("west", "east")[i % 2],
            max_cycles=steps,
            home_kwargs=kwargs_of(team_kwargs),
            away_kwargs=kwargs_of(opponent_kwargs),
            field_config=field_config,
        )
        for i in range(games)
    ]


def play_game(spec: GameSpec) -> MatchResult:
    """Play one game from its spec (the function workers run)."""
    return play_match(
        spec.home,
        spec.away,
        seed=spec.seed,
        max_cycles=spec.max_cycles,
        home_side=spec.home_side,
        field_config=spec.field_config,
        home_kwargs=dict(spec.home_kwargs),
        away_kwargs=dict(spec.away_kwargs),
    )


@dataclass
class RunReport:
    results: list[MatchResult | None]
    """One per spec, in the specs' order; None for a game that failed every attempt."""
    failed: dict[str, str] = field(default_factory=dict)
    """Game key to the last error, for the games that failed every attempt."""
    retried: dict[str, int] = field(default_factory=dict)
    """Game key to the number of times it was played again: after it raised, or after a worker
    died while it was in that worker's pool (then every game in the pool is replayed, each alone)."""
    resumed: int = 0
    """Games read back from the results file instead of played."""
    skipped: list[str] = field(default_factory=list)
    """One line per unreadable line of the results file (file, line number, why); its game was
    played again."""


RESULT_FIELDS = tuple(f.name for f in dataclasses.fields(MatchResult))


def _result_of(line: bytes) -> tuple[str, MatchResult]:
    """One line of a results file as (game key, result); ValueError saying what is wrong."""
    try:
        row = json.loads(line.decode("utf-8"))
    except UnicodeDecodeError:
        raise ValueError("not UTF-8 text") from None
    except json.JSONDecodeError as err:
        raise ValueError(f"not a JSON object ({err.msg})") from None
    row = row if isinstance(row, dict) else {}
    if not (isinstance(row.get("key"), str) and isinstance(row.get("result"), dict)):
        raise ValueError('expected a JSON object with "key" (a string) and "result" (an object)')
    result = row["result"]
    missing = [name for name in RESULT_FIELDS if name not in result]
    extra = sorted(set(result) - set(RESULT_FIELDS))
    if missing or extra:
        raise ValueError(
            f"result: missing fields {missing}" if missing else f"result: unknown fields {extra}"
        )
    try:
        result = {
            **result,
            "score": tuple(result["score"]),
            "kicks": tuple(result["kicks"]),
            "goal_times": [tuple(g) for g in result["goal_times"]],
        }
    except TypeError as err:
        raise ValueError(f"result: {err}") from None
    return row["key"], MatchResult(**result)


def _load(path: Path, skipped: list[str]) -> dict[str, MatchResult]:
    """The finished games of a results file. An unreadable line is reported in ``skipped`` and left
    in place (its game is played again and appended), except a cut last line (a crash while
    writing), which is cut off so the next line starts clean."""
    done: dict[str, MatchResult] = {}
    if not path.exists():
        return done
    lines = path.read_bytes().split(b"\n")
    tail = lines.pop()  # what follows the last newline: b"" unless the last line was cut or unended
    for number, line in enumerate(lines, start=1):
        try:
            key, result = _result_of(line)
            done[key] = result
        except ValueError as err:
            skipped.append(f"{path} line {number}: {err}: skipped, its game is played again")
    if tail:
        try:
            key, result = _result_of(tail)
            done[key] = result
            with path.open("ab") as f:  # a whole line without its newline: end it before appending
                f.write(b"\n")
        except ValueError:
            skipped.append(
                f"{path} line {len(lines) + 1}: cut short (a crash while writing it): "
                f"removed, its game is played again"
            )
            with path.open("r+b") as f:
                f.truncate(sum(len(line) + 1 for line in lines))
    return done


def _append(path: Path, spec: GameSpec, result: MatchResult) -> None:
    with path.open("a") as f:
        f.write(json.dumps({"key": spec.key, "spec": asdict(spec), "result": result.to_dict()}) + "\n")
        f.flush()
        os.fsync(f.fileno())


def check_writable(path: str | Path, what: str, folder: bool = False) -> None:
    """Fail early if ``path`` cannot be written: a ValueError naming ``what`` and the path. ``path``
    is a file (with ``folder``, a folder); missing folders on the way are made."""
    path = Path(path)
    if path.exists() and path.is_dir() != folder:
        kinds = ("file", "folder") if folder else ("folder", "file")
        raise ValueError(f"{what} {path} is a {kinds[0]}: expected a {kinds[1]}")
    home = path if folder else path.parent
    ancestor = home
    while not ancestor.exists():
        ancestor = ancestor.parent
    if not ancestor.is_dir():
        raise ValueError(f"{what} {path}: {ancestor} is a file, not a folder")
    try:
        home.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=home).close()
        if path.is_file():
            path.open("a").close()
    except OSError as err:
        raise ValueError(f"{what} {path} cannot be written: {err.strerror or err}") from None


def run_games(
    specs: list[GameSpec],
    workers: int = 1,
    results_path: str | Path | None = None,
    retries: int = 1,
    ray_address: str | None = None,
    on_result: Callable[[GameSpec, MatchResult], None] | None = None,
    game: Callable[[GameSpec], MatchResult] = play_game,
) -> RunReport:
    """Play every game of ``specs`` and return their results in order.

    ``workers`` > 1 uses that many processes; ``ray_address`` ("auto" or "host:port") runs the
    games as Ray tasks instead. ``on_result`` is called in this process after each game, in the
    order they finish (for progress bars). ``game`` is the function that plays a spec.
    """
    if workers < 1:
        raise ValueError(f"workers must be at least 1, got {workers}")
    path = Path(results_path) if results_path is not None else None
    report = RunReport(results=[None] * len(specs))
    if path is not None:
        check_writable(path, "results file")
    done = _load(path, report.skipped) if path is not None else {}
    todo: dict[str, list[int]] = {}
    for i, spec in enumerate(specs):
        if spec.key in done:
            report.results[i] = done[spec.key]
            report.resumed += 1
        else:
            todo.setdefault(spec.key, []).append(i)
    pending = {key: specs[idx[0]] for key, idx in todo.items()}

    def finish(spec: GameSpec, result: MatchResult) -> None:
        for i in todo[spec.key]:
            report.results[i] = result
        if path is not None:
            _append(path, spec, result)
        if on_result is not None:
            on_result(spec, result)

    def failed_attempt(spec: GameSpec, error: BaseException) -> bool:
        """Count a failed attempt; True if the game may be tried again."""
        report.retried[spec.key] = report.retried.get(spec.key, 0) + 1
        if report.retried[spec.key] > retries:
            report.failed[spec.key] = f"{type(error).__name__}: {error}"
            return False
        return True

    if ray_address is not None:
        _run_on_ray(pending, ray_address, retries, game, finish, report)
    elif workers == 1:
        for spec in pending.values():
            while True:
                try:
                    result = game(spec)
                except Exception as err:  # noqa: BLE001  (reported, and the other games go on)
                    if not failed_attempt(spec, err):
                        break
                    continue
                finish(spec, result)  # outside the try: failing to save a result is not a failed game
                break
    else:
        _run_in_processes(list(pending.values()), workers, game, finish, failed_attempt, report.retried)
    for key in report.failed:
        report.retried.pop(key, None)
    return report


def _run_in_processes(
    specs: list[GameSpec], workers: int, game, finish, failed_attempt, retried: dict[str, int]
) -> None:
    lost = _pool_round(specs, workers, game, finish, failed_attempt)
    # a dead worker takes every game still in its pool down with it: replay each of those alone,
    # so that a crash is charged to the game that caused it
    for spec in lost:
        retried[spec.key] = retried.get(spec.key, 0) + 1
        while _pool_round([spec], 1, game, finish, failed_attempt) and failed_attempt(
            spec, BrokenProcessPool("its worker process died")
        ):
            pass


def _pool_round(specs: list[GameSpec], workers: int, game, finish, failed_attempt) -> list[GameSpec]:
    """Play ``specs`` in one pool of worker processes; return the games lost to a dead worker."""
    lost: list[GameSpec] = []
    with worker_pool(workers) as pool:
        running = {pool.submit(game, spec): spec for spec in specs}
        while running:
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for fut in finished:
                spec = running.pop(fut)
                try:
                    result = fut.result()
                except BrokenProcessPool:
                    lost.append(spec)
                except Exception as err:  # noqa: BLE001  (reported, and the other games go on)
                    if not failed_attempt(spec, err):
                        continue
                    if lost:
                        lost.append(spec)
                    else:
                        running[pool.submit(game, spec)] = spec
                else:
                    finish(spec, result)
    return lost


PR_SET_PDEATHSIG = 1  # linux/prctl.h


def die_with_parent(parent: int) -> None:
    """Make this (worker) process end when process ``parent`` does, even under ``kill -9``: on Linux
    the kernel sends SIGKILL at the parent's death (prctl PR_SET_PDEATHSIG); everywhere a watcher
    thread exits as soon as the parent is gone (the process is re-parented)."""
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


def check_ray_address(address: str, timeout: float = 5.0) -> None:
    """A host:port address must accept a connection within ``timeout`` seconds (ray.init would
    wait minutes): a RuntimeError naming the address. "auto" and ray:// addresses are Ray's."""
    if address == "auto" or "://" in address:
        return
    host, sep, port = address.rpartition(":")
    if not sep or not port.isdigit():
        raise ValueError(f"--ray-address {address!r}: expected auto, host:port or ray://host:port")
    try:
        socket.create_connection((host, int(port)), timeout=timeout).close()
    except OSError as err:
        raise RuntimeError(f"no Ray cluster answers at {address}: {err.strerror or err}") from None


def _run_on_ray(pending: dict[str, GameSpec], address: str, retries: int, game, finish, report) -> None:
    try:
        import ray
    except ImportError as err:
        raise RuntimeError("--ray-address needs Ray: pip install 'marketsoccer[ray]'") from err
    if not ray.is_initialized():
        check_ray_address(address)
        ray.init(address=address, log_to_driver=False)
    remote = ray.remote(max_retries=retries, retry_exceptions=True)(game)
    refs = {remote.remote(spec): spec for spec in pending.values()}
    while refs:
        ready, _ = ray.wait(list(refs), num_returns=1)
        spec = refs.pop(ready[0])
        try:
            result = ray.get(ready[0])
        except Exception as err:  # noqa: BLE001  (Ray already retried it)
            report.failed[spec.key] = f"{type(err).__name__}: {err}"
            continue
        finish(spec, result)
