"""MarketQL as a team: the coordinator's state outside the env, checkpoints, equivalence with the
training env, role statistics; and the train and eval commands with a MarketQL checkpoint."""

import json
from dataclasses import asdict
from pathlib import Path

import numpy as np
import pytest
from stops import Interrupted, stop_after
from typer.testing import CliRunner

import soccer_env
from soccer_env import make_team, play_match

import market
from cli.main import app
from experiments.runner import GameSpec, kwargs_of, run_games
from learners import QLambdaAgent, QLambdaConfig, StateLayout, TileCoder, paper_tiling
from market import Market, MarketConfig
from market.coordinator import cost_high, market_state
from market.roles import as_action
from marketql.roles import role_summary
from marketql.team import MarketQLTeam, load_policy
from marketql.train import TrainConfig, agents_for, checkpoint_path, seed_dir, train

runner = CliRunner()
SHORT = 0.25  # minutes: 300 field steps


def one_game(**changes) -> TrainConfig:
    """One seed's one short game: a training run in a second."""
    return TrainConfig(
        **{"games": 1, "seeds": 1, "round_games": 1, "minutes": SHORT, "eval_games": 0, **changes}
    )


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict[int, Path]:
    """One-game training runs by decision interval: their checkpoints."""
    out = {}
    for interval in (1, 3):
        run = tmp_path_factory.mktemp(f"interval{interval}")
        train(one_game(decision_interval=interval), run)
        out[interval] = checkpoint_path(run, 0, 1)
    return out


def test_the_nearest_player_4_has_a_tile_of_its_own():
    features = agents_for(TrainConfig(), None, 0, game=0, decisions=0)[0].features
    state = np.zeros(33)
    nearest = {}
    for player in (1, 2, 3, 4):
        state[32] = player
        nearest[player] = set(features(state).tolist())
    assert all(len(nearest[a] ^ nearest[b]) == 2 for a in nearest for b in nearest if a < b)


def test_market_state_is_the_envs_perception_plus_the_mailboxes():
    env = soccer_env.parallel_env(opponent="riy", max_cycles=60)
    obs, _ = env.reset(seed=4)
    field_config = env.field_config
    team = Market(field_config, MarketConfig())
    ceiling = cost_high(field_config, team.market_config)
    for _ in range(60):
        view = env.view()
        team.decide(view)
        state = market_state(view, team, ceiling)
        assert state.shape == (4, 33) and state.dtype == np.float32
        for k in range(1, 5):
            np.testing.assert_array_equal(state[k - 1, :24], obs[f"blue_{k}"][:24])
            box = team.radio.mailboxes[k]
            np.testing.assert_allclose(
                state[k - 1, 24:32], np.minimum(box.c_es[1:] + box.c_defender[1:], ceiling), rtol=1e-6
            )
        gap = np.hypot(*(view.own_pos[1:] - view.ball).T)
        assert (state[:, 32] == np.argmin(gap) + 1).all()
        obs, *_ = env.step(dict(zip(env.agents, team.act(view, team.last, team.last.roles))))


def test_the_team_plays_a_checkpoint_and_its_stats_survive_the_results_file(runs, tmp_path):
    ckpt = str(runs[1])
    team = make_team("marketql", checkpoint=ckpt)
    assert isinstance(team, MarketQLTeam) and team.interval == 1
    spec = GameSpec("marketql", "riy", seed=2, max_cycles=600, home_kwargs=kwargs_of({"checkpoint": ckpt}))
    first = run_games([spec], results_path=tmp_path / "games.jsonl").results[0]
    again = run_games([spec], results_path=tmp_path / "games.jsonl")
    assert again.resumed == 1 and again.results[0] == first
    stats = first.home_stats
    assert first.away_stats is None
    assert sum(stats["decisions"].values()) == 600
    # three passive players every decision (no robot is disabled), each choosing one role
    chosen = sum(sum(by_role.values()) for by_role in stats["roles"].values())
    assert chosen == 3 * 600
    for s in ("attack", "defence"):
        assert stats["shared_role"][s] == sum(stats["doubled"][s].values()) <= stats["decisions"][s]


def test_role_summary_pools_games_into_rates():
    game = {
        "decisions": {"attack": 3, "defence": 1},
        "shared_role": {"attack": 3, "defence": 0},
        "doubled": {
            "attack": {"ATTACKER": 0, "SECOND": 2, "THIRD": 0, "DEFENDER": 1},
            "defence": dict.fromkeys(("ATTACKER", "SECOND", "THIRD", "DEFENDER"), 0),
        },
        "roles": {
            "attack": {"ATTACKER": 0, "SECOND": 5, "THIRD": 1, "DEFENDER": 3},
            "defence": {"ATTACKER": 0, "SECOND": 1, "THIRD": 1, "DEFENDER": 1},
        },
        "market_role": {"attack": 9, "defence": 0},
        "q_spread": {"attack": 4.5, "defence": 3.0},
    }
    pooled = role_summary([game, game])
    assert pooled["attack"]["decisions"] == 6 and pooled["attack"]["shared_role"] == 1.0
    assert pooled["attack"]["doubled"]["SECOND"] == pytest.approx(2 / 3)
    assert pooled["defence"]["shared_role"] == 0.0
    assert pooled["all"]["shared_role"] == pytest.approx(6 / 8)
    assert pooled["attack"]["market_role"] == 1.0 and pooled["defence"]["market_role"] == 0.0
    assert pooled["all"]["q_spread"] == pytest.approx((9 + 6) / 24)  # per passive choice
    assert pooled["all"]["role_share"] == pytest.approx(
        {"ATTACKER": 0, "SECOND": 0.5, "THIRD": 1 / 6, "DEFENDER": 1 / 3}
    )


