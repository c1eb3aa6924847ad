"""``MarketCoordinator``: the market team with its passive players' roles left to a learner.

## Description
The paper's sections 4 and 5: the home team plays the market (``MarketTeam``'s engine), but the
roles of its passive field players come from outside. Player 0 keeps goal and the primary attacker
(the market's auctioneer, with its pass auction) are run by the market every step, exactly as in
MarketTeam; every other field player plays the role its agent chose, with the same motor
behaviours. Several players may take the same role. The opponent is a scripted team.

## Agents
``blue_1`` .. ``blue_4``: the home team's field players.

## Action space
``Discrete(4)`` per agent: 0 ATTACKER, 1 SECOND (secondary attacker), 2 THIRD (third attacker),
3 DEFENDER (``market.Role``): an int, a numpy integer or a whole float such as 2.0, of shape ().
Anything else (a role outside 0..3, inf, NaN, an array, a string) raises ValueError naming the
agent, and nothing is applied. The agent that is the primary attacker has its action overridden
(``infos[agent]["overridden"]``) and its action mask allows ATTACKER only. A missing action
keeps the market's own role for that player; a disabled player's action is ignored.

## Observation space
``Box(shape=(33,), float32)`` per agent, the paper's 24 perceptual and 9 logical variables:

| index | variable |
| --- | --- |
| 0..23 | the 24 perceptual variables of ``soccer_env.sensing`` (ball, goals, 4 teammates, 5 opponents as (r, theta)) |
| 24..27 | C_ES of players 1, 2, 3, 4 as this agent's mailbox holds them (s) |
| 28..31 | C_defender of players 1, 2, 3, 4, likewise (s) |
| 32 | number (1..4) of the playing field player nearest the ball (ties: the lower number) |

A cost not heard yet, or of a disabled player, reads as the space's upper bound for it.

With ``mask_in_observation=True`` each observation is PettingZoo's classic-env form instead,
``Dict({"observation": Box(33), "action_mask": Box(0, 1, (4,), int8)})``, so learners that read
masks from the observation (Tianshou's ``PettingZooEnv``, RLlib's action-masking models) see the
override; the mask is the one in ``infos``.
``market_state(view, market, cost_high)`` computes these rows for the whole team, so a team playing
MarketQL outside the env (``marketql.team``) sees exactly what the learner saw in training.

## Rewards
The field's blue reward: +1 when blue scores, -1 when it concedes, summed over the field steps of
a decision; plus ``ball_progress_reward`` per metre the ball moves towards the opponents' goal (the
field's shaping, off by default). Every agent gets the same team reward.

## Episode end
All agents are truncated together after exactly ``max_cycles`` decisions. Each decision lasts
``decision_interval`` field steps (default 1, as in the paper: a decision every 50 ms); with k > 1
the env is semi-Markov (``infos[agent]["steps"]`` says how many field steps it lasted) and
``max_cycles`` defaults to a ten-minute game's 12,001 steps // k.

## Infos
The field's infos (score, time, goal, last_toucher, can_kick; ``""`` for no goal and no toucher,
never None) plus ``role`` (the ``Role``, an int, the market gives this player for the next
decision), ``overridden`` (bool), ``action_mask`` (int8, 4) and ``steps`` (int).

## Branching a game
``snapshot()`` / ``restore(snapshot)`` as in ``SoccerEnv`` (the field, the opponent, the market's
radio, memories and generator, the pending decision); copies and pickles carry the state too.

## Arguments
| argument | default | meaning |
| --- | --- | --- |
| ``opponent`` | ``"riy"`` | scripted away team (registered name or Team) |
| ``home_side`` | ``"west"`` | the end the home team defends |
| ``max_cycles`` | ``field_config.max_cycles // decision_interval`` | decisions per episode |
| ``decision_interval`` | 1 | field steps per decision (semi-MDP when > 1) |
| ``render_mode`` | None | ``"human"`` or ``"rgb_array"`` |
| ``field_config`` | ``FieldConfig()`` | the field |
| ``market_config`` | ``MarketConfig()`` | cost weights, auction, radio |
| ``ball_progress_reward`` | 0.0 | shaping weight per metre of ball progress |
| ``opponent_kwargs`` | None | keyword arguments for the opponent's constructor |
| ``mask_in_observation`` | False | Dict observations with the action mask (above) |

## Version History
- v1: the field's v1 (SoccerBots' rules by default, 12,001-step games, infos without None);
  role actions checked as whole numbers; ``mask_in_observation``; ``snapshot``/``restore``.
- v0: on the pymunk field; the action mask only in ``infos``.
"""

