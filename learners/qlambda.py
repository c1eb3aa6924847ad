"""Q(lambda) over tile-coded features: Watkins's and Peng's versions with sparse replacing traces."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass

import numpy as np

from configs import Rule, check, one_of, problem, real, setting, whole

from learners import checkpoint, kernels
from learners.tiles import TileCoder, TileCoderConfig

ALGORITHMS = ("watkins", "peng")


UNIT = real(ge=0, le=1)


@dataclass(frozen=True)
class QLambdaConfig:
    """Hyperparameters of Q(lambda). Defaults follow keepaway's published settings where it has one."""

    algorithm: str = setting(
        "watkins",
        """"watkins" (traces cut after an exploring action) or "peng" (Peng and Williams 1996:
        traces kept, the target mixes the taken action's value and the greedy one's).""",
        one_of(*ALGORITHMS),
    )
    alpha: float = setting(0.125, "Step size, divided by the number of active features.", real(gt=0, le=10))
    gamma: float = setting(0.99, "Discount per step (per unit of duration in semi-MDP steps).", UNIT)
    lambda_: float = setting(0.9, "Trace decay.", UNIT)
    epsilon: float = setting(0.01, "Exploration rate at the first decision.", UNIT)
    epsilon_final: float | None = setting(
        None,
        "None: constant epsilon; else the rate reached after epsilon_decay_decisions.",
        Rule(lambda v: v is None or UNIT.ok(v), "None or " + UNIT.expected),
    )
    epsilon_decay_decisions: int = setting(
        0, "Decisions over which epsilon moves linearly to epsilon_final.", whole(ge=0)
    )
    trace_cutoff: float = setting(0.01, "Traces below this are dropped.", real(gt=0, lt=1))
    heuristic_weight: float = setting(
        0.0,
        "HAQL's xi: the greedy choice maximises Q(s, a) + xi [a == heuristic].",
        real(ge=0, le=1e6),
    )

    def __post_init__(self):
        more = []
        if self.epsilon_final is not None and not self.epsilon_decay_decisions > 0:
            more.append(problem(self, "epsilon_decay_decisions", "> 0 when epsilon_final is set"))
        check(self, more)


