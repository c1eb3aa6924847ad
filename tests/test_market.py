"""The market's cost engine, role assignment, auction and radio, against hand-worked cases."""

from __future__ import annotations

import math

import numpy as np
import pytest

from soccer_env import FieldConfig, TeamView, make_field

import market
from market import CommConfig, Market, MarketConfig, Role, assign_roles, auction
from market.comm import Message, Radio
from market.costs import CostEngine, lane_obstruction, t_align, t_dist

FIELD = FieldConfig()
TOUCHING = FIELD.touching  # a ball on a robot's rim: 0.06 m from its centre (a point to robots)
FIELD_ROLES = {Role.ATTACKER, Role.DEFENDER, Role.SECOND, Role.THIRD}


def view(own, opp, ball, heading=None, active=None) -> TeamView:
    own, opp = np.array(own, float), np.array(opp, float)
    n = len(own)
    return TeamView(
        field_config=FIELD,
        own_pos=own,
        own_heading=np.zeros(n) if heading is None else np.array(heading, float),
        own_speed=np.zeros(n),
        opp_pos=opp,
        ball=np.array(ball, float),
        can_kick=np.zeros(n, bool),
        active=np.ones(n, bool) if active is None else np.array(active),
        time=0.0,
        score=(0, 0),
        just_scored=False,
    )


# robots parked along the side walls, out of every lane that matters below
PARKED_OWN = [(-1.3, 0.0), (-0.9, 0.7), (-0.6, 0.7), (-0.3, 0.7), (0.0, 0.7)]
PARKED_OPP = [(1.3, 0.7), (1.0, -0.7), (0.7, -0.7), (0.4, -0.7), (0.1, -0.7)]


def test_times_are_distance_over_speed_and_angle_over_turn_rate():
    assert t_dist(0.6, FIELD) == pytest.approx(2.0)
    assert t_align(math.pi / 2, FIELD) == pytest.approx(0.25)
    assert t_align(-3 * math.pi / 2, FIELD) == pytest.approx(0.25)  # the short way round


def test_lane_obstruction_hand_cases():
    start, end = np.array([[0.0, 0.0]]), np.array([[[1.0, 0.0]]])
    obstacles = np.array([[0.5, 0.0], [0.5, 0.05], [1.5, 0.0], [-0.1, 0.0], [0.5, 0.2]])

    def one(k, spread=0.0):
        counts = np.zeros((1, len(obstacles)), bool)
        counts[0, k] = True
        return lane_obstruction(start, end, obstacles, counts, 0.1, spread)[0, 0]

    assert one(0) == pytest.approx(1.0)  # square in the middle
    assert one(1) == pytest.approx(0.5)  # half-way to the lane's edge
    assert one(1, spread=0.1) == pytest.approx(1 - 0.05 / 0.15)  # the lane widens with distance
    assert one(2) == 0.0 and one(3) == 0.0  # beyond the end, behind the start
    assert one(4) == 0.0  # outside the lane
    all_counted = np.ones((1, len(obstacles)), bool)
    assert lane_obstruction(start, end, obstacles, all_counted, 0.1, 0.0)[0, 0] == pytest.approx(1.5)


def test_score_and_defence_costs_hand_worked():
    own = [list(p) for p in PARKED_OWN]
    own[1] = (0.0, 0.0)  # player 1 faces the goal with the ball 0.5 m ahead
    own[2] = (-0.5, 0.0)
    v = view(own, PARKED_OPP, (0.5, 0.0))
    cfg = MarketConfig(mu_1=1.0, mu_2=2.0, mu_3=3.0, mu_5=1.5, mu_6=1.0, mu_7=1.0)
    costs = CostEngine(FIELD, cfg).team_costs(v)
    # kick spot touching the ball from behind on the line to the goal centre: 0.44 m, no turning
    assert TOUCHING == FIELD.robot_radius
    assert costs.aim[1] == pytest.approx([FIELD.half_length, 0.0])
    assert costs.clear_goal[1] == 0.0
    assert costs.c_es[1] == pytest.approx(1.0 * (0.5 - TOUCHING) / 0.3)
    # defence point halfway between the own goal's centre and the ball: (-0.435, 0)
    assert costs.c_defender[2] == pytest.approx(1.5 * 0.065 / 0.3)
    # facing away costs the turn to the ball, pi at 2 pi rad/s (the shot needs no further turn)
    turned = CostEngine(FIELD, cfg).team_costs(
        view(own, PARKED_OPP, (0.5, 0.0), heading=[0, math.pi, 0, 0, 0])
    )
    assert turned.c_es[1] == pytest.approx((0.5 - TOUCHING) / 0.3 + 2.0 * 0.5)


