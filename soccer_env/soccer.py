"""Five-a-side SoccerBots robot soccer as a PettingZoo ParallelEnv.

## Description
Two teams of five unicycle robots play on SoccerBots' ping-pong-table field (2.74 m x 1.525 m,
goals 0.5 m wide, corners cut by arcs), under SoccerBots' own rules (``FieldConfig(physics=
"soccerbots")``, the default) or pymunk rigid-body physics (``physics="rigid"``). The home
team's players are the agents ``blue_0``..``blue_4`` (0 keeps goal). The other team is a scripted team played inside the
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

Each action is one agent's real numbers, shape (3,) (a list, tuple or array). A value outside the
space is clipped into it, as MPE and pistonball do (RLlib without action normalisation and
Tianshou's DDPG send such values); with ``strict_actions=True`` it raises instead. A wrong shape,
NaN, infinity, a string or a complex number always raises ValueError naming the agent, and then
nothing is applied. An agent missing from the action dict keeps its heading and stands still.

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

``state()`` (``state_space``, 55 floats; before the first ``reset`` it raises RuntimeError) is the global state in the home team's frame: ball x, y,
vx, vy; then x, y, cos, sin, speed for blue_0..4 and for red_0..4; then the elapsed fraction of the
game.

## Rewards
+1 to every player of the scoring team and -1 to every player of the conceding team, in the step
of the goal. Optional shaping, off by default: ``ball_progress_reward`` times the metres the ball
moved towards the opponents' goal this step (to every player of the team).

## Episode end
No termination: a game is played to the clock. Every agent is truncated together after exactly
``max_cycles`` steps (default ``field_config.max_cycles``, 12,001 steps of 50 ms: a ten-minute game in
SoccerBots). Goals restart play from the kick-off spots, the conceding team kicking off; the shot
clock (60 s) and the stalled-ball rule put the ball back at the centre.

## Infos
Per agent, only numbers, booleans and strings (no None, which Tianshou's buffer reads as NaN):
``score`` (``{"blue": int, "red": int}``), ``time`` (s), ``goal`` (``"blue"`` or ``"red"`` when a
goal fell this step, else ``""``), ``last_toucher`` (agent-style name of the robot that last
touched the ball, such as ``"red_3"``, or ``""`` before anyone has) and ``can_kick`` (bool). The
empty-string sentinels are falsy, so ``if info["goal"]:`` reads as it did with None.

## Branching a game
``snapshot()`` returns a picklable dict of everything the next steps depend on (the field's
physics and rules, the scripted opponent's memory, every generator); ``restore(snapshot)`` goes
back to it on this env or on another built with the same arguments, so the same actions replay
the same trajectory. ``copy.copy``, ``copy.deepcopy`` and pickling carry a live env's state the
same way (an env never reset copies as a fresh one).

## Arguments
| argument | default | meaning |
| --- | --- | --- |
| ``opponent`` | ``"chaser"`` | scripted away team (name or Team), or None for self-play |
| ``home_side`` | ``"west"`` | the end the home team defends: ``"west"`` or ``"east"`` |
| ``max_cycles`` | ``field_config.max_cycles`` (12,001) | steps per episode |
| ``render_mode`` | None | ``"human"`` or ``"rgb_array"`` |
| ``field_config`` | ``FieldConfig()`` | every SoccerBots number (docs/env.md) |
| ``ball_progress_reward`` | 0.0 | shaping weight per metre of ball progress |
| ``opponent_kwargs`` | None | keyword arguments for the opponent's constructor |
| ``strict_actions`` | False | raise on an action outside the space instead of clipping it |

Where to start: a ten-minute game (12,001 steps) with +-1 rewards at goals only is a very sparse
problem; ``SHORT_GAME`` (``max_cycles=1200``, one minute, and ``ball_progress_reward=1.0``) is the
setting to begin learning with (docs/env.md, "Where to start").

## Version History
- v1: SoccerBots' own rules are the default physics (pymunk is ``physics="rigid"``); a game is
  SoccerBots' 12,001 steps and the west team kicks off first; out-of-range actions are clipped
  (``strict_actions`` raises); infos hold no None; ``snapshot``/``restore``; copies carry state.
- v0: the pymunk field; out-of-range actions raised; ``goal`` and ``last_toucher`` could be None.
"""

