"""Float64 reference for shaders/domain/mirror.glsl: abs on the chosen axes."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

AXES = ("x", "y", "z")


def domain(points, params: Mapping[str, Any]) -> np.ndarray:
    p = np.array(points, np.float64).reshape(-1, 3)
    chosen = np.array([bool(params[axis]) for axis in AXES])
    return np.where(chosen, np.abs(p), p)


def bound(radius: float, params: Mapping[str, Any]) -> float:
    return radius
