"""Dotted paths: what a key may drive, and where its value goes in a scene's plain tables.

    params.KEY                     the fractal's parameters
    camera.KEY                     position, target, up, fov
    lighting.KEY  colouring.KEY  quality.KEY
    effects.NAME.KEY               an effect the scene has on
    hybrid.slots[k].params.KEY     a hybrid's further slots (k >= 1; slot 0's are params.KEY)
    objects[i].params.KEY          a scene of objects: an object's shape or fractal parameters, and
    objects[i].transform.KEY         .transform, .material (where it has one), .deform[j], .domain[j],
    objects[i].KEY                   the operator joining it (k); a group's members: objects[i].objects[j]...
    lights[i].KEY                  a light's parameters (position or direction, colour, strength)

Keys drive uniforms only, so playing never recompiles: a path is refused when its value is compiled into
the shader (an @option such as quality.normals), is a renderer setting (quality.aa), or would switch
something on (an effect the scene does not have, a material an object does not have).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from ..library import catalog
from ..library.declarations import Param
from ..messages import shown_name
from ..model.scene_objects import MATERIAL, TRANSFORM
from ..model.sections import CAMERA, OBJECT_TABLES, SHADER_SECTIONS, object_entry, section_params

if TYPE_CHECKING:  # model/scene.py parses [animation] with this package: the Scene is a type here alone
    from ..model.scene import Scene

FORMS = ("params.KEY, camera.KEY, lighting.KEY, colouring.KEY, quality.KEY, effects.NAME.KEY, "
         "hybrid.slots[k].params.KEY, objects[i].params.KEY (.transform, .material, .deform[j], .domain[j], "
         "objects[i].KEY for its operator, objects[i].objects[j]... in a group), lights[i].KEY")
_SLOT = re.compile(r"hybrid\.slots\[(\d{1,3})\]\.params")
_OBJECT = re.compile(r"objects\[(\d{1,4})\]")
_MODIFIER = re.compile(r"(deform|domain)\[(\d{1,4})\]")
_LIGHT = re.compile(r"lights\[(\d{1,3})\]")


class PathProblem(ValueError):
    """Why a path cannot be keyed, without naming the source."""


@dataclass(frozen=True)
class Place:
    path: str
    section: str  # the path without its last part: a table of Scene.to_dict()'s data
    key: str
    param: Param


def resolve(scene: Scene, path: Any) -> Place:
    """The parameter a path names in this scene, or PathProblem."""
    if not isinstance(path, str) or "." not in path:
        raise PathProblem(f"unknown path (known: {FORMS})")
    section, key = path.rsplit(".", 1)
    params, engine = _declared(scene, section, path)
    param = next((p for p in params if p.key == key), None)
    if param is None:
        raise PathProblem(f"unknown key {shown_name(key)} of {section} (known: {', '.join(p.key for p in params)})")
    if not engine and param.uniform is None:
        why = "compiled into the shader (an @option)" if param.define_prefix else "a renderer setting, not a uniform"
        raise PathProblem(f"{path} is {why}; keys drive uniforms only, so that playing never recompiles")
    return Place(path, section, key, param)


def _declared(scene: Scene, section: str, path: str) -> tuple[tuple[Param, ...], bool]:
    """The parameters of a path's table, and whether it is an engine table whose values are all uniforms."""
    if section == "params":
        if scene.fractal is None:
            raise PathProblem("a scene of objects has no params; key objects[i].params.KEY")
        return catalog.fractals()[scene.fractal].params, False
    if section == "camera":
        return CAMERA.params, True
    if section in SHADER_SECTIONS:
        return section_params(section), False
    if section.startswith("effects."):
        name, effects = section[len("effects."):], catalog.effects()
        if name not in effects:
            raise PathProblem(f"unknown effect {shown_name(name)} (known: {', '.join(effects)})")
        if name not in scene.effects:
            raise PathProblem(f"the scene has no {name} on; keys drive uniforms only, so switch it on in [effects]")
        return effects[name].params, False
    slot = _SLOT.fullmatch(section)
    if slot:
        slots = scene.hybrid["slots"] if scene.hybrid else ()
        k = int(slot.group(1))
        if not 1 <= k < len(slots):
            raise PathProblem(f"the scene has no hybrid slot {k} (slot 0's parameters are params.KEY)" if slots
                              else "the scene has no hybrid")
        return catalog.fractals()[slots[k]["formula"]].params, False
    if section.startswith("objects["):
        return _object_declared(scene, section)
    light = _LIGHT.fullmatch(section)
    if light:  # its kind and shadows are compiled in: not its params, so not keyable
        if int(light.group(1)) >= len(scene.lights):
            raise PathProblem(f"the scene has {len(scene.lights)} lights besides the sun")
        return scene.lights[int(light.group(1))].unit().params, False
    raise PathProblem(f"unknown path (known: {FORMS})")


def _object_declared(scene: Scene, section: str) -> tuple[tuple[Param, ...], bool]:
    steps = section.split(".")
    last = steps.pop() if steps[-1] in OBJECT_TABLES or _MODIFIER.fullmatch(steps[-1]) else ""
    members, obj = scene.objects, None
    for step in steps:
        m = _OBJECT.fullmatch(step)
        if not m or int(m.group(1)) >= len(members):
            raise PathProblem("no such object (objects[i], objects[i].objects[j] ...)")
        obj = members[int(m.group(1))]
        members = obj.objects
    modifier = _MODIFIER.fullmatch(last)
    if modifier:
        entries = getattr(obj, modifier.group(1))
        if int(modifier.group(2)) >= len(entries):
            raise PathProblem(f"the object has no {last}")
        return catalog.nodes(modifier.group(1))[entries[int(modifier.group(2))].type].params, False
    if last == "params":
        if obj.unit() is None:
            raise PathProblem("a group has no parameters of its own")
        return obj.unit().params, False
    if last == "material" and obj.material is None:
        raise PathProblem("the object has no material table (give it one to key it)")
    if last:
        return (TRANSFORM if last == "transform" else MATERIAL).params, True
    return catalog.nodes("operator")[obj.op].params, False


def write(data: dict[str, Any], place: Place, value: Any) -> None:
    """Put a value into Scene.to_dict()'s data, at the place a resolved path names."""
    _table(data, place)[place.key] = list(value) if isinstance(value, tuple) else value


def read(data: dict[str, Any], place: Place) -> Any:
    """The value at a resolved path in Scene.to_dict()'s data (its declared default where the table
    leaves it out); write's reverse."""
    return _table(data, place).get(place.key, place.param.default)


def _table(data: dict[str, Any], place: Place) -> dict[str, Any]:
    """The table of Scene.to_dict()'s data that a resolved path's key lives in (made where it is missing)."""
    section = place.section
    if section.startswith("effects."):
        return data["effects"][section[len("effects."):]]
    slot = _SLOT.fullmatch(section)
    if slot:
        return data["hybrid"]["slots"][int(slot.group(1))].setdefault("params", {})
    light = _LIGHT.fullmatch(section)
    if light:
        return data["lights"][int(light.group(1))]
    if section.startswith("objects["):
        steps = section.split(".")
        last = steps.pop() if steps[-1] in OBJECT_TABLES or _MODIFIER.fullmatch(steps[-1]) else ""
        node = object_entry(data, steps, section)
        modifier = _MODIFIER.fullmatch(last)
        if modifier:
            return node[modifier.group(1)][int(modifier.group(2))]
        return node.setdefault(last, {}) if last else node
    return data[section]
