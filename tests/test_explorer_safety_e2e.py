"""The explorer's help overlay, its questions before anything is lost, bookmark numbers with nothing
behind them, and backing out of the solid, in the real explorer (Xvfb, xdotool), checked through its
widget map, its files and its exit status as test_explorer_e2e.py does. Set E2E_SHOTS_DIR to keep
grabs of the overlay and the modal for a look."""

from __future__ import annotations

import os
import time
from pathlib import Path

from PIL import Image

from test_explorer_e2e import centre, distance_of, type_into



def keep_grab(app, name: str) -> None:
    folder = os.environ.get("E2E_SHOTS_DIR")
    if folder:
        Path(folder).mkdir(parents=True, exist_ok=True)
        Image.fromarray(app.window_pixels()).save(Path(folder) / f"{name}.png")


def alive_after_frames(app, count: int = 3) -> bool:
    app.frames_pass(count)
    return app.process.poll() is None


def click_on_the_fractal(app) -> None:
    """A click on the view (no drag): takes the keyboard from a text field, moves nothing."""
    w, h = app.ui()["window"]
    app.click(w * 0.85, h * 0.5)
    app.wait(lambda: not app.ui()["typing"], 30, "the text field to let the keyboard go")


def test_h_shows_the_help_overlay_and_an_unset_bookmark_number_says_so(explorers):
    app = explorers()
    app.steady_scene()
    app.key("h")
    overlay = app.widget("help")
    assert app.ui()["help"] and "help.close" in app.ui()["widgets"]
    assert overlay[2] > 200 and overlay[3] > 200
    keep_grab(app, "help_overlay")
    app.key("h")
    app.wait(lambda: "help" not in app.ui()["widgets"], 30, "H again to hide the help")
    app.key("question")
    app.widget("help")
    app.click(*centre(app.widget("help.close")))
    app.wait(lambda: not app.ui()["help"], 30, "Close to hide the help")

    app.key("5")
    app.wait(lambda: "no bookmark 5" in app.ui()["message"], 30, "the message for an unset bookmark")
    assert app.close() == 0, app.text_output()  # nothing edited: no question


def test_quitting_with_unsaved_changes_asks_and_cancel_keeps_the_session(explorers):
    app = explorers()
    opened = app.steady_scene()
    app.key("o")  # orbit mode: the camera's target moves to the surface, an edit of the scene
    app.steady_scene(opened, "O to pick the orbit target")

    app.key("ctrl+q")
    app.widget("confirm.quit")
    assert app.ui()["asking"] == "quit" and alive_after_frames(app)
    keep_grab(app, "quit_modal")
    app.click(*centre(app.widget("confirm.cancel")))
    app.wait(lambda: app.ui()["asking"] is None and "confirm.quit" not in app.ui()["widgets"], 30, "Cancel")
    assert alive_after_frames(app, 5)

    app.x.close_window(app.window)  # the window's close button asks the same
    app.widget("confirm.quit")
    assert alive_after_frames(app)
    app.click(*centre(app.widget("confirm.quit")))
    assert app.process.wait(30) == 0, app.text_output()


def test_ctrl_s_twice_asks_before_overwriting_and_the_file_keeps_its_content_until_yes(explorers, tmp_path):
    app = explorers()
    opened = app.steady_scene()
    saved = tmp_path / "saved.toml"
    app.click(*centre(app.reveal("header.files")))
    type_into(app, "field.save", str(saved))
    click_on_the_fractal(app)
    app.key("ctrl+s")
    app.wait(saved.exists, 30, "the first Ctrl+S to write the file")
    first = saved.read_text()

    app.key("o")
    app.steady_scene(opened, "O to change the view")
    app.key("ctrl+s")
    app.widget("confirm.overwrite")
    assert app.ui()["asking"] == "overwrite" and saved.read_text() == first
    keep_grab(app, "overwrite_modal")
    app.click(*centre(app.widget("confirm.cancel")))
    app.wait(lambda: app.ui()["asking"] is None, 30, "Cancel")
    assert alive_after_frames(app) and saved.read_text() == first

    app.key("ctrl+s")
    app.click(*centre(app.widget("confirm.overwrite")))
    app.wait(lambda: saved.read_text() != first, 30, "Overwrite to write the file")
    assert "saved the scene" in app.ui()["message"]
    app.key("ctrl+q")  # all saved: it quits without asking
    assert app.process.wait(30) == 0, app.text_output()


def test_flying_into_the_solid_says_so_and_backspace_backs_out(explorers):
    app = explorers()
    app.steady_scene()
    app.click(*centre(app.reveal("header.camera")))
    x0, y0, _, h = app.reveal("camera.stop_at_surface")
    app.click(x0 + h / 2, y0 + h / 2)
    app.frames_pass(3)
    w, wh = app.ui()["window"]
    app.move_pointer(w * 0.85, wh * 0.5)
    # W, not Shift+W: past the surface W creeps on at 0.01 a second, through the dust at the surface (in
    # and out, each time said) and into the body of the set. A speck of dust reads as deep as the body
    # (-0.012, and outside again 5e-4 further on), so W is let go only after 1 s inside without a break:
    # 0.01 of path, more than a speck holds
    inside_since = []

    def deep_inside():
        ui = app.ui()
        if not ui["inside"]:
            inside_since.clear()
        elif not inside_since:
            inside_since.append(time.monotonic())
        return ui if ui["camera_distance"] < -0.01 and inside_since and time.monotonic() - inside_since[0] > 1.0 \
            else None

    app.x.xdotool("keydown", "w")
    try:
        ui = app.wait(deep_inside, 180, "W to fly into the body of the solid")
    finally:
        app.x.xdotool("keyup", "w")
    assert ui["inside"] and distance_of(ui["scene"]) < 0.0 and "inside the solid" in ui["message"]
    app.steady_scene(what="the flight to end")
    ui = app.ui()
    assert ui["inside"] and distance_of(ui["scene"]) < 1e-5, (ui["inside"], ui["camera_distance"], distance_of(ui["scene"]), ui["message"])
    assert "button.back_out" in ui["widgets"]
    keep_grab(app, "inside_the_solid")

    app.key("BackSpace")
    app.wait(lambda: not app.ui()["inside"], 30, "Backspace to back out")
    ui = app.ui()
    assert distance_of(ui["scene"]) > 0.0 and "button.back_out" not in ui["widgets"]
    assert "backed out" in ui["message"]
    assert app.close() == 0, app.text_output()
