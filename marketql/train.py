"""Training MarketQL: Q(lambda) over CMAC chooses the passive players' roles of the market team.

Read it top to bottom: the hyperparameters (``TrainConfig``), one training game
(``play_training_game``), and the loop that plays games in rounds and keeps the run folder
(``train``).

The learner sits behind ``market.parallel_env`` (MarketCoordinator): agents ``blue_1..blue_4``
see the paper's 33-dimensional state and choose one of four roles; the goalie and the primary
attacker stay with the market. The four players learn one weight table together (a team learning
as one, as in keepaway).

Parallel games feed one learner deterministically: each round, ``workers`` games start from the
same weights, each in its own process, and the round's weight changes are added in game order.
With one worker this is plain online training.

The run folder holds ``config.json``, ``metrics.jsonl`` (a line per game), ``checkpoints/`` (one
per round, written atomically, each carrying this config and the package version) and
``learning_curve.png``. ``resume`` continues from the last checkpoint without replaying a game,
with the configuration stored in the folder: a different one is refused. A last checkpoint that
cannot be read (cut by a crash, NaN weights) is passed over, with a warning, for the one before it;
temporary files of interrupted saves are removed.
"""

from __future__ import annotations

import dataclasses
import json
import os
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from importlib.metadata import version
from pathlib import Path

import numpy as np

from configs import check, instance, one_of, problem, real, setting, whole
from soccer_env.config import PHYSICS

from experiments.runner import MAX_MINUTES
from learners.qlambda import ALGORITHMS

PROBABILITY = real(ge=0, le=1)


