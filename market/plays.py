"""The plays: each role's motor behaviour, for a whole team at once, in its own frame.

The paper moves MarketTeam by "a potential field based method" tuned by a genetic algorithm (its
section 5, reference [11]), as RIYTeam: every robot that does not play the ball drives along the
sum of an attraction to its role's spot and 1/d^2 repulsions from its teammates, the opponents
and the walls (``PlaysConfig``, whose numbers ``marketsoccer tune`` searches). A robot that plays
the ball curls behind it and kicks it towards its aim. The roles, as we read the paper's section
3.1 (docs/market.md, "The roles"):

| role | where it goes | when it plays the ball |
| --- | --- | --- |
| ATTACKER | behind the ball, opposite its aim: the free direction towards the goal (the goal's centre if that is more than ``free_cone`` off), or the pass's reception point | always: it kicks when the ball lies within ``kick_cone`` of the aim |
| DEFENDER | "the best position between the ball and its own goal area": the defence point its cost prices, halfway from the own goal's centre to the ball | never |
| SECOND | "symmetrically to the position of the ball ... if it bounces back": the ball's place mirrored in the field's long axis, ``second_back`` behind it, at least ``second_wide`` off the axis | never itself: a ball that comes to it makes it the cheapest attacker, and the market gives it the role |
| THIRD | "tries to go to the ball, to help the other attackers": behind the ball, as the attacker | when it reaches it, as the attacker |
| GOALIE | ``goalie_depth`` in front of its line, following the ball's bearing from the goal's centre | within ``goalie_reach`` of its goal, as the attacker |
| OUT | nowhere: a disabled robot stands | never |

``PlaysConfig.second`` and ``.third`` also offer the plays our market used on the old field
(``"restart"``: SECOND waits behind the centre spot for the restarted ball; ``"midfield"``: THIRD
holds midfield on the ball's far side and plays it within ``help_reach``), named variants whose
results docs/market.md gives.

Each role is one function of the player, the ``Scene`` and the ``PlayParams`` record, returning
(heading, speed, kick, how far to steer round robots). They are compiled; with
``NUMBA_DISABLE_JIT=1`` the same functions run as Python, and tests/test_market_plays.py checks
the two agree on random scenes.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.geometry import angle, direction, heading_command
from soccer_env.jit import njit
from soccer_env.sensing import TeamView
from soccer_env.teams.skills import (
    attraction,
    curl_behind,
    free_direction,
    goalie_spot,
    inside,
    inverse_square,
    steer_clear,
    wall_forces,
)

from market.config import SECOND_PLAYS, THIRD_PLAYS, PlaysConfig
from market.roles import Role

ATTACKER, SECOND, THIRD, DEFENDER, GOALIE, OUT = map(int, Role)  # plain ints: numba constants
MIRROR, RESTART = range(len(SECOND_PLAYS))
BALL, MIDFIELD = range(len(THIRD_PLAYS))


class PlayParams(NamedTuple):
    """Everything the plays read, by name, built once for a field and a PlaysConfig."""

    radius: float
    cover: float
    """How close to a robot's centre a ball passing it hits it (``FieldConfig.touching``)."""
    kick_zone: float
    half_length: float
    half_width: float
    goal_half_width: float
    attract: float
    mates: float
    opponents: float
    walls: float
    arrive: float
    near: float
    behind: float
    """The spot behind the ball an attacker drives through."""
    around: float
    """The circle it curls round the ball on."""
    free_cone: float
    kick_cone: float
    goalie_depth: float
    goalie_reach: float
    second: int
    second_back: float
    second_wide: float
    restart_back: float
    stand_within: float
    third: int
    help_reach: float
    hold_x: float
    hold_y: float


def play_params(field_config: FieldConfig, plays: PlaysConfig) -> PlayParams:
    f, r = field_config, field_config.robot_radius
    return PlayParams(
        radius=r,
        cover=f.touching,
        kick_zone=f.kick_zone,
        half_length=f.half_length,
        half_width=f.half_width,
        goal_half_width=f.goal_half_width,
        attract=plays.attract,
        mates=plays.mates,
        opponents=plays.opponents,
        walls=plays.walls,
        arrive=plays.arrive,
        near=plays.near,
        behind=r / math.sqrt(2),
        around=r + 2 * f.ball_radius,
        free_cone=plays.free_cone,
        kick_cone=plays.kick_cone,
        goalie_depth=plays.goalie_depth,
        goalie_reach=plays.goalie_reach,
        second=SECOND_PLAYS.index(plays.second),
        second_back=plays.second_back,
        second_wide=plays.second_wide,
        restart_back=f.touching + plays.restart_gap,
        stand_within=plays.stand_within,
        third=THIRD_PLAYS.index(plays.third),
        help_reach=plays.help_reach,
        hold_x=plays.hold_x,
        hold_y=plays.hold_y,
    )


class Scene(NamedTuple):
    """One step's team, as the plays see it (own frame, complex points)."""

    pos: np.ndarray
    """(n,) own players."""
    robots: np.ndarray
    """(2n,) own players, then opponents."""
    heading: np.ndarray
    can_kick: np.ndarray
    ball: complex
    push: np.ndarray
    """(n,) each player's repulsion from teammates, opponents and walls."""
    free: np.ndarray
    """(n,) each player's free direction towards the opponents' goal."""


