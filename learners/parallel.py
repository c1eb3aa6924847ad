"""Driving a PettingZoo ParallelEnv (Box observations, Discrete actions) with Q(lambda) agents."""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from learners.presets import per_variable_tiling
from learners.qlambda import QLambdaAgent, QLambdaConfig
from learners.tiles import TileCoder, TileCoderConfig


def action_mask(info: dict | None) -> np.ndarray | None:
    """The agent's mask from its info dict (`info["action_mask"]`, 1 = allowed), or None."""
    return None if not info else info.get("action_mask")


def flat(observation) -> np.ndarray:
    """A Box observation of any shape as the flat float vector the tile coder reads."""
    return np.asarray(observation, dtype=np.float64).reshape(-1)


def make_agents(
    env,
    tiling: TileCoderConfig | None = None,
    config: QLambdaConfig = QLambdaConfig(),
    *,
    rng: np.random.Generator | int,
    shared: bool = True,
    tiles: int = 8,
    tilings: int = 8,
    backend: str = "auto",
) -> dict[str, QLambdaAgent]:
    """One agent per `env.possible_agents`, all on one tile coder; with `shared`, all on one weight table.

    Without `tiling`, each observation variable is tiled on its own (`tiles` tiles, `tilings` tilings)
    over the observation space's bounds, which must then be finite.
    """
    names = list(env.possible_agents)
    obs_spaces, act_spaces = [env.observation_space(a) for a in names], [env.action_space(a) for a in names]
    for name, o, s in zip(names, obs_spaces, act_spaces):
        if not isinstance(o, spaces.Box) or not isinstance(s, spaces.Discrete):
            raise ValueError(
                f"{name}: expected a Box observation space and a Discrete action space, got {o} and {s}"
            )
    if len({o.shape for o in obs_spaces}) > 1 or len({int(s.n) for s in act_spaces}) > 1:
        raise ValueError(
            "observation_space/action_space: expected the same shapes for every agent, "
            f"got {sorted({o.shape for o in obs_spaces})} and {sorted({int(s.n) for s in act_spaces})}"
        )
    if tiling is None:
        low, high = obs_spaces[0].low, obs_spaces[0].high
        if not (np.isfinite(low).all() and np.isfinite(high).all()):
            raise ValueError(
                "tiling: the observation space is unbounded; expected a TileCoderConfig "
                "(e.g. per_variable_tiling(low, high)) with finite bounds"
            )
        tiling = per_variable_tiling(low, high, tiles, tilings)
    coder, n_actions = TileCoder(tiling), int(act_spaces[0].n)
    rngs = (rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)).spawn(len(names))
    first = QLambdaAgent(coder, n_actions, config, rng=rngs[0], backend=backend)
    agents = {names[0]: first}
    for name, r in zip(names[1:], rngs[1:]):
        agents[name] = (
            first.teammate(r) if shared else QLambdaAgent(coder, n_actions, config, rng=r, backend=backend)
        )
    return agents


def run_episode(
    env, agents: dict[str, QLambdaAgent], *, seed: int | None = None, learn: bool = True
) -> dict[str, float]:
    """Play one episode; each agent learns from its own transitions (greedy and frozen when not `learn`).

    Returns each agent's undiscounted return.
    """
    observations, infos = env.reset(seed=seed)
    missing = set(env.agents) - set(agents)
    if missing:
        raise ValueError(
            f"agents: expected a QLambdaAgent for every agent of the env, missing {sorted(missing)}"
        )
    offset = {a: int(env.action_space(a).start) for a in env.agents}
    first = QLambdaAgent.begin_episode if learn else QLambdaAgent.greedy_action
    actions = {a: first(agents[a], flat(observations[a]), action_mask(infos.get(a))) for a in env.agents}
    returns = dict.fromkeys(env.agents, 0.0)
    while env.agents:
        observations, rewards, terminations, truncations, infos = env.step(
            {a: offset[a] + act for a, act in actions.items()}
        )
        actions = {}
        for a, reward in rewards.items():
            returns[a] += float(reward)
            done = terminations[a] or truncations[a]
            if learn:
                nxt = agents[a].step(
                    float(reward),
                    flat(observations[a]),
                    terminations[a],
                    truncations[a],
                    action_mask(infos.get(a)),
                )
            else:
                nxt = (
                    None
                    if done
                    else agents[a].greedy_action(flat(observations[a]), action_mask(infos.get(a)))
                )
            if nxt is not None:
                actions[a] = nxt
    return returns
