"""Float64 reference for shaders/fractals/menger.glsl: folds, scaling about a corner, box distance."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from .transforms import rotation_xyz

# Agreement of the float32 shader with this reference: folds and a box are well conditioned, so the
# shader agrees to float32 rounding (measured: worst relative error 5e-3 at a DE of 1e-5, worst
# absolute error 2e-7).
AGREEMENT = {"rtol": 1e-4, "atol": 1e-6, "share": 1.0, "worst_atol": 1e-6}

# Folds are reflections on one side of their mirrors and the box distance is exact, so no ball of
# radius DE may touch the set. That holds under a rotation too only since the middle layer's fold is a
# reflection (see the GLSL): with the shift of before, 139 of 1200 balls near the surface of the sponge
# twisted by (10, 20, 30) degrees held set points, in float64 as in the shader.
# Near the surface (tests/test_near_surface.py, 4 x 300 points): none, for the scene and the twisted sponge.
LOWER_BOUND = {"violation_share": 0.0, "near_surface_share": 0.0}


def bound(params: Mapping[str, Any]) -> float:
    return 1.7321 * max(1.0, *params["offset"])


def _folded(points: np.ndarray, params: Mapping[str, Any]) -> tuple[np.ndarray, float]:
    p = np.array(points, np.float64).reshape(-1, 3)
    s = float(params["scale"])
    c = np.asarray(params["offset"], np.float64) * (s - 1.0)
    twist = rotation_xyz(params["rotation"])
    scale = 1.0
    for _ in range(int(params["iterations"])):
        p = -np.sort(-np.abs(p), axis=1)  # abs, then components in descending order
        p = s * p - c
        p[:, 2] = np.where(p[:, 2] < -0.5 * c[2], -c[2] - p[:, 2], p[:, 2])  # a reflection: see the GLSL
        p = p @ twist.T
        scale *= s
    return p, scale


def _box(p: np.ndarray) -> np.ndarray:
    q = np.abs(p) - 1.0
    return np.linalg.norm(np.maximum(q, 0.0), axis=1) + np.minimum(q.max(axis=1), 0.0)


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    p, scale = _folded(points, params)
    return _box(p) / scale


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    p, _ = _folded(points, params)
    return _box(p) <= 0.0


def inside_by_digits(points: np.ndarray, levels: int) -> np.ndarray:
    """Independent membership for the classic sponge (scale 3, offset 1, no rotation) on [-1, 1]^3:
    a point is removed at a level where two or more of its base-3 digits are the middle digit."""
    u = (np.asarray(points, np.float64).reshape(-1, 3) + 1.0) / 2.0
    keep = np.all((u >= 0.0) & (u <= 1.0), axis=1)
    for _ in range(levels):
        u = u * 3.0
        digit = np.floor(u)
        middle = (digit == 1) & (u - digit > 0.0)
        keep &= middle.sum(axis=1) < 2
        u = u - digit
    return keep
