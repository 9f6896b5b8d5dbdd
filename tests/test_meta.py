"""The catalogue is the shader folder: every fractal file is complete and has what goes with it."""

import moderngl
import pytest

from fractalview.library import catalog
from fractalview.library.paths import scenes_dir, shaders_dir
from fractalview.reference import reference
from fractalview.model.scene import HYBRID
from fractalview.model.sections import SHADER_SECTIONS
from conftest import fractal_names, glsl_globals, scene_of


def test_engine_sections_are_the_ones_scenes_use():
    assert set(catalog.sections()) == set(SHADER_SECTIONS) | {HYBRID}


@pytest.mark.parametrize("name", fractal_names())
def test_fractal_file_declares_its_contract(name):
    unit = catalog.fractals()[name]
    text = (shaders_dir() / unit.path).read_text()
    assert unit.help, f"{unit.path} has no // @fractal \"...\" header"
    assert unit.params, f"{unit.path} declares no parameters"
    for param in unit.params:
        assert param.help, f"{name}.{param.key} has no help text"
    de_signatures = (f"float {name}_de(vec3 p, inout Orbit orbit)", f"real {name}_de(vec3r p, inout Orbit orbit)")
    assert any(s in text for s in de_signatures), f"{unit.path} lacks {de_signatures[0]} (or its real form)"
    if "double" in unit.attrs.get("precision", ""):
        assert de_signatures[1] in text, f"{unit.path} declares double precision but its DE is not in real types"
    for symbol in (f"float {name}_bound()", f"const float {name}_step_factor"):
        assert symbol in text, f"{unit.path} lacks {symbol}"
    code = "\n".join(line.split("//")[0] for line in text.splitlines())
    assert "march" not in code, f"{unit.path} must not march rays itself: core/march.glsl does"


@pytest.mark.parametrize("name", fractal_names())
def test_every_global_name_of_a_fractal_carries_its_prefix(name):
    """A fractal can be two objects of a scene, or two slots of a hybrid: its file is then spliced twice
    with its prefix renamed, and a name without the prefix would be declared twice."""
    names = glsl_globals((shaders_dir() / catalog.fractals()[name].path).read_text())
    assert names and [n for n in names if not n.startswith(f"{name}_")] == []


@pytest.mark.parametrize("name", fractal_names())
def test_fractal_has_a_scene_and_a_reference(name):
    assert (scenes_dir() / f"{name}.toml").is_file()
    assert scene_of(name).fractal == name
    module = reference(name)
    for function in ("de", "inside", "bound"):
        assert callable(getattr(module, function, None)), f"reference.{name} lacks {function}()"


@pytest.mark.parametrize("name", fractal_names())
def test_declarations_match_the_compiled_program(renderer, name):
    """Cross-check the parse against moderngl's reflection: every active uniform is declared (or an
    engine u_ uniform), and has the declared GLSL type."""
    scene = scene_of(name)
    for effect in catalog.effects():
        if effect not in scene.effects and not any(
                effect in catalog.effects()[e].attrs.get("excludes", "") for e in scene.effects):
            scene = scene.with_effect(effect, True)
    program, _ = renderer.program(scene)
    declared = {}
    units = [catalog.fractals()[name]] + list(catalog.sections().values())
    units += [catalog.effects()[e] for e in scene.effects]
    for unit in units:
        for param in unit.params:
            if param.uniform:
                declared[param.uniform] = param
    glsl_sizes = {"float": 1, "int": 1, "bool": 1, "choice": 1, "vec3": 3}
    for member in program:
        if not isinstance(program[member], moderngl.Uniform) or member.startswith("u_"):
            continue
        assert member in declared, f"active uniform {member} has no @param declaration"
        assert program[member].dimension == glsl_sizes[declared[member].type], member
