"""Speed work changes no behaviour: the compiled market against readable code, two code paths
that must play the same game, and a few recorded games (tests/market_games.py records them).

- The numba cost kernels (market/kernels.py) against the paper's equations (1), (2) and (4)
  written out plainly here, on random scenes, to 1e-9.
- MarketCoordinator against MarketTeam: with every agent choosing the market's own role, and
  with random roles against a plain loop that applies the coordinator's rule; the field's state
  must agree at every step.
- Recorded games on the default field: every robot's and the ball's position at a few early
  steps (1e-6 m), and the score, kicks and ball resets of one minute of play.
"""

from __future__ import annotations

import json
import math

import market_games
import numpy as np
import pytest

import soccer_env
from soccer_env import FieldConfig, TeamView

import market
from market import Award, CommConfig, Market, MarketConfig, MarketTeam, Message, Radio, Role

FIELD = FieldConfig()
LOSSY = MarketConfig(comm=CommConfig(loss=0.2, latency=2))


# ------------------------------------------------------------------ readable reference costs
def bearing(v) -> float:
    return math.atan2(v[1], v[0])


def wrapped(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def obstruction(start, end, obstacles, half_width: float, spread: float) -> float:
    """Sum over obstacles strictly between the lane's ends of max(0, 1 - offset / width), the
    width growing by ``spread`` per metre along the lane (costs.py)."""
    lane = np.asarray(end) - start
    length = math.hypot(*lane)
    if length < 1e-12:
        return 0.0
    u = lane / length
    total = 0.0
    for o in obstacles:
        r = np.asarray(o) - start
        along, offset = r @ u, abs(u[0] * r[1] - u[1] * r[0])
        if 0.0 < along < length:
            total += max(0.0, 1.0 - offset / (half_width + spread * along))
    return total


def score_cost(engine, view: TeamView, j: int, ball) -> tuple[float, np.ndarray, float]:
    """Eq. (1) for player j with the ball at ``ball``: the clearest aim point (the first, centre
    out, of the clearest), the kick spot touching the ball opposite it."""
    m, f = engine.market_config, engine.field_config
    robots = np.concatenate([view.own_pos, view.opp_pos])
    others = np.delete(robots, j, axis=0)
    me = view.own_pos[j]
    lanes = [obstruction(me, a, others, engine.params.ball_lane, engine.params.spread) for a in engine.aims]
    k = int(np.argmin(lanes))
    shot = bearing(engine.aims[k] - ball)
    spot = ball - f.touching * np.array([math.cos(shot), math.sin(shot)])
    to_ball = bearing(ball - me)
    t_dist = math.hypot(*(spot - me)) / f.max_speed
    t_align = (abs(wrapped(to_ball - view.own_heading[j])) + abs(wrapped(shot - to_ball))) / f.max_turn_rate
    return m.mu_1 * t_dist + m.mu_2 * t_align + m.mu_3 * lanes[k], engine.aims[k], lanes[k]


def defence_cost(engine, view: TeamView, j: int) -> float:
    """Eq. (4): to the point halfway between the own goal's centre and the ball."""
    m, f = engine.market_config, engine.field_config
    others = np.delete(np.concatenate([view.own_pos, view.opp_pos]), j, axis=0)
    me, point = view.own_pos[j], 0.5 * (f.own_goal + view.ball)
    t_dist = math.hypot(*(point - me)) / f.max_speed
    t_align = abs(wrapped(bearing(point - me) - view.own_heading[j])) / f.max_turn_rate
    clear = obstruction(me, point, others, engine.params.robot_lane, 0.0)
    return m.mu_5 * t_dist + m.mu_6 * t_align + m.mu_7 * clear


def bidder_cost(engine, view: TeamView, auctioneer: int, i: int) -> float:
    """Eq. (2) as the auctioneer prices teammate i: the pass to i's reception point, the
    auctioneer's turn to it, its lane (the two excluded), and i's C_ES with the ball there."""
    m, f = engine.market_config, engine.field_config
    me = view.own_pos[i]
    to_goal = f.opponents_goal - me
    target = me + m.pass_lead * to_goal / math.hypot(*to_goal)
    dist = math.hypot(*(target - view.ball))
    if dist > m.pass_range:
        return math.inf
    robots = np.concatenate([view.own_pos, view.opp_pos])
    others = np.delete(robots, [auctioneer, i], axis=0)
    turn = abs(wrapped(bearing(target - view.own_pos[auctioneer]) - view.own_heading[auctioneer]))
    return (
        m.mu_1 * dist / f.max_speed
        + m.mu_2 * turn / f.max_turn_rate
        + m.mu_4 * obstruction(view.ball, target, others, engine.params.ball_lane, engine.params.spread)
        + score_cost(engine, view, i, target)[0]
    )


def random_views(seed: int, steps: int):
    """Random-walk scenes: robots anywhere, the ball often on a robot's kick spot, players now
    and then disabled."""
    rng = np.random.default_rng(seed)
    n, box = FIELD.n_players, np.array([FIELD.half_length, FIELD.half_width]) - FIELD.robot_radius
    own, opp = rng.uniform(-box, box, (n, 2)), rng.uniform(-box, box, (n, 2))
    ball, heading = rng.uniform(-box, box), rng.uniform(-np.pi, np.pi, n)
    for step in range(steps):
        own = np.clip(own + rng.normal(0.0, 0.02, (n, 2)), -box, box)
        opp = np.clip(opp + rng.normal(0.0, 0.02, (n, 2)), -box, box)
        heading = (heading + rng.normal(0.0, 0.3, n) + np.pi) % (2 * np.pi) - np.pi
        if rng.random() < 0.5:
            k = int(rng.integers(n))
            ball = own[k] + FIELD.touching * np.array([np.cos(heading[k]), np.sin(heading[k])])
        else:
            ball = np.clip(ball + rng.normal(0.0, 0.03, 2), -box, box)
        yield TeamView(
            field_config=FIELD,
            own_pos=own,
            own_heading=heading,
            own_speed=np.zeros(n),
            opp_pos=opp,
            ball=ball,
            can_kick=rng.random(n) < 0.5,
            active=rng.random(n) > 0.03,
            time=step * FIELD.dt,
            score=(0, 0),
            just_scored=bool(rng.random() < 0.005),
        )


@pytest.mark.parametrize("config", [MarketConfig(), MarketConfig(mu_2=1.0, mu_3=3.0, mu_7=0.0, aim_points=4)])
def test_the_cost_kernels_compute_the_papers_equations(config):
    market_ = Market(FIELD, config)
    engine = market_.costs
    for view in random_views(0, 300):
        costs = engine.team_costs(view)
        for j in range(FIELD.n_players):
            c_es, aim, clear = score_cost(engine, view, j, view.ball)
            assert costs.c_es[j] == pytest.approx(c_es, rel=1e-9, abs=1e-12)
            assert costs.clear_goal[j] == pytest.approx(clear, rel=1e-9, abs=1e-12)
            assert costs.aim[j] == pytest.approx(aim)
            assert costs.c_defender[j] == pytest.approx(defence_cost(engine, view, j), rel=1e-9, abs=1e-12)
        a = int(np.argmin(costs.c_es[1:])) + 1
        bidders = [i for i in range(1, FIELD.n_players) if i != a and view.active[i]]  # who bids
        bids = engine.bidder_costs(view, a, bidders)
        assert bids == pytest.approx([bidder_cost(engine, view, a, i) for i in bidders], rel=1e-9, abs=1e-12)


def test_the_auction_on_random_scenes_follows_its_rule_and_awards_live_until_they_expire():
    """Market.decide and act over random scenes: roles fill in priority order, the receiver is
    the lowest bid under C_auctioneer, a pass kick files an award that is broadcast until it
    expires, and a goal clears it."""
    for config in (MarketConfig(), LOSSY):
        engine = Market(FIELD, config)
        engine.reset(np.random.default_rng(1))
        awards = 0
        for view in random_views(1, 1500):
            d = engine.decide(view)
            assert all(
                step < award.expires
                for step, award in ((engine.step, a) for k, a in engine.awards_out.items() if view.active[k])
            )
            if view.just_scored:
                assert not engine.awards_out
            if d.auctioneer is not None:
                assert d.roles[d.auctioneer] == Role.ATTACKER
                cheaper = {k: c for k, c in d.c_bidders.items() if c < d.c_auctioneer}
                best = min(cheaper.values(), default=None)
                lowest = None if best is None else min(k for k, c in cheaper.items() if c == best)
                assert d.receiver == lowest
            if d.receiver is not None and engine.step % 2:  # now and then the auctioneer lines up its pass
                a, u = d.auctioneer, d.aims[d.auctioneer] - view.ball
                u /= math.hypot(*u)
                view.own_pos[a], view.own_heading[a] = view.ball - FIELD.touching * u, bearing(u)
                view.can_kick[a] = True
            motors = engine.act(view, d, d.roles)
            assert motors.shape == (FIELD.n_players, 3) and np.all(np.abs(motors[:, 0]) <= 1.0)
            if d.receiver is not None and motors[d.auctioneer, 2] >= 0.5:
                award = engine.awards_out[d.auctioneer]
                assert (award.receiver, award.kicked) == (d.receiver, engine.step)
                assert award.expires > engine.step
                awards += 1
        assert awards > 5  # passes did go off


# ------------------------------------------------------------------ two code paths, one game
STEPS = 400


@pytest.mark.parametrize("side", ["west", "east"])
def test_the_coordinator_following_the_market_plays_market_teams_game(side):
    coordinator = market.parallel_env(opponent="riy", max_cycles=STEPS, home_side=side)
    _, infos = coordinator.reset(seed=3)
    env = soccer_env.parallel_env(opponent="riy", max_cycles=STEPS, home_side=side)
    env.reset(seed=3)
    team = MarketTeam()
    team.reset(env.field_config, env.home_rng)
    for step in range(STEPS):
        np.testing.assert_allclose(coordinator.state(), env.state(), atol=1e-9, err_msg=f"step {step}")
        _, _, _, _, infos = coordinator.step({a: int(infos[a]["role"]) for a in coordinator.agents})
        env.step(dict(zip(env.agents, team.act(env.view()))))
    assert coordinator.env.field.score.tolist() == env.field.score.tolist()


def test_the_coordinator_with_random_roles_plays_the_market_with_those_roles():
    """The coordinator's rule, spelt out: the goalie, the primary attacker and a disabled player
    keep the market's role; every other field player plays its agent's."""
    coordinator = market.parallel_env(opponent="riy", max_cycles=STEPS)
    coordinator.reset(seed=5)
    env = soccer_env.parallel_env(opponent="riy", max_cycles=STEPS)
    env.reset(seed=5)
    engine = Market(env.field_config)
    rng = np.random.default_rng(5)
    for step in range(STEPS):
        np.testing.assert_allclose(coordinator.state(), env.state(), atol=1e-9, err_msg=f"step {step}")
        chosen = rng.integers(0, 4, 4).tolist()
        coordinator.step(dict(zip(coordinator.agents, chosen)))
        view = env.view()
        d = engine.decide(view)
        roles = [
            r if k == 0 or r in (Role.ATTACKER, Role.OUT) else Role(chosen[k - 1])
            for k, r in enumerate(d.roles)
        ]
        env.step(dict(zip(env.agents, engine.act(view, d, roles))))


# ------------------------------------------------------------------ recorded games
RECORDED = json.loads(market_games.PATH.read_text())


@pytest.mark.parametrize("name", sorted(market_games.CASES))
def test_recorded_games_are_played_again(name):
    """If this fails after a deliberate change of the field, the market or an opponent, record
    again with tests/market_games.py (its docstring gives the command) and say so in the commit."""
    assert RECORDED["steps"] == market_games.STEPS
    want, got = RECORDED["games"][name], market_games.play(name)
    for step in map(str, market_games.MARKS):
        for what in ("robots", "ball"):
            np.testing.assert_allclose(
                got["positions"][step][what],
                want["positions"][step][what],
                atol=2e-6,
                err_msg=f"{name}: {what} after step {step}",
            )
    assert (got["score"], got["kicks"], got["resets"]) == (want["score"], want["kicks"], want["resets"])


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
            messaged.exchange(
                step, [Message(k, step, c_es[k], c_def[k], awards.get(k)) for k in range(n) if playing[k]]
            )
            reached = rng.random(n) < 0.2
            for a, b in zip(direct.mailboxes, messaged.mailboxes):
                assert a.winner(step, playing, reached) == b.winner(step, playing, reached)
                assert (a.c_es, a.c_defender, a.stamp, list(a.awards.items()), a.consumed) == (
                    b.c_es,
                    b.c_defender,
                    b.stamp,
                    list(b.awards.items()),
                    b.consumed,
                )
