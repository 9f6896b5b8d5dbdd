"""Float64 reference for shaders/fractals/quaternion_julia.glsl: q -> q^2 + c in the quaternions,
on the 3D slice (x, y, z, slice_w); quaternions are (real, i, j, k) = (x, y, z, w)."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# Agreement of the float32 shader with this reference, at points outside the set: 12 iterations of a
# quadratic map, but points outside escape within a few, so the shader agrees to float32 rounding
# (measured on 3 x 4000 points of the scene: median relative error 9e-8, 90th percentile 2.5e-7,
# worst 2.6e-4 at a DE of 6e-5; worst absolute error 4e-7; the Mandelbrot variant and 24 iterations
# agree as well).
AGREEMENT = {"rtol": 1e-3, "atol": 1e-6, "share": 1.0, "worst_atol": 1e-5}

# With the level term (see the GLSL header), no ball of radius DE held a set point: 6000 points x 300
# taps sampled like the lower-bound test, and the 6000 outside points closest to the surface (DE 2e-8
# to 3e-2, out of 200000), for the scene and for the Mandelbrot variant, c = Hart's
# (-0.291, -0.399, 0.339, 0.437), the rabbit (-0.123, 0.745, 0, 0), (-1.5, 0, 0, 0), the slice w = 0.3
# with c = (-0.65, 0.3, 0.2, 0), bailout 16, and 20 iterations. Without it (the plain
# 0.5 |q| log|q| / |q'|), 5 of the 6000 test-like balls and 190 of the 6000 near ones held set
# points, in float64 as in float32. The one case it fails: a c whose orbit of 0 escapes (c outside the
# Mandelbrot set, a dust-like Julia set), where q' vanishes at the critical point 0 and the DE
# overshoots near it (214 of 300 balls around points 0.01 from 0, for c = 0.5 + 0.5i).
# Near the surface (tests/test_near_surface.py, 4 x 300 points): none, for the scene and the Mandelbrot variant.
LOWER_BOUND = {"violation_share": 0.0, "near_surface_share": 0.0}

MAX_DERIVATIVE = 1e18  # as quaternion_julia_max_derivative in the GLSL


def radius(params: Mapping[str, Any]) -> float:
    """Radius of a 4D ball holding the set (derived in quaternion_julia_radius() in the GLSL)."""
    if params["mandelbrot"]:
        return 2.0
    c = float(np.linalg.norm([*params["c"], params["c_w"]]))
    return 0.5 * (1.0 + np.sqrt(1.0 + 4.0 * c))


def bound(params: Mapping[str, Any]) -> float:
    r, w = radius(params), float(params["slice_w"])
    return float(np.sqrt(max(r * r - w * w, 0.0)))


def _mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    va, vb = a[:, 1:], b[:, 1:]
    real = a[:, 0] * b[:, 0] - np.einsum("ij,ij->i", va, vb)
    vec = a[:, :1] * vb + b[:, :1] * va + np.cross(va, vb)
    return np.concatenate([real[:, None], vec], axis=1)


def _square(q: np.ndarray) -> np.ndarray:
    v = q[:, 1:]
    real = q[:, 0] ** 2 - np.einsum("ij,ij->i", v, v)
    return np.concatenate([real[:, None], 2.0 * q[:, :1] * v], axis=1)


def _orbit(points: np.ndarray, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Final |q|, |q'| and iterations run, stopping each orbit past the escape radius."""
    p = np.asarray(points, np.float64).reshape(-1, 3)
    q = np.concatenate([p, np.full((len(p), 1), float(params["slice_w"]))], axis=1)
    mandelbrot = bool(params["mandelbrot"])
    c = q.copy() if mandelbrot else np.broadcast_to(np.array([*params["c"], params["c_w"]], np.float64), q.shape)
    dc = np.array([1.0, 0.0, 0.0, 0.0]) if mandelbrot else np.zeros(4)
    dq = np.tile([1.0, 0.0, 0.0, 0.0], (len(p), 1))
    escape = escape_radius(params)
    r = np.linalg.norm(q, axis=1)
    iterations = np.zeros(len(p), np.int64)
    for _ in range(int(params["iterations"])):
        live = r <= escape
        if not live.any():
            break
        ql = q[live]
        dq[live] = np.clip(2.0 * _mul(ql, dq[live]) + dc, -MAX_DERIVATIVE, MAX_DERIVATIVE)
        q[live] = _square(ql) + c[live]
        r[live] = np.linalg.norm(q[live], axis=1)
        iterations[live] += 1
    return r, np.linalg.norm(dq, axis=1), iterations


def escape_radius(params: Mapping[str, Any]) -> float:
    return max(float(params["bailout"]), radius(params))


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    """0.5 |q| (log|q| - level) / |q'|, the level being the escape-time set's: 2^(m - n) log R."""
    r, dr, m = _orbit(points, params)
    level = np.exp2(m - int(params["iterations"])) * np.log(escape_radius(params))
    # As safe_div and safe_log in the GLSL: q' stays 0 from the critical point q = 0 of a Julia orbit on.
    return np.clip(0.5 * r * (np.log(np.maximum(r, 1e-30)) - level) / np.maximum(dr, 1e-30), -1e30, 1e30)


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    """Escape-time membership at the same iteration count as the DE: the orbit never passed the escape radius."""
    r, _, _ = _orbit(points, params)
    return r <= escape_radius(params)
