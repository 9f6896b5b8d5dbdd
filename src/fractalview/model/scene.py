"""The Scene: one validated value holding everything a render needs. The GUI edits only this.

Its schema comes from the shader declarations (fractal parameters, effects, the lighting, colouring and
quality sections) plus two engine tables declared here: the camera, and the renderer's own settings.
Every value is checked on the way in; a problem is one line naming the file and the key.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from typing import Any, Mapping

from ..animation import animation_from_data  # [animation] and [[keys]]: animation/ reads sections.py, never this
from ..library import catalog
from ..messages import shown_name, shown_source, shown_value
from .scene_hybrid import HYBRID, hybrid_from_data
from .scene_lights import Light, lights_from_data
from .scene_objects import OBJECT_UNIFORM_COMPONENTS, SceneObject, leaves, objects_from_data, uniform_components
from .sections import CAMERA, MODIFIER_PATH, OBJECT_TABLES, SHADER_SECTIONS, object_entry, section_params
from .tables import ReadOnly, SceneError, no_unknown as _no_unknown, table as _table

ANIMATION = ("animation", "keys")  # [animation] and [[keys]]: the scene moves (animation/, scene_at)


@dataclass(frozen=True)
class Scene:
    fractal: str | None  # None for a scene of objects
    params: Mapping[str, Any]
    camera: Mapping[str, Any]
    lighting: Mapping[str, Any]
    colouring: Mapping[str, Any]
    effects: Mapping[str, Mapping[str, Any]]
    quality: Mapping[str, Any]
    image: Mapping[str, Any]  # exposure, tone mapping, gamma: core/image.glsl
    hybrid: Mapping[str, Any] | None = None  # the section's knobs, and slots: slot 0 (the fractal's) range,
    #                                          then each further slot's formula, params and range
    objects: tuple[SceneObject, ...] = ()  # a scene of objects ([[objects]]) instead of one fractal
    animation: Any = None  # an animation.Animation ([animation], [[keys]]); animation.scene_at(scene, t) plays it
    lights: tuple[Light, ...] = ()  # lights besides the sun ([[lights]]: scene_lights.py)

    def __post_init__(self) -> None:
        """Every table stored read-only, however the Scene was built: a Scene is a value (undo, caches and
        the renderer rely on that), and a changed table would bypass validation."""
        def freeze(name: str, value: Any) -> None:
            object.__setattr__(self, name, value)
        for name in ("params", "camera", "lighting", "colouring", "quality", "image"):
            freeze(name, ReadOnly(getattr(self, name)))
        freeze("effects", ReadOnly({name: ReadOnly(values) for name, values in self.effects.items()}))
        if self.hybrid is not None:
            slots = tuple(ReadOnly({**slot, **({"params": ReadOnly(slot["params"])} if "params" in slot else {})})
                          for slot in self.hybrid["slots"])
            freeze("hybrid", ReadOnly({**self.hybrid, "slots": slots}))
        freeze("objects", tuple(self.objects))
        freeze("lights", tuple(self.lights))

    @property
    def label(self) -> str:
        """What the scene shows, in a word: its fractal, or "objects" (window titles, file names)."""
        return self.fractal or "objects"

    @property
    def described(self) -> str:
        """What the scene shows, for a person: a hybrid names its chain of formulas, slot by slot."""
        if self.hybrid is None:
            return self.label
        chain = [self.fractal] + [slot["formula"] for slot in self.hybrid["slots"][1:]]
        return "hybrid " + " + ".join(chain)

    def to_dict(self) -> dict[str, Any]:
        """Plain data (lists, not tuples) for TOML; scene_from_dict(to_dict()) == self."""
        def plain(table: Mapping[str, Any]) -> dict[str, Any]:
            return {k: list(v) if isinstance(v, tuple) else v for k, v in table.items()}
        what = {"objects": [o.to_dict() for o in self.objects]} if self.objects else \
            {"fractal": self.fractal, "params": plain(self.params)}
        return {
            **what,
            "camera": plain(self.camera),
            "lighting": plain(self.lighting),
            "colouring": plain(self.colouring),
            "effects": {name: plain(values) for name, values in self.effects.items()},
            "quality": plain(self.quality),
            "image": plain(self.image),
            **({"lights": [light.to_dict() for light in self.lights]} if self.lights else {}),
            **({HYBRID: {**plain(self.hybrid), "slots": [
                {**plain(slot), **({"params": plain(slot["params"])} if "params" in slot else {})}
                for slot in self.hybrid["slots"]]}} if self.hybrid else {}),
            **(self.animation.to_dict() if self.animation else {}),
        }

    def edited(self, section: str, key: str, value: Any) -> Scene:
        """A copy with one value changed, validated like a file would be. `section` is a table of the file
        (params, camera, lighting, colouring, image, quality, animation, hybrid), a hybrid's slot hybrid.slots[k]
        (its formula, from, to, repeat) or hybrid.slots[k].params, a light lights[i] (its kind's parameters
        and shadows; light_edits changes its kind), or effects (key: an effect, value: its table)."""
        data = self.to_dict()
        table = _edited_table(data, section, key)
        table[key] = value
        if key == "formula" and _SLOT_PATH.fullmatch(section):
            table.pop("params", None)  # another formula in the slot: its defaults, as with_fractal
        return scene_from_dict(data, "<edit>")

    def with_effect(self, name: str, on: bool) -> Scene:
        """A copy with an effect switched on (with its defaults) or off."""
        known = catalog.effects()
        if not isinstance(name, str) or name not in known:
            raise SceneError(f"<edit>: [effects] {shown_name(name)}: unknown effect (known: {', '.join(known)})")
        if on not in (True, False):  # so 1, 0 and numpy's bools pass; a string such as "off" does not
            raise SceneError(f"<edit>: [effects] {name}: expected true or false to switch it, got {shown_value(on)}")
        data = self.to_dict()
        if on:
            data["effects"].setdefault(name, {})
        else:
            data["effects"].pop(name, None)
        return scene_from_dict(data, "<edit>")

    def with_fractal(self, name: str) -> Scene:
        """Switch fractal, taking the new one's default parameters."""
        data = self.to_dict()
        data["fractal"], data["params"] = name, {}
        data.pop(HYBRID, None)
        data.pop("objects", None)  # a scene of objects becomes that one fractal
        return scene_from_dict(data, "<edit>")

    def with_camera(self, **values: Any) -> Scene:
        """A copy with camera values changed, checked like a file's [camera] table."""
        _no_unknown(values, tuple(p.key for p in CAMERA.params), "<edit>", "camera")
        camera = checked_camera({**self.camera, **values}, "<edit>")
        if self.animation:  # its camera keys' views may hang on this camera: validated again
            return scene_from_dict({**self.to_dict(), "camera": camera}, "<edit>")
        return replace(self, camera=camera)


