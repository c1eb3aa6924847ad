"""MarketQL, the paper's learned team: the market team with its passive players' roles chosen by
CMAC Q(lambda) (``marketql.team``), its training (``marketql.train``) and the paper's experiment
end to end (``marketql.reproduce``). It composes ``market`` and ``learners``; ``cli`` is a thin
layer over it."""

from marketql.roles import role_summary
from marketql.team import MarketQLTeam, load_policy

__all__ = ["MarketQLTeam", "load_policy", "role_summary"]
