"""Training MarketQL: Q(lambda) over CMAC chooses the passive players' roles of the market team.

Read it top to bottom: the hyperparameters (``TrainConfig``), one training game
(``play_training_game``), the run folder, the loop that plays games in rounds (``train``), and the
learning curves (``evaluate`` and ``plot_learning_curve``).

The learner sits behind ``market.parallel_env`` (MarketCoordinator): agents ``blue_1..blue_4``
see the paper's 33-value state and choose one of four roles; the goalie and the primary attacker
stay with the market. The four players learn one weight table together (a team learning as one,
as in keepaway). The env's reward is the goals (+1, -1); the training adds an exactly
potential-based shaping of the ball's progress, F = gamma^k Phi(s') - Phi(s) with
Phi = ``shaping`` * ball x / half length, which leaves the best policies what they are (Ng, Harada
and Russell 1999).

A run trains ``seeds`` learners, each its own, so its curves can be trusted across seeds. Each
round, every seed plays ``round_games`` games that start from its current weights, in parallel
worker processes or on a Ray cluster, and adds their weight changes in game order: the same seed
and ``round_games`` train the same weights however many processes play them. At every ``eval_every`` games
(and before the first) the greedy policy of each seed is played against ``eval_opponents`` on
held-out seeds; ``learning_curve.png`` shows their mean and 95% band across seeds.

The run folder: ``config.json``; per seed ``seed_K/metrics.jsonl`` (a line per game) and
``seed_K/checkpoints/`` (atomic, each carrying this config, its count of games and the package
version; the last ``keep_checkpoints`` and those of the curve's points are kept); ``evals.jsonl``
(every evaluation game, resumable), ``curve.json`` and ``learning_curve.png``. ``resume``
continues from each seed's last good checkpoint with the stored configuration: a different one is
refused, and so is a checkpoint whose config or count is not the run's (a copy from another run).
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from importlib.metadata import version
from pathlib import Path

import numpy as np

from configs import Rule, check, one_of, problem, real, setting, whole
from soccer_env.config import PHYSICS, FieldConfig
from soccer_env.teams import team_spec

from experiments.pool import Failure, Task, Workers
from experiments.runfolder import open_run, write_atomically
from experiments.runner import MAX_MINUTES, GameSpec, kwargs_of, run_games
from experiments.stats import mean_ci
from learners import QLambdaAgent, QLambdaConfig, StateLayout, TileCoder, checkpoint, paper_tiling
from learners.qlambda import ALGORITHMS
from market import N_ACTIONS
from market.config import VARIANTS
from market.roles import as_action
from marketql.roles import role_summary

PROBABILITY = real(ge=0, le=1)
TRAINING_SEEDS = 10_000_000
"""Training games are played on seeds from here on, evaluation games from ``EVAL_SEEDS``: none
is a seed of the paper's tables (0-99 and 1000-1099) or of the tuner (1,000,000-9,999,999)."""
EVAL_SEEDS = 20_000_000


NAMES = Rule(
    lambda v: isinstance(v, str) and all(name.strip() for name in v.split(",")),
    "team names separated by commas",
)


