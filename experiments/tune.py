"""Tuning a team's gains with a genetic algorithm (DEAP), as the paper's RIYTeam was tuned.

Read it top to bottom: the choices of a tuning (``TuneConfig``), the genome (a gene in [0, 1] per
field its team's gains class marks ``tune``), the fitness (the mean goal difference of an
individual's games against the opponents, from both ends), the run folder, and the generational
loop (``tune``), written as DEAP's own checkpointing example writes eaSimple's loop.

A team says what may be tuned (``Team.gains``: the constructor's keyword argument and its config
class, whose fields are marked ``configs.setting(tune=(low, high[, "log"]))``), so nothing here
names a team's fields. An individual plays with its gains as that keyword argument, in dict form.

Every game is a ``runner.GameSpec`` played through ``runner.run_games`` (worker processes, or a Ray
cluster), so a game is fully determined by its spec and a tuning is the same whatever the number
of workers. Every individual of a generation plays the same seeds (common random numbers, so
their fitnesses differ by their gains, not by their luck); each generation has seeds of its own;
every seed is at least 1,000,000, never one of the paper's tables' (0-99, 1000-1099).

The run folder holds ``config.json``, ``games/`` (one results file per generation, so a killed
generation resumes game by game, and ``held_out.jsonl``), ``checkpoints/`` (one per generation,
written atomically, each carrying this config and the package version), ``generations.jsonl``,
``fitness_curve.png``, ``best.json`` (the best gains, as the team's keyword arguments) and
``held_out.json`` (the best and the team's default gains played again on seeds no generation used: the
guard against the winner's curse). ``resume`` continues from the last checkpoint with the stored
configuration; a different one is refused (but for ``workers``, which changes no game).
"""

from __future__ import annotations

import dataclasses
import json
import math
import random
import time
import typing
from collections.abc import Callable
from dataclasses import asdict, dataclass
from importlib.metadata import version
from pathlib import Path

import numpy as np

from configs import Rule, check, instance, one_of, problem, real, setting, tunable, whole
from soccer_env.config import PHYSICS, FieldConfig

from experiments import runner
from experiments.runfolder import open_run, write_atomically
from experiments.runner import MAX_MINUTES, series_specs

PROBABILITY = real(ge=0, le=1)
SEED_BASE = 1_000_000
"""Every tuning game's seed is at least this: the paper's tables use seeds 0-99 and 1000-1099."""
MAX_GENERATIONS = 1000
MAX_PAIRS = 1000
"""Seeds per block: a generation's games against one opponent use at most this many seeds."""
HELD_OUT = MAX_GENERATIONS
"""The seed block of the held-out games: one past every generation's."""
TEAM_NAMES = Rule(
    lambda v: isinstance(v, tuple) and len(v) > 0 and all(isinstance(s, str) and s for s in v),
    "a non-empty tuple of team names",
)
EVEN = whole(ge=2, le=2 * MAX_PAIRS)
RESUMABLE_CHANGES = ("workers",)
"""Options a resumed tuning may change: they change no game."""


