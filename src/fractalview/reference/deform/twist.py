"""Float64 reference for shaders/deform/twist.glsl: the xy plane turned by -rate z before the DE."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np


def deform(points, params: Mapping[str, Any]) -> np.ndarray:
    p = np.array(points, np.float64).reshape(-1, 3)
    angle = -float(params["rate"]) * p[:, 2]
    c, s = np.cos(angle), np.sin(angle)
    return np.stack([c * p[:, 0] - s * p[:, 1], s * p[:, 0] + c * p[:, 1], p[:, 2]], axis=1)


def lipschitz(radius: float, params: Mapping[str, Any]) -> float:
    """Largest singular value of the shear [[1, u], [0, 1]], u = |rate| radius (see the GLSL file)."""
    u = abs(float(params["rate"])) * radius
    return 0.5 * u + float(np.sqrt(1.0 + 0.25 * u * u))


def bound(radius: float, params: Mapping[str, Any]) -> float:
    return radius
