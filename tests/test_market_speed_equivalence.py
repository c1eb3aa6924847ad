"""Speed work changes no behaviour: games and trajectories match recorded references, bit for bit.

The references were first recorded before the market was optimised, and held through that work;
they were recorded again, deliberately, each time the plays changed (the goalie that clears, SECOND
at the centre spot and THIRD that helps at the ball; then SECOND facing the opponents' goal behind
the centre spot and THIRD holding midfield: docs/market.md). They hold game results
against RIYTeam and AIKHomoG from both ends, and sha256 hashes of whole trajectories (every env
state, every motor command, the field's float64 positions and the market's whole decision), for
MarketTeam with the paper's radio and a lossy, late one, for MarketCoordinator with random roles,
and for the bare Market on random scenes where passes go off.
"""

from __future__ import annotations

import hashlib

import numpy as np
import pytest

import market
import soccer_env
from market import (Award, CommConfig, Market, MarketConfig, MarketTeam, Message, Radio, Role,
                    kernels)
from soccer_env import FieldConfig, TeamView, play_match

STEPS = 3000

# (opponent, seed, home_side) -> (score, goal_times, kicks)
RESULTS = {
    ('aikhomog', 0, 'east'): [[0, 0], [], [40, 15]],
    ('aikhomog', 0, 'west'): [[0, 0], [], [29, 14]],
    ('aikhomog', 1, 'east'): [[0, 0], [], [32, 22]],
    ('aikhomog', 1, 'west'): [[0, 0], [], [28, 10]],
    ('aikhomog', 2, 'east'): [[0, 0], [], [33, 10]],
    ('aikhomog', 2, 'west'): [[0, 0], [], [26, 9]],
    ('aikhomog', 3, 'east'): [[0, 0], [], [47, 95]],
    ('aikhomog', 3, 'west'): [[1, 0], [[136.8, 'home']], [22, 129]],
    ('riy', 0, 'east'): [[0, 0], [], [10, 1]],
    ('riy', 0, 'west'): [[0, 0], [], [17, 3]],
    ('riy', 1, 'east'): [[2, 1], [[109.25, 'home'], [113.75, 'away'], [128.25, 'home']], [24, 17]],
    ('riy', 1, 'west'): [[0, 0], [], [20, 0]],
    ('riy', 2, 'east'): [[1, 0], [[62.650000000000006, 'home']], [21, 2]],
    ('riy', 2, 'west'): [[0, 0], [], [20, 0]],
    ('riy', 3, 'east'): [[0, 0], [], [17, 1]],
    ('riy', 3, 'west'): [[0, 0], [], [16, 1]],
}

TEAM_HASHES = {
    (0, 'east', False): '76e55227c3d252dfed7795e35e562cba7964c851f1cfc35e50463086d43fde83',
    (0, 'east', True): '60981681103d4d9d0874bf5dd718953ce7b92b54b5440d4c28cd202c2d6b3648',
    (0, 'west', False): 'd54d0d672c2c2ddb599ffee5819ee469e3e0f21532e91b06686767c02950649d',
    (0, 'west', True): 'f6a0dc851778ea4e1bd88cc943146af99d952ee665cee7c3077c6dafb1e2cee4',
    (1, 'east', False): 'ca4ccd24472e11cbf77d3937ff886bc5103acdf36e2583eaa12df6d783824032',
    (1, 'east', True): '6dab5ccc70063d21d80025a043809bd2db4a2b87ca74012e2bbc8813a6a8eec4',
    (1, 'west', False): 'f2c2ac2cb99bc7910717eb4f5c5574bed42ffda47773380aaa0986ea457d6597',
    (1, 'west', True): '3665a35becabbe6c032037d301bcc33bce62f94e5f450a34801b5ca74b9bd253',
    (2, 'east', False): '92836e930e10c3cf92c80ce5a0cb36e90c8e9f471b8018601581465bcc04068e',
    (2, 'west', False): '679a061072f64f6adb761d607c5ac57d863799b8d76d0923acbac7b878ef9f5e',
    (3, 'east', False): 'c7c8fe32309182d6ad4be40d3668cc96e814abedee947094f89d0113d0ba3e74',
    (3, 'west', False): 'cfa9fa94b8619667fb0cf5039ebfb174ffdbaeaa9778d075bd904547c33acd66',
}

COORDINATOR_HASHES = {
    (0, 'east'): '1261e8d345a3b4b9bb904abc814952849765d54035f19cd464771bc5ba536c0d',
    (0, 'west'): '60f383efc1fbb35b99de329c69dfd674a97b255757a3b9ebdb5736dcf897a1a6',
    (1, 'east'): 'a987de046485da87f994f67b9105f82d1766a0ab7570f978c5d7da8fde86bfa0',
    (1, 'west'): '7a1f432173be3061530c4fb971ba6fedbc651932d0c7d0f6a5801cc61780099a',
    (2, 'east'): '15f3ef13fe1f8dea312ade8a3c86ecb02fa659dd3fe8bfc036b05d9df9639254',
    (2, 'west'): '355d48f2cdba8aa3043cf75d97945d266f86bb1db84967e9c695b1ae611e9434',
    (3, 'east'): 'a2e7023b5d21c2d6805edb2fb61cabf642e413f4099849548da85d5c0bb8aef1',
    (3, 'west'): 'b3ef30c1fcc51976bc057f3b6b4471ca19dbe1e3cce4a6e2424bb317a2ce5a1b',
}