@dataclass(frozen=True)
class TrainConfig:
    """Every choice of a training run. The paper gives the learner (Q(lambda), CMAC, the state, the
    roles) and the opponent type (a moderate team); the rest is ours: docs/training.md says why."""

    opponent: str = setting(
        "riy", "Training opponent; the paper found a moderate one trains best.", instance(str)
    )
    games: int = setting(40, "Training games.", whole(ge=1, le=10**7))
    minutes: float = setting(10.0, "Length of a training game.", real(gt=0, le=MAX_MINUTES))
    seed: int = setting(0, "Seed of the run: the same seed and options train the same weights.", whole(ge=0))
    algorithm: str = setting(
        "watkins",
        """"watkins" or "peng" (the paper cites Peng and Williams); with the market's heuristic,
        Watkins's learnt the better team (docs/training.md).""",
        one_of(*ALGORITHMS),
    )
    lambda_: float = setting(0.9, "Trace decay lambda.", PROBABILITY)
    alpha: float = setting(0.1, "Step size, divided by the number of active tiles.", real(gt=0, le=10))
    gamma: float = setting(
        0.999, "Discount per field step (50 ms): a horizon of about 1,000 steps, 50 s of play.", PROBABILITY
    )
    epsilon: float = setting(
        0.1, "Exploration at the first game, decaying linearly to ``epsilon_final`` at the last.", PROBABILITY
    )
    epsilon_final: float = setting(0.01, "Exploration at the last game.", PROBABILITY)
    tiling: str = setting(
        "fine", 'Tile preset of learners.paper_tiling: "fine" or "paper".', one_of("fine", "paper")
    )
    decision_interval: int = setting(
        10,
        """Field steps per role decision (the paper: 1, every step). A role held for 0.5 s has time to
        show its worth; docs/training.md compares the two.""",
        whole(ge=1, le=12_000),
    )
    ball_progress_reward: float = setting(
        1.0,
        """Shaping: reward per metre the ball moves towards the opponents' goal (0: goals only, a
        reward a few times a game; docs/training.md compares).""",
        real(ge=-1e3, le=1e3),
    )
    heuristic_weight: float = setting(
        3.0,
        """HAQL's heuristic weight (learners.QLambdaConfig.heuristic_weight): the greedy role is the
        one maximising Q plus this for the role the market itself would give (0: plain Q(lambda), as
        the paper). 3.0 is about the return of three metres of ball progress: the learner leaves the
        market's role only where it has learnt that much better (docs/training.md).""",
        real(ge=0, le=1e6),
    )
    physics: str = setting(
        "soccerbots",
        'The field\'s physics (soccer_env.FieldConfig.physics): "soccerbots" (its rules) or "rigid".',
        one_of(*PHYSICS),
    )
    workers: int = setting(
        1,
        """Games played in parallel per round, each in its own process. Part of the experiment: a
        round's games all start from the same weights, so 2 workers train other weights than 1 (each
        setting replays exactly).""",
        whole(ge=1, le=1024),
    )

    def __post_init__(self) -> None:
        more = []
        if (
            PROBABILITY.ok(self.epsilon)
            and PROBABILITY.ok(self.epsilon_final)
            and self.epsilon_final > self.epsilon
        ):
            more.append(problem(self, "epsilon_final", f"<= epsilon ({self.epsilon})"))
        check(self, more)

    def tile_coder(self):
        """MarketQL's tiling of the state: the preset ``tiling`` over STATE_LAYOUT."""
        from learners import StateLayout, paper_tiling

        # the 33-value state of market_state; the nearest player's number, 1..4, is the category
        return paper_tiling(self.tiling, StateLayout(n_categories=5))

    @property
    def field_config(self):
        """The FieldConfig of the training games."""
        from soccer_env import FieldConfig

        return FieldConfig(physics=self.physics)

    @property
    def steps(self) -> int:
        return self.field_config.cycles(self.minutes)

    def qlambda(self, game: int = 0):
        """The learner's hyperparameters for one game, epsilon on its schedule."""
        from learners import QLambdaConfig

        frac = game / max(self.games - 1, 1)
        epsilon = self.epsilon + frac * (self.epsilon_final - self.epsilon)
        return QLambdaConfig(
            algorithm=self.algorithm,
            alpha=self.alpha,
            gamma=self.gamma,
            lambda_=self.lambda_,
            epsilon=epsilon,
            heuristic_weight=self.heuristic_weight,
        )

    def env_kwargs(self, game: int) -> dict:
        """Games alternate ends, so the learner meets the field from both."""
        return {
            "opponent": self.opponent,
            "home_side": ("west", "east")[game % 2],
            "max_cycles": max(1, self.steps // self.decision_interval),
            "decision_interval": self.decision_interval,
            "field_config": self.field_config,
            "ball_progress_reward": self.ball_progress_reward,
        }

    def game_seed(self, game: int) -> int:
        return self.seed * 100_003 + game


# ---------------------------------------------------------------------- one training game
_SESSION: dict = {}
"""What a process keeps between games: the tile coder and the envs (never an agent's state)."""


def _coder(config: TrainConfig):
    """This process's tile coder for ``config`` (built once: its tables take a while)."""
    key = json.dumps(asdict(config), sort_keys=True)
    if _SESSION.get("key") != key:
        from learners import TileCoder

        _SESSION.update(key=key, coder=TileCoder(config.tile_coder()), envs={})
    return _SESSION["coder"]


def agents_for(config: TrainConfig, weights: np.ndarray | None, game: int, decisions: int) -> list:
    """The four learning agents of training game ``game``, on one table starting from ``weights``
    (a copy: the caller's array is left alone), with the game's epsilon and generators."""
    from learners import QLambdaAgent
    from market import N_ACTIONS

    coder = _coder(config)
    table = np.zeros((coder.n_features, N_ACTIONS)) if weights is None else np.array(weights, np.float64)
    rngs = [np.random.default_rng([config.seed, game, k]) for k in range(4)]
    first = QLambdaAgent(coder, N_ACTIONS, config.qlambda(game), rng=rngs[0], weights=table)
    agents = [first] + [first.teammate(rng=rng) for rng in rngs[1:]]
    for agent in agents:
        agent.decisions = decisions  # the run's count so far, as a loaded checkpoint restores it
    return agents


def _env(config: TrainConfig, game: int):
    import market

    _coder(config)
    kwargs = config.env_kwargs(game)
    envs = _SESSION["envs"]
    if kwargs["home_side"] not in envs:
        envs[kwargs["home_side"]] = market.parallel_env(**kwargs)
    return envs[kwargs["home_side"]]


def play_training_game(config: TrainConfig, weights: np.ndarray, game: int, decisions: int) -> dict:
    """Play training game number ``game`` from ``weights``; return the weight change and the game's
    figures. Everything is seeded from (config.seed, game): a game replays exactly."""
    from market.roles import as_action  # the market's own role: the learner's heuristic

    agents = agents_for(config, weights, game, decisions)
    env = _env(config, game)
    names = env.possible_agents
    start = time.perf_counter()
    obs, infos = env.reset(seed=config.game_seed(game))
    actions = {
        a: agent.begin_episode(obs[a], infos[a]["action_mask"], as_action(infos[a]["role"]))
        for a, agent in zip(names, agents)
    }
    shared = {"attack": [0, 0], "defence": [0, 0]}  # [decisions with two players in one role, decisions]
    roles_taken = np.zeros(4, dtype=np.int64)
    while env.agents:
        chosen = [actions[a] for a in names if not infos[a]["overridden"]]
        situation = "attack" if env.view().ball[0] > 0 else "defence"
        shared[situation][0] += len(chosen) != len(set(chosen))
        shared[situation][1] += 1
        np.add.at(roles_taken, chosen, 1)
        obs, rewards, terms, truncs, infos = env.step(actions)
        actions = {}
        for a, agent in zip(names, agents):
            nxt = agent.step(
                rewards[a],
                obs[a],
                terms[a],
                truncs[a],
                infos[a]["action_mask"],
                duration=max(infos[a]["steps"], 1),
                heuristic=as_action(infos[a]["role"]),
            )
            if nxt is not None:
                actions[a] = nxt
    seconds = time.perf_counter() - start
    score = infos[names[0]]["score"]
    return {
        "delta": agents[0].weights - weights,
        "decisions": sum(agent.decisions for agent in agents) // len(agents),
        "record": {
            "game": game,
            "seed": config.game_seed(game),
            "home_side": config.env_kwargs(game)["home_side"],
            "goals_for": score["blue"],
            "goals_against": score["red"],
            "goal_difference": score["blue"] - score["red"],
            "epsilon": agents[0].epsilon,
            "shared_role_attack": shared["attack"][0] / max(shared["attack"][1], 1),
            "shared_role_defence": shared["defence"][0] / max(shared["defence"][1], 1),
            "role_share": (roles_taken / max(roles_taken.sum(), 1)).round(4).tolist(),
            "steps_per_s": config.steps / seconds,
            "seconds": seconds,
        },
    }


# ---------------------------------------------------------------------- the run folder
def checkpoint_path(run: Path, games_done: int) -> Path:
    return run / "checkpoints" / f"games_{games_done:05d}.npz"


def checkpoints(run: Path) -> list[Path]:
    """The run's checkpoints, oldest first."""
    return sorted((run / "checkpoints").glob("games_*.npz"))


def save_checkpoint(
    run: Path, config: TrainConfig, weights: np.ndarray, games_done: int, decisions: int
) -> Path:
    """Atomic, and carrying the run's config and the package version (learners' checkpoint format)."""
    agent = agents_for(config, weights, max(games_done - 1, 0), decisions)[0]
    path = checkpoint_path(run, games_done)
    path.parent.mkdir(parents=True, exist_ok=True)
    agent.save(
        path,
        extra={
            "train_config": asdict(config),
            "games_done": games_done,
            "package_version": version("marketsoccer"),
        },
    )
    return path


def stored_config(run: Path) -> TrainConfig:
    """The configuration a run folder was started with; a ValueError naming the file if unreadable."""
    path = run / "config.json"
    try:
        return TrainConfig(**json.loads(path.read_text()))
    except FileNotFoundError:
        raise FileNotFoundError(f"no training run to resume in {run} ({path.name} is missing)") from None
    except (OSError, ValueError, TypeError) as err:
        raise ValueError(f"{path}: not a training configuration ({err})") from None


def last_good_checkpoint(run: Path, config: TrainConfig, warn: Callable[[str], None]):
    """Weights, games done and decisions of the run's newest readable checkpoint, passing over (with
    a warning each) those a crash or a disk left unreadable; (None, 0, 0) when there is none."""
    from learners import checkpoint
    from market import N_ACTIONS

    shape = (_coder(config).n_features, N_ACTIONS)
    for path in reversed(checkpoints(run)):
        try:
            arrays, meta = checkpoint.read(path)
            weights = checkpoint.weights(path, arrays, shape)
            done, decisions = int(meta["extra"]["games_done"]), int(meta["decisions"])
        except (ValueError, KeyError, TypeError) as err:
            message = str(err) if str(path) in str(err) else f"checkpoint {path}: {type(err).__name__}: {err}"
            warn(f"{message}: passed over for the checkpoint before it")
            continue
        return weights, done, decisions
    return None, 0, 0


def read_run(run: Path, warn: Callable[[str], None] = lambda message: None):
    """The run's config, and the weights, games done and decisions of its last good checkpoint."""
    config = stored_config(run)
    return (config, *last_good_checkpoint(run, config, warn))


def contradictions(stored: TrainConfig, config: TrainConfig) -> list[tuple[str, object, object]]:
    """(field, stored value, given value) wherever ``config`` differs from the run's ``stored`` one."""
    names = [f.name for f in dataclasses.fields(TrainConfig)]
    pairs = [(n, getattr(stored, n), getattr(config, n)) for n in names]
    return [(n, was, now) for n, was, now in pairs if was != now]


def train(
    config: TrainConfig | None,
    run: Path,
    resume: bool = False,
    on_game: Callable[[dict], None] | None = None,
    on_warning: Callable[[str], None] | None = None,
) -> list[dict]:
    """Train (or, with ``resume``, continue) the run in folder ``run``; return every game's record.

    Resuming uses the configuration stored in ``run`` (``config`` may be None); a ``config`` that
    differs from it is a ValueError listing the differences. ``on_warning`` hears of checkpoints
    passed over and temporary files removed (default: nothing is said)."""
    run = Path(run)
    warn = on_warning or (lambda message: None)
    metrics = run / "metrics.jsonl"
    if resume:
        stored = stored_config(run)
        if config is not None and contradictions(stored, config):
            raise ValueError(
                f"{run} holds a run with another configuration ("
                + "; ".join(
                    f"{name} {was!r}, not {now!r}" for name, was, now in contradictions(stored, config)
                )
                + "): resume it with its own, or train into another folder"
            )
        config = stored
        weights, done, decisions = last_good_checkpoint(run, config, warn)
        lines = metrics.read_text().splitlines() if metrics.exists() else []
        metrics.write_text("".join(line + "\n" for line in lines[:done]))  # games past the checkpoint replay
    else:
        if config is None:
            raise ValueError("a new training run needs a TrainConfig")
        if (run / "config.json").exists():
            raise FileExistsError(f"{run} already holds a training run: use --resume, or another --out")
        run.mkdir(parents=True, exist_ok=True)
        (run / "config.json").write_text(json.dumps(asdict(config), indent=2) + "\n")
        weights, done, decisions = None, 0, 0
    if (run / "checkpoints").is_dir():
        from learners import checkpoint

        for tmp in checkpoint.remove_temporary(run / "checkpoints"):
            warn(f"removed {tmp}, left by a save that was interrupted")
    if weights is None:
        weights = agents_for(config, None, 0, 0)[0].weights
    records = [json.loads(line) for line in metrics.read_text().splitlines()] if metrics.exists() else []

    pool = None
    if config.workers > 1:
        from experiments.runner import worker_pool

        pool = worker_pool(config.workers)
    try:
        while done < config.games:
            batch = list(range(done, min(done + config.workers, config.games)))
            if pool is None:
                outcomes = [play_training_game(config, weights, g, decisions) for g in batch]
            else:
                futures = [pool.submit(play_training_game, config, weights, g, decisions) for g in batch]
                outcomes = [f.result() for f in futures]
            for outcome in outcomes:  # in game order, so the sum is the same however the round ran
                weights = weights + outcome["delta"]
            decisions = max(o["decisions"] for o in outcomes)
            done = batch[-1] + 1
            # metrics first: a crash before the checkpoint replays these games and trims their lines
            with metrics.open("a") as f:
                for outcome in outcomes:
                    f.write(json.dumps(outcome["record"]) + "\n")
                f.flush()
                os.fsync(f.fileno())
            save_checkpoint(run, config, weights, done, decisions)
            for outcome in outcomes:
                records.append(outcome["record"])
                if on_game is not None:
                    on_game(outcome["record"])
    finally:
        if pool is not None:
            pool.shutdown(cancel_futures=True)
    plot_learning_curve(records, run / "learning_curve.png", config)
    return records


def plot_learning_curve(records: list[dict], path: Path, config: TrainConfig) -> None:
    """Goal difference per training game with a running mean, and the shared-role rates."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    games = [r["game"] + 1 for r in records]
    gd = np.array([r["goal_difference"] for r in records], dtype=float)
    window = max(1, min(10, len(gd)))
    running = np.convolve(gd, np.ones(window) / window, mode="valid")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
    top.bar(games, gd, color="#9bb7d4", label="goal difference")
    top.plot(games[window - 1 :], running, color="#1f4e79", lw=2, label=f"running mean ({window} games)")
    top.axhline(0, color="grey", lw=0.8)
    top.set_ylabel("goals for - against")
    top.set_title(
        f"MarketQL training against {config.opponent} ({config.algorithm}, lambda {config.lambda_})"
    )
    top.legend(loc="upper left")
    bottom.plot(
        games, [r["shared_role_attack"] for r in records], label="two players share a role, ball in attack"
    )
    bottom.plot(games, [r["shared_role_defence"] for r in records], label="... ball in defence")
    bottom.set_xlabel("training game")
    bottom.set_ylabel("share of decisions")
    bottom.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
