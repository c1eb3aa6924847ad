"""Speed work changes no behaviour: games and trajectories match recorded references, bit for bit.

The references were first recorded before the market was optimised, and held through that work;
they were recorded again, deliberately, when the plays changed (the goalie that clears, SECOND at
the centre spot and THIRD that helps at the ball: docs/market.md). They hold game results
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
    ('riy', 0, 'west'): [[0, 0], [], [6, 1]],
    ('riy', 0, 'east'): [[2, 0], [[80.5, 'home'], [94.05000000000001, 'home']], [32, 3]],
    ('riy', 1, 'west'): [[1, 0], [[7.800000000000001, 'home']], [16, 1]],
    ('riy', 1, 'east'): [[0, 0], [], [9, 1]],
    ('riy', 2, 'west'): [[0, 0], [], [13, 1]],
    ('riy', 2, 'east'): [[0, 0], [], [14, 4]],
    ('riy', 3, 'west'): [[0, 0], [], [5, 1]],
    ('riy', 3, 'east'): [[0, 0], [], [13, 1]],
    ('aikhomog', 0, 'west'): [[0, 0], [], [15, 40]],
    ('aikhomog', 0, 'east'): [[0, 0], [], [21, 38]],
    ('aikhomog', 1, 'west'): [[0, 0], [], [34, 125]],
    ('aikhomog', 1, 'east'): [[0, 0], [], [35, 11]],
    ('aikhomog', 2, 'west'): [[0, 0], [], [10, 61]],
    ('aikhomog', 2, 'east'): [[0, 0], [], [10, 5]],
    ('aikhomog', 3, 'west'): [[0, 0], [], [154, 242]],
    ('aikhomog', 3, 'east'): [[0, 0], [], [205, 24]],
}

TEAM_HASHES = {
    (0, 'west', False): '3eeadaf864e73fc73e085ec426de761cf12b78cd64b5cc0e883fa4ba2bd10f96',
    (0, 'east', False): 'c810d360fd91ab4e5af811415bbbfb586de47990a322ee09f192374a81e5d136',
    (1, 'west', False): '50f8729ef0978eea8b67df0500a0c5f7a31b5a7330aeffc08041b59ae76c52ef',
    (1, 'east', False): '669f77d342411d8b1f44b43cd06848af8239fe439ff518ae8e8559e8877aa316',
    (2, 'west', False): 'd2340a453991bfe74bde44337ff9876e3417ca9aaf8d91ce0d607430464ee652',
    (2, 'east', False): 'b9f1819e7f591fbf62271d136c2bba636c63a7bd3b9181fd4b2cc0e3e679dac9',
    (3, 'west', False): 'e5458dff25e849b365379bf4b0e7c3275d9cb0cef4b48cf2c150d9aff01cc9d1',
    (3, 'east', False): '547e4bcf8df13e2d0218eddc348a23313c51d25731d459d520442fcfbb25bd1d',
    (0, 'west', True): '3142cae25931839c92f0ddba37b72d433b9a7e05918ffa4a9c435d15392c3342',
    (0, 'east', True): '7df6b955e9c4246ae8e20b9c00e326bc0833bd74f9333240c881167aa45a75d4',
    (1, 'west', True): '4222fe2613972e8f481c495745392e354dea535a20f7ede6b06d3bedb4a3bda6',
    (1, 'east', True): '2721ed79f2bb756ca665b5d5d6938580d28f6739d99c9ea2e91d6bafdd54a9f9',
}

COORDINATOR_HASHES = {
    (0, 'west'): '9902ec11091ea96c0a60d91d7967aef55bb8920da7cf3f6e1c463dcace7151fa',
    (0, 'east'): '715e3727dd04b6b4fb85d3e313deba45307498f2e80bbced62e6b85ad3744fdc',
    (1, 'west'): '8109969216d77a1b11f65f74fc0506ba637a5fa7c3b220c5d8d51162934f29e8',
    (1, 'east'): 'adfbd6578f08a1072466ea25ead64bdfe1b4104dbd909c973a6351165dddce03',
    (2, 'west'): '3e97f00b8e3a677fb80d5b40db72f9eb1fdda33c9cba216cf160135fc21b2bb9',
    (2, 'east'): '8ffb34c6596f9f6713029a835bb100dca149bed0d59679850f572dc9c51109a5',
    (3, 'west'): '6c7c96811647ebedcdc8772a54d325f8acad636166ff1a42e60b8ff45e322ebc',
    (3, 'east'): '84abad9c93042a2e88ab0bf3953462868042cef0a2f9d7b759877848a921c24f',
}

SCENE_HASHES = {
    (0, False): '7a978c854dde7c5130aa0d22e1578f8d5ea368bf292396d837882db8c9f3cd54',
    (0, True): '565775b03a1c43c248b6e437115f5804613a4669b8d1e9b2c48feeff315799b7',
    (1, False): '1851edf5f7c2d4fdcc00f8422cdea35ba9ddb1444434becb70cd01e45be2131b',
    (1, True): '9943f8dab440e456cbf6c2330420f103d661b50bd26e7c8b633536b4ee083638',
    (2, False): '47c6aa26cd4d85198ce18180ea06002d32ba22061c881bb51223f7e0e2aec903',
    (2, True): 'b49a6776c4bf5fc9e4a07f6ce5aea8031160c3dd5e93dada9cb7320a77907746',
    (3, False): 'debbcf23215c806ea5f08ad8487439075f8a01f55436fb0c05276b3641d68d6d',
    (3, True): '289d9669e364fff9ccfc67c5f43c55318617ddce37069aa72584918a2a2a61c0',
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
                plays.config.support_back, plays.config.support_side, plays.config.goalie_depth,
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
