"""One way for every configuration object of the project to declare, document and check its fields.

    @dataclass(frozen=True)
    class FieldConfig:
        dt: float = setting(0.05, "One step: every controller acts once per 50 ms.", real(gt=0, le=1))

        def __post_init__(self):
            check(self)

``setting(default, doc, rule)`` keeps a field's doc (what ``--help`` shows, and the reference
docs) and its rule in the field's metadata (``doc_of``, ``rule_of``); ``check(obj)`` raises one
ValueError listing every field that breaks its rule, each in one form:

    FieldConfig.dt: expected a finite number > 0, got inf

Rules that involve several fields are written in the config's ``__post_init__`` with
``problem(obj, name, expected)``, which words them the same way. This package depends on nothing
of the project, so every layer can use it (``learners`` knows nothing of the others).
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from collections.abc import Callable
from typing import Any, NamedTuple


class Rule(NamedTuple):
    """A field's rule: ``ok(value)`` is True for an acceptable value; ``expected`` says which."""

    ok: Callable[[Any], bool]
    expected: str


def _is_real(v) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, bool) and math.isfinite(v)


def _bounds(gt=None, ge=None, lt=None, le=None) -> tuple[Callable[[Any], bool], str]:
    parts = [
        f"{op} {bound:g}" for op, bound in ((">", gt), (">=", ge), ("<", lt), ("<=", le)) if bound is not None
    ]

    def within(v) -> bool:
        return (
            (gt is None or v > gt)
            and (ge is None or v >= ge)
            and (lt is None or v < lt)
            and (le is None or v <= le)
        )

    return within, (" " + " and ".join(parts)) if parts else ""


def real(gt=None, ge=None, lt=None, le=None) -> Rule:
    """A finite real number (not a bool) within the bounds given."""
    within, text = _bounds(gt, ge, lt, le)
    return Rule(lambda v: _is_real(v) and within(v), f"a finite number{text}")


def whole(gt=None, ge=None, lt=None, le=None) -> Rule:
    """A whole number (an int, not a bool) within the bounds given."""
    within, text = _bounds(gt, ge, lt, le)
    return Rule(
        lambda v: isinstance(v, numbers.Integral) and not isinstance(v, bool) and within(v),
        f"a whole number{text}",
    )


def one_of(*choices) -> Rule:
    return Rule(lambda v: v in choices, "one of " + ", ".join(repr(c) for c in choices))


def flag() -> Rule:
    return Rule(lambda v: isinstance(v, bool), "True or False")


def instance(cls: type) -> Rule:
    return Rule(lambda v: isinstance(v, cls), f"a {cls.__name__}")


def setting(default, doc: str, rule: Rule | None = None, tune: tuple | None = None, **options):
    """A dataclass field with its doc and rule in its metadata; ``options`` go to ``field``
    (``default_factory`` replaces a mutable ``default``). ``tune=(low, high)`` or
    ``(low, high, "log")`` marks a number a tuner may search, within those bounds."""
    metadata = {"doc": " ".join(doc.split()), "rule": rule, "tune": tune}
    if "default_factory" in options:
        return dataclasses.field(metadata=metadata, **options)
    return dataclasses.field(default=default, metadata=metadata, **options)


def doc_of(field: dataclasses.Field) -> str:
    return field.metadata.get("doc", "")


def rule_of(field: dataclasses.Field) -> Rule | None:
    return field.metadata.get("rule")


def tunable(cls) -> dict[str, tuple]:
    """The fields of a config class a tuner may search: name -> (low, high[, "log"])."""
    return {f.name: f.metadata["tune"] for f in dataclasses.fields(cls) if f.metadata.get("tune")}


def problem(obj, name: str, expected: str, value=dataclasses.MISSING) -> str:
    """One broken rule, worded as every config words it."""
    value = getattr(obj, name) if value is dataclasses.MISSING else value
    return f"{type(obj).__name__}.{name}: expected {expected}, got {value!r}"


def problems(obj) -> list[str]:
    """Every field of ``obj`` that breaks its rule."""
    found = []
    for field in dataclasses.fields(obj):
        rule = rule_of(field)
        if rule is not None and not rule.ok(getattr(obj, field.name)):
            found.append(problem(obj, field.name, rule.expected))
    return found


def check(obj, more: list[str] | None = None) -> None:
    """Raise one ValueError listing every broken rule of ``obj`` (and the ``more`` found by hand)."""
    found = problems(obj) + list(more or [])
    if found:
        raise ValueError("; ".join(found))


__all__ = [
    "Rule",
    "check",
    "doc_of",
    "flag",
    "instance",
    "one_of",
    "problem",
    "problems",
    "real",
    "rule_of",
    "setting",
    "tunable",
    "whole",
]
