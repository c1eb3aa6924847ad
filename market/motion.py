"""Motion skills the market's plays need that soccer_env.teams.skills does not have (yet): a rolling
ball's prediction under friction, interception, and go-to with obstacle avoidance that also keeps
off the ball. Own frame; points are complex numbers x + iy, as in skills.py."""

from __future__ import annotations

import math

import numpy as np

from soccer_env.config import FieldConfig

from market import kernels


def roll_time(distance: float, speed: float, friction: float) -> float:
    """Seconds a ball kicked at ``speed`` takes to roll ``distance`` under linear deceleration
    ``friction``; inf if it stops short."""
    disc = speed * speed - 2.0 * friction * distance
    return math.inf if disc < 0.0 else (speed - math.sqrt(disc)) / friction


def predict_ball(ball: complex, vel: complex, t: float, config: FieldConfig) -> complex:
    """Where a ball rolling with ``vel`` will be in ``t`` seconds, slowed by rolling friction,
    walls ignored, kept inside the field."""
    speed = abs(vel)
    if speed < 1e-9:
        return ball
    a = config.ball_friction
    t = min(t, speed / a)  # a ball that has stopped stays put
    z = ball + vel * ((speed * t - 0.5 * a * t * t) / speed)
    return complex(min(max(z.real, -config.half_length), config.half_length),
                   min(max(z.imag, -config.half_width), config.half_width))


def intercept(pos: complex, ball: complex, vel: complex, config: FieldConfig,
              horizon: float = 2.0) -> complex:
    """Where a robot at ``pos`` can meet the rolling ball: the predicted ball after the robot's
    driving time to it, refined once, looking ``horizon`` seconds ahead at most."""
    point = predict_ball(ball, vel, min(abs(ball - pos) / config.max_speed, horizon), config)
    return predict_ball(ball, vel, min(abs(point - pos) / config.max_speed, horizon), config)


def avoid(pos: np.ndarray, target: np.ndarray, obstacles: np.ndarray, clearance: np.ndarray,
          counts: np.ndarray, lookahead: float) -> np.ndarray:
    """(m, 2) waypoints towards ``target`` (m, 2) that go round the first obstacle in the way.

    An obstacle (``obstacles`` (c, 2), ``clearance`` (c,) the centre distance to keep, ``counts``
    (m, c) which obstacles matter to whom) is in the way when it lies ahead within ``lookahead``
    and short of the target, closer to the straight path than its clearance. The waypoint is then
    beside it, ``clearance`` + 1 cm off the path on the side the obstacle does not occupy.
    """
    out = np.empty_like(target)
    kernels.avoid(pos, target, obstacles, clearance, counts, lookahead, out)
    return out


__all__ = ["avoid", "intercept", "predict_ball", "roll_time"]
