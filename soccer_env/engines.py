"""The field's physics engines: one table from ``FieldConfig.physics`` to the class that runs it.

| physics | class | what it is |
| --- | --- | --- |
| ``"soccerbots"`` (default) | ``rules.RulesField`` | SoccerBots' own kinematic rules, in their order (docs/rules.md) |
| ``"rigid"`` | ``rigid.RigidField`` | a pymunk rigid-body field, with momentum and restitution |
"""

from __future__ import annotations

from soccer_env.config import FieldConfig
from soccer_env.field import Field
from soccer_env.rigid import RigidField
from soccer_env.rules import RulesField

ENGINES: dict[str, type[Field]] = {"soccerbots": RulesField, "rigid": RigidField}


def make_field(config: FieldConfig | None = None) -> Field:
    """The field of ``config`` (default ``FieldConfig()``), on the engine its ``physics`` names."""
    config = config or FieldConfig()
    return ENGINES[config.physics](config)


__all__ = ["ENGINES", "make_field"]