@dataclass(frozen=True)
class TuneConfig:
    """Every choice of a tuning run. The paper says only that RIYTeam's potential field was "tuned
    by a genetic algorithm"; the rest is ours: docs/tuning.md says why."""

    team: str = setting(
        "riy", "The team tuned: a registered team with gains (Team.gains), such as riy.", instance(str)
    )
    opponents: tuple = setting(
        ("kechze", "schema", "dteam"),
        """The teams the fitness games are played against (registered names): by default the
        middle of the original TeamBots league.""",
        TEAM_NAMES,
    )
    population: int = setting(12, "Individuals in a generation.", whole(ge=2, le=10_000))
    generations: int = setting(
        8,
        """Generations bred after the first, random one (eaSimple's ngen): generations + 1
        populations are played.""",
        whole(ge=0, le=MAX_GENERATIONS - 1),
    )
    games: int = setting(
        4,
        "Games per opponent per individual, each seed from both ends (so even).",
        EVEN,
    )
    minutes: float = setting(5.0, "Length of a tuning game, simulated minutes.", real(gt=0, le=MAX_MINUTES))
    seed: int = setting(
        0,
        "Seed of the run (Python's random, DEAP's generator, and the games' seeds).",
        whole(ge=0, le=10**6),
    )
    workers: int = setting(
        2,
        "Games played in parallel processes; changes no result (a resumed run may change it).",
        whole(ge=1, le=1024),
    )
    crossover: float = setting(0.5, "Probability that two consecutive offspring mate (cxpb).", PROBABILITY)
    blend: float = setting(
        0.5,
        "cxBlend's alpha: a child's gene is drawn this far beyond its parents' on either side (BLX-0.5).",
        real(ge=0, le=2),
    )
    mutation: float = setting(0.3, "Probability that an offspring is mutated (mutpb).", PROBABILITY)
    sigma: float = setting(
        0.1, "Standard deviation of a gene's Gaussian mutation (genes lie in [0, 1]).", real(gt=0, le=1)
    )
    gene_mutation: float = setting(
        0.2, "Probability that each gene of a mutated individual moves (mutGaussian's indpb).", PROBABILITY
    )
    tournament: int = setting(3, "Tournament size of the selection (selTournament).", whole(ge=1, le=10_000))
    hall_of_fame: int = setting(5, "Best individuals ever kept (tools.HallOfFame).", whole(ge=1, le=10_000))
    elites: int = setting(
        1,
        """The hall of fame's best this many re-enter every generation, replayed on its seeds (so
        the best found is never bred out).""",
        whole(ge=0, le=10_000),
    )
    held_out_games: int = setting(
        20,
        """Games per opponent (both ends) played at the end by the best individual and by the
        team's default gains, on seeds no generation used.""",
        EVEN,
    )
    physics: str = setting(
        "soccerbots",
        'The field\'s physics (soccer_env.FieldConfig.physics): "soccerbots" (its rules) or "rigid".',
        one_of(*PHYSICS),
    )

    def __post_init__(self) -> None:
        if isinstance(self.opponents, list):  # as config.json carries it
            object.__setattr__(self, "opponents", tuple(self.opponents))
        more = []
        for name in ("games", "held_out_games"):
            value = getattr(self, name)
            if EVEN.ok(value) and value % 2:
                more.append(problem(self, name, "an even number (each seed from both ends)"))
        if whole().ok(self.tournament) and whole().ok(self.population) and self.tournament > self.population:
            more.append(problem(self, "tournament", f"<= population ({self.population})"))
        if (
            whole().ok(self.elites)
            and whole().ok(self.population)
            and whole().ok(self.hall_of_fame)
            and self.elites > min(self.hall_of_fame, self.population - 1)
        ):
            more.append(problem(self, "elites", "<= hall_of_fame and < population"))
        if TEAM_NAMES.ok(self.opponents) and len(set(self.opponents)) != len(self.opponents):
            more.append(problem(self, "opponents", "different team names"))
        check(self, more)
        from soccer_env.teams.registry import team_spec

        default_gains(self)  # a team with gains, whose defaults lie within their tuning bounds
        for name in self.opponents:
            try:
                team_spec(name)
            except ValueError as err:
                raise ValueError(f"TuneConfig.opponents: {err}") from None

    @property
    def field_config(self) -> FieldConfig:
        return FieldConfig(physics=self.physics)

    @property
    def genome(self) -> list[Gene]:
        return genome(gains_of(self.team)[1])

    def block_seed(self, block: int) -> int:
        """The first seed of a block: generation ``block``'s, or the held-out games' (HELD_OUT)."""
        return SEED_BASE + (self.seed * (MAX_GENERATIONS + 1) + block) * MAX_PAIRS