from __future__ import annotations

import copy

import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from pettingzoo import ParallelEnv

from configs import real
from soccer_env.config import FieldConfig
from soccer_env.engines import make_field
from soccer_env.envkit import CopiesCarryState, action_array, check_agents, whole_number
from soccer_env.field import SIDES, WEST
from soccer_env.match import game_streams
from soccer_env.sensing import N_PERCEPTUAL, TeamView, perception, team_view, to_own_frame
from soccer_env.teams import Team, make_team
from soccer_env.teams.base import check_commands, commands_of

N_KINEMATIC = 7
TEAM_NAMES = ("blue", "red")
#: The setting to start learning with: a one-minute game and the ball's progress as a
#: potential-based shaping (docs/env.md, "Where to start").
SHORT_GAME = {"max_cycles": 1200, "ball_progress_reward": 1.0}
NO_GOAL = NO_TOUCHER = ""  # the infos' sentinels: strings, never None


class SoccerEnv(ParallelEnv, CopiesCarryState):
    metadata = {
        "render_modes": ["human", "rgb_array"],
        "name": "soccer_v1",
        "render_fps": 20,
        "is_parallelizable": True,
    }

    def __init__(
        self,
        opponent: str | Team | None = "chaser",
        home_side: str = "west",
        max_cycles: int | None = None,
        render_mode: str | None = None,
        field_config: FieldConfig | None = None,
        ball_progress_reward: float = 0.0,
        opponent_kwargs: dict | None = None,
        strict_actions: bool = False,
    ):
        CopiesCarryState.__init__(
            self,
            opponent,
            home_side,
            max_cycles,
            render_mode,
            field_config,
            ball_progress_reward,
            opponent_kwargs,
            strict_actions,
        )
        self.field_config = self._checked(home_side, render_mode, field_config, ball_progress_reward)
        self.max_cycles = (
            self.field_config.max_cycles
            if max_cycles is None
            else whole_number("SoccerEnv", "max_cycles", max_cycles)
        )
        self.render_mode = render_mode
        self.ball_progress_reward = float(ball_progress_reward)
        self.strict_actions = bool(strict_actions)
        self.opponent = None if opponent is None else make_team(opponent, **(opponent_kwargs or {}))
        self.home = SIDES.index(home_side)
        n = self.n = self.field_config.n_players
        # controlled sides: the home side, and the away side in self-play
        self.sides = [self.home] if self.opponent is not None else [self.home, 1 - self.home]
        self.possible_agents = [f"{TEAM_NAMES[t]}_{k}" for t in range(len(self.sides)) for k in range(n)]
        self._agent_slot = {
            a: (t, k) for t in range(len(self.sides)) for k in range(n) for a in [f"{TEAM_NAMES[t]}_{k}"]
        }
        obs_space, act_space, self.state_space = self._spaces()
        self.observation_spaces = dict.fromkeys(self.possible_agents, obs_space)
        self.action_spaces = dict.fromkeys(self.possible_agents, act_space)
        self._action_form = (
            f"a float array of shape (3,) inside {act_space} (heading/pi in [-1, 1], "
            f"speed in [0, 1], kick in [0, 1])"
            f"{'' if self.strict_actions else '; out-of-range values are clipped'}"
        )
        self.field = make_field(self.field_config)
        self.agents: list[str] = []
        self._views: list[TeamView] | None = None  # None until the first reset
        self._renderer = None
        self._annotations: tuple[dict, list] = ({}, [])
        self.np_random, _ = seeding.np_random(None)

    def _checked(self, home_side, render_mode, field_config, ball_progress_reward) -> FieldConfig:
        """The arguments that are not counts, checked; the field's config."""
        if home_side not in SIDES:
            raise ValueError(f"SoccerEnv.home_side: expected 'west' or 'east', got {home_side!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            modes = self.metadata["render_modes"]
            raise ValueError(f"SoccerEnv.render_mode: expected one of {modes} or None, got {render_mode!r}")
        if field_config is not None and not isinstance(field_config, FieldConfig):
            raise ValueError(
                f"SoccerEnv.field_config: expected a FieldConfig, got {type(field_config).__name__}"
            )
        if not real().ok(ball_progress_reward):
            raise ValueError(
                f"SoccerEnv.ball_progress_reward: expected a finite number, got {ball_progress_reward!r}"
            )
        return field_config or FieldConfig()

    def _spaces(self) -> tuple[spaces.Box, spaces.Box, spaces.Box]:
        """Each agent's observation and action space, and the state's (module docstring)."""
        c, n = self.field_config, self.n
        x_max = c.half_length + c.goal_depth
        y_min = c.half_width + c.bench_gap  # a robot removed from the game sits on the bench
        low = [*np.tile([0.0, -np.pi], N_PERCEPTUAL // 2), -x_max, -y_min, -1, -1, 0, 0, 0]
        high = [*np.tile([c.diagonal, np.pi], N_PERCEPTUAL // 2), x_max, c.half_width, 1, 1, 1, 1, 1]
        observation = spaces.Box(np.array(low, np.float32), np.array(high, np.float32), dtype=np.float32)
        action = spaces.Box(
            np.array([-1, 0, 0], np.float32), np.array([1, 1, 1], np.float32), dtype=np.float32
        )
        robot, robot_hi, v = (
            [-x_max, -y_min, -1, -1, 0],
            [x_max, c.half_width, 1, 1, c.max_speed],
            c.kick_speed * 2,
        )
        state = spaces.Box(
            np.array([-x_max, -c.half_width, -v, -v] + robot * 2 * n + [0], np.float32),
            np.array([x_max, c.half_width, v, v] + robot_hi * 2 * n + [1], np.float32),
            dtype=np.float32,
        )
        return observation, action, state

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
            self.opponent.reset(self.field_config, away_rng)
        self.agents = self.possible_agents[:]
        self._just_scored = False
        self._views = self._team_views()
        observations = self._observations()
        self._goal = NO_GOAL
        infos = self.infos()
        if self.render_mode == "human":
            self.render()
        return observations, infos

    def step(self, actions: dict):
        if not self.agents:
            raise RuntimeError("step() called on a finished episode: call reset() first")
        rewards_by_team = self._advance(self._motors(actions))
        rewards = {f"{TEAM_NAMES[t]}_{k}": r for t, r in enumerate(rewards_by_team) for k in range(self.n)}
        done = not self.agents
        agents = self.possible_agents
        terminations, truncations = dict.fromkeys(agents, False), dict.fromkeys(agents, done)
        return self._observations(), rewards, terminations, truncations, self.infos()

    def step_team(self, commands: np.ndarray) -> float:
        """One step with the home team driven by ``commands``, (n, 3) motor commands as a
        scripted Team's ``act`` returns them (checked as every team's are; not in self-play):
        how envs built on the field (the market's coordinator) step it. Returns the home team's
        reward; no observations are built (``infos()`` and ``view()`` say what follows)."""
        if not self.agents:
            raise RuntimeError("step_team() called on a finished episode: call reset() first")
        if self.opponent is None:
            raise RuntimeError(
                "step_team() drives the home team against a scripted opponent; in self-play use step()"
            )
        motors = [None, None]
        motors[self.home] = check_commands("the home team", np.asarray(commands), self.n)
        return self._advance(motors)[0]

    def _advance(self, motors: list) -> list[float]:
        """The field's step from each side's motors (the opponent's from its team), the views of
        the next step and, at the game's end, no more agents; each controlled team's reward."""
        if self.opponent is not None:
            motors[1 - self.home] = commands_of(self.opponent, self._views[1])
        ball_before = self.field.ball_pos.copy()
        events = self.field.step_teams(motors[0], motors[1])
        self._just_scored = events.goal is not None
        self._goal = NO_GOAL if events.goal is None else TEAM_NAMES[0 if events.goal == self.home else 1]
        rewards = []
        for side in self.sides:
            r = 0.0
            if events.goal is not None:
                r = 1.0 if events.goal == side else -1.0
            elif self.ball_progress_reward:
                sign = 1.0 if side == 0 else -1.0  # the west team attacks +x
                r = self.ball_progress_reward * sign * (self.field.ball_pos[0] - ball_before[0])
            rewards.append(r)
        self._views = self._team_views()
        if self.field.cycle >= self.max_cycles:
            self.agents = []
        if self.render_mode == "human":
            self.render()
        return rewards

    # ------------------------------------------------------------------ actions
    def _motors(self, actions: dict) -> list[np.ndarray]:
        """Checked motor commands, indexed by side. Nothing is applied if any action is bad."""
        check_agents(actions, self.possible_agents)
        done = [a for a in actions if a not in self.agents]
        if done:
            raise ValueError(f"agent {done[0]!r} is done: it takes no more actions")
        space, expected = self.action_spaces[self.possible_agents[0]], self._action_form
        motors = [np.zeros((self.n, 3), np.float32) for _ in range(2)]
        for t, side in enumerate(self.sides):
            motors[side][:, 0] = self._views[t].own_heading / np.pi  # a silent agent keeps its heading
        if not actions:
            return motors
        batch = np.array([action_array(a, action, (3,), expected) for a, action in actions.items()])
        bad = ~np.isfinite(batch).all(axis=1)
        if self.strict_actions:
            bad |= ((batch < space.low) | (batch > space.high)).any(axis=1)
        if bad.any():
            agent = list(actions)[int(np.argmax(bad))]
            raise ValueError(f"bad action for agent {agent!r}: expected {expected}, got {actions[agent]!r}")
        np.clip(batch, space.low, space.high, out=batch)
        for agent, a in zip(actions, batch):
            t, k = self._agent_slot[agent]
            motors[self.sides[t]][k] = a
        return motors

    # ------------------------------------------------------------------ observations
    def _team_views(self) -> list[TeamView]:
        """Views of the home side, then the away side."""
        return [team_view(self.field, side, self._just_scored) for side in (self.home, 1 - self.home)]

    def view(self, team: str = "blue") -> TeamView:
        """What the robots of ``team`` ("blue" or "red") sense now, in their own frame: the input
        a scripted Team's ``act`` takes, so any Team can drive the agents of the env."""
        if team not in TEAM_NAMES:
            raise ValueError(f"team must be 'blue' or 'red', got {team!r}")
        self._require_reset("view()")
        return self._views[TEAM_NAMES.index(team)]

    def _observations(self) -> dict:
        c = self.field_config
        out = {}
        for t in range(len(self.sides)):
            view = self._views[t]
            obs = np.empty((self.n, N_PERCEPTUAL + N_KINEMATIC), np.float32)
            obs[:, :N_PERCEPTUAL] = perception(view)
            obs[:, N_PERCEPTUAL : N_PERCEPTUAL + 2] = view.own_pos
            obs[:, N_PERCEPTUAL + 2] = np.cos(view.own_heading)
            obs[:, N_PERCEPTUAL + 3] = np.sin(view.own_heading)
            obs[:, N_PERCEPTUAL + 4] = view.own_speed / c.max_speed
            obs[:, N_PERCEPTUAL + 5] = view.can_kick
            obs[:, N_PERCEPTUAL + 6] = np.arange(self.n) / max(self.n - 1, 1)
            for k in range(self.n):
                out[f"{TEAM_NAMES[t]}_{k}"] = obs[k]
        return out

    def _robot_name(self, i: int | None) -> str:
        if i is None:
            return NO_TOUCHER
        side, k = divmod(i, self.n)
        return f"{TEAM_NAMES[0 if side == self.home else 1]}_{k}"

    def infos(self) -> dict:
        """Every agent's infos after the last step (module docstring, "Infos")."""
        goal = self._goal
        f = self.field
        score = {"blue": int(f.score[self.home]), "red": int(f.score[1 - self.home])}
        toucher = self._robot_name(f.last_toucher)
        time = f.cycle * self.field_config.dt
        return {
            agent: {
                "score": dict(score),
                "time": time,
                "goal": goal,
                "last_toucher": toucher,
                "can_kick": bool(
                    self._views[self._agent_slot[agent][0]].can_kick[self._agent_slot[agent][1]]
                ),
            }
            for agent in self.possible_agents
        }

    def _require_reset(self, what: str) -> None:
        if not self.started:
            raise RuntimeError(f"{what} called before reset(): call reset() first")

    def state(self) -> np.ndarray:
        self._require_reset("state()")
        f = self.field
        home, away = self._views
        ball_vel = f.ball_vel * np.array([1.0 if self.home == 0 else -1.0, 1.0])
        away_heading = np.pi - away.own_heading  # the away team's frame is the mirror of home's
        robots = [
            np.column_stack([pos, np.cos(h), np.sin(h), speed]).ravel()
            for pos, h, speed in (
                (home.own_pos, home.own_heading, home.own_speed),
                (home.opp_pos, away_heading, away.own_speed),
            )
        ]
        elapsed = min(f.cycle / self.max_cycles, 1.0)
        return np.concatenate([home.ball, ball_vel, *robots, [elapsed]]).astype(np.float32)

    # ------------------------------------------------------------------ branching a game
    def _signature(self) -> tuple:
        """What two envs must share for one's snapshot to fit the other."""
        opponent = None if self.opponent is None else type(self.opponent).__name__
        return (type(self).__name__, self.field_config, self.home, opponent, self.max_cycles)

    def snapshot(self) -> dict:
        """The whole state of the game (module docstring, "Branching a game"), picklable."""
        self._require_reset("snapshot()")
        return {
            "signature": self._signature(),
            "field": self.field.snapshot(),
            "np_random": copy.deepcopy(self.np_random),
            "home_rng": copy.deepcopy(self.home_rng),
            "opponent": copy.deepcopy(self.opponent),
            "agents": list(self.agents),
            "just_scored": self._just_scored,
            "goal": self._goal,
        }

    def restore(self, snapshot: dict) -> None:
        """Go back to ``snapshot`` (from this env or one built with the same arguments); the
        snapshot stays usable. ``env.home_rng`` and the opponent are new objects afterwards."""
        if not isinstance(snapshot, dict) or "signature" not in snapshot:
            raise ValueError(
                f"restore() takes a dict from {type(self).__name__}.snapshot(), got {type(snapshot).__name__}"
            )
        if snapshot["signature"] != self._signature():
            raise ValueError(
                "restore(): the snapshot is of a different env (field config, home side, opponent "
                f"or max_cycles): {snapshot['signature']} != {self._signature()}"
            )
        self.field.restore(snapshot["field"])
        self.np_random = copy.deepcopy(snapshot["np_random"])
        self.home_rng = copy.deepcopy(snapshot["home_rng"])
        self.opponent = copy.deepcopy(snapshot["opponent"])
        self.agents = list(snapshot["agents"])
        self._just_scored = snapshot["just_scored"]
        self._goal = snapshot["goal"]
        self._views = self._team_views()

    @property
    def started(self) -> bool:
        """Whether ``reset`` has been called: only a started env has a state to snapshot."""
        return self._views is not None

    # ------------------------------------------------------------------ rendering
    def render(self):
        if self.render_mode is None:
            return None
        if self._renderer is None:
            from soccer_env.render import Renderer  # pygame only when asked to draw

            self._renderer = Renderer(
                self.field_config, human=self.render_mode == "human", fps=self.metadata["render_fps"]
            )
        labels, lines = self._annotations
        return self._renderer.draw(
            self.field, home=self.home, team_names=TEAM_NAMES, labels=labels, lines=lines
        )

    def annotate(self, labels: dict[int, str] | None = None, lines=()) -> None:
        """What the frames draw until the next call: ``labels`` (a word under home player k) and
        ``lines`` (((x, y), (x, y)) in the home team's frame), as a team's ``annotations`` says
        them (the market's roles and pass lane, for ``marketsoccer watch``)."""
        flip = to_own_frame  # its own inverse
        base = self.home * self.n
        self._annotations = (
            {base + k: word for k, word in (labels or {}).items()},
            [tuple(tuple(flip(np.asarray(p, float), self.home)) for p in line) for line in lines],
        )

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