def test_missing_and_mismatched_checkpoints_are_clear_errors(runs, tmp_path):
    with pytest.raises(FileNotFoundError, match="nowhere.npz"):
        MarketQLTeam(str(tmp_path / "nowhere.npz"))
    junk = tmp_path / "junk.npz"
    junk.write_text("not a checkpoint")
    with pytest.raises(ValueError, match="junk.npz.*not a learners checkpoint"):
        MarketQLTeam(str(junk))
    config = TrainConfig(games=1)
    stale = QLambdaAgent(TileCoder(paper_tiling(config.tiling, StateLayout())), 4, config.qlambda(), rng=0)
    cases = {
        "bare.npz": ({}, r"extra\.train_config is missing"),
        "old_layout.npz": ({"train_config": asdict(config)}, r"tile_coder\.groups\[20\]\.high"),
        "unknown_field.npz": (
            {"train_config": {**asdict(config), "learning_rate": 1}},
            r"extra\.train_config\.learning_rate",
        ),
        "bad_value.npz": (
            {"train_config": {**asdict(config), "games": 0}},
            r"extra\.train_config: TrainConfig\.games: expected a whole number >= 1",
        ),
    }
    for name, (extra, message) in cases.items():
        stale.save(tmp_path / name, extra=extra)
        with pytest.raises(ValueError, match=f"{name}.*{message}"):
            MarketQLTeam(str(tmp_path / name))
    wrong_actions = QLambdaAgent(
        TileCoder(paper_tiling("fine", StateLayout(n_categories=5))), 3, QLambdaConfig(), rng=0
    )
    wrong_actions.save(tmp_path / "three.npz", extra={"train_config": asdict(config)})
    with pytest.raises(ValueError, match=r"three\.npz.*n_actions"):
        MarketQLTeam(str(tmp_path / "three.npz"))


def coordinator_game(checkpoint: Path, opponent: str, seed: int, steps: int, side: str):
    """A MarketCoordinator episode whose agents choose greedily from ``checkpoint`` (with the
    market's role as heuristic, as trained): score, goal times, and decisions and shared-role
    decisions by situation, counted here from the actions."""
    agent, config = load_policy(checkpoint)
    env = market.parallel_env(
        opponent=opponent,
        home_side=side,
        decision_interval=config.decision_interval,
        max_cycles=steps // config.decision_interval,
    )
    obs, infos = env.reset(seed=seed)
    agents = [agent.teammate(r) for r in env.env.home_rng.spawn(4)]  # the team's generators
    goals = []
    field_step = env.env.step_team

    def step_recording_goals(commands):
        reward = field_step(commands)
        info = env.env.infos()["blue_0"]
        if info["goal"]:
            goals.append((info["time"], "home" if info["goal"] == "blue" else "away"))
        return reward

    env.env.step_team = step_recording_goals
    decisions, shared = {"attack": 0, "defence": 0}, {"attack": 0, "defence": 0}
    while env.agents:
        actions = {
            a: agents[i].greedy_action(obs[a], infos[a]["action_mask"], as_action(infos[a]["role"]))
            for i, a in enumerate(env.agents)
        }
        passive = [actions[a] for a in env.agents if not infos[a]["overridden"]]
        situation = "attack" if env.view().ball[0] > 0 else "defence"
        decisions[situation] += 1
        shared[situation] += len(passive) != len(set(passive))
        obs, _, _, _, infos = env.step(actions)
    score = infos["blue_1"]["score"]
    return (score["blue"], score["red"]), goals, decisions, shared


@pytest.mark.parametrize("interval, side, seed, opponent", [(1, "west", 0, "riy"), (3, "east", 5, "idle")])
def test_marketql_replays_the_coordinators_game(runs, interval, side, seed, opponent):
    steps = 2400
    result = play_match(
        "marketql",
        opponent,
        seed=seed,
        max_cycles=steps,
        home_side=side,
        home_kwargs={"checkpoint": str(runs[interval])},
    )
    score, goals, decisions, shared = coordinator_game(runs[interval], opponent, seed, steps, side)
    assert result.score == score and result.goal_times == goals
    # where the ball was at every decision, and the learner's choices there: the whole game's trace
    assert result.home_stats["decisions"] == decisions and result.home_stats["shared_role"] == shared
    assert sum(decisions.values()) == steps // interval
    if opponent == "idle":
        assert len(goals) >= 3, "against a team that stands still the market scores"


