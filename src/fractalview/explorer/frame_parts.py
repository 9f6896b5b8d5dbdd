"""Where a frame's time goes: laps of perf_counter between the parts of the window's frame (input, the
panel, the fractal's draws, the present pass, imgui's draw, the swap), for the frame log and the
benchmark of what is not the fractal. With `finish` (ctx.finish), each lap waits for the GL work it
issued, so that work is counted where it was asked for rather than in whatever part next waits for it
(llvmpipe runs a draw when it is flushed: at the swap, unless finished sooner)."""

from __future__ import annotations

import time
from typing import Callable


class FrameParts:
    def __init__(self, finish: Callable[[], None] | None = None, clock=time.perf_counter):
        self._finish, self._clock = finish, clock
        self._last = clock()
        self.ms: dict[str, float] = {}

    def lap(self, part: str) -> None:
        if self._finish is not None:
            self._finish()
        now = self._clock()
        self.ms[part] = self.ms.get(part, 0.0) + (now - self._last) * 1000.0
        self._last = now

    def outside(self, fractal: str = "fractal") -> float:
        """Milliseconds of the frame that were not the fractal's draws."""
        return sum(ms for part, ms in self.ms.items() if part != fractal)
