"""marketsoccer tune (experiments/tune.py): the genome, the first population, replays (the same seed,
1 or 2 workers, a kill and a resume, a Ray cluster), resume's refusals and the command's errors.
Tiny games: RIYTeam against idle and basic for half a minute, so that goals are scored."""

import dataclasses
import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from test_cli import hooked
from typer.testing import CliRunner

from configs import setting
from soccer_env.teams.riy import RIYWeights

from cli.main import app
from experiments.runfolder import contradictions
from experiments.tune import (
    HELD_OUT,
    RESUMABLE_CHANGES,
    SEED_BASE,
    Gene,
    TuneConfig,
    decode,
    default_gains,
    encode,
    genome,
    load_checkpoint,
    tune,
)

runner = CliRunner()
TINY = {
    "population": 4,
    "generations": 2,
    "games": 2,
    "minutes": 0.5,
    "opponents": ("idle", "basic"),
    "held_out_games": 2,
}
ARGS = [
    "--population",
    "4",
    "--generations",
    "2",
    "--games",
    "2",
    "--minutes",
    "0.5",
    "--opponents",
    "idle,basic",
    "--held-out-games",
    "2",
]


def command(*args):
    result = runner.invoke(app, [str(a) for a in args])
    assert "Traceback" not in result.output
    return result


def generations(run: Path) -> list[dict]:
    """generations.jsonl without the wall times, the one thing a replay may change."""
    rows = [json.loads(line) for line in (run / "generations.jsonl").read_text().splitlines()]
    return [{k: v for k, v in row.items() if k != "seconds"} for row in rows]


def outcome(run: Path) -> tuple:
    return generations(run), json.loads((run / "best.json").read_text()), (run / "held_out.json").read_text()


@pytest.fixture(scope="module")
def tuned(tmp_path_factory):
    """One tiny tuning, serially: the reference the replays are compared with."""
    run = tmp_path_factory.mktemp("tune") / "run"
    summary = tune(TuneConfig(**TINY), run)
    return run, summary


# ---------------------------------------------------------------------- the genome
def test_genes_map_linearly_or_logarithmically_onto_the_bounds():
    linear, log = Gene("a", 0.5, 2.0), Gene("b", 1e-4, 1e-2, log=True)
    assert (linear.value(0), linear.value(0.5), linear.value(1)) == (0.5, 1.25, 2.0)
    assert (log.value(0), log.value(1)) == (1e-4, 1e-2)
    assert log.value(0.5) == pytest.approx(1e-3, rel=1e-12)  # the geometric middle
    assert linear.value(-0.3) == 0.5 and log.value(7) == 1e-2  # genes are clipped to [0, 1]
    for gene in (linear, log):
        for x in (0.0, 0.1, 0.37, 0.9, 1.0):
            assert gene.gene(gene.value(x)) == pytest.approx(x, abs=1e-12)
    with pytest.raises(ValueError, match="outside its tuning bounds"):
        linear.gene(2.5)


def test_the_genome_is_every_field_marked_tune_and_the_defaults_come_back_to_the_bit():
    genes = genome(RIYWeights)
    fields = {f.name: f.metadata["tune"] for f in dataclasses.fields(RIYWeights) if f.metadata["tune"]}
    assert [g.name for g in genes] == list(fields)
    for g in genes:
        assert (g.low, g.high, g.log) == (
            fields[g.name][0],
            fields[g.name][1],
            fields[g.name][2:] == ("log",),
        )
    defaults = RIYWeights()
    assert decode(genes, encode(genes, defaults)) == {g.name: getattr(defaults, g.name) for g in genes}
    assert default_gains(TuneConfig()) == {g.name: getattr(defaults, g.name) for g in genes}
    assert all(0 <= x <= 1 for x in encode(genes, defaults))


def test_bad_tune_marks_and_unmarked_configs_are_refused():
    @dataclasses.dataclass(frozen=True)
    class Bad:
        gain: float = setting(1.0, "A gain.", tune=(0.0, 1.0, "log"))

    @dataclasses.dataclass(frozen=True)
    class Unmarked:
        gain: float = setting(1.0, "A gain.")

    @dataclasses.dataclass(frozen=True)
    class Whole:
        count: int = setting(3, "A count.", tune=(1, 9))

    with pytest.raises(ValueError, match="need low > 0"):
        genome(Bad)
    with pytest.raises(ValueError, match="nothing to tune"):
        genome(Unmarked)
    count = genome(Whole)[0]
    assert count.integer and count.value(0.5) == 5 and isinstance(count.value(0.51), int)


