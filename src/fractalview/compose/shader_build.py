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

from ..library import catalog
from ..library.declarations import Unit, parse_unit
from ..library.preprocessor import Composed, compose
from . import hybrid_build, light_build, tree_build

GLSL_VERSION = "#version 330 core"

# Glue between the fractal's file and the core: the core only knows scene_de/scene_bound.
_GLUE = """\
real scene_de(vec3r p, inout Orbit orbit) {{ return {name}_de(p, orbit); }}
float scene_bound() {{ return {name}_bound(); }}
const float SCENE_STEP_FACTOR = {name}_step_factor;"""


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
    """The #defines a scene's options imply: <SECTION>_<OPTION>_<CHOICE> (effects join through the stage
    hooks: stage_defines)."""
    defines: dict[str, None] = {}
    for section_name, unit in catalog.sections().items():
        values = getattr(scene, section_name)
        if values is None:  # an optional section the scene does not have
            continue
        for param in unit.params:
            if param.define_prefix:
                defines[param.define_prefix + str(values[param.key]).upper()] = None
    return defines


@dataclass(frozen=True)
class Stage:
    """A join in the core that effects hook into. An effect declaring it (`// @effect stage=NAME`)
    provides `<returns> <effect>_<NAME>(<params>)`; the core calls the hook STAGE_<NAME>(...).

    combine: "product" multiplies the effects' values (1.0 without any); "replace" gives the one effect's
    value instead of the hook's first argument (two are refused); "chain" passes the hook's first argument
    through each effect in file-name order; "each" is a statement calling every effect in file-name order."""

    returns: str
    params: str  # the effect function's parameters, as GLSL declares them
    combine: str

    @property
    def arguments(self) -> list[str]:
        return [param.split()[-1] for param in self.params.split(",")]


# The stages of shaders/CONTRACT.md ("Effects"). Python knows the stages; it names no effect.
STAGES = {
    "surface_colour": Stage("vec3", "Hit h, vec3 n", "replace"),
    "visibility": Stage("float", "vec3r p, vec3 n, vec3 l, real t", "product"),
    "light_visibility": Stage("float", "vec3r p, vec3 n, vec3 l, real t, real reach", "product"),
    "occlusion": Stage("float", "Hit h, vec3 n", "product"),
    "after_shade": Stage("vec3", "vec3 colour, Hit h, vec3 n, vec3 rd", "chain"),
    "after_hit": Stage("vec3", "vec3 colour, Hit h", "chain"),
    "after_frame": Stage("vec3", "vec3 colour, Hit h", "chain"),
    "march_step": Stage("void", "inout Hit h, real t, real d, real eps", "each"),
    "orbit_step": Stage("void", "inout Orbit orbit, vec3 z", "each"),
}


def effect_stages(unit: Unit) -> list[str]:
    """The stages an effect file declares in its header (`stage=a,b`), each one of STAGES."""
    stages = [stage for stage in unit.attrs.get("stage", "").split(",") if stage]
    for stage in stages:
        if stage not in STAGES:
            raise ShaderError(f"shaders/{unit.path}: unknown stage {stage!r} (known: {', '.join(STAGES)})")
    return stages


def stage_defines(effects: dict[str, Unit]) -> dict[str, str | None]:
    """For each stage, the hook STAGE_<STAGE>(...) calling those of `effects` (the scene's, name -> unit)
    that declare it, in file-name order and combined by the stage's rule, and STAGE_<STAGE>_PROTOTYPES,
    their declarations, for a core file that calls the hook before the effects' files are included."""
    defines: dict[str, str | None] = {}
    for stage, spec in STAGES.items():
        names = [name for name in sorted(effects) if stage in effect_stages(effects[name])]
        args = spec.arguments
        calls = [f"{name}_{stage}({', '.join(args)})" for name in names]
        hook_args = args
        if spec.combine == "product":
            body = f"({' * '.join(['1.0'] + calls)})" if calls else "1.0"
        elif spec.combine == "replace":
            if len(names) > 1:
                raise ShaderError(f"effects {' and '.join(names)} both provide {stage}: "
                                  "each must exclude the others (`// @effect excludes=...`)")
            hook_args = ["value"] + args
            body = calls[0] if calls else "(value)"
        elif spec.combine == "chain":
            body = args[0]
            for name in names:
                body = f"{name}_{stage}({', '.join([body] + args[1:])})"
            body = body if names else f"({body})"
        else:  # each
            body = f"{{ {' '.join(call + ';' for call in calls)} }}" if calls else None
        defines[f"STAGE_{stage.upper()}({', '.join(hook_args)})"] = body
        prototypes = " ".join(f"{spec.returns} {name}_{stage}({spec.params});" for name in names)
        defines[f"STAGE_{stage.upper()}_PROTOTYPES"] = prototypes or None
    return defines


