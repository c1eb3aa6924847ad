"""Q(lambda): Sarsa equivalence at epsilon 0, trace cutting, Peng = Watkins at lambda 0, Q* on a chain,
masks, semi-MDP steps, shared tables, schedules, backends."""

import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest

from learners import QLambdaAgent, QLambdaConfig, TileCoder, TileCoderConfig, TilingGroup, per_variable_tiling

BACKENDS = ["numpy", "numba"]  # numba is a dependency; the numpy path serves where it is absent


@pytest.fixture(params=BACKENDS)
def backend(request):
    return request.param


def mountain_car_coder(backend="auto"):
    """Sutton and Barto's features: 8 tilings of 8 x 8 tiles over (position, velocity)."""
    return TileCoder(
        TileCoderConfig(
            n_inputs=2,
            groups=(
                TilingGroup(
                    variables=(0, 1),
                    tile_widths=(1.7 / 8, 0.14 / 8),
                    low=(-1.2, -0.07),
                    high=(0.5, 0.07),
                    tilings=8,
                ),
            ),
        ),
        backend=backend,
    )


def table_coder(n_states):
    """One feature per integer state: a lookup table."""
    return TileCoder(
        TileCoderConfig(
            n_inputs=1,
            groups=(
                TilingGroup(
                    variables=(0,), tile_widths=(1.0,), low=(-0.5,), high=(n_states - 0.5,), tilings=1
                ),
            ),
        )
    )


def sarsa_lambda_reference(coder, w, alpha, gamma, lam, cutoff, episodes, max_steps):
    """Plain Sarsa(lambda), replacing traces, greedy, dense arrays: the textbook algorithm, step by step."""
    env, n, actions = gym.make("MountainCar-v0").unwrapped, coder.n_active, []
    for episode in range(episodes):
        obs, _ = env.reset(seed=episode)
        f = coder.indices(obs)
        a = int(np.argmax(w[f].sum(axis=0)))
        e = np.zeros_like(w)
        for _ in range(max_steps):
            actions.append(a)
            obs, r, terminated, _, _ = env.step(a)
            delta = r - w[f, a].sum()
            e[f, :] = 0.0
            e[f, a] = 1.0
            if terminated:
                w += alpha / n * delta * e
                break
            f2 = coder.indices(obs)
            a2 = int(np.argmax(w[f2].sum(axis=0)))
            w += alpha / n * (delta + gamma * w[f2, a2].sum()) * e
            e *= gamma * lam
            e[e < cutoff] = 0.0
            f, a = f2, a2
    return actions


def run_mountain_car(agent, episodes, max_steps):
    env, actions = gym.make("MountainCar-v0").unwrapped, []
    for episode in range(episodes):
        obs, _ = env.reset(seed=episode)
        a = agent.begin_episode(obs)
        for t in range(max_steps):
            actions.append(a)
            obs, r, terminated, _, _ = env.step(a)
            a = agent.step(r, obs, terminated, truncated=t == max_steps - 1)
            if a is None:
                break
    return actions


def test_watkins_with_epsilon_zero_follows_sarsa_lambda_exactly(backend):
    coder = mountain_car_coder(backend)
    start = np.random.default_rng(3).uniform(-1e-3, 0.0, (coder.n_features, 3))  # no ties to break
    config = QLambdaConfig(algorithm="watkins", alpha=0.5, gamma=1.0, lambda_=0.9, epsilon=0.0)
    agent = QLambdaAgent(coder, 3, config, rng=0, weights=start.copy(), backend=backend)
    reference = start.copy()
    expected = sarsa_lambda_reference(coder, reference, 0.5, 1.0, 0.9, 0.01, episodes=3, max_steps=400)
    assert run_mountain_car(agent, episodes=3, max_steps=400) == expected
    assert not np.array_equal(reference, start)
    np.testing.assert_allclose(agent.weights, reference, rtol=1e-12, atol=1e-15)


