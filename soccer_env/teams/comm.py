"""CommTeam, TeamBots' demonstration of robot communication, ported from its source
(docs/teams.md, CommTeam).

Its source is BasicTeam's, line for line, plus messages that change nothing: every step, after
the motor commands and the kick, player 3 sends the string "3 can kick" to robot 2 whenever it
can kick, and every robot prints whatever it has received. No decision reads a message, so it plays
BasicTeam's games move for move (in the original league too: against SchemaDemo both lose 8-20
and 4-22). The port is therefore BasicTeam's rule itself (basic.py), under CommTeam's name; the
messages, which only print, are left out.
"""

from __future__ import annotations

from soccer_env.teams.basic import BasicTeam


class CommTeam(BasicTeam):
    """CommTeam: BasicTeam's posts and kick-whenever-it-can, plus messages that change nothing."""

    name = "comm"
    tags = ("classic",)
