"""`fractalview bench zoom`: where float32 breaks in a deep zoom, and that double does not.

The view is the corner where the sponge's top face meets the wall of its central tunnel. A corner looks
the same at every scale, so a correct render at zoom 10^-k matches the render at 10^-3: the error
against that picture, per zoom and precision, shows where float32 breaks. Writes docs/stability/."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..library.paths import scenes_dir
from ..model.scene import Scene
from ..model.scene_io import load_scene
from ..outputs.image_io import save_png
from ..rendering.renderer import Renderer

CORNER = (1.0 / 3.0, 0.2, 1.0)  # on the edge of the sponge's central tunnel, on its top face z = 1
ZOOMS = (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8)


def zoom_scene(scale: float, precision: str) -> Scene:
    """The camera `scale` units from the corner, looking at it; the view's width is about 2 x scale."""
    scene = load_scene(scenes_dir() / "menger.toml").edited("quality", "precision", precision)
    x, y, z = CORNER
    return scene.with_camera(position=(x + 1.2 * scale, y + 0.5 * scale, z + scale), target=CORNER,
                             up=(0.0, 0.0, 1.0), fov=40.0)


def errors(renderer: Renderer, width: int, height: int) -> list[tuple[float, str, float, np.ndarray]]:
    truth = renderer.render(zoom_scene(ZOOMS[0], "double"), width, height).color
    rows = []
    for scale in ZOOMS:
        for precision in ("float", "double"):
            colour = renderer.render(zoom_scene(scale, precision), width, height).color
            rows.append((scale, precision, float(np.abs(colour - truth).mean()), colour))
    return rows


def run(folder: Path, width: int = 320, height: int = 180) -> int:
    renderer = Renderer()
    folder = folder / "stability"
    folder.mkdir(parents=True, exist_ok=True)
    rows = errors(renderer, width, height)
    lines = ["| zoom (view width ~ 2x) | float: error vs the 10^-3 view | double: error vs the 10^-3 view |",
             "|---|---:|---:|"]
    for scale in ZOOMS:
        f, d = (next(e for s, p, e, _ in rows if s == scale and p == precision) for precision in ("float", "double"))
        lines.append(f"| {scale:g} | {f:.4f} | {d:.4f} |")
    for scale, precision, _, colour in rows:
        if scale == 1e-7:
            save_png(folder / f"deep_zoom_1e-7_{precision}.png", colour, zoom_scene(scale, precision), overwrite=True)
    (folder / "deep_zoom.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    print(f"wrote {folder}/deep_zoom.md and the 1e-7 image pair")
    return 0
