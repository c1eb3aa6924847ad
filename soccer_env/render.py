"""Drawing the field with pygame: lines, goals, robots in team colours with heading and number,
the ball, the score and the clock, and what a team says of itself (labels under its robots, lines
such as a pass's lane). ``rgb_array`` frames are (H, W, 3) uint8."""

from __future__ import annotations

import math
import os

import numpy as np

from soccer_env.config import FieldConfig

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
import pygame  # noqa: E402

SCALE = 220  # pixels per metre
MARGIN = 0.16  # metres of border around the walls
COLOURS = {
    "grass": (34, 120, 52),
    "line": (235, 235, 235),
    "wall": (60, 60, 60),
    "blue": (40, 90, 220),
    "red": (210, 50, 50),
    "ball": (255, 150, 20),
    "text": (255, 255, 255),
    "disabled": (120, 120, 120),
    "note": (255, 235, 120),
}


class Renderer:
    def __init__(self, config: FieldConfig, human: bool, fps: int):
        self.config = config
        self.human = human
        self.fps = fps
        self.size = (
            int(2 * (config.half_length + MARGIN) * SCALE),
            int(2 * (config.half_width + MARGIN) * SCALE),
        )
        if human:
            pygame.init()
            self.screen = pygame.display.set_mode(self.size)
            pygame.display.set_caption("marketsoccer")
            self.clock = pygame.time.Clock()
        else:
            pygame.font.init()  # frames only: no display, no audio
        self.surface = pygame.Surface(self.size)
        self.font = pygame.font.Font(None, 18)
        self.big_font = pygame.font.Font(None, 28)
        self.background = self._draw_background()

    def px(self, x: float, y: float) -> tuple[int, int]:
        c = self.config
        return (int((x + c.half_length + MARGIN) * SCALE), int((c.half_width + MARGIN - y) * SCALE))

    def _draw_background(self) -> pygame.Surface:
        c = self.config
        bg = pygame.Surface(self.size)
        bg.fill(COLOURS["wall"])
        L, W, g, d = c.half_length, c.half_width, c.goal_half_width, c.goal_depth
        pygame.draw.rect(bg, COLOURS["grass"], pygame.Rect(self.px(-L, W), (2 * L * SCALE, 2 * W * SCALE)))
        for s in (1, -1):
            pygame.draw.rect(
                bg,
                COLOURS["grass"],
                pygame.Rect(self.px(min(s * L, s * (L + d)), g), (d * SCALE, 2 * g * SCALE)),
            )
            pygame.draw.line(bg, COLOURS["line"], self.px(s * L, g), self.px(s * L, -g), 2)
        # the corner arcs, filled with wall colour
        for cx, cy in c.corner_centres:
            pygame.draw.circle(bg, COLOURS["wall"], self.px(cx, cy), int(c.corner_radius * SCALE))
        pygame.draw.rect(bg, COLOURS["wall"], pygame.Rect(0, 0, self.size[0], int(MARGIN * SCALE)))
        pygame.draw.rect(
            bg,
            COLOURS["wall"],
            pygame.Rect(0, self.size[1] - int(MARGIN * SCALE), self.size[0], int(MARGIN * SCALE) + 1),
        )
        pygame.draw.line(bg, COLOURS["line"], self.px(0, W), self.px(0, -W), 1)
        pygame.draw.circle(bg, COLOURS["line"], self.px(0, 0), int(0.15 * SCALE), 1)
        for s in (1, -1):  # defense zones, drawn only
            x0 = s * L
            x1 = s * (L - 0.225)
            pygame.draw.lines(
                bg,
                COLOURS["line"],
                False,
                [self.px(x0, 0.5), self.px(x1, 0.5), self.px(x1, -0.5), self.px(x0, -0.5)],
                1,
            )
        return bg

    def draw(
        self, field, home: int, team_names: tuple[str, str], labels: dict | None = None, lines=()
    ) -> np.ndarray | None:
        """One frame. ``labels`` maps a robot's absolute index to a word drawn under it; ``lines``
        are ((x, y), (x, y)) segments in the absolute frame, drawn dashed under the robots."""
        c = self.config
        surf = self.surface
        surf.blit(self.background, (0, 0))
        for start, end in lines:
            self._dashed(self.px(*start), self.px(*end))
        r = max(int(c.robot_radius * SCALE), 2)
        for i in range(2 * field.n):
            side, k = divmod(i, field.n)
            team = team_names[0 if side == home else 1]
            colour = COLOURS[team] if field.active[i] else COLOURS["disabled"]
            x, y = field.robot_pos[i]
            centre = self.px(x, y)
            pygame.draw.circle(surf, colour, centre, r)
            h = field.heading[i]
            tip = self.px(x + c.robot_radius * math.cos(h), y + c.robot_radius * math.sin(h))
            pygame.draw.line(surf, COLOURS["text"], centre, tip, 2)
            label = self.font.render(str(k), True, COLOURS["text"])
            surf.blit(label, label.get_rect(center=(centre[0], centre[1] - r - 6)))
            if labels and i in labels:
                note = self.font.render(labels[i], True, COLOURS["note"])
                surf.blit(note, note.get_rect(center=(centre[0], centre[1] + r + 7)))
        pygame.draw.circle(
            surf, COLOURS["ball"], self.px(*field.ball_pos), max(int(c.ball_radius * SCALE), 2)
        )
        t = field.cycle * c.dt
        text = (
            f"{team_names[0]} {field.score[home]} : {field.score[1 - home]} {team_names[1]}"
            f"    {int(t // 60):02d}:{t % 60:04.1f}"
        )
        surf.blit(self.big_font.render(text, True, COLOURS["text"]), (8, 4))
        if self.human:
            pygame.event.pump()
            self.screen.blit(surf, (0, 0))
            pygame.display.flip()
            self.clock.tick(self.fps)
            return None
        return np.transpose(pygame.surfarray.array3d(surf), (1, 0, 2)).copy()

    def _dashed(self, start, end, dash: int = 8) -> None:
        length = math.dist(start, end)
        for k in range(0, int(length), 2 * dash):
            a, b = k / max(length, 1), min((k + dash) / max(length, 1), 1.0)
            p = (start[0] + a * (end[0] - start[0]), start[1] + a * (end[1] - start[1]))
            q = (start[0] + b * (end[0] - start[0]), start[1] + b * (end[1] - start[1]))
            pygame.draw.line(self.surface, COLOURS["note"], p, q, 2)

    def close(self) -> None:
        if self.human:
            pygame.display.quit()
