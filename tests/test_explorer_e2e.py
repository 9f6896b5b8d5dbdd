"""The explorer end to end: a real process in a real X window (Xvfb), driven with real key presses and
mouse drags, checked from outside through its screenshots (PNG files with the scene embedded), its
window's pixels, its exit status and its widget map."""

from __future__ import annotations


import numpy as np
import pytest

import fractalview
from fractalview.playback import scene_at
from fractalview.reference import reference
from conftest import ROOT, copy_of_the_checkout
from e2e_x11 import image, surface_share, wait_for

MANDELBULB = ROOT / "scenes" / "mandelbulb.toml"


def distance(scene) -> float:
    return float(reference(scene.fractal).de(np.array([scene.camera["position"]]), scene.params)[0])


def distance_of(data: dict) -> float:
    """The reference DE at the camera of a scene given as plain data (the explorer's widget map)."""
    return float(reference(data["fractal"]).de(np.array([data["camera"]["position"]]), data["params"])[0])


def forward(scene) -> np.ndarray:
    f = np.subtract(scene.camera["target"], scene.camera["position"])
    return f / np.linalg.norm(f)


def assert_shows_its_scene(png) -> None:
    """The screenshot is what a headless render of the scene it carries gives: it reopens to that view."""
    scene = fractalview.load_scene(png)
    shot = image(png).astype(np.int16)
    h, w = shot.shape[:2]
    again = (np.clip(fractalview.render(scene, w, h).color, 0, 1) * 255 + 0.5).astype(np.int16)
    diff = np.abs(shot - again)
    assert diff.mean() < 0.5 and np.mean(diff > 8) < 0.002, f"{png.name} differs from its scene's render"


def test_fly_in_change_power_toggle_shadows_and_screenshot(explorers):
    app = explorers()
    opened = fractalview.load_scene(MANDELBULB)

    first = app.screenshot()
    start = fractalview.load_scene(first)
    assert start.camera == opened.camera and start.params == opened.params
    assert "soft_shadows" in start.effects

    # fly: hold W with the pointer over the fractal, until the camera has come well closer (however slow
    # the frames are: a frame's step is bounded, so a loaded machine flies less far per second)
    w, h = app.ui()["window"]
    app.move_pointer(w * 0.8, h * 0.5)
    app.x.xdotool("keydown", "w")
    try:
        app.wait(lambda: distance_of(app.ui()["scene"]) < 0.6 * distance(start), 60, "W to fly the camera in")
    finally:
        app.x.xdotool("keyup", "w")
    app.steady_scene(what="the flight to end")
    flown_png = app.screenshot()
    flown = fractalview.load_scene(flown_png)
    step = np.subtract(flown.camera["position"], start.camera["position"])
    assert np.dot(step, forward(start)) > 0.05, "W did not move the camera forward"
    assert np.linalg.norm(step - np.dot(step, forward(start)) * forward(start)) < 1e-6 * np.linalg.norm(step) + 1e-9
    assert 0 < distance(flown) < distance(start), "flying forward did not bring the camera closer"
    assert surface_share(image(flown_png)) > surface_share(image(first)) + 0.05, "the fractal did not grow"

    # drag the power slider from a third of the way to four fifths
    x0, y0, sw, sh = app.widget("params.power")
    power = opened.params["power"]
    app.drag((x0 + sw * 0.35, y0 + sh / 2), (x0 + sw * 0.8, y0 + sh / 2))
    wait_for(lambda: app.ui()["scene"]["params"]["power"] != power, 30, "the power to change")
    powered_png = app.screenshot()
    powered = fractalview.load_scene(powered_png)
    lo, hi = 2.0, 16.0  # the declared range of power
    assert powered.params["power"] == pytest.approx(lo + 0.8 * (hi - lo), abs=1.0)
    assert powered.camera == flown.camera
    assert np.abs(image(powered_png).astype(int) - image(flown_png)).mean() > 2, "power changed, picture did not"

    # toggle soft shadows off with its checkbox
    x0, y0, cw, ch = app.reveal("effect.soft_shadows")
    app.click(x0 + ch / 2, y0 + ch / 2)
    wait_for(lambda: "soft_shadows" not in app.ui()["scene"]["effects"], 30, "soft shadows to go off")
    unshadowed_png = app.screenshot("F12")
    unshadowed = fractalview.load_scene(unshadowed_png)
    assert "soft_shadows" not in unshadowed.effects and unshadowed.params == powered.params
    assert image(unshadowed_png).mean() > image(powered_png).mean() + 1, "no shadows should be brighter"

    for png in (first, flown_png, powered_png, unshadowed_png):
        assert_shows_its_scene(png)
    assert len({p.name for p in app.shots_taken()}) == 4

    # undo brings the shadows back
    wait_for(lambda: app.ui()["phase"] == "converged", 60, "the view to converge")
    app.key("ctrl+z")
    wait_for(lambda: "soft_shadows" in app.ui()["scene"]["effects"], 30, "undo to restore soft shadows")

    assert app.close() == 0, app.text_output()


