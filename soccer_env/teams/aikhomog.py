"""AIKHomoG, the strongest classic SoccerBots team (docs/teams.md).

Homogeneous: every player runs the same rule and the roles emerge each step. Players near the ball,
or clearly the closest to it, chase it at full speed and shoot through the best free direction;
everyone else drifts at half speed in a potential field towards a goalie spot and two striker spots
off the opponents' posts, and stands still on a spot or where the forces balance.
"""

from __future__ import annotations

import math

import numpy as np

from soccer_env.config import FieldConfig
from soccer_env.sensing import TeamView
from soccer_env.teams.base import Team
from soccer_env.teams.registry import register_team
from soccer_env.teams.skills import (
    angle, commands, curl_behind, direction, free_direction, goalie_spot, inverse_square,
    off_angle, scene, steer_clear, wall_forces,
)


class AIKHomoG(Team):
    name = "aikhomog"

    NEAR = 0.3
    """Near the ball (who chases), and the reach of blocking and of deflecting round robots."""
    CLOSER_BY = 0.02
    """A player beyond NEAR backs off for a teammate closer to the ball by more than this."""
    FREE_CONE = math.radians(30)
    """A free direction further than this off straight down the field gives way to the goal centre."""
    KICK_CONE = math.radians(15)
    """A chaser kicks when the ball's bearing is this close to its aim."""
    SPOT_HELD = 0.02
    """A player this close to a spot holds it: it stands there, and the spot attracts nobody else."""
    STILL_FORCE = 1.0
    """Under a total force this weak a player stands still."""
    MATE_GAIN, WALL_GAIN, SPOT_GAIN = 1.0, 1.0, 2.0
    """Potential field: repulsion 1/d^2 from teammates and walls, attraction 2/d^2 to the spots."""
    FIELD_SPEED = 0.5

    def reset(self, config: FieldConfig, rng: np.random.Generator) -> None:
        super().reset(config, rng)
        R, n = config.robot_radius, config.n_players
        self.goal = complex(config.half_length, 0.0)
        self.approach_offset = R / math.sqrt(2)
        self.around = R + 2 * config.ball_radius  # circling the ball, clear of it
        y = config.goal_half_width + R  # just off the posts
        self.spots = np.array([0j, complex(0.4 * config.length, y), complex(0.4 * config.length, -y)])
        self.mate_gains = np.full((n, n), self.MATE_GAIN)

    def act(self, view: TeamView) -> np.ndarray:
        c = self.config
        pos, _, robots, ball, players, dist = scene(view)
        closest = min(dist)
        # a teammate near the ball on its own-goal side covers a ball that is behind us
        covered = any(d < self.NEAR and p.real < ball.real for p, d in zip(players, dist))
        free = free_direction(pos, self.goal, robots, c, self.NEAR).tolist()

        # the field of the goalie spot and the striker spots; a held spot pulls only its holder
        self.spots[0] = goalie_spot(ball, c, c.robot_radius)
        at_spot = np.abs(self.spots[None, :] - pos[:, None]) < self.SPOT_HELD
        pulls = at_spot | ~at_spot.any(axis=0)
        force = (inverse_square(pos, self.spots, -self.SPOT_GAIN * pulls, 0.0)
                 + inverse_square(pos, pos, self.mate_gains, c.robot_radius)
                 + wall_forces(pos, c, self.WALL_GAIN)).tolist()
        holding = at_spot.any(axis=1).tolist()

        headings, speeds, kicks, reach = [], [], [], []
        for i, p in enumerate(players):
            backs_off = ((ball.real < p.real and covered)
                         or (dist[i] >= self.NEAR and closest < dist[i] - self.CLOSER_BY))
            if not backs_off:  # chase: aim through the free direction, or at the goal centre
                aim = free[i] if abs(free[i]) <= self.FREE_CONE else angle(self.goal - p)
                target = curl_behind(p, ball, ball + direction(aim), self.approach_offset,
                                     self.around, math.pi / 2)
                kick = view.can_kick[i] and off_angle(ball - p, direction(aim)) < self.KICK_CONE
                # a kicker holds its heading the step it kicks, following the ball's line
                headings.append(view.own_heading[i] if kick else angle(target - p))
                speeds.append(1.0)
                kicks.append(kick)
                reach.append(0.0 if kick else abs(target - p))  # deflect round robots short of it
            elif holding[i] or abs(force[i]) < self.STILL_FORCE:  # stand, facing the ball
                headings.append(angle(ball - p))
                speeds.append(0.0)
                kicks.append(False)
                reach.append(0.0)
            else:
                headings.append(angle(force[i]))
                speeds.append(self.FIELD_SPEED)
                kicks.append(False)
                reach.append(self.NEAR)
        headings = steer_clear(pos, np.array(headings), robots, c, self.NEAR, np.array(reach))
        return commands(headings.tolist(), speeds, kicks)


register_team("aikhomog", AIKHomoG,
              "AIKHomoG: emergent chasers shooting through free directions; a potential field holds "
              "a goalie and two strikers")
