"""Every configuration object checks every field, and words every refusal the same way."""

from __future__ import annotations

import dataclasses
import math
import re

import pytest

import configs
from soccer_env import FieldConfig

from learners import QLambdaConfig
from market import CommConfig, MarketConfig, PlaysConfig
from marketql.reproduce import ReproduceConfig
from marketql.train import TrainConfig

CONFIGS = [FieldConfig, MarketConfig, CommConfig, PlaysConfig, QLambdaConfig, TrainConfig, ReproduceConfig]
FORM = re.compile(r"^\w+\.\w+: expected .+, got .+$")


@pytest.mark.parametrize("cls", CONFIGS, ids=lambda c: c.__name__)
def test_every_field_has_a_doc_and_a_rule_its_default_keeps(cls):
    for field in dataclasses.fields(cls):
        assert configs.doc_of(field), f"{cls.__name__}.{field.name} has no doc"
        assert configs.rule_of(field) is not None, f"{cls.__name__}.{field.name} has no rule"
    assert configs.problems(cls()) == []


@pytest.mark.parametrize("cls", CONFIGS, ids=lambda c: c.__name__)
def test_a_bad_value_of_any_field_is_refused_in_one_form_naming_class_and_field(cls):
    for field in dataclasses.fields(cls):
        for bad in (math.nan, "x", None, -1e308):
            if configs.rule_of(field).ok(bad):
                continue  # e.g. None is a fine epsilon_final
            with pytest.raises(ValueError) as caught:
                cls(**{field.name: bad})
            messages = str(caught.value).split("; ")
            assert any(m.startswith(f"{cls.__name__}.{field.name}: expected ") for m in messages)
            assert all(FORM.match(m) for m in messages), messages


def test_the_message_names_the_class_the_field_the_rule_and_the_value():
    with pytest.raises(
        ValueError, match=r"^FieldConfig\.dt: expected a finite number > 0 and <= 1, got inf$"
    ):
        FieldConfig(dt=math.inf)
    with pytest.raises(ValueError, match=r"^TrainConfig\.games: expected a whole number >= 1 .*, got 2\.5$"):
        TrainConfig(games=2.5)


@pytest.mark.parametrize(
    "changes",
    [
        dict(games=2.5),
        dict(round_games=math.nan),
        dict(seed=1.5),
        dict(decision_interval=2.5),
        dict(alpha=math.inf),
    ],
)
def test_training_options_that_used_to_pass_are_refused(changes):
    name = next(iter(changes))
    with pytest.raises(ValueError, match=rf"TrainConfig\.{name}: expected "):
        TrainConfig(**changes)


def test_gains_that_would_overflow_the_potential_field_are_refused():
    with pytest.raises(ValueError, match=r"PlaysConfig\.mates: expected a finite number >= 0 and <= 1"):
        MarketConfig(plays=PlaysConfig(mates=1e308, opponents=1e308, walls=1e308))


def test_a_field_on_which_the_rules_cannot_keep_their_invariants_is_refused():
    # a ball that moves further than a robot's radius in a step could pass through it, or a wall
    with pytest.raises(
        ValueError, match=r"FieldConfig\.kick_speed: expected a speed under robot_radius / dt"
    ):
        FieldConfig(dt=1.0, kick_speed=10)
    with pytest.raises(ValueError, match=r"FieldConfig\.kickoff_spots: expected no two robots closer"):
        FieldConfig(kickoff_spots=((-1.2, 0.0),) * 5)
    # the receivers' spot mirrored onto a kicker's
    receive = ((-1.2, 0.0), (-0.5, 0.25), (-0.15, 0.5), (0.15, 0.0), (-0.15, -0.5))
    with pytest.raises(ValueError, match=r"FieldConfig\.kickoff_spots: expected no two robots closer"):
        FieldConfig(receive_spots=receive)
    with pytest.raises(ValueError, match=r"FieldConfig\.corner_radius: expected a circle that cuts"):
        FieldConfig(physics="rigid", corner_radius=0.0)
    FieldConfig(corner_radius=0.0)  # under SoccerBots' rules no corner circle is no corner rule


def test_rules_word_their_bounds():
    assert configs.real(gt=0, le=1).expected == "a finite number > 0 and <= 1"
    assert configs.whole(ge=1).expected == "a whole number >= 1"
    assert not configs.real().ok(True) and not configs.whole().ok(True)  # a bool is not a number here
    assert not configs.whole().ok(2.0)
