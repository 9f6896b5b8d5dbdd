"""One-bounce reflections (shaders/effects/reflections.glsl): compiled in only when asked for, changing
surface pixels only, mirroring what stands on a ground plane, mixed by strength x reflectivity and
Schlick's Fresnel term, finite on grazing rays; the cone pre-pass steps aside for it. Each surface's own
reflectivity: tests/test_reflectivity.py."""

from __future__ import annotations

import numpy as np
import pytest

from fractalview.rendering import cone
from fractalview.model.scene import scene_from_dict
from fractalview.compose.shader_build import fragment_source
from conftest import assert_finite_frame, scene_of

SIZE = (32, 18)
BLACK_SKY = {"sky_zenith": [0.0, 0.0, 0.0], "sky_horizon": [0.0, 0.0, 0.0], "ambient": 0.0}


def mirrors_everywhere(data):
    """Every surface a full mirror (reflectivity 1: [colouring]'s, and every material's), so that the
    effect's strength alone scales the mirror image."""
    def shiny(objects):
        for entry in objects:
            if "material" in entry:
                entry["material"] = {**entry["material"], "reflectivity": 1.0}
            shiny(entry.get("objects", []))
    shiny(data.get("objects", []))
    return {**data, "colouring": {**data.get("colouring", {}), "reflectivity": 1.0}}


def with_reflections(scene, **params):
    data = mirrors_everywhere(scene.to_dict())
    return scene_from_dict({**data, "effects": {**data["effects"], "reflections": params}}, "<test>")


def mirror_scene(camera_z=1.2, **reflections):
    """A dark ground, a white ball on it, a black sky: all the ground can show is the ball's image."""
    data = {"objects": [{"shape": "plane", "material": {"base": [0.05, 0.05, 0.05], "specular": 0.0}},
                        {"shape": "sphere", "params": {"radius": 0.5}, "transform": {"position": [0.0, 0.0, 0.7]},
                         "material": {"base": [1.0, 1.0, 1.0], "specular": 0.0}}],
            "camera": {"position": [0.0, -4.0, camera_z], "target": [0.0, 0.0, 0.4], "up": [0.0, 0.0, 1.0]},
            "lighting": {**BLACK_SKY, "sun_direction": [0.2, -0.5, 0.8]},
            "quality": {"max_distance": 40.0, "epsilon": 0.05}}
    if reflections:
        data["effects"] = {"reflections": reflections}
        data["objects"][0]["material"]["reflectivity"] = 1.0  # the ground is the mirror
    return scene_from_dict(data, "<test>")


def test_it_is_in_the_program_only_when_the_scene_asks_for_it():
    scene = scene_of("mandelbulb")
    assert "reflections" not in fragment_source(scene).text
    text = fragment_source(with_reflections(scene)).text
    assert "#define STAGE_AFTER_SHADE_EFFECT_0 reflections_after_shade" in text


def test_reflections_change_surface_pixels_only(renderer):
    scene = scene_of("csg_on_ground")
    plain, mirrored = renderer.render(scene, *SIZE), renderer.render(with_reflections(scene, strength=0.5), *SIZE)
    sky = ~plain.hit
    assert sky.sum() > 10 and np.array_equal(plain.hit, mirrored.hit)
    assert np.array_equal(plain.color[sky], mirrored.color[sky])
    changed = np.abs(mirrored.color - plain.color).max(axis=-1) > 0.01
    assert changed[plain.hit].mean() > 0.5
    assert (mirrored.de_evals[plain.hit] > plain.de_evals[plain.hit]).all()  # a ray marched from every hit
    off = renderer.render(with_reflections(scene, strength=0.0), *SIZE)
    assert np.array_equal(off.color, plain.color)


def test_the_ground_mirrors_the_ball_below_it(renderer):
    plain, mirrored = renderer.render(mirror_scene(), *SIZE), renderer.render(mirror_scene(strength=1.0), *SIZE)
    ball = plain.hit & (plain.normal[..., 2] < 0.99)
    ground = plain.hit & (plain.normal[..., 2] >= 0.99)
    lit = ground & ((mirrored.color - plain.color).max(axis=-1) > 0.02)
    assert lit.sum() >= 3
    rows, columns = np.nonzero(lit)
    ball_rows, ball_columns = np.nonzero(ball)
    assert rows.min() > ball_rows.mean()  # under the ball on screen
    assert ball_columns.min() <= columns.min() and columns.max() <= ball_columns.max()
    # elsewhere the ground mirrors the black sky: darker by the share the mirror takes, never brighter
    assert (mirrored.color[ground & ~lit] <= plain.color[ground & ~lit] + 1e-6).all()


def test_fresnel_raises_the_reflection_towards_grazing_and_strength_scales_it(renderer):
    scene = scene_of("menger_and_sphere")
    plain = renderer.render(scene, *SIZE).color
    change = {}
    for strength, f0 in ((1.0, 1.0), (1.0, 0.0), (0.5, 1.0)):
        change[strength, f0] = np.abs(renderer.render(with_reflections(scene, strength=strength, f0=f0), *SIZE).color
                                      - plain).max(axis=-1)
    assert (change[1.0, 0.0] <= change[1.0, 1.0] + 1e-6).all()
    assert (change[1.0, 0.0] < 0.5 * change[1.0, 1.0]).mean() > 0.2  # head-on, f0 = 0 reflects little
    assert (change[0.5, 1.0] <= change[1.0, 1.0] + 1e-6).all() and change[0.5, 1.0].sum() < 0.8 * change[1.0, 1.0].sum()


@pytest.mark.parametrize("camera_z", [0.02, 0.2, 1.2])
def test_grazing_rays_stay_finite(renderer, camera_z):
    frame = renderer.render(mirror_scene(camera_z, strength=1.0, f0=0.0), *SIZE)
    assert_finite_frame(frame)
    for name in ("mandelbulb", "kifs"):
        assert_finite_frame(renderer.render(with_reflections(scene_of(name), strength=1.0), *SIZE))


def test_the_reflected_hit_takes_the_colouring_and_the_cone_pre_pass_steps_aside(renderer):
    scene = scene_of("mandelbulb").with_effect("orbit_trap", True)
    mirrored = with_reflections(scene, strength=0.6)
    assert_finite_frame(renderer.render(mirrored, *SIZE))  # the surface colour hook, called from the effect
    coned = scene_from_dict({**mirrored.to_dict(), "quality": {"cone": 8}}, "<test>")
    assert cone.block_size(coned) == 0 and cone.block_size(scene_from_dict(
        {**scene.to_dict(), "quality": {"cone": 8}}, "<test>")) == 8
