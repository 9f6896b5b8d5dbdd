"""Compose the fragment shader for a scene: core + the fractal's file + only the effects it asks for.

Compile-time structure (which effects, which normal estimator) goes into #defines and #includes, so a
new combination is a new program; slider values are uniforms and never change the source. Programs are
keyed by a hash of the composed source. What is written here is #version, #extension, #define and
#include lines alone: every line of GLSL code comes from a file of shaders/.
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

# One fractal as the scene the core knows (scene_de, scene_bound), spliced under the fractal's name.
FRACTAL_SCENE = "core/fractal.glsl"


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


# The stages of shaders/CONTRACT.md ("An effect file"). Each is declared in shaders/core/stages/NAME.glsl:
# its hook STAGE_<NAME>(...), the signature of its effects' functions, how it combines them and its default.
# The builder only names the scene's effects of each stage; the number is how many the stage's file takes
# (surface_colour: one, in place of the colour). Python knows the stages; it names no effect.
STAGES = {
    "surface_colour": 1,
    "visibility": 4,
    "light_visibility": 4,
    "occlusion": 4,
    "after_shade": 4,
    "after_hit": 4,
    "after_frame": 4,
    "march_step": 4,
    "orbit_step": 4,
}
STAGE_FOLDER = "core/stages"


def effect_stages(unit: Unit) -> list[str]:
    """The stages an effect file declares in its header (`stage=a,b`), each one of STAGES."""
    stages = [stage for stage in unit.attrs.get("stage", "").split(",") if stage]
    for stage in stages:
        if stage not in STAGES:
            raise ShaderError(f"shaders/{unit.path}: unknown stage {stage!r} (known: {', '.join(STAGES)})")
    return stages


def stage_defines(effects: dict[str, Unit]) -> dict[str, str]:
    """For each stage, the names of those of `effects` (the scene's, name -> unit) that declare it, in
    file-name order: `STAGE_<STAGE>_EFFECT_k` is the k-th one's function, NAME_<stage>. core/stages/<stage>.glsl
    declares and combines them into the hook STAGE_<STAGE>(...)."""
    defines: dict[str, str] = {}
    for stage, most in STAGES.items():
        names = [name for name in sorted(effects) if stage in effect_stages(effects[name])]
        if len(names) > most:
            if most == 1:
                raise ShaderError(f"effects {' and '.join(names)} both provide {stage}: "
                                  "each must exclude the others (`// @effect excludes=...`)")
            raise ShaderError(f"effects {', '.join(names)} all provide {stage}: "
                              f"shaders/{STAGE_FOLDER}/{stage}.glsl combines at most {most}")
        defines.update({f"STAGE_{stage.upper()}_EFFECT_{k}": f"{name}_{stage}" for k, name in enumerate(names)})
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
        lines += tree_build.source_lines(tree)
    elif chain:  # a hybrid: each slot's formula under its own prefix, chained by core/hybrid.glsl
        lines += hybrid_build.source_lines(chain)
    else:
        lines += [f'#include "fractals/{fractal}.glsl"', f'#include "{FRACTAL_SCENE}" as {fractal}']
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
