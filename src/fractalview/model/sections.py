"""The parts of a scene's schema that are not a Scene: the always-present sections (the camera, an
engine table declared here; the renderer's own quality settings; the shader's lighting, colouring,
image and quality sections) and the paths of objects in a scene's plain data. animation/ reads a
scene's paths through these without importing the Scene (model/scene.py parses [animation] with
animation/, so that module importing back would be a circle).
"""

from __future__ import annotations

import re
from typing import Any

from ..library import catalog
from ..library.declarations import Param, Unit
from ..messages import shown_name
from .palettes import PALETTE
from .tables import SceneError

SHADER_SECTIONS = ("lighting", "colouring", "image", "quality")

# Camera coordinates are bounded so that the camera checks and the renderer's basis (differences, squares,
# cross products, float32 uniforms) cannot overflow; 1e16 is far past the longest ray (max_distance <= 1e7).
REACH = 1e16
CAMERA = Unit("section", "camera", "<engine>", "Where the eye is and what it looks at", params=(
    Param("position", "vec3", (0.0, 0.0, 3.0), -REACH, REACH, help="Eye position"),
    Param("target", "vec3", (0.0, 0.0, 0.0), -REACH, REACH, help="Point the eye looks at"),
    Param("up", "vec3", (0.0, 1.0, 0.0), -REACH, REACH, help="Which way is up on screen"),
    Param("fov", "float", 45.0, 1.0, 170.0, help="Vertical field of view, degrees"),
    Param("aperture", "float", 0.0, 0.0, 10.0, help="Depth of field: the lens radius, in scene units (0: a "
          "pinhole, all sharp); the blur converges over the aa samples (lens.py)"),
    Param("focus_distance", "float", 0.0, 0.0, 1e7, help="Distance to the plane in focus, along the view "
          "(0: the target's distance)"),
))

# Quality knobs that are renderer passes, not shader code.
RENDER_SETTINGS = (
    Param("aa", "int", 1, 1, 256, help="Jittered samples per pixel, averaged"),
    Param("aa_max", "int", 0, 0, 1024, help="Adaptive anti-aliasing: most samples a noisy pixel gets, in rounds "
          "that double its count (at most aa: off, every pixel gets aa; adaptive_aa.py)"),
    Param("aa_threshold", "float", 0.01, 1e-4, 1.0, help="Adaptive anti-aliasing stops a pixel once the "
          "standard error of its mean colour (sRGB) is under this in every channel"),
    Param("cone", "int", 0, 0, 32, help="Block side K of the cone pre-pass that gives each ray a start "
          "distance (0: off; headless renders only, docs/cone.md)"),
)


OBJECT_PATH = re.compile(r"objects\[(\d+)\]")
MODIFIER_PATH = re.compile(r"(deform|domain)\[(\d+)\]")
OBJECT_TABLES = ("params", "transform", "material")


def object_entry(data: dict[str, Any], steps: list[str], section: str) -> dict[str, Any]:
    """The plain table of the object at steps (["objects[1]", "objects[0]"]) in to_dict() data."""
    node: Any = {"objects": data.get("objects", [])}
    for step in steps:
        m = OBJECT_PATH.fullmatch(step)
        members = node.get("objects") if isinstance(node, dict) else None
        if not m or not isinstance(members, list) or int(m.group(1)) >= len(members):
            raise SceneError(f"<edit>: {shown_name(section)}: no such object (objects[i], objects[i].objects[j], "
                             f"then optionally .{', .'.join(OBJECT_TABLES)}, .deform[j] or .domain[j])")
        node = members[int(m.group(1))]
    return node


def section_params(name: str) -> tuple[Param, ...]:
    """The parameters of an always-present section: camera, lighting, colouring, quality."""
    if name == "camera":
        return CAMERA.params
    unit = catalog.sections()[name]
    return unit.params + (RENDER_SETTINGS if name == "quality" else ()) + ((PALETTE,) if name == "colouring" else ())
