"""A scene of objects as GLSL: every node's files spliced under its own prefix, and the templates that join them.

Each visible node of the tree, numbered depth first, gets a prefix oN. Its files are included renamed:
core/object.glsl as oN (transform and material uniforms), its shape or fractal as oN_f, its operator as
oN_op, its deformations as oN_d0, oN_d1 ... and its domain operations as oN_m0, oN_m1 ... So two objects
made from one file have their own uniforms, and a parameter is the uniform PREFIX_KEY. Then
core/tree_modifier.glsl as each of oN_d0 ... and oN_m0 ... (every slot; an empty one is the identity) and
core/tree_node.glsl as oN: the node's distance, its bound and its join with the siblings before it, and
after every node core/tree_root.glsl: the scene's scene_de, scene_bound, scene_material and step factor.

What is written here is only #include lines and #defines that say what a node is and name the functions
it is joined with (its members', the sibling's before it); every formula is in the GLSL files. The
structure (no parameter values) decides the source: a slider never recompiles, a new node does, once.
"""

from __future__ import annotations

from typing import Any

from ..library import catalog
from ..model.scene_objects import MAX_MODIFIERS, SceneObject

FOLDERS = {"fractal": "fractals", "shape": "shapes"}
SHARED_FILE = "core/scene_tree.glsl"  # what the joins share, once
OBJECT_FILE = "core/object.glsl"      # a node's transform and material, per node
MODIFIER_FILE = "core/tree_modifier.glsl"  # a deformation's or domain operation's slot, per slot of a node
NODE_FILE = "core/tree_node.glsl"     # a node's distance, bound and join, per node
ROOT_FILE = "core/tree_root.glsl"     # the scene, once, last


def structure(objects: tuple[SceneObject, ...]) -> tuple:
    """What the composed source depends on: the visible tree's kinds, names, operators and modifiers."""
    return tuple((o.kind, o.name, o.op, tuple(m.type for m in o.deform), tuple(m.type for m in o.domain),
                  structure(o.objects)) for o in objects if not o.hidden)


def source_lines(tree: tuple) -> list[str]:
    """The root source's lines for a tree (structure()): the shared file, then each node, callees first
    (members before their group, earlier siblings before later ones), then the root."""
    nodes, roots = _layout(tree, _members_of)
    by_prefix = {prefix: (node, members) for prefix, node, members in nodes}
    after = {later: earlier for siblings in [roots] + [members for _, _, members in nodes]
             for earlier, later in zip(siblings, siblings[1:])}
    steps_before = dict(zip([prefix for prefix, _, _ in nodes],
                            ["TREE_OPERATORS_STEP_FACTOR"] + [f"{prefix}_STEPS" for prefix, _, _ in nodes]))
    steepest = max([1.0] + [float(catalog.nodes("operator")[node[2]].attrs.get("lipschitz", "1")) for _, node, _ in nodes])
    lines = [f'#include "{SHARED_FILE}"', f"#define TREE_OPERATORS_STEP_FACTOR {1.0 / steepest!r}"]

    def emit(prefixes: list[str]) -> None:
        for prefix in prefixes:
            node, members = by_prefix[prefix]
            emit(members)
            lines.extend(_node_lines(prefix, node, members, after.get(prefix), steps_before[prefix]))
    emit(roots)
    if roots:
        lines += [f"#define TREE_DISTANCE {roots[-1]}_joined_distance", f"#define TREE_RADIUS {roots[-1]}_joined_radius"]
    last = f"{nodes[-1][0]}_STEPS" if nodes else "TREE_OPERATORS_STEP_FACTOR"
    return lines + [f"#define TREE_STEPS {last}", f'#include "{ROOT_FILE}"']


def _node_lines(prefix: str, node: tuple, members: list[str], earlier: str | None, steps_before: str) -> list[str]:
    """One node's files under its prefix, the #defines core/tree_node.glsl reads, and that file."""
    kind, name, op, deforms, domains, _ = node
    assert len(deforms) <= MAX_MODIFIERS and len(domains) <= MAX_MODIFIERS, "scene_objects refuses more"
    lines = [f'#include "{OBJECT_FILE}" as {prefix}']
    if kind in FOLDERS:
        lines.append(f'#include "{FOLDERS[kind]}/{name}.glsl" as {prefix}_f')
    lines.append(f'#include "operators/{op}.glsl" as {prefix}_op')
    lines += [f'#include "deform/{t}.glsl" as {prefix}_d{j}' for j, t in enumerate(deforms)]
    lines += [f'#include "domain/{t}.glsl" as {prefix}_m{j}' for j, t in enumerate(domains)]
    lines.append(f"#define {prefix}_{kind.upper()}")
    for j, t in enumerate(deforms):
        moves = catalog.nodes("deform")[t].attrs.get("kind", "point")
        lines += [f"#define {prefix}_d{j}_DEFORM", f"#define {prefix}_d{j}_{moves.upper()}"]
    lines += [f"#define {prefix}_m{j}_DOMAIN" for j in range(len(domains))]
    # every slot, used or not (an empty one is the identity), so core/tree_node.glsl applies all in order
    lines += [f'#include "{MODIFIER_FILE}" as {prefix}_{slot}{j}' for slot in "dm" for j in range(MAX_MODIFIERS)]
    if members:
        lines += [f"#define {prefix}_MEMBERS_DISTANCE {members[-1]}_joined_distance",
                  f"#define {prefix}_MEMBERS_RADIUS {members[-1]}_joined_radius"]
    if earlier:
        lines += [f"#define {prefix}_AFTER_DISTANCE {earlier}_joined_distance",
                  f"#define {prefix}_AFTER_RADIUS {earlier}_joined_radius"]
    return lines + [f"#define {prefix}_STEPS_BEFORE {steps_before}", f'#include "{NODE_FILE}" as {prefix}']