def _effect_units(library: str | None) -> dict[str, Unit]:
    """The effect files' declarations: the catalog's, or those of another shaders/ folder."""
    if library is None:
        return catalog.effects()
    paths = sorted((Path(library) / "effects").glob("*.glsl"))
    return {path.stem: parse_unit(path.read_text(), "effect", path.stem, f"effects/{path.name}") for path in paths}


def structure_key(scene) -> tuple:
    """All of a scene that its composed source depends on; scenes with equal keys share a program."""
    return (scene.fractal, hybrid_build.structure(scene), tree_build.structure(scene.objects),
            light_build.structure(scene), tuple(sorted(scene.effects)), tuple(structural_defines(scene)))


def fragment_source(scene, entry: str = "core/main.glsl", library: str | None = None,
                    passes: tuple[str, ...] = ()) -> FragmentSource:
    """The composed fragment shader; `entry` is the file holding main() (core/probe.glsl: the DE probe).
    Composed once per structure and generation of the library (catalog.generation): a draw reads no files.
    `library` is another shaders/ folder to compose from (a benchmark's baseline: an earlier version).
    `passes`: #defines of the renderer's passes this program works with (cone.DEFINE: the main pass reads
    the cone pre-pass). The renderer asks for them where it draws those passes; they are not the scene's
    structure, so a program composed without them (the explorer's) is the program of before."""
    key = structure_key(scene)
    return _composed(catalog.generation(), *key[:-1], key[-1] + tuple(passes), entry, library)


@functools.lru_cache(maxsize=256)  # the generation in the key: a reload's sources are composed anew
def _composed(generation: int, fractal: str | None, chain: tuple[str, ...] | None, tree: tuple, lights: tuple,
              effects: tuple[str, ...], defines: tuple[str, ...], entry: str,
              library: str | None = None) -> FragmentSource:
    lines = [GLSL_VERSION]
    if "QUALITY_PRECISION_DOUBLE" in defines:
        lines.append("#extension GL_ARB_gpu_shader_fp64 : require")
    lines.append('#include "core/prelude.glsl"')
    if fractal is None:  # a scene of objects (all of them hidden, maybe: then it is empty)
        lines += ['#include "core/scene_tree.glsl"'] + tree_build.includes(tree) + [tree_build.glue(tree)]
    elif chain:  # a hybrid: each slot's formula under its own prefix, chained by core/hybrid.glsl
        lines += hybrid_build.source_lines(chain)
    else:
        lines += [f'#include "fractals/{fractal}.glsl"', _GLUE.format(name=fractal)]
    lines.append('#include "core/library.glsl"')
    lines += [f'#include "effects/{name}.glsl"' for name in effects]
    lines += light_build.includes(lights)  # after the effects: a light's shadow is an effect's stage
    lines.append(f'#include "{entry}"')
    load = _load if library is None else functools.partial(_load_from, Path(library))
    units = _effect_units(library)
    hooks = stage_defines({name: units[name] for name in effects if name in units})
    composed = compose("\n".join(lines) + "\n", "<scene>", load,
                       {**dict.fromkeys(defines), **hooks, **light_build.defines(lights)})
    files = tuple(name if name.startswith("<") else catalog.shown_path(name) for name in composed.files)
    return FragmentSource(Composed(composed.source, files), defines)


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
