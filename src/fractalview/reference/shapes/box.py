"""Float64 reference for shaders/shapes/box.glsl: a box with rounded edges, rounding clamped."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# The box shrunk by the rounding r, grown again by r: a convex set grown by a radius keeps an exact
# distance inside and out.
EXACT = True


def _inner(params: Mapping[str, Any]) -> tuple[np.ndarray, float]:
    size = np.asarray(params["size"], np.float64)
    r = min(float(params["rounding"]), float(size.min()))
    return size - r, r


def bound(params: Mapping[str, Any]) -> float:
    b, r = _inner(params)
    return float(np.linalg.norm(b)) + r  # the rounded corners are the farthest points


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    b, r = _inner(params)
    q = np.abs(np.asarray(points, np.float64).reshape(-1, 3)) - b
    return np.linalg.norm(np.maximum(q, 0.0), axis=1) + np.minimum(q.max(axis=1), 0.0) - r


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    b, r = _inner(params)
    excess = np.maximum(np.abs(np.asarray(points, np.float64).reshape(-1, 3)) - b, 0.0)
    return np.einsum("ij,ij->i", excess, excess) <= r * r
