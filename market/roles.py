"""Roles and the paper's role assignment (its Figure 2), and the auction.

Assignment, from one robot's mailbox (every robot runs it for itself):
1. player 0 keeps goal;
2. of the other players still playing, the winner of a pass in the air, else the one with the
   lowest C_ES, is the primary attacker (the auctioneer);
3. of the rest, the lowest C_defender is the defender;
4. the rest in increasing C_ES: the first is the secondary attacker, every later one a third
   attacker (with five players there is exactly one of each).
With fewer players the roles are filled in that order. Ties go to the lower player number, and an
unknown cost (nothing heard yet) is +inf, so the assignment is always a permutation.

Role inertia (ours, ``MarketConfig.role_inertia``): a robot's cost for the role it held in the
robot's previous assignment is lowered by that many seconds, so two robots with nearly equal costs
do not swap roles every step and each walks half-way to both spots.

The auction: the auctioneer shoots unless some bidder's C_bidder(i) is lower than C_auctioneer;
then it passes to the lowest bidder (ties to the lower number). A tie with C_auctioneer shoots.
"""

from __future__ import annotations

from enum import IntEnum


class Role(IntEnum):
    """The four roles a field player can be given (the learner's actions are 0..3), the goalie,
    and OUT for a disabled robot."""

    ATTACKER = 0
    SECOND = 1
    THIRD = 2
    DEFENDER = 3
    GOALIE = 4
    OUT = 5


N_ACTIONS = 4


def as_action(role: int) -> int | None:
    """A field player's role as a MarketCoordinator action; None for GOALIE and OUT, never actions."""
    return int(role) if role < N_ACTIONS else None


ATTACKER, SECOND, THIRD, DEFENDER, GOALIE, OUT = Role  # plain names: read faster than Role.X


def assign_roles(
    c_es,
    c_defender,
    playing,
    winner: int | None = None,
    previous: list[Role] | None = None,
    inertia: float = 0.0,
) -> list[Role]:
    """The role of every player (by number) under the rules above; ``previous`` is the last
    assignment, whose holders get ``inertia`` seconds off the cost of keeping their role."""
    n = len(playing)
    c_attack, c_support = c_es, c_es
    if previous is not None and inertia:
        c_attack, c_support, c_defender = list(c_es), list(c_es), list(c_defender)
        for k, r in enumerate(previous):
            if r == ATTACKER:
                c_attack[k] -= inertia
            elif r == SECOND:
                c_support[k] -= inertia
            elif r == DEFENDER:
                c_defender[k] -= inertia
    roles = [OUT] * n
    if playing[0]:
        roles[0] = GOALIE
    field = [k for k in range(1, n) if playing[k]]
    if not field:
        return roles
    attacker = winner if winner in field else lowest(c_attack, field)
    roles[attacker] = ATTACKER
    rest = [k for k in field if k != attacker]
    if rest:
        defender = lowest(c_defender, rest)
        roles[defender] = DEFENDER
        rest = sorted((k for k in rest if k != defender), key=lambda k: (c_support[k], k))
        for rank, k in enumerate(rest):
            roles[k] = SECOND if rank == 0 else THIRD
    return roles


def lowest(costs, players: list[int]):
    """The player of ``players`` (in increasing order) with the lowest cost, ties to the lower
    number: ``min(players, key=lambda k: (costs[k], k))`` without building the keys."""
    best = players[0]
    for k in players:
        if costs[k] < costs[best]:
            best = k
    return best


def auction(c_auctioneer: float, bidders, c_bidders) -> int | None:
    """The bidder the auctioneer passes to, or None to shoot."""
    best = None
    for k, c in zip(bidders, c_bidders):
        if c < c_auctioneer and (best is None or c < best[1] or (c == best[1] and k < best[0])):
            best = (int(k), c)
    return None if best is None else best[0]


__all__ = ["N_ACTIONS", "Role", "as_action", "assign_roles", "auction"]
