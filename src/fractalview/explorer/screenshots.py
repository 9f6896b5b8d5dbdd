"""Screenshots: the fractal without the panel, at the window's size or larger, as a PNG with the scene
embedded (so `fractalview SHOT.png` reopens that view), under a unique timestamped name, never
overwriting anything.

A screenshot at the view's size is the view's own picture: written at once when the view has all its
samples, else when it has them (ViewShot), the view sharpening meanwhile as it would. A larger one, or
one whose view changed before it was sharp, is rendered in the background as Render to file does
(reducer.py), while the window goes on.
"""

from __future__ import annotations

import os
import time
from pathlib import Path
from dataclasses import dataclass

import numpy as np

from ..formats.files import OutputError
from ..model.scene import Scene
from ..outputs.image_io import save_png

MAX_SIDE = 16384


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


@dataclass(frozen=True)
class ViewShot:
    """A screenshot at the view's own size, waiting for the view to have all its samples: it is the view's
    own accumulation, so the view goes on sharpening and the file comes when it has (reducer.py hands it
    to a render in the background if the view changes first)."""

    scene: Scene  # as shown when it was asked for
    size: tuple[int, int]
    samples: int