def test_look_orbit_resize_and_reopen_a_screenshot(explorers):
    app = explorers()
    start = fractalview.load_scene(MANDELBULB)
    w, h = app.ui()["window"]
    opened = app.steady_scene()

    # drag on the fractal (away from the panel): fly mode looks around. A short drag: the area beside the
    # docked panel is narrower than the window, so a pixel turns the view more, and O must still find the
    # bulb straight ahead afterwards
    app.drag((w * 0.65, h * 0.5), (w * 0.75, h * 0.5))
    camera = app.steady_scene(opened, "the drag to turn the view")["camera"]
    assert camera["position"] == list(start.camera["position"])  # looking does not move the eye
    turn = np.subtract(camera["target"], camera["position"])
    turn /= np.linalg.norm(turn)
    right = np.cross(forward(start), start.camera["up"])
    assert np.dot(turn, right / np.linalg.norm(right)) > 0.05, "dragging right did not look right"

    # orbit mode: the same drag swings the eye around the target at the same distance
    looked = app.ui()["scene"]
    app.key("b")  # bookmark this view
    marks = app.folder / "bookmarks.toml"
    wait_for(lambda: marks.exists() and "view 1" in marks.read_text(), 30, "the bookmark to be saved")
    app.key("o")
    picked = app.steady_scene(looked, "orbit mode to pick the surface point ahead as its target")
    before = picked["camera"]
    assert before["position"] == camera["position"]
    radius = np.linalg.norm(np.subtract(before["target"], before["position"]))
    assert radius < np.linalg.norm(np.subtract(camera["target"], camera["position"]))  # on the surface, nearer
    app.drag((w * 0.6, h * 0.5), (w * 0.85, h * 0.6))
    after = app.steady_scene(picked, "the drag to orbit")["camera"]
    assert after["target"] == before["target"]
    assert np.linalg.norm(np.subtract(after["target"], after["position"])) == pytest.approx(radius, rel=1e-6)

    # Ctrl+click on a slider types a value
    orbited = app.ui()["scene"]
    x0, y0, sw, sh = app.reveal("params.power")
    app.move_pointer(x0 + sw / 2, y0 + sh / 2)
    app.x.xdotool("keydown", "ctrl")
    app.x.xdotool("click", 1)
    app.x.xdotool("keyup", "ctrl")
    wait_for(lambda: app.ui()["typing"], 30, "the slider to take typed input")
    app.x.xdotool("key", "ctrl+a", "BackSpace")
    app.x.xdotool("type", "--delay", "30", "6.5")
    app.key("Return")
    typed = app.steady_scene(orbited, "the typed power")
    assert typed["params"]["power"] == pytest.approx(6.5) and typed["camera"] == orbited["camera"]

    # 1 goes back to the bookmarked view, R to the view the scene opened with
    app.key("1")
    restored = app.steady_scene(typed, "the bookmark to be restored")
    assert restored["camera"] == looked["camera"]
    app.key("r")
    assert app.steady_scene(restored, "the view to be reset")["camera"] == opened["camera"]

    # resizing the window: the screenshot follows the size of the fractal area beside the panel
    app.x.xdotool("windowsize", app.window, 500, 320)
    wait_for(lambda: app.ui()["window"] == [500, 320], 30, "the window to take its new size")
    shot = app.screenshot()
    _, _, aw, ah = app.ui()["area"]
    assert image(shot).shape == (ah, aw, 3) and aw < 500 and ah < 320
    assert app.close() == 0, app.text_output()

    # `fractalview SHOT.png` reopens exactly that view, and shows the same picture
    again = explorers(shot, size=(500, 320))
    assert fractalview.load_scene(again.screenshot()) == fractalview.load_scene(shot)
    second = again.shots_taken()[0]
    diff = np.abs(image(second).astype(np.int16) - image(shot))
    assert diff.mean() < 0.5 and np.mean(diff > 8) < 0.002
    assert_shows_its_scene(second)
    assert again.close() == 0, again.text_output()


