"""Hand-built scenes for the teams' decision tests: a TeamView in the team's own frame, and its
motor commands read back as (heading, speed, kick) per player."""

import math

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams import make_team

CONFIG = FieldConfig()
R = CONFIG.robot_radius
GOAL = complex(CONFIG.half_length, 0.0)
OWN_GOAL = -GOAL
#: Where unused opponents stand in a scene: in the corners by the team's own goal, out of the way.
FAR_OPPONENTS = [-1.25 + 0.65j, -1.25 - 0.65j, -1.1 + 0.65j, -1.1 - 0.65j, -1.25 + 0.5j]


def view(own, ball, opp=FAR_OPPONENTS, can_kick=(), time=1.0, side=0) -> TeamView:
    """A TeamView from own-frame complex points: ``own`` by player number, ``can_kick`` the players
    that can kick."""
    xy = lambda zs: np.array([[z.real, z.imag] for z in zs])  # noqa: E731
    n = len(own)
    return TeamView(
        config=CONFIG,
        own_pos=xy(own),
        own_heading=np.zeros(n),
        own_speed=np.zeros(n),
        opp_pos=xy(opp),
        ball=np.array([ball.real, ball.imag]),
        can_kick=np.array([i in can_kick for i in range(n)]),
        active=np.ones(n, bool),
        time=time,
        score=(0, 0),
        just_scored=False,
        side=side,
    )


def decide(team: str, scene: TeamView) -> list[tuple[float, float, bool]]:
    """Each player's (heading in radians, own frame, in [-pi, pi); speed fraction; kick)."""
    t = make_team(team)
    t.reset(CONFIG, np.random.default_rng(0))
    out = t.act(scene)
    return [(float(h) * math.pi, float(s), bool(k >= 0.5)) for h, s, k in out]


def bearing(v: complex) -> float:
    return math.atan2(v.imag, v.real)


def unit(v: complex) -> complex:
    return v / abs(v)


def same_heading(a: float, b: float, tol: float = 1e-6) -> bool:
    """Headings equal modulo 2 pi."""
    return abs(math.remainder(a - b, 2 * math.pi)) < tol
