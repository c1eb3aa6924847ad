"""CMAC tile coding and Q(lambda) learners for PettingZoo environments (no soccer knowledge here)."""

from learners.parallel import action_mask, flat, make_agents, run_episode
from learners.presets import StateLayout, paper_tiling, per_variable_tiling
from learners.qlambda import QLambdaAgent, QLambdaConfig
from learners.tiles import TileCoder, TileCoderConfig, TilingGroup

__all__ = [
    "QLambdaAgent",
    "QLambdaConfig",
    "StateLayout",
    "TileCoder",
    "TileCoderConfig",
    "TilingGroup",
    "action_mask",
    "flat",
    "make_agents",
    "paper_tiling",
    "per_variable_tiling",
    "run_episode",
]