def test_a_blocked_goal_centre_moves_the_aim_and_the_cost_counts_the_blocker():
    own = [list(p) for p in PARKED_OWN]
    own[1] = (0.5, 0.0)
    opp = [list(p) for p in PARKED_OPP]
    opp[0] = (1.1, 0.0)  # a goalie square on the line to the goal centre
    engine = CostEngine(FIELD, MarketConfig())
    costs = engine.team_costs(view(own, opp, (0.6, 0.0)))
    assert costs.aim[1][1] != 0.0  # it aims past the goalie
    free = engine.team_costs(view(own, PARKED_OPP, (0.6, 0.0)))
    assert costs.clear_goal[1] > 0.0 and costs.c_es[1] > free.c_es[1]


def test_bidder_cost_hand_worked():
    own = [list(p) for p in PARKED_OWN]
    own[1], own[2] = (0.0, 0.0), (0.0, -0.5)
    cfg = MarketConfig(mu_1=1.0, mu_2=1.0, mu_3=4.0, mu_4=2.0, pass_lead=0.0)
    engine = CostEngine(FIELD, cfg)
    v = view(own, PARKED_OPP, (0.08, 0.0))
    bid = engine.bidder_costs(v, 1, [2])[0]
    # pass 0.5 m from the ball: 0.08 - 0 in x, -0.5 in y; the auctioneer turns 90 degrees
    target = np.array([0.0, -0.5])
    dist = np.hypot(*(target - v.ball))
    # the receiver's own score cost with the ball at its feet (the reception point is itself)
    at_feet = view(own, PARKED_OPP, target)
    receiver_es = engine.team_costs(at_feet).c_es[2]
    assert bid == pytest.approx(dist / 0.3 + 0.25 + receiver_es)
    far = engine.bidder_costs(view(own, PARKED_OPP, (1.3, 0.5)), 1, [2])
    assert far[0] == math.inf  # out of pass range


def test_role_assignment_hand_worked_and_tie_breaks():
    playing = np.ones(5, bool)
    roles = assign_roles([0, 3, 1, 2, 4], [0, 1, 5, 0.5, 2], playing)
    assert roles == [Role.GOALIE, Role.SECOND, Role.ATTACKER, Role.DEFENDER, Role.THIRD]
    # all equal: the lower number wins every tie
    assert assign_roles([1] * 5, [1] * 5, playing) == [
        Role.GOALIE,
        Role.ATTACKER,
        Role.DEFENDER,
        Role.SECOND,
        Role.THIRD,
    ]
    # nothing heard yet: still a permutation
    assert assign_roles([math.inf] * 5, [math.inf] * 5, playing)[1:] == [
        Role.ATTACKER,
        Role.DEFENDER,
        Role.SECOND,
        Role.THIRD,
    ]
    # the winner of a pass is the attacker whatever its cost
    assert assign_roles([0, 3, 1, 2, 4], [0, 1, 5, 0.5, 2], playing, winner=4)[4] == Role.ATTACKER


def test_role_assignment_is_a_permutation_for_random_costs_and_players():
    rng = np.random.default_rng(1)
    for _ in range(300):
        playing = rng.random(5) < 0.8
        roles = assign_roles(rng.random(5), rng.random(5), playing)
        field = [roles[k] for k in range(1, 5) if playing[k]]
        order = [Role.ATTACKER, Role.DEFENDER, Role.SECOND, Role.THIRD][: len(field)]
        assert sorted(field) == sorted(order)  # each role once, filled in priority order
        assert all(roles[k] == Role.OUT for k in range(5) if not playing[k])
        assert roles[0] == (Role.GOALIE if playing[0] else Role.OUT)


def test_role_inertia_keeps_a_role_against_a_slightly_cheaper_rival():
    playing = np.ones(5, bool)
    previous = [Role.GOALIE, Role.SECOND, Role.ATTACKER, Role.DEFENDER, Role.THIRD]
    c_es = [0, 1.0, 1.2, 3, 4]
    assert assign_roles(c_es, [9, 9, 9, 0, 9], playing)[1] == Role.ATTACKER
    assert assign_roles(c_es, [9, 9, 9, 0, 9], playing, previous=previous, inertia=0.5)[2] == Role.ATTACKER


def test_auction_rule():
    assert auction(5.0, [2, 3], [6.0, 7.0]) is None  # every bid dearer: shoot
    assert auction(5.0, [2, 3], [4.0, 3.0]) == 3  # the lowest bid wins
    assert auction(5.0, [2, 3], [5.0, 5.0]) is None  # a tie with the auctioneer shoots
    assert auction(5.0, [3, 2], [4.0, 4.0]) == 2  # a tie between bidders: the lower number


