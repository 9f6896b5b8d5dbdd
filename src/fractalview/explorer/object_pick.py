"""Which object is under a pixel of the view: `object_at(renderer, scene, size, pixel)` renders the one
pixel's object_id pass (the renderer's region of a full-size image, so the ray is the one the picture
has there) and turns the object's number back into its path among the groups, the path the panel and the
object edits (intents.py) name it by. A click on the fractal becomes intents.SelectObject(path).
"""

from __future__ import annotations

import dataclasses

from ..model.scene import Scene
from ..outputs.passes import MISS_OBJECT


def object_at(renderer, scene: Scene, size: tuple[int, int], pixel: tuple[int, int]) -> str | None:
    """The path ("objects[1].objects[0]") of the leaf object drawn at `pixel` (x, y from the top left)
    of `scene` as a picture of `size` (w, h) pixels; None where the ray meets nothing, or in a scene of
    one fractal. One sample, at the pixel's centre (the pass's own), whatever the scene's anti-aliasing."""
    (w, h), (x, y) = size, (int(pixel[0]), int(pixel[1]))
    if not (0 <= x < w and 0 <= y < h):
        raise ValueError(f"pixel {pixel} is not within the {w}x{h} picture")
    if not scene.objects:
        return None
    one_sample = dataclasses.replace(scene, quality={**scene.quality, "aa": 1, "aa_max": 0})
    frame = renderer.render(one_sample, w, h, region=(x, y, 1, 1), linear=True)  # linear: the passes too
    number = int(frame.object_id[0, 0])
    paths = object_paths(scene.objects)
    return None if number == MISS_OBJECT or not 0 <= number < len(paths) else paths[number]


def object_paths(objects, where: str = "objects") -> list[str]:
    """Every node's path in the object_id pass's numbering: depth first as written, groups and hidden
    objects counted (compose/tree_build.py numbers them so), so paths[number] is the object hit."""
    paths: list[str] = []
    for i, obj in enumerate(objects):
        path = f"{where}[{i}]"
        paths.append(path)
        paths.extend(object_paths(obj.objects, f"{path}.objects"))
    return paths