SCENE_HASHES = {
    (0, False): '6ca884e6b174b19b5874a8be4f5b8a87a06b50e379044e6262d268be2972f007',
    (0, True): 'ea21a3ba84009509ce4c7a008b495a3d3d3644b4806f16247f8ccdc295e382ad',
    (1, False): '699412345467f598ce6e5331a1cff1f56b11187c35375fab0adc1c5f04535451',
    (1, True): 'bf35566c24a1f45115713ffbedc945a45add2746f1715ca8d08bad7f25ce505a',
    (2, False): '5f06e381e622fe2312f09aba575ed456e65800768b07fd3988ee2f54e22878fa',
    (2, True): 'e253d38c68f21d33ff18c49885a9bb41ff0c7bdd71bef780a260cdf33b8693fe',
    (3, False): '75fa67d202335ef62eab829cd2a9983ddb90659959d5c4f6732f233f30730b20',
    (3, True): 'bfc66da71784f526a6ae0c795698efe2c530219afaff561df283236431f15b51',
}

LOSSY = MarketConfig(comm=CommConfig(loss=0.2, latency=2))


def decision_bytes(d) -> bytes:
    return repr((d.roles, d.beliefs, d.auctioneer, d.receiver, d.c_auctioneer, d.c_bidders,
                 d.costs.c_es.tolist(), d.costs.c_defender.tolist(), d.costs.clear_goal.tolist(),
                 d.costs.aim.tolist(), d.aims.tolist())).encode()


def result(opponent: str, seed: int, side: str):
    r = play_match("market", opponent, seed=seed, max_cycles=STEPS, home_side=side)
    return [list(r.score), [[t, who] for t, who in r.goal_times], list(r.kicks)]


def team_hash(seed: int, side: str, config: MarketConfig | None = None) -> str:
    """MarketTeam driving blue against RIYTeam through the env, every step hashed."""
    env = soccer_env.parallel_env(opponent="riy", max_cycles=STEPS, home_side=side)
    env.reset(seed=seed)
    team = MarketTeam(config)
    team.reset(env.config, env.home_rng)
    h = hashlib.sha256(env.state().tobytes())
    while env.agents:
        motors = team.act(env.view())
        env.step(dict(zip(env.agents, motors)))
        for a in (motors, env.state(), env.field.robot_pos, env.field.ball_pos):
            h.update(np.ascontiguousarray(a).tobytes())
        h.update(decision_bytes(team.market.last))
    return h.hexdigest()


def coordinator_hash(seed: int, side: str) -> str:
    """MarketCoordinator against RIYTeam with random role actions, every step hashed."""
    env = market.parallel_env(opponent="riy", max_cycles=STEPS, home_side=side)
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    h = hashlib.sha256(env.state().tobytes())
    while env.agents:
        observations, _, _, _, infos = env.step(dict(zip(env.agents, rng.integers(0, 4, 4).tolist())))
        h.update(env.state().tobytes())
        h.update(np.stack(list(observations.values())).tobytes())
        h.update(bytes(int(infos[a]["role"]) for a in env.possible_agents))
    return h.hexdigest()


def scene_hash(seed: int, config: MarketConfig | None = None, steps: int = 2000) -> str:
    """Market.decide and Market.act on random-walk views: robots that can kick at random, players
    dropping out and goals now and then, so passes go off and awards live, expire and are consumed
    (rare in games)."""
    field = FieldConfig()
    rng = np.random.default_rng(seed)
    engine = Market(field, config)
    engine.reset(np.random.default_rng(seed + 100))
    n, box = field.n_players, np.array([field.half_length, field.half_width]) - field.robot_radius
    own, opp = rng.uniform(-box, box, (n, 2)), rng.uniform(-box, box, (n, 2))
    ball, heading = rng.uniform(-box, box), rng.uniform(-np.pi, np.pi, n)
    h = hashlib.sha256()
    for step in range(steps):
        own = np.clip(own + rng.normal(0.0, 0.02, (n, 2)), -box, box)
        opp = np.clip(opp + rng.normal(0.0, 0.02, (n, 2)), -box, box)
        heading = (heading + rng.normal(0.0, 0.3, n) + np.pi) % (2 * np.pi) - np.pi
        if rng.random() < 0.5:  # the ball at a robot's front, where it can be kicked
            k = int(rng.integers(n))
            ball = own[k] + 0.08 * np.array([np.cos(heading[k]), np.sin(heading[k])])
        else:
            ball = np.clip(ball + rng.normal(0.0, 0.03, 2), -box, box)
        view = TeamView(config=field, own_pos=own, own_heading=heading, own_speed=np.zeros(n),
                        opp_pos=opp, ball=ball, can_kick=rng.random(n) < 0.5,
                        active=rng.random(n) > 0.03, time=step * field.dt, score=(0, 0),
                        just_scored=bool(rng.random() < 0.005))
        d = engine.decide(view)
        roles = list(d.roles)
        for k in range(1, n):  # a learner's roles for some passive players, as MarketCoordinator
            if roles[k] not in (Role.ATTACKER, Role.OUT) and rng.random() < 0.3:
                roles[k] = Role(int(rng.integers(0, 4)))
        h.update(engine.act(view, d, roles).tobytes())
        h.update(decision_bytes(d))
        h.update(repr(sorted(engine.awards_out.items())).encode())
    return h.hexdigest()


