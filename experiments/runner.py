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
with the process that started them, even under ``kill -9`` (experiments/pool.py says how).
``play_games`` streams: it reads specs and yields results one at a time, so a series of any
length holds only the games in flight.
"""

from __future__ import annotations

import dataclasses
import json
import os
import stat
import tempfile
from collections.abc import Callable, Iterable, Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import NamedTuple

from soccer_env.config import FieldConfig
from soccer_env.match import MatchResult, play_match

from experiments.pool import Failure, Task, run_tasks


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


def series(
    team: str,
    opponent: str,
    games: int,
    seed: int,
    minutes: float,
    team_kwargs: dict | None = None,
    field_config: FieldConfig | None = None,
    opponent_kwargs: dict | None = None,
) -> Iterator[GameSpec]:
    """The paper's protocol, one game at a time: ``games`` games from both ends, game i on seed
    ``seed + i // 2``, so each seed is played once from each end."""
    field_config = field_config or FieldConfig()
    steps = field_config.cycles(minutes)
    home, away = kwargs_of(team_kwargs), kwargs_of(opponent_kwargs)
    for i in range(games):
        side = ("west", "east")[i % 2]
        yield GameSpec(team, opponent, seed + i // 2, side, steps, home, away, field_config)


def series_specs(*args, **kwargs) -> list[GameSpec]:
    """``series`` as a list."""
    return list(series(*args, **kwargs))


def steps_of(spec: GameSpec) -> int:
    """The steps the game of ``spec`` lasts."""
    return spec.field_config.max_cycles if spec.max_cycles is None else spec.max_cycles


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


class Finished(NamedTuple):
    """One game of a stream: its spec, its result (None if it failed every attempt) and whether
    it was read back from the results file rather than played."""

    spec: GameSpec
    result: MatchResult | None
    resumed: bool = False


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
    return row["key"], MatchResult.from_dict(row["result"])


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
    is a regular file (with ``folder``, a folder), or nothing yet; missing folders on the way are
    made. A device, a FIFO or a socket is refused: reading /dev/zero never ends."""
    path = Path(path)
    if path.exists() and path.is_dir() != folder:
        kinds = ("file", "folder") if folder else ("folder", "file")
        raise ValueError(f"{what} {path} is a {kinds[0]}: expected a {kinds[1]}")
    if path.exists() and not folder and not stat.S_ISREG(path.stat().st_mode):
        raise ValueError(
            f"{what} {path} is not a regular file (a device, a FIFO or a socket): expected a file"
        )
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

    ``workers`` > 1 uses that many processes (at most what the machine holds: pool.worker_cap);
    ``ray_address`` ("auto" or "host:port") runs the games as Ray tasks instead. ``on_result`` is
    called in this process after each game, in the order they finish (a played one after it is
    saved; those resumed from ``results_path`` first), so a progress bar reaches its total.
    ``game`` is the function that plays a spec.
    """
    report = RunReport(results=[None] * len(specs))
    where: dict[str, list[int]] = {}
    for i, spec in enumerate(specs):
        where.setdefault(spec.key, []).append(i)
    for spec, result, _ in play_games(specs, workers, results_path, retries, ray_address, game, report):
        for i in where[spec.key]:
            report.results[i] = result
        if on_result is not None and result is not None:
            on_result(spec, result)
    return report


def play_games(
    specs: Iterable[GameSpec],
    workers: int = 1,
    results_path: str | Path | None = None,
    retries: int = 1,
    ray_address: str | None = None,
    game: Callable[[GameSpec], MatchResult] = play_game,
    report: RunReport | None = None,
) -> Iterator[Finished]:
    """Each game of ``specs`` with its result (None if it failed every attempt), the resumed ones
    as they are met, the others as they finish; a game that comes twice is played once. ``report``
    (if given) gathers what was resumed, retried, skipped and failed."""
    if not (isinstance(workers, int) and workers >= 1):
        raise ValueError(f"workers: expected a whole number >= 1, got {workers!r}")
    report = report if report is not None else RunReport(results=[])
    path = Path(results_path) if results_path is not None else None
    if path is not None:
        check_writable(path, "results file")
    done = _load(path, report.skipped) if path is not None else {}
    seen: set[str] = set()

    def todo() -> Iterator[Task]:
        for spec in specs:
            if spec.key in seen:
                continue
            seen.add(spec.key)
            found = done.pop(spec.key, None)
            if found is not None and (found.seed, found.home_side, found.steps) != (
                spec.seed,
                spec.home_side,
                steps_of(spec),
            ):
                report.skipped.append(
                    f"{path}: the line of game {spec.key} holds another game's result: played again"
                )
                found = None
            if found is not None:
                report.resumed += 1
                resumed.append(Finished(spec, found, resumed=True))
                continue
            yield Task(spec.key, game, (spec,))

    resumed: list[Finished] = []
    for task, outcome, retried in run_tasks(todo(), workers, retries, ray_address):
        yield from resumed
        resumed.clear()
        spec = task.args[0]
        if retried:
            report.retried[spec.key] = retried
        if isinstance(outcome, Failure):
            report.failed[spec.key] = outcome.error
            yield Finished(spec, None)
            continue
        if path is not None:
            _append(path, spec, outcome)  # before it is counted: a crash after this loses nothing
        yield Finished(spec, outcome)
    yield from resumed
