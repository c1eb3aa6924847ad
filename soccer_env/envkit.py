"""What every env on the field shares, public so that envs built on the field (the market's
``MarketCoordinator``) check their input and carry their state exactly as ``SoccerEnv`` does.

- ``check_agents`` and ``action_array``: the checks of an action dict, and of one agent's action,
  with errors that name the agent and the expected form;
- ``whole_number``: a constructor argument that counts (steps, decisions), in the configs' form;
- ``CopiesCarryState``: pickling and copying rebuild the env from its arguments and restore its
  ``snapshot``, so a live env's copy plays on from the same moment.
"""

from __future__ import annotations

import numbers

import numpy as np
from gymnasium.utils import EzPickle

from configs import whole


def whole_number(owner: str, name: str, value, low: int = 1) -> int:
    """``value`` as an int, if it is a whole number >= ``low`` (an int, or a float such as 600.0);
    otherwise a ValueError in the configs' form, naming ``owner.name``."""
    if isinstance(value, (float, np.floating)) and np.isfinite(value) and float(value).is_integer():
        value = int(value)
    if isinstance(value, np.integer):
        value = int(value)
    rule = whole(ge=low)
    if not (isinstance(value, numbers.Integral) and rule.ok(value)):
        raise ValueError(f"{owner}.{name}: expected {rule.expected}, got {value!r}")
    return int(value)


def check_agents(actions, agents: list[str]) -> None:
    """An action dict: a dict whose keys are agents of the env."""
    if not isinstance(actions, dict):
        raise ValueError(f"actions: expected a dict of agent name to action, got {type(actions).__name__}")
    for agent in actions:
        if agent not in agents:
            raise ValueError(f"unknown agent {agent!r}: expected one of {agents}")


def action_array(agent: str, action, shape: tuple, expected: str) -> np.ndarray:
    """One agent's action as a float64 array of real numbers of ``shape`` (a list, tuple or
    array; no string, complex or None), else a ValueError naming the agent and ``expected``."""
    try:
        a = np.asarray(action)
    except (TypeError, ValueError):  # a ragged list
        a = np.asarray(None)
    if a.dtype.kind not in "biuf" or a.shape != shape:
        raise ValueError(f"bad action for agent {agent!r}: expected {expected}, got {action!r}")
    return a.astype(np.float64)


class CopiesCarryState(EzPickle):
    """Pickling, ``copy.copy`` and ``copy.deepcopy`` rebuild an env from its arguments (EzPickle)
    and then ``restore`` its ``snapshot``, so a live env's copy plays on from the same moment. An
    env that mixes it in has ``started``, ``snapshot()`` and ``restore(snapshot)``."""

    started: bool

    def __getstate__(self):
        state = EzPickle.__getstate__(self)
        state["snapshot"] = self.snapshot() if self.started else None
        return state

    def __setstate__(self, state):
        snapshot = state.pop("snapshot", None)
        EzPickle.__setstate__(self, state)
        if snapshot is not None:
            self.restore(snapshot)


__all__ = ["CopiesCarryState", "action_array", "check_agents", "whole_number"]
