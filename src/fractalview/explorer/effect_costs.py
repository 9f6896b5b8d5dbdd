"""The measured cost of each enabled effect: the view timed with the scene as it is and with that one
effect taken out, while the window is otherwise idle (converged), a few draws per frame.

The draws are full-resolution tiles spread over the view (every n-th tile of the window's tiling, about
one frame budget's worth of pixels in all), drawn where they belong in the full image: a smaller image
of the same view would not do, because the hit threshold follows the pixel footprint and coarser pixels
march, shade and shadow differently. Two warm-up rounds come first (the first draw of a program pays the
shader JIT, and llvmpipe compiles again for each new pipeline state). The cost shown is
median(with) - median(without) over `repeats` rounds, scaled by pixel count from the tiles drawn to the
whole window, in milliseconds per full frame. It is a measurement on this machine, noisy when other work
shares the CPU, so each cost comes with its noise: half the spread of the rounds' differences. A cost
within its noise is not told apart from nothing (shown() says "< noise"), so no cost is shown negative:
taking an effect out cannot add work, and a negative difference is the machine's noise, not the effect's.

What the panel says is only ever of the scene and the size it shows: a cost is of one scene at one
size (the camera is part of the scene: a view moved is another picture), so costs measured for another
(before a switch of scene, a move, an edit) are never said, nor carried into the next measurement.
Scaled from a few tiles, a draw's fixed overhead and the machine's jitter grow with the scale: at least
MIN_SHARE of the frame is timed, and a noise larger than a sane share of the frame says NOISY, not a
bound longer than the frame itself ("< 7209.8 ms" was one).
"""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass, field

from ..model.scene import Scene
from .progressive import Region, plan_tiles

WITH = ""  # the variant name of the scene as it is
MIN_SHARE = 0.03  # of the frame's pixels timed per round at least: a tile or two scaled 200 times was noise
NOISE_FLOOR_MS = 1.0  # a noise this small is a bound worth saying, however fast the frame
SANE_SHARE = 0.1  # of the frame's time: a larger noise says nothing about the effect
NOISY = "~"  # measured, but the noise is larger than the cost and than a sane share of the frame


@dataclass
class Measurement:
    variant: str  # WITH, or the name of the effect taken out
    scene: Scene
    region: Region  # a tile of the full-size image
    round: int
    warmup: bool

    @property
    def pixels(self) -> int:
        return self.region[2] * self.region[3]


