"""Float64 reference for shaders/operators/subtract.glsl: the intersection of a with b's outside."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from . import intersect

LIPSCHITZ = 1.0  # max of a and -b, both 1-Lipschitz


def op(a, b, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    return intersect.op(a, -np.asarray(b, np.float64), params)


def margin(params: Mapping[str, Any]) -> float:
    """Nowhere beyond the two objects (only ever less than the first)."""
    return 0.0
