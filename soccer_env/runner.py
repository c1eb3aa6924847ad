"""Many games at once: in this process, in worker processes, or on a Ray cluster.

A game is a ``GameSpec`` (teams by registered name with their keyword arguments, seed, end, length),
so it is fully determined by its spec: results are the same whichever way the games are run.

Nothing finished is lost. With a ``results_path`` every game is appended to a JSON-lines file as it
finishes (flushed and fsynced), and a later run with the same path skips the games already there.
A game that raises, or whose worker process dies, is retried ``retries`` times on a fresh worker;
after that it is reported in ``RunReport.failed`` and the other games go on.
"""

from __future__ import annotations

import json
import os
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import asdict, dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Callable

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

    @property
    def key(self) -> str:
        """A stable name of the game, used to resume."""
        return json.dumps([self.home, dict(self.home_kwargs), self.away, dict(self.away_kwargs),
                           self.seed, self.home_side, self.max_cycles], sort_keys=True)


def kwargs_of(mapping: dict | None) -> tuple:
    """Team keyword arguments in GameSpec's form."""
    return tuple(sorted((mapping or {}).items()))


def play_game(spec: GameSpec) -> MatchResult:
    """Play one game from its spec (the function workers run)."""
    return play_match(spec.home, spec.away, seed=spec.seed, max_cycles=spec.max_cycles,
                      home_side=spec.home_side, home_kwargs=dict(spec.home_kwargs),
                      away_kwargs=dict(spec.away_kwargs))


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


def _load(path: Path) -> dict[str, MatchResult]:
    done = {}
    if path.exists():
        text = path.read_text()
        if text and not text.endswith("\n"):  # a line cut short by a crash: drop it, replay its game
            text = text[: text.rfind("\n") + 1]
            path.write_text(text)
        for line in text.splitlines():
            row = json.loads(line)
            result = row["result"]
            result["score"] = tuple(result["score"])
            result["kicks"] = tuple(result["kicks"])
            result["goal_times"] = [tuple(g) for g in result["goal_times"]]
            done[row["key"]] = MatchResult(**result)
    return done


def _append(path: Path, spec: GameSpec, result: MatchResult) -> None:
    with path.open("a") as f:
        f.write(json.dumps({"key": spec.key, "spec": asdict(spec), "result": result.to_dict()}) + "\n")
        f.flush()
        os.fsync(f.fileno())


def run_games(specs: list[GameSpec], workers: int = 1, results_path: str | Path | None = None,
              retries: int = 1, ray_address: str | None = None,
              on_result: Callable[[GameSpec, MatchResult], None] | None = None,
              game: Callable[[GameSpec], MatchResult] = play_game) -> RunReport:
    """Play every game of ``specs`` and return their results in order.

    ``workers`` > 1 uses that many processes; ``ray_address`` ("auto" or "host:port") runs the
    games as Ray tasks instead. ``on_result`` is called in this process after each game, in the
    order they finish (for progress bars). ``game`` is the function that plays a spec.
    """
    if workers < 1:
        raise ValueError(f"workers must be at least 1, got {workers}")
    path = Path(results_path) if results_path is not None else None
    done = _load(path) if path is not None else {}
    report = RunReport(results=[None] * len(specs))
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
                    finish(spec, game(spec))
                    break
                except Exception as err:  # noqa: BLE001  (reported, and the other games go on)
                    if not failed_attempt(spec, err):
                        break
    else:
        _run_in_processes(list(pending.values()), workers, game, finish, failed_attempt, report.retried)
    for key in report.failed:
        report.retried.pop(key, None)
    return report


def _run_in_processes(specs: list[GameSpec], workers: int, game, finish, failed_attempt,
                      retried: dict[str, int]) -> None:
    lost = _pool_round(specs, workers, game, finish, failed_attempt)
    # a dead worker takes every game still in its pool down with it: replay each of those alone,
    # so that a crash is charged to the game that caused it
    for spec in lost:
        retried[spec.key] = retried.get(spec.key, 0) + 1
        while _pool_round([spec], 1, game, finish, failed_attempt) and failed_attempt(
                spec, BrokenProcessPool("its worker process died")):
            pass


def _pool_round(specs: list[GameSpec], workers: int, game, finish, failed_attempt) -> list[GameSpec]:
    """Play ``specs`` in one pool of worker processes; return the games lost to a dead worker."""
    lost: list[GameSpec] = []
    # spawn, not fork: a worker starts clean whatever the parent has imported or opened
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
        running = {pool.submit(game, spec): spec for spec in specs}
        while running:
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for fut in finished:
                spec = running.pop(fut)
                try:
                    finish(spec, fut.result())
                except BrokenProcessPool:
                    lost.append(spec)
                except Exception as err:  # noqa: BLE001  (reported, and the other games go on)
                    if not failed_attempt(spec, err):
                        continue
                    if lost:
                        lost.append(spec)
                    else:
                        running[pool.submit(game, spec)] = spec
    return lost


def _run_on_ray(pending: dict[str, GameSpec], address: str, retries: int, game, finish, report) -> None:
    try:
        import ray
    except ImportError as err:
        raise RuntimeError("--ray-address needs Ray: pip install 'marketsoccer[ray]'") from err
    if not ray.is_initialized():
        ray.init(address=address, log_to_driver=False)
    remote = ray.remote(max_retries=retries, retry_exceptions=True)(game)
    refs = {remote.remote(spec): spec for spec in pending.values()}
    while refs:
        ready, _ = ray.wait(list(refs), num_returns=1)
        spec = refs.pop(ready[0])
        try:
            finish(spec, ray.get(ready[0]))
        except Exception as err:  # noqa: BLE001  (Ray already retried it)
            report.failed[spec.key] = f"{type(err).__name__}: {err}"
