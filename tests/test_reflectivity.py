"""Mirrors belong to materials: the reflections effect mirrors each surface by its own reflectivity
(material.reflectivity, [colouring] reflectivity for the scene's own surface; default 0) times Fresnel,
so a mirror floor leaves the ball on it as it was. Out of range is a one-line SceneError."""

from __future__ import annotations

import numpy as np
import pytest

from fractalview.compose import tree_build
from fractalview.model.scene import SceneError, scene_from_dict
from conftest import scene_of

SIZE = (64, 36)
FLOOR, BALL = 0, 1  # object ids: objects[0], objects[1]


def floor_and_ball(floor_reflectivity=0.9, ball_reflectivity=None, reflections=True, lit_by_a_lamp=False):
    """A dark floor and a white ball on it; the ball's material gives no reflectivity unless asked."""
    ball = {"base": [1.0, 1.0, 1.0], "specular": 0.0}
    if ball_reflectivity is not None:
        ball["reflectivity"] = ball_reflectivity
    data = {"objects": [{"shape": "plane", "material": {"base": [0.05, 0.05, 0.05], "specular": 0.0,
                                                         "reflectivity": floor_reflectivity}},
                        {"shape": "sphere", "params": {"radius": 0.5}, "transform": {"position": [0.0, 0.0, 0.7]},
                         "material": ball}],
            "camera": {"position": [0.0, -4.0, 1.2], "target": [0.0, 0.0, 0.4], "up": [0.0, 0.0, 1.0]},
            "lighting": {"sky_zenith": [0.0, 0.0, 0.0], "sky_horizon": [0.0, 0.0, 0.0], "ambient": 0.0,
                         "sun_direction": [0.2, -0.5, 0.8]},
            "quality": {"max_distance": 40.0, "epsilon": 0.05}}
    if lit_by_a_lamp:  # no sun: what the mirror shows of the ball is the lamp's light alone
        data["lighting"]["sun_colour"] = [0.0, 0.0, 0.0]
        data["lights"] = [{"kind": "point", "position": [0.0, -2.0, 2.0], "strength": 6.0}]
    if reflections:
        data["effects"] = {"reflections": {"strength": 1.0, "f0": 1.0}}
    return scene_from_dict(data, "<test>")


def render(renderer, scene):
    return renderer.render(scene, *SIZE, linear=True)  # linear: the object id pass


def mirror_pixels(plain, mirrored):
    """The floor's pixels where the mirror shows the ball (it shows the black sky elsewhere)."""
    return (plain.object_id == FLOOR) & ((mirrored.color - plain.color).max(axis=-1) > 0.02)


def test_a_mirror_floor_changes_the_floor_and_leaves_the_ball_identical(renderer):
    plain, mirrored = render(renderer, floor_and_ball(reflections=False)), render(renderer, floor_and_ball())
    assert np.array_equal(plain.object_id, mirrored.object_id)
    floor, ball = plain.object_id == FLOOR, plain.object_id == BALL
    assert floor.sum() > 200 and ball.sum() > 50
    assert np.array_equal(plain.color[ball], mirrored.color[ball])  # reflectivity 0: not chrome
    assert mirror_pixels(plain, mirrored).sum() >= 10  # the ball's image in the floor
    # elsewhere the floor mirrors the black sky: 0.9 of it goes dark
    assert (np.abs(mirrored.color - plain.color).max(axis=-1)[floor] > 0.005).mean() > 0.5


def test_the_ball_with_a_reflectivity_of_its_own_mirrors_too(renderer):
    plain = render(renderer, floor_and_ball(reflections=False))
    shiny = render(renderer, floor_and_ball(ball_reflectivity=0.9))
    ball = plain.object_id == BALL
    assert (np.abs(shiny.color - plain.color).max(axis=-1)[ball] > 0.01).mean() > 0.5


def test_without_any_reflectivity_the_effect_changes_nothing_and_marches_no_ray(renderer):
    plain = render(renderer, floor_and_ball(floor_reflectivity=0.0, reflections=False))
    on = render(renderer, floor_and_ball(floor_reflectivity=0.0))
    assert np.array_equal(plain.color, on.color) and np.array_equal(plain.de_evals, on.de_evals)


def test_the_mirror_shows_what_the_scene_lights_light(renderer):
    plain = render(renderer, floor_and_ball(reflections=False, lit_by_a_lamp=True))
    mirrored = render(renderer, floor_and_ball(lit_by_a_lamp=True))
    assert mirror_pixels(plain, mirrored).sum() >= 10  # with the sun off, the lamp alone lights the image


def test_a_one_fractal_scene_mirrors_by_its_colouring_reflectivity(renderer):
    scene = scene_of("mandelbulb").with_effect("reflections", True)
    data = scene.to_dict()
    shiny = scene_from_dict({**data, "colouring": {**data["colouring"], "reflectivity": 1.0}}, "<test>")
    plain, mirrored = renderer.render(scene, 32, 18), renderer.render(shiny, 32, 18)
    assert (np.abs(mirrored.color - plain.color).max(axis=-1)[plain.hit] > 0.01).mean() > 0.3


def test_an_object_without_a_material_takes_the_colourings_reflectivity():
    data = floor_and_ball().to_dict()
    data["objects"][1].pop("material")
    scene = scene_from_dict({**data, "colouring": {"reflectivity": 0.4}}, "<test>")
    values = tree_build.uniforms(scene.objects, scene.colouring, scene.lighting)
    assert values["o0_reflectivity"] == pytest.approx(0.9) and values["o1_reflectivity"] == pytest.approx(0.4)


@pytest.mark.parametrize("value", [1.5, -0.1, "high"])
def test_a_reflectivity_out_of_range_is_one_line_naming_the_key(value):
    with pytest.raises(SceneError) as caught:
        floor_and_ball(floor_reflectivity=value)
    message = str(caught.value)
    assert "\n" not in message and "objects[0]: [material] reflectivity: " in message and "unknown" not in message


def test_a_colouring_reflectivity_out_of_range_is_one_line_naming_the_key():
    with pytest.raises(SceneError, match=r"\[colouring\] reflectivity") as caught:
        scene_from_dict({**scene_of("mandelbulb").to_dict(), "colouring": {"reflectivity": 2.0}}, "<test>")
    assert "\n" not in str(caught.value)
