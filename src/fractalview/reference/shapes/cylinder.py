"""Float64 reference for shaders/shapes/cylinder.glsl: a capped cylinder along z."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# A rectangle's exact distance in the half-plane (distance from the axis, z); a solid of revolution has
# its nearest point in that half-plane.
EXACT = True


def bound(params: Mapping[str, Any]) -> float:
    return float(np.hypot(params["radius"], params["half_height"]))


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    p = np.asarray(points, np.float64).reshape(-1, 3)
    d = np.stack([np.hypot(p[:, 0], p[:, 1]) - float(params["radius"]),
                  np.abs(p[:, 2]) - float(params["half_height"])], axis=1)
    return np.linalg.norm(np.maximum(d, 0.0), axis=1) + np.minimum(d.max(axis=1), 0.0)


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    p = np.asarray(points, np.float64).reshape(-1, 3)
    return (np.hypot(p[:, 0], p[:, 1]) <= float(params["radius"])) & (np.abs(p[:, 2]) <= float(params["half_height"]))
