"""MarketTeam when robots are lost and messages are lost or late: the paper's claim of robustness,
measured. One condition at a time around the intact team, against riy and aikhomog:

- 1 or 2 field robots lost (players 4, then 3: taken off the field) at the kick-off or at half
  time;
- 10, 30 or 50% of the broadcasts lost (CommConfig.loss);
- the broadcasts 2 or 5 steps late (CommConfig.latency).

Per condition and opponent: the mean goal difference with its 95% CI over ``--games`` games from
both ends, and whether every role the playing robots can fill was filled at every step (goalie while
player 0 plays; then the attacker, the defender, the second and the third attacker, as many as
there are playing field players).

    python benchmarks/robustness.py [--games 20] [--minutes 10] [--workers 2] [--plot docs/img/robustness.png]

Seeds start at 2000: none of the paper's tables (0-99, 1000-1099) nor the tuner's (>= 1,000,000).
The last line is one JSON object: {"conditions": [{"opponent", "robots_lost", "lost_at",
"message_loss", "latency", "games", "mean_gd", "ci_low", "ci_high", "roles_always_filled"}, ...]}.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import dataclass

import numpy as np

from soccer_env import FieldConfig, play_match

from experiments.runner import GameSpec, kwargs_of, run_games
from experiments.stats import mean_ci
from market import Role
from market.team import MarketTeam

OPPONENTS = ("riy", "aikhomog")
LOST_ORDER = (4, 3)
"""The field players taken off, in this order."""


@dataclass(frozen=True)
class Condition:
    robots_lost: int = 0
    lost_at: str = "kickoff"
    """"kickoff" or "half": when the robots are taken off."""
    message_loss: float = 0.0
    latency: int = 0

    @property
    def label(self) -> str:
        parts = []
        if self.robots_lost:
            parts.append(f"{self.robots_lost} lost at {self.lost_at}")
        if self.message_loss:
            parts.append(f"{self.message_loss:.0%} message loss")
        if self.latency:
            parts.append(f"{self.latency}-step latency")
        return ", ".join(parts) or "intact"


CONDITIONS = [
    Condition(),
    Condition(robots_lost=1),
    Condition(robots_lost=2),
    Condition(robots_lost=1, lost_at="half"),
    Condition(robots_lost=2, lost_at="half"),
    Condition(message_loss=0.1),
    Condition(message_loss=0.3),
    Condition(message_loss=0.5),
    Condition(latency=2),
    Condition(latency=5),
]


def expected_roles(active: np.ndarray) -> set:
    """The roles a team with these players playing must fill."""
    field = int(active[1:].sum())
    roles = {Role.GOALIE} if active[0] else set()
    return roles | set((Role.ATTACKER, Role.DEFENDER, Role.SECOND, Role.THIRD)[:field])


def play_condition(spec: GameSpec):
    """One game of a condition (its robots lost ride in the home team's keyword arguments)."""
    kwargs = dict(spec.home_kwargs)
    lost, at = kwargs.pop("robots_lost"), kwargs.pop("lost_at")
    team = MarketTeam(**kwargs)
    steps = spec.max_cycles
    when = 0 if at == "kickoff" else steps // 2
    home = 0 if spec.home_side == "west" else 1
    filled = [True]

    def on_step(field, events) -> None:
        if field.cycle == when + 1:
            for k in LOST_ORDER[:lost]:
                field.disable(home * field.n + k, remove=True)
        decision = team.market.last
        if decision is not None:
            active = field.active[home * field.n : (home + 1) * field.n]
            filled[0] &= expected_roles(active) <= set(decision.roles)

    result = play_match(
        team, spec.away, seed=spec.seed, max_cycles=steps, home_side=spec.home_side, on_step=on_step
    )
    result.home_stats = {"roles_always_filled": filled[0]}
    return result


def specs(condition: Condition, opponent: str, games: int, minutes: float, seed: int) -> list[GameSpec]:
    kwargs = {
        "robots_lost": condition.robots_lost,
        "lost_at": condition.lost_at,
        "comm": {"loss": condition.message_loss, "latency": condition.latency},
    }
    steps = FieldConfig().cycles(minutes)
    return [
        GameSpec(
            "market",
            opponent,
            seed=seed + i // 2,
            home_side=("west", "east")[i % 2],
            max_cycles=steps,
            home_kwargs=kwargs_of(kwargs),
        )
        for i in range(games)
    ]


def plot(rows: list[dict], path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    labels = list(dict.fromkeys(r["label"] for r in rows))
    for j, opponent in enumerate(OPPONENTS):
        mine = [
            next(r for r in rows if r["label"] == label and r["opponent"] == opponent) for label in labels
        ]
        x = np.arange(len(labels)) + (j - 0.5) * 0.3
        means = np.array([r["mean_gd"] for r in mine])
        err = np.array([[r["mean_gd"] - r["ci_low"], r["ci_high"] - r["mean_gd"]] for r in mine]).T
        ax.errorbar(x, means, yerr=err, fmt="o", capsize=3, label=f"v {opponent}")
        ax.axhline(mine[0]["mean_gd"] - 1.0, color=f"C{j}", lw=0.8, ls="--")
    ax.set_xticks(np.arange(len(labels)), labels, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("mean goal difference [95% CI]")
    ax.set_title("MarketTeam robustness (dashed: intact minus 1.0)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--games", type=int, default=20, help="games per condition and opponent, both ends")
    ap.add_argument("--minutes", type=float, default=10.0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--seed", type=int, default=2000)
    ap.add_argument("--results", default=None, help="JSON-lines file of finished games: rerun to resume")
    ap.add_argument("--plot", default=None, help="PNG of the table")
    args = ap.parse_args()
    plan = [(c, o, specs(c, o, args.games, args.minutes, args.seed)) for c in CONDITIONS for o in OPPONENTS]
    report = run_games(
        [s for *_, group in plan for s in group],
        workers=args.workers,
        results_path=args.results,
        game=play_condition,
    )
    results = iter(report.results)
    rows = []
    print(f"{'condition':34s} {'opponent':9s} {'games':>5s} {'mean GD [95% CI]':>22s} roles filled")
    for condition, opponent, group in plan:
        played = [next(results) for _ in group]
        gd = [r.goal_difference for r in played if r is not None]
        mean, (lo, hi) = mean_ci(gd)
        filled = all(r.home_stats["roles_always_filled"] for r in played if r is not None)
        rows.append(
            {
                "label": condition.label,
                "opponent": opponent,
                "robots_lost": condition.robots_lost,
                "lost_at": condition.lost_at if condition.robots_lost else None,
                "message_loss": condition.message_loss,
                "latency": condition.latency,
                "games": len(gd),
                "mean_gd": round(mean, 3),
                "ci_low": round(lo, 3),
                "ci_high": round(hi, 3),
                "roles_always_filled": filled,
            }
        )
        print(
            f"{condition.label:34s} {opponent:9s} {len(gd):5d} {mean:+7.2f} [{lo:+6.2f}, {hi:+6.2f}]   {filled}"
        )
    intact = {r["opponent"]: r["mean_gd"] for r in rows if r["label"] == "intact"}
    graceful = all(
        r["mean_gd"] >= intact[r["opponent"]] - 1.0
        for r in rows
        if (r["robots_lost"] == 1 and not r["message_loss"])
        or (r["message_loss"] == 0.3 and not r["robots_lost"])
    )
    print(
        f"every condition with one robot lost or 30% message loss within 1.0 of the intact team: {graceful}"
    )
    if args.plot:
        plot(rows, args.plot)
    print(json.dumps({"conditions": [{k: v for k, v in r.items() if k != "label"} for r in rows]}))


if __name__ == "__main__":
    main()
