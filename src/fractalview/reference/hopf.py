"""Float64 reference for shaders/fractals/hopf.glsl: tubes around the stereographically projected Hopf
fibres over rings of base points on S2.

Membership (inside) is exact solid membership: within the tube radius of some fibre circle, which is
where the DE (the minimum circle distance less the radius) is <= 0.
"""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# Agreement of the float32 shader with this reference: a closed-form circle distance, limited by float32
# at the size of the scene (points up to 3.2 from the origin, circles of radius up to 1.74, where an ulp
# is 2.4e-7). Measured at 4000 uniform outside points of the scene: median relative error 1.6e-7, 90th
# percentile 1.1e-6, worst 1.6e-3; worst absolute error 1.7e-6 (at a DE of 0.6). With a single fibre at
# phi = 0 (no sine or cosine of phi) the worst is still 9e-7: the rounding of the point and the circle.
# At 4000 points within 0.01 of the tubes: worst absolute 1.7e-6, worst relative 0.16 (at a DE of 1e-5).
# The shader places each fibre by its own cos/sin; turning the point by the spacing step by step, as a
# first version did, drifted by 2.4e-6 over ten fibres.
AGREEMENT = {"rtol": 1e-4, "atol": 3e-6, "share": 1.0, "worst_atol": 3e-6}

# An exact distance is a lower bound. Measured with the shader DE, 300 taps a ball (one at 0.999 DE),
# step factor 1: 0 of 6000 uniform outside points and 0 of 6000 within 0.01 of the tubes (2 seeds)
# violated; at 1.1 x DE, 83% of the near-surface balls hold tube points. The largest setting (8 bands of
# 32 fibres, spread 150, tube radius 0.01, bound 7.7): 2 of 3000 near-surface balls, both at a DE of
# 1e-6 with the shader 4e-7 above this reference there: float32 rounding at |p| ~ 7, not the DE.
# Near the surface (tests/test_near_surface.py, 4 x 300 points): none, for the scene and tubes of radius 0.01.
LOWER_BOUND = {"violation_share": 0.0, "near_surface_share": 0.0}


def bound(params: Mapping[str, Any]) -> float:
    half = np.radians(float(params["spread"])) * 0.5
    return 1.01 * ((1.0 + np.sin(half)) / np.cos(half) + float(params["radius"]))


def fibres(params: Mapping[str, Any]) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """Centre, unit normal and radius of each fibre circle, in the shader's order (band-major)."""
    bands, count = max(int(params["bands"]), 1), max(int(params["count"]), 1)
    step = 2.0 * np.pi / count
    out = []
    for k in range(1, bands + 1):
        half = np.radians(float(params["spread"])) * 0.5 * k / bands
        c, s = np.cos(half), np.sin(half)
        for j in range(count):
            phi = step * ((k - 1) * float(params["phase"]) + j)
            out.append((np.array([-np.sin(phi), np.cos(phi), 0.0]) * s / c,
                        np.array([-s * np.cos(phi), -s * np.sin(phi), c]), 1.0 / c))
    return out


def circle_distance(p: np.ndarray, centre: np.ndarray, normal: np.ndarray, radius: float) -> np.ndarray:
    w = p - centre
    h = w @ normal
    rho = np.linalg.norm(w - h[:, None] * normal[None, :], axis=1)
    return np.hypot(rho - radius, h)


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    """The same distance as the shader, which turns the point by -phi about z instead of turning each
    circle by phi; the two agree to rounding."""
    p = np.asarray(points, np.float64).reshape(-1, 3)
    d = np.full(len(p), np.inf)
    for centre, normal, radius in fibres(params):
        d = np.minimum(d, circle_distance(p, centre, normal, radius))
    return d - float(params["radius"])


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    return de(points, params) <= 0.0
