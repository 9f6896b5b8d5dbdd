"""The panel's view of a scene's objects: a section per object, nested for groups, with its
parameters, transform, operator and k, material, deformations and domain operations, and buttons to
hide, duplicate, move and remove it; at the end, a list to add a shape or a fractal. Everything is read
from the declarations; what the user asks for goes back as intents (intents.py): the object edits
(AddObject, HideObject, MoveObject, ...) by the object's path, and SetValue with `where` an object's
table such as ("objects[1].params",).

An object is named by what it is and the user's name for it (`box "left wall"`, `group "tower" (3)`);
its path is only its widgets' id. Objects start folded, each a line, unless the scene has no more than
OPEN_UP_TO of them, so a scene of many objects is a short list to pick from. The selected object
(state.selected_object: picked in the view, or clicked here) is highlighted, and opened and scrolled to
once, when it becomes the selection.
"""

from __future__ import annotations

from imgui_bundle import imgui

from ..library import catalog
from ..model.scene_objects import DEFAULT_OP, FORMULAS, MATERIAL, TRANSFORM
from . import intents as do
from .style import DIM
from .widgets import beside, button_width

# A scene of at most this many objects (groups and their members counted) starts unfolded: one fractal
# and one shape, the usual first composition (scenes/menger_and_sphere.toml), fit the panel open, about
# 640 px; a third object (a fractal's parameters alone take 400 px) pushes the rest off the screen.
OPEN_UP_TO = 2


def summary(obj, index: int) -> str:
    """The one line naming an object: what it is, the user's name, a group's count, how it joins the
    objects before it where that is not a union, and whether it is hidden."""
    words = [obj.name if obj.kind in FORMULAS else "group"]
    if obj.label:
        words.append(f'"{obj.label}"')
    if obj.kind == "group":
        words.append(f"({len(obj.objects)})")
    line = " ".join(words)
    if index > 0 and obj.op != DEFAULT_OP:
        line += f", {obj.op}"
    return line + (" (hidden)" if obj.hidden else "")


def nodes(objects) -> int:
    return sum(1 + nodes(o.objects) for o in objects)


def draw(panel, state, intents: list) -> None:
    """The "Objects" section (open for a scene of objects; closed, to start one, for a fractal): `panel`
    lends its widgets, its headers and its parameter widgets."""
    scene = state.shown
    reveal = _newly_selected(state.selected_object)  # the path to open and scroll to this frame, once
    if reveal and scene.objects:
        imgui.set_next_item_open(True)
    flags = int(imgui.TreeNodeFlags_.default_open) if scene.objects else 0
    if not panel._header("Objects", "objects", flags):
        return
    if not scene.objects:
        imgui.text_colored(DIM, f"one fractal ({scene.fractal}); add an object to compose a scene")
    view = _View(state.selected_object, reveal, nodes(scene.objects) <= OPEN_UP_TO)
    for index, obj in enumerate(scene.objects):
        _object(panel, obj, f"objects[{index}]", index, len(scene.objects), view, intents)
    _adder(panel, "", intents)


class _View:
    """How this frame draws the objects: the selection, the path newly selected (None: none), and whether
    the nodes start unfolded."""

    def __init__(self, selected: str | None, reveal: str | None, unfolded: bool):
        self.selected, self.reveal, self.unfolded = selected, reveal, unfolded

    def opens(self, path: str) -> bool:
        """The node on the way to the new selection, or the selection itself."""
        return self.reveal is not None and (self.reveal == path or self.reveal.startswith(path + "."))


def _newly_selected(selected: str | None) -> str | None:
    """The selection where this panel has not shown it yet, else None. Remembered in the panel window's
    imgui storage, where imgui keeps its nodes' open state, so it lives as long as the panel does."""
    storage, key = imgui.get_state_storage(), imgui.get_id("objects.shown selection")
    mark = imgui.get_id(f"objects.selected {selected}") if selected else 0
    if storage.get_int(key, 0) == mark:
        return None
    storage.set_int(key, mark)
    return selected


def _scroll_into_view() -> None:
    """Scroll the panel to the last item where it is out of sight (a node clicked here is in sight)."""
    top = imgui.get_window_pos().y
    if imgui.get_item_rect_min().y < top or imgui.get_item_rect_max().y > top + imgui.get_window_size().y:
        imgui.set_scroll_here_y(0.2)


def _object(panel, obj, path: str, index: int, siblings: int, view: _View, intents: list) -> None:
    flags = imgui.TreeNodeFlags_.open_on_arrow | imgui.TreeNodeFlags_.open_on_double_click | \
        imgui.TreeNodeFlags_.span_avail_width
    if view.unfolded:
        flags |= imgui.TreeNodeFlags_.default_open
    if path == view.selected:
        flags |= imgui.TreeNodeFlags_.selected
    if view.opens(path):
        imgui.set_next_item_open(True)
    text = summary(obj, index).replace("##", "# #")  # "##" would end the text shown
    opened = imgui.tree_node_ex(f"{text}###{path}", int(flags))  # the id is the path alone: renaming keeps it
    panel.widgets.record(f"object.{path}")
    if imgui.is_item_clicked() and not imgui.is_item_toggled_open():
        intents.append(do.SelectObject(path))  # the label selects; the arrow folds
    if view.reveal == path:
        _scroll_into_view()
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
    transform = imgui.tree_node(f"transform##{path}")
    panel.widgets.record(f"object.{path}.transform")
    if transform:
        panel._params(TRANSFORM.params, obj.transform, (f"{path}.transform",), intents)
        imgui.tree_pop()
    _material(panel, obj, path, intents)
    for kind in ("domain", "deform"):
        _modifiers(panel, obj, path, kind, intents)
    if obj.kind == "group":
        for i, member in enumerate(obj.objects):
            _object(panel, member, f"{path}.objects[{i}]", i, len(obj.objects), view, intents)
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
