"""Options generated from a config class: one option per field, with the field's type, its doc as
the help and its default, written once in the class (configs.setting); and the run folder's config
on --resume, where an option that contradicts the stored one is refused."""

from __future__ import annotations

import dataclasses
import inspect
import typing
from pathlib import Path

import typer
from rich.markup import escape

from configs import doc_of

from cli.common import fail
from experiments import runfolder

OPTION_NAMES = {"lambda_": "--lambda"}
"""Options whose name is not the field's (``lambda`` is a Python keyword)."""


def option_name(field: str) -> str:
    return OPTION_NAMES.get(field, "--" + field.replace("_", "-"))


def shown(value) -> str:
    """An option's value as it is typed: a tuple comma-separated."""
    return ",".join(map(str, value)) if isinstance(value, tuple) else str(value)


def parameter(name: str, annotation, option) -> inspect.Parameter:
    """One keyword parameter of a command, declared as typer declares options."""
    return inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, annotation=annotation, default=option)


def config_signature(cls, own: list[inspect.Parameter]) -> inspect.Signature:
    """A command's parameters: its ``own``, then one option per field of the config class ``cls``
    (default None: not given). A tuple field (a list of names) is one comma-separated option."""
    types = typing.get_type_hints(cls)

    def kind(name: str):
        t = types[name]
        return str if typing.get_origin(t) is tuple or t is tuple else t

    generated = [
        parameter(
            f.name,
            kind(f.name) | None,
            typer.Option(
                None,
                option_name(f.name),
                show_default=False,
                help=escape(
                    f"{doc_of(f)}{' Comma-separated.' if isinstance(f.default, tuple) else ''} "
                    f"[default: {shown(f.default if f.default is not dataclasses.MISSING else '')}]"
                ),
            ),
        )
        for f in dataclasses.fields(cls)
    ]
    return inspect.Signature(own + generated)


def config_values(cls, options: dict) -> dict:
    """The options given on the command line (those not None) as ``cls``'s field values: a tuple
    field's comma-separated names split."""
    tuples = {f.name for f in dataclasses.fields(cls) if isinstance(f.default, tuple)}
    given = {name: value for name, value in options.items() if value is not None}
    for name in tuples & set(given):
        given[name] = tuple(part.strip() for part in given[name].split(",") if part.strip())
    return given


def resolved(cls, given: dict, out: Path, resume: bool, noun: str, free: tuple = ()):
    """The run's config: with ``resume`` the one stored in ``out`` (an option that contradicts it
    is refused, one line naming each, but for the ``free`` fields, which change no result), else a
    new ``cls(**given)`` for an ``out`` that holds no run."""
    if not resume:
        if (out / "config.json").exists():
            fail(f"{out} already holds a {noun} run: use --resume, or another --out")
        try:
            return cls(**given)
        except ValueError as err:
            fail(str(err))
    try:
        before = runfolder.stored_config(cls, out, noun)
        config = dataclasses.replace(before, **given)
    except (FileNotFoundError, ValueError) as err:
        fail(str(err))
    differ = runfolder.contradictions(before, config, free)
    if differ:
        listed = "; ".join(
            f"{option_name(name)} {shown(was)} (not {shown(now)})" for name, was, now in differ
        )
        fail(
            f"{out} was run with other options ({listed}): resume without those options, or use another --out"
        )
    return config
