"""Float64 reference for shaders/shapes/octahedron.glsl: |x| + |y| + |z| <= size."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# Exact: in the positive octant, the face plane's distance inside and over the face, else the distance to
# the edge where the projection's negative coordinate is clipped to 0.
EXACT = True


def bound(params: Mapping[str, Any]) -> float:
    return float(params["size"])


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    s = float(params["size"])
    p = np.abs(np.asarray(points, np.float64).reshape(-1, 3))
    m = p.sum(axis=1) - s
    out = m / np.sqrt(3.0)
    for axis in (2, 1, 0):  # the first negative coordinate of the projection wins, as in the shader
        q = np.roll(p, -axis, axis=1)  # q[:, 0] is that coordinate, then the next two cyclically
        t = np.clip(0.5 * (q[:, 2] - q[:, 1] + s), 0.0, s)
        edge = np.linalg.norm(np.stack([q[:, 0], q[:, 1] - s + t, q[:, 2] - t], axis=1), axis=1)
        out = np.where(3.0 * p[:, axis] < m, edge, out)
    return out


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    return np.abs(np.asarray(points, np.float64).reshape(-1, 3)).sum(axis=1) <= float(params["size"])
