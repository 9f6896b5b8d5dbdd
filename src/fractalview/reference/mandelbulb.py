"""Float64 reference for shaders/fractals/mandelbulb.glsl: the triplex power z -> z^n + c (or + julia_c)."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np


# Agreement of the float32 shader with this reference, at points outside the set: loose, because the
# orbit is chaotic near the surface: float32 rounding in z is amplified by the same factor dr as a
# displacement of c, so after 12 iterations the last few digits differ (measured: median relative
# error 6e-5, 90th percentile 2e-3, worst absolute 4e-3 at a point whose DE is 0.2). The Julia variant
# (c = julia_c = (0.4, -0.5, 0.3), not in the scene) agrees as well: on 3 x 4000 points, median relative
# error 3e-5, 90th percentile 5e-4, 99.2% within these tolerances, worst absolute 4e-4; one point in
# 12000, where float32 and float64 disagree on whether the orbit escaped, got a DE of -4e-4.
AGREEMENT = {"rtol": 1e-2, "atol": 1e-5, "share": 0.95, "worst_atol": 5e-3}

# The DE 0.5 r log r / dr is not 1-Lipschitz everywhere: in a sample of 6000 points outside the
# 12-iteration set, 17 balls of radius DE held points of the set (the worst at 0.18 DE). A step
# factor that removed every such case would cost about 5x the march steps, so the step factor stays
# 1 and the lower-bound test bounds how often a ball is violated instead. Remeasured with 300 taps per
# ball: 33 of 6000 (0.55%), the worst at 0.14 DE. The Julia variant is alike: 36 to 48 of 6000 balls
# (0.6% to 0.8%, worst at 0.29 to 0.38 DE) for power 8 and c = (0.4, -0.5, 0.3) or (0.2, 0.6, -0.3),
# 1 for c = (0, 0, -1), 36 for power 3 and c = (-0.5, 0.5, 0.2), and 94 (1.6%, worst at 0.28 DE) for
# power 4 and c = (-0.2, -0.2, 0.9). Subtracting the escape-time set's potential level from log r
# (as reference/quaternion_julia.py does) removes only 2 of the 28 (seed 1), so the overshoot is not
# from the finite iteration count (likely the triplex power stretching more than the scalar dr says).
# As for any Julia DE, a c whose orbit of 0 escapes (a dust-like set) overshoots near z = 0.
LOWER_BOUND = {"violation_share": 0.01}


def julia_radius(params: Mapping[str, Any]) -> float:
    """(1 + |c|)^(1/(n-1)): holds the Julia set and its bounded orbits (see the GLSL)."""
    return (1.0 + float(np.linalg.norm(params["julia_c"]))) ** (1.0 / (params["power"] - 1.0))


def bound(params: Mapping[str, Any]) -> float:
    if params["julia"]:
        return 1.05 * julia_radius(params)
    return 1.05 * 2.0 ** (1.0 / (params["power"] - 1.0))


def escape_radius(params: Mapping[str, Any]) -> float:
    if params["julia"]:
        return max(float(params["bailout"]), julia_radius(params))
    return float(params["bailout"])


def _triplex_power(z: np.ndarray, r: np.ndarray, n: float) -> np.ndarray:
    with np.errstate(invalid="ignore", divide="ignore"):
        theta = n * np.arccos(np.clip(np.where(r > 0, z[:, 2] / r, 1.0), -1.0, 1.0))
    phi = n * np.arctan2(z[:, 1], z[:, 0])
    rn = r ** n
    return np.stack([rn * np.sin(theta) * np.cos(phi), rn * np.sin(theta) * np.sin(phi), rn * np.cos(theta)], 1)


def map(z: np.ndarray, dr: np.ndarray, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """One step without the constant, as mandelbulb_map() in the GLSL: z -> z^n, dr -> n r^(n-1) dr."""
    n = float(params["power"])
    r = np.linalg.norm(z, axis=1)
    return _triplex_power(z, r, n), dr * n * r ** (n - 1.0)


def _orbit(points: np.ndarray, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Final radius, running derivative and iterations run, stopping each orbit past the bailout."""
    p = np.asarray(points, np.float64).reshape(-1, 3)
    julia = bool(params["julia"])
    c = np.broadcast_to(np.asarray(params["julia_c"], np.float64), p.shape) if julia else p
    dc = 0.0 if julia else 1.0
    n, bailout = float(params["power"]), escape_radius(params)
    z = p.copy()
    dr = np.ones(len(p))
    r = np.linalg.norm(z, axis=1)
    iterations = np.zeros(len(p), np.int64)
    for _ in range(int(params["iterations"])):
        live = r <= bailout
        if not live.any():
            break
        zl, rl = z[live], r[live]
        dr[live] = n * rl ** (n - 1.0) * dr[live] + dc
        z[live] = _triplex_power(zl, rl, n) + c[live]
        r[live] = np.linalg.norm(z[live], axis=1)
        iterations[live] += 1
    return r, dr, iterations


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    r, dr, _ = _orbit(points, params)
    with np.errstate(divide="ignore"):
        # As safe_div in the GLSL: in the Julia variant dr is 0 once the orbit passes z = 0.
        return np.clip(0.5 * np.log(np.maximum(r, 1e-300)) * r / np.maximum(dr, 1e-30), -1e30, 1e30)


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    """Escape-time membership at the same iteration count as the DE: the orbit never passed the bailout."""
    r, _, _ = _orbit(points, params)
    return r <= escape_radius(params)