# ---------------------------------------------------------------------- the genome
@dataclass(frozen=True)
class Gene:
    """One tunable field: a gene in [0, 1] mapped onto [low, high], linearly or logarithmically."""

    name: str
    low: float
    high: float
    log: bool = False
    integer: bool = False
    default: float | None = None
    """The field's default: the value of its gene is the default itself, to the last bit."""

    def value(self, gene: float) -> float | int:
        """The field's value for a gene (clipped to [0, 1])."""
        g = min(max(float(gene), 0.0), 1.0)
        if g in (0.0, 1.0):
            v = self.high if g else self.low
        elif self.log:
            v = math.exp(math.log(self.low) + g * (math.log(self.high) - math.log(self.low)))
        else:
            v = self.low + g * (self.high - self.low)
        v = min(max(v, self.low), self.high)
        if self.default is not None and math.isclose(
            v, self.default, rel_tol=1e-12, abs_tol=1e-15 * (self.high - self.low)
        ):
            v = self.default  # the round trip of a default through its gene is off by an ulp or two
        return round(v) if self.integer else float(v)

    def gene(self, value: float) -> float:
        """The gene of a field's value; a ValueError for a value outside the bounds."""
        if not self.low <= value <= self.high:
            raise ValueError(
                f"{self.name} = {value!r} lies outside its tuning bounds [{self.low}, {self.high}]"
            )
        if self.log:
            return (math.log(value) - math.log(self.low)) / (math.log(self.high) - math.log(self.low))
        return (value - self.low) / (self.high - self.low)


def genome(cls) -> list[Gene]:
    """The genes of a gains class: its ``tune``-marked fields, in field order."""
    types = typing.get_type_hints(cls)
    defaults = {f.name: f.default for f in dataclasses.fields(cls)}
    genes = []
    for name, bounds in tunable(cls).items():
        low, high, *scale = bounds
        log = scale == ["log"]
        if scale not in ([], ["log"]) or not (math.isfinite(low) and math.isfinite(high) and low < high):
            raise ValueError(f"{cls.__name__}.{name}: tune bounds {bounds!r}: expected (low, high[, 'log'])")
        if log and low <= 0:
            raise ValueError(f"{cls.__name__}.{name}: log tune bounds {bounds!r} need low > 0")
        default = defaults[name] if isinstance(defaults[name], (int, float)) else None
        genes.append(Gene(name, float(low), float(high), log, types.get(name) is int, default))
    if not genes:
        raise ValueError(f"{cls.__name__} marks no field with tune=(low, high): nothing to tune")
    return genes


def gains_of(team: str) -> tuple[str, type]:
    """The team's gains: (its constructor's keyword argument, the config class it takes). A
    ValueError for an unknown team, or a team with none."""
    from importlib.metadata import entry_points

    from soccer_env.teams.registry import ENTRY_POINT_GROUP, TEAMS, team_spec

    gains = getattr(team_spec(team).factory, "gains", None)
    if gains is None:
        names = sorted({*TEAMS, *(ep.name for ep in entry_points(group=ENTRY_POINT_GROUP))})
        tunable_teams = []
        for name in names:
            try:
                if getattr(team_spec(name).factory, "gains", None):
                    tunable_teams.append(name)
            except (ImportError, AttributeError, ValueError):  # a plugin that does not load is not listed
                continue
        raise ValueError(
            f"team {team!r} has no gains to tune (Team.gains is None): expected one of "
            + ", ".join(tunable_teams)
        )
    return gains


def decode(genes: list[Gene], individual) -> dict:
    """An individual's gains, as the dict its team's gains argument takes (JSON-able)."""
    return {g.name: g.value(x) for g, x in zip(genes, individual)}


def encode(genes: list[Gene], gains) -> list[float]:
    """The genes of a gains object (the team's defaults)."""
    return [g.gene(getattr(gains, g.name)) for g in genes]


def default_gains(config: TuneConfig) -> dict:
    """The team's defaults, as gains (the tunable fields of its gains class's defaults)."""
    cls = gains_of(config.team)[1]
    return decode(config.genome, encode(config.genome, cls()))


# ---------------------------------------------------------------------- the fitness
def specs_of(config: TuneConfig, gains: dict, block: int, games: int) -> list:
    """The games of one individual: ``games`` against each opponent from seed block ``block``."""
    kwargs = {gains_of(config.team)[0]: gains}
    return [
        spec
        for opponent in config.opponents
        for spec in series_specs(
            config.team,
            opponent,
            games,
            config.block_seed(block),
            config.minutes,
            kwargs,
            config.field_config,
        )
    ]


