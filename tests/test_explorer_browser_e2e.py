"""The scene browser, the open field's Enter and switching fractal in the real explorer (Xvfb, xdotool),
checked from outside through its widget map and its recent files' list, as test_explorer_e2e.py does. Each
explorer is ended by the fixture (SIGTERM): closing its window would ask about the unsaved changes."""

from __future__ import annotations

import os
import tomllib

from PIL import Image

import fractalview
from conftest import ROOT
from test_explorer_scenes import fake_zenity
from test_explorer_e2e import centre, type_into



def shipped(name: str) -> dict:
    return fractalview.load_scene(ROOT / "scenes" / f"{name}.toml").to_dict()


def test_the_browser_opens_the_tree_r_returns_to_its_view_and_enter_opens_a_typed_path(explorers, tmp_path):
    app = explorers()
    opened = app.steady_scene()

    # the tree's thumbnail in the Scenes section opens scenes/tree.toml, and it is listed as recent
    app.click(*centre(app.reveal("header.scenes")))
    tree_thumbnail = app.reveal("scene.tree")
    app.frames_pass(10)  # the pictures are decoded a few a frame
    Image.fromarray(app.window_pixels()).save(os.environ.get("FRACTALVIEW_E2E_LOOK", tmp_path / "browser.png"))
    app.click(*centre(tree_thumbnail))
    tree = app.steady_scene(opened, "the tree to open from the browser")
    assert tree == shipped("tree")
    app.wait(lambda: "recent[0]" in app.ui()["widgets"], 30, "the tree to be listed under Recent files")
    recent = tomllib.loads((app.folder / "recent.toml").read_text())["files"]
    assert recent[0].endswith("scenes/tree.toml"), recent

    # fly off, then R: back to the tree's view, not the Mandelbulb's the explorer started with
    app.hold("w", 1.0)
    moved = app.steady_scene(tree, "the camera to fly")
    app.key("r")
    back = app.steady_scene(moved, "R to reset the view")
    assert back["camera"] == tree["camera"]

    # a path typed into the open field opens with Enter (a hybrid: not any fractal's NAME.toml)
    hybrid = ROOT / "scenes" / "hybrid_mandelbox_mandelbulb.toml"
    app.click(*centre(app.reveal("header.files")))
    type_into(app, "field.open", str(hybrid))
    app.key("Return")
    opened_hybrid = app.steady_scene(back, "Enter to open the typed path")
    assert opened_hybrid == fractalview.load_scene(hybrid).to_dict()
    if "dialogs.missing" in app.ui()["widgets"]:  # no zenity or kdialog on this machine: said, not hung
        assert app.ui()["frame"] > 0

    # opening kept what was there: Ctrl+Z brings the tree back as R left it
    app.wait(lambda: not app.ui()["typing"], 30, "the open field to let go of the keyboard")
    app.key("ctrl+z")
    assert app.steady_scene(opened_hybrid, "undo to bring the tree back") == back


def test_switching_fractal_takes_its_view_unless_keep_camera_and_r_goes_to_it(explorers):
    app = explorers()
    opened = app.steady_scene()

    # the Mandelbox in the list: its own camera, lighting and parameters (scenes/mandelbox.toml)
    app.click(*centre(app.reveal("fractal")))
    app.click(*centre(app.widget("fractal.mandelbox")))
    box = app.steady_scene(opened, "the fractal to switch")
    own = shipped("mandelbox")
    assert box["fractal"] == "mandelbox"
    assert (box["camera"], box["params"], box["lighting"]) == (own["camera"], own["params"], own["lighting"])

    # R after the switch: the Mandelbox's view
    app.hold("d", 0.8)
    moved = app.steady_scene(box, "the camera to strafe")
    app.key("r")
    assert app.steady_scene(moved, "R to reset the view")["camera"] == own["camera"]

    # with keep camera ticked the camera stays where it was flown to
    app.hold("d", 0.8)
    app.wait(lambda: app.ui()["scene"]["camera"] != own["camera"], 30, "the camera to leave the Mandelbox's view")
    moved = app.steady_scene()
    app.click(*centre(app.reveal("fractal.keep_camera")))
    app.wait(lambda: app.ui()["fields"]["keep_camera"], 30, "keep camera to be ticked")
    app.click(*centre(app.reveal("fractal")))
    app.click(*centre(app.widget("fractal.menger")))
    menger = app.steady_scene(moved, "the fractal to switch, keeping the camera")
    assert menger["fractal"] == "menger" and menger["camera"] == moved["camera"]
    assert menger["params"] == shipped("menger")["params"]
    app.key("r")  # R still knows the fractal's own view
    assert app.steady_scene(menger, "R to reset the view")["camera"] == shipped("menger")["camera"]


def test_open_a_file_asks_the_desktops_dialog_and_opens_its_answer(explorers, tmp_path):
    tree = ROOT / "scenes" / "tree.toml"
    asked = fake_zenity(tmp_path, str(tree))  # the dialog's helper, answering as a user picking the tree
    app = explorers(env={"PATH": f"{tmp_path}:{os.environ['PATH']}"})
    opened = app.steady_scene()
    app.click(*centre(app.reveal("header.files")))
    assert "dialogs.missing" not in app.ui()["widgets"]
    app.click(*centre(app.reveal("button.open_dialog")))
    assert app.steady_scene(opened, "the dialog's answer to open") == shipped("tree")
    assert "--file-selection" in asked.read_text()
