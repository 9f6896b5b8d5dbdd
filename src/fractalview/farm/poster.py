"""A big image as tiles spread over the farm's workers, assembled here into the 8-bit image that
`fractalview render` writes: each tile is a region of the whole image, so each pixel is the one the
in-process render gives, and the PNG is byte for byte the same.

Tiles are TILE pixels square (a few MB each to move), and results stream back a window ahead, so the
client holds the 8-bit image and a window of tiles, not the float buffers of a whole render.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..scene import Scene
from .cluster import FarmError, task_resources, window
from .stream import Failed, in_order
from .tasks import render_pixels, shader_key

TILE = 1024


def regions(width: int, height: int, tile: int = TILE) -> list[tuple[int, int, int, int]]:
    return [(x, y, min(tile, width - x), min(tile, height - y))
            for y in range(0, height, tile) for x in range(0, width, tile)]


def render_poster(client, scene: Scene, width: int, height: int, tile: int = TILE,
                  progress: Callable[[int, int], None] | None = None) -> np.ndarray:
    """The (height, width, 3) 8-bit image of the scene, its tiles rendered by the client's workers."""
    from ..scene_io import scene_to_toml

    text = scene_to_toml(scene)
    parts = regions(width, height, tile)
    image = np.zeros((height, width, 3), np.uint8)
    key = shader_key(scene)
    tasks = ((i, render_pixels, (text, width, height, region, None, key)) for i, region in enumerate(parts))
    for done, (i, pixels) in enumerate(in_order(client, tasks, window(client), task_resources(client)), start=1):
        if isinstance(pixels, Failed):
            x, y, w, h = parts[i]
            raise FarmError(f"tile {i} ({w}x{h} at {x},{y}) failed on every try: {pixels.error}")
        x, y, w, h = parts[i]
        image[y:y + h, x:x + w] = pixels
        if progress:
            progress(done, len(parts))
    return image
