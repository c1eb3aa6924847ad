"""The team protocol: what a scripted team receives and what it returns.

A team sees exactly what SoccerBots robots sense (``TeamView``, in its own frame, so it plays
either end unchanged) and returns one motor command per player, in the same form as the env's
action (see docs/env.md):

| column | meaning | range |
| --- | --- | --- |
| 0 | commanded heading / pi, in the team's own frame (0 = towards the opponents' goal) | [-1, 1] |
| 1 | speed as a fraction of the top speed | [0, 1] |
| 2 | kick: the robot kicks if it can and this is at least 0.5 | [0, 1] |
"""

from __future__ import annotations

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.geometry import heading_command
from soccer_env.sensing import TeamView

N_MOTOR = 3


def motor(heading, speed, kick) -> np.ndarray:
    """(n, 3) motor commands from headings (rad, own frame), speed fractions and kick flags."""
    heading = np.asarray(heading, dtype=np.float64)
    out = np.empty(heading.shape + (N_MOTOR,), dtype=np.float32)
    out[..., 0] = heading_command(heading)
    out[..., 1] = np.clip(speed, 0.0, 1.0)
    out[..., 2] = np.asarray(kick, dtype=np.float32)
    return out


def check_commands(who: str, out, n: int) -> np.ndarray:
    """``out`` if it is (n, 3) finite motor commands, else a ValueError naming ``who`` and the
    robot: a NaN or infinite command would put NaN into every robot's and the ball's position."""
    if not (isinstance(out, np.ndarray) and out.shape == (n, N_MOTOR)):
        shape = getattr(out, "shape", type(out).__name__)
        raise ValueError(f"{who}: motor commands of shape {shape}: expected an ({n}, {N_MOTOR}) array")
    finite = np.isfinite(out).all(axis=1)
    if not finite.all():
        k = int(np.argmin(finite))
        raise ValueError(
            f"{who}, robot {k}: expected a finite motor command (heading/pi, speed, kick), got {out[k].tolist()}"
        )
    return out


def commands_of(team: Team, view: TeamView) -> np.ndarray:
    """``team.act(view)``, checked where the field takes it (``check_commands``)."""
    return check_commands(f"team {team.name!r}", team.act(view), len(view.own_pos))


class Team:
    """Base class of scripted teams. Subclasses set ``name`` and ``tags`` (registry.py), say what
    the team does in the first paragraph of their docstring, and implement ``act``."""

    name = "team"
    tags: tuple[str, ...] = ()
    gains: tuple[str, type] | None = None
    """What a tuner may search, if anything: the keyword argument of the team's constructor and
    the config class it takes (its fields marked ``tune``); the argument also takes a dict."""

    def reset(self, field_config: FieldConfig, rng: np.random.Generator) -> None:
        """Called at the start of every game with the field and the team's own generator."""
        self.field_config = field_config
        self.rng = rng

    def act(self, view: TeamView) -> np.ndarray:
        """(n, 3) motor commands for the team's players; see the module docstring."""
        raise NotImplementedError
