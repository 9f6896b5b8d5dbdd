"""A scene of objects as GLSL: every node's file spliced under its own prefix, and the calls that join them.

Each visible node of the tree, numbered depth first, gets a prefix oN. Its files are included renamed:
core/object.glsl as oN (transform and material uniforms), its shape or fractal as oNf, its operator as
oNop, its deformations as oNd0, oNd1 ... and its domain operations as oNm0, oNm1 ... So two objects
made from one file have their own uniforms, and a parameter is the uniform PREFIX_KEY.

What is written here is only the order of calls; every formula is in the node files. The structure (no
parameter values) decides the source: a slider never recompiles, a new node does, once.
"""

from __future__ import annotations

from typing import Any

from ..library import catalog
from ..model.scene_objects import SceneObject

FOLDERS = {"fractal": "fractals", "shape": "shapes"}


def structure(objects: tuple[SceneObject, ...]) -> tuple:
    """What the composed source depends on: the visible tree's kinds, names, operators and modifiers."""
    return tuple((o.kind, o.name, o.op, tuple(m.type for m in o.deform), tuple(m.type for m in o.domain),
                  structure(o.objects)) for o in objects if not o.hidden)


def includes(tree: tuple) -> list[str]:
    """The #include lines of every node's files, each under its prefix."""
    lines = []
    for prefix, (kind, name, op, deforms, domains, _), _ in _layout(tree, _members_of)[0]:
        lines.append(f'#include "core/object.glsl" as {prefix}')
        if kind in FOLDERS:
            lines.append(f'#include "{FOLDERS[kind]}/{name}.glsl" as {prefix}f')
        lines.append(f'#include "operators/{op}.glsl" as {prefix}op')
        lines += [f'#include "deform/{t}.glsl" as {prefix}d{j}' for j, t in enumerate(deforms)]
        lines += [f'#include "domain/{t}.glsl" as {prefix}m{j}' for j, t in enumerate(domains)]
    return lines


def glue(tree: tuple) -> str:
    """scene_de, scene_bound and scene_material for the tree, after its files are included."""
    nodes, roots = _layout(tree, _members_of)
    out = [_node_functions(prefix, node, members) for prefix, node, members in reversed(nodes)]  # callees first
    out.append(_combination("root_distance", roots))
    steepest = max([1.0] + [float(catalog.nodes("operator")[node[2]].attrs.get("lipschitz", "1")) for _, node, _ in nodes])
    # the fractals' declared step factors, and the operators' declared Lipschitz factors
    factors = " * ".join([f"{1.0 / steepest!r}"] + [f"{prefix}f_step_factor" for prefix, node, _ in nodes
                                                        if node[0] == "fractal"])
    out.append(f"""\
real scene_de(vec3r point, inout Orbit orbit) {{
    Material unused;
    return real(root_distance(vec3(point), orbit, unused));
}}
float scene_bound() {{ return {_bound_of(roots)}; }}
#define SCENE_MATERIALS
Material scene_material(vec3 p) {{
    Orbit orbit = orbit_start();
    Material material;
    root_distance(p, orbit, material);
    return material;
}}
#define SCENE_STEP_FACTOR ({factors})""")
    return "\n".join(out)


def _layout(nodes: tuple, members_of) -> tuple[list[tuple[str, Any, list[str]]], list[str]]:
    """(prefix, node, its members' prefixes) for every node, numbered depth first, and the top level's
    prefixes: the one numbering that the includes, the glue and the uniforms share."""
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


def _node_functions(prefix: str, node: tuple, members: list[str]) -> str:
    """oN_distance(p, orbit, material): the node's distance in its parent's space, and oN_radius()."""
    kind, name, _, deforms, domains, _ = node
    kinds = [catalog.nodes("deform")[t].attrs.get("kind", "point") for t in deforms]
    moves = [f"    q = {prefix}m{j}_domain(q);" for j in range(len(domains))]
    moves += [f"    q = {prefix}d{j}_deform(q);" for j, k in enumerate(kinds) if k == "point"]
    changes = [f"    d = {prefix}d{j}_displace(q, d);" for j, k in enumerate(kinds) if k == "distance"]
    steepness = " * ".join([f"{prefix}d{j}_lipschitz(reach)" for j in range(len(deforms))]) or "1.0"
    if kind == "group":
        body = [_combination(prefix + "_members", members)]
        radius = _bound_of(members)
        evaluate = f"    float d = {prefix}_members(q, orbit, material);"
    else:
        body = []
        radius = f"{prefix}f_bound()"
        call = f"float({prefix}f_de(vec3r(q), orbit))" if kind == "fractal" else f"{prefix}f_de(q)"
        evaluate = f"    material = {prefix}_material();\n    g_object_id = {prefix}_id;\n    float d = {call};"
    # the object's own bound, through each deformation, then through each domain operation (outermost last)
    bound = radius
    for j in range(len(deforms)):
        bound = f"{prefix}d{j}_bound({bound})"
    for j in reversed(range(len(domains))):
        bound = f"{prefix}m{j}_bound({bound})"
    return "\n".join(body + [f"""\
float {prefix}_radius() {{ return {prefix}_bound({bound}); }}
float {prefix}_distance(vec3 p, inout Orbit orbit, inout Material material) {{
    vec3 q = {prefix}_local(p);
    float radius = {radius};
    float reach = radius < 0.0 ? quality_max_distance : radius; // where the deformations' steepness counts
{chr(10).join(moves)}
{evaluate}
{chr(10).join(changes)}
    return d * {prefix}_scale / ({steepness});
}}"""])


def _combination(name: str, members: list[str]) -> str:
    """name(p, orbit, material): the members joined in order, each by its own operator."""
    lines = [f"float {name}(vec3 p, inout Orbit orbit, inout Material material) {{",
             f"    float d = {members[0]}_distance(p, orbit, material);"] if members else \
        [f"float {name}(vec3 p, inout Orbit orbit, inout Material material) {{", "    float d = SAFE_HUGE;"]
    for member in members[1:]:
        lines += ["    {",
                  "        Orbit other = orbit_start();",
                  "        Material theirs;",
                  "        float ours = g_object_id;",
                  f"        float e = {member}_distance(p, other, theirs);",
                  f"        vec2 joined = {member}op_op(d, e);",
                  "        if (joined.y > 0.5) orbit = other;",
                  "        else g_object_id = ours;",
                  "        material = mix_material(material, theirs, joined.y);",
                  "        d = joined.x;",
                  "    }"]
    return "\n".join(lines + ["    return d;", "}"])


def _bound_of(members: list[str]) -> str:
    """The radius holding all members, or -1 if any is unbounded."""
    if not members:
        return "1.0"
    expression = f"{members[0]}_radius()"
    for member in members[1:]:
        expression = f"bound_join({expression}, {member}_radius(), {member}op_margin())"
    return expression


def uniforms(objects: tuple[SceneObject, ...], colouring, lighting) -> dict[str, Any]:
    """Every uniform value of the objects' nodes, under the names glue() gives them."""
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
            _put(values, f"{prefix}f", unit.params, obj.params)
        _put(values, f"{prefix}op", catalog.nodes("operator")[obj.op].params, obj.op_params)
        for j, m in enumerate(obj.deform):
            _put(values, f"{prefix}d{j}", catalog.nodes("deform")[m.type].params, m.params)
        for j, m in enumerate(obj.domain):
            _put(values, f"{prefix}m{j}", catalog.nodes("domain")[m.type].params, m.params)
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
