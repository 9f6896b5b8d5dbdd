"""Float64 reference for shaders/fractals/sierpinski.glsl: tetrahedral folds, scaling about a point,
exact distance to the base tetrahedron.

Membership (inside) is exact solid membership of the folded set: a point belongs to the level-n set
when its folded, scaled image lies in the base tetrahedron (vertices (1,1,1), (-1,-1,1), (1,-1,-1),
(-1,1,-1)). At scale 2 and offset (1,1,1) that is the union of the 4^n tetrahedra of the classic
construction (inside_by_subdivision checks it), and the DE is zero exactly there.
"""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

# Agreement of the float32 shader with this reference: folds and a polyhedron distance are well
# conditioned. Measured at 4000 uniform outside points of the scene (8 iterations): median relative
# error 4e-8, 90th percentile 1.3e-7, worst 1.5e-5; worst absolute error 3e-7. With 2300 of them
# within 0.01 of the set: worst relative error 6e-4 (at a DE of 1e-5), worst absolute 1.7e-7.
AGREEMENT = {"rtol": 1e-4, "atol": 1e-6, "share": 1.0, "worst_atol": 1e-6}

# Folds are reflections on one side of their planes (1-Lipschitz), the scaling is divided back and the
# tetrahedron distance is exact, so the DE is a lower bound of the distance to the set defined above.
# Measured with the shader DE: 6000 outside points (2200 of them within 0.01 of the set) x 300 taps
# (one at 0.999 DE): 0 balls held a point of the set at step factor 1. At 1.3 x DE, 40% of the balls
# do, the nearest set point at 1.002 DE: the DE is close to exact.
# Near the surface (tests/test_near_surface.py, 4 x 300 points): none, for the scene and scale 1.5.
LOWER_BOUND = {"violation_share": 0.0, "near_surface_share": 0.0}

_V = np.array([[1.0, 1.0, 1.0], [-1.0, -1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0]])


def bound(params: Mapping[str, Any]) -> float:
    return 1.01 * max(1.7321, float(np.linalg.norm(params["offset"])))


def _fold(p: np.ndarray) -> np.ndarray:
    p = p.copy()
    x, y = p[:, 0].copy(), p[:, 1].copy()
    m = x + y < 0.0
    p[m, 0], p[m, 1] = -y[m], -x[m]
    x, z = p[:, 0].copy(), p[:, 2].copy()
    m = x + z < 0.0
    p[m, 0], p[m, 2] = -z[m], -x[m]
    y, z = p[:, 1].copy(), p[:, 2].copy()
    m = y + z < 0.0
    p[m, 1], p[m, 2] = -z[m], -y[m]
    return p


def triangle_distance(p: np.ndarray, a, b, c) -> np.ndarray:
    """Unsigned distance from each row of p to the triangle abc (Quilez's udTriangle, as in the shader)."""
    a, b, c = (np.asarray(v, np.float64) for v in (a, b, c))
    ba, pa = b - a, p - a
    cb, pb = c - b, p - b
    ac, pc = a - c, p - c
    nor = np.cross(ba, ac)
    edge = (np.sign(pa @ np.cross(ba, nor)) + np.sign(pb @ np.cross(cb, nor))
            + np.sign(pc @ np.cross(ac, nor))) < 2.0

    def seg(e, q):
        t = np.clip((q @ e) / (e @ e), 0.0, 1.0)
        v = e[None, :] * t[:, None] - q
        return (v * v).sum(1)

    edges = np.minimum(np.minimum(seg(ba, pa), seg(cb, pb)), seg(ac, pc))
    face = (pa @ nor) ** 2 / (nor @ nor)
    return np.sqrt(np.maximum(np.where(edge, edges, face), 0.0))


def tetrahedron(p: np.ndarray) -> np.ndarray:
    """Exact signed distance to the base tetrahedron, by the shader's route (planes inside; outside,
    the three faces at (1,1,1) after a fold)."""
    planes = (np.max(-(p @ _V.T), axis=1) - 1.0) / np.sqrt(3.0)
    q = _fold(p)
    v0, v1, v2, v3 = _V
    outside = np.minimum(np.minimum(triangle_distance(q, v0, v1, v2), triangle_distance(q, v0, v2, v3)),
                         triangle_distance(q, v0, v3, v1))
    return np.where(planes <= 0.0, planes, outside)


def tetrahedron_by_all_faces(p: np.ndarray) -> np.ndarray:
    """The same distance from all four faces and no fold: an independent check of the shortcut."""
    planes = (np.max(-(p @ _V.T), axis=1) - 1.0) / np.sqrt(3.0)
    faces = [triangle_distance(p, *np.delete(_V, i, axis=0)) for i in range(4)]
    return np.where(planes <= 0.0, planes, np.min(faces, axis=0))


def _folded(points: np.ndarray, params: Mapping[str, Any]) -> tuple[np.ndarray, float]:
    z = np.array(points, np.float64).reshape(-1, 3)
    s = float(params["scale"])
    c = np.asarray(params["offset"], np.float64) * (s - 1.0)
    scale = 1.0
    for _ in range(int(params["iterations"])):
        z = s * _fold(z) - c
        scale *= s
    return z, scale


def de(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    z, scale = _folded(points, params)
    return tetrahedron(z) / scale


def inside(points: np.ndarray, params: Mapping[str, Any]) -> np.ndarray:
    z, _ = _folded(points, params)
    return np.max(-(z @ _V.T), axis=1) <= 1.0


def inside_by_subdivision(points: np.ndarray, levels: int) -> np.ndarray:
    """Independent membership for the classic set (scale 2, offset (1,1,1)): a point is kept when, at
    every level, it lies in one of the four half-size corner tetrahedra (barycentric coordinates)."""
    p = np.asarray(points, np.float64).reshape(-1, 3)
    # Barycentric coordinates in the base tetrahedron: p = sum w_i V_i with sum w_i = 1.
    m = np.vstack([_V.T, np.ones(4)])
    w = np.linalg.solve(m, np.vstack([p.T, np.ones(len(p))])).T
    keep = np.all(w >= -1e-12, axis=1)
    for _ in range(levels):
        # Corner i holds the points with w_i >= 1/2; there the sub-coordinates are 2w, with 2w_i - 1.
        corner = np.argmax(w, axis=1)
        keep &= w[np.arange(len(w)), corner] >= 0.5 - 1e-12
        w = 2.0 * w
        w[np.arange(len(w)), corner] -= 1.0
    return keep
