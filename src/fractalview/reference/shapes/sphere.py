"""Float64 reference for shaders/shapes/sphere.glsl."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# |p| - r: the nearest surface point is on the ray from the centre through p.
EXACT = True


def bound(params: Mapping[str, Any]) -> float:
    return float(params["radius"])


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    p = np.asarray(points, np.float64).reshape(-1, 3)
    return np.linalg.norm(p, axis=1) - float(params["radius"])


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    p = np.asarray(points, np.float64).reshape(-1, 3)
    return np.einsum("ij,ij->i", p, p) <= float(params["radius"]) ** 2