def test_shader_errors_and_bad_scenes_leave_the_view_working(explorers, tmp_path):
    root = copy_of_the_checkout(tmp_path)
    app = explorers(root / "scenes" / "mandelbulb.toml", env={"PYTHONPATH": str(root / "src")})
    shot = app.screenshot()

    # a typo saved into a shader file: the panel names the file and line, the last good program draws on
    lighting = root / "shaders" / "core" / "lighting.glsl"
    good = lighting.read_text()
    lines = good.splitlines()
    broken_line = next(i for i, line in enumerate(lines) if line.strip().startswith("vec3 ") and "(" in line)
    lines.insert(broken_line + 1, "    this is not glsl;")
    lighting.write_text("\n".join(lines) + "\n")
    problem = wait_for(lambda: [p for p in app.ui()["problems"] if "shaders/core/lighting.glsl:" in p], 30,
                       "the compile error to show in the panel")
    assert f"shaders/core/lighting.glsl:{broken_line + 2}" in problem[0], problem
    after = app.screenshot()
    assert np.abs(image(after).astype(np.int16) - image(shot)).mean() < 0.5, "the last good program stopped"

    # saved again, fixed: the problem goes away
    lighting.write_text(good)
    wait_for(lambda: not app.ui()["problems"], 30, "the fixed shader to clear the problem")

    # a scene that does not load (typed into the open field, or dropped): the current one stays, and
    # the panel says why
    broken = tmp_path / "broken.toml"
    broken.write_text('fractal = "mandelbulb"\n[params]\npower = 99\n')
    scene_before = app.ui()["scene"]
    app.click(*centre(app.reveal("header.files")))
    type_into(app, "field.open", str(broken))
    app.click(*centre(app.reveal("button.open")))
    problem = wait_for(lambda: [p for p in app.ui()["problems"] if "power" in p], 20, "the load error")
    assert str(broken) in problem[0] and "above the maximum" in problem[0]
    assert app.ui()["scene"] == scene_before
    not_a_scene = tmp_path / "notes.png"
    not_a_scene.write_bytes(b"\x89PNG\r\n\x1a\n not really")
    app.x.drop_files(app.window, [not_a_scene])
    wait_for(lambda: [p for p in app.ui()["problems"] if "notes.png" in p], 20, "the dropped file's problem")
    assert app.ui()["scene"] == scene_before
    assert app.close() == 0, app.text_output()


