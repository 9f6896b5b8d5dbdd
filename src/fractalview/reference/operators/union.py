"""Float64 reference for shaders/operators/union.glsl: min, b's material where b is nearer."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

LIPSCHITZ = 1.0  # min of 1-Lipschitz functions


def op(a, b, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    return np.minimum(a, b), (b < a).astype(np.float64)


def margin(params: Mapping[str, Any]) -> float:
    """Nowhere beyond the two objects (the nearer of two surfaces)."""
    return 0.0
