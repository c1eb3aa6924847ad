"""Readable records of a few market games on the default field, checked by
tests/test_market_speed_equivalence.py; this script records them:

    SDL_VIDEODRIVER=dummy PYTHONPATH=. .venv/bin/python tests/market_games.py

It rewrites tests/data/market_games.json: for each game the score, kicks and ball resets over
``STEPS`` steps, and every robot's and the ball's position (m, absolute frame) at a few ``MARKS``.
Record again only after a deliberate change of behaviour (the field, the market or an opponent),
and say so in the commit.
"""

from __future__ import annotations

import dataclasses
import json
import re
import sys
from pathlib import Path

import numpy as np

from soccer_env import play_match

from market import CommConfig
from market.config import HAND_SET

PATH = Path(__file__).parent / "data" / "market_games.json"
STEPS = 1200
"""One minute of play."""
MARKS = (1, 10, 50, 200)
"""Steps after which the positions are recorded: early, before a rounding difference could grow."""
RESTART = {"plays": dataclasses.replace(HAND_SET, second="restart", third="midfield")}
"""The market's plays of the old field on the hand-set gains, against the hand-set RIYTeam: these
records span the changes of the default plays and of the tuned defaults."""
LOSSY = {**RESTART, "comm": CommConfig(loss=0.2, latency=2)}
CASES = {
    "riy seed 0 west": ("riy-hand", 0, "west", RESTART),
    "riy seed 0 east": ("riy-hand", 0, "east", RESTART),
    "riy seed 1 west": ("riy-hand", 1, "west", RESTART),
    "riy seed 0 west, lossy late radio": ("riy-hand", 0, "west", LOSSY),
    "chaser seed 0 west": ("chaser", 0, "west", RESTART),
}


def play(name: str) -> dict:
    """The record of game ``name`` of ``CASES``."""
    opponent, seed, side, home_kwargs = CASES[name]
    marks = {}

    def mark(field, events) -> None:
        if field.cycle in MARKS:
            marks[str(field.cycle)] = {
                "robots": np.round(field.robot_pos, 6).tolist(),
                "ball": np.round(field.ball_pos, 6).tolist(),
            }

    r = play_match(
        "market", opponent, seed=seed, max_cycles=STEPS, home_side=side, home_kwargs=home_kwargs, on_step=mark
    )
    return {
        "score": list(r.score),
        "kicks": list(r.kicks),
        "resets": [r.shot_clock_resets, r.stalled_resets],
        "positions": marks,
    }


def main() -> None:
    records = {name: play(name) for name in CASES}
    PATH.parent.mkdir(exist_ok=True)
    text = json.dumps({"steps": STEPS, "games": records}, indent=1)
    one_line = re.sub(r"\[\s+([^\[\]]*?)\s+\]", lambda m: "[" + " ".join(m[1].split()) + "]", text)
    PATH.write_text(one_line + "\n")  # each innermost list on one line
    for name, r in records.items():
        print(f"{name}: score {r['score']}, kicks {r['kicks']}, resets {r['resets']}")


if __name__ == "__main__":
    sys.exit(main())
