"""Float64 reference for shaders/fractals/tree.glsl: a branching tree of capsules by move, fold, turn
and scale.

Membership (inside) is exact solid membership: a point belongs to the tree when, at some level, its
image in that level's frame lies in the level's capsule, which is where the DE (their minimum distance,
scaled back) is <= 0.
"""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from .transforms import rotation_xyz

# Agreement of the float32 shader with this reference: moves, folds, two rotations and a capsule are well
# conditioned. Measured at 4000 uniform outside points of the scene: median relative error 6e-8, 90th
# percentile 2.5e-7, worst 6e-6; worst absolute error 1.7e-6, at a DE of 4.8 (float32 rounding of a
# point 3.5 from the origin). At 4000 points within 0.01 of the tree: worst relative 4e-3 (at a DE of
# 4e-6), worst absolute 3e-7.
AGREEMENT = {"rtol": 1e-4, "atol": 1e-6, "share": 1.0, "worst_atol": 1e-6}

# Moves, folds and rotations are 1-Lipschitz and each level's scaling is divided back, so every term and
# their minimum are 1-Lipschitz and zero on the set: a lower bound. Measured with the shader DE, 300 taps
# a ball (one at 0.999 DE), step factor 1: 0 of 6000 uniform outside points and 0 of 6000 points within
# 0.01 of the tree violated; at 1.2 x DE, 99% of the near-surface balls hold tree points (the nearest at
# 1.0 DE: the DE is exact there). A wide, untapering tree (angle 80, twist 0, thickness ratio 1, length
# ratio 0.85): 1 of 6000 near-surface balls, at a DE of 2e-6 and the set point at 0.966 DE, which is the
# float32 rounding of the point itself (shader DE 2.05e-6 against 1.91e-6 here).
# Near the surface (tests/test_near_surface.py, 4 x 300 points): none.
LOWER_BOUND = {"violation_share": 0.0, "near_surface_share": 0.0}


def bound(params: Mapping[str, Any]) -> float:
    return 1.01 * (1.0 / (1.0 - float(params["length_ratio"])) + float(params["thickness"]))


def _branch(z: np.ndarray, radius: float) -> np.ndarray:
    q = z.copy()
    q[:, 1] -= np.clip(z[:, 1], 0.0, 1.0)
    return np.linalg.norm(q, axis=1) - radius


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    lr = float(params["length_ratio"])
    turn = rotation_xyz((0.0, params["twist"], 0.0)) @ rotation_xyz((0.0, 0.0, params["angle"]))
    radius = float(params["thickness"])
    grow = float(params["thickness_ratio"]) / lr
    z = np.array(points, np.float64).reshape(-1, 3)
    scale = 1.0
    d = _branch(z, radius)
    for _ in range(int(params["iterations"])):
        z[:, 1] -= 1.0
        z[:, 0] = np.abs(z[:, 0])
        z = (z @ turn.T) / lr
        scale *= lr
        radius *= grow
        d = np.minimum(d, _branch(z, radius) * scale)
    return d


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    return de(points, params) <= 0.0
