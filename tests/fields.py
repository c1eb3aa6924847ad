"""Fields for the physics tests, on either physics: every robot parked along the south wall, out
of the way, and steps with everyone holding their heading and standing unless told otherwise."""

import numpy as np

from soccer_env.engines import make_field

PARKED_Y = -0.68


def parked_field(config, seed=0):
    """A reset field with the ten robots side by side along the south wall."""
    f = make_field(config)
    f.reset(np.random.default_rng(seed))
    for i in range(2 * f.n):
        f.place_robot(i, (-1.2 + 0.25 * i, PARKED_Y), 0.0)
    return f


def run(f, steps, heading=None, speed=None, kick=None):
    """``steps`` steps; each command array is (10,), by default the heading held, speed 0, no kick."""
    events = []
    for _ in range(steps):
        h = f.heading.copy() if heading is None else heading
        s = np.zeros(2 * f.n) if speed is None else speed
        k = np.zeros(2 * f.n, bool) if kick is None else kick
        events.append(f.step(h, s, k))
    return events
