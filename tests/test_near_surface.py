"""The shader's DE is a lower bound where the marcher needs it to be: a little before the surface, on camera
rays, at 1e-5 to 1e-2 of the bound (tests/surface_samples.py). A ball of radius step factor x DE around
such a point that holds a set point is a step that can jump the surface: a hole. Each fractal allows
the share its reference module states in LOWER_BOUND["near_surface_share"], with the evidence; uniform
sampling (tests/test_reference.py) sees few of these points, since most of the bound is far from the set."""

import numpy as np
import pytest

from fractalview.library import catalog
from fractalview.compose.hybrid_build import chain
from fractalview.reference import reference, scene_reference
from conftest import scene_of, scenes_dir
from surface_samples import near_surface, overshooting
from test_reference import step_factor

POINTS = 300

# Each fractal's scene, and parameters that change how its DE is built or where it is weakest.
CASES = {
    "mandelbulb-scene": ("mandelbulb", {}),
    "mandelbulb-power-2": ("mandelbulb", {"power": 2.0}),
    "mandelbulb-power-16-bailout-64": ("mandelbulb", {"power": 16.0, "bailout": 64.0}),
    "mandelbulb-30-iterations": ("mandelbulb", {"iterations": 30}),
    "mandelbulb-julia": ("mandelbulb", {"julia": True}),
    "mandelbulb-latitude": ("mandelbulb", {"latitude": True}),
    "mandelbulb-latitude-power-3": ("mandelbulb", {"latitude": True, "power": 3.0}),
    "mandelbox-scene": ("mandelbox", {}),
    "mandelbox-scale-2": ("mandelbox", {"scale": 2.0}),
    "mandelbox-julia-scale-minus-2.5": ("mandelbox", {"julia": True, "scale": -2.5}),
    "mandelbox-min-radius-above-fixed": ("mandelbox", {"min_radius": 1.5, "fixed_radius": 1.0}),
    "menger-scene": ("menger", {}),
    "menger-twisted": ("menger", {"rotation": (10.0, 20.0, 30.0)}),
    "sierpinski-scene": ("sierpinski", {}),
    "sierpinski-scale-1.5": ("sierpinski", {"scale": 1.5}),
    "kifs-scene": ("kifs", {}),
    "kifs-tetrahedral-twisted": ("kifs", {"folds": "tetrahedral", "rotation": (15.0, 30.0, 0.0)}),
    "tree-scene": ("tree", {}),
    "hopf-scene": ("hopf", {}),
    "hopf-thin-tubes": ("hopf", {"radius": 0.01}),
    "benesi_pine-scene": ("benesi_pine", {}),
    "benesi_pine-bailout-64": ("benesi_pine", {"bailout": 64.0}),
    "benesi_pine-12-iterations": ("benesi_pine", {"iterations": 12}),  # its declared most (the delta DE's limit)
    "benesi_pine-delta-0.002": ("benesi_pine", {"delta": 0.002}),  # its declared most (`check`: 0.01 overstepped)
    "quaternion_julia-scene": ("quaternion_julia", {}),
    "quaternion_julia-mandelbrot": ("quaternion_julia", {"mandelbrot": True}),
}

# Where the map itself jumps, no DE can see it (the Mandelbulb's seams, see its GLSL header):
# these allow LOWER_BOUND["seam_share"].
SEAMS = {
    "mandelbulb-fractional-power": ("mandelbulb", {"power": 7.5}),
    "mandelbulb-latitude-even-power": ("mandelbulb", {"latitude": True, "power": 2.0}),
}


def test_every_fractal_has_a_case():
    assert {name for name, _ in CASES.values()} == set(catalog.fractals())


def overshoot_share(renderer, name, edits, seed=3):
    scene = scene_of(name)
    for key, value in edits.items():
        scene = scene.edited("params", key, value)
    ref, params = reference(name), dict(scene.params)

    def inside(points):
        return ref.inside(points, params)

    rng = np.random.default_rng(seed)
    points, gaps = near_surface(inside, scene.camera, ref.bound(params), POINTS, rng)
    assert len(points) >= POINTS // 2, f"only {len(points)} points near the surface in view"
    shader, _ = renderer.probe(scene, points)
    radii = step_factor(name) * shader.astype(np.float64)
    held = overshooting(inside, points, gaps, radii, rng)
    return held.mean(), points[held]


@pytest.mark.parametrize("case", CASES)
def test_de_is_a_lower_bound_near_the_surface(renderer, case):
    name, edits = CASES[case]
    share, where = overshoot_share(renderer, name, edits)
    allowed = reference(name).LOWER_BOUND["near_surface_share"]
    assert share <= allowed, f"{share:.1%} of balls near the surface hold set points, e.g. around {where[:1]}"


@pytest.mark.parametrize("case", SEAMS)
def test_de_near_a_seam_overshoots_no_more_than_measured(renderer, case):
    name, edits = SEAMS[case]
    share, where = overshoot_share(renderer, name, edits)
    assert share <= reference(name).LOWER_BOUND["seam_share"], f"{share:.1%}, e.g. around {where[:1]}"


# The shipped hybrids: one orbit through several formulas, judged by the chained float64 reference.
HYBRIDS = sorted(path.stem for path in scenes_dir().glob("hybrid_*.toml"))


@pytest.mark.parametrize("name", HYBRIDS)
def test_a_hybrids_de_is_a_lower_bound_near_the_surface(renderer, name):
    scene = scene_of(name)
    ref = scene_reference(scene)
    factor = min(step_factor(formula) for formula, _, _ in chain(scene)) * scene.hybrid["step_factor"]
    rng = np.random.default_rng(3)
    points, gaps = near_surface(ref.inside, scene.camera, ref.bound(), POINTS, rng)
    assert len(points) >= POINTS // 2, f"only {len(points)} points near the surface in view"
    shader, _ = renderer.probe(scene, points)
    held = overshooting(ref.inside, points, gaps, factor * shader.astype(np.float64), rng)
    assert held.mean() <= 0.005, f"{held.mean():.1%} of balls near the surface hold set points"