@pytest.mark.slow
def test_a_heavy_market_heuristic_plays_market_teams_game(tmp_path):
    """HAQL's heuristic reaches the team: a weight far above any learnt difference hands every
    passive player the market's own role, so MarketQL plays MarketTeam's game step for step; the
    same training without it plays a game of its own."""
    checkpoints = {}
    for weight in (1e6, 0.0):
        run = tmp_path / str(weight)
        train(one_game(decision_interval=1, heuristic_weight=weight), run)
        checkpoints[weight] = str(checkpoint_path(run, 0, 1))
    assert np.abs(load_policy(checkpoints[1e6])[0].weights).max() > 0  # learnt something to outweigh
    steps = 2400
    games = {
        w: play_match("marketql", "riy", seed=4, max_cycles=steps, home_kwargs={"checkpoint": c})
        for w, c in checkpoints.items()
    }
    market_team = play_match("market", "riy", seed=4, max_cycles=steps)
    assert (games[1e6].score, games[1e6].kicks, games[1e6].goal_times, games[1e6].stalled_resets) == (
        market_team.score,
        market_team.kicks,
        market_team.goal_times,
        market_team.stalled_resets,
    )
    assert games[0.0].kicks != market_team.kicks


def test_train_command_then_resume_continues_without_replaying(tmp_path):
    out = tmp_path / "run"
    common = ["train", "--minutes", str(SHORT), "--workers", "1", "--out", str(out), "--json"]
    config = TrainConfig(games=3, seeds=2, minutes=SHORT, round_games=1, eval_games=2, eval_every=2)
    with pytest.raises(Interrupted):  # a three-game run of two seeds stopped after three games
        train(config, out, on_game=stop_after(3))
    played = [(seed_dir(out, k) / "metrics.jsonl").read_text().splitlines() for k in range(2)]
    assert sorted(map(len, played)) == [1, 2]
    again = runner.invoke(app, [*common, "--games", "3", "--seeds", "2"])
    assert again.exit_code == 2 and "--resume" in again.output
    resumed = runner.invoke(app, [*common, "--resume"])
    assert resumed.exit_code == 0, resumed.output
    summary = json.loads(resumed.stdout)
    for k in range(2):
        lines = (seed_dir(out, k) / "metrics.jsonl").read_text().splitlines()
        assert len(lines) == 3 and lines[: len(played[k])] == played[k]  # a replayed game is timed anew
    assert summary["games"] == 3 and summary["seeds"] == 2
    assert set(summary["curve"]) == {"riy", "aikhomog"}
    curve = json.loads((out / "curve.json").read_text())
    assert sorted(curve["points"]["riy"], key=int) == ["0", "2", "3"]  # start, every 2, the end
    assert curve["market"]["riy"]["games"] == 2 and curve["roles"]["all"]["decisions"] > 0
    assert (out / "learning_curve.png").stat().st_size > 0
    fresh = tmp_path / "fresh"
    train(config, fresh)
    for k in range(2):
        with np.load(checkpoint_path(out, k, 3)) as a, np.load(checkpoint_path(fresh, k, 3)) as b:
            assert a["weights"].any()  # it learnt something, so equality means something
            np.testing.assert_array_equal(a["weights"], b["weights"])
    with np.load(checkpoint_path(out, 0, 3)) as a, np.load(checkpoint_path(out, 1, 3)) as b:
        assert not np.array_equal(a["weights"], b["weights"])  # two seeds, two learners


def test_eval_command_plays_a_marketql_checkpoint(runs):
    args = [
        "eval",
        "--team",
        "marketql",
        "--opponent",
        "riy",
        "--games",
        "2",
        "--minutes",
        str(SHORT),
        "--json",
    ]
    out = runner.invoke(app, [*args, "--checkpoint", str(runs[1])])
    assert out.exit_code == 0, out.output
    table = json.loads(out.stdout)
    assert table["team"] == "marketql" and table["games"] == 2 and table["failed"] == 0
    missing = runner.invoke(app, [*args, "--checkpoint", "no/such.npz"])
    assert missing.exit_code == 2 and "no/such.npz" in missing.output and "Traceback" not in missing.output


@pytest.mark.slow
def test_train_on_a_local_ray_cluster_learns_what_processes_learn(tmp_path):
    """``train --ray-address auto`` against a Ray cluster started here: the same seed and round
    size give the same weights as worker processes."""
    import ray

    common = ["train", "--minutes", str(SHORT), "--games", "2", "--seeds", "1", "--eval-games", "0", "--json"]
    local = runner.invoke(app, [*common, "--workers", "2", "--out", str(tmp_path / "local")])
    assert local.exit_code == 0, local.output
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        remote = runner.invoke(app, [*common, "--ray-address", "auto", "--out", str(tmp_path / "ray")])
    finally:
        ray.shutdown()
    assert remote.exit_code == 0, remote.output
    with (
        np.load(checkpoint_path(tmp_path / "local", 0, 2)) as a,
        np.load(checkpoint_path(tmp_path / "ray", 0, 2)) as b,
    ):
        assert a["weights"].any()
        np.testing.assert_array_equal(a["weights"], b["weights"])
