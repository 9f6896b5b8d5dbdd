"""The explorer's safety nets without a window: the questions asked before quitting or opening with
unsaved changes or saving over a file (explorer/confirm.py), the flight history that backs out of the solid
(explorer/flight_history.py), bookmarks of the whole scene and the older ones of the camera only, and
the distance at the camera beyond a fractal's bounding sphere (explorer/surface.py)."""

from __future__ import annotations

import numpy as np
import pytest

from fractalview.explorer import bookmarks as bookmarks_module
from fractalview.explorer.confirm import (
    CANCEL,
    DISCARD,
    OPEN,
    OPEN_ANYWAY,
    OVERWRITE,
    QUIT,
    REPLACE,
    SAVE,
    Confirmations,
    unsaved_changes,
)
from fractalview.explorer.flight_history import FlightHistory
from fractalview.explorer.surface import bounded, distance_function
from fractalview.model.scene import scene_from_dict
from fractalview.model.scene_io import load_scene
from conftest import ROOT, scene_of


# --- confirmations ----------------------------------------------------------------------------------------

def test_quit_with_nothing_unsaved_goes_at_once():
    confirm = Confirmations()
    assert confirm.quit([]) == ("exit",) and confirm.pending is None


@pytest.mark.parametrize("choice, outcome", [(DISCARD, ("exit",)), (SAVE, ("save_then", ("exit",))), (CANCEL, None)])
def test_quit_with_unsaved_changes_asks(choice, outcome):
    confirm = Confirmations()
    assert confirm.quit(["parameters", "camera"]) is None
    question = confirm.pending
    assert question.kind == QUIT and question.title == "Quit without saving?"
    assert question.choices == (SAVE, DISCARD, CANCEL) and "parameters, camera" in question.text
    assert confirm.answer(choice) == outcome and confirm.pending is None


def test_saving_onto_a_file_asks_before_overwriting():
    confirm = Confirmations()
    assert confirm.save("new.toml", exists=False) == ("write", "new.toml", False, None)
    assert confirm.save("old.toml", exists=True, overwrite=True) == ("write", "old.toml", True, None)  # ticked
    assert confirm.save("old.toml", exists=True) is None
    assert confirm.pending.kind == OVERWRITE and confirm.pending.title == "Overwrite?"
    assert confirm.answer(CANCEL) is None and confirm.pending is None
    confirm.save("old.toml", exists=True)
    assert confirm.answer(REPLACE) == ("write", "old.toml", True, None)


def test_save_on_the_way_out_asks_too_and_quits_once_written():
    confirm = Confirmations()
    confirm.quit(["camera"])
    assert confirm.answer(SAVE) == ("save_then", ("exit",))
    assert confirm.save("old.toml", exists=True, then=("exit",)) is None
    assert confirm.answer(REPLACE) == ("write", "old.toml", True, ("exit",))


@pytest.mark.parametrize("choice, outcome", [(OPEN_ANYWAY, ("open", "b.toml", False, True)),
                                             (SAVE, ("save_then", ("open", "b.toml", False, True))), (CANCEL, None)])
def test_opening_over_unsaved_changes_asks_as_quitting_does(choice, outcome):
    confirm = Confirmations()
    confirm.open("b.toml", ["parameters"])
    question = confirm.pending
    assert question.kind == OPEN and question.choices == (SAVE, OPEN_ANYWAY, CANCEL)
    assert "parameters" in question.text and "b.toml" in question.text
    assert confirm.answer(choice) == outcome and confirm.pending is None


def test_an_answer_with_no_question_or_a_stray_choice_does_nothing():
    confirm = Confirmations()
    assert confirm.answer(DISCARD) is None
    confirm.save("old.toml", exists=True)
    assert confirm.answer(DISCARD) is None  # not a choice of "Overwrite?"


def test_unsaved_changes_name_the_tables_that_differ():
    scene = scene_of("mandelbulb")
    saved = scene.to_dict()
    assert unsaved_changes(saved, saved) == []
    edited = scene.edited("params", "power", 5.0).with_camera(fov=30.0).to_dict()
    assert unsaved_changes(saved, edited) == ["parameters", "camera"]
    assert unsaved_changes(saved, scene.with_effect("fog", True).to_dict()) == ["effects"]


# --- flight history -----------------------------------------------------------------------------------------

def camera_at(x: float) -> dict:
    return {"position": (x, 0.0, 0.0), "target": (x + 1.0, 0.0, 0.0), "up": (0.0, 1.0, 0.0), "fov": 45.0}


def wall(point) -> float:
    """A solid filling x > 5: the distance to its face, negative inside."""
    return 5.0 - float(point[0])


def fly(history: FlightHistory, xs) -> dict:
    for x in xs:
        history.record(camera_at(x), wall((x, 0, 0)), 1e-5)
    return camera_at(xs[-1])


def test_stepping_back_from_inside_returns_to_the_last_position_outside():
    history = FlightHistory()
    inside = fly(history, np.arange(0.0, 5.6, 0.02))  # on through the face to x = 5.58
    back = history.step_back(inside, wall, 1e-5)
    assert back is not None and 0.0 < wall(back["position"]) <= 0.03  # the last frame before the face
    again = history.step_back(back, wall, 1e-5)  # pressed again: further back along the path
    assert again is not None and wall(again["position"]) > wall(back["position"])