def wall_scene(blocked: bool) -> TeamView:
    """Player 1 touching the ball from behind 0.87 m from goal, facing player 2, who waits up the
    left with its back to the ball; opponents either stand in player 1's shooting lanes or are
    parked."""
    own = [(-1.3, 0.0), (0.5 - TOUCHING, -0.25), (0.8, 0.4), (-0.6, 0.7), (-0.3, -0.7)]
    opp = [(1.3, 0.7), (0.75, -0.25), (0.85, -0.1), (0.95, -0.35), (0.2, -0.7)] if blocked else PARKED_OPP
    to_receiver = math.atan2(0.4 + 0.25, 0.8 - 0.5)
    return view(own, opp, (0.5, -0.25), heading=[0, to_receiver, 0, 0, 0])


# turning at full weight and 3.5 s for each robot in a lane: player 1's blocked shot (0.7 of a
# robot in its clearest lane) then costs more than the pass to player 2 (2.7 s) and less than
# player 2's own run to the ball (3.2 s), with 0.2 s or more to spare either way
BLOCKING = MarketConfig(mu_2=1.0, mu_3=3.5)


def test_the_auction_passes_when_a_teammate_has_the_clearer_shot_and_shoots_otherwise():
    blocked = Market(FIELD, BLOCKING)
    decision = blocked.decide(wall_scene(blocked=True))
    assert decision.auctioneer == 1
    assert decision.receiver == 2
    # the meaning of the scene, with its margins: 2's bid beats the shot, but 2 is not at the ball
    assert decision.c_bidders[2] + 0.1 < decision.c_auctioneer < decision.costs.c_es[2] - 0.1
    assert decision.aims[1] == pytest.approx(blocked.costs.reception_point(wall_scene(True), 2))
    free = Market(FIELD, BLOCKING).decide(wall_scene(blocked=False))
    assert free.auctioneer == 1 and free.receiver is None
    assert all(c > free.c_auctioneer for c in free.c_bidders.values())


def test_a_pass_kick_makes_the_receiver_the_next_winner():
    from soccer_env.sensing import team_view

    m = Market(FIELD, BLOCKING)
    scene = wall_scene(blocked=True)
    decision = m.decide(scene)
    assert decision.receiver == 2
    # player 1 turned towards the reception point, the ball on its kick spot: the field says it can kick
    to_receiver = math.atan2(*(decision.aims[1] - scene.ball)[::-1])
    field = make_field(FIELD)
    field.reset(np.random.default_rng(0))
    for k in range(5):
        field.place_robot(k, scene.own_pos[k], to_receiver if k == 1 else 0.0)
        field.place_robot(5 + k, scene.opp_pos[k], math.pi)  # the west team's frame is the field's
    field.place_robot(
        1, scene.ball - TOUCHING * np.array([math.cos(to_receiver), math.sin(to_receiver)]), to_receiver
    )
    field.place_ball(scene.ball)
    kicker = team_view(field, 0)
    assert kicker.can_kick.tolist() == [False, True, False, False, False]
    motors = m.act(kicker, decision, decision.roles)
    assert motors[1, 2] >= 0.5  # the pass kick goes off
    assert 1 in m.awards_out and m.awards_out[1].receiver == 2
    # back in the auction's scene, where player 1 has the lowest C_ES, everyone heard the award:
    # 2 is the winner and the attacker
    assert Market(FIELD, BLOCKING).decide(scene).roles[2] != Role.ATTACKER
    assert m.decide(scene).roles[2] == Role.ATTACKER


def test_radio_latency_and_whole_broadcast_loss():
    radio = Radio(3, CommConfig(latency=2))
    radio.reset(np.random.default_rng(0))
    radio.exchange(0, [Message(1, 0, 1.0, 2.0)])
    radio.exchange(1, [])
    assert radio.mailboxes[0].c_es[1] == math.inf  # not yet
    radio.exchange(2, [])
    assert all(box.c_es[1] == 1.0 for box in radio.mailboxes)  # everyone, the sender too
    lossy = Radio(3, CommConfig(loss=0.5))
    lossy.reset(np.random.default_rng(0))
    heard = 0
    for step in range(200):
        lossy.exchange(step, [Message(1, step, float(step), 0.0)])
        boxes = {float(b.c_es[1]) for b in lossy.mailboxes}
        assert len(boxes) == 1  # a broadcast reaches all or none: mailboxes never differ
        heard += boxes == {float(step)}
    assert 60 < heard < 140


