"""RIYTeam, the paper's moderate opponent, re-created (docs/teams.md).

No source survives; the paper says it allots tasks by "a simple bidding mechanism ... based on the
distance to ball" and moves by "a potential-field based method, tuned by a genetic algorithm".
Every step each field player bids its distance to the ball: the lowest bid attacks (gets behind the
ball, pushes it and kicks at the goal), the next supports beside the ball, the next defends between
the ball and the own goal, the last supports on the ball's other side; player 0 keeps goal. Every
move is one weighted potential field: attraction to the task's target, repulsion from teammates,
opponents and walls. The weights are ``RIYWeights``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from configs import check, real, setting
from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.skills import (
    angle,
    attraction,
    commands,
    curl_behind,
    direction,
    goalie_spot,
    inside,
    inverse_square,
    off_angle,
    points,
    wall_forces,
)

GAIN = real(ge=0, le=1.0)
DISTANCE = real(ge=0, le=3.0)
ANGLE = real(ge=0, le=math.pi)


@dataclass(frozen=True)
class RIYWeights:
    """The potential field's weights and the task geometry. The defaults are the GA's (the paper's
    RIYTeam is GA-tuned): ``marketsoccer tune --team riy`` against kechze, schema and dteam,
    rounded to 4 digits (docs/tuning.md gives the run, the fitness curve and the held-out games);
    ``HAND_SET`` keeps the weights set by hand before it. ``tune`` marks what the tuner searches,
    within its bounds."""

    target: float = setting(
        1.394,
        "Attraction to the task's target, at full strength beyond ``arrive`` (hand-set: 1).",
        real(ge=0, le=10),
        tune=(0.5, 2.0),
    )
    arrive: float = setting(
        0.1663,
        "Within this of its target the attraction fades linearly, so a player settles there, m.",
        DISTANCE,
        tune=(0.02, 0.4),
    )
    mates: float = setting(
        0.004481,
        """Repulsion gain / d^2 from each teammate (d from my centre to its rim): 1.2 times the
        full attraction at contact (d = R), so a player never keeps driving into a robot it touches
        (SoccerBots robots do not slide: such a move is cancelled every step).""",
        GAIN,
        tune=(1e-4, 0.05, "log"),
    )
    opponents: float = setting(
        0.0006076,
        "The same from each opponent: about a seventh of the teammates', so players drive in among them.",
        GAIN,
        tune=(1e-4, 0.05, "log"),
    )
    walls: float = setting(
        3.700e-05,
        "Repulsion gain / r^2 from each wall: 0.015 at 5 cm from it (hand-set: 0.0005, 0.2 at 5 cm).",
        GAIN,
        tune=(1e-5, 0.01, "log"),
    )
    attack_offset: float = setting(
        0.04681,
        "The attacker's target behind the ball (about a robot radius: driving through it pushes), m.",
        DISTANCE,
        tune=(0.03, 0.12),
    )
    attack_swing: float = setting(
        1.726,
        "The attacker circles the ball when more than this off straight behind it, rad.",
        ANGLE,
        tune=(0.5, 2.5),
    )
    support_side: float = setting(
        0.4283, "Supporters stand this far beside the ball ...", DISTANCE, tune=(0.1, 0.6)
    )
    support_back: float = setting(
        0.1906, "... and this far behind it, for the rebound, m.", DISTANCE, tune=(0.0, 0.4)
    )
    defend: float = setting(
        0.2539,
        "The defender's share of the way from the own goal to the ball.",
        real(ge=0, le=1),
        tune=(0.2, 0.8),
    )
    kick_cone: float = setting(
        0.6303,
        "The attacker kicks when it can and faces the goal within this, rad (36 degrees).",
        ANGLE,
        tune=(0.1, 0.8),
    )

    def __post_init__(self) -> None:
        check(self)


HAND_SET = RIYWeights(
    target=1.0,
    arrive=0.1,
    mates=0.0036,
    opponents=0.0036,
    walls=0.0005,
    attack_offset=0.06,
    attack_swing=math.pi / 2,
    support_side=0.35,
    support_back=0.15,
    defend=0.45,
    kick_cone=math.radians(20),
)
"""The weights set by hand before the tuner (docs/teams.md gives their reasons): team ``riy-hand``."""


ATTACKER, SUPPORTER, DEFENDER, SECOND_SUPPORTER = range(4)


class RIYTeam(Team):
    """RIYTeam (re-created): tasks bid on the distance to the ball, moves in a weighted potential
    field.

    The paper's moderate opponent; the module docstring and docs/teams.md say how it is built."""

    name = "riy"
    tags = ("paper",)

    gains = ("weights", RIYWeights)
    """What ``marketsoccer tune`` tunes: the keyword argument and its config (a dict works too)."""
    default = RIYWeights()

    def __init__(self, weights: RIYWeights | dict | None = None):
        self.weights = RIYWeights(**weights) if isinstance(weights, dict) else weights or self.default

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(field_config, rng)
        w, n = self.weights, field_config.n_players
        R = field_config.robot_radius
        self.goal = complex(field_config.half_length, 0.0)
        self.own_goal = -self.goal
        self.around = 2 * R
        not_self = ~np.eye(n, dtype=bool)
        self.mate_gains = w.mates * not_self
        self.opp_gains = np.full((n, n), w.opponents)

    def act(self, view: TeamView) -> np.ndarray:
        c, w = self.field_config, self.weights
        pos = points(view.own_pos)
        opp = points(view.opp_pos)
        ball = complex(view.ball[0], view.ball[1])
        players = pos.tolist()
        bids = sorted(range(1, len(players)), key=lambda i: abs(ball - players[i]))
        task = {player: rank for rank, player in enumerate(bids)}

        side = -1j if ball.imag > 0 else 1j  # the supporter takes the roomier side
        back = ball - w.support_back
        push = (
            inverse_square(pos, pos, self.mate_gains, c.robot_radius)
            + inverse_square(pos, opp, self.opp_gains, c.robot_radius)
            + wall_forces(pos, c.half_length, c.half_width, w.walls)
        ).tolist()
        headings, speeds, kicks = [], [], []
        for i, p in enumerate(players):
            role = task.get(i)
            if role is None:  # player 0 keeps goal
                target = goalie_spot(ball, c.half_length, c.goal_half_width, c.robot_radius)
            elif role == ATTACKER:
                target = curl_behind(p, ball, self.goal, w.attack_offset, self.around, w.attack_swing)
            elif role == DEFENDER:
                target = self.own_goal + w.defend * (ball - self.own_goal)
            else:
                spot = back + (side if role == SUPPORTER else -side) * w.support_side
                target = inside(spot, c.half_length, c.half_width, c.robot_radius)
            arrive = c.ball_radius if role == ATTACKER else w.arrive  # the attacker pushes through
            force = w.target * attraction(p, target, 0.0, arrive) + push[i]
            kick = (
                role == ATTACKER
                and view.can_kick[i]
                and off_angle(direction(view.own_heading[i]), self.goal - p) < w.kick_cone
            )
            headings.append(view.own_heading[i] if kick else angle(force))  # a kicker follows the ball's line
            speeds.append(min(abs(force), 1.0))
            kicks.append(kick)
        return commands(headings, speeds, kicks)


class HandSetRIYTeam(RIYTeam):
    """RIYTeam with the weights set by hand before the GA tuned them (``HAND_SET``).

    Kept to show what the tuning changed (docs/tuning.md) and to replay games recorded before it."""

    name = "riy-hand"
    tags = ()
    default = HAND_SET
    gains = None  # a fixed reference: the tuner starts from a class's defaults, which are riy's