def test_save_open_switch_fractal_and_a_large_screenshot(explorers, tmp_path):
    app = explorers()
    opened = app.steady_scene()

    # save the scene under a typed name
    saved = tmp_path / "saved.toml"
    app.click(*centre(app.reveal("header.files")))
    type_into(app, "field.save", str(saved))
    app.click(*centre(app.reveal("button.save")))
    app.wait(saved.exists, 30, "the scene file")
    assert fractalview.load_scene(saved).to_dict() == opened

    # switch fractal from the list: the panel is rebuilt from the new fractal's declarations, and the
    # view is the fractal's own (scenes/menger.toml's)
    app.click(*centre(app.reveal("fractal")))
    app.click(*centre(app.widget("fractal.menger")))
    menger = app.steady_scene(opened, "the fractal to switch")
    assert menger["fractal"] == "menger"
    assert menger["camera"] == fractalview.load_scene(ROOT / "scenes" / "menger.toml").to_dict()["camera"]
    wait_for(lambda: "params.scale" in app.ui()["widgets"] and "params.power" not in app.ui()["widgets"], 30,
             "the panel to show the new fractal's parameters")

    # open the saved scene by dropping it on the window: the switch is unsaved, so it asks first, as
    # quitting does; Cancel keeps the menger, Open opens
    app.x.drop_files(app.window, [saved])
    wait_for(lambda: app.ui()["asking"] == "open" and "confirm.open" in app.ui()["widgets"], 30,
             "the question before the unsaved switch is lost")
    app.click(*centre(app.widget("confirm.cancel")))
    app.wait(lambda: app.ui()["asking"] is None and "confirm.open" not in app.ui()["widgets"], 30, "Cancel")
    assert app.ui()["scene"] == menger
    app.x.drop_files(app.window, [saved])
    app.click(*centre(app.widget("confirm.open")))
    assert app.steady_scene(menger, "the dropped scene to open") == opened

    # a screenshot twice the area's size, rendered in the background as Render to file does
    app.click(*centre(app.reveal("shot.2x")))
    before = set(app.shots_taken())
    app.click(*centre(app.reveal("button.screenshot2")))
    wait_for(lambda: "in the background" in app.ui()["message"], 30, "the screenshot to go to the background")
    big = wait_for(lambda: sorted(set(app.shots_taken()) - before), 240, "the large screenshot")[0]
    _, _, w, h = app.ui()["area"]  # twice the fractal area's size
    assert image(big).shape == (2 * h, 2 * w, 3)
    assert_shows_its_scene(big)
    assert app.close() == 0, app.text_output()


def type_into(app, field: str, text: str) -> None:
    """Click a text field, empty it, type; wait until the panel holds all of it (imgui takes typed
    characters a frame or two apiece, and a frame can be slow)."""
    app.click(*centre(app.reveal(field)))
    wait_for(lambda: app.ui()["typing"], 30, f"{field} to take typed input")
    name = field.split(".", 1)[1]
    app.x.xdotool("key", "ctrl+a", "BackSpace")
    app.wait(lambda: app.ui()["fields"][name] == "", 60, f"{field} to be emptied")
    app.x.xdotool("type", "--delay", "15", text)
    app.wait(lambda: app.ui()["fields"][name] == text, 90, f"{field} to hold the typed text")


def centre(rect):
    x, y, w, h = rect
    return x + w / 2, y + h / 2


def test_objects_are_hidden_copied_and_added_from_the_panel(explorers):
    app = explorers(ROOT / "scenes" / "menger_and_sphere.toml")
    opened = app.steady_scene()

    x0, y0, _, h = app.reveal("object.objects[1].shown")
    app.click(x0 + h / 2, y0 + h / 2)
    hidden = app.steady_scene(opened, "the sphere to be hidden")
    assert hidden["objects"][1].get("hidden") is True and hidden["camera"] == opened["camera"]
    assert_shows_its_scene(app.screenshot())

    app.click(*centre(app.reveal("object.objects[0].copy")))
    copied = app.steady_scene(hidden, "the sponge to be copied")
    assert [o.get("fractal", o.get("shape")) for o in copied["objects"]] == ["menger", "menger", "sphere"]

    app.click(*centre(app.reveal("add.scene")))
    app.click(*centre(app.widget("add.scene.shape.box")))
    added = app.steady_scene(copied, "a box to be added")
    assert added["objects"][-1]["shape"] == "box" and len(added["objects"]) == 4
    assert_shows_its_scene(app.screenshot())

    app.key("ctrl+z")
    assert app.steady_scene(added, "undo to take the box away") == copied
    assert app.close() == 0, app.text_output()


