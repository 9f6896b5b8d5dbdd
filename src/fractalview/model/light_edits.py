"""Changing a scene's lights: add, remove, change a light's kind. Each edit works on the scene's plain
data and validates the result like a file, so what the explorer's panel (or a script) makes always loads
again. A light's values (position, colour, shadows ...) change through Scene.edited("lights[i]", key, v).
"""

from __future__ import annotations

import math
from typing import Any

from ..library import catalog
from ..library.declarations import ValueProblem
from ..messages import shown_name
from .scene import Scene, SceneError, scene_from_dict
from .scene_lights import MAX_LIGHTS


def add_light(scene: Scene, kind: str) -> Scene:
    """A new light of this kind with its declared defaults, placed where it shows at once: a point light
    at the eye, a directional one shining from the eye's side (as a camera's flash does)."""
    kinds = catalog.lights()
    if kind not in kinds:
        raise SceneError(f"<edit>: lights: unknown kind of light {shown_name(kind)} (known: {', '.join(kinds)})")
    data = scene.to_dict()
    lights = data.setdefault("lights", [])
    if len(lights) >= MAX_LIGHTS:
        raise SceneError(f"<edit>: lights: at most {MAX_LIGHTS} lights besides the sun")
    lights.append({"kind": kind, **_placed(kinds[kind], scene.camera)})
    return scene_from_dict(data, "<edit>")


def remove_light(scene: Scene, index: int) -> Scene:
    data = scene.to_dict()
    lights = data.get("lights", [])
    if not isinstance(index, int) or not 0 <= index < len(lights):
        raise SceneError(f"<edit>: lights[{index}]: the scene has {len(lights)} lights besides the sun")
    del lights[index]
    if not lights:
        data.pop("lights")
    return scene_from_dict(data, "<edit>")


def set_light_kind(scene: Scene, index: int, kind: str) -> Scene:
    """Light `index` becomes another kind: its shadows, and its values that the new kind has and takes
    (colour, strength within range), kept; the rest the new kind's defaults, placed as add_light does."""
    kinds = catalog.lights()
    if kind not in kinds:
        raise SceneError(f"<edit>: lights[{index}] kind: unknown kind of light {shown_name(kind)} "
                         f"(known: {', '.join(kinds)})")
    data = scene.to_dict()
    lights = data.get("lights", [])
    if not isinstance(index, int) or not 0 <= index < len(lights):
        raise SceneError(f"<edit>: lights[{index}]: the scene has {len(lights)} lights besides the sun")
    old, unit, placed = lights[index], kinds[kind], _placed(kinds[kind], scene.camera)
    kept = {p.key: old[p.key] for p in unit.params if p.key in old and p.key not in placed and _fits(p, old[p.key])}
    lights[index] = {"kind": kind, **placed, **kept, "shadows": old.get("shadows", False)}
    return scene_from_dict(data, "<edit>")


def _placed(unit, camera) -> dict[str, Any]:
    """Where a new light goes: each vec3 parameter named position or direction, from the camera."""
    eye, target = camera["position"], camera["target"]
    away = [e - t for e, t in zip(eye, target)]
    length = math.sqrt(sum(c * c for c in away)) or 1.0
    out = {}
    for param in unit.params:
        value = {"position": list(eye), "direction": [c / length for c in away]}.get(param.key)
        if value is not None and param.type == "vec3":
            out[param.key] = [min(param.max, max(param.min, c)) for c in value]
    return out


def _fits(param, value) -> bool:
    try:
        param.check(value)
    except ValueProblem:
        return False
    return True
