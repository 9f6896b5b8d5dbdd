"""Float64 reference for shaders/operators/intersect.glsl: max, b's material where b defines it."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

LIPSCHITZ = 1.0  # max of 1-Lipschitz functions


def op(a, b, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    return np.maximum(a, b), (b > a).astype(np.float64)


def margin(params: Mapping[str, Any]) -> float:
    """Nowhere beyond the two objects (only ever less than both)."""
    return 0.0