def test_a_light_is_added_made_to_cast_shadows_and_removed_from_the_panel(explorers):
    app = explorers()
    opened = app.steady_scene()
    assert "lights" not in opened
    app.click(*centre(app.reveal("header.lights")))
    app.click(*centre(app.reveal("add.light")))
    app.click(*centre(app.widget("add.light.point")))
    added = app.steady_scene(opened, "a point light to be added")
    assert [light["kind"] for light in added["lights"]] == ["point"]
    assert added["lights"][0]["position"] == opened["camera"]["position"]  # at the eye
    assert added["lights"][0]["shadows"] is False

    x0, y0, _, h = app.reveal("light.lights[0].shadows")
    app.click(x0 + h / 2, y0 + h / 2)
    shadowed = app.steady_scene(added, "the light to cast shadows")
    assert shadowed["lights"][0]["shadows"] is True and shadowed["camera"] == opened["camera"]
    png = app.screenshot()
    assert fractalview.load_scene(png).lights[0].shadows
    assert_shows_its_scene(png)

    app.click(*centre(app.reveal("light.lights[0].remove")))
    removed = app.steady_scene(shadowed, "the light to be removed")
    assert "lights" not in removed
    app.key("ctrl+z")
    assert app.steady_scene(removed, "undo to bring the light back")["lights"] == shadowed["lights"]
    assert app.close() == 0, app.text_output()


def test_timeline_plays_scrubs_screenshots_its_time_and_sets_a_key_undone(explorers):
    morph = ROOT / "scenes" / "anim_power_morph.toml"
    app = explorers(morph)
    animated = fractalview.load_scene(morph)
    opened = app.steady_scene()
    assert app.ui()["time"] == 0.0 and not app.ui()["playing"]

    # play: time runs on by itself (the UI map still shows the animated scene, with its keys)
    app.click(*centre(app.reveal("timeline.play")))
    app.wait(lambda: app.ui()["playing"] and app.ui()["time"] > 0.5, 60, "the timeline to play")
    playing = app.ui()
    assert playing["scene"] == opened and playing["phase"] == "moving"  # drawn as previews while it plays
    app.click(*centre(app.widget("timeline.play")))
    app.wait(lambda: not app.ui()["playing"], 30, "the timeline to pause")
    paused = app.ui()["time"]
    app.frames_pass(3)
    assert app.ui()["time"] == paused

    # scrub: a click on the time slider at 70% of its width jumps there
    x0, y0, sw, sh = app.reveal("timeline.scrub")
    app.click(x0 + sw * 0.7, y0 + sh / 2)
    t = app.wait(lambda: (lambda ui: ui["time"] if abs(ui["time"] - 0.7 * 12.0) < 1.0 else None)(app.ui()),
                 30, "the scrub to move the time")
    app.frames_pass(3)
    assert app.ui()["time"] == t and not app.ui()["playing"]

    # a screenshot carries the scene at that time, not the animated one
    png = app.screenshot()
    assert_shows_its_scene(png)
    shot = fractalview.load_scene(png)
    assert shot.animation is None
    assert shot.params["power"] == pytest.approx(scene_at(animated, t).params["power"])
    assert shot.params["power"] != pytest.approx(animated.params["power"])
    assert shot.camera["position"] == pytest.approx(scene_at(animated, t).camera["position"])

    # set key: a fourth key at the current time; undo takes it away
    app.click(*centre(app.reveal("timeline.set_key")))
    keyed = app.wait(lambda: (lambda s: s if len(s.get("keys", [])) == 4 else None)(app.ui()["scene"]), 30,
                     "a key to be set")
    assert [k["time"] for k in keyed["keys"]] == sorted([0.0, 6.0, 12.0, round(t, 4)])
    app.key("ctrl+z")
    assert app.steady_scene(keyed, "undo to take the key away") == opened
    assert app.close() == 0, app.text_output()


