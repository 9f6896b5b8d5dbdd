"""The panel's view of a scene's objects: a section per object, nested for groups, with its
parameters, transform, operator and k, material, deformations and domain operations, and buttons to
hide, duplicate, move and remove it; at the end, a list to add a shape or a fractal. Everything is read
from the declarations; what the user asks for goes back as intents (intents.py): the object edits
(AddObject, HideObject, MoveObject, ...) by the object's path, and SetValue with `where` an object's
table such as ("objects[1].params",).
"""

from __future__ import annotations

from imgui_bundle import imgui

from ..library import catalog
from ..model.scene_objects import MATERIAL, TRANSFORM
from . import intents as do
from .style import DIM
from .widgets import beside, button_width


def draw(panel, state, intents: list) -> None:
    """The "Objects" section (open for a scene of objects; closed, to start one, for a fractal): `panel`
    lends its widgets, its headers and its parameter widgets."""
    scene = state.shown
    flags = int(imgui.TreeNodeFlags_.default_open) if scene.objects else 0
    if not panel._header("Objects", "objects", flags):
        return
    if not scene.objects:
        imgui.text_colored(DIM, f"one fractal ({scene.fractal}); add an object to compose a scene")
    for index, obj in enumerate(scene.objects):
        _object(panel, obj, f"objects[{index}]", index, len(scene.objects), intents)
    _adder(panel, "", intents)


def _object(panel, obj, path: str, index: int, siblings: int, intents: list) -> None:
    label = obj.name or "group"
    opened = imgui.tree_node_ex(f"{path}: {label}{' (hidden)' if obj.hidden else ''}##{path}",
                                int(imgui.TreeNodeFlags_.default_open))
    panel.widgets.record(f"object.{path}")
    if not opened:
        return
    _tools(panel, obj, path, index, siblings, intents)
    if index > 0:
        _operator(panel, obj, path, intents)
    unit = obj.unit()
    if unit is not None:
        if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
            imgui.set_tooltip(unit.help)
        panel._params(unit.params, obj.params, (f"{path}.params",), intents)
    if imgui.tree_node(f"transform##{path}"):
        panel._params(TRANSFORM.params, obj.transform, (f"{path}.transform",), intents)
        imgui.tree_pop()
    _material(panel, obj, path, intents)
    for kind in ("domain", "deform"):
        _modifiers(panel, obj, path, kind, intents)
    if obj.kind == "group":
        for i, member in enumerate(obj.objects):
            _object(panel, member, f"{path}.objects[{i}]", i, len(obj.objects), intents)
        _adder(panel, path, intents)
    imgui.tree_pop()


def _tools(panel, obj, path: str, index: int, siblings: int, intents: list) -> None:
    changed, shown = panel.widgets.checkbox(f"shown##{path}", not obj.hidden, f"object.{path}.shown",
                                            "A hidden object is left out of the compiled program")
    if changed:
        intents.append(do.HideObject(path, not shown))
    for label, intent, enabled, tip in (("up", do.MoveObject(path, -1), index > 0, "Earlier in the CSG order"),
                                        ("down", do.MoveObject(path, 1), index < siblings - 1, "Later in the CSG order"),
                                        ("copy", do.DuplicateObject(path), True, "Duplicate, moved along x"),
                                        ("remove", do.RemoveObject(path), siblings > 1, "")):
        beside(button_width(label))
        imgui.begin_disabled(not enabled)
        if panel.widgets.button(f"{label}##{path}", f"object.{path}.{label}", tip):
            intents.append(intent)
        imgui.end_disabled()


def _operator(panel, obj, path: str, intents: list) -> None:
    operators = catalog.nodes("operator")
    op = panel.widgets.catalogue_combo(f"op##{path}", operators, obj.op)
    if op is not None:
        intents.append(do.SetOperator(path, op))
    panel.widgets.record(f"object.{path}.op")
    if obj.op in operators:
        panel._params(operators[obj.op].params, obj.op_params, (path,), intents)


def _material(panel, obj, path: str, intents: list) -> None:
    changed, own = panel.widgets.checkbox(f"own material##{path}", obj.material is not None,
                                          f"object.{path}.material", "Else the group's, or the scene's colouring")
    if changed:
        intents.append(do.OwnMaterial(path, own))
    if obj.material is not None:
        panel._params(MATERIAL.params, obj.material, (f"{path}.material",), intents)


def _modifiers(panel, obj, path: str, kind: str, intents: list) -> None:
    known = catalog.nodes(kind)
    for j, modifier in enumerate(getattr(obj, kind)):
        imgui.separator_text(f"{kind}: {modifier.type}")
        if panel.widgets.button(f"drop##{path}.{kind}{j}", f"object.{path}.{kind}[{j}].drop"):
            intents.append(do.RemoveModifier(path, kind, j))
        if modifier.type in known:
            panel._params(known[modifier.type].params, modifier.params, (f"{path}.{kind}[{j}]",), intents)
    added = panel.widgets.catalogue_combo(f"add {kind}##{path}", known, "")
    if added is not None:
        intents.append(do.AddModifier(path, kind, added))


def _adder(panel, group: str, intents: list) -> None:
    """A list of every shape and fractal: the one picked joins the scene (or the group) by union."""
    where = group or "scene"
    if imgui.begin_combo(f"add object##{where}", ""):
        for kind, units in (("shape", catalog.nodes("shape")), ("fractal", catalog.fractals())):
            imgui.separator_text(f"{kind}s")
            added = panel.widgets.catalogue_items(units, "", f"##add.{kind}", f"add.{where}.{kind}.")
            if added is not None:
                intents.append(do.AddObject(kind, added, group))
        imgui.end_combo()
    panel.widgets.record(f"add.{where}")