class RandomInputs:
    """Observations drawn uniformly from [0, 1]^2; episodes of fixed length."""

    def __init__(self, seed):
        self.rng = np.random.default_rng(seed)

    def obs(self):
        return self.rng.uniform(0.0, 1.0, 2)


@pytest.mark.parametrize("algorithm", ["watkins", "peng"])
def test_traces_are_cut_after_a_non_greedy_action_and_only_then(algorithm, backend):
    coder = TileCoder(per_variable_tiling([0, 0], [1, 1], tiles=2, tilings=2), backend=backend)
    table = np.random.default_rng(4).integers(0, 2, (coder.n_features, 4)).astype(float)  # ties are common
    agent = QLambdaAgent(
        coder,
        4,
        QLambdaConfig(algorithm=algorithm, epsilon=1.0, lambda_=0.9),
        rng=5,
        weights=table.copy(),
        backend=backend,
    )
    inputs = RandomInputs(6)
    agent.begin_episode(inputs.obs())
    cut = kept = tied = 0
    for _ in range(300):
        obs = inputs.obs()
        agent.weights[:] = table  # judge every choice on the tied table
        q = agent.q_values(obs)
        a = agent.step(0.1, obs)
        greedy = q[a] == q.max()
        tied += bool(greedy and a != np.argmax(q))
        if algorithm == "watkins" and not greedy:
            assert agent.traces == {}
            cut += 1
        else:
            assert len(agent.traces) > 0
            kept += 1
    assert kept > 30 and tied > 10 and (cut > 30 or algorithm == "peng")


def test_peng_backs_up_past_pairs_by_max_q_where_watkins_cuts():
    # Q(0) = [0, 1], Q(1) = [2, 5], Q(2) = [3, 0]; take 0 in state 0, explore 0 in state 1, then reach state 2
    results = {}
    for algorithm in ("watkins", "peng"):
        for seed in range(100):
            weights = np.array([[0.0, 1.0], [2.0, 5.0], [3.0, 0.0]])
            config = QLambdaConfig(algorithm=algorithm, alpha=1.0, gamma=1.0, lambda_=1.0, epsilon=1.0)
            agent = QLambdaAgent(table_coder(3), 2, config, rng=seed, weights=weights)
            agent.begin_episode(np.array([0]), mask=[1, 0])
            if agent.step(1.0, np.array([1])) == 0:
                break
        assert weights[0, 0] == 1.0 + 5.0  # one-step target r + max Q(1)
        agent.step(0.0, np.array([2]))
        results[algorithm] = weights[:2].tolist()
    assert results["watkins"] == [[6.0, 1.0], [3.0, 5.0]]  # the trace of (0, 0) was cut by the exploration
    assert results["peng"] == [[6.0 + (3.0 - 5.0), 1.0], [3.0, 5.0]]  # past pair: r + max Q(2) - max Q(1)


@pytest.mark.parametrize("epsilon", [0.0, 0.3])
def test_peng_and_watkins_agree_when_lambda_is_zero(epsilon, backend):
    coder = mountain_car_coder(backend)
    runs = []
    for algorithm in ("watkins", "peng"):
        config = QLambdaConfig(algorithm=algorithm, alpha=0.5, gamma=1.0, lambda_=0.0, epsilon=epsilon)
        agent = QLambdaAgent(coder, 3, config, rng=7, backend=backend)
        runs.append((run_mountain_car(agent, episodes=2, max_steps=500), agent.weights))
    assert runs[0][0] == runs[1][0]
    assert np.array_equal(runs[0][1], runs[1][1]) and runs[0][1].any()


