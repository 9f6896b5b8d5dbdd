"""The measured cost of each enabled effect: the same small view timed with the scene as it is and
with that one effect taken out, while the window is otherwise idle (converged), one draw per frame.

The measuring size is chosen so that one draw takes about half the frame budget (large enough to rise
above the timer's noise, small enough to keep the panel responsive). Two warm-up rounds come first: the
first draw of a program pays the shader JIT (llvmpipe compiles again for each new pipeline state). The
cost shown is median(with) - median(without) over `repeats` rounds, scaled by pixel count from the
measuring size to the window's, in milliseconds per full frame. It is a measurement on this machine,
noisy at the level of a millisecond or so; a negative difference is shown as it is, not hidden.
"""

from __future__ import annotations

import statistics
from dataclasses import dataclass, field

from ..scene import Scene

WITH = ""  # the variant name of the scene as it is


@dataclass
class Measurement:
    variant: str  # WITH, or the name of the effect taken out
    scene: Scene
    warmup: bool


@dataclass
class EffectCosts:
    repeats: int = 5
    warmups: int = 2
    scene: Scene | None = None  # what the costs were (or are being) measured for
    measure_size: tuple[int, int] = (1, 1)
    full_size: tuple[int, int] = (1, 1)
    costs_ms: dict[str, float] = field(default_factory=dict)
    _plan: list[Measurement] = field(default_factory=list)
    _times: dict[str, list[float]] = field(default_factory=dict)

    def next(self, scene: Scene, full_size: tuple[int, int], pixels: int) -> Measurement | None:
        """What to time next for this scene (call only when the window is idle), or None when done.
        `pixels` is how many pixels one measuring draw should have (a new measurement only)."""
        if scene != self.scene or full_size != self.full_size:
            self._start(scene, full_size, pixels)
        return self._plan[0] if self._plan else None

    def record(self, measurement: Measurement, seconds: float) -> None:
        self._plan.pop(0)
        if not measurement.warmup:
            self._times.setdefault(measurement.variant, []).append(seconds)
        if not self._plan:
            self._finish()

    @property
    def measuring(self) -> bool:
        return bool(self._plan)

    def _start(self, scene: Scene, full_size: tuple[int, int], pixels: int) -> None:
        self.scene, self.full_size = scene, full_size
        w, h = full_size
        scale = min(1.0, (max(pixels, 256) / (w * h)) ** 0.5)
        self.measure_size = (max(16, round(w * scale)), max(16, round(h * scale)))
        self._times = {}
        self.costs_ms = {k: v for k, v in self.costs_ms.items() if k in scene.effects}
        variants = [(WITH, scene)] + [(name, scene.with_effect(name, False)) for name in sorted(scene.effects)]
        self._plan = []
        for _ in range(self.warmups if scene.effects else 0):
            self._plan += [Measurement(v, s, True) for v, s in variants]
        for _ in range(self.repeats if scene.effects else 0):
            self._plan += [Measurement(v, s, False) for v, s in variants]

    def _finish(self) -> None:
        scale = (self.full_size[0] * self.full_size[1]) / (self.measure_size[0] * self.measure_size[1])
        base = statistics.median(self._times[WITH])
        self.costs_ms = {name: 1000.0 * scale * (base - statistics.median(times))
                         for name, times in self._times.items() if name != WITH}