@njit
def scene(sight, P):
    own_pos, opp_pos = sight.own_pos, sight.opp_pos
    n = own_pos.shape[0]
    robots = np.empty(n + opp_pos.shape[0], np.complex128)
    for i in range(n):
        robots[i] = complex(own_pos[i, 0], own_pos[i, 1])
    for i in range(opp_pos.shape[0]):
        robots[n + i] = complex(opp_pos[i, 0], opp_pos[i, 1])
    pos = robots[:n]
    mates = np.full((n, n), P.mates)
    for i in range(n):
        mates[i, i] = 0.0
    push = (
        inverse_square(pos, pos, mates, P.radius)
        + inverse_square(pos, robots[n:], np.full((n, opp_pos.shape[0]), P.opponents), P.radius)
        + wall_forces(pos, P.half_length, P.half_width, P.walls)
    )
    goal = complex(P.half_length, 0.0)
    free = free_direction(pos, goal, robots, P.radius, P.cover, P.radius + P.kick_zone, P.near)
    ball = complex(sight.ball[0], sight.ball[1])
    return Scene(pos, robots, sight.own_heading, sight.can_kick, ball, push, free)


@njit
def play_ball(k, s, aim, P):
    """Curl behind the ball, opposite ``aim`` (an angle), and kick when the ball lies within
    ``kick_cone`` of it; a kick leaves along the robot's heading, so a kicker keeps it."""
    p, ball = s.pos[k], s.ball
    target = curl_behind(p, ball, ball + direction(aim), P.behind, P.around, math.pi / 2)
    kick = s.can_kick[k] and abs(angle((ball - p) * direction(aim).conjugate())) < P.kick_cone
    if kick:
        return s.heading[k], 1.0, True, 0.0
    return angle(target - p), 1.0, False, abs(target - p)  # steer round robots short of the ball


@njit
def shot(k, s, P):
    """The attacker's aim at the goal: its free direction, or the goal's centre when that is
    more than ``free_cone`` off."""
    if abs(s.free[k]) <= P.free_cone:
        return s.free[k]
    return angle(complex(P.half_length, 0.0) - s.pos[k])


@njit
def drive_to(k, s, spot, P):
    """The potential field: attraction to ``spot``, fading within ``arrive``, plus the push."""
    force = P.attract * attraction(s.pos[k], spot, 0.0, P.arrive) + s.push[k]
    heading = angle(force) if force != 0j else s.heading[k]
    return heading, min(abs(force), 1.0), False, 0.0


@njit
def attacker(k, s, aims, passing, P):
    if passing == k:
        return play_ball(k, s, angle(complex(aims[k, 0], aims[k, 1]) - s.ball), P)
    return play_ball(k, s, shot(k, s, P), P)


@njit
def defender(k, s, P):
    return drive_to(k, s, 0.5 * (complex(-P.half_length, 0.0) + s.ball), P)


@njit
def second(k, s, P):
    ball = s.ball
    if P.second == RESTART:  # just behind the centre spot, where a stalled ball is put back
        spot = complex(-P.restart_back, 0.0)
        if abs(s.pos[k] - spot) < P.stand_within:  # facing their goal: a restart lands on its kicker
            return 0.0, 0.0, False, 0.0
        return drive_to(k, s, spot, P)
    side = -1.0 if ball.imag > 0 else 1.0  # the mirror image, on the axis: the roomier side
    y = side * max(abs(ball.imag), P.second_wide)
    spot = inside(complex(ball.real - P.second_back, y), P.half_length, P.half_width, P.radius)
    return drive_to(k, s, spot, P)


@njit
def third(k, s, P):
    if P.third == BALL or abs(s.ball - s.pos[k]) < P.help_reach:
        return play_ball(k, s, shot(k, s, P), P)
    return drive_to(k, s, complex(P.hold_x, -P.hold_y if s.ball.imag > 0 else P.hold_y), P)


@njit
def goalie(k, s, P):
    if abs(s.ball - complex(-P.half_length, 0.0)) < P.goalie_reach:
        return play_ball(k, s, shot(k, s, P), P)
    return drive_to(k, s, goalie_spot(s.ball, P.half_length, P.goal_half_width, P.goalie_depth), P)


@njit
def motors(sight, roles, aims, passing, P, out):
    """out (n, 3): every player's motor command for its role (the table above); ``aims[k]`` is
    where attacker k passes to when ``passing == k``."""
    s = scene(sight, P)
    n = s.pos.shape[0]
    headings, reach = np.empty(n), np.empty(n)
    for k in range(n):
        role = roles[k]
        if role == ATTACKER:
            h, speed, kick, r = attacker(k, s, aims, passing, P)
        elif role == DEFENDER:
            h, speed, kick, r = defender(k, s, P)
        elif role == SECOND:
            h, speed, kick, r = second(k, s, P)
        elif role == THIRD:
            h, speed, kick, r = third(k, s, P)
        elif role == GOALIE:
            h, speed, kick, r = goalie(k, s, P)
        else:  # OUT: a disabled robot stands
            h, speed, kick, r = s.heading[k], 0.0, False, 0.0
        headings[k], reach[k] = h, r
        out[k, 1] = speed
        out[k, 2] = 1.0 if kick else 0.0
    headings = steer_clear(s.pos, headings, s.robots, P.radius, P.near, reach)
    for k in range(n):
        out[k, 0] = heading_command(headings[k])


class Plays:
    """Motor commands from roles and the auction's aims, for one field and one PlaysConfig."""

    def __init__(self, field_config: FieldConfig, plays_config: PlaysConfig):
        self.field_config, self.plays_config = field_config, plays_config
        self.params = play_params(field_config, plays_config)

    def motors(self, view: TeamView, roles: list[Role], aims: np.ndarray, passing: int | None) -> np.ndarray:
        """(n, 3) motor commands. ``aims[k]`` is where attacker k passes to when ``passing == k``."""
        out = np.empty((len(view.own_pos), 3), np.float32)
        motors(
            view.sight,
            np.array(roles, dtype=np.int64),
            aims,
            -1 if passing is None else passing,
            self.params,
            out,
        )
        return out


__all__ = ["PlayParams", "Plays", "Scene", "motors", "play_params"]
