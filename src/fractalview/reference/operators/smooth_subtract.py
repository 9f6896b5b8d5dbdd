"""Float64 reference for shaders/operators/smooth_subtract.glsl: the smooth max of a and -b."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from . import smooth_intersect

LIPSCHITZ = 1.0  # the smooth max of two 1-Lipschitz functions, a and -b


def op(a, b, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    return smooth_intersect.op(a, -np.asarray(b, np.float64), params)


def margin(params: Mapping[str, Any]) -> float:
    """Nowhere beyond the two objects (at least max(a, -b): it only shrinks)."""
    return 0.0
