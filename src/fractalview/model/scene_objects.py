"""Scenes of objects: the [[objects]] array of a scene file, validated into a tree of values.

    [[objects]]
    shape = "sphere"                 # or fractal = "menger", or objects = [...] (a group)
    params = { radius = 1.2 }
    transform = { position = [0, 0, 1], rotation = [0, 0, 45], scale = 1.0 }
    op = "smooth_union"              # how it joins the objects before it (default union)
    k = 0.3                          # the operator's parameters sit beside op
    deform = [{ type = "twist", rate = 0.5 }]     # applied in order, after the domain operations
    domain = [{ type = "repeat", spacing = [3, 3, 3] }]
    material = { base = [0.8, 0.2, 0.2], reflectivity = 0.5 }   # reflectivity: for the reflections effect
    hidden = false                   # a hidden object is not in the compiled program
    name = "left wall"               # the user's label for it in the panel (any object or group)

Every node's parameters are declared in its GLSL file (shaders/shapes, operators, deform, domain); the
transform and the material are engine tables declared here. A problem names the object by its place in
the tree (objects[2].objects[0]) and the key.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

from ..library import catalog
from ..library.declarations import Param, Unit
from ..messages import shown_name, shown_value
from .tables import ReadOnly, SceneError, no_unknown, table

TRANSFORM = Unit("section", "transform", "<engine>", "Where an object is: moved, rotated, scaled", params=(
    Param("position", "vec3", (0.0, 0.0, 0.0), -1e6, 1e6, help="Where the object's origin goes"),
    Param("rotation", "vec3", (0.0, 0.0, 0.0), -360.0, 360.0, help="Degrees about x, then y, then z",
          unit="degrees"),
    Param("scale", "float", 1.0, 1e-3, 1e3, help="Uniform scale"),
))
MATERIAL = Unit("section", "material", "<engine>", "An object's colours (else the scene's [colouring])", params=(
    Param("base", "vec3", (0.85, 0.55, 0.3), 0.0, 1.0, help="Surface colour"),
    Param("accent", "vec3", (0.2, 0.45, 0.8), 0.0, 1.0, help="Second colour of the palette"),
    Param("specular", "float", 0.4, 0.0, 2.0, help="Specular strength"),
    Param("reflectivity", "float", 0.0, 0.0, 1.0,
          help="How much of a mirror it is, times a Fresnel term, with the reflections effect on (0: none)"),
))
FORMULAS = ("fractal", "shape")  # what a leaf object is made of
OBJECT_KEYS = FORMULAS + ("params", "transform", "op", "deform", "domain", "material", "hidden", "objects", "name")
MAX_LABEL = 64  # characters of an object's name: a label for a line of the panel, not a description
DEFAULT_OP = "union"
MAX_MODIFIERS = 4  # deformations, and domain operations, of one object: core/tree_node.glsl has slots for so many
# OpenGL 3.3 promises 1024 uniform components to a fragment shader; the engine, the sections and the
# effects take up to about 300 of them (vec3s count 4: they are padded).
OBJECT_UNIFORM_COMPONENTS = 700


@dataclass(frozen=True)
class Modifier:
    """One deformation or domain operation: its file's name and its parameters."""

    type: str
    params: Mapping[str, Any]

    def __post_init__(self) -> None:
        object.__setattr__(self, "params", ReadOnly(self.params))

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.type, **_plain(self.params)}


