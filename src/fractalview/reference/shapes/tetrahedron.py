"""Float64 reference for shaders/shapes/tetrahedron.glsl: the regular tetrahedron with vertices at
size * (-1,-1,-1), (-1,1,1), (1,-1,1), (1,1,-1)."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# Exact: the face of largest n . p holds the nearest surface point; inside, its plane distance; outside,
# the distance to that triangle (its plane, or the edge where the projection's largest coordinate is
# clipped to size). Not the max-of-planes formula, which is only a lower bound outside.
EXACT = True

_NORMALS = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], np.float64)


def bound(params: Mapping[str, Any]) -> float:
    return float(np.sqrt(3.0) * params["size"])


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    s = float(params["size"])
    p = np.asarray(points, np.float64).reshape(-1, 3)
    # The face of largest n . p, carried by a symmetry (n's signs) to x + y + z = s, then sorted.
    face = np.argmax(p @ _NORMALS.T, axis=1)
    q = np.sort(p * _NORMALS[face], axis=1)  # q[:, 2] the largest coordinate
    m = q.sum(axis=1) - s
    u = np.clip(0.5 * (q[:, 0] - q[:, 1]), -s, s)
    edge = np.linalg.norm(np.stack([q[:, 0] - u, q[:, 1] + u, q[:, 2] - s], axis=1), axis=1)
    over_face = (m <= 0.0) | (3.0 * q[:, 2] - m <= 3.0 * s)
    return np.where(over_face, m / np.sqrt(3.0), edge)


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    return (np.asarray(points, np.float64).reshape(-1, 3) @ _NORMALS.T).max(axis=1) <= float(params["size"])