from __future__ import annotations

import copy
import math

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from soccer_env.config import FieldConfig
from soccer_env.envkit import CopiesCarryState, action_array, check_agents, whole_number
from soccer_env.jit import njit
from soccer_env.kernels import perceive
from soccer_env.sensing import N_PERCEPTUAL, TeamView
from soccer_env.soccer import SoccerEnv
from soccer_env.teams import Team

from market.config import MarketConfig
from market.engine import Market
from market.roles import N_ACTIONS, Role

N_LOGICAL = 9
N_STATE = N_PERCEPTUAL + N_LOGICAL


ROLES = tuple(Role(a) for a in range(N_ACTIONS))
ANY_ROLE = np.ones(N_ACTIONS, np.int8)
ATTACKER_ONLY = np.eye(N_ACTIONS, dtype=np.int8)[Role.ATTACKER]
"""The action masks: the primary attacker may only attack."""

MARKET_ROLES = (Role.ATTACKER, Role.GOALIE, Role.OUT)
"""Roles the market keeps whatever the learner chose: the primary attacker, the goalie, a removed player."""


def played_roles(market_roles: list[Role], chosen: dict[int, Role]) -> list[Role]:
    """Each player's role: the market's where it keeps it (or nothing was chosen), else the chosen one."""
    return [r if r in MARKET_ROLES or k not in chosen else chosen[k] for k, r in enumerate(market_roles)]


def cost_high(field_config: FieldConfig, market_config: MarketConfig) -> np.ndarray:
    """(2 (n - 1),) the observation space's upper bounds of the field players' C_ES, then
    C_defender: the longest drive and turn and every robot in the way."""
    m, c, n = market_config, field_config, field_config.n_players
    es_max = m.mu_1 * c.diagonal / c.max_speed + m.mu_2 * 2 * math.pi / c.max_turn_rate + m.mu_3 * (2 * n - 1)
    def_max = m.mu_5 * c.diagonal / c.max_speed + m.mu_6 * math.pi / c.max_turn_rate + m.mu_7 * (2 * n - 1)
    return np.concatenate([np.full(n - 1, es_max), np.full(n - 1, def_max)])


def market_state(view: TeamView, market: Market, cost_high: np.ndarray) -> np.ndarray:
    """(n - 1, 33) float32: the state of every field player (layout above), from the team's view
    and each player's radio mailbox after ``market.decide(view)``."""
    n, c = len(view.own_pos), view.field_config
    heard = np.array([box.c_es[1:] + box.c_defender[1:] for box in market.radio.mailboxes[1:]])
    obs = np.empty((n - 1, N_STATE), np.float32)
    state_rows(view.sight, heard, cost_high, c.half_length, c.robot_radius, obs)
    return obs


@njit
def state_rows(sight, heard, cost_high, half_length, radius, out):
    """The field players' rows of ``market_state``: the perceptual variables, then what each heard
    of the field players' costs (inf for a disabled player, all capped at ``cost_high``), then the
    number of the playing field player nearest the ball (ties: the lower number)."""
    n = sight.own_pos.shape[0]
    perceptual = np.empty((n, N_PERCEPTUAL))
    perceive(sight.own_pos, sight.opp_pos, sight.ball, half_length, radius, perceptual)
    nearest, best = 1, np.inf
    for k in range(1, n):
        d = math.hypot(sight.own_pos[k, 0] - sight.ball[0], sight.own_pos[k, 1] - sight.ball[1])
        if sight.active[k] and d < best:
            nearest, best = k, d
    for row in range(n - 1):
        out[row, :N_PERCEPTUAL] = perceptual[row + 1]
        for j in range(2 * (n - 1)):
            cost = heard[row, j] if sight.active[1 + j % (n - 1)] else np.inf
            out[row, N_PERCEPTUAL + j] = min(cost, cost_high[j])
        out[row, N_STATE - 1] = nearest