@dataclass(frozen=True)
class SceneObject:
    """A leaf (kind "fractal" or "shape", with the file's name) or a group of objects (kind "group");
    `label` is the user's own name for it (the scene file's `name` key; "": none)."""

    kind: str
    name: str
    params: Mapping[str, Any]
    transform: Mapping[str, Any]
    op: str
    op_params: Mapping[str, Any]
    deform: tuple[Modifier, ...] = ()
    domain: tuple[Modifier, ...] = ()
    material: Mapping[str, Any] | None = None
    hidden: bool = False
    objects: tuple[SceneObject, ...] = ()
    label: str = ""

    def __post_init__(self) -> None:
        for name in ("params", "transform", "op_params"):
            object.__setattr__(self, name, ReadOnly(getattr(self, name)))
        if self.material is not None:
            object.__setattr__(self, "material", ReadOnly(self.material))
        for name in ("deform", "domain", "objects"):
            object.__setattr__(self, name, tuple(getattr(self, name)))

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.label} if self.label else {}
        if self.kind in FORMULAS:
            out[self.kind] = self.name
        if self.kind in FORMULAS:
            out["params"] = _plain(self.params)
        out["transform"] = _plain(self.transform)
        out["op"] = self.op
        out.update(_plain(self.op_params))
        if self.deform:
            out["deform"] = [m.to_dict() for m in self.deform]
        if self.domain:
            out["domain"] = [m.to_dict() for m in self.domain]
        if self.material is not None:
            out["material"] = _plain(self.material)
        if self.hidden:
            out["hidden"] = True
        if self.kind == "group":
            out["objects"] = [o.to_dict() for o in self.objects]
        return out

    def unit(self) -> Unit | None:
        """The declarations of what the object is made of (None for a group)."""
        if self.kind == "fractal":
            return catalog.fractals()[self.name]
        return catalog.nodes("shape")[self.name] if self.kind == "shape" else None


def _plain(values: Mapping[str, Any]) -> dict[str, Any]:
    return {k: list(v) if isinstance(v, tuple) else v for k, v in values.items()}


def objects_from_data(given: Any, source: str, where: str = "objects") -> tuple[SceneObject, ...]:
    """Validate an [[objects]] array (or a group's objects) into SceneObjects."""
    if not isinstance(given, list) or not given:
        raise SceneError(f"{source}: {where}: expected a non-empty array of tables ([[{where.split('[')[0]}]])")
    return tuple(_object(entry, source, f"{where}[{i}]", first=(i == 0)) for i, entry in enumerate(given))


def _object(entry: Any, source: str, where: str, first: bool) -> SceneObject:
    if not isinstance(entry, Mapping):
        raise SceneError(f"{source}: {where}: expected a table, got {shown_value(entry)}")
    op_name = entry.get("op", DEFAULT_OP)
    operators = catalog.nodes("operator")
    if not isinstance(op_name, str) or op_name not in operators:
        raise SceneError(f"{source}: {where} op: unknown operator {shown_name(op_name)} "
                         f"(known: {', '.join(operators) or 'none'})")
    if first and op_name != DEFAULT_OP:
        raise SceneError(f"{source}: {where} op: the first object has nothing before it to {op_name} with")
    op_unit = operators[op_name]
    op_keys = tuple(p.key for p in op_unit.params)
    _no_other_operators_key(entry, OBJECT_KEYS + op_keys, op_name, operators, source, where)
    no_unknown(entry, OBJECT_KEYS + op_keys, source, where)
    missing = [k for k in op_keys if k not in entry]
    if missing:
        raise SceneError(f"{source}: {where} {missing[0]}: {op_name} needs it ({_describe(op_unit.param(missing[0]))})")
    op_params = table({where: {k: entry[k] for k in op_keys}}, where, op_unit.params, source)
    kind, name, params, objects = _what(entry, source, where)
    hidden = entry.get("hidden", False)
    if not isinstance(hidden, bool):
        raise SceneError(f"{source}: {where} hidden: expected true or false, got {shown_value(hidden)}")
    material = table(entry, "material", MATERIAL.params, f"{source}: {where}") if "material" in entry else None
    return SceneObject(
        kind, name, params, table(entry, "transform", TRANSFORM.params, f"{source}: {where}"), op_name, op_params,
        _modifiers(entry.get("deform", []), "deform", source, where),
        _modifiers(entry.get("domain", []), "domain", source, where), material, hidden, objects,
        _label(entry["name"], source, where) if "name" in entry else "")


def _label(given: Any, source: str, where: str) -> str:
    """The `name` key: a label of 1 to MAX_LABEL printable characters (one line of the panel)."""
    if not isinstance(given, str):
        raise SceneError(f"{source}: {where} name: expected a string like \"left wall\", got {shown_value(given)}")
    if not given or len(given) > MAX_LABEL:
        raise SceneError(f"{source}: {where} name: expected 1 to {MAX_LABEL} characters, got {len(given)}")
    if not given.isprintable():
        raise SceneError(f"{source}: {where} name: expected printable characters (no tab, newline or control "
                         f"character), got {shown_value(given)}")
    return given