class QLambdaAgent:
    """One learning agent: a tile coder, a weight table (its own or shared) and its own traces.

    Call `begin_episode(obs)` for the first action, then `step(reward, next_obs, ...)` after every
    decision; it learns from the transition and returns the next action (None once the episode is over).
    The weight table has shape (n_features, n_actions); pass another agent's `weights` (or use
    `teammate`) to let several agents learn one table together.

    A `heuristic` action (any call that chooses) makes the choice heuristically accelerated, as in
    Bianchi, Ribeiro and Costa's HAQL: the greedy action maximises Q(s, a) + heuristic_weight for the
    heuristic's action and Q(s, a) for the others, so an agent with an empty table follows the
    heuristic and leaves it where it has learnt better. Learning itself is unchanged (the targets
    bootstrap on max Q); for Watkins's version, following the heuristic against Q is exploring.
    """

    def __init__(
        self,
        coder: TileCoder,
        n_actions: int,
        config: QLambdaConfig = QLambdaConfig(),
        *,
        rng: np.random.Generator | int,
        weights: np.ndarray | None = None,
        backend: str = "auto",
    ):
        self.coder, self.n_actions, self.config, self.backend = coder, int(n_actions), config, backend
        self.rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
        shape = (coder.n_features, self.n_actions)
        if weights is None:
            weights = np.zeros(shape)
        elif weights.shape != shape or weights.dtype != np.float64 or not weights.flags.c_contiguous:
            raise ValueError(
                f"weights: expected a C-contiguous float64 array of shape {shape}, "
                f"got {weights.dtype} {weights.shape}"
            )
        self.weights = weights
        self._w = weights.reshape(-1)  # a view: updates reach every agent sharing the table
        self._k = kernels.kernels(backend)
        self._e = np.zeros(self._w.size)
        self._live = np.empty(self._w.size, dtype=np.int64)
        self._n_live = 0
        self._step_size = config.alpha / coder.n_active
        self._all_actions = list(range(self.n_actions))
        self._idx = self._action = self._allowed = None
        self.decisions = 0

    def teammate(self, rng: np.random.Generator | int) -> QLambdaAgent:
        """A new agent learning into this agent's weight table, with its own traces."""
        return QLambdaAgent(
            self.coder, self.n_actions, self.config, rng=rng, weights=self.weights, backend=self.backend
        )

    @property
    def epsilon(self) -> float:
        c = self.config
        if c.epsilon_final is None:
            return c.epsilon
        return c.epsilon + min(self.decisions / c.epsilon_decay_decisions, 1.0) * (
            c.epsilon_final - c.epsilon
        )

    @property
    def traces(self) -> dict[int, float]:
        """The live eligibility traces, {flat weight index (feature * n_actions + action): trace}."""
        on = self._live[: self._n_live]
        return dict(zip(on.tolist(), self._e[on].tolist()))

    def features(self, obs) -> np.ndarray:
        obs = np.asarray(obs, dtype=np.float64)
        if obs.shape != (self.coder.n_inputs,):
            raise ValueError(f"observation: expected shape ({self.coder.n_inputs},), got {obs.shape}")
        return self.coder.indices(obs)

    def q_values(self, obs) -> np.ndarray:
        return self._k["q"](self.weights, self.features(obs))

    def greedy_action(self, obs, mask=None, heuristic: int | None = None) -> int:
        """The best allowed action, without learning or exploring (ties broken at random)."""
        return self._greedy(self.q_values(obs).tolist(), self._allowed_actions(mask), heuristic)

    def begin_episode(self, obs, mask=None, heuristic: int | None = None) -> int:
        self._n_live = self._k["clear"](self._e, self._live, self._n_live)
        self._idx, self._allowed = self.features(obs), self._allowed_actions(mask)
        self._action = self._choose(self._k["q"](self.weights, self._idx).tolist(), self._allowed, heuristic)
        return self._action

    def step(
        self,
        reward: float,
        next_obs,
        terminated: bool = False,
        truncated: bool = False,
        mask=None,
        duration: float = 1,
        heuristic: int | None = None,
    ) -> int | None:
        """Learn from the last decision's outcome and return the next action (None when the episode ends).

        For a semi-MDP step, `reward` is the discounted sum over the decision's `duration` steps, and the
        bootstrap and the traces are discounted by gamma ** duration. A terminal state's value is 0;
        after a truncation the next state is bootstrapped from and the episode then ends.
        """
        if self._idx is None:
            raise ValueError("step: expected begin_episode(obs) to start the episode first")
        if not duration > 0:
            raise ValueError(f"duration: expected a positive number of steps, got {duration}")
        c, k, idx, a = self.config, self._k, self._idx, self._action
        q = k["q"](self.weights, idx).tolist()
        discount = c.gamma**duration
        if terminated:
            next_idx = next_allowed = next_action = None
            next_value = 0.0
        else:
            next_idx, next_allowed = self.features(next_obs), self._allowed_actions(mask)
            next_q = k["q"](self.weights, next_idx).tolist()
            next_value = max(next_q[b] for b in next_allowed)  # never bootstrap on a masked action
            next_action = None if truncated else self._choose(next_q, next_allowed, heuristic)
        target = reward + discount * next_value
        over = terminated or truncated
        if c.algorithm == "watkins":
            self._n_live = k["replace"](
                self._e, self._live, self._n_live, idx, a, self.n_actions, self.coder.repeats_possible
            )
            k["apply"](self._w, self._e, self._live, self._n_live, self._step_size * (target - q[a]))
            # cut the traces after an exploratory action, by value: a random pick that is greedy keeps them
            if over or next_q[next_action] < next_value:
                self._n_live = k["clear"](self._e, self._live, self._n_live)
        else:  # Peng: past pairs learn from target - V(s), the current pair from target - Q(s, a)
            value = max(q[b] for b in self._allowed)
            k["apply"](self._w, self._e, self._live, self._n_live, self._step_size * (target - value))
            k["add"](self._w, idx, a, self.n_actions, self._step_size * (target - q[a]))
            if over:
                self._n_live = k["clear"](self._e, self._live, self._n_live)
            else:
                self._n_live = k["replace"](
                    self._e, self._live, self._n_live, idx, a, self.n_actions, self.coder.repeats_possible
                )
        if not over:
            self._n_live = k["decay"](self._e, self._live, self._n_live, discount * c.lambda_, c.trace_cutoff)
        self._idx, self._action, self._allowed = (
            (None, None, None) if over else (next_idx, next_action, next_allowed)
        )
        return next_action

    def _allowed_actions(self, mask) -> list[int]:
        if mask is None:
            return self._all_actions
        m = np.asarray(mask)
        if m.shape != (self.n_actions,) or not ((m == 0) | (m == 1)).all() or not m.any():
            raise ValueError(
                f"action_mask: expected {self.n_actions} values of 0 or 1 with at least one 1, got {m!r}"
            )
        return np.flatnonzero(m).tolist()

    def _greedy(self, q: list[float], allowed: list[int], heuristic: int | None = None) -> int:
        if heuristic is not None:
            if not 0 <= heuristic < self.n_actions:
                raise ValueError(
                    f"heuristic: expected an action 0..{self.n_actions - 1} or None, got {heuristic!r}"
                )
            q = list(q)
            q[heuristic] += self.config.heuristic_weight
        best = max(q[b] for b in allowed)
        ties = [b for b in allowed if q[b] == best]
        return ties[0] if len(ties) == 1 else ties[self.rng.integers(len(ties))]

    def _choose(self, q: list[float], allowed: list[int], heuristic: int | None = None) -> int:
        """Epsilon-greedy over the allowed actions; a masked action is never picked."""
        epsilon = self.epsilon
        self.decisions += 1
        if epsilon > 0.0 and self.rng.random() < epsilon:
            return allowed[self.rng.integers(len(allowed))]
        return self._greedy(q, allowed, heuristic)

    def _meta(self) -> dict:
        return {
            "tile_coder": self.coder.config.to_dict(),
            "qlambda": asdict(self.config),
            "n_actions": self.n_actions,
        }

    def save(self, path, extra: dict | None = None) -> None:
        """Write weights, tile-coder layout and hyperparameters to `path` (.npz).

        `extra` (JSON-able) is stored beside them, e.g. the configuration of the run that trained
        the agent; `checkpoint.read(path)[1]["extra"]` gives it back."""
        checkpoint.write(
            path,
            {"weights": self.weights},
            {**self._meta(), "decisions": self.decisions, "extra": extra or {}},
        )

    def load(self, path) -> None:
        """Load weights saved by `save` into this agent (and every agent sharing its table).

        The checkpoint's tile coder, hyperparameters and number of actions must match this agent's:
        a mismatch is a ValueError naming the first differing field.
        """
        arrays, meta = checkpoint.read(path)
        mine = json.loads(json.dumps(self._meta()))  # tuples as lists, as stored
        theirs = {key: meta.get(key) for key in mine}
        # a hyperparameter added since the checkpoint was written had its default's effect then
        theirs["qlambda"] = {**asdict(QLambdaConfig()), **(theirs["qlambda"] or {})}
        found = checkpoint.first_difference(mine, theirs)
        if found:
            raise ValueError(f"checkpoint {path} does not match this agent: {found}")
        weights = checkpoint.weights(path, arrays, self.weights.shape)
        if not isinstance(meta.get("decisions"), int):
            raise ValueError(
                f"checkpoint {path}: decisions: expected a whole number, got {meta.get('decisions')!r}"
            )
        np.copyto(self.weights, weights)
        self.decisions = meta["decisions"]

    @classmethod
    def from_checkpoint(
        cls,
        path,
        *,
        rng: np.random.Generator | int,
        config: QLambdaConfig | None = None,
        backend: str = "auto",
    ) -> QLambdaAgent:
        """A new agent with the checkpoint's tile coder and weights, and its hyperparameters unless `config`."""
        arrays, meta = checkpoint.read(path)
        try:
            stored = QLambdaConfig(**meta["qlambda"])  # fields added since take their defaults
            coder = TileCoder(TileCoderConfig(**meta["tile_coder"]))
            n_actions, decisions = int(meta["n_actions"]), int(meta["decisions"])
        except (KeyError, TypeError, ValueError) as err:
            raise ValueError(
                f"checkpoint {path}: its metadata does not describe an agent: {type(err).__name__}: {err}"
            ) from None
        agent = cls(coder, n_actions, config or stored, rng=rng, backend=backend)
        np.copyto(agent.weights, checkpoint.weights(path, arrays, agent.weights.shape))
        agent.decisions = decisions
        return agent
