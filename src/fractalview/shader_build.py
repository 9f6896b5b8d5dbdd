"""Compose the fragment shader for a scene: core + the fractal's file + only the effects it asks for.

Compile-time structure (which effects, which normal estimator) goes into #defines and #includes, so a
new combination is a new program; slider values are uniforms and never change the source. Programs are
keyed by a hash of the composed source.
"""

from __future__ import annotations

import functools
import hashlib
import re
from dataclasses import dataclass
from pathlib import Path

from . import catalog, tree_build
from .preprocessor import Composed, compose

GLSL_VERSION = "#version 330 core"

# Glue between the fractal's file and the core: the core only knows scene_de/scene_bound.
_GLUE = """\
real scene_de(vec3r p, inout Orbit orbit) {{ return {name}_de(p, orbit); }}
float scene_bound() {{ return {name}_bound(); }}
const float SCENE_STEP_FACTOR = {name}_step_factor;"""

# A hybrid: one orbit through both formulas' iterate functions, with one running derivative.
_HYBRID_GLUE = """\
real scene_de(vec3r point, inout Orbit orbit) {{
    vec3 c = vec3(point);
    vec3 z = c;
    float dr = 1.0;
    float r = length(z);
    orbit.degree = 2.0;
    int count = iteration_limit(hybrid_iterations);
    for (int i = 0; i < count && r <= hybrid_bailout; i++) {{
        if (hybrid_second_at(i)) {second}_map(z, dr); else {first}_map(z, dr);
        z += c;
        dr = min(dr + 1.0, SAFE_HUGE);
        r = length(z);
        orbit_step(orbit, z);
    }}
    return hybrid_distance(r, dr);
}}
float scene_bound() {{ return hybrid_bound; }}
#define SCENE_STEP_FACTOR (min({first}_step_factor, {second}_step_factor) * hybrid_step_factor)"""


class ShaderError(Exception):
    """A GLSL compile or link failure, with driver messages mapped to shaders/FILE:LINE."""


@dataclass(frozen=True)
class FragmentSource:
    composed: Composed
    defines: tuple[str, ...]

    @property
    def text(self) -> str:
        return self.composed.source

    @property
    def key(self) -> str:
        return hashlib.sha256(self.composed.source.encode()).hexdigest()[:16]


def structural_defines(scene) -> dict[str, None]:
    """The #defines a scene implies: FX_<EFFECT> for each effect, <SECTION>_<OPTION>_<CHOICE> for options."""
    defines: dict[str, None] = {}
    for name in sorted(scene.effects):
        defines[f"FX_{name.upper()}"] = None
    for section_name, unit in catalog.sections().items():
        values = getattr(scene, section_name)
        if values is None:  # an optional section the scene does not have
            continue
        for param in unit.params:
            if param.define_prefix:
                defines[param.define_prefix + str(values[param.key]).upper()] = None
    return defines


def structure_key(scene) -> tuple:
    """All of a scene that its composed source depends on; scenes with equal keys share a program."""
    formula = scene.hybrid["formula"] if scene.hybrid else None
    return (scene.fractal, formula, tree_build.structure(scene.objects), tuple(sorted(scene.effects)),
            tuple(structural_defines(scene)))


def fragment_source(scene, entry: str = "core/main.glsl", library: str | None = None) -> FragmentSource:
    """The composed fragment shader; `entry` is the file holding main() (core/probe.glsl: the DE probe).
    Composed once per structure until the shaders are reloaded (catalog.reload): a draw reads no files.
    `library` is another shaders/ folder to compose from (a benchmark's baseline: an earlier version)."""
    return _composed(*structure_key(scene), entry, library)


@functools.cache
def _composed(fractal: str | None, formula: str | None, tree: tuple, effects: tuple[str, ...],
              defines: tuple[str, ...], entry: str, library: str | None = None) -> FragmentSource:
    lines = [GLSL_VERSION]
    if "QUALITY_PRECISION_DOUBLE" in defines:
        lines.append("#extension GL_ARB_gpu_shader_fp64 : require")
    lines.append('#include "core/prelude.glsl"')
    if fractal is None:  # a scene of objects (all of them hidden, maybe: then it is empty)
        lines += ['#include "core/scene_tree.glsl"'] + tree_build.includes(tree) + [tree_build.glue(tree)]
    else:
        lines.append(f'#include "fractals/{fractal}.glsl"')
    if formula:
        lines += [f'#include "fractals/{formula}.glsl"', '#include "core/hybrid.glsl"',
                  _HYBRID_GLUE.format(first=fractal, second=formula)]
    elif fractal is not None:
        lines.append(_GLUE.format(name=fractal))
    lines.append('#include "core/library.glsl"')
    lines += [f'#include "effects/{name}.glsl"' for name in effects]
    lines.append(f'#include "{entry}"')
    load = _load if library is None else functools.partial(_load_from, Path(library))
    composed = compose("\n".join(lines) + "\n", "<scene>", load, dict.fromkeys(defines))
    files = tuple(name if name.startswith("<") else f"shaders/{name}" for name in composed.files)
    return FragmentSource(Composed(composed.source, files), defines)


def forget_composed() -> None:
    """The shader files changed: compose again at the next request."""
    _composed.cache_clear()


def vertex_source() -> str:
    return catalog.read_shader("core/fullscreen.vert")


def _load(name: str) -> str:
    return catalog.read_shader(name)


def _load_from(folder: Path, name: str) -> str:
    path = folder / name
    if not path.is_file():
        raise FileNotFoundError(name)
    return path.read_text()


# Mesa prints "0:12(5): error: ..."; NVIDIA "0(12) : error ..."; both put the source-string number first.
_MESSAGE = re.compile(r"^\s*(\d+)\s*[:(]\s*(\d+)\)?(?:\(\d+\))?\s*:?\s*(.*)$")


def explain_compile_error(message: str, source: FragmentSource) -> str:
    """Rewrite a driver log so that each line names shaders/FILE:LINE instead of string:line."""
    out = []
    for line in message.splitlines():
        m = _MESSAGE.match(line)
        if m:
            out.append(f"{source.composed.where(int(m.group(1)), int(m.group(2)))}: {m.group(3).strip()}")
        elif line.strip() and not line.strip().startswith(("GLSL Compiler failed", "fragment_shader", "=")):
            out.append(line.strip())
    return "\n".join(out) or message.strip()
