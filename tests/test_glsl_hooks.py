"""The composed program reads as GLSL alone: every hook the core calls is declared in GLSL with its default,
so an entry file compiles on its own, and Python writes nothing into a program but #version, #extension,
#define and #include lines (shaders/CONTRACT.md, "How a program is composed")."""

import re

import pytest

from fractalview.compose import shader_build
from fractalview.library import catalog
from fractalview.library.paths import scenes_dir, shaders_dir
from fractalview.library.preprocessor import compose
from fractalview.model.scene_io import load_scene
from fractalview.rendering import adaptive_aa, cone

SCENES = sorted(scenes_dir().glob("*.toml"))
# Every program a shipped scene is drawn with: the main pass (with the renderer's passes), the DE probe
# and the cone pre-pass.
PROGRAMS = [("core/main.glsl", ()), ("core/main.glsl", (cone.DEFINE,)), ("core/main.glsl", (adaptive_aa.MASK_DEFINE,)),
            ("core/probe.glsl", ()), ("core/cone_main.glsl", ())]
DIRECTIVE = re.compile(r"^(#(version|extension|define|include)\b.*|\s*|\s*//.*)$")
NAME_OR_NUMBER = re.compile(r"^[A-Za-z_]\w*$|^-?\d+(\.\d*)?(e-?\d+)?$")
FORWARD = re.compile(r"^([A-Za-z_]\w*)\(([\w, ]*)\) ([A-Za-z_]\w*)\(([\w, ]*)\)$")  # LIGHT_0(p, l, reach) l0_light(p, l, reach)


@pytest.mark.parametrize("entry", ["core/main.glsl", "core/probe.glsl", "core/cone_main.glsl"])
def test_an_entry_file_compiles_alone_into_the_plain_renderer(renderer, entry):
    """#version and the entry file, nothing else: every hook falls back on its default, and the scene
    on core/distance.glsl's default (a sphere)."""
    composed = compose(f'#version 330 core\n#include "{entry}"\n', "<alone>", catalog.read_shader)
    assert "shaders/core/default_scene.glsl" in [catalog.shown_path(f) for f in composed.files[1:]]
    program = renderer.ctx.program(vertex_shader=shader_build.vertex_source(), fragment_shader=composed.source)
    program.release()


def _contributions(monkeypatch, scene, entry, passes):
    """What Python handed the preprocessor for one program: the root source and the injected #defines."""
    seen = []

    def spy(root, name, load, defines=None):
        seen.append((root, dict(defines or {})))
        return compose(root, name, load, defines)
    monkeypatch.setattr(shader_build, "compose", spy)
    shader_build._composed.cache_clear()
    try:
        shader_build.fragment_source(scene, entry, passes=passes)
    finally:
        shader_build._composed.cache_clear()
    (contribution,) = seen
    return contribution


def _is_forwarding(key: str, value: str) -> bool:
    """A function-like #define that calls one function with its own arguments (a light's or a slot's hook)."""
    m = FORWARD.match(f"{key} {value}")
    return bool(m) and m.group(2) == m.group(4)


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
def test_python_writes_only_directives_into_the_shipped_scenes_programs(monkeypatch, path):
    scene = load_scene(path)
    for entry, passes in PROGRAMS:
        root, defines = _contributions(monkeypatch, scene, entry, passes)
        code = [line for line in root.splitlines() if not DIRECTIVE.match(line)]
        assert not code, f"{path.name} ({entry}): Python wrote GLSL code: {code[:3]}"
        for line in root.splitlines():
            if line.startswith("#define ") and "(" in line.split()[1]:
                key, value = re.match(r"#define (\w+\([^)]*\)) (.*)$", line).groups()
                assert _is_forwarding(key, value), line
            elif line.startswith("#define ") and len(line.split(None, 2)) == 3:
                assert NAME_OR_NUMBER.match(line.split(None, 2)[2]), f"{path.name}: {line}"
        for key, value in defines.items():
            assert value is None or NAME_OR_NUMBER.match(value) or _is_forwarding(key, value), \
                f"{path.name} ({entry}): #define {key} {value}"


def test_a_tree_of_objects_is_its_node_files_and_templates(monkeypatch):
    root, _ = _contributions(monkeypatch, load_scene(scenes_dir() / "csg_on_ground.toml"), "core/main.glsl", ())
    lines = root.splitlines()
    nodes = [line for line in lines if line.startswith('#include "core/tree_node.glsl" as ')]
    assert nodes and lines.index('#include "core/tree_root.glsl"') > lines.index(nodes[-1])
    assert all(line.startswith(("#include ", "#define ", "#version")) for line in lines)


def _contract_names() -> set[str]:
    """Every name the core's files test with #ifdef/#ifndef, slot numbers as k and a node's prefix as oN
    (a node's modifier slot, oN_dj or oN_mj, as oN_<slot>; a hybrid's link, as hk; a light's, as lk; the sections' option defines, QUALITY_..., are
    described once, as <SECTION>_<OPTION>_<CHOICE>)."""
    names = set()
    for path in sorted((shaders_dir() / "core").rglob("*.glsl")):
        for name in re.findall(r"^#ifn?def (\w+)", path.read_text(), re.M):
            for template, prefix in (("tree_node_", "oN_"), ("tree_modifier_", "oN_<slot>_"), ("hybrid_link_", "hk_"),
                                     ("light_link_", "lk_")):
                name = name.replace(template, prefix)
            name = re.sub(r"_\d+", "_k", name.replace("stage_effects_", "STAGE_<STAGE>_"))
            if re.match(r"STAGE_\S+_EFFECT_k$", name):
                name = "STAGE_<STAGE>_EFFECT_k"
            if not name.startswith(("QUALITY_", "HYBRID_DE_")):
                names.add(name)
    return names


def test_the_contract_describes_every_hook():
    contract = (shaders_dir() / "CONTRACT.md").read_text()
    described = re.sub(r"_j\b", "_k", re.sub(r"_j_", "_k_", contract))
    missing = sorted(name for name in _contract_names() if name not in described)
    assert not missing, f"shaders/CONTRACT.md does not describe {missing}"
    for stage in shader_build.STAGES:
        assert f"STAGE_{stage.upper()}(" in contract, stage
    for hook in ("SCENE_STEP_FACTOR", "TREE_STEPS", "TREE_OPERATORS_STEP_FACTOR", "oN_STEPS_BEFORE",
                 "HYBRID_STEP_FACTOR", "HYBRID_SLOTS"):
        assert hook in contract, hook
    assert "STAGE_<STAGE>_PROTOTYPES" not in contract and "hybrid_slot.glsl as" not in contract
