"""Points near a fractal's surface where the marcher sees them: on camera rays, a little before the first
point of the set (the reference's escape-time membership), at the distances a 1280x720 render's hit
epsilon and last steps have there; and the check that a ball of radius step factor x DE around each
holds no set point."""

from __future__ import annotations

import numpy as np

from fractalview.model.camera_frame import view_frame

COARSE = 512  # samples along each ray, to find the first one inside the set
BISECTIONS = 40  # halvings of the last outside-to-inside step: to 1e-14 of the bound's diameter
GAPS = (1e-5, 1e-2)  # distances before the surface, times the bound: a 1280x720 footprint at the
                     # scenes' cameras is 3e-3 to 8e-3 of it, closer views see less


def float_resolution(points: np.ndarray) -> np.ndarray:
    """As float_resolution() in shaders/core/safe_math.glsl: 4 float32 ulps of the largest coordinate,
    the floor of the marcher's hit epsilon (a DE below it is a hit, whatever it overshoots)."""
    return 4.0 * 2.0 ** -23 * np.maximum(np.abs(points).max(axis=1), 1e-3)


def set_points(inside, radius: float, count: int, rng: np.random.Generator, tries: int = 20) -> np.ndarray:
    """Up to `count` points of the set: drawn uniformly from the bounding sphere's cube, then, for a
    sparse set (a thin tree), also around the points found so far."""
    found = np.zeros((0, 3))
    for _ in range(tries):
        candidates = rng.uniform(-radius, radius, (20000, 3))
        if 0 < len(found) < count:
            candidates[:10000] = found[rng.integers(len(found), size=10000)] + rng.normal(0.0, 0.03 * radius, (10000, 3))
        found = np.concatenate([found, candidates[inside(candidates)]])
        if len(found) >= count:
            break
    return found[rng.permutation(len(found))[:count]]


def camera_rays(inside, camera, radius: float, count: int, rng: np.random.Generator):
    """Origins and unit directions of up to `count` rays from the camera towards points of the set (so
    that each meets it) in the camera's 16:9 view."""
    forward, right, up = view_frame(camera["position"], camera["target"], camera["up"])
    origin = np.asarray(camera["position"], np.float64)
    directions = set_points(inside, radius, 4 * count, rng) - origin
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    tan_half = np.tan(np.radians(camera["fov"]) / 2)
    depth = directions @ forward
    seen = (np.abs(directions @ right) <= tan_half * 16 / 9 * depth) & (np.abs(directions @ up) <= tan_half * depth)
    directions = directions[seen][:count]
    return np.broadcast_to(origin, directions.shape), directions


def first_entries(inside, origins: np.ndarray, directions: np.ndarray, radius: float):
    """Where each ray first enters the set inside the sphere of `radius` (a set point at most 1e-14
    of the diameter past the last point outside it), and which rays do."""
    b = np.einsum("ij,ij->i", origins, directions)
    root = np.sqrt(np.maximum(b * b - np.einsum("ij,ij->i", origins, origins) + radius * radius, 0.0))
    near, far = np.maximum(-b - root, 0.0), -b + root
    t = near[:, None] + (far - near)[:, None] * np.linspace(0.0, 1.0, COARSE)
    within = inside((origins[:, None] + directions[:, None] * t[..., None]).reshape(-1, 3)).reshape(t.shape)
    rows = np.flatnonzero(within.any(axis=1) & ~within[:, 0])
    first = np.argmax(within[rows], axis=1)
    lo, hi = t[rows, first - 1], t[rows, first]
    o, d = origins[rows], directions[rows]
    for _ in range(BISECTIONS):
        mid = 0.5 * (lo + hi)
        entered = inside(o + d * mid[:, None])
        lo, hi = np.where(entered, lo, mid), np.where(entered, mid, hi)
    return o + d * hi[:, None], rows


def near_surface(inside, camera, radius: float, count: int, rng: np.random.Generator):
    """Up to `count` points outside the set, each a log-uniform gap in GAPS x radius before the first
    set point of a camera ray: (points, gaps), the gap being the distance to that set point."""
    origins, directions = camera_rays(inside, camera, radius, 2 * count, rng)
    entries, rows = first_entries(inside, origins, directions, radius)
    gaps = radius * np.exp(rng.uniform(*np.log(GAPS), len(entries)))
    # float32 first: the probe reads float32 points, and the reference must judge the same ones
    points = (entries - directions[rows] * gaps[:, None]).astype(np.float32).astype(np.float64)
    keep = ~inside(points)
    return points[keep][:count], np.linalg.norm(points - entries, axis=1)[keep][:count]


def overshooting(inside, points: np.ndarray, gaps: np.ndarray, radii: np.ndarray, rng: np.random.Generator,
                 taps: int = 128) -> np.ndarray:
    """Which balls of these radii (step factor x DE) hold a set point deeper than the float resolution:
    the ray's own set point `gaps` away, or one of `taps` points drawn in the ball (one at its rim)."""
    floor = float_resolution(points)
    radii = np.maximum(radii - floor, 0.0)
    directions = rng.normal(size=(len(points), taps, 3))
    directions /= np.linalg.norm(directions, axis=2, keepdims=True)
    distances = radii[:, None] * rng.uniform(0.0, 1.0, (len(points), taps)) ** (1 / 3)
    distances[:, 0] = radii
    held = inside((points[:, None] + directions * distances[..., None]).reshape(-1, 3)).reshape(len(points), taps)
    return held.any(axis=1) | (radii > gaps)
