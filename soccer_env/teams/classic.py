"""Numba helpers shared by the classic teams ported from their code (DTeam, BrianTeam, Kechze):
each of them decides in one compiled kernel, which takes the view's arrays as they are and writes
the motor commands, since a handful of numpy calls on arrays this small costs more than the whole
decision (docs/teams.md, what a decision costs)."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from soccer_env.kernels import wrap

TAU = 2 * math.pi


@njit(cache=True)
def angle(v):
    """Direction of a complex vector, in (-pi, pi]."""
    return math.atan2(v.imag, v.real)


@njit(cache=True)
def to_points(xy, sx):
    """(n, 2) coordinates as (n,) complex points, x multiplied by ``sx`` (-1: mirrored)."""
    out = np.empty(xy.shape[0], dtype=np.complex128)
    for i in range(xy.shape[0]):
        out[i] = complex(sx * xy[i, 0], xy[i, 1])
    return out


@njit(cache=True)
def motor_row(out, i, heading, speed, kick):
    """Player ``i``'s motor command (base.py's layout) from a heading (rad, own frame)."""
    out[i, 0] = (heading + math.pi) % TAU / math.pi - 1.0
    out[i, 1] = min(max(speed, 0.0), 1.0)
    out[i, 2] = 1.0 if kick else 0.0


@njit(cache=True)
def rim_points(me, others, skip, radius, out):
    """Into ``out``: the point of each other robot's rim nearest me (skipping index ``skip``), as
    the original teams rebuild it from their sensed rim vectors (me + vector); returns the count."""
    k = 0
    for j in range(others.shape[0]):
        if j != skip:
            d = others[j] - me
            out[k] = others[j] - radius * d / abs(d)
            k += 1
    return k


@njit(cache=True)
def closest_to(me, mates, count, x, margin):
    """Whether no teammate's rim point (nearest me) is nearer ``x`` than my centre by more than
    ``margin``: several players, or all of them when they see no teammates, can be "closest"."""
    mine = abs(me - x) - margin
    for j in range(count):
        if abs(mates[j] - x) < mine:
            return False
    return True


@njit(cache=True)
def nearest(me, pts, count):
    """Index of the point nearest me (the first of equals), -1 for none."""
    best, best_d = -1, math.inf
    for j in range(count):
        if abs(pts[j] - me) < best_d:
            best, best_d = j, abs(pts[j] - me)
    return best


@njit(cache=True)
def between_posts(bearing, top, bottom):
    """Whether ``bearing`` lies inside the angle between the two post bearings (the originals'
    "0 between the wrapped differences", ends included)."""
    # the originals' normalize_zero, but for pi itself
    a, b = wrap(top - bearing), wrap(bottom - bearing)
    return min(a, b) <= 0.0 <= max(a, b)
