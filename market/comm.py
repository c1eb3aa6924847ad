"""Communication: every robot broadcasts its own costs each step and keeps what it hears.

The channel model (``CommConfig``): a broadcast is a slot on one shared radio channel. It is lost
with probability ``loss`` for every teammate at once (a missed slot, which the sender knows of),
and delivered ``latency`` steps after it was sent. A robot files its own broadcast in its own
mailbox when its teammates receive it, so that every mailbox holds the same step's values for the
same robots: the robots then compute the same assignment without a leader, whatever the loss and
latency. (Loss per receiver would let mailboxes differ and roles collide; docs/market.md.)
A lost broadcast leaves the last delivered one in place: the market works on stale costs.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from market.config import CommConfig


@dataclass(frozen=True)
class Award:
    """The auctioneer's pass: ``receiver`` is the winner of the ball until step ``expires``."""

    passer: int
    receiver: int
    kicked: int
    """Step of the pass kick: it identifies the award."""
    expires: int


@dataclass(frozen=True)
class Message:
    """One robot's broadcast of one step."""

    sender: int
    stamp: int
    """Step whose sensing the costs come from."""
    c_es: float
    c_defender: float
    award: Award | None = None
    """The sender's pass still in the air, if any."""


class Mailbox:
    """What one robot knows of its team's costs: the last delivered message of each robot."""

    def __init__(self, n: int):
        # plain lists: five numbers are read and written faster without numpy
        self.c_es = [math.inf] * n
        self.c_defender = [math.inf] * n
        self.stamp = [-1] * n
        self.awards: dict[int, Award] = {}
        """Live pass awards by passer."""
        self.consumed = -1
        """Kick step of the last award whose receiver reached the ball (later copies are ignored)."""

    def file(self, messages: list[Message]) -> None:
        """Keep a delivered batch of broadcasts."""
        c_es, c_defender, stamp = self.c_es, self.c_defender, self.stamp
        for message in messages:
            k = message.sender
            c_es[k], c_defender[k], stamp[k] = message.c_es, message.c_defender, message.stamp
            if message.award is not None and message.award.kicked > self.consumed:
                self.awards[k] = message.award

    def winner(self, step: int, playing: np.ndarray, reached: np.ndarray) -> int | None:
        """The receiver of the latest live pass, or None. ``reached[i]``: i is at the ball now,
        which ends a pass to i."""
        best = None
        for passer, award in list(self.awards.items()):
            if step >= award.expires or not playing[award.receiver]:
                del self.awards[passer]
            elif reached[award.receiver]:
                self.consumed = max(self.consumed, award.kicked)
                del self.awards[passer]
            elif best is None or award.kicked > best.kicked:
                best = award
        return None if best is None else best.receiver


class Radio:
    """The team's shared channel, with loss and latency drawn from the team's generator."""

    def __init__(self, n: int, comm: CommConfig):
        self.n, self.comm = n, comm
        self.reset(np.random.default_rng(0))

    def reset(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self.in_flight: deque[tuple[int, list[Message]]] = deque()
        self.mailboxes = [Mailbox(self.n) for _ in range(self.n)]

    def broadcast(
        self,
        step: int,
        playing: list[bool],
        c_es: list[float],
        c_defender: list[float],
        awards: dict[int, Award],
    ) -> None:
        """Every playing robot's broadcast of this step: its costs, and its pass in the air from
        ``awards`` (by passer). When all play on a perfect, instant radio (the paper's), they are
        copied straight into every mailbox, as ``exchange`` would file them, without messages."""
        n = len(playing)
        if self.comm.loss > 0.0 or self.comm.latency > 0 or n != self.n or not all(playing):
            self.exchange(
                step,
                [Message(k, step, c_es[k], c_defender[k], awards.get(k)) for k in range(n) if playing[k]],
            )
            return
        stamp = [step] * n
        passes = [Message(k, step, c_es[k], c_defender[k], awards[k]) for k in sorted(awards)]
        for box in self.mailboxes:
            box.c_es[:], box.c_defender[:], box.stamp[:] = c_es, c_defender, stamp
            if passes:
                box.file(passes)  # for the awards

    def exchange(self, step: int, messages: list[Message]) -> None:
        """Send this step's broadcasts and deliver every one that is due into every mailbox."""
        if self.comm.loss > 0.0 and messages:
            kept = self.rng.random(len(messages)) >= self.comm.loss
            messages = [m for m, k in zip(messages, kept) if k]
        self.in_flight.append((step + self.comm.latency, messages))
        while self.in_flight and self.in_flight[0][0] <= step:
            delivered = self.in_flight.popleft()[1]
            for box in self.mailboxes:
                box.file(delivered)


__all__ = ["Award", "Mailbox", "Message", "Radio"]
