"""Float64 reference for shaders/fractals/kifs.glsl: Knighty's kaleidoscopic IFS.

Membership (inside) is exact solid membership: a point belongs to the set when its n-th iterate lies in
the ball of the given radius, which is where the DE (|z_n| - radius) / scale^n is <= 0.
"""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from .transforms import rotation_xyz

FOLDS = ("tetrahedral", "octahedral", "icosahedral")

# Agreement of the float32 shader with this reference: folds, a rotation and a ball are well conditioned.
# Measured at 4000 uniform outside points of the scene (icosahedral, 8 iterations): median relative error
# 3.7e-7, 90th percentile 5e-6, worst 1e-2 (at a DE of 5e-6); worst absolute error 5.8e-7. The
# tetrahedral (scale 2, rotated) and octahedral (scale 3) sets: worst absolute error 3.6e-7 and 4.2e-7.
AGREEMENT = {"rtol": 1e-4, "atol": 1e-6, "share": 1.0, "worst_atol": 1e-6}

# Folds are reflections on one side of their mirrors (1-Lipschitz), the rotation is an isometry and the
# scaling is divided back, so the DE is a lower bound of the distance to the set defined above, up to
# rounding. Measured with the shader DE, 300 taps per ball (one at 0.999 DE), step factor 1: for the
# scene, 2 of 48000 uniform outside points (8 seeds) and 1 of 6000 points within 0.01 of the set; for the
# tetrahedral and octahedral sets, 0 of 6000 near-surface points each. Every violating ball had a DE
# under 7e-5 and its set point at 0.998 to 1.0 DE: the shader's DE is within 6e-8 of this one there,
# which is the float32 rounding of the point itself, not a defect of the DE. The share allowed is
# about 10x that measured rate (0.004%-0.017%), so the 1000-point test cannot fail on one such ball.
# Near the surface (tests/test_near_surface.py, 4 x 300 points, balls less the float resolution of the
# point): none, for the scene and the twisted tetrahedral set.
LOWER_BOUND = {"violation_share": 0.002, "near_surface_share": 0.0}


def bound(params: Mapping[str, Any]) -> float:
    return 1.01 * max(float(np.linalg.norm(params["offset"])), float(params["radius"]))


def fold(p: np.ndarray, k: int) -> np.ndarray:
    """Knighty's fold for the Coxeter group [3,k]: mirrors x = 0, y = 0 and the plane normal to nc, k times."""
    cospin = np.cos(np.pi / k)
    nc = np.array([-0.5, -cospin, np.sqrt(0.75 - cospin * cospin)])  # the shader's constants, unrounded
    p = p.copy()
    for _ in range(k):
        p[:, :2] = np.abs(p[:, :2])
        p -= 2.0 * np.minimum(0.0, p @ nc)[:, None] * nc[None, :]
    return p


def _iterate(points: np.ndarray, params: Mapping[str, Any]) -> tuple[np.ndarray, float]:
    z = np.array(points, np.float64).reshape(-1, 3)
    s = float(params["scale"])
    k = 3 + FOLDS.index(params["folds"])
    twist = rotation_xyz(params["rotation"])
    c = np.asarray(params["offset"], np.float64) * (s - 1.0)
    scale = 1.0
    for _ in range(int(params["iterations"])):
        z = s * (fold(z, k) @ twist.T) - c
        scale *= s
    return z, scale


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    z, scale = _iterate(points, params)
    return (np.linalg.norm(z, axis=1) - float(params["radius"])) / scale


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    z, _ = _iterate(points, params)
    return np.linalg.norm(z, axis=1) <= float(params["radius"])
