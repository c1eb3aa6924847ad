"""What the command does on each fault (docs/training.md, "When something goes wrong"): resuming a
run with other options, damaged checkpoints and results files, bad paths and numbers, unreachable
Ray clusters, MarketQL wherever a team goes, and error text that says what to do."""

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
import typer
from stops import Interrupted, stop_after
from typer.testing import CliRunner

from cli.main import app
from marketql.train import TrainConfig, checkpoint_path, seed_dir, train

runner = CliRunner()
TINY = 0.05  # minutes: 60 field steps, the command is under test here
EVAL = ["eval", "--team", "chaser", "--opponent", "idle", "--minutes", "0.25", "--games", "2"]


def one_seed(**options) -> TrainConfig:
    """A run of one seed, a game a round, no learning curve: the command is under test."""
    return TrainConfig(**{"seeds": 1, "round_games": 1, "minutes": TINY, "eval_games": 0, **options})


def interrupted_run(out: Path, games: int = 3, after: int = 2, **options) -> TrainConfig:
    config = one_seed(games=games, **options)
    with pytest.raises(Interrupted):
        train(config, out, on_game=stop_after(after))
    return config


def command(*args):
    result = runner.invoke(app, [str(a) for a in args])
    assert "Traceback" not in result.output
    return result


def final_weights(run: Path, games: int) -> np.ndarray:
    with np.load(checkpoint_path(run, 0, games)) as data:
        return data["weights"]


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory):
    run = tmp_path_factory.mktemp("marketql")
    train(one_seed(games=1), run)
    return checkpoint_path(run, 0, 1)


def metrics(run: Path) -> Path:
    return seed_dir(run, 0) / "metrics.jsonl"


# ---------------------------------------------------------------------- training runs
def test_resume_trains_with_the_stored_options(tmp_path):
    out = tmp_path / "run"
    config = interrupted_run(out, games=3, alpha=0.2)
    resumed = command("train", "--resume", "--out", out, "--eval-games", 0, "--json")
    assert resumed.exit_code == 0, resumed.output
    assert json.loads(resumed.stdout)["games"] == 3  # not the default's 200
    assert len(metrics(out).read_text().splitlines()) == 3
    train(config, tmp_path / "fresh")
    np.testing.assert_array_equal(final_weights(out, 3), final_weights(tmp_path / "fresh", 3))


@pytest.mark.parametrize(
    "option, value, shown",
    [
        ("--games", 5, "--games 3 (not 5)"),
        ("--alpha", 0.3, "--alpha 0.2 (not 0.3)"),
        ("--round-games", 2, "--round-games 1 (not 2)"),
        ("--lambda", 0.5, "--lambda 0.9 (not 0.5)"),
    ],
)
def test_resume_refuses_options_that_contradict_the_run(tmp_path, option, value, shown):
    out = tmp_path / "run"
    interrupted_run(out, games=3, alpha=0.2)
    before = metrics(out).read_text()
    refused = command("train", "--resume", "--out", out, option, value, "--eval-games", 0)
    assert refused.exit_code == 2 and shown in refused.output
    assert metrics(out).read_text() == before
    same = command("train", "--resume", "--out", out, "--games", 3, "--alpha", 0.2, "--eval-games", 0)
    assert same.exit_code == 0, same.output  # repeating the stored values is no contradiction


def test_a_new_run_writes_the_dataclass_defaults(tmp_path):
    out = tmp_path / "run"
    done = command("train", "--out", out, "--games", 1, "--minutes", TINY, "--eval-games", 0)
    assert done.exit_code == 0, done.output
    stored = json.loads((out / "config.json").read_text())
    assert stored == dataclasses.asdict(TrainConfig(games=1, minutes=TINY, eval_games=0))
    assert sorted(p.name for p in out.glob("seed_*")) == ["seed_0", "seed_1", "seed_2"]


