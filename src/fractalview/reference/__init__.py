"""Float64 NumPy reference DEs, one module per fractal, named like its GLSL file.

Each module offers de(points, params), inside(points, params) and bound(params), where points is an
N x 3 float64 array and params the scene's [params] table. They are the oracle for the shader's DEs and
what the CPU side uses for the distance at the camera.

It imports numpy, library/ and compose.hybrid_build (a hybrid's schedule, as the shader chains it);
no GL.
"""

from __future__ import annotations

import importlib
from types import ModuleType


def reference(fractal: str) -> ModuleType:
    try:
        return importlib.import_module(f"{__name__}.{fractal}")
    except ModuleNotFoundError as exc:
        raise KeyError(f"no reference DE for fractal {fractal!r}") from exc


class SceneReference:
    """The float64 DE of a whole scene: its fractal's reference module, a hybrid's chain of slots (each
    a module's map(z, dr, params) step with the slot's own parameters, taking the iterations that
    hybrid_build.schedule() gives it, as shaders/core/hybrid.glsl chains them), or a tree of objects
    (reference/objects.py)."""

    def __init__(self, scene):
        self.scene = scene
        if scene.objects:
            from .objects import TreeReference

            self.tree = TreeReference(scene.objects, scene.quality["max_distance"])
            return
        self.tree = None
        self.first = reference(scene.fractal)
        self.slots = None
        if scene.hybrid:
            from ..compose.hybrid_build import chain

            self.slots = [(reference(formula), dict(params), slot) for formula, params, slot in chain(scene)]

    def bound(self) -> float:
        if self.tree:
            return self.tree.bound()
        return float(self.scene.hybrid["bound"]) if self.slots else self.first.bound(dict(self.scene.params))

    def _orbit(self, points):
        """Final radius, running derivative, the radius before the last step and the steps taken."""
        import numpy as np

        h = self.scene.hybrid
        c = np.asarray(points, np.float64).reshape(-1, 3)
        z, dr = c.copy(), np.ones(len(c))
        r = np.linalg.norm(z, axis=1)
        before, steps = r.copy(), np.zeros(len(c))
        from ..compose.hybrid_build import schedule

        count = int(min(h["iterations"], self.scene.quality["iterations"]))
        for k in schedule([slot for _, _, slot in self.slots], count):
            live = r <= h["bailout"]
            if not live.any():
                break
            module, params, _ = self.slots[k]
            mapped, derivative = module.map(z[live], dr[live], params)
            before[live], steps[live] = r[live], steps[live] + 1
            z[live], dr[live] = mapped + c[live], np.minimum(derivative + 1.0, 1e30)
            r[live] = np.linalg.norm(z[live], axis=1)
        return r, dr, before, steps - count

    def de(self, points):
        import numpy as np

        if self.tree:
            return self.tree.de(points)
        if not self.slots:
            return self.first.de(points, dict(self.scene.params))
        r, dr, before, late = self._orbit(points)
        if self.scene.hybrid["de"] == "linear":
            return r / dr
        # as core/hybrid.glsl: the escape-time set is log r_count = log(bailout), seen from the step taken
        # last through the growth of log r over it
        log_r = np.log(np.maximum(r, 1e-30))
        growth = np.maximum(log_r / np.maximum(np.log(np.maximum(before, 1e-30)), 1e-3), 1.0)
        ran = late > -int(min(self.scene.hybrid["iterations"], self.scene.quality["iterations"]))
        level = np.where(ran, np.log(self.scene.hybrid["bailout"]) * growth ** late, 0.0)
        return 0.5 * (log_r - level) * r / dr

    def inside(self, points):
        if self.tree:
            return self.tree.inside(points)
        if not self.slots:
            return self.first.inside(points, dict(self.scene.params))
        return self._orbit(points)[0] <= self.scene.hybrid["bailout"]


def scene_reference(scene) -> SceneReference:
    return SceneReference(scene)
