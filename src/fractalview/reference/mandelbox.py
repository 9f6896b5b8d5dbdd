"""Float64 reference for shaders/fractals/mandelbox.glsl: box fold, sphere fold, z -> s z + c (or + julia_c)."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# Agreement of the float32 shader with this reference, at points outside the set: folds and a linear
# map are well conditioned and the DE is a ratio of quantities that grow together, so the shader
# agrees to float32 rounding (measured on 3 x 4000 points of the scene: median relative error 1e-7,
# 90th percentile 9e-7, worst absolute error 5e-7; the worst relative error, 0.5, was at a DE of
# 1e-7, where the shader's input point itself is rounded by more than that).
AGREEMENT = {"rtol": 1e-4, "atol": 1e-6, "share": 1.0, "worst_atol": 1e-5}

# The DE max_j (r_j - R) / dr_j (see the GLSL header) kept every ball of radius DE free of set points
# in 6000 points x 300 taps, sampled like the lower-bound test, for the scene (s = -1.5) and for
# s = -2.5, 2 and 3, each with and without the Julia variant, over three seeds: one violation in all
# (s = 2 Julia, at 0.83 DE). Of the 6000 outside points closest to the surface (DE <= 6e-4, out of
# 200000) the float64 DE had none; the shader's float32 DE had 2, both at DE < 4e-7, where the
# float32 rounding of the point (about 2e-7) is larger than the ball. So the step factor is 1.
# The classic DE r / |dr| fails this badly (54% to 99.7% of balls violated, see the GLSL header).
# Near the surface (tests/test_near_surface.py: 4 x 300 points 1e-5 to 1e-2 of the bound before the set on
# camera rays): none for the scene, s = 2, and min radius 1.5 over fixed radius 1 (596 of 600 before the
# min radius was capped, see the GLSL); 2 of 1200 for the Julia variant at s = -2.5. The test allows 0.5%.
LOWER_BOUND = {"violation_share": 0.0, "near_surface_share": 0.005}

# Largest bounding radius returned: for |scale| <= 1 the set is unbounded, and just above 1 the
# derived radius grows without limit.
BOUND_CAP = 100.0

# Iterations an orbit runs on past its escape, for the DE's maximum (see the GLSL header).
EXTRA = 4


def axis_bounds(params: Mapping[str, Any]) -> np.ndarray:
    """Per-axis half-sizes of a box holding the set (derived in mandelbox_axis_bounds() in the GLSL)."""
    s = float(params["scale"])
    a = abs(s)
    if a <= 1.0:
        return np.full(3, BOUND_CAP)
    limit = float(params["fold_limit"])
    if params["julia"]:
        gamma = np.abs(np.asarray(params["julia_c"], np.float64))
        half = (2.0 * limit * a + gamma) / (a - 1.0)
    elif s > 0.0:
        half = np.full(3, 2.0 * limit * (s + 1.0) / (s - 1.0))
    else:
        half = np.full(3, 2.0 * limit)
    return np.minimum(np.maximum(half, 2.0 * limit), BOUND_CAP)


def bound(params: Mapping[str, Any]) -> float:
    return float(min(np.linalg.norm(axis_bounds(params)), BOUND_CAP))


def map(z: np.ndarray, dr: np.ndarray, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """One step without the constant, as mandelbox_map() in the GLSL: box fold, sphere fold, scale."""
    s, limit = float(params["scale"]), float(params["fold_limit"])
    fr2 = float(params["fixed_radius"]) ** 2
    mr2 = min(float(params["min_radius"]) ** 2, fr2)  # no larger than the fixed radius: see the GLSL
    z = 2.0 * np.clip(z, -limit, limit) - z  # box fold
    r2 = np.einsum("ij,ij->i", z, z)
    k = np.where(r2 < mr2, fr2 / mr2, np.where(r2 < fr2, fr2 / np.maximum(r2, 1e-300), 1.0))  # sphere fold
    return s * (z * k[:, None]), dr * k * abs(s)


def _orbit(points: np.ndarray, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """The DE max over j of (r_j - R) / dr_j, and whether the orbit stayed within R = bound() for all
    the iterations. Each orbit runs until the iteration count, or EXTRA iterations past its escape."""
    p = np.asarray(points, np.float64).reshape(-1, 3)
    julia = bool(params["julia"])
    c = np.broadcast_to(np.asarray(params["julia_c"], np.float64), p.shape) if julia else p
    escape = bound(params)
    z = p.copy()
    dr = np.ones(len(p))
    r = np.linalg.norm(z, axis=1)
    best = r - escape
    since = np.where(r > escape, 0, -1)  # iterations since the escape, -1 before it
    for _ in range(int(params["iterations"])):
        live = since < EXTRA
        if not live.any():
            break
        zl, dr[live] = map(z[live], dr[live], params)
        zl = zl + c[live]
        dr[live] = dr[live] + (0.0 if julia else 1.0)
        z[live] = zl
        r[live] = np.linalg.norm(zl, axis=1)
        best[live] = np.maximum(best[live], (r[live] - escape) / dr[live])
        since[live] = np.where((since[live] >= 0) | (r[live] > escape), since[live] + 1, -1)
    return best, since < 0


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    return _orbit(points, params)[0]


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    """Escape-time membership at the same iteration count as the DE: the orbit never left the bound."""
    return _orbit(points, params)[1]
