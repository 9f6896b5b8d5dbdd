"""Float64 reference for shaders/domain/repeat_limited.glsl: count copies per axis, centred on the
origin, the cell index clamped to the block."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from .repeat import scaled


def half_span(params: Mapping[str, Any]) -> np.ndarray:
    counts = [int(params[f"count_{axis}"]) for axis in "xyz"]
    return 0.5 * (np.array(counts, np.float64) - 1.0)


def centres(params: Mapping[str, Any]) -> np.ndarray:
    """Every copy's centre, for the tests: spacing (k - (count - 1) / 2), 0 <= k < count."""
    h = half_span(params)
    grids = np.meshgrid(*[np.arange(int(2 * n) + 1) - n for n in h], indexing="ij")
    return np.stack([g.ravel() for g in grids], axis=1) * np.asarray(params["spacing"], np.float64)


def domain(points, params: Mapping[str, Any]) -> np.ndarray:
    p = np.array(points, np.float64).reshape(-1, 3)
    s = np.asarray(params["spacing"], np.float64)
    h = half_span(params)
    k = np.clip(np.floor(scaled(p, s) + h + 0.5), 0.0, 2.0 * h)
    return p - s * (k - h)


def bound(radius: float, params: Mapping[str, Any]) -> float:
    return float(np.linalg.norm(np.asarray(params["spacing"], np.float64) * half_span(params))) + radius
