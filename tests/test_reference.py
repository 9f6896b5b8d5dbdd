"""The shader's DEs against the float64 references: agreement, and the lower-bound property."""

import re

import numpy as np
import pytest

from fractalview.library import catalog
from fractalview.library.paths import shaders_dir
from fractalview.reference import reference
from conftest import fractal_names, scene_of


def step_factor(name):
    text = (shaders_dir() / catalog.fractals()[name].path).read_text()
    return float(re.search(rf"const float {name}_step_factor = ([0-9.]+);", text).group(1))


def outside_points(name, count, seed):
    ref, params = reference(name), dict(scene_of(name).params)
    radius = ref.bound(params)
    rng = np.random.default_rng(seed)
    # Rounded to float32 first: the probe reads float32 points, and the reference must judge the same ones.
    points = rng.uniform(-radius, radius, (count * 4, 3)).astype(np.float32).astype(np.float64)
    return points[~ref.inside(points, params)][:count], rng


@pytest.mark.parametrize("name", fractal_names())
def test_shader_de_agrees_with_reference(renderer, name):
    ref, scene = reference(name), scene_of(name)
    points, _ = outside_points(name, 600, seed=11)
    shader, _ = renderer.probe(scene, points)
    expected = ref.de(points, dict(scene.params))
    tol = ref.AGREEMENT
    error = np.abs(shader - expected)
    within = error <= tol["atol"] + tol["rtol"] * np.abs(expected)
    assert within.mean() >= tol["share"], f"only {within.mean():.1%} within tolerance"
    assert error.max() <= tol["worst_atol"] + tol["rtol"] * np.abs(expected).max()
    assert np.isfinite(shader).all() and (shader >= 0).all()


@pytest.mark.parametrize("name", fractal_names())
def test_de_is_a_lower_bound(renderer, name):
    """No point of the set lies within step_factor x DE of a point outside it (shader DE, float64
    membership), or no more often than the reference module states and explains."""
    ref, scene = reference(name), scene_of(name)
    params = dict(scene.params)
    points, rng = outside_points(name, 1000, seed=5)
    shader, _ = renderer.probe(scene, points)
    radius = step_factor(name) * shader.astype(np.float64)
    taps = 96
    directions = rng.normal(size=(len(points), taps, 3))
    directions /= np.linalg.norm(directions, axis=2, keepdims=True)
    distances = radius[:, None] * rng.uniform(0.0, 1.0, (len(points), taps)) ** (1 / 3)
    distances[:, 0] = radius * 0.999  # one tap right at the ball's rim
    inside = ref.inside((points[:, None] + directions * distances[..., None]).reshape(-1, 3), params)
    violations = inside.reshape(len(points), taps).any(axis=1)
    allowed = ref.LOWER_BOUND["violation_share"]
    assert violations.mean() <= allowed, \
        f"{violations.sum()} of {len(points)} balls hold points of the set, e.g. around {points[violations][0]}"


def test_menger_reference_matches_digit_membership():
    ref = reference("menger")
    points = np.random.default_rng(0).uniform(-1.1, 1.1, (50000, 3))
    params = dict(scene_of("menger").params)
    assert np.array_equal(ref.inside(points, params), ref.inside_by_digits(points, params["iterations"]))


@pytest.mark.parametrize("name", fractal_names())
def test_nothing_of_the_set_lies_outside_its_bound(renderer, name):
    ref, scene = reference(name), scene_of(name)
    params = dict(scene.params)
    rng = np.random.default_rng(8)
    directions = rng.normal(size=(20000, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    radii = ref.bound(params) * rng.uniform(1.0, 1.5, (20000, 1))
    assert not ref.inside(directions * radii, params).any()
    shader_bound = renderer.probe_bound(scene)
    assert abs(shader_bound - ref.bound(params)) <= 1e-5 * ref.bound(params), "shader and reference bounds differ"


def double_capable():
    return [n for n in fractal_names() if "double" in catalog.fractals()[n].attrs.get("precision", "")]


@pytest.mark.parametrize("name", double_capable())
def test_double_precision_de_agrees_at_least_as_well(renderer, name):
    ref, scene = reference(name), scene_of(name)
    points, _ = outside_points(name, 600, seed=13)
    expected = ref.de(points, dict(scene.params))
    single, _ = renderer.probe(scene, points)
    double, _ = renderer.probe(scene.edited("quality", "precision", "double"), points)
    assert np.isfinite(double).all()
    assert np.abs(double - expected).max() <= max(np.abs(single - expected).max(), 1e-7)
    frame = renderer.render(scene.edited("quality", "precision", "double"), 32, 18)
    assert np.abs(frame.color - renderer.render(scene, 32, 18).color).mean() < 0.01


def test_the_sierpinski_tetrahedrons_folded_distance_is_that_to_all_four_faces():
    """The shader's route (one fold, three faces) against the plain one (four faces, no fold)."""
    from fractalview.reference import sierpinski

    points = np.random.default_rng(7).uniform(-3.0, 3.0, (20000, 3))
    np.testing.assert_allclose(sierpinski.tetrahedron(points), sierpinski.tetrahedron_by_all_faces(points),
                               rtol=1e-12, atol=1e-12)