def play(
    config: TuneConfig,
    gains: list[dict],
    block: int,
    games: int,
    results: Path,
    ray_address: str | None,
    on_game: Callable[[int, int], None],
) -> list[list]:
    """Play every individual's games (one ``run_games``, so the workers are shared by all, and an
    interrupted batch resumes from ``results``); return each individual's results in spec order."""
    specs = [specs_of(config, g, block, games) for g in gains]
    flat = [s for group in specs for s in group]
    done = [0]

    def on_result(spec, result) -> None:
        done[0] += 1
        on_game(done[0], len(flat))

    state = random.getstate()  # DEAP's generator is the GA's alone, whatever a game in this process draws
    report = runner.run_games(
        flat, workers=config.workers, results_path=results, ray_address=ray_address, on_result=on_result
    )
    random.setstate(state)
    on_game(len(flat), len(flat))
    if report.failed:
        key, error = next(iter(report.failed.items()))
        raise RuntimeError(f"{len(report.failed)} tuning games failed (game {key}: {error}): resume to retry")
    out, start = [], 0
    for group in specs:
        out.append(report.results[start : start + len(group)])
        start += len(group)
    return out


def fitness(config: TuneConfig, results: list) -> dict:
    """An individual's fitness, the mean goal difference of its games, and the same by opponent."""
    per = len(results) // len(config.opponents)
    by_opponent = {
        name: float(np.mean([r.goal_difference for r in results[i * per : (i + 1) * per]]))
        for i, name in enumerate(config.opponents)
    }
    return {"fitness": float(np.mean([r.goal_difference for r in results])), "by_opponent": by_opponent}


# ---------------------------------------------------------------------- DEAP
def toolbox_for(config: TuneConfig):
    """DEAP's toolbox: genes uniform in [0, 1], cxBlend and mutGaussian kept inside [0, 1] (DEAP's
    bound-checking decorator), tournament selection."""
    from deap import base, creator, tools

    if not hasattr(creator, "TuneFitness"):
        creator.create("TuneFitness", base.Fitness, weights=(1.0,))
        creator.create("TuneIndividual", list, fitness=creator.TuneFitness)
    n = len(config.genome)
    toolbox = base.Toolbox()
    toolbox.register("gene", random.random)
    toolbox.register("individual", tools.initRepeat, creator.TuneIndividual, toolbox.gene, n)
    toolbox.register("population", tools.initRepeat, list, toolbox.individual)
    toolbox.register("mate", tools.cxBlend, alpha=config.blend)
    toolbox.register("mutate", tools.mutGaussian, mu=0.0, sigma=config.sigma, indpb=config.gene_mutation)
    toolbox.register("select", tools.selTournament, tournsize=config.tournament)
    toolbox.decorate("mate", within_unit())
    toolbox.decorate("mutate", within_unit())
    return toolbox


def within_unit():
    """DEAP's bound-checking decorator: the individuals an operator returns, clipped to [0, 1]."""

    def decorator(operator):
        def wrapper(*args, **kwargs):
            offspring = operator(*args, **kwargs)
            for child in offspring:
                child[:] = [min(max(x, 0.0), 1.0) for x in child]
            return offspring

        return wrapper

    return decorator


def individual(genes):
    from deap import creator

    return creator.TuneIndividual(float(x) for x in genes)


def statistics():
    from deap import tools

    stats = tools.Statistics(key=lambda ind: ind.fitness.values[0])
    for name, fn in (("mean", np.mean), ("std", np.std), ("min", np.min), ("max", np.max)):
        stats.register(name, lambda x, fn=fn: float(fn(x)))
    return stats


# ---------------------------------------------------------------------- the run folder
def checkpoint_path(run: Path, generation: int) -> Path:
    return run / "checkpoints" / f"generation_{generation:03d}.npz"


def results_path(run: Path, generation: int) -> Path:
    return run / "games" / f"generation_{generation:03d}.jsonl"


