"""Float64 reference for shaders/deform/bend.glsl: the xz plane turned by -rate x before the DE."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np


def deform(points, params: Mapping[str, Any]) -> np.ndarray:
    p = np.array(points, np.float64).reshape(-1, 3)
    angle = -float(params["rate"]) * p[:, 0]
    c, s = np.cos(angle), np.sin(angle)
    return np.stack([c * p[:, 0] - s * p[:, 2], p[:, 1], s * p[:, 0] + c * p[:, 2]], axis=1)


def lipschitz(radius: float, params: Mapping[str, Any]) -> float:
    """Norm of I + w e_x^T with |w| <= |rate| radius (see the GLSL file)."""
    return 1.0 + abs(float(params["rate"])) * radius


def bound(radius: float, params: Mapping[str, Any]) -> float:
    return radius