class Chain:
    """States 0..4; action 1 moves right, 0 left (0 stays put); stepping right from 4 ends with reward 1."""

    n, gamma = 5, 0.9

    def __init__(self, seed):
        self.rng = np.random.default_rng(seed)

    def q_star(self):
        v = self.gamma ** (self.n - 1 - np.arange(self.n))  # value of each state: reward 1 after n - s steps
        right = v
        left = self.gamma * v[np.maximum(np.arange(self.n) - 1, 0)]
        return np.stack([left, right], axis=1)

    def episode(self, agent):
        """Exploring starts: a random state, and a random first action forced through the mask."""
        s, first = int(self.rng.integers(self.n)), np.zeros(2, dtype=np.int8)
        first[self.rng.integers(2)] = 1
        a = agent.begin_episode(np.array([s]), first)
        while a is not None:
            s2 = s + 1 if a == 1 else max(s - 1, 0)
            done = s2 == self.n
            a = agent.step(1.0 if done else 0.0, np.array([min(s2, self.n - 1)]), terminated=done)
            s = s2


@pytest.mark.parametrize("algorithm", ["watkins", "peng"])
def test_both_versions_converge_to_q_star_on_a_chain(algorithm):
    chain = Chain(seed=8)
    config = QLambdaConfig(
        algorithm=algorithm,
        alpha=0.2,
        gamma=chain.gamma,
        lambda_=0.8,
        epsilon=0.3,
        epsilon_final=0.0,
        epsilon_decay_decisions=2000,
    )
    agent = QLambdaAgent(table_coder(chain.n), 2, config, rng=9)
    for _ in range(1000):
        chain.episode(agent)
    np.testing.assert_allclose(agent.weights, chain.q_star(), atol=1e-3)


def test_masked_actions_are_never_picked_nor_bootstrapped_on(backend):
    coder = table_coder(3)
    weights = np.zeros((3, 4))
    weights[1] = [1.0, 100.0, 2.0, 100.0]  # the masked actions look best in the next state
    agent = QLambdaAgent(
        coder,
        4,
        QLambdaConfig(alpha=1.0, gamma=1.0, lambda_=0.0, epsilon=0.0),
        rng=0,
        weights=weights,
        backend=backend,
    )
    mask = np.array([1, 0, 1, 0], dtype=np.int8)
    a = agent.begin_episode(np.array([0]), mask)
    assert a in (0, 2)
    assert agent.step(0.0, np.array([1]), mask=mask) == 2
    assert weights[0, a] == 2.0  # bootstrapped on the best allowed action, not on a masked 100
    explorer = QLambdaAgent(coder, 4, QLambdaConfig(epsilon=1.0), rng=1, backend=backend)
    picks = {explorer.begin_episode(np.array([0]), mask)}
    picks |= {explorer.step(0.0, np.array([0]), mask=mask) for _ in range(300)}
    assert picks == {0, 2}
    with pytest.raises(ValueError, match="action_mask: expected 4 values"):
        explorer.step(0.0, np.array([0]), mask=np.ones(3))
    with pytest.raises(ValueError, match="action_mask"):
        explorer.step(0.0, np.array([0]), mask=np.zeros(4))


def test_semi_mdp_steps_discount_by_the_duration(backend):
    coder = table_coder(3)
    weights = np.zeros((3, 2))
    weights[1] = [0.0, 1.0]
    config = QLambdaConfig(alpha=1.0, gamma=0.9, lambda_=0.5, epsilon=0.0)
    agent = QLambdaAgent(coder, 2, config, rng=0, weights=weights, backend=backend)
    a = agent.begin_episode(np.array([0]))
    assert agent.step(0.5, np.array([1]), duration=3) == 1
    assert weights[0, a] == pytest.approx(0.5 + 0.9**3)
    assert agent.traces == {0 * 2 + a: pytest.approx(0.9**3 * 0.5)}  # traces decay by (gamma^tau) lambda


