"""Changing the shape of a scene's tree of objects: add, remove, duplicate, move, hide, add or drop a
deformation or a domain operation. Each edit works on the scene's plain data and validates the result
like a file, so what the explorer's panel (or a script) makes is always a scene that loads again.

An object is named by its path, as in error messages: "objects[2]", "objects[1].objects[0]".
"""

from __future__ import annotations

import copy
from typing import Any

from ..library import catalog
from ..messages import shown_name
from .scene import Scene, SceneError, scene_from_dict
from .scene_objects import DEFAULT_OP
from .sections import object_entry

NEW_OFFSET = 0.5  # a duplicate is moved this far along x, so that it is seen at once


def add_object(scene: Scene, kind: str, name: str, group: str = "") -> Scene:
    """A new object (kind "shape" or "fractal", with its defaults) joined by union at the end of the
    scene's objects, or of a group's. A one-fractal scene becomes a scene of objects, its fractal first."""
    data = _tree_data(scene)
    members = _members(data, group)
    entry: dict[str, Any] = {kind: name}
    if kind not in ("shape", "fractal"):
        raise SceneError(f"<edit>: {shown_name(kind)}: an object is a shape or a fractal")
    members.append(entry)
    return _validated(data)


def remove_object(scene: Scene, path: str) -> Scene:
    data = _tree_data(scene)
    members, index = _place(data, path)
    if len(members) == 1:
        raise SceneError(f"<edit>: {path}: the last object of {'the scene' if path.count('.') == 0 else 'its group'}"
                         " cannot be removed (hide it instead)")
    del members[index]
    return _validated(data)


def duplicate_object(scene: Scene, path: str) -> Scene:
    """A copy right after the original, moved a little along x, joined by union."""
    data = _tree_data(scene)
    members, index = _place(data, path)
    twin = copy.deepcopy(members[index])
    transform = twin.setdefault("transform", {})
    position = list(transform.get("position", (0.0, 0.0, 0.0)))
    transform["position"] = [position[0] + NEW_OFFSET * transform.get("scale", 1.0), *position[1:]]
    _drop_op(twin)
    members.insert(index + 1, twin)
    return _validated(data)


def move_object(scene: Scene, path: str, step: int) -> Scene:
    """Move an object earlier (step -1) or later (+1) among its siblings: the order is the CSG order."""
    data = _tree_data(scene)
    members, index = _place(data, path)
    target = index + step
    if not 0 <= target < len(members):
        return scene
    members[index], members[target] = members[target], members[index]
    return _validated(data)


def set_hidden(scene: Scene, path: str, hidden: bool) -> Scene:
    """A hidden object is kept in the scene but left out of the compiled program."""
    data = _tree_data(scene)
    members, index = _place(data, path)
    if hidden:
        members[index]["hidden"] = True
    else:
        members[index].pop("hidden", None)
    return _validated(data)


def set_operator(scene: Scene, path: str, op: str) -> Scene:
    """Join an object by another operator, with that operator's declared defaults (k)."""
    operators = catalog.nodes("operator")
    if op not in operators:
        raise SceneError(f"<edit>: {path} op: unknown operator {shown_name(op)} (known: {', '.join(operators)})")
    data = _tree_data(scene)
    members, index = _place(data, path)
    entry = members[index]
    _drop_op(entry)
    entry["op"] = op
    entry.update({p.key: p.default for p in operators[op].params})
    return _validated(data)


def add_modifier(scene: Scene, path: str, kind: str, name: str) -> Scene:
    """Append a deformation (kind "deform") or domain operation ("domain"), with its defaults."""
    data = _tree_data(scene)
    members, index = _place(data, path)
    if kind not in ("deform", "domain"):
        raise SceneError(f"<edit>: {shown_name(kind)}: expected deform or domain")
    members[index].setdefault(kind, []).append({"type": name})
    return _validated(data)


def remove_modifier(scene: Scene, path: str, kind: str, index: int) -> Scene:
    data = _tree_data(scene)
    members, at = _place(data, path)
    entries = members[at].get(kind, [])
    if not 0 <= index < len(entries):
        raise SceneError(f"<edit>: {path}.{kind}[{index}]: no such {kind}")
    del entries[index]
    return _validated(data)


def set_material(scene: Scene, path: str, own: bool) -> Scene:
    """Give an object a material of its own (starting from the scene's colouring), or take it away."""
    data = _tree_data(scene)
    members, index = _place(data, path)
    if own:
        colouring = data.get("colouring", {})
        members[index]["material"] = {"base": colouring.get("base"), "accent": colouring.get("accent"),
                                      "specular": data.get("lighting", {}).get("specular"),
                                      "reflectivity": colouring.get("reflectivity")}
        members[index]["material"] = {k: v for k, v in members[index]["material"].items() if v is not None}
    else:
        members[index].pop("material", None)
    return _validated(data)


# --- the plain data -------------------------------------------------------------------------------------

def _tree_data(scene: Scene) -> dict[str, Any]:
    data = scene.to_dict()
    if not scene.objects:  # a one-fractal scene: its fractal becomes the first object
        data["objects"] = [{"fractal": data.pop("fractal"), "params": data.pop("params")}]
    return data


def _members(data: dict[str, Any], group: str) -> list[dict[str, Any]]:
    if not group:
        return data["objects"]
    entry = object_entry(data, group.split("."), group)
    if "objects" not in entry:
        raise SceneError(f"<edit>: {group}: not a group")
    return entry["objects"]


def _place(data: dict[str, Any], path: str) -> tuple[list[dict[str, Any]], int]:
    """The list holding the object at path, and its index there."""
    steps = path.split(".")
    object_entry(data, steps, path)  # a SceneError if there is no such object
    parent = _members(data, ".".join(steps[:-1]))
    return parent, int(steps[-1][len("objects["):-1])


def _drop_op(entry: dict[str, Any]) -> None:
    """Forget how an entry was joined: its op and that operator's parameters."""
    op = entry.pop("op", DEFAULT_OP)
    unit = catalog.nodes("operator").get(op)
    for param in unit.params if unit else ():
        entry.pop(param.key, None)


def _first_joined_by_union(members: list[dict[str, Any]]) -> None:
    """The first of a list has nothing before it: whatever moved there is joined by union."""
    if members:
        _drop_op(members[0])
    for entry in members:
        _first_joined_by_union(entry.get("objects", []))


def _validated(data: dict[str, Any]) -> Scene:
    _first_joined_by_union(data["objects"])
    return scene_from_dict(data, "<edit>")