# ---------------------------------------------------------------------- a run
def test_the_default_team_is_in_the_first_population_and_the_run_folder_is_whole(tuned):
    run, summary = tuned
    config = TuneConfig(**TINY)
    generation, population, hof, logbook = load_checkpoint(run / "checkpoints" / "generation_000.npz", config)
    assert generation == 0 and decode(config.genome, population[0]) == default_gains(config)
    rows = generations(run)
    assert [r["generation"] for r in rows] == [0, 1, 2]
    assert rows[0]["defaults"] == population[0].fitness.values[0]  # the same games, played once
    assert summary["best_fitness"] >= rows[0]["defaults"]  # the hall of fame keeps the defaults
    assert summary["best_fitness"] == rows[-1]["hall_of_fame"] == max(r["hall_of_fame"] for r in rows)
    best = json.loads((run / "best.json").read_text())
    assert best == {"weights": summary["best_gains"]}
    RIYWeights(**best["weights"])  # the team's constructor takes it
    for name in ("config.json", "fitness_curve.png", "held_out.json"):
        assert (run / name).stat().st_size > 0
    from learners import checkpoint

    _, meta = checkpoint.read(run / "checkpoints" / "generation_002.npz")
    assert meta["tune_config"] == json.loads((run / "config.json").read_text())
    assert meta["package_version"]


def test_every_seed_is_a_tuning_seed_of_its_own_generation(tuned):
    run, summary = tuned
    seeds = {}
    for path in sorted((run / "games").glob("*.jsonl")):
        specs = [json.loads(line)["spec"] for line in path.read_text().splitlines()]
        seeds[path.stem] = {s["seed"] for s in specs}
        assert {s["home_side"] for s in specs} == {"west", "east"}
        assert all(s["home_kwargs"][0][0] == "weights" for s in specs)  # the gains, in dict form
    assert all(min(s) >= SEED_BASE for s in seeds.values())
    assert all(min(s) >= 1100 or max(s) < 1000 for s in seeds.values())  # never the tables' seeds
    names = sorted(seeds)
    assert names == ["generation_000", "generation_001", "generation_002", "held_out"]
    assert all(not seeds[a] & seeds[b] for a in names for b in names if a < b)
    config = TuneConfig(**TINY)
    assert seeds["held_out"] == {config.block_seed(HELD_OUT)}
    assert summary["held_out"]["seeds"] == [config.block_seed(HELD_OUT)] * 2


def test_the_same_seed_and_options_replay_the_run_with_1_or_2_workers(tuned, tmp_path):
    run, _ = tuned
    tune(TuneConfig(**TINY), tmp_path / "again")
    assert outcome(tmp_path / "again") == outcome(run)
    tune(TuneConfig(**TINY, workers=2), tmp_path / "two")
    assert outcome(tmp_path / "two") == outcome(run)
    tune(TuneConfig(**{**TINY, "generations": 1}, seed=1), tmp_path / "other")
    assert generations(tmp_path / "other")[0]["mean"] != generations(run)[0]["mean"]


def test_a_run_killed_in_a_generation_resumes_to_the_same_result(tuned, tmp_path):
    run, _ = tuned
    out = tmp_path / "run"
    # generation 0 is 16 games (4 individuals x 2 opponents x 2; the defaults are individual 0): killed
    # in generation 1, after its first checkpoint and two of its games
    hooked("tune", "--out", str(out), *ARGS, kill="games=18", tmp_path=tmp_path)
    assert [p.name for p in (out / "checkpoints").iterdir()] == ["generation_000.npz"]
    assert len((out / "games" / "generation_001.jsonl").read_text().splitlines()) == 2
    resumed = command("tune", "--resume", "--out", out, "--json")
    assert resumed.exit_code == 0, resumed.output
    assert outcome(out) == outcome(run)
    assert json.loads(resumed.stdout) == json.loads((run / "held_out.json").read_text())


def test_a_damaged_last_checkpoint_falls_back_to_the_one_before(tuned, tmp_path):
    run, _ = tuned
    out = tmp_path / "run"
    shutil.copytree(run, out)
    last = out / "checkpoints" / "generation_002.npz"
    last.write_bytes(last.read_bytes()[:100])
    resumed = command("tune", "--resume", "--out", out, "--json")
    assert resumed.exit_code == 0, resumed.output
    assert f"checkpoint {last}" in resumed.output and "passed over" in resumed.output
    assert outcome(out) == outcome(run)  # generation 2 bred again, its games read back