def test_terminal_value_is_zero_and_truncation_bootstraps(backend):
    coder = table_coder(2)
    for terminated, expected in ((True, 1.0), (False, 1.0 + 0.5 * 4.0)):
        weights = np.zeros((2, 1))
        weights[1] = 4.0
        agent = QLambdaAgent(
            coder,
            1,
            QLambdaConfig(alpha=1.0, gamma=0.5, epsilon=0.0),
            rng=0,
            weights=weights,
            backend=backend,
        )
        agent.begin_episode(np.array([0]))
        assert agent.step(1.0, np.array([1]), terminated=terminated, truncated=not terminated) is None
        assert weights[0, 0] == expected and agent.traces == {}
        with pytest.raises(ValueError, match="begin_episode"):
            agent.step(0.0, np.array([1]))


def test_a_shared_table_learns_from_every_agent_while_traces_stay_apart(backend):
    coder = table_coder(4)
    first = QLambdaAgent(coder, 2, QLambdaConfig(alpha=0.5, epsilon=0.0), rng=0, backend=backend)
    second = first.teammate(rng=1)
    own = QLambdaAgent(coder, 2, QLambdaConfig(alpha=0.5, epsilon=0.0), rng=2, backend=backend)
    for agent in (first, second, own):
        agent.begin_episode(np.array([0]))
    second.step(1.0, np.array([1]))
    assert second.weights is first.weights and first.weights.any() and not own.weights.any()
    assert first.traces == {} and second.traces != {}
    with pytest.raises(ValueError, match="weights: expected"):
        QLambdaAgent(coder, 2, rng=0, weights=np.zeros((4, 3)))


def test_epsilon_schedule_is_linear_then_flat():
    config = QLambdaConfig(epsilon=0.5, epsilon_final=0.1, epsilon_decay_decisions=100)
    agent = QLambdaAgent(table_coder(2), 2, config, rng=0)
    seen = []
    agent.begin_episode(np.array([0]))
    for _ in range(200):
        seen.append(agent.epsilon)
        agent.step(0.0, np.array([1]))
    assert seen[0] == pytest.approx(0.5 - 0.4 / 100) and seen[49] == pytest.approx(0.3)
    assert seen[99:] == [pytest.approx(0.1)] * 101
    with pytest.raises(ValueError, match="epsilon_final"):
        QLambdaConfig(epsilon_final=0.1)
    with pytest.raises(ValueError, match="lambda_"):
        QLambdaConfig(lambda_=1.5)
    with pytest.raises(ValueError, match="algorithm"):
        QLambdaConfig(algorithm="sarsa")


def test_observation_of_the_wrong_shape_is_refused():
    agent = QLambdaAgent(mountain_car_coder(), 3, rng=0)
    with pytest.raises(ValueError, match=r"observation: expected shape \(2,\), got \(3,\)"):
        agent.begin_episode(np.zeros(3))


