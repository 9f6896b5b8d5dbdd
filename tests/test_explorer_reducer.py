"""The explorer's flows without a window: intents applied to the state by the reducer, and the real
panel drawn in headless imgui frames and clicked (panel_frames.py). Each flow here once needed Xvfb."""

from __future__ import annotations

import numpy as np
import pytest

import fractalview
from fractalview.explorer import input as explorer_input
from fractalview.explorer import intents as do
from fractalview.explorer.camera_controller import Movement
from fractalview.explorer.confirm import CANCEL, OPEN, OPEN_ANYWAY, QUIT, SAVE
from fractalview.explorer.input import FrameInput, Press
from conftest import ROOT, scene_of
from panel_frames import Explorer

MENGER = str(ROOT / "scenes" / "menger.toml")


@pytest.fixture
def explorer(tmp_path):
    made = []

    def make(name="mandelbulb", source=None):
        made.append(Explorer(scene_of(name), tmp_path, source))
        return made[-1]

    yield make
    for one in made:
        one.close()


def test_an_edit_is_one_undo_step_and_redo_brings_it_back(explorer):
    app = explorer()
    before = app.state.scene
    app.apply(do.SetValue(("params",), "power", 6.5))
    assert app.state.scene.params["power"] == 6.5 and app.state.unsaved() == ["parameters"]
    app.apply(do.Undo())
    assert app.state.scene == before and app.state.messages.said == "undone"
    app.apply(do.Redo())
    assert app.state.scene.params["power"] == 6.5


def test_a_bad_value_is_said_and_changes_nothing(explorer):
    app = explorer()
    before = app.state.scene
    app.apply(do.SetValue(("params",), "power", 99.0))
    assert app.state.scene == before
    assert "power" in app.state.messages.load_problem and "above the maximum" in app.state.messages.load_problem
    app.apply(do.SetValue(("params",), "power", 7.0))  # the next good edit clears it
    assert app.state.messages.load_problem == ""


def test_opening_over_unsaved_edits_asks_first_and_cancel_keeps_them(explorer):
    app = explorer()
    app.apply(do.SetValue(("params",), "power", 6.5))
    edited = app.state.scene
    app.apply(do.Open(MENGER))
    assert app.state.confirm.pending.kind == OPEN and app.state.scene == edited  # nothing lost yet
    app.apply(do.Answer(CANCEL))
    assert app.state.confirm.pending is None and app.state.scene == edited
    app.apply(do.Open(MENGER), do.Answer(OPEN_ANYWAY))
    assert app.state.scene.fractal == "menger" and app.state.source == MENGER and app.state.unsaved() == []
    app.apply(do.Undo())  # the edits put aside come back
    assert app.state.scene == edited


def test_save_then_open_writes_the_edits_first(explorer, tmp_path):
    app = explorer()
    target = tmp_path / "kept.toml"
    app.apply(do.EditField("save_path", str(target)), do.SetValue(("params",), "power", 6.5), do.Open(MENGER),
              do.Answer(SAVE))
    assert fractalview.load_scene(target).params["power"] == 6.5
    assert app.state.scene.fractal == "menger"


def test_a_broken_file_is_refused_before_asking(explorer, tmp_path):
    app = explorer()
    app.apply(do.SetValue(("params",), "power", 6.5))
    broken = tmp_path / "broken.toml"
    broken.write_text('fractal = "mandelbulb"\n[params]\npower = 99\n')
    app.apply(do.Open(str(broken)))
    assert app.state.confirm.pending is None and str(broken) in app.state.messages.load_problem
    assert app.state.scene.params["power"] == 6.5


def test_quitting_asks_only_with_unsaved_changes(explorer):
    app = explorer()
    app.apply(do.Quit())
    assert app.state.quit
    app = explorer()
    app.apply(do.SetEffect("ao", "ao" not in app.state.scene.effects), do.Quit())
    assert not app.state.quit and app.state.confirm.pending.kind == QUIT
    app.apply(do.Answer("Quit"))
    assert app.state.quit


def test_a_screenshot_is_the_views_own_picture_or_a_render_in_the_background(explorer, tmp_path, monkeypatch):
    from fractalview.explorer import file_render

    started = []

    class Started:  # file_render.FileRender, without starting the process
        def __init__(self, scene, output, order):
            started.append((scene, output, order))
            self.output = output

    monkeypatch.setattr(file_render, "FileRender", Started)
    app = explorer()
    app.apply(do.Screenshot(1))  # the view is not sharp yet: the shot waits for it, the view goes on
    shot = app.state.jobs.screenshot
    assert shot is not None and shot.size == (64, 36) and shot.samples == 4 and "4 samples" in app.state.messages.said
    app.apply(do.Screenshot(1))
    assert "already waiting" in app.state.messages.said
    app.apply(do.ScreenshotRendered(np.full((36, 64, 3), 0.5, np.float32), shot.scene))
    assert app.state.jobs.screenshot is None and app.state.jobs.last_screenshot.endswith(".png")
    app.world.picture = np.full((36, 64, 3), 0.25, np.float32)
    app.apply(do.Screenshot(1))  # sharp already: written at once
    assert app.state.jobs.screenshot is None and len(list((tmp_path / "shots").glob("*.png"))) == 2
    app.apply(do.Screenshot(2))  # larger than the view: rendered in the background, as Render to file does
    scene, output, order = started[-1]
    assert order.size == (128, 72) and order.quality == "" and scene.quality["aa"] == 4
    assert "background" in app.state.messages.said and app.state.jobs.file_render is not None


def test_a_screenshot_too_large_is_refused_in_one_line(explorer):
    app = explorer()
    app.world.area_size = (9000, 20)
    app.apply(do.Screenshot(2))
    assert "screenshot size 18000x40" in app.state.messages.load_problem and app.state.jobs.file_render is None