def _layout(nodes: tuple, members_of) -> tuple[list[tuple[str, Any, list[str]]], list[str]]:
    """(prefix, node, its members' prefixes) for every node, numbered depth first, and the top level's
    prefixes: the one numbering that the source and the uniforms share."""
    counter = iter(range(1 << 30))
    laid: list[tuple[str, Any, list[str]]] = []

    def walk(items) -> list[str]:
        prefixes = []
        for node in items:
            prefix = f"o{next(counter)}"
            members: list[str] = []
            laid.append((prefix, node, members))
            members += walk(members_of(node))
            prefixes.append(prefix)
        return prefixes
    return laid, walk(nodes)


def _members_of(node: tuple) -> tuple:
    return node[5]


def uniforms(objects: tuple[SceneObject, ...], colouring, lighting) -> dict[str, Any]:
    """Every uniform value of the objects' nodes, under the prefixes source_lines() gives them."""
    import numpy as np  # here, not at the top: `fractalview list` and a Ctrl-C at start need no numpy

    from ..reference.transforms import rotation_xyz

    values: dict[str, Any] = {}
    visible = _visible(objects)
    scene_material = {"base": colouring["base"], "accent": colouring["accent"], "specular": lighting["specular"],
                      "reflectivity": colouring["reflectivity"]}
    inherited = {id(o): scene_material for o in visible}  # a member without a material takes its group's
    for (prefix, obj, _), number in zip(_layout(visible, lambda o: _visible(o.objects))[0], _numbers(objects)):
        material = obj.material or inherited[id(obj)]
        inherited.update({id(member): material for member in obj.objects})
        t = obj.transform
        values[f"{prefix}_position"] = tuple(map(float, t["position"]))
        inverse = rotation_xyz(t["rotation"]).T  # world to object
        values[f"{prefix}_rotation"] = tuple(np.asarray(inverse, np.float32).T.reshape(-1))  # column-major
        values[f"{prefix}_scale"] = float(t["scale"])
        values[f"{prefix}_id"] = float(number)
        values[f"{prefix}_base"], values[f"{prefix}_accent"] = tuple(material["base"]), tuple(material["accent"])
        values[f"{prefix}_specular"] = float(material["specular"])
        values[f"{prefix}_reflectivity"] = float(material["reflectivity"])
        unit = obj.unit()
        if unit is not None:
            _put(values, f"{prefix}_f", unit.params, obj.params)
        _put(values, f"{prefix}_op", catalog.nodes("operator")[obj.op].params, obj.op_params)
        for j, m in enumerate(obj.deform):
            _put(values, f"{prefix}_d{j}", catalog.nodes("deform")[m.type].params, m.params)
        for j, m in enumerate(obj.domain):
            _put(values, f"{prefix}_m{j}", catalog.nodes("domain")[m.type].params, m.params)
    return values


def _numbers(objects: tuple[SceneObject, ...]) -> list[int]:
    """The object_id pass's number of each visible node, in _layout's order: every node of the tree
    numbered depth first, hidden ones and their members counted too, so that hiding an object leaves
    the others' numbers as they were (in a flat scene, objects[i] is i)."""
    numbers: list[int] = []
    counter = iter(range(1 << 30))

    def walk(items: tuple[SceneObject, ...], shown: bool) -> None:
        for o in items:
            number = next(counter)
            if shown and not o.hidden:
                numbers.append(number)
            walk(o.objects, shown and not o.hidden)
    walk(objects, True)
    return numbers


def _visible(objects: tuple[SceneObject, ...]) -> tuple[SceneObject, ...]:
    return tuple(o for o in objects if not o.hidden)


def _put(values: dict[str, Any], prefix: str, params, table) -> None:
    for param in params:
        if param.uniform:
            values[f"{prefix}_{param.key}"] = param.uniform_value(table[param.key])
