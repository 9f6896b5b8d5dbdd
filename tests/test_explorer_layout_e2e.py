"""The docked panel, the fractal area beside it and the status bar in the real explorer (Xvfb, xdotool),
checked from outside through its widget map, its window's pixels and its screenshots, as
test_explorer_e2e.py does. Every wait is on the explorer's state, with generous timeouts."""

from __future__ import annotations

import numpy as np

from e2e_x11 import image
from test_explorer_e2e import centre


SLOW = 120  # seconds: a loaded 2-core machine may draw a frame a second


def converged(app) -> dict:
    """The UI map once the view has converged and the status bar says so."""
    def done():
        ui = app.ui()
        bar = ui.get("status_bar") or {}
        return ui if ui["phase"] == "converged" and bar.get("state", "").startswith("converged") else None
    return app.wait(done, SLOW, "the view to converge and the status bar to say so")


def hit_centre(pixels: np.ndarray) -> tuple[float, float]:
    """The centre of the box around the fractal's pixels (the sky is bluer than it is red)."""
    hit = pixels[..., 0].astype(int) > pixels[..., 2].astype(int)
    rows, cols = np.nonzero(hit)
    assert rows.size > 0.05 * hit.size, "the fractal is not in the picture"
    return (cols.min() + cols.max()) / 2.0, (rows.min() + rows.max()) / 2.0


def test_the_fractal_is_drawn_beside_the_panel_centred_there_and_f1_gives_it_the_window(explorers):
    app = explorers()
    ui = converged(app)
    w, h = ui["window"]
    ax, ay, aw, ah = ui["area"]
    px, py, pw, ph = ui["widgets"]["panel"]
    bx, by, bw, bh = ui["widgets"]["status_bar"]
    assert (px, py, ph) == (0, 0, h) and pw < ax < w / 2  # docked on the left, the splitter between
    assert ax + aw == w and ay == 0 and by == ah and by + bh == h and bx == ax  # the bar below the area
    assert ui["image"] == [aw, ah]  # the renderer draws the area, not the window

    shot = app.screenshot()
    assert image(shot).shape == (ah, aw, 3)  # screenshots are the area's size
    app.wait(lambda: not app.ui()["fading"], 30, "the refined picture to have faded in")
    app.frames_pass(1)
    window = app.window_pixels()
    shown = window[ay:ay + ah, ax:ax + aw]
    # the window shows, in the area, exactly the picture the screenshot took (converged, one sample)
    assert np.abs(shown.astype(np.int16) - image(shot)).mean() < 1.0
    cx, cy = hit_centre(shown)
    assert abs(cx - aw / 2) < 0.05 * aw and abs(cy - ah / 2) < 0.06 * ah, (cx, cy, aw, ah)
    assert abs(ax + cx - w / 2) > 0.2 * aw  # not centred on the window, behind the panel, as before

    app.key("F1")
    ui = app.wait(lambda: (lambda u: u if u["collapsed"] and u["image"] == [w, h] else None)(app.ui()), SLOW,
                  "F1 to give the fractal the whole window")
    assert ui["area"] == [0, 0, w, h] and "panel" not in ui["widgets"] and "status_bar" not in ui["widgets"]
    converged(app)
    assert image(app.screenshot()).shape == (h, w, 3)
    cx, cy = hit_centre(app.window_pixels())
    assert abs(cx - w / 2) < 0.05 * w

    app.key("F1")
    ui = app.wait(lambda: (lambda u: u if not u["collapsed"] and u["image"] == [aw, ah] else None)(app.ui()),
                  SLOW, "F1 to bring the panel back")
    assert ui["area"] == [ax, ay, aw, ah]
    assert app.close() == 0, app.text_output()


def test_the_status_bar_escape_closing_a_dropdown_the_click_that_closes_one_and_the_splitter(explorers):
    app = explorers()
    opened = app.steady_scene()
    ui = converged(app)
    assert "%" not in ui["status_bar"]["state"] and "1 sample" in ui["status_bar"]["state"]

    # Escape closes the fractal list, choosing nothing
    app.click(*centre(app.reveal("fractal")))
    app.wait(lambda: "fractal.menger" in app.ui()["widgets"], SLOW, "the fractal list to open")
    app.key("Escape")
    app.wait(lambda: "fractal.menger" not in app.ui()["widgets"], SLOW, "Escape to close the fractal list")
    assert app.ui()["scene"] == opened

    # with the list open, a click on a header closes the list and opens that header (it is not swallowed)
    app.click(*centre(app.reveal("fractal")))
    app.wait(lambda: "fractal.menger" in app.ui()["widgets"], SLOW, "the fractal list to open again")
    app.click(*centre(app.ui()["widgets"]["header.timeline"]))  # above the list, in view
    app.wait(lambda: "timeline.animate" in app.ui()["widgets"] and "fractal.menger" not in app.ui()["widgets"],
             SLOW, "one click to close the list and open the Timeline section")
    assert app.ui()["scene"] == opened

    # dragging the splitter widens the panel: the area, and the image drawn, follow
    before = app.ui()["area"]
    sx, sy, sw, sh = app.widget("panel.splitter")
    app.drag((sx + sw / 2, sy + sh / 2), (sx + sw / 2 + 90, sy + sh / 2))
    ui = app.wait(lambda: (lambda u: u if u["area"][0] > before[0] + 60 and u["image"] == u["area"][2:] else None)(
        app.ui()), SLOW, "the splitter to widen the panel")
    assert ui["area"][0] + ui["area"][2] == ui["window"][0] and ui["widgets"]["panel"][2] > sx + 60
    ui = converged(app)
    assert image(app.screenshot()).shape == (ui["area"][3], ui["area"][2], 3)
    assert app.ui()["scene"] == opened
    assert app.close() == 0, app.text_output()