def save_checkpoint(run: Path, config: TuneConfig, generation: int, population, hof, logbook) -> Path:
    """Everything the loop needs to go on, atomically (learners' checkpoint format): the population
    and the hall of fame with their fitnesses, the logbook, DEAP's random state, the config and the
    package version."""
    from learners import checkpoint

    path = checkpoint_path(run, generation)
    path.parent.mkdir(parents=True, exist_ok=True)
    arrays = {
        "population": np.array([list(ind) for ind in population], dtype=np.float64),
        "population_fitness": np.array([ind.fitness.values[0] for ind in population], dtype=np.float64),
        "hall_of_fame": np.array([list(ind) for ind in hof], dtype=np.float64),
        "hall_of_fame_fitness": np.array([ind.fitness.values[0] for ind in hof], dtype=np.float64),
    }
    version_, state, gauss = random.getstate()
    meta = {
        "tune_config": asdict(config),
        "package_version": version("marketsoccer"),
        "generation": generation,
        "genes": [g.name for g in config.genome],
        "logbook": list(logbook),
        "random_state": [version_, list(state), gauss],
    }
    checkpoint.write(path, arrays, meta)
    return path


def load_checkpoint(path: Path, config: TuneConfig):
    """A checkpoint's generation, population, hall of fame and logbook (and DEAP's random state,
    restored); a ValueError naming the file when it cannot be used."""
    from deap import tools

    from learners import checkpoint

    arrays, meta = checkpoint.read(path)
    try:
        n = len(config.genome)
        genes = [g.name for g in config.genome]
        if meta["genes"] != genes:
            raise ValueError(f"genes {meta['genes']}, not this team's {genes}")
        pop, pop_fit = arrays["population"], arrays["population_fitness"]
        hof_genes, hof_fit = arrays["hall_of_fame"], arrays["hall_of_fame_fitness"]
        if pop.shape != (config.population, n) or hof_genes.shape[1:] != (n,):
            raise ValueError(f"population of shape {pop.shape}, expected {(config.population, n)}")
        if not all(np.isfinite(a).all() for a in (pop, pop_fit, hof_genes, hof_fit)):
            raise ValueError("NaN or infinite genes or fitnesses")
        population = [individual(x) for x in pop]
        for ind, f in zip(population, pop_fit):
            ind.fitness.values = (float(f),)
        hof = tools.HallOfFame(config.hall_of_fame)
        for x, f in reversed(list(zip(hof_genes, hof_fit))):  # worst first: the same order back
            ind = individual(x)
            ind.fitness.values = (float(f),)
            hof.insert(ind)
        logbook = tools.Logbook()
        for row in meta["logbook"]:
            logbook.record(**row)
        version_, state, gauss = meta["random_state"]
        generation = int(meta["generation"])
        random.setstate((version_, tuple(state), gauss))
    except (KeyError, TypeError, ValueError) as err:
        raise ValueError(f"checkpoint {path}: {type(err).__name__}: {err}") from None
    return generation, population, hof, logbook


def last_good_checkpoint(run: Path, config: TuneConfig, warn: Callable[[str], None]):
    """The newest readable checkpoint's contents, passing over (with a warning each) those a crash
    or a disk left unreadable; None when there is none."""
    for path in sorted((run / "checkpoints").glob("generation_*.npz"), reverse=True):
        try:
            return load_checkpoint(path, config)
        except ValueError as err:
            warn(f"{err}: passed over for the checkpoint before it")
    return None


def write_generations(run: Path, logbook) -> None:
    """generations.jsonl: the logbook, a line per generation (rewritten whole, from the checkpoint's)."""
    write_atomically(run / "generations.jsonl", "".join(json.dumps(row) + "\n" for row in logbook))


