"""GoToBall, TeamBots' simplest soccer team, ported from its source (docs/teams.md, GoToBall).

Every player, every step, heads straight at the ball's centre at full speed and kicks whenever it
can, whichever way it faces. There are no roles, no memory and no randomness; the rule is the same
at both ends, so it runs in the own frame. The decision is one numba kernel.
"""

from __future__ import annotations

import numpy as np

from soccer_env.jit import njit
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.skills import angle, motor_row, to_points


@njit
def decide(own_pos, ball_xy, out):
    """Every player's motor command into out (n, 3): at the ball, full speed, kick if it can."""
    own = to_points(own_pos, 1.0)
    ball = complex(ball_xy[0], ball_xy[1])
    for i in range(own.shape[0]):
        motor_row(out, i, angle(ball - own[i]), 1.0, True)


class GoToBall(Team):
    """GoToBall: everyone at the ball at full speed, kicking whenever it can."""

    name = "gotoball"
    tags = ("classic",)

    def act(self, view: TeamView) -> np.ndarray:
        out = np.empty((len(view.own_pos), 3), dtype=np.float32)
        decide(view.own_pos, view.ball, out)
        return out
