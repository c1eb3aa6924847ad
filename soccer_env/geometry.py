"""The compiled primitives of angles and points that the field, every team and the market share.

Points and vectors are complex numbers x + iy; angles are radians. ``wrap`` and
``heading_command`` are ufuncs: they take scalars or arrays, from Python or from a kernel.
"""

from __future__ import annotations

import math

from soccer_env.jit import njit, vectorize

TAU = 2.0 * math.pi


@vectorize(["float64(float64)"])
def wrap(a):
    """An angle into [-pi, pi)."""
    return (a + math.pi) % TAU - math.pi


@vectorize(["float64(float64)"])
def heading_command(heading):
    """A heading (rad) as a motor command's first column: heading / pi, in [-1, 1)."""
    return (heading + math.pi) % TAU / math.pi - 1.0


@njit
def angle(v):
    """Direction of a vector, in (-pi, pi]."""
    return math.atan2(v.imag, v.real)


@njit
def direction(heading):
    """The unit vector along ``heading``."""
    return complex(math.cos(heading), math.sin(heading))


__all__ = ["TAU", "angle", "direction", "heading_command", "wrap"]
