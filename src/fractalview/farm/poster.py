"""A big image as tiles spread over the farm's workers: FarmRenderer renders a region as Renderer.render
does (its colour, as the 8-bit pixels the PNG stores), from tiles of at most TILE pixels a side, so that
`fractalview render --workers` streams bands into the PNG with a checkpoint as renders here do
(big_render.py), and each pixel is the one the in-process render gives.

Tiles are a few MB each to move, and results stream back a window ahead, in order, so the client holds
a band and a window of tiles, never the image.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..model.scene import Scene
from ..rendering.frame import Frame
from .cluster import FarmError, task_resources, window
from .stream import Failed, in_order
from .tasks import render_pixels, shader_key

TILE = 1024


def regions(width: int, height: int, tile: int = TILE) -> list[tuple[int, int, int, int]]:
    return [(x, y, min(tile, width - x), min(tile, height - y))
            for y in range(0, height, tile) for x in range(0, width, tile)]


class FarmRenderer:
    def __init__(self, client, tile: int = TILE):
        self.client, self.tile = client, tile

    def render(self, scene: Scene, width: int, height: int, tile: int = 256,
               progress: Callable[[int, int], None] | None = None,
               region: tuple[int, int, int, int] | None = None, **outputs) -> Frame:
        """Region (x, y, w, h; y from the top) of the width x height image; its colour as 8-bit pixels.
        progress(done, total) counts as a render in tiles of `tile` would, for big_render's bar."""
        from ..formulas.embed import carried
        from ..model.scene_io import scene_to_toml

        x0, y0, w, h = region if region is not None else (0, 0, width, height)
        parts = [(x0 + x, y0 + y, pw, ph) for x, y, pw, ph in regions(w, h, self.tile)]
        text, key, formulas = scene_to_toml(scene), shader_key(scene), carried(scene)
        tasks = ((i, render_pixels, (text, width, height, part, None, key, formulas))
                 for i, part in enumerate(parts))
        image = np.zeros((h, w, 3), np.uint8)
        counted = -(-w // tile) * -(-h // tile)
        stream = in_order(self.client, tasks, window(self.client), task_resources(self.client))
        for done, (i, pixels) in enumerate(stream, start=1):
            x, y, pw, ph = parts[i]
            if isinstance(pixels, Failed):
                raise FarmError(f"tile {i} ({pw}x{ph} at {x},{y}) failed on every try: {pixels.error}")
            image[y - y0:y - y0 + ph, x - x0:x - x0 + pw] = pixels
            if progress:
                progress(done * counted // len(parts), counted)
        return Frame(color=image)


def render_poster(client, scene: Scene, width: int, height: int, tile: int = TILE,
                  progress: Callable[[int, int], None] | None = None) -> np.ndarray:
    """The (height, width, 3) 8-bit image of the scene, whole, its tiles rendered by the client's workers."""
    parts = len(regions(width, height, tile))
    report = (lambda done, total: progress(done * parts // max(total, 1), parts)) if progress else None
    return FarmRenderer(client, tile).render(scene, width, height, tile, report).color