# ---------------------------------------------------------------------- the loop
def tune(
    config: TuneConfig | None,
    run: Path,
    resume: bool = False,
    ray_address: str | None = None,
    on_game: Callable[[str, int, int], None] | None = None,
    on_generation: Callable[[dict], None] | None = None,
    on_warning: Callable[[str], None] | None = None,
) -> dict:
    """Tune (or, with ``resume``, continue tuning) in folder ``run``; return the summary that
    ``held_out.json`` holds, with the best gains.

    Resuming uses the configuration stored in ``run``: a ``config`` that differs from it (but for
    ``workers``, which is taken from ``config``) is a ValueError listing the differences.
    ``on_game(stage, done, total)`` follows each batch of games ("generation 3", "held out");
    ``on_generation`` hears each generation's record once it is checkpointed."""
    from deap import algorithms, tools

    run = Path(run)
    warn = on_warning or (lambda message: None)
    on_game = on_game or (lambda stage, done, total: None)
    config = open_run(TuneConfig, config, run, resume, "tuning", free=RESUMABLE_CHANGES)
    (run / "games").mkdir(exist_ok=True)
    if (run / "checkpoints").is_dir():
        from learners import checkpoint

        for tmp in checkpoint.remove_temporary(run / "checkpoints"):
            warn(f"removed {tmp}, left by a save that was interrupted")
    ga = Generations(config, run, ray_address, on_game, on_generation)
    restored = last_good_checkpoint(run, config, warn) if resume else None
    if restored is None:
        random.seed(config.seed)
        population = ga.toolbox.population(n=config.population - 1)
        population.insert(0, individual(encode(ga.genes, gains_of(config.team)[1]())))  # the team's defaults
        hof, logbook = tools.HallOfFame(config.hall_of_fame), tools.Logbook()
        ga.record(0, population, hof, logbook, ga.evaluate(population, 0))
        done = 0
    else:
        done, population, hof, logbook = restored
        write_generations(run, logbook)

    # eaSimple's loop, with elitism through the hall of fame and every individual replayed on the
    # generation's seeds (common random numbers: a survivor's old fitness came from other seeds)
    for generation in range(done + 1, config.generations + 1):
        offspring = ga.toolbox.select(population, len(population) - config.elites)
        offspring = algorithms.varAnd(offspring, ga.toolbox, config.crossover, config.mutation)
        offspring += [ga.toolbox.clone(ind) for ind in hof[: config.elites]]
        for ind in offspring:
            del ind.fitness.values
        extra = ga.evaluate(offspring, generation)
        population[:] = offspring
        ga.record(generation, population, hof, logbook, extra)

    return finish(config, run, hof, logbook, ga.defaults, ray_address, on_game)


class Generations:
    """What every generation does: play its population beside the team's default gains, and record it."""

    def __init__(self, config: TuneConfig, run: Path, ray_address, on_game, on_generation):
        self.config, self.run, self.ray_address = config, run, ray_address
        self.on_game, self.on_generation = on_game, on_generation
        self.genes, self.defaults = config.genome, default_gains(config)
        self.toolbox, self.stats = toolbox_for(config), statistics()

    def evaluate(self, population, generation: int) -> dict:
        """Play the population and the team's default gains on the generation's seeds; set fitnesses."""
        config = self.config
        start = time.perf_counter()
        gains = [decode(self.genes, ind) for ind in population] + [self.defaults]
        stage = f"generation {generation}/{config.generations}"
        results = play(
            config,
            gains,
            generation,
            config.games,
            results_path(self.run, generation),
            self.ray_address,
            lambda done, total: self.on_game(stage, done, total),
        )
        scores = [fitness(config, r) for r in results]
        for ind, score in zip(population, scores):
            ind.fitness.values = (score["fitness"],)
        best = max(range(len(population)), key=lambda i: population[i].fitness.values[0])
        return {
            "best_gains": gains[best],
            "best_by_opponent": scores[best]["by_opponent"],
            "defaults": scores[-1]["fitness"],
            "defaults_by_opponent": scores[-1]["by_opponent"],
            "games": len({s.key for g in gains for s in specs_of(config, g, generation, config.games)}),
            "seconds": time.perf_counter() - start,
        }

    def record(self, generation: int, population, hof, logbook, extra: dict) -> None:
        hof.update(population)
        logbook.record(
            generation=generation,
            **self.stats.compile(population),
            hall_of_fame=hof[0].fitness.values[0],
            **extra,
        )
        save_checkpoint(self.run, self.config, generation, population, hof, logbook)
        write_generations(self.run, logbook)
        if self.on_generation is not None:
            self.on_generation(logbook[-1])


