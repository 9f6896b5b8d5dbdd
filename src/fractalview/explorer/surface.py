"""The distance from a point to the fractal's surface, from the scene's float64 reference DE (each
fractal's reference module is paired with its GLSL file by name; a hybrid chains two), or, for a formula
that has none (the user's own), from the shader's DE at that point through the probe pass. The explorer
uses it for the camera's speed, to stop at the surface, and to find the point an orbit turns around."""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

from ..model.scene import Scene
from ..reference import scene_reference

FLOAT_CLOSEST, DOUBLE_CLOSEST = 1e-5, 1e-11  # nearest approach the shader's precision still draws well


# probe(scene, points) -> (DEs, iterations): Renderer.probe; probe_bound(scene) -> scene_bound()
Probe = Callable[[Scene, np.ndarray], tuple[np.ndarray, np.ndarray]]


def distance_function(scene: Scene, probe: Probe | None = None,
                      probe_bound: Callable[[Scene], float] | None = None) -> Callable[[np.ndarray], float]:
    """DE(point) for the scene's fractal and parameters: its reference's, else the shader's through
    `probe` (NaN everywhere without one, or when the shader does not compile)."""
    try:
        reference = scene_reference(scene)
    except KeyError:
        return _probed(scene, probe, probe_bound) if probe is not None else (lambda point: math.nan)

    bound = reference.bound()  # < 0: unbounded (a ground plane, a repetition)

    def distance(point: np.ndarray) -> float:
        point = np.asarray(point, np.float64).reshape(1, 3)
        with np.errstate(all="ignore"):
            d = float(reference.de(point)[0])
        return bounded(d, float(np.linalg.norm(point)), bound)

    return distance


def _probed(scene: Scene, probe: Probe, probe_bound) -> Callable[[np.ndarray], float]:
    from ..compose.shader_build import ShaderError

    try:
        bound = float(probe_bound(scene)) if probe_bound is not None else -1.0
    except ShaderError:
        return lambda point: math.nan

    def distance(point: np.ndarray) -> float:
        point = np.asarray(point, np.float64).reshape(1, 3)
        try:
            d = float(probe(scene, point)[0][0])
        except ShaderError:  # a user's file broken by an edit: hot reload says so
            return math.nan
        return bounded(d, float(np.linalg.norm(point)), bound)

    return distance


def bounded(d: float, radius: float, bound: float) -> float:
    """The DE where it can be trusted: beyond the bounding sphere no more than the distance to it.

    An orbit that starts beyond the bailout runs no iteration, and its DE (0.5 r log r / dr with dr = 1)
    is no bound at all: the hybrid's camera at r = 8.02, past its bailout 8, read 8.35 with the nearest
    surface 4.94 away. The shader never evaluates the DE there (march.glsl starts where the ray enters
    the bound), so the camera should not either: r - bound is a true lower bound outside it.

    Steps of r - bound alone would close in on the sphere and never cross it (a march that picks the
    orbit target or the focus stopped at the bound: 2.18 for the Mandelbulb's 2.28), so within
    BOUND_MARGIN of the sphere the step is that margin: the bounds hold the set with room (the
    Mandelbulb's, 1.05 times its radius)."""
    if bound <= 0.0 or radius <= bound:
        return d
    return max(radius - bound, BOUND_MARGIN * bound) if not d < radius - bound else d


BOUND_MARGIN = 1e-3  # of the bound's radius: a step that enters the sphere once this close to it


def closest_approach(scene: Scene) -> float:
    """How close to the surface the camera may go: float32 positions fray below about 1e-5."""
    return DOUBLE_CLOSEST if scene.quality.get("precision") == "double" else FLOAT_CLOSEST
