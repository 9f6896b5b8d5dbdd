"""Float64 reference for shaders/operators/smooth_intersect.glsl: the smooth max, -smin(-a, -b)."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from . import smooth_union

LIPSCHITZ = 1.0  # the negated smooth min of -a and -b: gradient weights in [0, 1] summing to 1


def op(a, b, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    d, share = smooth_union.op(-np.asarray(a, np.float64), -np.asarray(b, np.float64), params)
    return -d, share


def margin(params: Mapping[str, Any]) -> float:
    """Nowhere beyond the two objects (at least max(a, b): it only shrinks)."""
    return 0.0
