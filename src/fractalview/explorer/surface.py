"""The distance from a point to the fractal's surface, from the scene's float64 reference DE (each
fractal's reference module is paired with its GLSL file by name; a hybrid chains two). The explorer uses
it for the camera's speed, to stop at the surface, and to find the point an orbit turns around."""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

from ..reference import scene_reference
from ..scene import Scene

FLOAT_CLOSEST, DOUBLE_CLOSEST = 1e-5, 1e-11  # nearest approach the shader's precision still draws well


def distance_function(scene: Scene) -> Callable[[np.ndarray], float]:
    """DE(point) for the scene's fractal and parameters; NaN everywhere if it has no reference."""
    try:
        reference = scene_reference(scene)
    except KeyError:
        return lambda point: math.nan

    def distance(point: np.ndarray) -> float:
        with np.errstate(all="ignore"):
            return float(reference.de(np.asarray(point, np.float64).reshape(1, 3))[0])

    return distance


def closest_approach(scene: Scene) -> float:
    """How close to the surface the camera may go: float32 positions fray below about 1e-5."""
    return DOUBLE_CLOSEST if scene.quality.get("precision") == "double" else FLOAT_CLOSEST
