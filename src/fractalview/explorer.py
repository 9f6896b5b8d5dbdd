"""The explorer. Until the window lands (issue: the explorer), it renders the scene to a PNG and says where."""

from __future__ import annotations

import time
from pathlib import Path

from .paths import default_scene


def explore(scene_path: str | None) -> int:
    from . import load_scene, render, save_png

    scene = load_scene(scene_path or default_scene())
    folder = Path("screenshots")
    folder.mkdir(exist_ok=True)
    output = folder / f"{scene.fractal}-{time.strftime('%Y%m%d-%H%M%S')}.png"
    frame = render(scene, 1280, 720)
    save_png(output, frame.color, scene)
    print(f"the interactive explorer is not built yet; rendered the scene to {output}")
    return 0