def checked_camera(values: Any, source: str) -> dict[str, Any]:
    """A camera table (a scene's, a bookmark's) checked key by key and as a whole; omitted keys take
    their defaults."""
    camera = _table({"camera": values}, "camera", CAMERA.params, source)
    _check_camera(camera, source)
    return camera


EDITABLE = ("params", "camera") + SHADER_SECTIONS + ("effects", "animation", HYBRID, f"{HYBRID}.slots[k]",
                                                      f"{HYBRID}.slots[k].params")
_SLOT_PATH = re.compile(rf"{HYBRID}\.slots\[(\d+)\](\.params)?")


def _edited_table(data: dict[str, Any], section: Any, key: Any) -> dict[str, Any]:
    """The plain table of to_dict() that Scene.edited writes `key` into; a SceneError for a misuse, where
    indexing would raise KeyError or TypeError."""
    if isinstance(section, str) and _LIGHT_PATH.fullmatch(section):
        return _light_table(data, section)
    if isinstance(section, str) and section.startswith("objects["):
        if not isinstance(key, str):
            raise SceneError(f"<edit>: [{shown_name(section)}] {shown_name(key)}: expected a key (a string)")
        return _object_table(data, section)
    if section == "fractal":
        raise SceneError("<edit>: fractal: not a table; Scene.with_fractal changes the fractal")
    slot = _SLOT_PATH.fullmatch(section) if isinstance(section, str) else None
    if not slot and (not isinstance(section, str) or section not in EDITABLE or "[k]" in section):
        raise SceneError(f"<edit>: {shown_name(section)}: unknown section (known: {', '.join(EDITABLE)})")
    if not isinstance(key, str):
        raise SceneError(f"<edit>: [{section}] {shown_name(key)}: expected a key (a string)")
    if section.startswith(HYBRID) and HYBRID not in data:
        raise SceneError(f"<edit>: [{section}]: this scene has no hybrid (a file adds one with a [hybrid] table)")
    if section == "animation" and section not in data:
        raise SceneError("<edit>: [animation]: this scene does not move (a file adds an [animation] table)")
    if not slot:
        return data[section]
    slots, k = data[HYBRID]["slots"], int(slot.group(1))
    if k >= len(slots):
        raise SceneError(f"<edit>: [{section}]: the hybrid has {len(slots)} slots (0 to {len(slots) - 1})")
    if slot.group(2) and k == 0:
        raise SceneError(f"<edit>: [{section}]: slot 0's parameters are the fractal's: section params")
    return slots[k].setdefault("params", {}) if slot.group(2) else slots[k]


_LIGHT_PATH = re.compile(r"lights\[(\d+)\]")


def _light_table(data: dict[str, Any], section: str) -> dict[str, Any]:
    """lights[i]: the light's table (its kind, shadows and its kind's parameters)."""
    lights, k = data.get("lights", []), int(_LIGHT_PATH.fullmatch(section).group(1))
    if k >= len(lights):
        raise SceneError(f"<edit>: {section}: the scene has {len(lights)} lights besides the sun")
    return lights[k]


