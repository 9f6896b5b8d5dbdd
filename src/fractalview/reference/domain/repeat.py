"""Float64 reference for shaders/domain/repeat.glsl: p - spacing round(p / spacing), centred cells."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np


def scaled(p: np.ndarray, spacing: np.ndarray) -> np.ndarray:
    """p / spacing as the shader's safe_div computes it: a zero spacing gives +-1e30 (or 0 at p = 0)."""
    guarded = np.where(np.abs(spacing) < 1e-30, np.where(spacing < 0, -1e-30, 1e-30), spacing)
    return np.clip(p / guarded, -1e30, 1e30)


def domain(points, params: Mapping[str, Any]) -> np.ndarray:
    p = np.array(points, np.float64).reshape(-1, 3)
    s = np.asarray(params["spacing"], np.float64)
    return p - s * np.floor(scaled(p, s) + 0.5)


def bound(radius: float, params: Mapping[str, Any]) -> float:
    return -1.0