@pytest.mark.parametrize(
    "comm, remove", [(CommConfig(), False), (CommConfig(loss=0.5, latency=3), False), (CommConfig(), True)]
)
def test_loss_latency_and_a_disabled_robot_never_leave_a_role_unfilled(comm, remove):
    from soccer_env import make_field
    from soccer_env.sensing import team_view
    from soccer_env.teams import make_team

    team = market.MarketTeam(MarketConfig(comm=comm))
    rng = np.random.default_rng(3)
    field = make_field(FIELD)
    field.reset(rng.spawn(1)[0])
    team.reset(FIELD, rng.spawn(1)[0])
    opponent = make_team("chaser")
    opponent.reset(FIELD, rng.spawn(1)[0])
    for step in range(900):
        if step == 300:
            field.disable(2, remove)
        if step == 600:
            field.disable(0, remove)  # even the goalie
        home = team_view(field, 0)
        motors = team.act(home)
        d = team.market.last
        playing = [k for k in range(1, 5) if home.active[k]]
        taken = sorted(d.roles[k] for k in playing)
        assert taken == sorted([Role.ATTACKER, Role.DEFENDER, Role.SECOND, Role.THIRD][: len(playing)])
        assert all(d.roles[k] == Role.OUT and motors[k, 1] == 0 for k in range(5) if not home.active[k])
        assert all(d.beliefs[k] == d.roles for k in range(5) if home.active[k])  # no leader needed
        field.step_teams(motors, opponent.act(team_view(field, 1)))


def test_market_team_is_registered_and_changes_plan_with_its_weights():
    from soccer_env import list_teams, make_team, play_match

    assert "market" in list_teams()
    assert isinstance(make_team("market"), market.MarketTeam)
    assert make_team("market", mu_7=0.0).market_config.mu_7 == 0.0
    a = play_match("market", "chaser", seed=0, max_cycles=600)
    b = play_match("market", "chaser", seed=0, max_cycles=600)
    assert a.score == b.score and a.kicks == b.kicks  # deterministic
    plan = play_match("market", "chaser", seed=0, max_cycles=600, home_kwargs={"mu_1": 0.0, "mu_3": 20.0})
    assert (plan.score, plan.kicks) != (a.score, a.kicks)


def test_the_plays_are_configured_through_market_config():
    from soccer_env import make_team

    from market import PlaysConfig

    wide = MarketConfig(plays=PlaysConfig(second="restart", third="midfield", hold_y=0.6))
    assert Market(FIELD, wide).plays.plays_config.hold_y == 0.6
    roles = [Role.GOALIE, Role.ATTACKER, Role.DEFENDER, Role.SECOND, Role.THIRD]
    scene = view(PARKED_OWN[:4] + [(0.4, 0.0)], PARKED_OPP, (0.5, 0.6))
    third = Market(FIELD, wide).plays.motors(scene, roles, np.zeros((5, 2)), None)[4]
    assert abs(third[0] * math.pi - math.atan2(-0.6, -0.274 - 0.4)) < math.radians(10)
    assert make_team("market", plays=PlaysConfig(near=0.2)).market_config.plays.near == 0.2  # the CLI's way
    with pytest.raises(
        ValueError, match=r"PlaysConfig\.mates: expected a finite number >= 0 and <= 1, got -1"
    ):
        PlaysConfig(mates=-1)
    with pytest.raises(ValueError, match=r"MarketConfig\.plays: expected a PlaysConfig, got \{"):
        MarketConfig(plays={"near": 0.2})


def test_the_market_shows_its_roles_and_the_lane_of_the_pass_it_auctioned():
    from market.team import annotations

    m = Market(FIELD, BLOCKING)
    scene = wall_scene(blocked=True)
    shown = annotations(m.decide(scene), scene.ball)
    assert shown["labels"] == {0: "GK", 1: "ATT>2", 2: "SEC", 3: "THD", 4: "DEF"}  # 1 passes to 2
    assert shown["lines"] == [
        (tuple(scene.ball), tuple(m.last.aims[1]))
    ]  # from the ball to 2's reception point
    free = Market(FIELD, BLOCKING)
    shot = annotations(free.decide(wall_scene(blocked=False)), scene.ball)
    assert shot["lines"] == [] and "ATT" in shot["labels"].values()


def test_a_frame_draws_the_labels_and_lines_a_team_gives():
    import soccer_env

    env = soccer_env.parallel_env(opponent="idle", render_mode="rgb_array", max_cycles=5)
    env.reset(seed=0)
    plain = env.render()
    env.annotate(labels={1: "ATT"}, lines=[((0.0, 0.0), (0.5, 0.3))])
    marked = env.render()
    note = np.array([255, 235, 120])
    assert not (plain == note).all(axis=2).any() and (marked == note).all(axis=2).sum() > 50
    env.close()
