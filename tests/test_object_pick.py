"""explorer/object_pick.py: the object under a pixel of the view, from one pixel's object_id pass, named by
its path in the tree; nothing under a sky pixel or in a scene of one fractal."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fractalview.explorer.object_pick import object_at, object_paths
from fractalview.model.camera_frame import view_frame
from conftest import scene_of

SIZE = (320, 180)


def pixel_of(scene, point, size=SIZE) -> tuple[int, int]:
    """Where a point of the world is drawn (x, y from the top left), by the camera's frame and fov."""
    camera = scene.camera
    forward, right, up = view_frame(camera["position"], camera["target"], camera["up"])
    d = np.asarray(point, np.float64) - np.asarray(camera["position"], np.float64)
    half = math.tan(math.radians(camera["fov"]) / 2) * (d @ forward)
    w, h = size
    return int((1 + (d @ right) / (half * w / h)) / 2 * w), int((1 - (d @ up) / half) / 2 * h)


def position(scene, path: str):
    obj = scene.objects[int(path.split("[")[1].split("]")[0])]
    return obj.transform["position"]


def test_the_paths_are_numbered_as_the_pass_numbers_them():
    scene = scene_of("csg_on_ground")
    assert object_paths(scene.objects) == [
        "objects[0]", "objects[1]", *(f"objects[1].objects[{i}]" for i in range(5)), "objects[2]", "objects[3]"]


@pytest.mark.parametrize("name, path, off_centre", [
    ("menger_and_sphere", "objects[1]", (0, 0, 0)),  # the ball
    ("csg_on_ground", "objects[3]", (0, 0, 0)),  # the sponge
    ("csg_on_ground", "objects[2]", (0.55, 0, 0)),  # the torus: its ring (its centre is the hole)
])
def test_the_middle_of_an_object_is_that_object(renderer, name, path, off_centre):
    scene = scene_of(name)
    point = np.add(position(scene, path), off_centre)
    assert object_at(renderer, scene, SIZE, pixel_of(scene, point)) == path


def test_the_middle_of_a_group_is_one_of_its_members(renderer):
    scene = scene_of("csg_on_ground")  # objects[1]: a box cut to a sphere, drilled by three cylinders
    hit = object_at(renderer, scene, SIZE, pixel_of(scene, position(scene, "objects[1]")))
    assert hit is not None and hit.startswith("objects[1].objects[")


def test_the_sky_is_no_object_and_nor_is_one_fractal(renderer):
    scene = scene_of("menger_and_sphere")
    assert object_at(renderer, scene, SIZE, (2, 2)) is None  # a corner: sky all round the objects
    assert object_at(renderer, scene_of("mandelbulb"), SIZE, (SIZE[0] // 2, SIZE[1] // 2)) is None


def test_a_pixel_outside_the_picture_is_refused(renderer):
    with pytest.raises(ValueError, match="not within the 320x180 picture"):
        object_at(renderer, scene_of("menger_and_sphere"), SIZE, (320, 10))
