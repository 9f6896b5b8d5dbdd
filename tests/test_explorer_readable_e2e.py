"""A readable panel in the real explorer (Xvfb, xdotool; issue 26): at 800x500 the status bar says H
opens help until it has been opened, the help overlay lies inside the window with Close in it, and
nothing behind the overlay shows through it. Every wait is on the UI map, never a fixed sleep."""

from __future__ import annotations

import numpy as np

from fractalview.explorer.status_bar import HELP_HINT

SIZE = (800, 500)
SLOW = 120  # seconds: a loaded 2-core machine may draw a frame a second


def inside(rect, outer) -> bool:
    x, y, w, h = rect
    ox, oy, ow, oh = outer
    return ox <= x and oy <= y and x + w <= ox + ow and y + h <= oy + oh


def note(app) -> str:
    return (app.ui().get("status_bar") or {}).get("note", "")


def test_help_fits_an_800x500_window_opaque_with_close_in_it(explorers):
    app = explorers(size=SIZE)
    app.wait(lambda: note(app).startswith(HELP_HINT), SLOW, "the status bar to say H opens help")

    app.key("h")
    app.wait(lambda: app.ui()["help"], SLOW, "H to open the help overlay")
    help_rect = app.widget("help")  # held still for a few frames: placed by its size
    ui = app.ui()
    widgets, whole = ui["widgets"], [0, 0, *ui["window"]]
    assert ui["window"] == list(SIZE)
    assert inside(help_rect, whole), help_rect
    assert inside(widgets["help.close"], help_rect) and inside(widgets["help.close"], whole)
    assert inside(widgets["help.table"], help_rect)  # the table scrolls within it
    assert not note(app).startswith(HELP_HINT)  # help opened once: the hint has done its work

    # opaque: the same overlay over the panel and over the fractal (F1 hides the panel) is the same picture
    x, y, w, h = (int(v) for v in help_rect)
    top = int(widgets["help.close"][1])  # below the title bar, whose colour follows the focus
    app.move_pointer(SIZE[0] - 8, SIZE[1] / 2)  # off the overlay: no hover changes it
    app.frames_pass(3)
    over_panel = app.window_pixels()[top:y + h, x:x + w].astype(np.int16)
    app.key("F1")
    app.wait(lambda: app.ui()["collapsed"] and app.ui()["help"], SLOW, "F1 to hide the panel under the help")
    app.frames_pass(3)
    over_fractal = app.window_pixels()[top:y + h, x:x + w].astype(np.int16)
    differing = np.mean(np.abs(over_panel - over_fractal).max(axis=2) > 3)
    assert differing < 0.001, f"{differing:.1%} of the overlay's pixels changed with what lies behind it"

    app.key("F1")
    app.wait(lambda: not app.ui()["collapsed"], SLOW, "F1 to bring the panel back")
    cx, cy, cw, ch = app.widget("help.close")
    app.click(cx + cw / 2, cy + ch / 2)
    app.wait(lambda: not app.ui()["help"], SLOW, "Close to close the help overlay")
    app.frames_pass(2)
    assert not note(app).startswith(HELP_HINT)