@dataclass(frozen=True)
class TrainConfig:
    """Every choice of a training run. The paper gives the learner (Peng's Q(lambda), CMAC, the
    state, the roles) and the opponent type (a moderate team); the rest is ours: docs/training.md
    says why each default is what it is, with the runs behind it."""

    opponents: str = setting(
        "riy",
        """Training opponents, registered names separated by commas, one after the other game by
        game (a curriculum); "market" trains against MarketTeam itself. The paper: a moderate team.""",
        NAMES,
    )
    games: int = setting(200, "Training games of each seed.", whole(ge=1, le=10**6))
    seeds: int = setting(
        3, "Learners trained, each on its own seed: the curves' spread.", whole(ge=1, le=100)
    )
    minutes: float = setting(10.0, "Length of a training game.", real(ge=0.05, le=MAX_MINUTES))
    seed: int = setting(0, "The first learner's seed; the others follow it.", whole(ge=0, le=10**6))
    algorithm: str = setting(
        "peng",
        """"peng" (the paper's: Peng and Williams 1996) or "watkins" (traces cut after exploring).""",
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
        "paper",
        """Tile preset of learners.paper_tiling: "paper" (four distance bands by quadrant, the
        paper's quantisation) or "fine" (offset tilings of each object's distance and angle).""",
        one_of("paper", "fine"),
    )
    decision_interval: int = setting(
        10,
        """Field steps per role decision (the paper: 1, every step): a semi-MDP step; a role held
        for 0.5 s has time to show its worth.""",
        whole(ge=1, le=12_000),
    )
    shaping: float = setting(
        1.0,
        """Weight of the potential-based shaping, Phi = shaping * ball x / half length (0: goals
        only, a reward a few times a game).""",
        real(ge=0, le=100),
    )
    heuristic_weight: float = setting(
        0.0,
        """HAQL's heuristic weight (learners.QLambdaConfig): the greedy role maximises Q plus this
        for the role the market itself gives (0: plain Q(lambda), the paper's).""",
        real(ge=0, le=1e6),
    )
    physics: str = setting(
        "soccerbots", "The field's physics: SoccerBots' rules or rigid bodies.", one_of(*PHYSICS)
    )
    round_games: int = setting(
        2,
        """Games of each seed per round, each from the round's starting weights (they can be played
        at once). Part of the experiment: the same seed and round_games train the same weights
        however many processes play them.""",
        whole(ge=1, le=64),
    )
    eval_every: int = setting(50, "Games between two points of the learning curve.", whole(ge=1, le=10**6))
    eval_games: int = setting(
        6, "Games a curve point plays against each evaluation opponent, from both ends.", whole(ge=0, le=1000)
    )
    eval_opponents: str = setting("riy,aikhomog", "Opponents of the curve's greedy games.", NAMES)
    keep_checkpoints: int = setting(
        3, "Checkpoints kept of each seed besides the curve's points (the newest).", whole(ge=1, le=10**6)
    )

    def __post_init__(self) -> None:
        more = []
        if (
            PROBABILITY.ok(self.epsilon)
            and PROBABILITY.ok(self.epsilon_final)
            and self.epsilon_final > self.epsilon
        ):
            more.append(problem(self, "epsilon_final", f"<= epsilon ({self.epsilon})"))
        if type(self.eval_games) is int and self.eval_games % 2:
            more.append(problem(self, "eval_games", "an even number: each seed from both ends"))
        check(self, more)

    def check_teams(self) -> None:
        """Every opponent is a registered team (a ValueError naming the unknown one)."""
        for name in self.opponent_list + self.eval_list:
            team_spec(name)

    @property
    def opponent_list(self) -> list[str]:
        return [name.strip() for name in self.opponents.split(",")]

    @property
    def eval_list(self) -> list[str]:
        return [name.strip() for name in self.eval_opponents.split(",")]

    @property
    def field_config(self) -> FieldConfig:
        return FieldConfig(physics=self.physics)

    @property
    def steps(self) -> int:
        return self.field_config.cycles(self.minutes)

    def tile_coder(self):
        """MarketQL's tiling of the 33-value state; the nearest player's number, 1..4, is a category."""
        return paper_tiling(self.tiling, StateLayout(n_categories=5))

    def qlambda(self, game: int = 0) -> QLambdaConfig:
        """The learner's hyperparameters for one game, epsilon on its schedule."""
        frac = game / max(self.games - 1, 1)
        return QLambdaConfig(
            algorithm=self.algorithm,
            alpha=self.alpha,
            gamma=self.gamma,
            lambda_=self.lambda_,
            epsilon=self.epsilon + frac * (self.epsilon_final - self.epsilon),
            heuristic_weight=self.heuristic_weight,
        )

    def env_kwargs(self, game: int) -> dict:
        """Games alternate ends, so the learner meets the field from both, and go through the
        opponents in turn."""
        opponents = self.opponent_list
        return {
            "opponent": opponents[game % len(opponents)],
            "home_side": ("west", "east")[game % 2],
            "max_cycles": max(1, self.steps // self.decision_interval),
            "decision_interval": self.decision_interval,
            "field_config": self.field_config,
        }

    def game_seed(self, seed_index: int, game: int) -> int:
        return TRAINING_SEEDS + (self.seed + seed_index) * 100_000 + game

    def curve_games(self) -> int:
        """The learning curve's games: every seed at every point, and MarketTeam once, against
        every evaluation opponent."""
        return (len(self.points()) * self.seeds + 1) * len(self.eval_list) * self.eval_games

    def points(self) -> list[int]:
        """The curve's points: games done at each evaluation (0, every eval_every, the last)."""
        return sorted({*range(0, self.games, self.eval_every), self.games})


# ---------------------------------------------------------------------- one training game
_SESSION: dict = {}
"""What a worker process keeps between games: the tile coder and the envs (never an agent's state)."""


def coder_of(config: TrainConfig) -> TileCoder:
    """This process's tile coder for ``config`` (built once: its tables take a while)."""
    key = json.dumps(asdict(config), sort_keys=True)
    if _SESSION.get("key") != key:
        _SESSION.update(key=key, coder=TileCoder(config.tile_coder()), envs={})
    return _SESSION["coder"]


def agents_for(
    config: TrainConfig, weights, seed_index: int, game: int, decisions: int
) -> list[QLambdaAgent]:
    """The four learning agents of a training game, on one table starting from a copy of
    ``weights`` (zeros for None), with the game's epsilon and generators."""
    coder = coder_of(config)
    table = np.zeros((coder.n_features, N_ACTIONS)) if weights is None else np.array(weights, np.float64)
    rngs = [np.random.default_rng([config.seed + seed_index, game, k]) for k in range(4)]
    first = QLambdaAgent(coder, N_ACTIONS, config.qlambda(game), rng=rngs[0], weights=table)
    agents = [first] + [first.teammate(rng=rng) for rng in rngs[1:]]
    for agent in agents:
        agent.decisions = decisions  # the run's count so far, as a loaded checkpoint restores it
    return agents


def _env(config: TrainConfig, game: int):
    import market

    coder_of(config)
    kwargs = config.env_kwargs(game)
    key = (kwargs["opponent"], kwargs["home_side"])
    if key not in _SESSION["envs"]:
        _SESSION["envs"][key] = market.parallel_env(**kwargs)
    return _SESSION["envs"][key]


def play_training_game(config: TrainConfig, seed_index: int, weights, game: int, decisions: int) -> dict:
    """Training game ``game`` of seed ``seed_index`` from ``weights``: the weight change and the
    game's figures. Everything is seeded from (seed, game): a game replays exactly."""
    agents = agents_for(config, weights, seed_index, game, decisions)
    env = _env(config, game)
    names = env.possible_agents
    start = time.perf_counter()
    obs, infos = env.reset(seed=config.game_seed(seed_index, game))
    phi = config.shaping * env.view().ball[0] / env.field_config.half_length
    actions = {
        a: agent.begin_episode(obs[a], infos[a]["action_mask"], heuristic(infos[a]))
        for a, agent in zip(names, agents)
    }
    shared = {
        "attack": [0, 0],
        "defence": [0, 0],
    }  # [decisions with two passive players in one role, decisions]
    while env.agents:
        passive = [actions[a] for a in names if not infos[a]["overridden"]]
        situation = "attack" if env.view().ball[0] > 0 else "defence"
        shared[situation][0] += len(passive) != len(set(passive))
        shared[situation][1] += 1
        obs, rewards, terms, truncs, infos = env.step(actions)
        steps = max(infos[names[0]]["steps"], 1)
        phi_next = config.shaping * env.view().ball[0] / env.field_config.half_length
        shaped = config.gamma**steps * phi_next - phi  # potential-based: the best policies stay the best
        phi = phi_next
        actions = {}
        for a, agent in zip(names, agents):
            nxt = agent.step(
                rewards[a] + shaped,
                obs[a],
                terms[a],
                truncs[a],
                infos[a]["action_mask"],
                steps,
                heuristic(infos[a]),
            )
            if nxt is not None:
                actions[a] = nxt
    seconds = time.perf_counter() - start
    score = infos[names[0]]["score"]
    return {
        "delta": agents[0].weights - (0.0 if weights is None else weights),
        "decisions": sum(agent.decisions for agent in agents) // len(agents),
        "record": {
            "game": game,
            "seed": config.game_seed(seed_index, game),
            "opponent": config.env_kwargs(game)["opponent"],
            "home_side": config.env_kwargs(game)["home_side"],
            "goals_for": score["blue"],
            "goals_against": score["red"],
            "goal_difference": score["blue"] - score["red"],
            "epsilon": agents[0].epsilon,
            "shared_role_attack": shared["attack"][0] / max(shared["attack"][1], 1),
            "shared_role_defence": shared["defence"][0] / max(shared["defence"][1], 1),
            "seconds": seconds,
        },
    }


def heuristic(info: dict) -> int | None:
    """The market's own role for a player: the learner's heuristic (HAQL), when it has a weight."""
    return as_action(info["role"])


# ---------------------------------------------------------------------- the run folder
def seed_dir(run: Path, seed_index: int) -> Path:
    return Path(run) / f"seed_{seed_index}"


def checkpoint_path(run: Path, seed_index: int, games_done: int) -> Path:
    return seed_dir(run, seed_index) / "checkpoints" / f"games_{games_done:05d}.npz"


def checkpoints(run: Path, seed_index: int) -> list[Path]:
    """A seed's checkpoints, oldest first."""
    return sorted((seed_dir(run, seed_index) / "checkpoints").glob("games_*.npz"))


def save_checkpoint(
    run: Path, config: TrainConfig, seed_index: int, weights, games_done: int, decisions: int
) -> Path:
    """Atomic, and carrying the run's config, the plays it trained with, its count and the version."""
    agent = agents_for(config, weights, seed_index, max(games_done - 1, 0), decisions)[0]
    path = checkpoint_path(run, seed_index, games_done)
    path.parent.mkdir(parents=True, exist_ok=True)
    extra = {
        "train_config": asdict(config),
        "seed_index": seed_index,
        "games_done": games_done,
        "plays": asdict(VARIANTS["paper"]),
        "package_version": version("marketsoccer"),
    }
    agent.save(path, extra=extra)
    return path


def prune(run: Path, config: TrainConfig, seed_index: int) -> None:
    """Keep the newest ``keep_checkpoints`` of a seed and those at the curve's points."""
    points = set(config.points())
    found = checkpoints(run, seed_index)
    for path in found[: -config.keep_checkpoints]:
        if int(path.stem.split("_")[1]) not in points:
            path.unlink(missing_ok=True)


def last_good_checkpoint(run: Path, config: TrainConfig, seed_index: int, warn: Callable[[str], None]):
    """Weights, games done and decisions of a seed's newest good checkpoint, passing over (with a
    warning each) those a crash or a disk left unreadable and those that are not this run's (another
    config, or a count that is not its name's); (None, 0, 0) when there is none."""
    shape = (coder_of(config).n_features, N_ACTIONS)
    for path in reversed(checkpoints(run, seed_index)):
        try:
            arrays, meta = checkpoint.read(path)
            weights = checkpoint.weights(path, arrays, shape)
            extra = meta.get("extra", {})
            done, decisions = int(extra["games_done"]), int(meta["decisions"])
            if extra.get("train_config") != json.loads(json.dumps(asdict(config))):
                raise ValueError(f"checkpoint {path} was trained with another configuration than this run's")
            if done != int(path.stem.split("_")[1]) or extra.get("seed_index") != seed_index:
                raise ValueError(
                    f"checkpoint {path} says {done} games of seed {extra.get('seed_index')}, not its name's"
                )
        except (ValueError, KeyError, TypeError) as err:
            message = str(err) if str(path) in str(err) else f"checkpoint {path}: {type(err).__name__}: {err}"
            warn(f"{message}: passed over for the checkpoint before it")
            continue
        return weights, done, decisions
    return None, 0, 0


def read_metrics(run: Path, seed_index: int, done: int) -> list[dict]:
    """A seed's records of its first ``done`` games; the file rewritten atomically to hold just
    those (the games after the last checkpoint are played again). A damaged line is a ValueError
    naming the file, the line and the way out."""
    path = seed_dir(run, seed_index) / "metrics.jsonl"
    lines = path.read_text().splitlines() if path.exists() else []
    records = []
    for number, line in enumerate(lines[:done], start=1):
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError:
            raise ValueError(
                f"{path} line {number} is damaged: delete the line (its game is then played again) or train into another --out"
            ) from None
    if len(lines) != len(records):
        write_atomically(path, "".join(json.dumps(r) + "\n" for r in records))
    return records


# ---------------------------------------------------------------------- the loop
@dataclass
class Learner:
    """One seed's training, as it stands between rounds."""

    index: int
    weights: np.ndarray
    done: int
    decisions: int
    records: list[dict]


def start_run(
    config: TrainConfig | None, run: Path, resume: bool, warn: Callable[[str], None]
) -> tuple[TrainConfig, list[Learner]]:
    """The run's config and its learners: a new run (nothing written before the config and its teams
    are known good) or the stored one, each seed at its last good checkpoint."""
    run = Path(run)
    config = open_run(TrainConfig, config, run, resume, "training", check=TrainConfig.check_teams)
    learners = []
    for k in range(config.seeds):
        folder = seed_dir(run, k) / "checkpoints"
        if folder.is_dir():
            for tmp in checkpoint.remove_temporary(folder):
                warn(f"removed {tmp}, left by a save that was interrupted")
        weights, done, decisions = last_good_checkpoint(run, config, k, warn)
        if weights is None:
            weights = np.zeros((coder_of(config).n_features, N_ACTIONS))
            save_checkpoint(run, config, k, weights, 0, 0)  # the curve's first point: nothing learnt
        learners.append(Learner(k, weights, done, decisions, read_metrics(run, k, done)))
    return config, learners


def train(
    config: TrainConfig | None,
    run: Path,
    resume: bool = False,
    on_game: Callable[[int, dict], None] | None = None,
    on_warning: Callable[[str], None] | None = None,
    ray_address: str | None = None,
    processes: int | None = None,
) -> list[list[dict]]:
    """Train (or, with ``resume``, continue) the run in folder ``run``; return each seed's records.
    ``on_game(seed_index, record)`` hears of every game as its round is saved; ``processes``
    (default: one a game of a round, as many as the machine holds) run the rounds' games."""
    warn = on_warning or (lambda message: None)
    config, learners = start_run(config, run, resume, warn)
    run = Path(run)
    with Workers(processes or config.seeds * config.round_games, 1, ray_address) as workers:
        while any(learner.done < config.games for learner in learners):
            play_round(workers, run, config, learners, on_game)
    for learner in learners:
        prune(run, config, learner.index)
    return [learner.records for learner in learners]


def play_round(workers: Workers, run: Path, config: TrainConfig, learners: list, on_game) -> None:
    """One round: ``config.round_games`` games of every seed, all at once. A seed whose games all
    finished keeps its round even when another seed's game failed (then a RuntimeError)."""
    tasks = [
        Task(
            f"{learner.index}/{game}",
            play_training_game,
            (config, learner.index, learner.weights, game, learner.decisions),
        )
        for learner in learners
        for game in range(learner.done, min(learner.done + config.round_games, config.games))
    ]
    outcomes = {task.key: outcome for task, outcome, _ in workers.run(tasks)}
    failures = [
        f"training game {key} (seed/game) failed after a retry: {outcome.error}"
        for key, outcome in outcomes.items()
        if isinstance(outcome, Failure)
    ]
    for learner in learners:
        mine = [outcomes[task.key] for task in tasks if task.key.startswith(f"{learner.index}/")]
        if mine and not any(isinstance(outcome, Failure) for outcome in mine):
            finish_round(run, config, learner, mine, on_game)
    if failures:
        raise RuntimeError("; ".join(failures))


def finish_round(run: Path, config: TrainConfig, learner: Learner, outcomes: list[dict], on_game) -> None:
    """A round of one seed: its weight changes added in game order, its records appended, then its
    checkpoint (a crash between the two replays the round's games and trims their lines)."""
    for outcome in outcomes:
        learner.weights = learner.weights + outcome["delta"]
    learner.decisions = max(o["decisions"] for o in outcomes)
    learner.done += len(outcomes)
    metrics = seed_dir(run, learner.index) / "metrics.jsonl"
    with metrics.open("a") as f:
        for outcome in outcomes:
            f.write(json.dumps(outcome["record"]) + "\n")
        f.flush()
        os.fsync(f.fileno())
    save_checkpoint(run, config, learner.index, learner.weights, learner.done, learner.decisions)
    prune(run, config, learner.index)
    for outcome in outcomes:
        learner.records.append(outcome["record"])
        if on_game is not None:
            on_game(learner.index, outcome["record"])


# ---------------------------------------------------------------------- the learning curves
def eval_spec(config: TrainConfig, team: str, kwargs: dict, opponent: str, i: int) -> GameSpec:
    """Evaluation game ``i`` against ``opponent``: held-out seeds, alternate ends."""
    return GameSpec(
        team,
        opponent,
        seed=EVAL_SEEDS + i // 2,
        home_side=("west", "east")[i % 2],
        max_cycles=config.steps,
        home_kwargs=kwargs_of(kwargs),
        field_config=config.field_config,
    )


def curve_specs(config: TrainConfig, run: Path) -> list[tuple[int | None, int, GameSpec]]:
    """(seed index, games done, spec) of every greedy game of the learning curve: each seed's
    checkpoint at each point, against each evaluation opponent, on the same held-out seeds; and
    MarketTeam's games on those seeds (seed index None), the line the learner has to beat."""
    out = []
    for k in range(config.seeds):
        for point in config.points():
            kwargs = {"checkpoint": str(checkpoint_path(run, k, point))}
            for opponent in config.eval_list:
                out += [
                    (k, point, eval_spec(config, "marketql", kwargs, opponent, i))
                    for i in range(config.eval_games)
                ]
    for opponent in config.eval_list:
        out += [(None, 0, eval_spec(config, "market", {}, opponent, i)) for i in range(config.eval_games)]
    return out


def evaluate(
    config: TrainConfig,
    run: Path,
    workers: int = 1,
    ray_address: str | None = None,
    on_result=None,
    warn=None,
) -> dict:
    """Play the learning curve's games (resuming ``evals.jsonl``); write and return ``curve.json``:
    ``points``, per opponent and point, each seed's mean goal difference and their mean with its
    95% CI across seeds; ``market``, MarketTeam's mean on the same games with its CI over them;
    ``roles``, how the last checkpoints used their roles in those games (marketql.roles.role_summary)."""

    run = Path(run)
    plan = curve_specs(config, run)
    report = run_games(
        [spec for *_, spec in plan],
        workers,
        run / "evals.jsonl",
        ray_address=ray_address,
        on_result=on_result,
    )
    for line in report.skipped:
        (warn or print)(line)
    points: dict = {}
    market: dict = {}
    last: list[dict] = []
    for (k, point, spec), result in zip(plan, report.results):
        if result is None:
            continue
        if k is None:
            market.setdefault(spec.away, []).append(result.goal_difference)
            continue
        cell = points.setdefault(spec.away, {}).setdefault(str(point), {"by_seed": {}})
        cell["by_seed"].setdefault(str(k), []).append(result.goal_difference)
        if point == config.games:
            last.append(result.home_stats)
    for cells in points.values():
        for cell in cells.values():
            cell["by_seed"] = {k: float(np.mean(v)) for k, v in cell["by_seed"].items()}
            mean, (lo, hi) = mean_ci(list(cell["by_seed"].values()))
            cell.update(mean=mean, ci95=[lo, hi])
    curve = {
        "points": points,
        "market": {
            opp: dict(zip(("mean", "ci95"), mean_ci(gds)), games=len(gds)) for opp, gds in market.items()
        },
        "roles": role_summary(last) if last else {},
    }
    write_atomically(run / "curve.json", json.dumps(curve, indent=1) + "\n")
    plot_learning_curve(run, config, curve)
    return curve


def plot_learning_curve(run: Path, config: TrainConfig, curve: dict) -> None:
    """learning_curve.png: the greedy policy's goal difference against each evaluation opponent at
    each point, mean and 95% band across seeds, and MarketTeam's on the same games (dashed); below, the training games' running goal
    difference and how often two passive players shared a role."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.5, 6.5), sharex=True)
    for opponent, cells in curve["points"].items():
        points = sorted(int(p) for p in cells)
        mean = np.array([cells[str(p)]["mean"] for p in points])
        lo = np.array([cells[str(p)]["ci95"][0] for p in points])
        hi = np.array([cells[str(p)]["ci95"][1] for p in points])
        (line,) = top.plot(points, mean, marker="o", label=f"greedy v {opponent}")
        top.fill_between(
            points, np.maximum(lo, mean - 20), np.minimum(hi, mean + 20), alpha=0.2, color=line.get_color()
        )
        if opponent in curve["market"]:
            top.axhline(
                curve["market"][opponent]["mean"],
                ls="--",
                lw=1,
                color=line.get_color(),
                label=f"MarketTeam v {opponent}",
            )
    top.axhline(0, color="grey", lw=0.8)
    top.set_ylabel("mean goal difference, 95% band over seeds")
    top.set_title(f"MarketQL: {config.seeds} seeds, {config.algorithm}, trained against {config.opponents}")
    if curve["points"]:  # no curve when eval_games is 0
        top.legend(loc="best", fontsize=8)
    for k in range(config.seeds):
        path = seed_dir(run, k) / "metrics.jsonl"
        rows = [json.loads(line) for line in path.read_text().splitlines()] if path.exists() else []
        if rows:
            games = [r["game"] + 1 for r in rows]
            window = max(1, min(10, len(rows)))
            shared = np.convolve(  # the mean of the last ``window`` games, where there are as many
                [(r["shared_role_attack"] + r["shared_role_defence"]) / 2 for r in rows],
                np.ones(window) / window,
                "valid",
            )
            bottom.plot(
                games[window - 1 :], shared, lw=1, label=f"seed {k}: two passive players share a role"
            )
    bottom.set_xlabel("training games")
    bottom.set_ylabel("share of decisions")
    bottom.legend(loc="best", fontsize=7)
    fig.tight_layout()
    fig.savefig(Path(run) / "learning_curve.png", dpi=110)
    plt.close(fig)


def latest_checkpoint(run: Path, seed_index: int = 0) -> Path:
    """A seed's newest checkpoint (the policy Table 2 plays), or FileNotFoundError naming the run."""
    found = checkpoints(run, seed_index)
    if not found:
        raise FileNotFoundError(f"no checkpoint in {seed_dir(run, seed_index) / 'checkpoints'}")
    return found[-1]