def test_a_screenshot_whose_view_changes_goes_to_the_background(explorer, monkeypatch):
    from fractalview.explorer import file_render

    started = []
    monkeypatch.setattr(file_render, "FileRender", lambda scene, output, order: started.append(order) or
                        type("Started", (), {"output": output})())
    app = explorer()
    app.apply(do.Screenshot(1), do.ShotOvertaken())
    assert app.state.jobs.screenshot is None and started[0].size == (64, 36)
    assert app.state.messages.said.startswith("the view changed before it was sharp")


def test_the_timeline_from_a_still_scene(explorer):
    app = explorer()
    app.apply(do.Animate())
    assert app.state.scene.animation is not None
    app.apply(do.SetValue(("params",), "power", 7.0), do.SetKey(), do.Seek(2.0),
              do.SetValue(("params",), "power", 6.0), do.SetKey())
    assert app.state.timeline.key_times(app.state.scene) == [0.0, 2.0]
    app.apply(do.StepToKey(-1))
    assert app.state.timeline.time == 0.0 and app.state.shown.params["power"] == 7.0
    app.apply(do.StepToKey(1))
    assert app.state.timeline.time == 2.0 and app.state.shown.params["power"] == 6.0


def test_keys_mouse_and_drops_become_intents(explorer):
    app = explorer()
    frame = FrameInput(Movement(forward=1.0), False, (4.0, 0.0), 1.0,
                       [Press(__import__("glfw").KEY_Z, True, False)], ["/a.toml", "/b.toml"], True)
    asked = explorer_input.intents(frame, app.state, 0.02, 300)
    assert asked == [do.Undo(), do.Open("/a.toml"), do.Move(Movement(forward=1.0), 0.02, False),
                     do.Look(4.0, 0.0, 300), do.SpeedStep(1.0)]
    before = app.state.scene.camera
    app.apply(do.Move(Movement(forward=1.0), 0.1, False))
    assert app.state.scene.camera["position"] != before["position"]


# --- the panel itself, clicked -----------------------------------------------------------------------------


def test_the_panel_undo_button_undoes(explorer):
    app = explorer()
    app.apply(do.SetValue(("params",), "power", 6.5))
    assert do.Undo() in app.click("button.undo")
    assert app.state.scene.params["power"] == scene_of("mandelbulb").params["power"]


def test_a_scene_picked_in_the_browser_asks_before_losing_edits(explorer):
    app = explorer()
    app.click("header.scenes")
    app.apply(do.SetValue(("params",), "power", 6.5))
    assert do.Open(MENGER) in app.click("scene.menger")
    assert app.state.confirm.pending.kind == OPEN
    assert "confirm.open" in app.widgets() and "confirm.cancel" in app.widgets()
    app.click("confirm.open")
    assert app.state.scene.fractal == "menger" and app.state.confirm.pending is None


def test_saving_from_the_files_section(explorer, tmp_path):
    app = explorer()
    target = tmp_path / "typed.toml"
    app.click("header.files")
    app.apply(do.EditField("save_path", str(target)))
    assert do.Save(str(target), False) in app.click("button.save")
    assert target.exists() and app.state.unsaved() == []
    app.apply(do.SetValue(("params",), "power", 6.5))
    app.click("button.save")  # the file is there now: asked before replacing it
    assert app.state.confirm.pending.kind == "overwrite"
    app.click("confirm.overwrite")
    assert fractalview.load_scene(target).params["power"] == 6.5


def test_switching_fractal_from_the_list(explorer):
    app = explorer()
    app.click("fractal")
    assert do.SwitchFractal("menger", False) in app.click("fractal.menger")
    assert app.state.scene.fractal == "menger" and "params.scale" in (app.frame() or app.widgets())


def test_an_object_picked_in_the_view_opens_in_the_panel_even_with_its_section_closed(explorer):
    app = explorer("csg_on_ground")
    app.click("header.objects")  # the user closed the Objects section
    app.frame()
    assert "object.objects[2]" not in app.widgets()
    app.apply(do.SelectObject("objects[2]"))  # what a click on the torus becomes (App._pick, PickAt)
    app.frame()
    assert "object.objects[2].shown" in app.widgets() and "object.objects[3].shown" not in app.widgets()
    app.apply(do.SelectObject(None))  # a click on the sky: nothing selected, nothing folded
    app.frame()
    assert app.state.selected_object is None and "object.objects[2].shown" in app.widgets()


def test_a_selection_goes_when_the_tree_it_was_picked_in_changes(explorer):
    app = explorer("csg_on_ground")
    app.apply(do.SelectObject("objects[1]"))
    app.apply(do.HideObject("objects[1]", True))
    assert app.state.selected_object == "objects[1]"  # hidden: the same object, in the same place
    app.apply(do.RemoveObject("objects[0]"))  # objects[1] is now another object
    assert app.state.selected_object is None
    app.apply(do.SelectObject("objects[0]"), do.Undo())
    assert app.state.selected_object is None
    app.apply(do.SelectObject("objects[0]"), do.Open(MENGER), do.Answer(OPEN_ANYWAY))
    assert app.state.scene.fractal == "menger" and app.state.selected_object is None


def test_each_edit_of_objects_and_lights_takes_its_fields_in_order():
    import inspect

    from fractalview.explorer.reducer import SCENE_EDITS

    for kind, edit in SCENE_EDITS.items():
        declared = [f.name for f in __import__("dataclasses").fields(kind)]
        taken = list(inspect.signature(edit).parameters)[1:]  # after the scene
        assert taken == declared, (kind, declared, taken)  # passed by position: the same names, in order
