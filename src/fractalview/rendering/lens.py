"""Thin-lens depth of field: `[camera] aperture` (the lens radius, in scene units; 0 is a pinhole) and
`focus_distance` (to the plane in focus, along the view; 0: the target's distance, so that what the
camera looks at, and orbits, stays sharp, as a focus object does in Blender).

Each anti-aliasing sample k takes a point of the lens, sample(k), beside its pixel jitter; the shader
(core/lens.glsl) starts the ray there, aimed at where the pinhole ray meets the plane in focus. So a
render with aa N, and the explorer's still accumulation, converge to the blurred image at no cost per
sample beyond the jitter's: with aa 1 the one sample is the lens centre, the pinhole image.
"""

from __future__ import annotations

import math
from typing import Any, Mapping

# A Kronecker sequence, as the jitter's R2 is, with steps (frac sqrt 2, frac sqrt 3): rationally
# independent of R2's powers of the plastic number, so the 4D points (jitter, lens) stay spread. Halton
# (2, 3) was the first choice and is worse here: R2's first step 1/1.3247 is nearly 3/4, which tracks base
# 2, and the two correlate up to 0.95 over 8 samples and 0.42 over 16-32 (these: 0.36, 0.15, 0.24).
STEP = (math.sqrt(2.0) % 1.0, math.sqrt(3.0) % 1.0)


def sample(k: int) -> tuple[float, float]:
    """Sample k's point of the unit disk; sample 0 is the centre (its ray is the pinhole's, as its
    jitter is the pixel centre: the AOVs come from it)."""
    u = (0.5 + k * STEP[0]) % 1.0
    v = (0.5 + k * STEP[1]) % 1.0
    return concentric(u, v)


def concentric(u: float, v: float) -> tuple[float, float]:
    """Shirley and Chiu's concentric map of the unit square onto the unit disk: it keeps areas and
    neighbourhoods, so the sequence's spread on the square carries over to the lens."""
    a, b = 2.0 * u - 1.0, 2.0 * v - 1.0
    if a == 0.0 and b == 0.0:
        return (0.0, 0.0)
    if abs(a) > abs(b):
        r, phi = a, math.pi / 4.0 * (b / a)
    else:
        r, phi = b, math.pi / 2.0 - math.pi / 4.0 * (a / b)
    return (r * math.cos(phi), r * math.sin(phi))


def focus_distance(camera: Mapping[str, Any]) -> float:
    """The plane in focus: the camera's focus_distance, or where it is 0, the target's distance."""
    if camera["focus_distance"] > 0.0:
        return float(camera["focus_distance"])
    return math.dist(camera["position"], camera["target"])


def uniforms(camera: Mapping[str, Any]) -> dict[str, float]:
    """core/lens.glsl's per-scene uniforms (u_lens, the per-sample one, is set beside u_jitter)."""
    return {"u_lens_radius": float(camera["aperture"]), "u_focus_distance": focus_distance(camera)}
