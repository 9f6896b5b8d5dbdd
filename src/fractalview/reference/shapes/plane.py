"""Float64 reference for shaders/shapes/plane.glsl: the half-space dot(p, n) <= offset."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# dot(p, n) - offset with |n| = 1 is the exact signed distance to the plane.
EXACT = True


def bound(params: Mapping[str, Any]) -> float:
    return -1.0  # unbounded


def _normal(params: Mapping[str, Any]) -> np.ndarray:
    n = np.asarray(params["normal"], np.float64)
    length = float(np.linalg.norm(n))
    return n / length if length > 1e-6 else np.array([0.0, 0.0, 1.0])


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    return np.asarray(points, np.float64).reshape(-1, 3) @ _normal(params) - float(params["offset"])


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    return np.asarray(points, np.float64).reshape(-1, 3) @ _normal(params) <= float(params["offset"])
