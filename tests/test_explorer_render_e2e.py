"""Render to file from the panel, in the real explorer (Xvfb, xdotool): an EXR with a depth pass at a
preset picked in the dropdown, written beside the screenshots while the window goes on drawing, with the
scene embedded, as test_explorer_e2e.py drives the explorer."""

from __future__ import annotations

import numpy as np
import OpenEXR

import fractalview
import test_explorer_e2e as e2e
from fractalview.model.presets import with_preset
from test_explorer_e2e import centre



def test_the_panel_renders_an_exr_with_a_depth_pass_at_the_chosen_preset(explorers):
    app = explorers()
    app.steady_scene()
    app.click(*centre(app.reveal("header.files")))
    app.click(*centre(app.reveal("render.format.exr")))
    x0, y0, _, h = app.reveal("render.pass.depth")
    app.click(x0 + h / 2, y0 + h / 2)
    app.click(*centre(app.reveal("render.quality")))
    app.click(*centre(app.widget("render.quality.draft")))
    app.wait(lambda: "render.quality.draft" not in app.ui()["widgets"], 30, "the dropdown to close")
    shown_before = app.ui()["frame"]
    app.click(*centre(app.reveal("button.render")))
    app.wait(lambda: app.ui()["rendering"] or app.ui()["rendered"], 30, "the render to start")
    done = app.wait(lambda: app.ui()["rendered"] or app.ui()["problems"], 240, "the render to end")
    assert done and not app.ui()["problems"], app.ui()["problems"]
    assert app.ui()["frame"] > shown_before + 2  # the window drew on meanwhile

    written = sorted(app.shots.glob("*.exr"))
    assert len(written) == 1 and str(written[0]) in app.ui()["rendered"], app.ui()["rendered"]
    scene = fractalview.load_scene(written[0])
    assert scene == with_preset(fractalview.load_scene(e2e.MANDELBULB), "draft")
    with OpenEXR.File(str(written[0]), separate_channels=True) as exr:
        channels = {name: channel.pixels for name, channel in exr.channels().items()}
    assert set(channels) == {"R", "G", "B", "depth.Z"}
    w, h = app.ui()["area"][2:]
    depth = channels["depth.Z"]
    assert depth.shape == (h, w) and np.isfinite(depth).all() and channels["R"].std() > 0
    assert 0.5 < np.min(depth) < 5.0 and np.max(depth) == np.float32(1e10)  # the bulb, and the sky around it
    assert app.close() == 0, app.text_output()