class MarketCoordinator(ParallelEnv, CopiesCarryState):
    metadata = {
        "render_modes": ["human", "rgb_array"],
        "name": "market_soccer_v1",
        "render_fps": 20,
        "is_parallelizable": True,
    }

    def __init__(
        self,
        opponent: str | Team = "riy",
        home_side: str = "west",
        max_cycles: int | None = None,
        decision_interval: int = 1,
        render_mode: str | None = None,
        field_config: FieldConfig | None = None,
        market_config: MarketConfig | None = None,
        ball_progress_reward: float = 0.0,
        opponent_kwargs: dict | None = None,
        mask_in_observation: bool = False,
    ):
        CopiesCarryState.__init__(
            self,
            opponent,
            home_side,
            max_cycles,
            decision_interval,
            render_mode,
            field_config,
            market_config,
            ball_progress_reward,
            opponent_kwargs,
            mask_in_observation,
        )
        if opponent is None:
            raise ValueError(
                "MarketCoordinator.opponent: expected a scripted team (a name or a Team), got None"
            )
        if market_config is not None and not isinstance(market_config, MarketConfig):
            kind = type(market_config).__name__
            raise ValueError(f"MarketCoordinator.market_config: expected a MarketConfig, got {kind}")
        field_config = field_config or FieldConfig()  # the field's env checks its type
        self.interval = whole_number("MarketCoordinator", "decision_interval", decision_interval)
        self.max_cycles = (
            field_config.max_cycles // self.interval
            if max_cycles is None
            else whole_number("MarketCoordinator", "max_cycles", max_cycles)
        )
        self.env = SoccerEnv(
            opponent=opponent,
            home_side=home_side,
            max_cycles=self.max_cycles * self.interval,
            render_mode=render_mode,
            field_config=field_config,
            ball_progress_reward=ball_progress_reward,
            opponent_kwargs=opponent_kwargs,
        )
        self.render_mode = render_mode
        self.field_config = field_config
        self.market = Market(field_config, market_config)
        n = self.n = field_config.n_players
        self.possible_agents = [f"blue_{k}" for k in range(1, n)]
        self.agents: list[str] = []

        self._cost_high = cost_high(field_config, self.market.market_config)
        self.mask_in_observation = bool(mask_in_observation)
        self.observation_spaces = dict.fromkeys(self.possible_agents, self._observation_space())
        self.action_spaces = dict.fromkeys(self.possible_agents, spaces.Discrete(N_ACTIONS))
        self.state_space = self.env.state_space

    def _observation_space(self) -> spaces.Space:
        """The 33-value state's Box (module docstring), in a Dict with the mask if asked."""
        perceptual, n = self.env.observation_space("blue_0"), self.n
        low = np.concatenate([perceptual.low[:N_PERCEPTUAL], np.zeros(2 * (n - 1)), [1]])
        high = np.concatenate([perceptual.high[:N_PERCEPTUAL], self._cost_high, [n - 1]])
        box = spaces.Box(low.astype(np.float32), high.astype(np.float32), dtype=np.float32)
        if not self.mask_in_observation:
            return box
        return spaces.Dict({"observation": box, "action_mask": spaces.Box(0, 1, (N_ACTIONS,), np.int8)})

    def observation_space(self, agent):
        return self.observation_spaces[agent]

    def action_space(self, agent):
        return self.action_spaces[agent]

    # ------------------------------------------------------------------ episode
    def reset(self, seed: int | None = None, options: dict | None = None):
        _, field_infos = self.env.reset(seed=seed, options=options)
        self.market.reset(self.env.np_random.spawn(1)[0])
        self.agents = self.possible_agents[:]
        self.decision = self.market.decide(self.env.view())
        infos = self._infos(field_infos, steps=0)
        return self._observations(infos), infos

    def step(self, actions: dict):
        if not self.agents:
            raise RuntimeError("step() called on a finished episode: call reset() first")
        chosen = self._roles(actions)
        reward, steps = 0.0, 0
        while True:
            roles = played_roles(self.decision.roles, chosen)
            reward += self.env.step_team(self.market.act(self.env.view(), self.decision, roles))
            steps += 1
            self.decision = self.market.decide(self.env.view())
            if steps == self.interval or not self.env.agents:
                break
        done = not self.env.agents
        rewards = dict.fromkeys(self.agents, reward)
        terminations = dict.fromkeys(self.agents, False)
        truncations = dict.fromkeys(self.agents, done)
        infos = self._infos(self.env.infos(), steps)
        observations = self._observations(infos)
        if done:
            self.agents = []
        return observations, rewards, terminations, truncations, infos

    def _roles(self, actions: dict) -> dict[int, Role]:
        """Checked actions as roles by player number."""
        check_agents(actions, self.possible_agents)
        expected = (
            f"a role 0..{N_ACTIONS - 1} (ATTACKER, SECOND, THIRD, DEFENDER), a whole number of shape ()"
        )
        chosen = {}
        for agent, action in actions.items():
            if type(action) is int and 0 <= action < N_ACTIONS:  # the common case, at a numpy call's cost
                a = action
            else:
                a = action_array(agent, action, (), expected)
                if not (np.isfinite(a) and a == np.round(a) and 0 <= a < N_ACTIONS):
                    raise ValueError(f"bad action for agent {agent!r}: expected {expected}, got {action!r}")
            chosen[int(agent[5:])] = ROLES[int(a)]
        return chosen

    # ------------------------------------------------------------------ observations
    def _observations(self, infos: dict) -> dict:
        rows = market_state(self.env.view(), self.market, self._cost_high)
        if self.mask_in_observation:
            return {
                a: {"observation": row, "action_mask": infos[a]["action_mask"]}
                for a, row in zip(self.possible_agents, rows)
            }
        return dict(zip(self.possible_agents, rows))

    def _infos(self, field_infos: dict, steps: int) -> dict:
        out = {}
        for agent in self.possible_agents:
            role = self.decision.roles[int(agent[5:])]
            overridden = role == Role.ATTACKER
            mask = (ATTACKER_ONLY if overridden else ANY_ROLE).copy()
            out[agent] = {
                **field_infos[agent],
                "role": role,
                "overridden": overridden,
                "action_mask": mask,
                "steps": steps,
            }
        return out

    def state(self) -> np.ndarray:
        return self.env.state()

    # ------------------------------------------------------------------ branching a game
    @property
    def started(self) -> bool:
        return self.env.started

    def view(self) -> TeamView:
        """What the home team senses now, in its own frame (``SoccerEnv.view``)."""
        return self.env.view()

    def snapshot(self) -> dict:
        """The whole state of the game and the market (module docstring), picklable."""
        return {
            "env": self.env.snapshot(),
            "market": copy.deepcopy(self.market),
            "decision": copy.deepcopy(self.decision),
            "agents": list(self.agents),
            "interval": self.interval,
        }

    def restore(self, snapshot: dict) -> None:
        """Go back to ``snapshot`` (from this env or one built with the same arguments)."""
        if not isinstance(snapshot, dict) or "market" not in snapshot:
            raise ValueError(
                f"restore() takes a dict from MarketCoordinator.snapshot(), got {type(snapshot).__name__}"
            )
        if (
            snapshot["interval"] != self.interval
            or snapshot["market"].market_config != self.market.market_config
        ):
            raise ValueError(
                "restore(): the snapshot is of a coordinator with another decision_interval or market_config"
            )
        self.env.restore(snapshot["env"])
        self.market = copy.deepcopy(snapshot["market"])
        self.decision = copy.deepcopy(snapshot["decision"])
        self.agents = list(snapshot["agents"])

    # ------------------------------------------------------------------ rendering
    def render(self):
        return self.env.render()

    def close(self):
        self.env.close()

    def disable(self, player: int, remove: bool = False) -> None:
        """Disable home player ``player`` for the rest of the game: it stands as an obstacle, or
        with ``remove`` leaves the field (``Field.disable``)."""
        self.env.field.disable(self.env.home * self.n + player, remove)