@pytest.mark.parametrize("algorithm", ["watkins", "peng"])
def test_numba_and_numpy_give_the_same_learning(algorithm):
    runs = []
    for backend in ("numpy", "numba"):
        config = QLambdaConfig(algorithm=algorithm, alpha=0.5, gamma=1.0, lambda_=0.9, epsilon=0.1)
        agent = QLambdaAgent(mountain_car_coder(backend), 3, config, rng=11, backend=backend)
        runs.append((run_mountain_car(agent, episodes=2, max_steps=1000), agent.weights))
    assert runs[0][0] == runs[1][0]
    np.testing.assert_allclose(runs[0][1], runs[1][1], rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("algorithm", ["watkins", "peng"])
def test_backends_agree_when_hashing_repeats_features(algorithm):
    config = TileCoderConfig(
        n_inputs=3,
        groups=(
            TilingGroup(
                variables=(0, 1, 2),
                tile_widths=(0.25,) * 3,
                low=(0.0,) * 3,
                high=(1.0,) * 3,
                tilings=16,
                memory=24,
            ),
        ),
    )
    runs = []
    for backend in ("numpy", "numba"):
        coder = TileCoder(config, backend=backend)
        agent = QLambdaAgent(
            coder, 3, QLambdaConfig(algorithm=algorithm, epsilon=0.2), rng=12, backend=backend
        )
        inputs = RandomInputs(13)
        actions = [agent.begin_episode(np.append(inputs.obs(), 0.5))]
        actions += [agent.step(1.0, np.append(inputs.obs(), 0.5)) for _ in range(200)]
        runs.append((actions, agent.weights, agent.traces))
    assert runs[0][0] == runs[1][0] and runs[0][2].keys() == runs[1][2].keys()
    repeats = max(runs[0][2].values()) / (0.99 * 0.9)  # the last pair's traces, decayed once
    assert repeats >= 2 and repeats == pytest.approx(round(repeats))  # a repeated feature counts each repeat
    np.testing.assert_allclose(runs[0][1], runs[1][1], rtol=1e-12, atol=1e-15)


def test_everything_works_without_numba():
    code = """
import sys; sys.modules["numba"] = None  # as if numba were not installed
import numpy as np, pytest
from learners import QLambdaAgent, QLambdaConfig, TileCoder, paper_tiling
from learners.kernels import kernels, NUMPY
assert kernels("auto") is NUMPY
with pytest.raises(ValueError, match="numba"):
    kernels("numba")
agent = QLambdaAgent(TileCoder(paper_tiling("fine")), 4, QLambdaConfig(algorithm="peng"), rng=0)
agent.begin_episode(np.zeros(33))
for k in range(20):
    agent.step(1.0, np.full(33, 0.1 * k))
assert agent.weights.any()
print("ok")
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stdout.strip() == "ok", out.stderr


def test_a_heuristic_leads_an_empty_table_and_gives_way_to_a_learnt_difference():
    """HAQL: greedy maximises Q + heuristic_weight for the heuristic's action; 0 leaves plain Q."""
    coder = table_coder(2)
    agent = QLambdaAgent(coder, 3, QLambdaConfig(epsilon=0.0, heuristic_weight=0.5), rng=0)
    assert {agent.greedy_action([0], heuristic=2) for _ in range(20)} == {2}
    assert agent.begin_episode([0], heuristic=1) == 1
    agent.weights[coder.indices(np.array([1.0])), 0] = 0.4  # learnt: action 0 is worth 0.4 more
    assert agent.greedy_action([1], heuristic=2) == 2  # less than the weight: the heuristic holds
    agent.weights[coder.indices(np.array([1.0])), 0] = 0.6
    assert agent.greedy_action([1], heuristic=2) == 0  # more: the learnt action wins
    assert agent.greedy_action([1], mask=[0, 1, 1], heuristic=2) == 2  # a mask still binds
    plain = QLambdaAgent(coder, 3, QLambdaConfig(epsilon=0.0), rng=0)
    assert len({plain.greedy_action([0], heuristic=2) for _ in range(40)}) == 3  # ties stay random
    with pytest.raises(ValueError, match="heuristic"):
        agent.greedy_action([0], heuristic=3)
    with pytest.raises(ValueError, match="heuristic_weight"):
        QLambdaConfig(heuristic_weight=-1.0)


@pytest.mark.parametrize("algorithm", ["watkins", "peng"])
def test_following_the_heuristic_against_q_counts_as_exploring(algorithm):
    """step(heuristic=) chooses with the heuristic; Watkins's version then cuts its traces, Peng's keeps them."""
    weights = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 0.0]])  # action 0 is greedy in states 1 and 2
    config = QLambdaConfig(algorithm=algorithm, alpha=0.1, epsilon=0.0, heuristic_weight=2.0)
    agent = QLambdaAgent(table_coder(3), 2, config, rng=0, weights=weights)
    agent.begin_episode(np.array([0]))
    assert agent.step(0.0, np.array([1]), heuristic=0) == 0  # the heuristic agrees with Q: traces kept
    assert len(agent.traces) > 0
    assert agent.step(0.0, np.array([2]), heuristic=1) == 1  # 1.0 short of greedy, 2.0 of heuristic
    assert (agent.traces == {}) == (algorithm == "watkins")
