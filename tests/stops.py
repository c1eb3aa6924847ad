"""Stopping a training run in-process at a chosen game, as a kill would, through its ``on_game``
hook (for tests that resume it)."""


class Interrupted(Exception):
    pass


def stop_after(n):
    """on_game hook: the run stops (as if killed) once its ``n``-th game is checkpointed."""
    seen = []

    def on_game(*heard):
        seen.append(heard)
        if len(seen) == n:
            raise Interrupted

    return on_game
