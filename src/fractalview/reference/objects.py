"""Float64 reference of a scene of objects, composed from the same tree as src/fractalview/tree_build.py
composes the GLSL, out of the nodes' own reference modules (reference/NAME.py for fractals, and
reference/shapes, operators, deform and domain). So a composed scene has an oracle like a fractal has.
"""

from __future__ import annotations

import importlib
from types import ModuleType

import numpy as np

from ..library import catalog
from .transforms import rotation_xyz

PACKAGES = {"fractal": "", "shape": "shapes", "operator": "operators", "deform": "deform", "domain": "domain"}


def node_reference(kind: str, name: str) -> ModuleType:
    """The float64 module of a shipped node; KeyError for one without (a user's shape)."""
    package = PACKAGES[kind]
    try:
        return importlib.import_module(f"{__package__}.{package + '.' if package else ''}{name}")
    except ModuleNotFoundError as exc:
        raise KeyError(f"no reference for {kind} {name!r}") from exc


class TreeReference:
    def __init__(self, objects, max_distance: float):
        self.objects = tuple(o for o in objects if not o.hidden)
        _modules(self.objects)  # KeyError now, not at the first DE, for a node without a reference
        self.max_distance = float(max_distance)

    def de(self, points) -> np.ndarray:
        return self._join(self.objects, _points(points))[0]

    def inside(self, points) -> np.ndarray:
        """Points in the solid: the tree joined with each leaf's own inside test as its sign."""
        return self._join(self.objects, _points(points), signed=True)[0] <= 0.0

    def bound(self) -> float:
        return self._bound_of(self.objects)

    # --- the tree, as tree_build writes it ----------------------------------------------------------

    def _join(self, objects, p, signed=False) -> tuple[np.ndarray, np.ndarray]:
        """The members' distances joined in order; and which member's material shows (its index)."""
        if not objects:
            return np.full(len(p), 1e30), np.zeros(len(p))
        d = self._distance(objects[0], p, signed)
        shown = np.zeros(len(p))
        for i, obj in enumerate(objects[1:], start=1):
            e = self._distance(obj, p, signed)
            d, share = node_reference("operator", obj.op).op(d, e, dict(obj.op_params))
            shown = np.where(np.asarray(share) > 0.5, i, shown)
        return d, shown

    def _distance(self, obj, p, signed) -> np.ndarray:
        t = obj.transform
        q = ((p - np.asarray(t["position"], np.float64)) @ rotation_xyz(t["rotation"])) / float(t["scale"])
        radius = self._own_radius(obj)
        reach = radius if radius >= 0.0 else self.max_distance
        for m in obj.domain:
            q = node_reference("domain", m.type).domain(q, dict(m.params))
        kinds = [catalog.nodes("deform")[m.type].attrs.get("kind", "point") for m in obj.deform]
        for m, kind in zip(obj.deform, kinds):
            if kind == "point":
                q = node_reference("deform", m.type).deform(q, dict(m.params))
        if obj.kind == "group":
            d = self._join(obj.objects, q, signed)[0]
        else:
            module = node_reference(obj.kind, obj.name)
            d = module.de(q, dict(obj.params))
            if signed and obj.kind == "fractal":  # a fractal's DE has no sign: its inside test gives one
                d = np.where(module.inside(q, dict(obj.params)), -1e-12, d)
        for m, kind in zip(obj.deform, kinds):
            if kind == "distance":
                d = node_reference("deform", m.type).displace(q, d, dict(m.params))
        steepness = 1.0
        for m in obj.deform:
            steepness *= node_reference("deform", m.type).lipschitz(reach, dict(m.params))
        return d * float(t["scale"]) / steepness

    def _bound_of(self, members) -> float:
        """The radius holding all members as joined, or -1 if one is unbounded (as bound_join)."""
        if not members:
            return 1.0
        bound = self._radius(members[0])
        for member in members[1:]:
            radius = self._radius(member)
            margin = node_reference("operator", member.op).margin(dict(member.op_params))
            bound = -1.0 if bound < 0.0 or radius < 0.0 else max(bound, radius) + margin
        return bound

    def _own_radius(self, obj) -> float:
        if obj.kind == "group":
            return self._bound_of(tuple(o for o in obj.objects if not o.hidden))
        return float(node_reference(obj.kind, obj.name).bound(dict(obj.params)))

    def _radius(self, obj) -> float:
        """The object's bound in its parent's space, as oN_radius() computes it."""
        r = self._own_radius(obj)
        for m in obj.deform:
            r = node_reference("deform", m.type).bound(r, dict(m.params))
        for m in reversed(obj.domain):
            r = node_reference("domain", m.type).bound(r, dict(m.params))
        if r < 0.0:
            return -1.0
        return float(np.linalg.norm(obj.transform["position"]) + r * obj.transform["scale"])





def _points(points) -> np.ndarray:
    return np.asarray(points, np.float64).reshape(-1, 3)


def _modules(objects) -> None:
    """Look up every node's module of a tree (each lookup raises KeyError where there is none)."""
    for obj in objects:
        for m in obj.domain:
            node_reference("domain", m.type)
        for m in obj.deform:
            node_reference("deform", m.type)
        if obj.op:
            node_reference("operator", obj.op)
        if obj.kind == "group":
            _modules(obj.objects)
        else:
            node_reference(obj.kind, obj.name)
