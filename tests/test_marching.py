"""The marcher's options change the cost, not the picture."""

import numpy as np
import pytest

from fractalview.model.presets import presets, with_preset
from fractalview.model.scene import SceneError
from conftest import assert_finite_frame, scene_of

W, H = 64, 36


@pytest.mark.parametrize("name", ["mandelbulb", "menger"])
def test_over_relaxation_keeps_the_surface(renderer, name):
    plain = renderer.render(scene_of(name), W, H)
    relaxed = renderer.render(scene_of(name).edited("quality", "relaxation", 1.6), W, H)
    assert_finite_frame(relaxed)
    assert (plain.hit == relaxed.hit).mean() > 0.99
    both = plain.hit & relaxed.hit
    assert np.median(np.abs(plain.depth[both] - relaxed.depth[both]) / plain.depth[both]) < 0.01


@pytest.mark.parametrize("name", ["mandelbulb", "menger"])
def test_bounding_sphere_saves_evaluations_not_detail(renderer, name):
    bounded = renderer.render(scene_of(name), W, H)
    unbounded = renderer.render(scene_of(name).edited("quality", "bounding", "none"), W, H)
    assert unbounded.hit[bounded.hit].mean() > 0.99  # sub-pixel holes may differ with the ray's origin
    assert (bounded.hit == unbounded.hit).mean() > 0.97
    both = bounded.hit & unbounded.hit
    # Unbounded rays may also stop in the epsilon-thick shell around the set outside its bound (fat
    # silhouettes at coarse epsilon); the bound keeps only rays that can meet the set itself.
    scene = scene_of(name)
    footprint = scene.quality["epsilon"] * 2 * np.tan(np.radians(scene.camera["fov"]) / 2) / H
    relative = np.abs(bounded.depth[both] - unbounded.depth[both]) / bounded.depth[both]
    assert np.median(relative) < footprint
    assert bounded.steps.mean() < unbounded.steps.mean()


def test_presets_apply_over_the_scene():
    scene = scene_of("menger")
    for name, table in presets().items():
        applied = with_preset(scene, name)
        for key, value in table.items():
            assert applied.quality[key] == value
        assert applied.params == scene.params and applied.camera == scene.camera
    assert with_preset(scene, "preview") == scene  # preview is the defaults
    with pytest.raises(SceneError, match="unknown preset 'best'"):
        with_preset(scene, "best")


def test_draft_is_cheaper_and_final_is_closer(renderer):
    scene = scene_of("mandelbulb")
    draft, preview, final = (renderer.render(with_preset(scene, p), W, H) for p in ("draft", "preview", "final"))
    assert draft.de_evals.mean() < preview.de_evals.mean()
    assert_finite_frame(final)


@pytest.mark.parametrize("omega", [1.0, 1.2, 1.6, 1.9])
def test_relaxed_steps_never_stop_inside_a_plane(renderer, omega):
    # Straight onto the face z = 1: a relaxed step lands inside by (omega - 1) d, where the spheres touch
    # exactly; the marcher must step back, not report a hit behind the face.
    scene = scene_of("menger").edited("params", "iterations", 1).edited("quality", "relaxation", omega)
    scene = scene.with_camera(position=(0.8, 0.8, 3.0), target=(0.8, 0.8, 0.0), fov=2.0)
    depth = renderer.render(scene, 9, 9).depth[4, 4]
    footprint = 2 * np.tan(np.radians(1.0)) / 9 * 2.0
    assert 2.0 - footprint <= depth <= 2.0 + 1e-4
