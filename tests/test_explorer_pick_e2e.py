"""Picking an object by clicking it in the real explorer (Xvfb, xdotool): a click on the fractal selects
the object drawn there in the panel (the Objects section opens it), a drag that starts on another object
only looks around, and a click on the sky clears the selection. Where to click is found as the test of
object_pick.py finds it, from the camera, and checked against a render of the scene's object ids; what
the explorer selected is read from its UI map."""

from __future__ import annotations

from fractalview.explorer.object_pick import object_at
from fractalview.model.scene import scene_from_dict
from conftest import ROOT, scene_of
from test_object_pick import pixel_of, position

SLOW = 120  # seconds: a loaded 2-core machine may draw a frame a second


def test_a_click_selects_the_object_under_it_a_drag_does_not_and_the_sky_clears_it(explorers, renderer):
    app = explorers(ROOT / "scenes" / "csg_on_ground.toml")
    opened = app.steady_scene(what="the scene to open")
    ui = app.ui()
    ax, ay, _, _ = ui["area"]
    size = tuple(ui["image"])  # the picture's pixels are the area's window pixels under Xvfb (no HiDPI)
    scene = scene_of("csg_on_ground")
    sponge = pixel_of(scene, position(scene, "objects[3]"), size)
    assert object_at(renderer, scene, size, sponge) == "objects[3]"  # the test aims at what is there
    assert ui["selected"] is None and "object.objects[3].shown" not in ui["widgets"]  # many objects: folded

    app.click(ax + sponge[0], ay + sponge[1])
    app.wait(lambda: app.ui()["selected"] == "objects[3]", SLOW, "the click to select the sponge")
    app.widget("object.objects[3].shown")  # opened in the panel
    assert app.ui()["scene"]["camera"] == opened["camera"]  # a click does not look around

    ring = [a + b for a, b in zip(position(scene, "objects[2]"), (0.55, 0.0, 0.0))]  # its centre is the hole
    torus = pixel_of(scene, ring, size)
    assert object_at(renderer, scene, size, torus) == "objects[2]"
    app.drag((ax + torus[0], ay + torus[1]), (ax + torus[0] + 80, ay + torus[1]))
    moved = app.steady_scene(unlike=opened, what="the drag to look around")
    assert moved["camera"] != opened["camera"] and app.ui()["selected"] == "objects[3]"  # a drag picks nothing

    looking = scene_from_dict(moved, "the explorer's view")
    sky = next(((x, 2) for x in range(2, size[0], max(1, size[0] // 8))
                if object_at(renderer, looking, size, (x, 2)) is None), None)
    assert sky is not None, "no sky along the top of the view after the drag"
    app.click(ax + sky[0], ay + sky[1])
    app.wait(lambda: app.ui()["selected"] is None, SLOW, "the click on the sky to clear the selection")
    assert app.ui()["scene"]["camera"] == moved["camera"]
