"""Editing the tree of a scene of objects (no GL): each edit gives a valid scene that loads again."""

from __future__ import annotations

import pytest

from fractalview.model import object_edits as edits
from fractalview.model.scene import SceneError, scene_from_dict
from fractalview.model.scene_io import scene_from_toml, scene_to_toml
from conftest import scene_of


def two():
    return scene_from_dict({"objects": [{"shape": "sphere"},
                                        {"shape": "box", "op": "smooth_union", "k": 0.3}]}, "<test>")


def kinds(scene):
    return [(o.kind, o.name, o.op) for o in scene.objects]


def test_a_one_fractal_scene_gains_objects_with_its_fractal_first():
    menger = scene_of("menger")
    scene = edits.add_object(menger, "shape", "sphere")
    assert kinds(scene) == [("fractal", "menger", "union"), ("shape", "sphere", "union")]
    assert scene.objects[0].params == menger.params and scene.camera == menger.camera
    assert scene_from_toml(scene_to_toml(scene), "again") == scene


def test_remove_keeps_the_first_joined_by_union():
    scene = edits.remove_object(two(), "objects[0]")
    assert kinds(scene) == [("shape", "box", "union")] and scene.objects[0].op_params == {}
    with pytest.raises(SceneError, match="cannot be removed"):
        edits.remove_object(scene, "objects[0]")


def test_duplicate_moves_the_copy_and_joins_it_by_union():
    scene = edits.duplicate_object(two(), "objects[1]")
    assert kinds(scene) == [("shape", "sphere", "union"), ("shape", "box", "smooth_union"),
                            ("shape", "box", "union")]
    assert scene.objects[2].transform["position"][0] == pytest.approx(edits.NEW_OFFSET)


def test_move_reorders_and_the_new_first_loses_its_operator():
    scene = edits.move_object(two(), "objects[1]", -1)
    assert kinds(scene) == [("shape", "box", "union"), ("shape", "sphere", "union")]
    assert edits.move_object(scene, "objects[0]", -1) == scene  # already first


def test_hide_and_show():
    hidden = edits.set_hidden(two(), "objects[1]", True)
    assert hidden.objects[1].hidden and not edits.set_hidden(hidden, "objects[1]", False).objects[1].hidden


def test_operators_modifiers_and_materials():
    scene = edits.set_operator(two(), "objects[1]", "subtract")
    assert scene.objects[1].op == "subtract" and scene.objects[1].op_params == {}
    scene = edits.set_operator(scene, "objects[1]", "smooth_intersect")
    assert "k" in scene.objects[1].op_params
    scene = edits.add_modifier(scene, "objects[0]", "deform", "twist")
    scene = edits.add_modifier(scene, "objects[0]", "domain", "mirror")
    assert [m.type for m in scene.objects[0].deform] == ["twist"] and scene.objects[0].domain[0].type == "mirror"
    scene = edits.remove_modifier(scene, "objects[0]", "deform", 0)
    assert scene.objects[0].deform == ()
    coloured = edits.set_material(scene, "objects[1]", True)
    assert coloured.objects[1].material["base"] == tuple(scene.colouring["base"])
    assert edits.set_material(coloured, "objects[1]", False).objects[1].material is None


def test_groups_take_new_members():
    scene = scene_from_dict({"objects": [{"shape": "plane"}, {"objects": [{"shape": "box"}]}]}, "<test>")
    scene = edits.add_object(scene, "shape", "sphere", group="objects[1]")
    assert [o.name for o in scene.objects[1].objects] == ["box", "sphere"]
    with pytest.raises(SceneError, match="not a group"):
        edits.add_object(scene, "shape", "sphere", group="objects[0]")


@pytest.mark.parametrize("call", [
    lambda s: edits.remove_object(s, "objects[7]"),
    lambda s: edits.move_object(s, "objects[x]", 1),
    lambda s: edits.set_operator(s, "objects[1]", "melt"),
    lambda s: edits.add_modifier(s, "objects[0]", "deform", "melt"),
    lambda s: edits.add_object(s, "shape", "blob"),
    lambda s: edits.add_object(s, "light", "sun"),
    lambda s: edits.remove_modifier(s, "objects[0]", "deform", 3),
])
def test_bad_edits_are_one_line(call):
    with pytest.raises(SceneError) as refused:
        call(two())
    assert "\n" not in str(refused.value)
