"""The market for one team: costs, broadcasts, each robot's own role decision, and the auction.

One step (``Market.decide``, then ``Market.act``):
1. every playing robot computes its own C_ES and C_defender from its own sensing (one vectorised
   call for the team: SoccerBots robots all sense the same world, so each robot's row is what it
   would compute alone) and broadcasts them, with its pass in the air if it made one;
2. the radio delivers what is due (``comm.Radio``);
3. every playing robot runs the assignment (``roles.assign_roles``) on its own mailbox and takes
   its own role; no robot tells another what to do;
4. the robot that made itself primary attacker is the auctioneer: it prices each field teammate's
   bid C_bidder(i) from its own sensing (costs.py), and shoots or passes;
5. ``act`` turns roles into motor commands (``plays.Plays``); when the auctioneer's pass kick goes
   off, its next broadcasts carry the award, and the receiver becomes the next winner.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView

from market.comm import Award, Radio
from market.config import MarketConfig
from market.costs import CostEngine, TeamCosts
from market.plays import Plays
from market.roles import Role, assign_roles, auction


def roll_time(distance: float, speed: float, friction: float) -> float:
    """Seconds a ball kicked at ``speed`` takes to roll ``distance`` under linear deceleration
    ``friction``; inf if it stops short."""
    disc = speed * speed - 2.0 * friction * distance
    return math.inf if disc < 0.0 else (speed - math.sqrt(disc)) / friction


PASS_SLACK = 1.0
"""A pass award outlives the ball's rolling time to the receiver by this, s."""
REACH = 0.03
"""A receiver within this of touching the ball has it: the pass is over, m."""


@dataclass
class Decision:
    """What the market decided this step."""

    roles: list[Role]
    """The role each robot took for itself, by player number."""
    beliefs: list[list[Role] | None]
    """The whole assignment as each playing robot computed it (None for a disabled robot)."""
    costs: TeamCosts
    """This step's costs, each robot's computed from its own sensing."""
    auctioneer: int | None
    receiver: int | None
    """The auctioneer's chosen receiver, or None when it shoots (or there is no auctioneer)."""
    c_auctioneer: float
    c_bidders: dict[int, float]
    aims: np.ndarray
    """(n, 2) where each player would send the ball: its clearest aim point, or for the
    auctioneer that passes, the receiver's reception point."""


class Market:
    """The market-driven decision engine of one team (shared by MarketTeam and MarketCoordinator)."""

    def __init__(self, field_config: FieldConfig, market_config: MarketConfig | None = None):
        self.field_config = field_config
        self.market_config = market_config or MarketConfig()
        self.costs = CostEngine(field_config, self.market_config)
        self.plays = Plays(field_config, self.market_config.plays)
        self.radio = Radio(field_config.n_players, self.market_config.comm)
        self.at_ball = field_config.touching + REACH
        """A receiver this close to the ball (centre to centre) has it, m."""
        self.reset(np.random.default_rng(0))

    def reset(self, rng: np.random.Generator) -> None:
        """A new game; the radio's loss draws come from ``rng``."""
        self.radio.reset(rng)
        self.step = -1
        self.awards_out: dict[int, Award] = {}
        """Each robot's own pass in the air, broadcast until it expires."""
        self.last: Decision | None = None
        self.last_ball = np.zeros(2)
        """The ball where the last decision saw it (own frame)."""
        self.previous: list[list[Role] | None] = [None] * self.field_config.n_players
        """Each robot's assignment of the previous step, for role inertia."""

    def decide(self, view: TeamView) -> Decision:
        """Costs, broadcasts, roles and the auction for this step's ``view`` (own frame)."""
        self.step += 1
        step, n = self.step, len(view.own_pos)
        if view.just_scored:
            self.awards_out.clear()
        costs = self.costs.team_costs(view)
        playing = view.active.tolist()  # read five times a robot: a list is faster than an array
        c_es, c_def, awards_out = costs.c_es.tolist(), costs.c_defender.tolist(), self.awards_out
        for k in [k for k, award in awards_out.items() if playing[k] and step >= award.expires]:
            del awards_out[k]  # a playing robot stops broadcasting its pass when it expires
        self.radio.broadcast(step, playing, c_es, c_def, awards_out)

        roles: list[Role] = [Role.OUT] * n
        beliefs: list[list[Role] | None] = [None] * n
        reached = None  # who is at the ball: only a live pass award asks
        solved = []  # robots whose mailboxes agree reach the same assignment
        boxes = self.radio.mailboxes
        for k in range(n):
            if playing[k]:
                box, winner = boxes[k], None
                if box.awards:
                    if reached is None:
                        gap = view.own_pos - view.ball
                        reached = np.hypot(gap[:, 0], gap[:, 1]) < self.at_ball
                    winner = box.winner(step, playing, reached)
                previous = self.previous[k]
                for c_es_k, c_def_k, winner_k, previous_k, known in solved:
                    if (
                        winner_k == winner
                        and previous_k == previous
                        and c_es_k == box.c_es
                        and c_def_k == box.c_defender
                    ):
                        assignment = known
                        break
                else:
                    assignment = assign_roles(
                        box.c_es, box.c_defender, playing, winner, previous, self.market_config.role_inertia
                    )
                    solved.append((box.c_es, box.c_defender, winner, previous, assignment))
                beliefs[k] = assignment
                roles[k] = assignment[k]

        aims = costs.aim.copy()
        auctioneer = receiver = None
        c_auctioneer, c_bidders = math.inf, {}
        if Role.ATTACKER in roles:
            auctioneer = roles.index(Role.ATTACKER)
            bidders = [k for k in range(1, n) if playing[k] and k != auctioneer]
            c_auctioneer = c_es[auctioneer]
            if bidders:
                every = self.costs.bids(view, auctioneer).tolist()
                bids = [every[k] for k in bidders]
                c_bidders = dict(zip(bidders, bids))
                receiver = auction(c_auctioneer, bidders, bids)
            if receiver is not None:
                aims[auctioneer] = self.costs.reception_point(view, receiver)
        self.previous = beliefs
        self.last_ball = view.ball
        self.last = Decision(roles, beliefs, costs, auctioneer, receiver, c_auctioneer, c_bidders, aims)
        return self.last

    def act(self, view: TeamView, decision: Decision, roles: list[Role]) -> np.ndarray:
        """(n, 3) motor commands for ``roles`` (the decision's, or a learner's for the passive
        players); records the auctioneer's pass when its kick goes off."""
        a, receiver = decision.auctioneer, decision.receiver
        passing = a if receiver is not None and roles[a] == Role.ATTACKER else None
        motors = self.plays.motors(view, roles, decision.aims, passing)
        if passing is not None and motors[a, 2] >= 0.5:
            distance = float(np.hypot(*(decision.aims[a] - view.ball)))
            flight = roll_time(distance, self.field_config.kick_speed, self.field_config.ball_friction)
            expires = self.step + math.ceil((flight + PASS_SLACK) / self.field_config.dt)
            self.awards_out[a] = Award(a, receiver, self.step, expires)
        return motors


__all__ = ["Decision", "Market"]