@pytest.mark.parametrize(
    "option, value, shown",
    [
        ("--population", 6, "--population 4 (not 6)"),
        ("--opponents", "idle", "--opponents idle,basic (not idle)"),
        ("--sigma", 0.2, "--sigma 0.1 (not 0.2)"),
    ],
)
def test_resume_refuses_options_that_contradict_the_run(tuned, tmp_path, option, value, shown):
    run, _ = tuned
    out = tmp_path / "run"
    shutil.copytree(run, out)
    refused = command("tune", "--resume", "--out", out, option, value)
    assert refused.exit_code == 2 and shown in refused.output
    assert len(refused.output.strip().splitlines()) == 1
    again = command("tune", "--resume", "--out", out, "--population", 4, "--workers", 2, "--json")
    assert again.exit_code == 0, again.output  # the stored values, and workers, are no contradiction
    assert outcome(out) == outcome(run)


def test_contradictions_name_every_option_but_workers():
    config = TuneConfig(**TINY)
    other = dataclasses.replace(config, workers=3, sigma=0.2, seed=4)
    assert contradictions(config, other, RESUMABLE_CHANGES) == [("seed", 0, 4), ("sigma", 0.1, 0.2)]


# ---------------------------------------------------------------------- the command
@pytest.mark.parametrize(
    "args, message",
    [
        (["--team", "nosuch"], "unknown team 'nosuch'"),
        (["--team", "chaser"], "team 'chaser' has no gains to tune"),
        (["--team", "riy-hand"], "team 'riy-hand' has no gains to tune"),  # a fixed reference
        (["--team", "market-restart"], "team 'market-restart' has no gains to tune"),
        (["--opponents", "kechze,zz"], "TuneConfig.opponents: unknown team 'zz'"),
        (["--opponents", "kechze,kechze"], "different team names"),
        (["--games", "3"], "TuneConfig.games: expected an even number"),
        (["--population", "2", "--tournament", "3"], "TuneConfig.tournament: expected <= population (2)"),
        (["--crossover", "1.5"], "TuneConfig.crossover: expected a finite number >= 0 and <= 1"),
        (["--minutes", "inf"], "TuneConfig.minutes"),
        (["--resume"], "no tuning run to resume"),
    ],
)
def test_bad_input_is_one_clear_line(tmp_path, args, message):
    refused = command("tune", "--out", tmp_path / "run", *args)
    assert refused.exit_code == 2 and message in refused.output, refused.output
    assert len(refused.output.strip().splitlines()) == 1
    assert not (tmp_path / "run").exists()


def test_every_tuneconfig_field_is_an_option_and_a_new_run_writes_the_config(tuned, tmp_path):
    import typer

    params = {p.name: p for p in typer.main.get_command(app).commands["tune"].params}
    for f in dataclasses.fields(TuneConfig):
        assert f.name in params and "[default: " in params[f.name].help, f.name
    run, _ = tuned
    assert json.loads((run / "config.json").read_text()) == json.loads(
        json.dumps(dataclasses.asdict(TuneConfig(**TINY)))
    )
    taken = command("tune", "--out", run)
    assert taken.exit_code == 2 and "already holds a tuning run" in taken.output


def test_the_command_prints_the_result(tuned, tmp_path):
    run, summary = tuned
    out = tmp_path / "run"
    shutil.copytree(run, out)
    shown = command("tune", "--resume", "--out", out)
    assert shown.exit_code == 0, shown.output
    for text in ("riy tuned: 2 generations", "held out", "default", "attack_swing", "fitness_curve.png"):
        assert text in shown.stdout
    assert math.isfinite(summary["held_out"]["difference"]["mean"])


@pytest.mark.slow
def test_tuning_on_a_ray_cluster_gives_the_same_result(tuned, tmp_path):
    import ray

    run, _ = tuned
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        done = command("tune", "--out", tmp_path / "ray", *ARGS, "--ray-address", "auto", "--json")
    finally:
        ray.shutdown()
    assert done.exit_code == 0, done.output
    assert outcome(tmp_path / "ray") == outcome(run)
    assert np.isfinite(json.loads(done.stdout)["best_fitness"])