def test_timeline_keys_an_edit_records_a_flight_and_plays_by_keys(explorers):
    morph = ROOT / "scenes" / "anim_power_morph.toml"
    app = explorers(morph)
    opened = app.steady_scene()

    # Right: to the next key (6 s); the power there is keyed (12)
    app.key("Right")
    app.wait(lambda: app.ui()["time"] == 6.0, 30, "Right to go to the next key")
    # drag the power slider: an edit at this time only, shown, not yet in the scene
    x0, y0, sw, sh = app.reveal("params.power")
    app.drag((x0 + sw * 0.9, y0 + sh / 2), (x0 + sw * 0.4, y0 + sh / 2))
    app.wait(lambda: app.ui()["edits"] == ["params.power"], 30, "the power to be edited at 6 s")
    assert app.ui()["scene"] == opened
    assert "timeline.edits" in app.ui()["widgets"]
    # I: keyed
    app.key("i")
    keyed = app.wait(lambda: (lambda s: s if s != opened else None)(app.ui()["scene"]), 30, "I to set a key")
    power_at_6 = next(k for k in keyed["keys"] if k["time"] == 6.0)["params"]["power"]
    assert 2.0 <= power_at_6 < 11.0 and not app.ui()["edits"]
    assert len([name for name in app.ui()["widgets"] if name.startswith("timeline.key.")]) == 3

    # Home, then F: record a flight while W flies forward, F again keeps it as camera keys
    app.key("Home")
    app.wait(lambda: app.ui()["time"] == 0.0, 30, "Home to go to the start")
    w, h = app.ui()["window"]
    app.move_pointer(w * 0.8, h * 0.5)
    app.key("f")
    app.wait(lambda: app.ui()["recording"], 30, "F to start recording")
    app.x.xdotool("keydown", "w")
    try:
        app.wait(lambda: app.ui()["time"] > 1.6, 60, "the recording to run 1.6 s")
    finally:
        app.x.xdotool("keyup", "w")
    app.key("f")
    flown = app.wait(lambda: (lambda ui: ui["scene"] if not ui["recording"] else None)(app.ui()), 30,
                     "F to stop recording")
    camera_keys = [k for k in flown["keys"] if "position" in k.get("camera", {})]
    recorded = [k for k in camera_keys if k["time"] < 6.0]
    assert len(recorded) >= 4, camera_keys  # every 0.5 s over the flight
    start = np.array(recorded[0]["camera"]["position"])
    end = np.array(recorded[-1]["camera"]["position"])
    view = np.subtract(opened["camera"]["target"], opened["camera"]["position"])
    assert np.dot(end - start, view) > 0.0, "the recorded camera did not fly forward"
    assert next(k for k in flown["keys"] if k["time"] == 6.0)["params"]["power"] == power_at_6  # kept
    assert flown["keys"][0]["params"]["power"] == opened["keys"][0]["params"]["power"]

    # K plays and pauses; Ctrl+Z takes the flight back
    app.key("k")
    app.wait(lambda: app.ui()["playing"], 30, "K to play")
    app.key("k")
    app.wait(lambda: not app.ui()["playing"], 30, "K to pause")
    app.key("ctrl+z")
    assert app.steady_scene(flown, "undo to take the flight back") == keyed
    assert app.close() == 0, app.text_output()
