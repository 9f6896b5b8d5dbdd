"""Float64 reference for shaders/shapes/cone.glsl: a capped cone (frustum) along z."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# The exact distance to the trapezoid's three off-axis edges in the half-plane (distance from the axis, z),
# signed by membership; a solid of revolution has its nearest point in that half-plane.
EXACT = True


def bound(params: Mapping[str, Any]) -> float:
    return float(np.hypot(max(params["base_radius"], params["top_radius"]), params["half_height"]))


def _segment(q: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ab = b - a
    t = np.clip((q - a) @ ab / max(ab @ ab, 1e-30), 0.0, 1.0)  # a point when a = b (a pointed top)
    return np.linalg.norm(q - a - t[:, None] * ab, axis=1)


def _meridian(points: np.ndarray) -> np.ndarray:
    p = np.asarray(points, np.float64).reshape(-1, 3)
    return np.stack([np.hypot(p[:, 0], p[:, 1]), p[:, 2]], axis=1)


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    h = float(params["half_height"])
    q = _meridian(points)
    base, top = np.array([params["base_radius"], -h], float), np.array([params["top_radius"], h], float)
    d = np.minimum(_segment(q, base, top),
                   np.minimum(_segment(q, np.array([0.0, -h]), base), _segment(q, np.array([0.0, h]), top)))
    return np.where(inside(points, params), -d, d)


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    h, r0, r1 = float(params["half_height"]), float(params["base_radius"]), float(params["top_radius"])
    q = _meridian(points)
    radius_at = r0 + (r1 - r0) * (q[:, 1] + h) / (2.0 * h)
    return (np.abs(q[:, 1]) <= h) & (q[:, 0] <= radius_at)
