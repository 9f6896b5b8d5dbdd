"""Float64 NumPy reference DEs, one module per fractal, named like its GLSL file.

Each module offers de(points, params), inside(points, params) and bound(params), where points is an
N x 3 float64 array and params the scene's [params] table. They are the oracle for the shader's DEs and
what the CPU side uses for the distance at the camera.
"""

from __future__ import annotations

import importlib
from types import ModuleType


def reference(fractal: str) -> ModuleType:
    try:
        return importlib.import_module(f"{__name__}.{fractal}")
    except ModuleNotFoundError as exc:
        raise KeyError(f"no reference DE for fractal {fractal!r}") from exc
