"""Float64 reference for shaders/shapes/torus.glsl: a torus around z, minor radius clamped to the major."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# Distance to the core circle minus the tube radius: exact outside for any grown set, and inside while
# the tube does not cross the axis (minor <= major, which the clamp keeps).
EXACT = True


def _radii(params: Mapping[str, Any]) -> tuple[float, float]:
    major = float(params["major"])
    return major, min(float(params["minor"]), major)


def bound(params: Mapping[str, Any]) -> float:
    return sum(_radii(params))


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    major, minor = _radii(params)
    p = np.asarray(points, np.float64).reshape(-1, 3)
    return np.hypot(np.hypot(p[:, 0], p[:, 1]) - major, p[:, 2]) - minor


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    major, minor = _radii(params)
    p = np.asarray(points, np.float64).reshape(-1, 3)
    return (np.hypot(p[:, 0], p[:, 1]) - major) ** 2 + p[:, 2] ** 2 <= minor * minor
