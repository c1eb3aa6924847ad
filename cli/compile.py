"""``marketsoccer compile``: every kernel compiled ahead, so no game waits for numba.

The kernels compile on first use and are cached (soccer_env/jit.py): the first game of a fresh
install, or after an edit of the sources, waits up to half a minute while its team's and its
field's kernels compile. This plays a few steps of every team on both physics, of the market's
coordinator and of the learner, which compiles and caches them all.
"""

from __future__ import annotations

import time

from rich.console import Console

from cli.common import stage

console = Console()


def compile_kernels() -> None:
    """Compile every kernel ahead (the field's, every team's, the market's and the learner's) into
    the cache, so no later game waits for numba."""
    import numpy as np

    from soccer_env import FieldConfig, list_teams, play_match
    from soccer_env.jit import cache_root
    from soccer_env.teams import needs_arguments

    import market
    from learners import QLambdaAgent, StateLayout, TileCoder, paper_tiling

    start = time.perf_counter()
    teams = [name for name in list_teams() if not needs_arguments(name)]
    jobs = [(physics, team) for physics in ("soccerbots", "rigid") for team in teams]
    with stage("compiling", len(jobs) + 2, 0) as step:
        for k, (physics, team) in enumerate(jobs, start=1):
            play_match(team, "idle", max_cycles=5, field_config=FieldConfig(physics=physics))
            step(k)
        env = market.parallel_env(opponent="idle", max_cycles=5)
        env.reset(seed=0)
        while env.agents:
            env.step(dict.fromkeys(env.agents, 1))
        step(len(jobs) + 1)
        for kind in ("paper", "fine"):
            agent = QLambdaAgent(TileCoder(paper_tiling(kind, StateLayout(n_categories=5))), 4, rng=0)
            state = np.zeros(33)
            agent.begin_episode(state)
            agent.step(1.0, state)
        step(len(jobs) + 2)
    console.print(f"compiled in {time.perf_counter() - start:.0f} s into {cache_root()}")