def finish(config: TuneConfig, run: Path, hof, logbook, defaults: dict, ray_address, on_game) -> dict:
    """The best gains and the default ones played again on the held-out seeds; best.json,
    held_out.json and the fitness curve."""
    from experiments.stats import mean_ci, summarise

    genes = config.genome
    best = decode(genes, hof[0])
    arg = gains_of(config.team)[0]
    write_atomically(run / "best.json", json.dumps({arg: best}, indent=2) + "\n")
    results = play(
        config,
        [best, defaults],
        HELD_OUT,
        config.held_out_games,
        run / "games" / "held_out.jsonl",
        ray_address,
        lambda done, total: on_game("held out", done, total),
    )
    per = config.held_out_games
    seeds = [config.block_seed(HELD_OUT), config.block_seed(HELD_OUT) + per // 2 - 1]

    def summary(games) -> dict:
        return {
            **summarise(games).to_dict(),
            "by_opponent": {
                name: summarise(games[i * per : (i + 1) * per]).to_dict()
                for i, name in enumerate(config.opponents)
            },
        }

    mean, ci = mean_ci([a.goal_difference - b.goal_difference for a, b in zip(*results)])
    out = {
        "team": config.team,
        "opponents": list(config.opponents),
        "generations": len(logbook) - 1,
        "best_gains": best,
        "default_gains": defaults,
        "best_fitness": hof[0].fitness.values[0],
        "defaults_fitness": logbook[0]["defaults"],
        "held_out": {
            "seeds": seeds,
            "games_per_opponent": per,
            "best": summary(results[0]),
            "defaults": summary(results[1]),
            "difference": {"mean": mean, "ci95": list(ci)},
        },
    }
    write_atomically(run / "held_out.json", json.dumps(out, indent=2) + "\n")
    plot_fitness_curve(list(logbook), run / "fitness_curve.png", config, out["held_out"])
    return out


def plot_fitness_curve(rows: list[dict], path: Path, config: TuneConfig, held_out: dict) -> None:
    """Best and mean fitness per generation, the team's default gains on the same seeds, the hall of
    fame's best so far, and the held-out re-evaluation of the best and the defaults at the right."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    gens = [r["generation"] for r in rows]
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    mean, std = np.array([r["mean"] for r in rows]), np.array([r["std"] for r in rows])
    ax.fill_between(gens, mean - std, mean + std, color="#c6d8ea", label="population mean +- std")
    ax.plot(gens, mean, color="#4a7fb0", lw=1.5, label="population mean")
    ax.plot(
        gens, [r["max"] for r in rows], color="#1f4e79", lw=2, marker="o", ms=3, label="best of generation"
    )
    ax.plot(gens, [r["hall_of_fame"] for r in rows], color="#555", lw=1, ls=":", label="hall of fame's best")
    ax.plot(
        gens, [r["defaults"] for r in rows], color="#c0392b", lw=1.5, ls="--", label="defaults, same seeds"
    )
    x = gens[-1] + 1
    for key, color, dx, label in (
        ("best", "#1f4e79", -0.15, "best, held out (95% CI)"),
        ("defaults", "#c0392b", 0.15, "defaults, held out"),
    ):
        s = held_out[key]
        m, (lo, hi) = s["mean_goal_difference"], s["ci95"]
        ax.errorbar([x + dx], [m], yerr=[[m - lo], [hi - m]], fmt="s", color=color, capsize=3, label=label)
    ax.axhline(0, color="grey", lw=0.8)
    ax.axvline(gens[-1] + 0.5, color="grey", lw=0.5, ls=":")
    ticks = gens[:: max(1, len(gens) // 15)]
    ax.set_xticks([*ticks, x], [*map(str, ticks), "held\nout"])
    ax.set_xlim(-0.5, x + 0.6)
    ax.set_xlabel("generation")
    ax.set_ylabel("mean goal difference a game")
    ax.set_title(
        f"tuning {config.team} against {', '.join(config.opponents)}: a generation is "
        f"{config.population} individuals x {config.games * len(config.opponents)} games of {config.minutes:g} min",
        fontsize=9,
    )
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=3, fontsize=7, frameon=False)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
