"""Float64 reference for shaders/operators/smooth_union.glsl: the polynomial smooth min."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# min(a, b) - e^2/4k, e = max(k - |a - b|, 0): its gradient weights (1 - e/2k, e/2k) lie in [0, 1] and
# sum to 1, so the result is 1-Lipschitz when a and b are.
LIPSCHITZ = 1.0


def op(a, b, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    k = float(params["k"])
    e = np.maximum(k - np.abs(a - b), 0.0)
    if k == 0.0:  # the sharp union, as the shader's safe_div(0, 0) = 0 makes it
        return np.minimum(a, b), (b < a).astype(np.float64)
    return np.minimum(a, b) - e * e / (4.0 * k), np.clip(0.5 + 0.5 * (a - b) / k, 0.0, 1.0)


def margin(params: Mapping[str, Any]) -> float:
    """The fillet lies at most k/4 below min(a, b): the surface reaches that far beyond both objects."""
    return 0.25 * float(params["k"])