@dataclass
class EffectCosts:
    repeats: int = 5
    warmups: int = 2
    scene: Scene | None = None  # what the costs were (or are being) measured for
    full_size: tuple[int, int] = (1, 1)
    measured_pixels: int = 0  # per round and variant
    costs_ms: dict[str, float] = field(default_factory=dict)
    noise_ms: dict[str, float] = field(default_factory=dict)  # half the spread of the rounds' differences
    frame_ms: float = 0.0  # the whole frame with every effect, at full_size, as timed
    _measured_for: tuple[Scene, tuple[int, int]] | None = None  # the costs are of this scene at this size
    _plan: list[Measurement] = field(default_factory=list)
    _times: dict[tuple[str, int], float] = field(default_factory=dict)

    def next(self, scene: Scene, full_size: tuple[int, int], pixels: int, tile: int) -> Measurement | None:
        """What to time next for this scene (call only when the window is idle), or None when done.
        A new measurement draws about `pixels` pixels per round, in tiles of side `tile`."""
        if scene != self.scene or full_size != self.full_size:
            self._start(scene, full_size, pixels, tile)
        return self._plan[0] if self._plan else None

    def record(self, measurement: Measurement, seconds: float) -> None:
        self._plan.pop(0)
        if not measurement.warmup:
            key = (measurement.variant, measurement.round)
            self._times[key] = self._times.get(key, 0.0) + seconds
        if not self._plan:
            self._finish()

    @property
    def measuring(self) -> bool:
        return bool(self._plan)

    def due(self, scene: Scene, full_size: tuple[int, int]) -> bool:
        """True while something is left to time for this scene at this size (next() would give it)."""
        return bool(scene.effects) and (scene != self.scene or full_size != self.full_size or self.measuring)

    def known(self, scene: Scene, full_size: tuple[int, int]) -> bool:
        """True when the costs held were measured on this scene at this size, and are complete."""
        return self._measured_for is not None and self._measured_for == (scene, tuple(full_size))

    def _start(self, scene: Scene, full_size: tuple[int, int], pixels: int, tile: int) -> None:
        self.scene, self.full_size = scene, full_size
        self._times, self._plan = {}, []
        self.costs_ms, self.noise_ms, self.frame_ms, self._measured_for = {}, {}, 0.0, None  # another picture's
        if not scene.effects:
            return
        tiles = plan_tiles(full_size, max(8, tile))
        per_tile = sum(w * h for _, _, w, h in tiles) / len(tiles)
        pixels = max(pixels, MIN_SHARE * full_size[0] * full_size[1])
        stride = max(1, round(len(tiles) * per_tile / max(pixels, 1)))
        chosen = tiles[::stride]
        self.measured_pixels = sum(w * h for _, _, w, h in chosen)
        variants = [(WITH, scene)] + [(name, scene.with_effect(name, False)) for name in sorted(scene.effects)]
        for r in range(self.warmups + self.repeats):
            for region in chosen:
                self._plan += [Measurement(v, s, region, r, r < self.warmups) for v, s in variants]

    def _finish(self) -> None:
        scale = 1000.0 * self.full_size[0] * self.full_size[1] / max(1, self.measured_pixels)
        rounds = range(self.warmups, self.warmups + self.repeats)
        base = statistics.median(self._times[(WITH, r)] for r in rounds)
        self.frame_ms = scale * base
        for name in sorted(self.scene.effects):
            differences = [self._times[(WITH, r)] - self._times[(name, r)] for r in rounds]
            self.costs_ms[name] = scale * (base - statistics.median(self._times[(name, r)] for r in rounds))
            self.noise_ms[name] = scale * (max(differences) - min(differences)) / 2.0
        self._measured_for = (self.scene, tuple(self.full_size))

    def shown(self, name: str, scene: Scene | None = None, full_size: tuple[int, int] | None = None) -> str:
        """The cost as the panel says it: "12.3 ms", "~40 ms" where the noise is a good part of it,
        "< 0.8 ms" within a small noise, NOISY within a noise larger than a sane share of the frame, ""
        before it is known. `scene`, `full_size`: what is shown now; a cost of another picture is ""
        (None: the scene and size last measured)."""
        measured = self._measured_for
        if measured is None or (scene is not None and not self.known(scene, full_size or measured[1])):
            return ""
        cost = self.costs_ms.get(name)
        if cost is None:
            return ""
        noise = self.noise_ms.get(name, 0.0)
        if cost != cost or noise != noise:
            return "? ms"
        if cost <= noise:
            return f"< {max(noise, 0.05):.1f} ms" if noise <= self.sane_noise_ms else NOISY
        return f"{cost:.1f} ms" if noise <= cost / 4 else f"~{cost:.0f} ms"

    def detail(self, name: str) -> str:
        """The figures behind shown(name), for its tooltip: what a "~" or a "<" was made from."""
        cost, noise = self.costs_ms.get(name, math.nan), self.noise_ms.get(name, math.nan)
        return (f"{name}: {cost:.1f} ms, give or take {noise:.1f} ms (the rounds' spread), of a {self.frame_ms:.0f} ms "
                f"frame at {self.full_size[0]}x{self.full_size[1]}")

    @property
    def sane_noise_ms(self) -> float:
        """The largest noise a cost within it is said with: a small share of the frame's time."""
        return max(NOISE_FLOOR_MS, SANE_SHARE * self.frame_ms)

    def legend(self) -> str:
        """What the costs are, under them: "costs: ms per 914x674 frame, timed on 3.1% of it (19,200
        pixels)"; the share with the digits it needs, never "0%"."""
        fw, fh = self.full_size
        percent = 100.0 * self.measured_pixels / max(1, fw * fh)
        share = f"{percent:.0f}" if percent >= 10 else f"{percent:.2g}"
        return f"costs: ms per {fw}x{fh} frame, timed on {share}% of it ({self.measured_pixels:,} pixels)"
