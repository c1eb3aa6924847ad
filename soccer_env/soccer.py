"""Five-a-side SoccerBots robot soccer as a PettingZoo ParallelEnv.

## Description
Two teams of five unicycle robots play on SoccerBots' ping-pong-table field (2.74 m x 1.525 m,
goals 0.5 m wide, corners cut by arcs) in real pymunk physics. The home team's players are the
agents ``blue_0``..``blue_4`` (0 keeps goal). The other team is a scripted team played inside the
env (``opponent="chaser"``, any registered name, or a Team) or, with ``opponent=None``, five more
agents ``red_0``..``red_4`` for self-play. Every agent sees and acts in its own team's frame: its
own goal at -x, the goal it attacks at +x, whichever end it plays.

## Action space
``Box(low=[-1, 0, 0], high=[1, 1, 1], shape=(3,), float32)`` per agent:

| index | action | maps to |
| --- | --- | --- |
| 0 | commanded heading / pi in the team's frame (0 = towards the opponents' goal) | the heading slews towards it at 2*pi rad/s at most |
| 1 | speed fraction | 0..0.3 m/s along the heading |
| 2 | kick | at least 0.5 kicks if the ball is in the kick zone: 0.5 m/s along the heading |

An agent missing from the action dict stands still. A wrong shape, NaN or a value outside the
space raises ValueError naming the agent; nothing is applied.

## Observation space
``Box(shape=(31,), float32)`` per agent. Indices 0..23 are the paper's perceptual variables
(see ``soccer_env.sensing``): (r, theta) to the ball, the opponents' goal, the own goal, the 4
teammates and the 5 opponents. Then the agent's own kinematics:

| index | observation | range |
| --- | --- | --- |
| 24, 25 | own x, y in the team's frame, m | [-1.47, 1.47], [-1.0625, 0.7625] (below -0.7625 only on the bench, ``Field.disable``) |
| 26, 27 | cos, sin of own heading | [-1, 1] |
| 28 | own speed / top speed | [0, 1] |
| 29 | can kick (1.0 or 0.0) | [0, 1] |
| 30 | player number / 4 (0 is the goalie) | [0, 1] |

``state()`` (``state_space``, 55 floats) is the global state in the home team's frame: ball x, y,
vx, vy; then x, y, cos, sin, speed for blue_0..4 and for red_0..4; then the elapsed fraction of the
game.

## Rewards
+1 to every player of the scoring team and -1 to every player of the conceding team, in the step
of the goal. Optional shaping, off by default: ``ball_progress_reward`` times the metres the ball
moved towards the opponents' goal this step (to every player of the team).

## Episode end
No termination: a game is played to the clock. Every agent is truncated together after exactly
``max_cycles`` steps (default 12,000 steps of 50 ms: ten minutes). Goals restart play from the
kick-off spots, the conceding team kicking off; the shot clock (60 s) and the stalled-ball rule
put the ball back at the centre.

## Infos
Per agent: ``score`` (``{"blue": int, "red": int}``), ``time`` (s), ``goal`` (``"blue"``,
``"red"`` or None this step), ``last_toucher`` (agent-style name of the robot that last touched the
ball, such as ``"red_3"``, or None) and ``can_kick`` (bool).

## Arguments
| argument | default | meaning |
| --- | --- | --- |
| ``opponent`` | ``"chaser"`` | scripted away team (name or Team), or None for self-play |
| ``home_side`` | ``"west"`` | the end the home team defends: ``"west"`` or ``"east"`` |
| ``max_cycles`` | 12000 | steps per episode |
| ``render_mode`` | None | ``"human"`` or ``"rgb_array"`` |
| ``config`` | ``FieldConfig()`` | every SoccerBots number (docs/env.md) |
| ``ball_progress_reward`` | 0.0 | shaping weight per metre of ball progress |
| ``opponent_kwargs`` | None | keyword arguments for the opponent's constructor |
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces
from gymnasium.utils import EzPickle, seeding
from pettingzoo import ParallelEnv

from soccer_env.config import FieldConfig
from soccer_env.field import SIDES, WEST, Field
from soccer_env.match import game_streams
from soccer_env.sensing import N_PERCEPTUAL, TeamView, perception, team_view
from soccer_env.teams import Team, make_team

N_KINEMATIC = 7
TEAM_NAMES = ("blue", "red")


class SoccerEnv(ParallelEnv, EzPickle):
    metadata = {
        "render_modes": ["human", "rgb_array"],
        "name": "soccer_v0",
        "render_fps": 20,
        "is_parallelizable": True,
    }

    def __init__(self, opponent: str | Team | None = "chaser", home_side: str = "west",
                 max_cycles: int | None = None, render_mode: str | None = None,
                 config: FieldConfig | None = None, ball_progress_reward: float = 0.0,
                 opponent_kwargs: dict | None = None):
        EzPickle.__init__(self, opponent, home_side, max_cycles, render_mode, config,
                          ball_progress_reward, opponent_kwargs)
        if home_side not in SIDES:
            raise ValueError(f"home_side must be 'west' or 'east', got {home_side!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, "
                             f"got {render_mode!r}")
        self.config = config or FieldConfig()
        self.max_cycles = self.config.max_cycles if max_cycles is None else int(max_cycles)
        if self.max_cycles < 1:
            raise ValueError(f"max_cycles must be a positive number of steps, got {max_cycles!r}")
        self.render_mode = render_mode
        self.ball_progress_reward = float(ball_progress_reward)
        self.opponent = None if opponent is None else make_team(opponent, **(opponent_kwargs or {}))
        self.home = SIDES.index(home_side)
        n = self.config.n_players
        self.n = n
        # controlled sides: the home side, and the away side in self-play
        self.sides = [self.home] if self.opponent is not None else [self.home, 1 - self.home]
        self.possible_agents = [f"{TEAM_NAMES[t]}_{k}" for t in range(len(self.sides)) for k in range(n)]
        self._agent_slot = {a: (t, k) for t in range(len(self.sides)) for k in range(n)
                            for a in [f"{TEAM_NAMES[t]}_{k}"]}

        c = self.config
        x_max = c.half_length + c.goal_depth
        y_min = c.half_width + c.bench_gap  # a robot removed from the game sits on the bench
        low = np.concatenate([np.tile([0.0, -np.pi], N_PERCEPTUAL // 2),
                              [-x_max, -y_min, -1, -1, 0, 0, 0]]).astype(np.float32)
        high = np.concatenate([np.tile([c.diagonal, np.pi], N_PERCEPTUAL // 2),
                               [x_max, c.half_width, 1, 1, 1, 1, 1]]).astype(np.float32)
        obs_space = spaces.Box(low, high, dtype=np.float32)
        act_space = spaces.Box(np.array([-1, 0, 0], np.float32), np.array([1, 1, 1], np.float32),
                               dtype=np.float32)
        self.observation_spaces = {a: obs_space for a in self.possible_agents}
        self.action_spaces = {a: act_space for a in self.possible_agents}
        robot = [-x_max, -y_min, -1, -1, 0]
        robot_hi = [x_max, c.half_width, 1, 1, c.max_speed]
        v = c.kick_speed * 2
        self.state_space = spaces.Box(
            np.array([-x_max, -c.half_width, -v, -v] + robot * 2 * n + [0], np.float32),
            np.array([x_max, c.half_width, v, v] + robot_hi * 2 * n + [1], np.float32),
            dtype=np.float32)
        self.field = Field(c)
        self.agents: list[str] = []
        self._renderer = None
        self.np_random, _ = seeding.np_random(None)

    def observation_space(self, agent):
        return self.observation_spaces[agent]

    def action_space(self, agent):
        return self.action_spaces[agent]

    # ------------------------------------------------------------------ episode
    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            self.np_random, _ = seeding.np_random(seed)
        # the same streams as play_match: field, home team (for a user's scripted team), away team
        field_rng, self.home_rng, away_rng = game_streams(self.np_random)
        self.field.reset(field_rng, WEST)  # SoccerBots: the west team always kicks off first
        if self.opponent is not None:
            self.opponent.reset(self.config, away_rng)
        self.agents = self.possible_agents[:]
        self._just_scored = False
        self._views = self._team_views()
        observations = self._observations()
        infos = self._infos(goal=None)
        if self.render_mode == "human":
            self.render()
        return observations, infos

    def step(self, actions: dict):
        if not self.agents:
            raise RuntimeError("step() called on a finished episode: call reset() first")
        motors = self._motors(actions)
        if self.opponent is not None:
            motors[1 - self.home] = self.opponent.act(self._views[1])
        ball_before = self.field.ball_pos.copy()
        events = self.field.step_teams(motors[0], motors[1])
        self._just_scored = events.goal is not None

        rewards = {}
        for t, side in enumerate(self.sides):
            r = 0.0
            if events.goal is not None:
                r = 1.0 if events.goal == side else -1.0
            elif self.ball_progress_reward:
                sign = 1.0 if side == 0 else -1.0  # the west team attacks +x
                r = self.ball_progress_reward * sign * (self.field.ball_pos[0] - ball_before[0])
            for k in range(self.n):
                rewards[f"{TEAM_NAMES[t]}_{k}"] = r

        done = self.field.cycle >= self.max_cycles
        terminations = dict.fromkeys(self.agents, False)
        truncations = dict.fromkeys(self.agents, done)
        self._views = self._team_views()
        observations = self._observations()
        goal = None if events.goal is None else TEAM_NAMES[0 if events.goal == self.home else 1]
        infos = self._infos(goal)
        if done:
            self.agents = []
        if self.render_mode == "human":
            self.render()
        return observations, rewards, terminations, truncations, infos

    # ------------------------------------------------------------------ actions
    def _motors(self, actions: dict) -> list[np.ndarray]:
        """Validated motor commands, indexed by side. Nothing is applied if any action is bad."""
        if not isinstance(actions, dict):
            raise ValueError(f"actions must be a dict of agent name to action, got {type(actions).__name__}")
        motors = [np.zeros((self.n, 3), np.float32) for _ in range(2)]
        for t, side in enumerate(self.sides):
            motors[side][:, 0] = self._views[t].own_heading / np.pi  # a silent agent keeps its heading
        unknown = [a for a in actions if a not in self._agent_slot]
        if unknown:
            raise ValueError(f"unknown agent {unknown[0]!r}: expected one of {self.possible_agents}")
        done = [a for a in actions if a not in self.agents]
        if done:
            raise ValueError(f"agent {done[0]!r} is done: it takes no more actions")
        names = list(actions)
        if not names:
            return motors
        try:
            batch = np.array([actions[a] for a in names], dtype=np.float32).reshape(len(names), -1)
        except (TypeError, ValueError):
            batch = None
        space = self.action_spaces[self.possible_agents[0]]
        if batch is None or batch.shape[1:] != (3,) or not (
                np.isfinite(batch).all() and (batch >= space.low).all() and (batch <= space.high).all()):
            self._raise_bad_action(actions, space)
        for agent, a in zip(names, batch):
            t, k = self._agent_slot[agent]
            motors[self.sides[t]][k] = a
        return motors

    @staticmethod
    def _raise_bad_action(actions: dict, space: spaces.Box):
        """Find the first bad action and name its agent."""
        for agent, action in actions.items():
            try:
                a = np.asarray(action, dtype=np.float32)
            except (TypeError, ValueError):
                a = None
            if a is None or a.shape != (3,) or not np.all(np.isfinite(a)) or not space.contains(a):
                raise ValueError(
                    f"bad action for agent {agent!r}: expected a float array of shape (3,) inside "
                    f"{space} (heading/pi in [-1, 1], speed in [0, 1], kick in [0, 1]), got {action!r}")

    # ------------------------------------------------------------------ observations
    def _team_views(self) -> list[TeamView]:
        """Views of the home side, then the away side."""
        return [team_view(self.field, side, self._just_scored) for side in (self.home, 1 - self.home)]

    def view(self, team: str = "blue") -> TeamView:
        """What the robots of ``team`` ("blue" or "red") sense now, in their own frame: the input
        a scripted Team's ``act`` takes, so any Team can drive the agents of the env."""
        if team not in TEAM_NAMES:
            raise ValueError(f"team must be 'blue' or 'red', got {team!r}")
        return self._views[TEAM_NAMES.index(team)]

    def _observations(self) -> dict:
        c = self.config
        out = {}
        for t in range(len(self.sides)):
            view = self._views[t]
            obs = np.empty((self.n, N_PERCEPTUAL + N_KINEMATIC), np.float32)
            obs[:, :N_PERCEPTUAL] = perception(view)
            obs[:, N_PERCEPTUAL:N_PERCEPTUAL + 2] = view.own_pos
            obs[:, N_PERCEPTUAL + 2] = np.cos(view.own_heading)
            obs[:, N_PERCEPTUAL + 3] = np.sin(view.own_heading)
            obs[:, N_PERCEPTUAL + 4] = view.own_speed / c.max_speed
            obs[:, N_PERCEPTUAL + 5] = view.can_kick
            obs[:, N_PERCEPTUAL + 6] = np.arange(self.n) / max(self.n - 1, 1)
            for k in range(self.n):
                out[f"{TEAM_NAMES[t]}_{k}"] = obs[k]
        return out

    def _robot_name(self, i: int | None) -> str | None:
        if i is None:
            return None
        side, k = divmod(i, self.n)
        return f"{TEAM_NAMES[0 if side == self.home else 1]}_{k}"

    def _infos(self, goal: str | None) -> dict:
        f = self.field
        score = {"blue": int(f.score[self.home]), "red": int(f.score[1 - self.home])}
        toucher = self._robot_name(f.last_toucher)
        time = f.cycle * self.config.dt
        return {
            agent: {"score": dict(score), "time": time, "goal": goal, "last_toucher": toucher,
                    "can_kick": bool(self._views[self._agent_slot[agent][0]].can_kick[self._agent_slot[agent][1]])}
            for agent in self.possible_agents
        }

    def state(self) -> np.ndarray:
        f = self.field
        home, away = self._views
        ball_vel = f.ball_vel * np.array([1.0 if self.home == 0 else -1.0, 1.0])
        away_heading = np.pi - away.own_heading  # the away team's frame is the mirror of home's
        robots = [np.column_stack([pos, np.cos(h), np.sin(h), speed]).ravel()
                  for pos, h, speed in ((home.own_pos, home.own_heading, home.own_speed),
                                        (home.opp_pos, away_heading, away.own_speed))]
        elapsed = min(f.cycle / self.max_cycles, 1.0)
        return np.concatenate([home.ball, ball_vel, *robots, [elapsed]]).astype(np.float32)

    # ------------------------------------------------------------------ rendering
    def render(self):
        if self.render_mode is None:
            return None
        if self._renderer is None:
            from soccer_env.render import Renderer  # pygame only when asked to draw

            self._renderer = Renderer(self.config, human=self.render_mode == "human",
                                      fps=self.metadata["render_fps"])
        return self._renderer.draw(self.field, home=self.home, team_names=TEAM_NAMES)

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
