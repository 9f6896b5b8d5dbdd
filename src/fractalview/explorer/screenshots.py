"""Screenshots: the fractal without the panel, at the window's size or larger, as a PNG with the scene
embedded (so `fractalview SHOT.png` reopens that view), under a unique timestamped name, never
overwriting anything.

A screenshot is a job of tiles x samples drawn over several frames, so the panel keeps working while a
large one renders; when the window already shows the converged view at the size asked for, that picture
is written at once.
"""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Callable

import numpy as np

from ..formats.files import OutputError
from ..model.scene import Scene
from ..outputs.image_io import save_png
from .progressive import jitter, lens_sample, plan_tiles

TILE = 256
MAX_SIDE = 16384

# (scene, image size, region, jitter, lens point) -> the region's colour
DrawTile = Callable[[Scene, tuple[int, int], tuple[int, int, int, int], tuple[float, float], tuple[float, float]],
                    np.ndarray]


def shot_scene(scene: Scene, samples: int) -> Scene:
    """The scene to embed: the view as drawn, with the samples actually taken as its `aa`."""
    return scene if scene.quality["aa"] == samples else scene.edited("quality", "aa", samples)


def write(folder: Path, colour: np.ndarray, scene: Scene, now: float | None = None) -> Path:
    """Save under folder/FRACTAL-YYYYMMDD-HHMMSS-mmm.png, adding -2, -3... rather than overwrite."""
    for path in _names(folder, scene, ".png", now):
        if os.path.lexists(path):  # a dangling link holds its name too
            continue
        try:
            return save_png(path, colour, scene)
        except OutputError:
            if os.path.lexists(path):  # someone took the name between the check and the write: next one
                continue
            raise
    raise OutputError(f"{folder}: no free screenshot name for {scene.label}")


def free_path(folder: Path, scene: Scene, suffix: str, now: float | None = None) -> Path:
    """The name write() would take for a file ending in `suffix` (a render to file takes it later)."""
    for path in _names(folder, scene, suffix, now):
        if not os.path.lexists(path):
            return path
    raise OutputError(f"{folder}: no free file name for {scene.label}")


def _names(folder: Path, scene: Scene, suffix: str, now: float | None):
    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"{folder}: cannot create the screenshots folder: {exc.strerror}") from None
    now = time.time() if now is None else now
    stem = f"{scene.label}-{time.strftime('%Y%m%d-%H%M%S', time.localtime(now))}-{int(now * 1000) % 1000:03d}"
    for n in range(1, 1000):
        yield folder / (stem + (f"-{n}" if n > 1 else "") + suffix)


class ScreenshotJob:
    """Render `scene` at `size` with `samples` jittered passes, a tile per step."""

    def __init__(self, scene: Scene, size: tuple[int, int], samples: int, tile: int = TILE,
                 sample_scene: Callable[[int], Scene] | None = None):
        """sample_scene(k), when given, is the scene pass k draws (motion blur: Timeline.sample_scene)."""
        w, h = size
        if not (1 <= w <= MAX_SIDE and 1 <= h <= MAX_SIDE):
            raise OutputError(f"screenshot size {w}x{h}: must be between 1x1 and {MAX_SIDE}x{MAX_SIDE}")
        self.scene, self.size, self.samples = shot_scene(scene, samples), (w, h), samples
        self._sample_scene = sample_scene
        self._colour = np.zeros((h, w, 3), np.float32)
        self._steps = [(s, region) for s in range(samples) for region in plan_tiles(size, tile)]
        self._total = len(self._steps)

    @property
    def done(self) -> bool:
        return not self._steps

    @property
    def progress(self) -> float:
        return 1.0 - len(self._steps) / max(1, self._total)

    def step(self, draw_tile: DrawTile) -> None:
        sample, (x, y, w, h) = self._steps.pop(0)
        scene = self.scene if self._sample_scene is None or sample == 0 else self._sample_scene(sample)
        self._colour[y:y + h, x:x + w] += draw_tile(scene, self.size, (x, y, w, h), jitter(sample), lens_sample(sample))

    def pixels_next(self) -> int:
        return self._steps[0][1][2] * self._steps[0][1][3] if self._steps else 0

    def colour(self) -> np.ndarray:
        return self._colour / self.samples
