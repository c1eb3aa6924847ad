"""Can one kick beat AIKHomoG's goalie? Shots from a grid of spots, with and without a screen.

    .venv/bin/python benchmarks/goalie_shots.py [--seeds 2]

A west robot stands at the ball, facing an aim point on the east goal line, and kicks on the first
step; AIKHomoG (east) plays on, its goalie on its spot, two players on its striker spots and two
far from the ball; the other west robots stand along the south wall. A shot scores if the ball
crosses the line before it stops, stalls or 8 s pass. With ``screen``, one west robot stands
touching the goalie on the ball's side, between it and the ball (docs/market.md). For each spot:
the number of the 9 aim points (y from -0.24 to +0.24) x seeds that scored. The last line is JSON.
"""

from __future__ import annotations

import argparse
import json
import math

import numpy as np

from soccer_env import FieldConfig, make_field
from soccer_env.sensing import team_view
from soccer_env.teams import make_team
from soccer_env.teams.aikhomog import goalie_spot

CONFIG = FieldConfig()
SPOTS = [(x, y) for x in (0.8, 0.95, 1.1) for y in (0.0, 0.2, 0.4)]
AIMS = np.linspace(-0.24, 0.24, 9)


def shot(bx: float, by: float, aim_y: float, seed: int, screen: bool) -> bool:
    field = make_field(CONFIG)
    field.reset(np.random.default_rng(seed))
    aikhomog = make_team("aikhomog")
    aikhomog.reset(CONFIG, np.random.default_rng(seed))
    L, R = CONFIG.half_length, CONFIG.robot_radius
    aim = math.atan2(aim_y - by, L - bx)
    back = CONFIG.touching + 0.001  # the ball on its kicker
    west = [
        (-1.3, 0.0),
        (bx - back * math.cos(aim), by - back * math.sin(aim)),
        (-0.5, -0.7),
        (-0.7, -0.7),
        (-0.9, -0.7),
    ]
    for k, xy in enumerate(west):
        field.place_robot(k, xy, aim if k == 1 else 0.0)
    keeper = goalie_spot(complex(bx, by), -1.0, R, L, CONFIG.goal_half_width)  # east: attacks -x
    gx, gy = keeper.real, keeper.imag
    east = [(gx, gy), (-1.096, 0.31), (-1.096, -0.31), (-0.3, 0.6), (0.2, -0.6)]
    for k, (x, y) in enumerate(east):
        field.place_robot(5 + k, (x, y), math.atan2(by - y, bx - x))
    if screen:
        u = complex(bx - gx, by - gy)
        u *= (2 * R + 0.005) / abs(u)
        field.place_robot(2, (gx + u.real, gy + u.imag), 0.0)
    field.place_ball((bx, by))
    for step in range(CONFIG.cycles(8 / 60)):
        motors = np.zeros((5, 3), np.float32)
        motors[1] = (aim / math.pi, 0.0, 1.0 if step == 0 else 0.0)
        events = field.step_teams(motors, aikhomog.act(team_view(field, 1)))
        if events.goal is not None:
            return events.goal == 0
        if events.ball_reset is not None:
            return False
    return False


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--seeds", type=int, default=2)
    args = parser.parse_args()
    figures = {"shots_per_spot": len(AIMS) * args.seeds}
    for screen in (False, True):
        name = "screened" if screen else "open"
        goals = {}
        for bx, by in SPOTS:
            goals[f"{bx},{by}"] = sum(shot(bx, by, a, s, screen) for a in AIMS for s in range(args.seeds))
        total = sum(goals.values())
        print(
            f"{name:>8}: {total} goals in {len(SPOTS) * len(AIMS) * args.seeds} shots; by spot "
            + ", ".join(f"({k}) {v}" for k, v in goals.items())
        )
        figures[name] = {"goals": total, "by_spot": goals}
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
