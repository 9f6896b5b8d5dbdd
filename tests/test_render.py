"""Tiny renders of every fractal and every effect, checked as pictures."""

import numpy as np
import pytest

import fractalview
from fractalview.library import catalog
from fractalview.library.paths import scenes_dir
from fractalview.compose.shader_build import ShaderError
from conftest import assert_finite_frame, fractal_names, scene_of

W, H = 48, 27


def luminance(colour):
    return colour @ np.array([0.2126, 0.7152, 0.0722], np.float32)


def bare(name):
    scene = scene_of(name)
    for effect in list(scene.effects):
        scene = scene.with_effect(effect, False)
    return scene


@pytest.mark.parametrize("name", fractal_names())
def test_scene_shows_its_fractal_lit_against_the_sky(renderer, name):
    frame = renderer.render(scene_of(name), W, H)
    assert frame.color.shape == (H, W, 3) and frame.color.dtype == np.float32
    assert frame.depth.shape == (H, W) and frame.steps.dtype == np.int32
    assert_finite_frame(frame)
    hit = frame.hit
    assert 0.1 < hit.mean() < 0.9, f"fractal covers {hit.mean():.0%} of the frame"
    lum = luminance(frame.color)
    assert lum[hit].mean() > 0.15, "the fractal is too dark: is it lit?"
    assert lum[hit].std() > 0.03, "the fractal is flat: is it shaded?"
    corners = [(0, 0), (0, W - 1), (H - 1, 0), (H - 1, W - 1)]
    assert sum(not hit[c] for c in corners) >= 2, "expected sky in the corners"
    sky = frame.color[~hit]
    assert (sky[:, 2] > sky[:, 0]).mean() > 0.9, "the background should be the blue sky"
    assert np.allclose(np.linalg.norm(frame.normal[hit], axis=1), 1.0, atol=1e-3)
    assert (frame.steps[hit] >= 1).all() and (frame.de_evals >= frame.steps).all()


@pytest.mark.parametrize("effect", list(catalog.effects()))
@pytest.mark.parametrize("name", fractal_names())
def test_each_effect_renders_and_changes_the_picture(renderer, name, effect):
    off = renderer.render(bare(name), W, H)
    on = bare(name).with_effect(effect, True)
    if effect == "reflections":  # it mirrors what has a reflectivity: nothing does by default
        on = on.edited("colouring", "reflectivity", 0.5)
    frame = renderer.render(on, W, H)
    assert_finite_frame(frame)
    assert np.array_equal(frame.hit, off.hit), "an effect must not move the surface"
    assert np.abs(frame.color - off.color).max() > 0.02, f"{effect} changed nothing"
    if effect in ("ao", "ao_steps", "hard_shadows", "soft_shadows"):
        assert luminance(frame.color)[frame.hit].mean() < luminance(off.color)[off.hit].mean()
        assert np.allclose(frame.color[~frame.hit], off.color[~off.hit], atol=1e-6), "sky must not darken"


def test_row_zero_is_the_top(renderer):
    # Looking above the sponge puts it in the lower half of the picture.
    scene = scene_of("menger").with_camera(position=(0.0, 0.0, 6.0), target=(0.0, 1.6, 0.0))
    hit = renderer.render(scene, W, H).hit
    assert hit[H // 2:].sum() > 0 and hit[: H // 4].sum() == 0


def test_depth_is_the_ray_length_to_the_hit(renderer):
    # Straight down -z onto the face z = 1 of a level-1 sponge, in a corner square that is not a hole.
    scene = scene_of("menger").edited("params", "iterations", 1)
    scene = scene.with_camera(position=(0.8, 0.8, 3.0), target=(0.8, 0.8, 0.0), fov=2.0)
    frame = renderer.render(scene, 9, 9)
    assert abs(frame.depth[4, 4] - 2.0) < 2e-3
    assert np.allclose(frame.normal[4, 4], (0.0, 0.0, 1.0), atol=1e-2)
    assert np.isinf(renderer.render(scene.with_camera(target=(0.8, 9.0, 0.0)), 9, 9).depth).all()


def test_tiles_join_without_seams(renderer):
    scene = scene_of("mandelbulb")
    whole = renderer.render(scene, 40, 30, tile=256)
    tiled = renderer.render(scene, 40, 30, tile=7)
    assert np.allclose(whole.color, tiled.color, atol=1e-5)
    assert np.array_equal(whole.steps, tiled.steps)
    assert np.allclose(whole.depth[whole.hit], tiled.depth[whole.hit], rtol=1e-6)


def test_antialiasing_averages_jittered_samples(renderer):
    scene = scene_of("menger")
    one = renderer.render(scene, W, H)
    four = renderer.render(scene.edited("quality", "aa", 4), W, H)
    assert_finite_frame(four)
    edges = one.hit != np.roll(one.hit, 1, axis=1)
    assert np.abs(four.color - one.color)[edges].mean() > np.abs(four.color - one.color)[~edges].mean()
    assert np.array_equal(one.depth, four.depth)  # AOVs are the centre sample's


def test_dragging_a_slider_does_not_recompile(renderer):
    scene = scene_of("mandelbulb")
    renderer.render(scene, 8, 8)
    before = renderer.compilations
    for power in (3.0, 5.5, 9.0):
        renderer.render(scene.edited("params", "power", power), 8, 8)
    assert renderer.compilations == before


def test_api_render_and_load(tmp_path):
    scene = fractalview.load_scene(scenes_dir() / "menger.toml")
    frame = fractalview.render(scene, 16, 9)
    assert frame.color.shape == (9, 16, 3) and 0.0 <= frame.color.min() and frame.color.max() <= 1.0


def test_compile_error_names_the_file_and_line(renderer, monkeypatch):
    original = catalog.read_shader

    def broken(name):
        text = original(name)
        if name == "fractals/menger.glsl":
            lines = text.splitlines()
            index = next(i for i, l in enumerate(lines) if "real scale = 1.0;" in l)
            lines[index] = "    real scale = undefined_symbol;"
            return "\n".join(lines) + "\n"
        return text

    monkeypatch.setattr(catalog, "read_shader", broken)
    catalog.reload()  # as after an edit on disk: forget what was read and composed
    line = next(i for i, l in enumerate(original("fractals/menger.glsl").splitlines(), 1) if "real scale = 1.0;" in l)
    try:
        with pytest.raises(ShaderError, match=rf"shaders/fractals/menger.glsl:{line}: .*undefined_symbol"):
            renderer.program(scene_of("menger"))
    finally:
        monkeypatch.undo()
        catalog.reload()


def test_de_evaluations_are_counted_by_stage(renderer):
    scene = bare("menger").with_effect("ao", True).with_effect("soft_shadows", True)
    frame = renderer.render(scene, W, H)
    march, normal, shadows, occlusion = np.moveaxis(frame.stage_evals, 2, 0)
    assert np.array_equal(frame.stage_evals.sum(axis=2), frame.de_evals)
    assert np.array_equal(march, frame.steps)
    assert (normal[frame.hit] == 4).all() and (normal[~frame.hit] == 0).all()
    assert (occlusion[frame.hit] == scene.effects["ao"]["samples"]).all()
    assert shadows[frame.hit].mean() > 1 and (shadows[~frame.hit] == 0).all()
    central = renderer.render(scene.edited("quality", "normals", "central"), W, H)
    assert (central.stage_evals[..., 1][central.hit] == 6).all()
    # The sponge runs a fixed number of folds per DE evaluation, so iterations count exactly.
    assert np.array_equal(frame.iterations, scene.params["iterations"] * frame.de_evals)
