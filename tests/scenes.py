"""Hand-built scenes for the teams' decision tests: a TeamView built from absolute or own-frame
points, and the team's motor commands read back as (heading, speed, kick) per player.

The west team's (side 0) own frame is the absolute one, so the frame matters only for side 1."""

from __future__ import annotations

import math

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView, heading_to_own_frame, to_own_frame
from soccer_env.teams import make_team

CONFIG = FieldConfig()
R = CONFIG.robot_radius
#: The goal the team attacks and its own, in its own frame.
GOAL = complex(CONFIG.half_length, 0.0)
OWN_GOAL = -GOAL
#: Default opponents of a scene, out of the way in the corners by the team's own goal (read in
#: the scene's frame: so for side 0, or side 1 with frame="own").
FAR_OPPONENTS = [-1.25 + 0.65j, -1.25 - 0.65j, -1.1 + 0.65j, -1.1 - 0.65j, -1.25 + 0.5j]
#: Robots parked where no rule of a classic team's scene sees them (absolute): far from each
#: other and from the action, own players in the west corners, opponents in the east ones.
FAR_OWN = [(-1.3, -0.65), (-1.3, 0.65), (-0.9, -0.65), (-0.9, 0.65), (-0.6, -0.65)]
FAR_OPP = [(1.3, 0.65), (1.3, -0.65), (0.9, 0.65), (0.9, -0.65), (0.6, 0.65)]


def _own(frame: str) -> bool:
    """Whether ``frame`` is the own frame (``"own"``) rather than the absolute one."""
    # a mistyped frame would otherwise silently read as absolute
    if frame not in ("absolute", "own"):
        raise ValueError(f"frame must be 'absolute' or 'own', not {frame!r}")
    return frame == "own"


def view(
    own,
    ball,
    opp=FAR_OPPONENTS,
    *,
    side=0,
    frame="absolute",
    heading=None,
    can_kick=(),
    time=1.0,
    statics=None,
) -> TeamView:
    """The view of the team at ``side``: ``own`` and ``opp`` points by player number, ``ball``
    and ``heading`` (radians; default: each player faces the goal it attacks) in ``frame``,
    ``"absolute"`` or ``"own"``; points complex or (x, y). ``can_kick`` the players that can
    kick; ``statics`` the game's shared memory (default: a game of its own)."""
    to_own = _own(frame)
    n = len(own)
    xy = lambda ps: np.array([(pt(p).real, pt(p).imag) for p in ps])  # noqa: E731
    own_pos, opp_pos, ball_pos = xy(own), xy(opp), np.array([pt(ball).real, pt(ball).imag])
    if not to_own:  # the team senses in its own frame: turn absolute inputs into it
        own_pos, opp_pos, ball_pos = (to_own_frame(a, side) for a in (own_pos, opp_pos, ball_pos))
    if heading is None:
        own_heading = np.zeros(n)  # 0 in the own frame faces the attacked goal at either end
    else:
        own_heading = np.array(heading, dtype=float)
        if not to_own:
            own_heading = heading_to_own_frame(own_heading, side)
    return TeamView(
        field_config=CONFIG,
        own_pos=own_pos,
        own_heading=own_heading,
        own_speed=np.zeros(n),
        opp_pos=opp_pos,
        ball=ball_pos,
        can_kick=np.array([i in can_kick for i in range(n)]),
        active=np.ones(n, dtype=bool),
        time=time,
        score=(0, 0),
        just_scored=False,
        side=side,
        statics={} if statics is None else statics,
    )


def decode(out: np.ndarray, side: int = 0, frame: str = "absolute"):
    """(headings, speeds, kicks) of the commands ``out`` of the team at ``side``, by player:
    headings in radians in ``frame`` (``"absolute"`` or ``"own"``), kicks as bools."""
    own = math.pi * out[:, 0].astype(float)
    # own-frame headings map to absolute ones as theta -> pi - theta at the east end
    headings = own if side == 0 or _own(frame) else math.pi - own
    return headings, out[:, 1].astype(float), out[:, 2] >= 0.5


def decide(team: str, scene: TeamView) -> list[tuple[float, float, bool]]:
    """The commands of the team named ``team``, fresh from a reset, for ``scene``: each player's
    (heading in radians in the team's own frame; speed fraction; kick)."""
    t = make_team(team)
    t.reset(CONFIG, np.random.default_rng(0))
    headings, speeds, kicks = decode(t.act(scene), scene.side, frame="own")
    return [(float(h), float(s), bool(k)) for h, s, k in zip(headings, speeds, kicks)]


def pt(p) -> complex:
    """A point as a complex number, from (x, y) or a complex."""
    return p if isinstance(p, complex) else complex(*p)


def bearing(v: complex) -> float:
    """The direction of the vector ``v``, in radians."""
    return math.atan2(v.imag, v.real)


def unit(v: complex) -> complex:
    """``v`` scaled to length 1."""
    return v / abs(v)


def angle_to(frm, to) -> float:
    """The heading from point ``frm`` to point ``to``."""
    return bearing(pt(to) - pt(frm))


def rim_point(centre, seen_from) -> complex:
    """The point of the rim of a robot at ``centre`` nearest ``seen_from``."""
    c, m = pt(centre), pt(seen_from)
    return c - R * (c - m) / abs(c - m)


def same_angle(a: float, b: float, tol: float = 1e-5) -> bool:
    """Angles equal modulo 2 pi, to within ``tol``."""
    return abs(math.remainder(a - b, 2 * math.pi)) < tol
