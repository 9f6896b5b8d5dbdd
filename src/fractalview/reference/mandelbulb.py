"""Float64 reference for shaders/fractals/mandelbulb.glsl: the triplex power z -> z^n + c."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np


# Agreement of the float32 shader with this reference, at points outside the set: loose, because the
# orbit is chaotic near the surface: float32 rounding in z is amplified by the same factor dr as a
# displacement of c, so after 12 iterations the last few digits differ (measured: median relative
# error 6e-5, 90th percentile 2e-3, worst absolute 4e-3 at a point whose DE is 0.2).
AGREEMENT = {"rtol": 1e-2, "atol": 1e-5, "share": 0.95, "worst_atol": 5e-3}

# The DE 0.5 r log r / dr is not 1-Lipschitz everywhere: in a sample of 6000 points outside the
# 12-iteration set, 17 balls of radius DE held points of the set (the worst at 0.18 DE). A step
# factor that removed every such case would cost about 5x the march steps, so the step factor stays
# 1 and the lower-bound test bounds how often a ball is violated instead.
LOWER_BOUND = {"violation_share": 0.01}


def bound(params: Mapping[str, Any]) -> float:
    return 1.05 * 2.0 ** (1.0 / (params["power"] - 1.0))


def _triplex_power(z: np.ndarray, r: np.ndarray, n: float) -> np.ndarray:
    with np.errstate(invalid="ignore", divide="ignore"):
        theta = n * np.arccos(np.clip(np.where(r > 0, z[:, 2] / r, 1.0), -1.0, 1.0))
    phi = n * np.arctan2(z[:, 1], z[:, 0])
    rn = r ** n
    return np.stack([rn * np.sin(theta) * np.cos(phi), rn * np.sin(theta) * np.sin(phi), rn * np.cos(theta)], 1)


def _orbit(points: np.ndarray, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Final radius, running derivative and iterations run, stopping each orbit past the bailout."""
    c = np.asarray(points, np.float64).reshape(-1, 3)
    n, bailout = float(params["power"]), float(params["bailout"])
    z = c.copy()
    dr = np.ones(len(c))
    r = np.linalg.norm(z, axis=1)
    iterations = np.zeros(len(c), np.int64)
    for _ in range(int(params["iterations"])):
        live = r <= bailout
        if not live.any():
            break
        zl, rl = z[live], r[live]
        dr[live] = n * rl ** (n - 1.0) * dr[live] + 1.0
        z[live] = _triplex_power(zl, rl, n) + c[live]
        r[live] = np.linalg.norm(z[live], axis=1)
        iterations[live] += 1
    return r, dr, iterations


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    r, dr, _ = _orbit(points, params)
    with np.errstate(divide="ignore"):
        return 0.5 * np.log(np.maximum(r, 1e-300)) * r / dr


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    """Escape-time membership at the same iteration count as the DE: the orbit never passed the bailout."""
    r, _, _ = _orbit(points, params)
    return r <= float(params["bailout"])
