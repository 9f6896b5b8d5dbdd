"""No holes at the corners of the declared ranges: for each pair of parameters that interact, the four
corners render the same share of hit pixels as a slower, tighter march (a quarter of the step, plain
sphere tracing, eight times the steps). Tiny images, with the hit epsilon a 1280x720 render has: a
large epsilon stops rays before they reach the DE's weak spots (the Mandelbulb at power 16 and bailout
64, before its DE was fixed, hit 4.6% of the pixels here and the tighter march none, where 27% is
right; at 48x27's own epsilon, both 31%). A corner with no surface in view hits nothing in either and
passes."""

import itertools

import pytest

from fractalview.library import catalog
from conftest import scene_of
from test_stability import bare

W, H = 48, 27
FINAL_HEIGHT = 720

# The pairs whose effects compound: a scale with the iterations it is applied over, the power with the
# escape radius (r^n before escaping) and with the iterations, folds with the scale, and so on.
PAIRS = {
    "mandelbulb": [("power", "bailout"), ("power", "iterations"), ("bailout", "iterations"), ("power", "latitude"),
                   ("power", "julia")],
    "mandelbox": [("scale", "iterations"), ("scale", "fold_limit"), ("min_radius", "fixed_radius"), ("scale", "julia")],
    "menger": [("scale", "iterations"), ("scale", "offset"), ("rotation", "iterations")],
    "sierpinski": [("scale", "iterations"), ("scale", "offset")],
    "kifs": [("scale", "iterations"), ("scale", "folds"), ("scale", "radius"), ("rotation", "iterations")],
    "tree": [("length_ratio", "iterations"), ("angle", "length_ratio"), ("thickness", "thickness_ratio")],
    "hopf": [("bands", "count"), ("spread", "radius")],
    "benesi_pine": [("bailout", "iterations"), ("delta", "iterations")],
    "quaternion_julia": [("bailout", "iterations"), ("mandelbrot", "iterations"), ("c_w", "slice_w")],
}

# Rays that graze a thin part pass within the epsilon between two steps of the faster march and not of
# the slower one: 0.8% of the pixels at most in the corners here (tree, length ratio 0.9 and 16 levels).
TOLERANCE = 0.015


def ends(param):
    if param.choices:
        return [param.choices[0], param.choices[-1]]
    if param.type == "bool":
        return [False, True]
    if param.type == "vec3":
        return [(param.min,) * 3, (param.max,) * 3]
    return [int(param.min), int(param.max)] if param.type == "int" else [param.min, param.max]


def at_final_epsilon(scene):
    return scene.edited("quality", "epsilon", max(scene.quality["epsilon"] * H / FINAL_HEIGHT, 0.01))


def tighter(scene):
    q = scene.quality
    return (scene.edited("quality", "step_factor", 0.25 * q["step_factor"]).edited("quality", "relaxation", 1.0)
            .edited("quality", "max_steps", min(8 * q["max_steps"], 4096)))


def test_every_fractal_has_pairs_of_declared_parameters():
    assert set(PAIRS) == set(catalog.fractals())
    for name, pairs in PAIRS.items():
        keys = {p.key for p in catalog.fractals()[name].params}
        assert {k for pair in pairs for k in pair} <= keys, name


@pytest.mark.parametrize("name, a, b", [pytest.param(n, a, b, id=f"{n}-{a}-x-{b}") for n, pairs in PAIRS.items()
                                        for a, b in pairs])
def test_corners_hit_as_a_tighter_march_does(renderer, name, a, b):
    params = {p.key: p for p in catalog.fractals()[name].params}
    base = at_final_epsilon(bare(scene_of(name)))
    for va, vb in itertools.product(ends(params[a]), ends(params[b])):
        scene = base.edited("params", a, va).edited("params", b, vb)
        hit = renderer.render(scene, W, H).hit.mean()
        reference = renderer.render(tighter(scene), W, H).hit.mean()
        assert abs(hit - reference) <= TOLERANCE, f"{a} = {va}, {b} = {vb}: {hit:.3f} of pixels hit, {reference:.3f} tighter"
