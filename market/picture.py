"""A rendered pass auction for docs/market.md: the scene of the auction test (the auctioneer's
lanes blocked, a teammate free up the left), at the decision and two seconds later; it prints the
auction's numbers, and the pass kick if one goes off.

    SDL_VIDEODRIVER=dummy .venv/bin/python -m market.picture docs/img/market_pass.png
"""

from __future__ import annotations

import math
import sys

import imageio.v2 as imageio
import numpy as np

from soccer_env import FieldConfig, make_field
from soccer_env.render import Renderer
from soccer_env.sensing import team_view
from soccer_env.teams import make_team

from market.roles import Role
from market.team import MarketTeam

# the scene of tests/test_market.py's auction test, west team in the absolute frame: player 1
# touching the ball (0.06 m behind it: the ball is a point to robots)
OWN = [(-1.3, 0.0), (0.44, -0.25), (0.8, 0.4), (-0.6, 0.7), (-0.3, -0.7)]
OPP = [(1.3, 0.7), (0.75, -0.25), (0.85, -0.1), (0.95, -0.35), (0.2, -0.7)]
BALL = (0.5, -0.25)


def main(path: str) -> None:
    config = FieldConfig()
    field = make_field(config)
    field.reset(np.random.default_rng(0))
    for k, (x, y) in enumerate(OWN):
        field.place_robot(k, (x, y), math.atan2(0.65, 0.3) if k == 1 else 0.0)
    for k, (x, y) in enumerate(OPP):
        field.place_robot(5 + k, (x, y), math.pi)
    field.place_ball(BALL, stall_sum=0.1)  # a ball placed at rest would stall at once
    # the weights the test's scene is worked out for: turning at full weight, 3.5 s a blocking robot
    team, idle = MarketTeam(mu_2=1.0, mu_3=3.5), make_team("idle")
    team.reset(config, np.random.default_rng(0))
    idle.reset(config, np.random.default_rng(0))
    renderer = Renderer(config, human=False, fps=20)
    frames, passed = [], None
    for step in range(80):
        view = team_view(field, 0)
        motors = team.act(view)
        d = team.market.last
        if step == 0:
            print(
                f"step 0: auctioneer {d.auctioneer} C_auctioneer {d.c_auctioneer:.2f}, bids "
                + ", ".join(f"{k}: {c:.2f}" for k, c in d.c_bidders.items())
                + f" -> receiver {d.receiver}"
            )
        if passed is None and d.receiver is not None and motors[d.auctioneer, 2] >= 0.5:
            passed = step
            print(
                f"step {step}: auctioneer {d.auctioneer} C_auctioneer {d.c_auctioneer:.2f}, bids "
                + ", ".join(f"{k}: {c:.2f}" for k, c in d.c_bidders.items())
                + f" -> pass to {d.receiver}"
            )
        if step in (0, 40) or (passed is not None and step == passed + 1):
            frames.append(renderer.draw(field, home=0, team_names=("blue", "red")).copy())
        if d.roles[2] == Role.ATTACKER and passed is not None and len(frames) == 2:
            print(f"step {step}: player 2 is the winner (ATTACKER)")
        field.step_teams(motors, idle.act(team_view(field, 1)))
    imageio.imwrite(path, np.concatenate(frames[:3], axis=1)[::2, ::2])


if __name__ == "__main__":
    main(sys.argv[1])
