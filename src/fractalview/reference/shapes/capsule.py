"""Float64 reference for shaders/shapes/capsule.glsl: a segment along z grown by a radius."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# Distance to a convex segment minus the radius: exact inside and out.
EXACT = True


def bound(params: Mapping[str, Any]) -> float:
    return float(params["half_length"]) + float(params["radius"])


def _to_segment(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    p = np.asarray(points, np.float64).reshape(-1, 3).copy()
    h = float(params["half_length"])
    p[:, 2] -= np.clip(p[:, 2], -h, h)
    return np.linalg.norm(p, axis=1)


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    return _to_segment(points, params) - float(params["radius"])


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    p = np.asarray(points, np.float64).reshape(-1, 3)
    h, r = float(params["half_length"]), float(params["radius"])
    return p[:, 0] ** 2 + p[:, 1] ** 2 + np.maximum(np.abs(p[:, 2]) - h, 0.0) ** 2 <= r * r
