"""The Objects section (explorer/objects_panel.py) drawn in headless imgui frames (panel_frames.py): an
object named by what it is and its `name` key, the tree folded so that a scene of many objects is a short
list, the selected object opened and scrolled to once, and angles dragged at a fine, declared speed."""

from __future__ import annotations

import dataclasses

import pytest

import fractalview
import panel_frames
from fractalview.explorer import intents as do
from fractalview.explorer.objects_panel import summary
from fractalview.explorer.widgets import ANGLE_SPEED, is_angle
from fractalview.library import catalog
from fractalview.library.declarations import DeclarationError, parse_unit
from fractalview.model.scene import SceneError, scene_from_dict
from fractalview.model.scene_objects import TRANSFORM
from conftest import scene_of
from panel_frames import Explorer


@pytest.fixture
def explorer(tmp_path):
    made = []

    def make(scene):
        made.append(Explorer(scene if not isinstance(scene, str) else scene_of(scene), tmp_path))
        return made[-1]

    yield make
    for one in made:
        one.close()


def named(name: str, labels: dict[int, str]):
    """A shipped scene with `name` keys given to some of its top-level objects."""
    data = scene_of(name).to_dict()
    for index, label in labels.items():
        data["objects"][index]["name"] = label
    return scene_from_dict(data, "<test>")


def section_height(app) -> float:
    rects = app.widgets()
    return rects["header.effects"][1] - rects["header.objects"][1]


# --- the name key ------------------------------------------------------------------------------------------


def test_a_name_is_kept_through_a_save_and_a_load(tmp_path):
    scene = named("csg_on_ground", {1: "drilled block", 3: 'the "sponge" \\ 2'})
    assert [o.label for o in scene.objects] == ["", "drilled block", "", 'the "sponge" \\ 2']
    assert scene.objects[0].name == "plane" and "name" not in scene.to_dict()["objects"][0]
    saved = fractalview.load_scene(fractalview.save_scene(scene, tmp_path / "named.toml"))
    assert saved == scene and saved.objects[1].label == "drilled block"


@pytest.mark.parametrize("label, problem", [
    (3, 'objects[1] name: expected a string like "left wall", got 3'),
    ("", "objects[1] name: expected 1 to 64 characters, got 0"),
    ("x" * 65, "objects[1] name: expected 1 to 64 characters, got 65"),
    ("two\nlines", "objects[1] name: expected printable characters"),
])
def test_a_bad_name_is_one_clear_line(label, problem):
    with pytest.raises(SceneError) as raised:
        named("menger_and_sphere", {1: label})
    assert problem in str(raised.value) and "\n" not in str(raised.value)


def test_a_group_member_takes_a_name_too():
    data = scene_of("csg_on_ground").to_dict()
    data["objects"][1]["objects"][0]["name"] = "block"
    data["objects"][1]["objects"][1]["name"] = 7
    with pytest.raises(SceneError, match=r"objects\[1\]\.objects\[1\] name: expected a string"):
        scene_from_dict(data, "<test>")


# --- what an object is called ------------------------------------------------------------------------------


def test_an_object_is_named_by_what_it_is_and_its_name():
    scene = named("csg_on_ground", {1: "drilled block"})
    group = scene.objects[1]
    assert [summary(o, i) for i, o in enumerate(scene.objects)] == [
        "plane", 'group "drilled block" (5)', "torus, smooth_union", "menger"]
    assert [summary(o, i) for i, o in enumerate(group.objects)][:3] == ["box", "sphere, intersect", "cylinder, subtract"]
    sponge = named("menger_and_sphere", {0: "sponge"}).objects[0]
    assert summary(sponge, 0) == 'menger "sponge"'
    assert summary(dataclasses.replace(sponge, hidden=True), 0) == 'menger "sponge" (hidden)'


# --- folding -----------------------------------------------------------------------------------------------


def test_a_scene_of_many_objects_starts_folded_and_short(explorer):
    app = explorer("csg_on_ground")
    app.frame()
    rects = app.widgets()
    assert all(f"object.objects[{i}]" in rects for i in range(4))  # each a line
    assert "object.objects[1].objects[0]" not in rects and "object.objects[0].shown" not in rects
    assert section_height(app) < 200  # 2284 px with every object open


def test_a_scene_of_two_objects_starts_open(explorer):
    app = explorer("menger_and_sphere")
    app.frame()
    assert {"object.objects[0].shown", "object.objects[1].copy"} <= set(app.widgets())


# --- the selection -----------------------------------------------------------------------------------------