def test_every_trainconfig_field_is_an_option_with_its_default():
    command_ = typer.main.get_command(app).commands["train"]
    options = {p.name: p for p in command_.params}
    for field in dataclasses.fields(TrainConfig):
        assert field.name in options, field.name
        assert f"[default: {field.default}]" in options[field.name].help
    from experiments.tune import TuneConfig

    defaults = {
        name: next(
            p.default for p in typer.main.get_command(app).commands[name].params if p.name == "workers"
        )
        for name in ("eval", "tournament", "reproduce")
    }
    defaults["tune"] = TuneConfig.workers  # its options are its config's, like train's
    assert len(set(defaults.values())) == 1, defaults  # the commands that play many games agree


@pytest.mark.parametrize("damage", ["empty", "cut", "nan"])
def test_a_damaged_last_checkpoint_falls_back_to_the_one_before(tmp_path, damage):
    out = tmp_path / "run"
    config = interrupted_run(out, games=3, after=2)
    last = checkpoint_path(out, 0, 2)
    data = last.read_bytes()
    if damage == "nan":
        from learners import checkpoint as ckpt

        arrays, meta = ckpt.read(last)
        ckpt.write(last, {"weights": np.full_like(arrays["weights"], np.nan)}, meta)
    else:
        last.write_bytes(b"" if damage == "empty" else data[: len(data) // 3])
    leftover = last.parent / ".games_00003.npz.x1y2z3.tmp"
    leftover.write_bytes(b"half written")
    resumed = command("train", "--resume", "--out", out, "--eval-games", 0, "--json")
    assert resumed.exit_code == 0, resumed.output
    assert f"checkpoint {last}" in resumed.output
    assert "passed over for the checkpoint before it" in resumed.output
    assert f"removed {leftover}" in resumed.output and not leftover.exists()
    lines = metrics(out).read_text().splitlines()
    assert [json.loads(line)["game"] for line in lines] == [0, 1, 2]  # game 1 replayed from checkpoint 1
    train(config, tmp_path / "fresh")
    np.testing.assert_array_equal(final_weights(out, 3), final_weights(tmp_path / "fresh", 3))


@pytest.mark.parametrize("copy", ["other seed", "renamed"])
def test_a_checkpoint_from_another_run_is_passed_over(tmp_path, copy):
    """A checkpoint copied in from a run with another seed, or one whose count is not its file
    name's, is not used: resume warns and goes on from the run's own checkpoint before it."""
    out = tmp_path / "run"
    config = interrupted_run(out, games=3, after=2)
    last = checkpoint_path(out, 0, 2)
    if copy == "other seed":
        other = tmp_path / "other"
        train(one_seed(games=2, seed=7), other)
        last.write_bytes(checkpoint_path(other, 0, 2).read_bytes())
        why = "another configuration"
    else:
        last.write_bytes(checkpoint_path(out, 0, 1).read_bytes())  # a count of 1 named games_00002
        why = "not its name's"
    resumed = command("train", "--resume", "--out", out, "--eval-games", 0, "--json")
    assert resumed.exit_code == 0, resumed.output
    assert why in resumed.output and "passed over" in resumed.output
    train(config, tmp_path / "fresh")
    np.testing.assert_array_equal(final_weights(out, 3), final_weights(tmp_path / "fresh", 3))


def test_a_kill_while_resume_rewrites_the_metrics_loses_no_game(tmp_path, monkeypatch):
    """Resume trims metrics.jsonl to the last checkpoint's games by writing beside it and renaming:
    killed in the middle of that write, the file still holds every finished game's line."""
    import experiments.runfolder as runfolder

    out = tmp_path / "run"
    interrupted_run(out, games=3, after=2)
    checkpoint_path(out, 0, 2).unlink()  # so resume goes back to game 1 and trims the file
    before = metrics(out).read_text()
    real = runfolder.os.replace

    def killed(*args):
        raise KeyboardInterrupt  # the kill, between the temporary file's write and its rename

    monkeypatch.setattr(runfolder.os, "replace", killed)
    with pytest.raises(KeyboardInterrupt):
        train(None, out, resume=True)
    assert metrics(out).read_text() == before  # nothing lost: two games' lines, as before
    monkeypatch.setattr(runfolder.os, "replace", real)
    train(None, out, resume=True)
    assert [json.loads(line)["game"] for line in metrics(out).read_text().splitlines()] == [0, 1, 2]


def test_a_corrupt_config_is_one_line_naming_it(tmp_path):
    out = tmp_path / "run"
    interrupted_run(out, games=2, after=1)
    (out / "config.json").write_text('{"games": ')
    refused = command("train", "--resume", "--out", out)
    assert refused.exit_code == 2 and f"{out / 'config.json'}: not a training configuration" in refused.output


# ---------------------------------------------------------------------- bad paths and numbers
@pytest.mark.parametrize(
    "args, message",
    [
        (["train", "--out", "{afile}/sub"], "afile is a file, not a folder"),
        (["train", "--out", "{afile}"], "is a file: expected a folder"),
        ([*EVAL, "--results", "{tmp}"], "is a folder: expected a file"),
        ([*EVAL, "--results", "{afile}/games.jsonl"], "afile is a file, not a folder"),
        ([*EVAL, "--results", "/proc/marketsoccer/games.jsonl"], "cannot be written"),
        (["tournament", "--teams", "chaser,idle", "--results", "{tmp}"], "is a folder: expected a file"),
        (
            ["reproduce", "--docs", "{afile}/results.md", "--out", "{tmp}/run"],
            "afile is a file, not a folder",
        ),
        (["watch", "chaser", "idle", "--record", "{afile}/game.gif"], "afile is a file, not a folder"),
    ],
)
def test_bad_output_paths_fail_before_any_game(tmp_path, args, message):
    (tmp_path / "afile").write_text("")
    args = [a.format(tmp=tmp_path, afile=tmp_path / "afile") for a in args]
    refused = command(*args)
    assert refused.exit_code == 2 and message in refused.output, refused.output
    assert len(refused.output.strip().splitlines()) == 1  # one line, and no progress bar
    assert sorted(p.name for p in tmp_path.iterdir()) == ["afile"]


@pytest.mark.parametrize(
    "args",
    [
        [*EVAL[:-2], "--minutes", "inf"],
        [*EVAL[:-2], "--minutes", "nan"],
        [*EVAL, "--seed", "-1"],
        ["match", "chaser", "idle", "--minutes", "inf"],
        ["match", "chaser", "idle", "--seed", "-1"],
        ["tournament", "--teams", "chaser,idle", "--minutes", "-inf"],
        ["watch", "chaser", "idle", "--record", "g.gif", "--minutes", "1e9"],
        ["reproduce", "--minutes", "nan"],
        ["reproduce", "--seed", "-3"],
        ["train", "--minutes", "inf"],
        ["train", "--seed", "-1"],
        ["train", "--games", "0"],
        ["train", "--alpha", "nan"],
        ["train", "--heuristic-weight", "inf"],
        ["train", "--physics", "soft"],
        ["eval", "--physics", "soft"],
    ],
)
def test_impossible_numbers_are_refused_up_front(tmp_path, args):
    refused = command(*args, *(["--out", str(tmp_path / "run")] if args[0] in ("train", "reproduce") else []))
    assert refused.exit_code == 2, refused.output
    assert not (tmp_path / "run").exists()


def test_an_unreachable_ray_cluster_is_one_line_naming_it():
    refused = command(*EVAL, "--ray-address", "127.0.0.1:1")
    assert refused.exit_code == 2 and "no Ray cluster answers at 127.0.0.1:1" in refused.output
    assert "0/2" not in refused.output  # the progress bar went with the error


def test_a_damaged_results_file_warns_with_file_and_line_and_replays(tmp_path):
    results = tmp_path / "games.jsonl"
    first = command(*EVAL, "--results", results, "--json")
    lines = results.read_text().splitlines()
    results.write_text(lines[0] + "\n\x00garbage\n")
    again = command(*EVAL, "--results", results, "--json")
    assert again.exit_code == 0, again.output
    assert f"{results} line 2: not" in again.output and "played again" in again.output
    table = json.loads(again.stdout.splitlines()[-1])
    assert table["resumed"] == 1 and table["games"] == 2
    assert {k: v for k, v in table.items() if k != "resumed"} == {
        k: v for k, v in json.loads(first.stdout).items() if k != "resumed"
    }
    assert results.read_text().splitlines()[:2] == [lines[0], "\x00garbage"]


# ---------------------------------------------------------------------- teams and text
def test_marketql_plays_wherever_a_team_does(checkpoint, tmp_path):
    spec = f"marketql:{checkpoint}"
    played = command("match", spec, "riy", "--minutes", "0.25", "--json")
    assert played.exit_code == 0, played.output
    assert json.loads(played.stdout)["home"] == "marketql"
    same = command("match", "marketql", "riy", "--minutes", "0.25", "--json", "--checkpoint", checkpoint)
    assert json.loads(same.stdout) == json.loads(played.stdout)
    rr = command("tournament", "--teams", f"{spec},riy,market", "--minutes", "0.1", "--json")
    assert rr.exit_code == 0, rr.output
    assert set(json.loads(rr.stdout)) == {spec, "riy", "market"}
    gif = tmp_path / "game.gif"
    shown = command("watch", "riy", spec, "--minutes", "0.05", "--record", gif)
    assert shown.exit_code == 0, shown.output and gif.stat().st_size > 0
    evaluated = command("eval", "--team", spec, "--opponent", "riy", "--games", 2, "--minutes", 0.1, "--json")
    assert json.loads(evaluated.stdout)["team"] == "marketql"


def test_marketql_without_a_checkpoint_says_what_to_pass():
    for args in (
        ["eval", "--team", "marketql"],
        ["match", "marketql", "riy"],
        ["tournament", "--teams", "marketql,riy"],
    ):
        refused = command(*args)
        assert refused.exit_code == 2
        assert "--checkpoint" in refused.output and "marketql:PATH" in refused.output


def test_the_unknown_team_error_lists_every_team():
    """In fresh processes, where no plugin's team has been imported yet."""
    import subprocess
    import sys

    from soccer_env import list_teams

    assert {"market", "marketql", "riy", "chaser"} <= set(list_teams())
    refused = subprocess.run(
        [sys.executable, "-m", "cli.main", "match", "nosuch", "riy"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert refused.returncode == 2 and all(name in refused.stderr for name in list_teams()), refused.stderr
    library = subprocess.run(
        [sys.executable, "-c", "from soccer_env import make_team; make_team('nosuch')"],
        capture_output=True,
        text=True,
    )
    assert ", ".join(list_teams()) in library.stderr  # built-in and plugin teams, sorted


def test_the_mp4_hint_keeps_its_brackets(tmp_path, monkeypatch):
    import imageio.v3

    def no_ffmpeg(*args, **kwargs):
        raise ImportError("No module named 'imageio_ffmpeg'")

    monkeypatch.setattr(imageio.v3, "imwrite", no_ffmpeg)
    refused = command("watch", "chaser", "idle", "--minutes", "0.05", "--record", tmp_path / "game.mp4")
    assert refused.exit_code == 2 and "pip install 'marketsoccer[video]'" in refused.output


def test_watch_without_a_display_says_to_record(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    refused = command("watch", "chaser", "idle")
    assert refused.exit_code == 2 and "--record" in refused.output


def test_no_empty_progress_bar_after_an_error(tmp_path):
    refused = command(
        "tournament", "--teams", "chaser,idle", "--minutes", "0.1", "--ray-address", "127.0.0.1:1"
    )
    assert refused.exit_code == 2 and "127.0.0.1:1" in refused.output
    assert "round robin" not in refused.output and "0/2" not in refused.output


# ---------------------------------------------------------------------- the field's physics, end to end
def test_the_physics_option_reaches_every_game(tmp_path):
    from soccer_env import FieldConfig, play_match

    from experiments.runner import GameSpec, run_games
    from marketql.train import _env, play_training_game

    rigid = FieldConfig(physics="rigid")
    spec = GameSpec("chaser", "basic", seed=3, max_cycles=600, field_config=rigid)
    played = run_games([spec, GameSpec("chaser", "basic", seed=3, max_cycles=600)]).results
    alone = play_match("chaser", "basic", seed=3, max_cycles=600, field_config=rigid)
    assert played[0].to_dict() == alone.to_dict()
    assert played[0].to_dict() != played[1].to_dict()  # the two engines play different games
    shown = command("match", "chaser", "basic", "--seed", 3, "--minutes", 0.5, "--physics", "rigid", "--json")
    assert json.loads(shown.stdout) == json.loads(json.dumps(played[0].to_dict()))
    results = tmp_path / "games.jsonl"
    for physics, resumed in (("rigid", 0), ("soccerbots", 0), ("rigid", 2)):  # a game on one field is not
        table = command(*EVAL, "--physics", physics, "--results", results, "--json")  # taken for the other's
        assert json.loads(table.stdout)["resumed"] == resumed, table.output
    rr = command("tournament", "--teams", "chaser,basic", "--minutes", 0.1, "--physics", "rigid", "--json")
    assert rr.exit_code == 0, rr.output
    config = one_seed(games=1, physics="rigid")
    assert (
        _env(config, 0).field_config.physics == "rigid"
        and _env(config, 0).env.field_config.physics == "rigid"
    )
    assert play_training_game(config, 0, np.zeros_like(train_weights(config)), 0, 0)["record"]["game"] == 0
    out = tmp_path / "run"
    trained = command(
        "train",
        "--out",
        out,
        "--games",
        1,
        "--minutes",
        TINY,
        "--physics",
        "rigid",
        "--seeds",
        1,
        "--eval-games",
        2,
        "--json",
    )
    assert trained.exit_code == 0, trained.output
    assert json.loads((out / "config.json").read_text())["physics"] == "rigid"
    evaluated = [json.loads(line) for line in (out / "evals.jsonl").read_text().splitlines()]
    assert evaluated and all(e["spec"]["field_config"]["physics"] == "rigid" for e in evaluated)


def train_weights(config):
    from marketql.train import agents_for

    return agents_for(config, None, 0, 0, 0)[0].weights


def test_a_training_game_leaves_its_inputs_alone(tmp_path):
    """Agents are built afresh for every game: a game replays the same whatever ran before it in
    the process, and the caller's weights are not written to."""
    from marketql.train import play_training_game

    config = TrainConfig(games=3, minutes=TINY)
    weights = np.random.default_rng(0).normal(0, 0.01, train_weights(config).shape)
    before = weights.copy()
    first = play_training_game(config, 0, weights, 2, 500)
    play_training_game(TrainConfig(games=3, minutes=TINY, alpha=0.5, epsilon=1.0), 1, weights, 1, 0)
    again = play_training_game(config, 0, weights, 2, 500)
    np.testing.assert_array_equal(weights, before)
    assert first["delta"].any()
    np.testing.assert_array_equal(first["delta"], again["delta"])
    assert {k: v for k, v in first["record"].items() if k not in ("steps_per_s", "seconds")} == {
        k: v for k, v in again["record"].items() if k not in ("steps_per_s", "seconds")
    }


def test_the_cli_modules_import_without_a_cycle():
    """marketql.reproduce and cli.main share cli.common; neither imports the other at import time."""
    import subprocess
    import sys

    code = "import sys, marketql.reproduce; print('cli.main' in sys.modules)"
    assert (
        subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, check=True
        ).stdout.strip()
        == "False"
    )