def _no_other_operators_key(entry: Mapping[str, Any], known: tuple[str, ...], op_name: str,
                            operators: Mapping[str, Unit], source: str, where: str) -> None:
    """A parameter of other operators given to this one (k on a plain union): name those that take it."""
    for key in entry:
        takers = [name for name, unit in operators.items() if key not in known and unit.param(key) is not None]
        if takers:
            nearest = next((name for name in takers if name.endswith(op_name)), takers[0])  # union: smooth_union
            raise SceneError(f"{source}: {where} {shown_name(key)}: {op_name} takes no {key}; it is a parameter of "
                             f"{', '.join(takers)} only (op = \"{nearest}\" to use it)")


def _what(entry: Mapping[str, Any], source: str, where: str) -> tuple[str, str, dict, tuple]:
    """kind, name, params and members: exactly one of fractal, shape or objects."""
    given = [k for k in FORMULAS + ("objects",) if k in entry]
    if len(given) != 1:
        raise SceneError(f"{source}: {where}: give exactly one of fractal = NAME, shape = NAME or objects = [...]"
                         + (f" (it has {' and '.join(given)})" if given else ""))
    kind = given[0]
    if kind == "objects":
        if "params" in entry:
            raise SceneError(f"{source}: {where} params: a group has no parameters of its own")
        return "group", "", {}, objects_from_data(entry["objects"], source, f"{where}.objects")
    known = catalog.fractals() if kind == "fractal" else catalog.nodes("shape")
    name = entry[kind]
    if not isinstance(name, str) or name not in known:
        raise SceneError(f"{source}: {where} {kind}: unknown {kind} {shown_name(name)} "
                         f"(known: {', '.join(known) or 'none'})")
    return kind, name, table(entry, "params", known[name].params, f"{source}: {where}"), ()


def _modifiers(given: Any, kind: str, source: str, where: str) -> tuple[Modifier, ...]:
    known = catalog.nodes(kind)
    if not isinstance(given, list):
        raise SceneError(f"{source}: {where} {kind}: expected an array of tables like {{ type = NAME, ... }}")
    if len(given) > MAX_MODIFIERS:
        raise SceneError(f"{source}: {where} {kind}: {len(given)} of them, at most {MAX_MODIFIERS} an object "
                         "(a group of objects takes its own)")
    out = []
    for i, entry in enumerate(given):
        here = f"{where}.{kind}[{i}]"
        if not isinstance(entry, Mapping):
            raise SceneError(f"{source}: {here}: expected a table like {{ type = NAME, ... }}, got {shown_value(entry)}")
        name = entry.get("type")
        if not isinstance(name, str) or name not in known:
            raise SceneError(f"{source}: {here} type: unknown {kind} {shown_name(name)} (known: {', '.join(known) or 'none'})")
        values = {k: v for k, v in entry.items() if k != "type"}
        out.append(Modifier(name, table({here: values}, here, known[name].params, source)))
    return tuple(out)


def _describe(param: Param) -> str:
    return f"{param.help}, {param.describe_range()}" if param.help else param.describe_range()


def leaves(objects: tuple[SceneObject, ...]) -> list[SceneObject]:
    """Every visible leaf of the tree, depth first."""
    out = []
    for obj in objects:
        if obj.hidden:
            continue
        out.extend(leaves(obj.objects) if obj.kind == "group" else [obj])
    return out


def uniform_components(objects: tuple[SceneObject, ...]) -> int:
    """A conservative count of the uniform components the objects' program declares."""
    def size(params) -> int:
        return sum(4 if p.type == "vec3" else 1 for p in params if p.uniform)
    total = 0
    for obj in objects:
        if obj.hidden:
            continue
        total += 12 + 4 + 1 + 10  # position, rotation matrix, scale, material
        unit = obj.unit()
        total += size(unit.params) if unit else 0
        total += size(catalog.nodes("operator")[obj.op].params)
        for m, kind in [(m, "deform") for m in obj.deform] + [(m, "domain") for m in obj.domain]:
            total += size(catalog.nodes(kind)[m.type].params)
        total += uniform_components(obj.objects)
    return total
