"""Run the marketsoccer command and SIGKILL it at a chosen point, through the points the runner and
the training already pass (each game ``play_games`` yields, ``on_game`` after a checkpoint):

    python tests/kill_hook.py games=N|training=N PIDS_FILE marketsoccer-args...

Before dying it writes the ids of its descendant processes (workers, helpers) to PIDS_FILE, one a
line, so a test can check that none outlives it. Deterministic: no timer, no polling.
"""

import os
import signal
import sys
from pathlib import Path


def descendants(pid: int) -> list[int]:
    parents = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        parents.setdefault(int(fields[1]), []).append(int(stat.parent.name))
    found, todo = [], [pid]
    while todo:
        for child in parents.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def main() -> None:
    where, count = sys.argv[1].split("=")
    pids_file, args = Path(sys.argv[2]), sys.argv[3:]
    seen = []

    def count_one(*_):
        seen.append(1)
        if len(seen) == int(count):
            pids_file.write_text("".join(f"{p}\n" for p in descendants(os.getpid())))
            os.kill(os.getpid(), signal.SIGKILL)  # no chance to tidy up

    import experiments.runner
    import marketql.train

    if where == "games":
        play_games = experiments.runner.play_games

        def hooked(*a, **k):
            for finished in play_games(*a, **k):
                yield finished
                if not finished.resumed:
                    count_one()

        experiments.runner.play_games = hooked
    else:
        train = marketql.train.train

        def hooked(*a, on_game=None, **k):
            def both(*args):
                on_game(*args)
                count_one()

            return train(*a, on_game=both, **k)

        marketql.train.train = hooked
    from cli.main import app

    app(args)


if __name__ == "__main__":
    main()
