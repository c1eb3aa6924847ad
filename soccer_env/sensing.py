"""What a SoccerBots robot senses, from its own team's point of view.

A team's *own frame* puts its own goal at -x and the goal it attacks at +x. The west team's frame is
the absolute frame; the east team's is its mirror image (x -> -x), so the kick-off spots, and any
strategy, read the same from either end. Headings map as theta -> pi - theta.

``TeamView`` is what a scripted team gets each step. ``perception`` computes the paper's 24
perceptual variables for every player of a team at once; the market wrapper reuses it.

Perceptual layout (index: variable), r in metres, theta in radians in [-pi, pi), measured from the
team's +x axis (the line towards the opponents' goal, the paper's "normal line"):

| index | object |
| --- | --- |
| 0, 1 | ball (r, theta) |
| 2, 3 | opponents' goal centre |
| 4, 5 | own goal centre |
| 6..13 | the 4 teammates in player-number order, skipping oneself; r to the nearest point of the rim |
| 14..23 | the 5 opponents in player-number order; r to the nearest point of the rim |
"""

from __future__ import annotations

from dataclasses import dataclass
from dataclasses import field as dataclass_field
from typing import NamedTuple

import numpy as np

from soccer_env import kernels
from soccer_env.config import FieldConfig
from soccer_env.field import SIDE_SIGN, Field
from soccer_env.geometry import wrap

N_PERCEPTUAL = 24
PERCEPTUAL_NAMES = tuple(
    f"{obj}_{q}"
    for obj in ["ball", "opp_goal", "own_goal"]
    + [f"mate{k}" for k in range(1, 5)]
    + [f"opp{k}" for k in range(5)]
    for q in ("r", "theta")
)


class Sight(NamedTuple):
    """A view's arrays, as kernels take them: one record, so no two can be swapped."""

    own_pos: np.ndarray
    own_heading: np.ndarray
    opp_pos: np.ndarray
    ball: np.ndarray
    can_kick: np.ndarray
    active: np.ndarray


@dataclass
class TeamView:
    """One team's sensing for one step, in its own frame. Arrays are indexed by player number."""

    field_config: FieldConfig
    own_pos: np.ndarray
    """(n, 2) own players' positions."""
    own_heading: np.ndarray
    """(n,) own players' headings."""
    own_speed: np.ndarray
    """(n,) own players' speeds, m/s."""
    opp_pos: np.ndarray
    """(n, 2) opponents' positions."""
    ball: np.ndarray
    """(2,) the ball's position."""
    can_kick: np.ndarray
    """(n,) bool: each own player can kick now."""
    active: np.ndarray
    """(n,) bool: own players still playing (a disabled robot stands as an obstacle)."""
    time: float
    """Seconds since the start of the game."""
    score: tuple[int, int]
    """(own, opponents')."""
    just_scored: bool
    """A goal was scored in the previous step (the robots are back on their kick-off spots)."""
    side: int = 0
    """The end the team plays: 0 west (its frame is the absolute one), 1 east (mirrored). A few
    classic teams' rules depend on it in ways the mirror cannot hide (docs/teams.md)."""
    statics: dict = dataclass_field(default_factory=dict)
    """The game's shared memory, one dict per game (the field's), for what the original's robots
    share through Java static fields: every team in the game sees the same dict (DTeam's SIDE)."""

    @property
    def sight(self) -> Sight:
        return Sight(self.own_pos, self.own_heading, self.opp_pos, self.ball, self.can_kick, self.active)


def to_own_frame(points: np.ndarray, side: int) -> np.ndarray:
    """Absolute points (..., 2) into the own frame of ``side`` (its own inverse too)."""
    return points * np.array([SIDE_SIGN[side], 1.0])


def heading_to_own_frame(theta: np.ndarray, side: int) -> np.ndarray:
    """Absolute headings into ``side``'s own frame (its own inverse too)."""
    return theta.copy() if side == 0 else wrap(np.pi - theta)


def team_view(field: Field, side: int, just_scored: bool = False) -> TeamView:
    n = field.n
    own, opp = slice(side * n, (side + 1) * n), slice((1 - side) * n, (2 - side) * n)
    return TeamView(
        field_config=field.config,
        own_pos=to_own_frame(field.robot_pos[own], side),
        own_heading=heading_to_own_frame(field.heading[own], side),
        own_speed=field.speed[own].copy(),
        opp_pos=to_own_frame(field.robot_pos[opp], side),
        ball=to_own_frame(field.ball_pos, side),
        can_kick=field.kickable[own],
        active=field.active[own].copy(),
        time=field.cycle * field.config.dt,
        score=(int(field.score[side]), int(field.score[1 - side])),
        just_scored=just_scored,
        side=side,
        statics=field.statics,
    )


def perception(view: TeamView) -> np.ndarray:
    """(n, 24) the paper's perceptual variables for every player of the team (layout above)."""
    c = view.field_config
    n, m = len(view.own_pos), len(view.opp_pos)
    out = np.empty((n, 2 * (3 + n - 1 + m)))
    kernels.perceive(view.own_pos, view.opp_pos, view.ball, c.half_length, c.robot_radius, out)
    return out
