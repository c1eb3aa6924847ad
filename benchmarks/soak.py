"""The soak: random and adversarial play on both physics, every invariant checked every step.

    python benchmarks/soak.py [--steps 20000] [--physics soccerbots|rigid|both] [--styles a,b]
                              [--seed 0]

Plays ``--steps`` steps per physics through the PettingZoo env in self-play
(``soccer_env.parallel_env(opponent=None, field_config=FieldConfig(physics=...))``), in segments of
``SEGMENT`` steps that cycle through the play styles of ``STYLES`` (or those ``--styles`` names):
random actions; all ten robots driving at the ball and kicking every step (the scene that once
squeezed the rigid ball out of the field); crowding a corner with the ball thrown into it; the goal
mouths, with the ball rolling in and robots driving into the nets; spinning on the spot; and kicks
that flip direction every step.
After every step it checks (``Checker``):

- ``nan``: every observation, reward, ``state()`` and the field's state finite;
- ``obs_space``, ``state_space``: observations and ``state()`` inside their spaces;
- ``robot_out``, ``ball_out``: robots and ball where the physics keeps them. SoccerBots' rules
  (docs/rules.md, Where things can be): robot centres |x| <= L - r (1.31), |y| <= W - r (0.7025) and
  corner_radius + r (1.06) from every corner centre; the ball's centre |y| <= W and |x| <= L (a
  push leaves it at most on the wall lines, its own moves stop short, a goal puts it back at the
  centre), L + ball_radius at the west end with ``west_end_slip``. The rigid physics: no robot or
  ball more than ``RIGID_TOLERANCE`` (5 mm) into a wall of its outline (rigid.outline);
- ``robot_overlap``: SoccerBots' robots never overlap (centres >= 2r - 1e-9 apart); rigid ones by
  at most 5 mm; ``ball_in_robot`` (rigid only, where the ball is a disc): at most 5 mm, except in
  the step a restart puts the ball on the centre spot whoever stands there (SoccerBots' rule);
- ``ball_in_corner`` (SoccerBots' rules): the ball's centre at most one robot step (max_speed *
  dt, 15 mm) inside a corner circle: pushes ignore the corners, and a robot whose move was
  cancelled pushes from its intended centre, up to one step nearer the corner than it stands;
  ``worst`` reports the deepest;
- ``score``: the score changes only in the step of a goal, by one, for the team that scored;
- ``memory``: the resident set grows by at most ``RSS_GROWTH_MB`` from the end of the warm-up to
  the end of the run.

Prints progress and the worst figures per physics, then as its last line one JSON object:
``steps``, ``violations`` (counts by kind), ``rss_mb_start``, ``rss_mb_end``, ``worst`` (mm) and
``steps_per_s``, each keyed by physics.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import time

import numpy as np

import soccer_env
from soccer_env import FieldConfig

SEGMENT = 400
"""Steps each play style lasts before the next takes over."""
STYLES = ("random", "chase", "corners", "goal_mouths", "spinning", "flipping_kicks")
RIGID_TOLERANCE = 0.005
"""How far (m) the rigid physics may let a body into a wall, a robot or the ball (docs/env.md, the rigid physics and the soak)."""
RSS_GROWTH_MB = 32.0
WARMUP = 2_000
"""Steps before the resident set is first measured: compiled kernels and caches in place."""
KINDS = (
    "nan",
    "obs_space",
    "state_space",
    "robot_out",
    "ball_out",
    "robot_overlap",
    "ball_in_robot",
    "ball_in_corner",
    "score",
    "memory",
)


def rss_mb() -> float:
    """The resident set of this process now, in MB (Linux /proc; elsewhere the peak so far)."""
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
    except OSError:
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


class Player:
    """Actions of one play style for every agent, from the env's team views (own frames)."""

    def __init__(self, env, rng: np.random.Generator):
        self.env, self.rng = env, rng
        c = env.field_config
        self.corners = np.array([(sx * c.half_length, sy * c.half_width) for sx in (1, -1) for sy in (1, -1)])
        self.mouths = np.array(
            [
                (sx * (c.half_length + c.goal_depth), sy * 0.8 * c.goal_half_width)
                for sx in (1, -1)
                for sy in (1, -1)
            ]
        )

    def start(self, style: str) -> None:
        """A new segment: some styles throw the ball into the place they test."""
        env, rng, c = self.env, self.rng, self.env.field_config
        f = env.field
        if style in ("corners", "goal_mouths"):
            targets = self.corners if style == "corners" else self.mouths
            target = targets[rng.integers(len(targets))]
            start = np.clip(
                0.6 * target,
                [-c.half_length + 0.3, -c.half_width + 0.3],
                [c.half_length - 0.3, c.half_width - 0.3],
            )
            clear = np.hypot(*(f.robot_pos - start).T).min() > c.robot_radius + c.ball_radius + 0.01
            if clear:  # never throw the ball into a robot: that would test the thrower, not the physics
                heading = math.atan2(*(target - start)[::-1])
                f.place_ball(start, c.kick_speed * np.array([math.cos(heading), math.sin(heading)]))

    def actions(self, style: str, step: int) -> dict:
        env, rng = self.env, self.rng
        out = {}
        for team in ("blue", "red"):
            view = env.view(team)
            pos, heading = view.own_pos, view.own_heading
            to_ball = np.arctan2(view.ball[1] - pos[:, 1], view.ball[0] - pos[:, 0])
            kick = np.ones(len(pos))
            speed = np.ones(len(pos))
            if style == "random":
                act = rng.uniform([-1, 0, 0], [1, 1, 1], (len(pos), 3))
                idle = rng.uniform(size=len(pos)) < 0.2  # an agent missing from the dict stands
                for k in range(len(pos)):
                    if not idle[k]:
                        out[f"{team}_{k}"] = act[k].astype(np.float32)
                continue
            if style == "chase":
                aim = to_ball
            elif style == "corners":
                corner = self.corners[np.argmin(np.hypot(*(self.corners - view.ball).T))]
                aim = np.where(
                    np.arange(len(pos)) % 2 == 0,
                    to_ball,
                    np.arctan2(corner[1] - pos[:, 1], corner[0] - pos[:, 0]),
                )
            elif style == "goal_mouths":
                mouth = self.mouths[(np.arange(len(pos)) + step // 50) % len(self.mouths)]
                aim = np.where(
                    np.arange(len(pos)) < 2,
                    to_ball,
                    np.arctan2(mouth[:, 1] - pos[:, 1], mouth[:, 0] - pos[:, 0]),
                )
            elif style == "spinning":
                aim = heading + np.pi * 0.9 * (1 if step % 2 else -1)
                kick = np.full(len(pos), step % 2)
            else:  # flipping kicks: at the ball, then away from it, kicking all the while
                aim = to_ball + (np.pi if step % 2 else 0.0)
                speed = np.full(len(pos), 0.5 + 0.5 * (step % 3 == 0))
            aim = (np.asarray(aim) + np.pi) % (2 * np.pi) - np.pi
            for k in range(len(pos)):
                out[f"{team}_{k}"] = np.array([aim[k] / np.pi, speed[k], kick[k]], np.float32)
        return out


class Checker:
    """Every invariant of the module docstring, on the env after a step; counts and worst figures."""

    def __init__(self, env):
        self.env = env
        c = self.field_config = env.field_config
        self.rigid = c.physics == "rigid"
        self.violations = dict.fromkeys(KINDS, 0)
        kinds = ("robot_wall_mm", "ball_wall_mm", "robot_overlap_mm", "ball_in_robot_mm", "ball_in_corner_mm")
        self.worst = dict.fromkeys(kinds, 0.0)
        self.first = {}
        agent = env.possible_agents[0]
        space = env.observation_space(agent)
        self.obs_low, self.obs_high = space.low, space.high
        self.i, self.j = np.triu_indices(2 * c.n_players, 1)
        if self.rigid:
            from soccer_env.rigid import outline, penetration

            self.outline, self.penetration = outline(c), penetration
        self.score = np.zeros(2, dtype=np.int64)

    def flag(self, kind: str, step: int, detail: str) -> None:
        self.violations[kind] += 1
        if kind not in self.first:
            self.first[kind] = f"step {step}: {detail}"
            print(f"  VIOLATION {kind} at step {step}: {detail}", flush=True)

    def reset(self) -> None:
        self.score[:] = 0

    def check(self, step: int, obs: dict, rewards: dict, infos: dict) -> None:
        env, f = self.env, self.env.field
        batch = np.stack([obs[a] for a in env.possible_agents])
        state = env.state()
        rewards = np.array(list(rewards.values()))
        values = [batch, state, rewards, f.robot_pos, f.ball_pos, f.ball_vel, f.heading]
        if not all(np.isfinite(v).all() for v in values):
            self.flag("nan", step, "a non-finite observation, reward, state or field value")
            return
        if (
            batch.dtype != np.float32
            or batch.shape[1:] != self.obs_low.shape
            or ((batch < self.obs_low).any() or (batch > self.obs_high).any())
        ):
            bad = np.argwhere((batch < self.obs_low) | (batch > self.obs_high))
            self.flag("obs_space", step, f"observation (agent, index) {bad[:3].tolist()} outside its space")
        if not env.state_space.contains(state):
            bad = np.flatnonzero((state < env.state_space.low) | (state > env.state_space.high))
            self.flag("state_space", step, f"state() indices {bad[:5].tolist()} outside state_space")
        self._field(step)
        self._score(step, infos)

    def _field(self, step: int) -> None:
        c, f = self.field_config, self.env.field
        present = ~f.removed
        pos = f.robot_pos[present]
        R, r, L, W = c.robot_radius, c.ball_radius, c.half_length, c.half_width
        i, j = self.i, self.j
        keep = present[i] & present[j]
        overlap = 2 * R - np.hypot(*(f.robot_pos[i[keep]] - f.robot_pos[j[keep]]).T).min()
        self.worst["robot_overlap_mm"] = max(self.worst["robot_overlap_mm"], 1000 * overlap)
        if self.rigid:
            robot_wall = self.penetration(self.outline, pos, R).max()
            ball_wall = self.penetration(self.outline, f.ball_pos[None], r)[0]
            placed = not f.ball_pos.any()  # a restart's centre spot, whoever stands there
            ball_in = R + r - np.hypot(*(pos - f.ball_pos).T).min()
            self.worst["robot_wall_mm"] = max(self.worst["robot_wall_mm"], 1000 * robot_wall)
            self.worst["ball_wall_mm"] = max(self.worst["ball_wall_mm"], 1000 * ball_wall)
            if not placed:
                self.worst["ball_in_robot_mm"] = max(self.worst["ball_in_robot_mm"], 1000 * ball_in)
            tol = RIGID_TOLERANCE
            if robot_wall > tol:
                self.flag("robot_out", step, f"a robot {1000 * robot_wall:.1f} mm into a wall")
            if ball_wall > tol:
                self.flag("ball_out", step, f"the ball {1000 * ball_wall:.1f} mm into a wall at {f.ball_pos}")
            if overlap > tol:
                self.flag("robot_overlap", step, f"robots overlapping by {1000 * overlap:.1f} mm")
            if ball_in > tol and not placed:
                self.flag("ball_in_robot", step, f"the ball {1000 * ball_in:.1f} mm inside a robot")
            return
        eps = 1e-9
        cx, cy = c.corner_centre  # the NE one; |x|, |y| fold the others onto it
        corner = np.hypot(np.abs(pos[:, 0]) - cx, np.abs(pos[:, 1]) - cy).min()
        wall = max(
            np.abs(pos[:, 0]).max() - (L - R), np.abs(pos[:, 1]).max() - (W - R), c.corner_radius + R - corner
        )
        self.worst["robot_wall_mm"] = max(self.worst["robot_wall_mm"], 1000 * wall)
        if wall > eps:
            self.flag("robot_out", step, f"a robot centre {1000 * wall:.3f} mm past its limits")
        if overlap > eps:
            self.flag("robot_overlap", step, f"robots overlapping by {1000 * overlap:.3f} mm")
        x, y = f.ball_pos
        # a push ignores the corners: a cancelled move's intended centre pushes the ball up to one
        # robot step inside a corner circle, never deeper (docs/rules.md, What pushes can do)
        depth = c.corner_radius - math.hypot(abs(x) - cx, abs(y) - cy)
        self.worst["ball_in_corner_mm"] = max(self.worst["ball_in_corner_mm"], 1000 * depth)
        if depth > c.max_speed * c.dt + eps:
            self.flag(
                "ball_in_corner", step, f"the ball's centre {1000 * depth:.3f} mm inside a corner circle"
            )
        x_limit = L + (r if c.west_end_slip and x < 0 else 0.0)
        if abs(y) > W + eps or abs(x) > x_limit + eps:
            self.flag(
                "ball_out", step, f"the ball's centre at {f.ball_pos} past |x| <= {x_limit}, |y| <= {W}"
            )

    def _score(self, step: int, infos: dict) -> None:
        info = infos[self.env.possible_agents[0]]
        score = np.array([info["score"]["blue"], info["score"]["red"]])
        expected = self.score.copy()
        if info["goal"]:  # "blue", "red", or "" in a step without a goal
            expected[("blue", "red").index(info["goal"])] += 1
        if (score != expected).any():
            self.flag(
                "score", step, f"score {score.tolist()} after {self.score.tolist()}, goal {info['goal']}"
            )
        self.score = score


def soak(physics: str, steps: int, seed: int = 0, report_every: int = 100_000, styles=STYLES) -> dict:
    """``steps`` steps of ``styles`` in turn on ``physics``; the checker's counts and figures."""
    env = soccer_env.parallel_env(opponent=None, field_config=FieldConfig(physics=physics))
    rng = np.random.default_rng(seed)
    player, checker = Player(env, rng), Checker(env)
    episode = 0
    env.reset(seed=seed)
    rss_start = rss_mb()
    t0 = time.perf_counter()
    for step in range(steps):
        if not env.agents:
            episode += 1
            env.reset(seed=seed + 1000 * episode)
            checker.reset()
        style = styles[(step // SEGMENT) % len(styles)]
        if step % SEGMENT == 0:
            player.start(style)
        obs, rewards, _, _, infos = env.step(player.actions(style, step))
        checker.check(step, obs, rewards, infos)
        if step + 1 == min(WARMUP, steps):
            rss_start = rss_mb()
        if (step + 1) % report_every == 0:
            rate = (step + 1) / (time.perf_counter() - t0)
            print(
                f"  {physics}: {step + 1:,} steps, {sum(checker.violations.values())} violations, "
                f"RSS {rss_mb():.0f} MB, {rate:,.0f} steps/s",
                flush=True,
            )
    rss_end = rss_mb()
    if rss_end - rss_start > RSS_GROWTH_MB:
        checker.flag("memory", steps, f"RSS grew from {rss_start:.0f} to {rss_end:.0f} MB")
    worst = {k: round(float(v), 3) for k, v in checker.worst.items()}
    return {
        "steps": steps,
        "violations": checker.violations,
        "rss_mb_start": round(rss_start, 1),
        "rss_mb_end": round(rss_end, 1),
        "worst": worst,
        "steps_per_s": round(steps / (time.perf_counter() - t0)),
        "first": checker.first,
        "episodes": episode + 1,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--steps", type=int, default=20_000, help="steps per physics")
    parser.add_argument("--physics", choices=("soccerbots", "rigid", "both"), default="both")
    parser.add_argument("--styles", default=",".join(STYLES), help=f"comma-separated, of {', '.join(STYLES)}")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    if args.steps < 1:
        parser.error(f"--steps must be a positive number of steps, got {args.steps}")
    styles = tuple(args.styles.split(","))
    if not set(styles) <= set(STYLES):
        parser.error(f"--styles must name some of {', '.join(STYLES)}, got {args.styles!r}")
    names = ("soccerbots", "rigid") if args.physics == "both" else (args.physics,)
    results = {}
    for name in names:
        print(
            f"{name}: {args.steps:,} steps of {', '.join(styles)} ({SEGMENT} steps each in turn)", flush=True
        )
        results[name] = res = soak(name, args.steps, args.seed, max(args.steps // 10, 1000), styles)
        bad = {k: v for k, v in res["violations"].items() if v}
        print(
            f"{name}: {res['steps']:,} steps at {res['steps_per_s']:,} steps/s, "
            f"violations {bad or 'none'}, "
            f"RSS {res['rss_mb_start']} -> {res['rss_mb_end']} MB, worst (mm) {res['worst']}",
            flush=True,
        )
    keys = ("steps", "violations", "rss_mb_start", "rss_mb_end", "worst", "steps_per_s")
    print(json.dumps({k: {name: results[name][k] for name in names} for k in keys}))


if __name__ == "__main__":
    main()
