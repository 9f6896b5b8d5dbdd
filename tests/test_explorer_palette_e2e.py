"""The palette editor and the depth-of-field controls in the real explorer (Xvfb, xdotool), checked from
outside through its widget map and a screenshot, as test_explorer_e2e.py does."""

from __future__ import annotations

import numpy as np
import pytest

import fractalview
from fractalview.explorer.camera_controller import CameraController
from fractalview.explorer.lens_panel import focus_here
from fractalview.reference import reference
from test_explorer_e2e import MANDELBULB, assert_shows_its_scene, centre



def test_the_focus_is_picked_and_a_palette_edited_and_undone_from_the_panel(explorers):
    app = explorers()
    opened = app.steady_scene()
    assert opened["colouring"]["palette"] == "cosine" and opened["camera"]["focus_distance"] == 0.0

    app.click(*centre(app.reveal("header.camera")))
    app.click(*centre(app.reveal("camera.focus_here")))
    focused = app.steady_scene(opened, "the focus to be picked")
    scene = fractalview.load_scene(MANDELBULB)
    de = reference(scene.fractal)
    # from the camera the explorer had when it picked (a wheel event that met the fractal on a loaded
    # machine may have moved it since it opened: 2.18 against the file's 2.28, seen once)
    camera = {**scene.camera, **{k: focused["camera"][k] for k in ("position", "target", "up", "fov")}}
    expected = focus_here(CameraController(lambda p: float(de.de(np.array([p]), scene.params)[0])), camera)
    assert focused["camera"]["focus_distance"] == pytest.approx(expected, rel=1e-3)
    assert expected < 0.95 * np.linalg.norm(np.subtract(camera["target"], camera["position"]))

    app.click(*centre(app.reveal("header.colouring")))
    app.click(*centre(app.reveal("colouring.palette.as_stops")))
    stops = app.steady_scene(focused, "the cosine ramp to become stops")
    assert len(stops["colouring"]["palette"]) == 13
    app.click(*centre(app.reveal("colouring.palette.stops[1].remove")))
    fewer = app.steady_scene(stops, "a stop to be removed")
    assert len(fewer["colouring"]["palette"]) == 12
    assert_shows_its_scene(app.screenshot())
    app.key("ctrl+z")
    assert app.steady_scene(fewer, "undo to bring the stop back")["colouring"] == stops["colouring"]
    assert app.close() == 0, app.text_output()