def test_the_selection_opens_its_way_once_and_the_rest_stays_folded(explorer):
    app = explorer("csg_on_ground")
    app.frame()
    app.apply(do.SelectObject("objects[1].objects[2]"))
    assert app.state.selected_object == "objects[1].objects[2]"
    app.frame()
    rects = app.widgets()
    assert "object.objects[1].objects[2].shown" in rects and "object.objects[1].shown" in rects
    assert "object.objects[1].objects[0].shown" not in rects and "object.objects[3].shown" not in rects
    x, y, _, h = rects["object.objects[1].objects[2]"]
    app.frame()
    from imgui_bundle import imgui  # the user folds it again at its arrow: it stays folded

    io = imgui.get_io()
    io.add_mouse_pos_event(x + h / 2, y + h / 2)
    app.frame()
    io.add_mouse_button_event(0, True)
    app.frame()
    io.add_mouse_button_event(0, False)
    for _ in range(3):
        app.frame()
    assert "object.objects[1].objects[2].shown" not in app.widgets()
    assert app.state.selected_object == "objects[1].objects[2]"


def test_clicking_an_objects_name_selects_and_opens_it(explorer):
    app = explorer("csg_on_ground")
    asked = app.click("object.objects[3]")
    assert do.SelectObject("objects[3]") in asked and app.state.selected_object == "objects[3]"
    app.frame()
    assert "object.objects[3].shown" in app.widgets() and "object.objects[2].shown" not in app.widgets()


def test_the_selection_is_scrolled_to_once(explorer, monkeypatch):
    monkeypatch.setattr(panel_frames, "WINDOW", (900, 420))  # a short window: the panel scrolls
    app = explorer("csg_on_ground")
    app.frame()
    for path in ("objects[0]", "objects[1]", "objects[2]"):  # open, all: the last is far below
        app.apply(do.SelectObject(path))
        app.frame()
    bottom = app.widgets()["panel"][3]
    assert app.widgets()["object.objects[3]"][1] > bottom
    app.apply(do.SelectObject("objects[3]"))
    for _ in range(3):
        app.frame()
    y = app.widgets()["object.objects[3]"][1]
    assert 0 < y < bottom
    from imgui_bundle import imgui  # the user scrolls away: the panel does not pull back to it

    io = imgui.get_io()
    io.add_mouse_pos_event(100, 200)
    app.frame()
    io.add_mouse_wheel_event(0, 10)
    for _ in range(3):
        app.frame()
    assert app.widgets()["object.objects[3]"][1] > y + 100


# --- angles ------------------------------------------------------------------------------------------------


def test_angles_are_declared_so():
    assert is_angle(TRANSFORM.param("rotation")) and not is_angle(TRANSFORM.param("position"))
    fractals = catalog.fractals()
    assert is_angle(fractals["menger"].param("rotation")) and is_angle(fractals["tree"].param("angle"))
    assert not is_angle(fractals["menger"].param("scale"))
    unit = parse_unit('uniform float t_turn; // @param min=0 max=90 default=5 unit=degrees "x"', "fractal", "t", "t")
    assert unit.param("turn").unit == "degrees"
    for line, problem in (('uniform float t_x; // @param default=1 unit=furlongs "x"', "unit=furlongs"),
                          ('uniform int t_x; // @param default=1 unit=degrees "x"', "unit=degrees")):
        with pytest.raises(DeclarationError, match=problem):
            parse_unit(line, "fractal", "t", "t")


def drag(app, widget: str, dx: float, steps: int = 4) -> list:
    """Press near the left of `widget`, move right by dx pixels over `steps` frames, release."""
    from imgui_bundle import imgui

    app.frame()
    x, y, _, h = app.widgets()[widget]
    io, asked = imgui.get_io(), []
    io.add_mouse_pos_event(x + 10, y + h / 2)
    asked += app.frame()
    io.add_mouse_button_event(0, True)
    asked += app.frame()
    for k in range(1, steps + 1):
        io.add_mouse_pos_event(x + 10 + dx * k / steps, y + h / 2)
        asked += app.frame()
    io.add_mouse_button_event(0, False)
    return asked + app.frame()


@pytest.mark.parametrize("table", ["transform", "params"])
def test_an_angle_drags_a_quarter_degree_a_pixel(explorer, table):
    app = explorer("menger_and_sphere")  # the sponge: its transform's rotation, and its own (menger.glsl)
    if table == "transform":
        app.click("object.objects[0].transform")
    before = getattr(app.state.scene.objects[0], table)["rotation"]
    asked = drag(app, f"objects[0].{table}.rotation", 40)
    assert any(isinstance(i, do.SetValue) and i.key == "rotation" for i in asked)
    after = getattr(app.state.scene.objects[0], table)["rotation"]
    assert after[0] == pytest.approx(before[0] + 40 * ANGLE_SPEED, abs=1e-3) and after[1:] == before[1:]