@pytest.mark.parametrize("key", sorted(RESULTS))
def test_game_results_are_unchanged(key):
    assert result(*key) == RESULTS[key]


@pytest.mark.parametrize("key", sorted(TEAM_HASHES))
def test_market_team_trajectories_are_bit_identical(key):
    seed, side, lossy = key
    assert team_hash(seed, side, LOSSY if lossy else None) == TEAM_HASHES[key]


@pytest.mark.parametrize("key", sorted(COORDINATOR_HASHES))
def test_coordinator_trajectories_are_bit_identical(key):
    assert coordinator_hash(*key) == COORDINATOR_HASHES[key]


@pytest.mark.parametrize("key", sorted(SCENE_HASHES))
def test_market_decisions_on_random_scenes_are_bit_identical(key):
    seed, lossy = key
    assert scene_hash(seed, LOSSY if lossy else None) == SCENE_HASHES[key]


def test_the_plays_kernel_matches_its_python():
    """market.kernels.motors calls soccer_env.teams.skills' kernels, which numba's cache does not
    watch: after an edit of skills.py a stale cached kernel would differ from its own Python
    (then delete market/__pycache__)."""
    field = FieldConfig()
    plays = Market(field).plays
    rng = np.random.default_rng(0)
    box = np.array([field.half_length, field.half_width]) - field.robot_radius
    for _ in range(200):
        own, opp = rng.uniform(-box, box, (5, 2)), rng.uniform(-box, box, (5, 2))
        args = [own, opp, rng.uniform(-np.pi, np.pi, 5), own[1] + rng.normal(0.0, 0.1, 2),
                rng.random(5) < 0.5, rng.integers(0, 6, 5), rng.uniform(-box, box, (5, 2)),
                int(rng.integers(-1, 5)), plays.mate_gains, plays.opp_gains, field.robot_radius,
                field.ball_radius, field.kick_zone, field.half_length, field.half_width,
                field.goal_half_width, plays.config.walls, plays.config.near, plays.behind,
                plays.around, plays.config.free_cone, plays.config.kick_cone, plays.config.arrive,
                plays.restart_back, plays.config.hold_x, plays.config.hold_y,
                plays.config.stand_within, plays.config.goalie_depth,
                plays.config.goalie_reach, plays.config.help_reach]
        compiled, python = np.empty((5, 3), np.float32), np.empty((5, 3), np.float32)
        kernels.motors(*args, compiled)
        kernels.motors.py_func(*args, python)
        assert compiled.tobytes() == python.tobytes()


def test_broadcast_files_what_exchange_files():
    """Radio.broadcast's shortcut for the perfect radio leaves every mailbox as exchange does."""
    rng = np.random.default_rng(0)
    n = 5
    for comm in (CommConfig(), CommConfig(latency=1)):
        direct, messaged = Radio(n, comm), Radio(n, comm)
        awards: dict[int, Award] = {}
        for step in range(3000):
            playing = (rng.random(n) > 0.1).tolist()
            c_es, c_def = rng.random(n).tolist(), rng.random(n).tolist()
            if rng.random() < 0.05:
                k = int(rng.integers(1, n))
                awards[k] = Award(k, int(rng.integers(1, n)), step, step + int(rng.integers(1, 40)))
            for k in [k for k, a in awards.items() if step >= a.expires]:
                del awards[k]
            direct.broadcast(step, playing, c_es, c_def, awards)
            messaged.exchange(step, [Message(k, step, c_es[k], c_def[k], awards.get(k))
                                     for k in range(n) if playing[k]])
            reached = rng.random(n) < 0.2
            for a, b in zip(direct.mailboxes, messaged.mailboxes):
                assert a.winner(step, playing, reached) == b.winner(step, playing, reached)
                assert (a.c_es, a.c_defender, a.stamp, list(a.awards.items()), a.consumed) == \
                    (b.c_es, b.c_defender, b.stamp, list(b.awards.items()), b.consumed)
