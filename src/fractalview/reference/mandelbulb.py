"""Float64 reference for shaders/fractals/mandelbulb.glsl: the triplex power z -> z^n + c (or + julia_c),
its polar angle from the z axis or (latitude) from the xy plane."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# Agreement of the float32 shader with this reference, at points outside the set. The orbit is chaotic
# near the surface, but with the angles from atan() (llvmpipe's acos() is 1e-4 off, see the GLSL) float32
# follows it: on 3 x 4000 uniform outside points of the scene, median relative error 1.5e-6, 90th
# percentile 2.5e-5, 99th 1.9e-3, worst absolute 6e-6, all within rtol and atol; alike for the Julia
# variant (c = (0.4, -0.5, 0.3)), the latitude, power 3, and power 16 with bailout 64. (With acos():
# median 6e-5, 90th percentile 2e-3, worst absolute 4e-3.)
AGREEMENT = {"rtol": 1e-2, "atol": 1e-5, "share": 0.99, "worst_atol": 1e-4}

# Balls of radius DE (300 taps, tests/test_reference.py's sampling) around 3 x 6000 uniform outside
# points: none held set points, for the scene, the latitude, and the Julia variant with c = (0.4, -0.5,
# 0.3), (0.2, 0.6, -0.3), (0, 0, -1), or power 3 and c = (-0.5, 0.5, 0.2); 23 (0.13%, the nearest at 0.51
# DE) for power 4 and c = (-0.2, -0.2, 0.9), whose orbit of 0 escapes (a dust-like set, which any Julia
# DE overshoots near z = 0); 3 for the fractional power 7.5 (its seam). The DE of before (the scalar
# derivative, no level, acos()) held set points in 0.55% of them, in 1.6% for that Julia set.
# Near the surface (tests/test_near_surface.py: points 1e-5 to 1e-2 of the bound before the set on camera
# rays): none of 2400 in the scene (8 seeds; 200, 8.3%, before), nor of 1200 each for powers 2, 3 and 16
# (with bailout 64), 30 and 64 iterations, the Julia variant and the latitude with power 3 or 5; 1 of
# 2400 for the latitude with power 8. The test allows 0.5%. At the seams (see the GLSL), 0.1% (power
# 7.5) and 3.2% to 3.7% (latitude, power 2): seam_share allows 5% there.
LOWER_BOUND = {"violation_share": 0.005, "near_surface_share": 0.005, "seam_share": 0.05}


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


def _unit_power(z: np.ndarray, r: np.ndarray, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """z^n / r^n and the map's largest stretch over n r^(n-1), as mandelbulb_unit_power() in the GLSL:
    the polar angle from the z axis, or from the xy plane under `latitude` (Mandelbulber2's convention)."""
    n, latitude = float(params["power"]), bool(params.get("latitude", False))
    rho = np.hypot(z[:, 0], z[:, 1])
    angle = n * (np.arctan2(z[:, 2], rho) if latitude else np.arctan2(rho, z[:, 2]))
    xy, zz = (np.cos(angle), np.sin(angle)) if latitude else (np.sin(angle), np.cos(angle))
    phi = n * np.arctan2(z[:, 1], z[:, 0])
    with np.errstate(divide="ignore", invalid="ignore"):
        stretch = np.where(rho > 0, np.clip(np.abs(xy) * r / np.where(rho > 0, rho, 1.0), 1.0, n), n)
    return np.stack([xy * np.cos(phi), xy * np.sin(phi), zz], 1), stretch


def map(z: np.ndarray, dr: np.ndarray, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """One step without the constant, as mandelbulb_map() in the GLSL: z -> z^n, dr -> n s r^(n-1) dr, s
    the step's largest stretch."""
    n = float(params["power"])
    r = np.linalg.norm(z, axis=1)
    u, stretch = _unit_power(z, r, params)
    return r[:, None] ** n * u, np.minimum(dr * n * stretch * r ** (n - 1.0), 1e30)


def _orbit(points: np.ndarray, params: Mapping[str, Any]) -> tuple[np.ndarray, ...]:
    """Final radius, running derivative (with the stretches), the last step's stretch and the iterations
    run, stopping each orbit past the bailout."""
    p = np.asarray(points, np.float64).reshape(-1, 3)
    julia = bool(params["julia"])
    c = np.broadcast_to(np.asarray(params["julia_c"], np.float64), p.shape) if julia else p
    dc = 0.0 if julia else 1.0
    n, bailout = float(params["power"]), escape_radius(params)
    z = p.copy()
    dr = np.ones(len(p))
    last = np.ones(len(p))
    r = np.linalg.norm(z, axis=1)
    iterations = np.zeros(len(p), np.int64)
    for _ in range(int(params["iterations"])):
        live = r <= bailout
        if not live.any():
            break
        zl, rl = z[live], r[live]
        u, stretch = _unit_power(zl, rl, params)
        dr[live] = np.minimum(n * stretch * rl ** (n - 1.0) * dr[live] + dc, 1e300)
        last[live] = stretch
        z[live] = rl[:, None] ** n * u + c[live]
        r[live] = np.linalg.norm(z[live], axis=1)
        iterations[live] += 1
    return r, dr, last, iterations


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    """0.5 r (log r - level) / dr, the last step's stretch taken back out of dr, as the GLSL (see its
    header)."""
    r, dr, last, m = _orbit(points, params)
    level = float(params["power"]) ** (m - int(params["iterations"])) * np.log(escape_radius(params))
    with np.errstate(divide="ignore"):
        # As safe_div in the GLSL: in the Julia variant dr is 0 once the orbit passes z = 0.
        return np.clip(0.5 * (np.log(np.maximum(r, 1e-300)) - level) * last * r / np.maximum(dr, 1e-30), -1e30, 1e30)


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    """Escape-time membership at the same iteration count as the DE: the orbit never passed the bailout."""
    return _orbit(points, params)[0] <= escape_radius(params)
