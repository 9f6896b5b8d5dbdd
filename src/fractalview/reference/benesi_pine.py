"""Float64 reference for shaders/fractals/benesi_pine.glsl: Benesi's fast power-2 pine tree with the
4-point delta DE.

Membership (inside) is escape-time membership at the DE's iteration count: the orbit of the point never
passed the bailout.
"""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# Agreement of the float32 shader with this reference: limited by the forward differences. r = |z_n| is
# 16 to 256 at escape, where a float32 ulp is 1e-6 to 1.5e-5, and the difference r(p + h e) - r(p) is
# only |grad r| h = r log r h / (2 DE), a 1e-4 part of r at a DE of 1: float32 then gets 3 digits of it.
# Measured at 4000 uniform outside points of the scene: median relative error 4e-4, 90th percentile
# 1.2e-3, worst 4.6e-3; worst absolute error 8.9e-3 (at a DE of 1.9). At 4000 points within 0.02 of the
# set: median 1.4e-4, 90th percentile 4.2e-4, worst 5.4e-3 relative; worst absolute 3.8e-5.
AGREEMENT = {"rtol": 1e-2, "atol": 1e-5, "share": 0.99, "worst_atol": 1e-2}

# The delta DE is a heuristic (the map is not conformal, and the gradient is a finite difference), so
# the step factor was measured: balls of radius step factor x shader DE, 300 taps each (one at the rim),
# escape-time membership at the scene's 10 iterations.
#   step factor 1.0: 1 of 6000 uniform outside points violated, 28 of 6000 points within 0.02 of the
#                    set (0.47%), the nearest set point at 0.52 DE;
#   step factor 0.7: 7 of 24000 uniform points (0.03%, 4 seeds) and 4, 7 and 9 of 6000 near-surface
#                    points (0.07% to 0.15%, 3 seeds), the nearest set point at 0.29 DE;
#   step factor 0.5: 2 of 6000 near-surface points.
# Without the level term (the plain 0.5 r log r / |grad r|) 19% of the near-surface balls were violated,
# the nearest set point at 0.08 DE, because that estimates the distance to the limit set, inside the
# 10-iteration set that membership tests. Zero violations would need a step factor under 0.3 (twice
# the march steps of 0.7 for a handful of balls in 10^4), so the step factor is 0.7 (1280x720 of the
# scene: 0.40 s at 1.0, 0.47 s at 0.7, 0.57 s at 0.5; 1.0 loses 366 silhouette pixels of thin branches
# that 0.7 and 0.5 agree on) and the test allows about 3x the worst near-surface share measured.
# Near the surface (tests/test_near_surface.py, 4 x 300 points): 1 of 1200 for the scene, none at bailout 64.
# More iterations weaken the delta DE: 0.75% at 20 and 5.8% at 32, where h |grad| outgrows r and the
# offsets' orbits no longer follow the point's (the finite-difference Jacobian's Frobenius norm in place
# of |grad r|: 0.22% and 2.1%, in float64). An analytic Jacobian would be the fix (not done).
LOWER_BOUND = {"violation_share": 0.005, "near_surface_share": 0.005}


def bound(params: Mapping[str, Any]) -> float:
    b, n = float(params["bailout"]), int(params["iterations"])
    radius = 0.5 + np.sqrt(0.25 + b) + 1e-3
    for j in range(7):
        candidate = 2.0 + 0.025 * 2.0 ** j
        w = candidate
        for _ in range(n):
            if w > b:
                break
            w = w * w - candidate
        if w > b:
            radius = min(radius, candidate)
            break
    return 1.01 * radius


def pine_map(z: np.ndarray, c: np.ndarray) -> np.ndarray:
    """One step z -> f(z) + c of the pine tree, for N x 3 arrays."""
    z2 = z * z
    rho2 = z2[:, 1] + z2[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(rho2 > 0.0, 2.0 * z[:, 0] / np.sqrt(np.where(rho2 > 0.0, rho2, 1.0)), 1.0)
    return np.stack([z2[:, 0] - rho2 + c[:, 0],
                     2.0 * t * z[:, 1] * z[:, 2] + c[:, 2],
                     t * (z2[:, 1] - z2[:, 2]) + c[:, 1]], axis=1)


def _orbits(points: np.ndarray, params: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The orbit of each point until it escapes, and of its three offsets for the same iterations:
    returns |z_n| (N), the offsets' |z_n| (N x 3) and n (N)."""
    p = np.asarray(points, np.float64).reshape(-1, 3)
    h, bailout = float(params["delta"]), float(params["bailout"])
    cs = [p] + [p + h * np.eye(3)[k] for k in range(3)]
    zs = [c.copy() for c in cs]
    r = np.linalg.norm(zs[0], axis=1)
    n = np.zeros(len(p), np.int64)
    for _ in range(int(params["iterations"])):
        live = r <= bailout
        if not live.any():
            break
        for z, c in zip(zs, cs):
            z[live] = pine_map(z[live], c[live])
        r[live] = np.linalg.norm(zs[0][live], axis=1)
        n[live] += 1
    return r, np.stack([np.linalg.norm(z, axis=1) for z in zs[1:]], axis=1), n


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    r, offsets, n = _orbits(points, params)
    grad = np.linalg.norm((offsets - r[:, None]) / float(params["delta"]), axis=1)
    level = 2.0 ** (n - int(params["iterations"])) * np.log(float(params["bailout"]))
    return 0.5 * r * (np.log(np.maximum(r, 1e-30)) - level) / np.maximum(grad, 1e-30)


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    p = np.asarray(points, np.float64).reshape(-1, 3)
    bailout = float(params["bailout"])
    z = p.copy()
    r = np.linalg.norm(z, axis=1)
    for _ in range(int(params["iterations"])):
        live = r <= bailout
        if not live.any():
            break
        z[live] = pine_map(z[live], p[live])
        r[live] = np.linalg.norm(z[live], axis=1)
    return r <= bailout