def test_the_history_is_spaced_by_the_distance_and_short():
    history = FlightHistory(limit=64)
    fly(history, np.arange(-1000.0, 4.99, 0.01))
    assert len(history) <= 64
    kept = []
    while (camera := history.step_back(camera_at(4.99), wall, 1e-5)) is not None:
        kept.append(camera["position"][0])
    gaps = np.diff(kept[::-1])
    distances = 5.0 - np.array(kept[::-1][:-1])
    assert np.all(gaps > 0) and np.all(gaps >= 0.25 * distances - 0.011)  # each a quarter of the distance on


def test_a_position_now_inside_is_skipped_and_none_when_nothing_is_left():
    history = FlightHistory()
    fly(history, [0.0, 2.0, 4.0])
    moved_wall = lambda p: 3.0 - float(p[0])  # an edit grew the solid over x = 4
    back = history.step_back(camera_at(6.0), moved_wall, 1e-5)
    assert back["position"][0] == 2.0
    assert history.step_back(back, moved_wall, 1e-5)["position"][0] == 0.0
    assert history.step_back(camera_at(0.0), moved_wall, 1e-5) is None


def test_turning_without_moving_keeps_the_newer_view():
    history = FlightHistory()
    history.record(camera_at(0.0), 5.0, 1e-5)
    history.record({**camera_at(0.0), "target": (0.0, 1.0, 0.0)}, 5.0, 1e-5)
    assert len(history) == 1
    assert history.step_back(camera_at(3.0), wall, 1e-5)["target"] == (0.0, 1.0, 0.0)


# --- bookmarks of the whole scene ----------------------------------------------------------------------------

def test_a_bookmark_keeps_the_whole_scene(tmp_path):
    path = tmp_path / "bookmarks.toml"
    scene = scene_of("mandelbulb").edited("params", "power", 5.0).with_effect("fog", True)
    bookmarks_module.Bookmarks(path).add("", "mandelbulb", scene.camera, scene.to_dict())
    mark = bookmarks_module.Bookmarks(path).for_fractal("mandelbulb")[0]
    assert scene_from_dict(mark.scene, "bookmark") == scene and mark.camera == dict(scene.camera)


def test_an_older_bookmark_of_the_camera_only_still_loads_and_keeps_its_form(tmp_path):
    path = tmp_path / "bookmarks.toml"
    path.write_text('[[bookmark]]\nname = "old"\nfractal = "menger"\n'
                    '[bookmark.camera]\nposition = [0.0, 0.0, 4.0]\ntarget = [0.0, 0.0, 0.0]\n'
                    'up = [0.0, 1.0, 0.0]\nfov = 40.0\n')
    marks = bookmarks_module.Bookmarks(path)
    old = marks.for_fractal("menger")[0]
    assert not marks.problem and old.scene is None and old.camera["fov"] == 40.0
    marks.add("new", "menger", old.camera, scene_of("menger").to_dict())  # written back beside a new one
    again = bookmarks_module.Bookmarks(path).for_fractal("menger")
    assert [(b.name, b.scene is None) for b in again] == [("old", True), ("new", False)]


def test_a_bookmark_whose_scene_is_not_a_table_is_refused_in_one_line(tmp_path):
    path = tmp_path / "bookmarks.toml"
    path.write_text('[[bookmark]]\nname = "x"\nfractal = "menger"\nscene = 3\n')
    marks = bookmarks_module.Bookmarks(path)
    assert "bookmark 1: scene: expected a table" in marks.problem and "\n" not in marks.problem


# --- the distance at the camera ---------------------------------------------------------------------------------

def test_beyond_the_bound_the_distance_is_at_most_the_distance_to_it():
    assert bounded(8.35, 8.02, 3.6) == pytest.approx(4.42)
    assert bounded(2.0, 8.02, 3.6) == 2.0  # a smaller DE stands
    assert bounded(float("nan"), 8.02, 3.6) == pytest.approx(4.42)
    assert bounded(0.3, 2.0, 3.6) == 0.3  # inside the bound: the DE
    assert bounded(9.0, 20.0, -1.0) == 9.0  # unbounded


def test_a_march_with_the_bounded_distance_crosses_the_bound_and_finds_the_surface():
    """Steps of r - bound alone close in on the sphere and never cross it: picking the orbit target or the
    focus stopped at the bound (2.18 along the Mandelbulb's centre ray, the surface being at 2.28)."""
    from fractalview.explorer.camera_controller import CameraController
    from fractalview.reference import reference

    scene = load_scene(ROOT / "scenes" / "mandelbulb.toml")
    de = reference("mandelbulb")
    raw = CameraController(lambda p: float(de.de(np.array([p]), scene.params)[0])).pick_target(scene.camera)
    picked = CameraController(distance_function(scene)).pick_target(scene.camera)
    length = lambda camera: float(np.linalg.norm(np.subtract(camera["target"], camera["position"])))
    assert length(picked) == pytest.approx(length(raw), rel=1e-3) and length(raw) < 2.3
    assert bounded(5.0, 3.6 + 1e-9, 3.6) == pytest.approx(3.6e-3)  # next to the sphere: a step into it


def test_the_hybrid_camera_distance_is_a_lower_bound():
    """The issue's case: the camera is past the hybrid's bailout (|p| = 8.02 > 8), where its orbit runs no
    iteration and the log DE read 8.35 with the nearest hit 4.94 away."""
    scene = load_scene(ROOT / "scenes" / "hybrid_mandelbox_mandelbulb.toml")
    position = np.array(scene.camera["position"])
    d = distance_function(scene)(position)
    assert d == pytest.approx(np.linalg.norm(position) - scene.hybrid["bound"]) and d < 4.94
