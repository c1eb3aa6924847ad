"""The market's speed work changes no behaviour: games and trajectories match the code before it.

The references were recorded from the market as it was before it was optimised (commit that added
this file): game results against RIYTeam and AIKHomoG from both ends, and sha256 hashes of whole
trajectories (every env state, every motor command, the field's float64 positions and the
market's whole decision), for MarketTeam with the paper's radio and a lossy, late one, for
MarketCoordinator with random roles, and for the bare Market on random scenes where passes go off.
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
    ('riy', 0, 'west'): [[0, 0], [], [0, 3]],
    ('riy', 0, 'east'): [[0, 0], [], [15, 1]],
    ('riy', 1, 'west'): [[0, 0], [], [20, 2]],
    ('riy', 1, 'east'): [[0, 0], [], [5, 5]],
    ('riy', 2, 'west'): [[0, 0], [], [5, 0]],
    ('riy', 2, 'east'): [[0, 0], [], [0, 2]],
    ('riy', 3, 'west'): [[0, 0], [], [0, 3]],
    ('riy', 3, 'east'): [[0, 0], [], [20, 2]],
    ('aikhomog', 0, 'west'): [[0, 1], [[119.05000000000001, 'away']], [10, 64]],
    ('aikhomog', 0, 'east'): [[0, 2], [[56.400000000000006, 'away'], [72.75, 'away']], [5, 49]],
    ('aikhomog', 1, 'west'): [[0, 1], [[11.25, 'away']], [7, 10]],
    ('aikhomog', 1, 'east'): [[0, 1], [[48.300000000000004, 'away']], [4, 10]],
    ('aikhomog', 2, 'west'): [[0, 0], [], [5, 15]],
    ('aikhomog', 2, 'east'): [[0, 0], [], [20, 49]],
    ('aikhomog', 3, 'west'): [[0, 0], [], [8, 54]],
    ('aikhomog', 3, 'east'): [[0, 1], [[45.6, 'away']], [5, 12]],
}

TEAM_HASHES = {
    (0, 'west', False): '7aea533cdf807e10e580e0a3d42f9f8d25d1bebca543cdba659dbfc2db459a99',
    (0, 'east', False): '7aa6c62906965a0834db03277664a4286c139eca91728d4250ee0ea465e143fc',
    (1, 'west', False): '5d330f79f505cf4512ff8c58de90047c23bd425454add2451fb2309f1173e3e9',
    (1, 'east', False): '508dca7fa06fdc33a7616cc2d0df82065f205d52d49498278a3e32119efc3f70',
    (2, 'west', False): '1be220c1a26da599578a9923afc1f1b383d0393df2961eccfe73d93ff15d90b4',
    (2, 'east', False): '8c044ae4c3d37a6b64647a25565cff8a97dbe27486a8965439f246edddabaceb',
    (3, 'west', False): 'fa9d95421d64c6e31f13972771e5667bc5dc67a40e07e3ec2631ced673af1341',
    (3, 'east', False): 'ffa2906446d673b6b2056f36f0c2db213ffb93d59cdeacfc485bac470b92bbd4',
    (0, 'west', True): '16fe2e0a00196bb799c2bbc25c29ecb1fb053084453c21aa8c498a33955dd422',
    (0, 'east', True): '199848da466381fd485a0a56834686cc16712be3988e545da7c6d7f98749d510',
    (1, 'west', True): 'd366246a4d9b4d46020a63d2db26d96e7c103adf5893e0be77960ed33de32e7d',
    (1, 'east', True): '4109c398595a54020006cc520d81db45d309a3116f44c5257bdc22634ab60ebb',
}

COORDINATOR_HASHES = {
    (0, 'west'): 'ac78f508c118614395b59a2e622fdc8df1e047a9cf08991fbfe71addbe1b0981',
    (0, 'east'): '6f833972557ee7f716e84083b187a3d476ed67cb2aee2c913c395e1cfb27a2a8',
    (1, 'west'): '6c39b88a596871a5cfa85cfe7308e7702348b13cde861ea894b344cd1c7a5d19',
    (1, 'east'): '91e00a2dd23974f07c54aed15330a27dc405c277019e4a1237243c86d400a74c',
    (2, 'west'): '51aa2bb042f7cdb7dc87396f3efe5a0f8129391a45ab0e9e99789f8cfbf5342f',
    (2, 'east'): '7a47ade9eda0b6c1faba4959b5df8c5ba856f9a299daa13b4f77980c00384c1c',
    (3, 'west'): '344123fe097de72381f4e7d70b070cffb9fef21d1a3ce6c7cf3534d25fa4fff8',
    (3, 'east'): '9808e43e4b7b7aa92ffb1383f7158a6b6966696299d0a92b14e993bf53e722c7',
}

SCENE_HASHES = {
    (0, False): '45f98b08c8ca38a59e8e9addd1d6e6b0c7f45ccd3084d31b27d63ac1dfc459fd',
    (0, True): 'ed66513d112096c3cc5f6e5a53950002f177e85d4f3e38f92fba8dac6f98f451',
    (1, False): '71a93b89ba781a518b0562f233205b845220b5821ee13ff8604cd542028e41fd',
    (1, True): '6a590652a34104c1f6f890abcd5773a44244c09404239a964b81b3a753e5369a',
    (2, False): '86ecf7eda0ad6924ee7125abe899c6528aed8329015dc6a967c8aed0e9381d54',
    (2, True): 'b0b1562487e580fb6824f110dcfa77321f6b3f6070f4f7ac106a36e93be0bac8',
    (3, False): 'cde5ece7496044f99d16ad402797d570f5420e7f53cd6e2afcdca7243c961e9a',
    (3, True): '79893d841e4809af5e5cb8279e134ccbfee770da4e976946822e53f19c70780d',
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
                plays.config.support_back, plays.config.support_side]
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
