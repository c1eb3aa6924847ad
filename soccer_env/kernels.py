"""The field's per-step arithmetic over all robots, compiled with numba.

On arrays of ten robots numpy spends its time in call overhead (about a microsecond per operation,
sixty operations a step); these loops do the same work in a few microseconds. Each kernel is the
plain arithmetic of one rule, documented where the rule is: field.py calls them.
"""

from __future__ import annotations

import math

from soccer_env.jit import njit


@njit
def kickable(pos, heading, ball, active, radius, zone, out):
    """``out[i]``: robot i can kick, the ball's centre being within ``zone`` of the point on its
    rim straight ahead."""
    z2 = zone * zone
    for i in range(pos.shape[0]):
        dx = pos[i, 0] + radius * math.cos(heading[i]) - ball[0]
        dy = pos[i, 1] + radius * math.sin(heading[i]) - ball[1]
        out[i] = active[i] and dx * dx + dy * dy <= z2


@njit
def nearest_within(pos, point, reach, skip):
    """Index of the robot nearest ``point`` if its centre is within ``reach``, else -1; robots
    with ``skip`` set do not count."""
    best, best_d2 = -1, reach * reach
    for i in range(pos.shape[0]):
        if skip[i]:
            continue
        d2 = (pos[i, 0] - point[0]) ** 2 + (pos[i, 1] - point[1]) ** 2
        if d2 <= best_d2:
            best, best_d2 = i, d2
    return best


@njit
def _polar(out, i, k, dx, dy, rim):
    out[i, 2 * k] = max(math.hypot(dx, dy) - rim, 0.0)
    out[i, 2 * k + 1] = math.atan2(dy, dx)


@njit
def perceive(own, opp, ball, half_length, radius, out):
    """The paper's 24 perceptual variables (r, theta) for every player of a team, in its frame:
    ball, opponents' goal, own goal, teammates in number order skipping oneself, opponents; r to
    robots is to the nearest point of their rim. ``out`` is (n, 2 * (3 + (n-1) + m))."""
    n, m = own.shape[0], opp.shape[0]
    for i in range(n):
        x, y = own[i, 0], own[i, 1]
        _polar(out, i, 0, ball[0] - x, ball[1] - y, 0.0)
        _polar(out, i, 1, half_length - x, -y, 0.0)
        _polar(out, i, 2, -half_length - x, -y, 0.0)
        k = 3
        for j in range(n):
            if j != i:
                _polar(out, i, k, own[j, 0] - x, own[j, 1] - y, radius)
                k += 1
        for j in range(m):
            _polar(out, i, k, opp[j, 0] - x, opp[j, 1] - y, radius)
            k += 1
