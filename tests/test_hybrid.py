"""A hybrid scene: two formulas chained in one orbit, checked like a fractal of its own."""

import numpy as np
import pytest

import fractalview
from fractalview.paths import scenes_dir
from fractalview.reference import scene_reference
from fractalview.scene import SceneError
from fractalview.scene_io import scene_from_toml, scene_to_toml
from fractalview.shader_build import fragment_source
from conftest import assert_finite_frame

SCENE = scenes_dir() / "hybrid_mandelbox_mandelbulb.toml"


@pytest.fixture(scope="module")
def hybrid():
    return fractalview.load_scene(SCENE)


def outside(scene, count, seed):
    ref = scene_reference(scene)
    rng = np.random.default_rng(seed)
    radius = ref.bound()
    points = rng.uniform(-radius, radius, (count * 6, 3)).astype(np.float32).astype(np.float64)
    return points[~ref.inside(points)][:count], rng


def test_hybrid_scene_round_trips_and_composes_both_formulas(hybrid):
    assert scene_from_toml(scene_to_toml(hybrid), "x") == hybrid
    files = fragment_source(hybrid).composed.files
    assert "shaders/fractals/mandelbox.glsl" in files and "shaders/fractals/mandelbulb.glsl" in files
    plain = hybrid.to_dict()
    del plain["hybrid"]
    assert "shaders/fractals/mandelbulb.glsl" not in fragment_source(fractalview.scene.scene_from_dict(plain, "x")).composed.files


def test_hybrid_renders_lit_and_finite(renderer, hybrid):
    frame = renderer.render(hybrid, 48, 27)
    assert_finite_frame(frame)
    assert 0.1 < frame.hit.mean() < 0.9
    assert frame.color[frame.hit].mean() > 0.15


def test_hybrid_de_agrees_with_the_chained_reference(renderer, hybrid):
    points, _ = outside(hybrid, 800, seed=3)
    shader, _ = renderer.probe(hybrid, points)
    expected = scene_reference(hybrid).de(points)
    error = np.abs(shader - expected)
    # float32 through a chaotic orbit, as for the Mandelbulb (measured: 95th percentile 2e-5 relative)
    assert (error <= 1e-5 + 1e-3 * np.abs(expected)).mean() > 0.99
    assert error.max() < 5e-4


def test_hybrid_de_times_its_step_factor_is_a_lower_bound(renderer, hybrid):
    points, rng = outside(hybrid, 800, seed=4)
    shader, _ = renderer.probe(hybrid, points)
    radius = hybrid.hybrid["step_factor"] * shader.astype(np.float64)
    taps = 96
    directions = rng.normal(size=(len(points), taps, 3))
    directions /= np.linalg.norm(directions, axis=2, keepdims=True)
    distances = radius[:, None] * rng.uniform(0, 1, (len(points), taps)) ** (1 / 3)
    distances[:, 0] = 0.999 * radius
    inside = scene_reference(hybrid).inside((points[:, None] + directions * distances[..., None]).reshape(-1, 3))
    assert not inside.reshape(len(points), taps).any(axis=1).any()


def test_nothing_of_the_hybrid_lies_outside_its_bound(hybrid):
    rng = np.random.default_rng(9)
    directions = rng.normal(size=(50000, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    points = directions * hybrid.hybrid["bound"] * rng.uniform(1.0, 1.3, (50000, 1))
    assert not scene_reference(hybrid).inside(points).any()


@pytest.mark.parametrize("text, message", [
    ('[hybrid]\nformula = "menger"\n', r"\[hybrid\] formula: expected one of"),
    ('[hybrid]\nformula = "mandelbulb"\nmode = "zigzag"\n', r"\[hybrid\] mode: expected one of alternate, ranges"),
    ('[hybrid]\nformula = "mandelbulb"\n[hybrid.params]\npowr = 3\n', r"\[hybrid.params\] 'powr': unknown key"),
])
def test_bad_hybrid_tables(text, message):
    with pytest.raises(SceneError, match=message):
        scene_from_toml('fractal = "mandelbox"\n' + text, "h.toml")


def test_hybrids_refuse_double_precision():
    text = 'fractal = "mandelbulb"\n[hybrid]\nformula = "mandelbox"\n[quality]\nprecision = "double"\n'
    with pytest.raises(SceneError, match=r"\[quality\] precision: hybrids run in float only"):
        scene_from_toml(text, "h.toml")