def _object_table(data: dict[str, Any], section: str) -> dict[str, Any]:
    """objects[i], objects[i].objects[j] ...: an object's own keys (op, k, hidden); with .params,
    .transform, .material, .deform[j] or .domain[j] after it, that table of the object."""
    steps = section.split(".")
    last = steps.pop() if steps[-1] in OBJECT_TABLES or MODIFIER_PATH.fullmatch(steps[-1]) else ""
    node = object_entry(data, steps, section)
    modifier = MODIFIER_PATH.fullmatch(last)
    if modifier:
        entries = node.get(modifier.group(1), [])
        if int(modifier.group(2)) >= len(entries):
            raise SceneError(f"<edit>: {shown_name(section)}: the object has no {last}")
        return entries[int(modifier.group(2))]
    return node.setdefault(last, {}) if last else node


def scene_from_dict(data: Mapping[str, Any], source: str) -> Scene:
    """Validate plain data (as read from TOML) into a Scene; omitted values take their declared defaults."""
    source = shown_source(source)
    if not isinstance(data, Mapping):
        raise SceneError(f"{source}: expected a table (fractal = ..., [params], ...), got {shown_value(data)}")
    _no_unknown(data, ("fractal", "params", "camera", "effects", HYBRID, "objects", "lights") + SHADER_SECTIONS + ANIMATION, source, "")
    scene = _scene_of_objects(data, source) if "objects" in data else _scene_of_fractal(data, source)
    if "lights" in data:
        scene = replace(scene, lights=lights_from_data(data["lights"], source))
    if any(key in data for key in ANIMATION):
        scene = replace(scene, animation=animation_from_data(data, scene, source))
    return scene


def _scene_of_fractal(data: Mapping[str, Any], source: str) -> Scene:
    name = data.get("fractal")
    fractals = catalog.fractals()
    if not isinstance(name, str):
        raise SceneError(f"{source}: fractal: expected the name of a fractal ({', '.join(fractals)})")
    if name not in fractals:
        raise SceneError(f"{source}: fractal: unknown fractal {shown_name(name)} (known: {', '.join(fractals)})")
    tables = {"params": _table(data, "params", fractals[name].params, source)}
    for section in ("camera",) + SHADER_SECTIONS:
        tables[section] = _table(data, section, section_params(section), source)
    _check_camera(tables["camera"], source)
    precisions = fractals[name].attrs.get("precision", "float").split(",")
    if tables["quality"]["precision"] not in precisions:
        able = [f for f, unit in fractals.items() if "double" in unit.attrs.get("precision", "")]
        raise SceneError(f"{source}: [quality] precision: {name} has no double-precision DE "
                         f"(fractals that have one: {', '.join(able) or 'none'})")
    hybrid = hybrid_from_data(data[HYBRID], name, tables["quality"], source) if HYBRID in data else None
    return Scene(fractal=name, effects=_effects(data.get("effects", {}), source), hybrid=hybrid, **tables)


def _scene_of_objects(data: Mapping[str, Any], source: str) -> Scene:
    """A scene whose [[objects]] take the place of fractal and [params]."""
    for key in ("fractal", "params", HYBRID):
        if key in data:
            raise SceneError(f"{source}: {key}: a scene has either fractal = NAME or [[objects]], not both "
                             "(a fractal can be one of the objects)")
    objects = objects_from_data(data["objects"], source)
    tables = {section: _table(data, section, section_params(section), source) for section in ("camera",) + SHADER_SECTIONS}
    _check_camera(tables["camera"], source)
    if tables["quality"]["precision"] != "float":
        raise SceneError(f"{source}: [quality] precision: scenes of objects run in float only")
    used = uniform_components(objects)
    if used > OBJECT_UNIFORM_COMPONENTS:
        raise SceneError(f"{source}: objects: {len(leaves(objects))} objects need about {used} uniform components, "
                         f"more than the {OBJECT_UNIFORM_COMPONENTS} a program can give them (OpenGL 3.3); use "
                         "fewer objects, or a domain repetition of one")
    return Scene(fractal=None, params={}, effects=_effects(data.get("effects", {}), source), objects=objects,
                 **tables)


def _effects(given: Any, source: str) -> dict[str, dict[str, Any]]:
    if not isinstance(given, Mapping):
        raise SceneError(f"{source}: [effects]: expected a table of effects")
    known = catalog.effects()
    out = {}
    for name, values in given.items():
        if name not in known:
            raise SceneError(f"{source}: [effects] {shown_name(name)}: unknown effect (known: {', '.join(known)})")
        if values is True:
            values = {}
        if values is False:
            continue
        if not isinstance(values, Mapping):
            raise SceneError(f"{source}: [effects] {name}: expected a table of its parameters, or true")
        out[name] = _table({name: values}, name, known[name].params, source)
    for name in out:
        clash = [other for other in known[name].attrs.get("excludes", "").split(",") if other in out]
        if clash:
            raise SceneError(f"{source}: [effects] {name}: cannot be combined with {clash[0]}; choose one")
    return out


def _check_camera(camera: Mapping[str, Any], source: str) -> None:
    from .camera_frame import FrameError, check_view

    try:
        check_view(camera["position"], camera["target"], camera["up"])
    except FrameError as exc:
        raise SceneError(f"{source}: [camera] {exc.key}: {exc}") from None
