"""Effects hook into declared stages: each effect file says which, each stage's file declares its hook, the
builder names the scene's effects of each stage, and the core names no effect (shaders/CONTRACT.md, "An
effect file")."""

import re
import shutil

import numpy as np
import pytest

from fractalview.library import catalog
from fractalview.library.declarations import parse_unit
from fractalview.library.paths import shaders_dir
from fractalview.model.scene import scene_from_dict
from fractalview.compose.shader_build import STAGE_FOLDER, STAGES, ShaderError, fragment_source, stage_defines
from conftest import scene_of

EFFECT_FILES = sorted((shaders_dir() / "effects").glob("*.glsl"))
CORE_CALLERS = ("core/main.glsl", "core/march.glsl", "core/orbit.glsl", "core/lights.glsl", "core/light_link.glsl")
EFFECTS_TEMPLATE = "core/stage_effects.glsl"  # declares and calls a stage's effects, spliced as STAGE_<STAGE>
STAGE_FILES = tuple(f"{STAGE_FOLDER}/{stage}.glsl" for stage in STAGES)
_HEADER = re.compile(r"^// @effect\b(.*)$", re.M)


def signature(stage: str) -> tuple[str, str]:
    """(returns, parameters) of the stage's effect functions, as its file declares the first one's."""
    text = (shaders_dir() / STAGE_FOLDER / f"{stage}.glsl").read_text()
    found = re.search(rf"^#define STAGE_{stage.upper()}_SIGNATURE\(f\) (\w+) f\(([^)]*)\)$", text, re.M)
    assert found, f"{STAGE_FOLDER}/{stage}.glsl declares no STAGE_{stage.upper()}_SIGNATURE(f)"
    return found.group(1), found.group(2)


def bare(name="mandelbulb"):
    scene = scene_of(name)
    for effect in list(scene.effects):
        scene = scene.with_effect(effect, False)
    return scene


def declared_stages(text: str) -> list[str]:
    header = _HEADER.search(text)
    assert header, "no // @effect header"
    stage = re.search(r"\bstage=(\S+)", header.group(1))
    assert stage, "the header declares no stage="
    return stage.group(1).split(",")


def unit(name: str, stage: str):
    """A synthetic effect declaration, as an effect file's header would give it."""
    return parse_unit(f'// @effect stage={stage} "test"\n', "effect", name, f"effects/{name}.glsl")


def _squeeze(params: str) -> str:
    return ", ".join(" ".join(p.split()) for p in params.split(","))


@pytest.mark.parametrize("path", EFFECT_FILES, ids=lambda p: p.stem)
def test_every_effect_declares_known_stages_and_provides_their_functions(path):
    text = path.read_text()
    stages = declared_stages(text)
    assert stages and len(set(stages)) == len(stages)
    for stage in stages:
        assert stage in STAGES, f"{path.name}: unknown stage {stage!r}"
        returns, params = signature(stage)
        found = re.search(rf"^{re.escape(returns)}\s+{path.stem}_{stage}\s*\(([^)]*)\)\s*\{{", text, re.M)
        assert found, f"{path.name} declares {stage} but defines no {returns} {path.stem}_{stage}(...)"
        assert _squeeze(found.group(1)) == _squeeze(params), \
            f"{path.stem}_{stage}({found.group(1)}): the stage's signature is ({params})"


def test_effects_that_replace_the_surface_colour_exclude_each_other():
    replacing = [n for n, u in catalog.effects().items() if "surface_colour" in u.attrs.get("stage", "")]
    assert len(replacing) >= 2  # the shipped ones: orbit trap and iteration count
    for a in replacing:
        for b in replacing:
            if a != b:
                assert b in catalog.effects()[a].attrs.get("excludes", "").split(","), f"{a} must exclude {b}"


@pytest.mark.parametrize("name", CORE_CALLERS + STAGE_FILES)
def test_the_core_names_no_effect(name):
    text = (shaders_dir() / name).read_text()
    assert not re.search(r"FX_|HAS_SHADOWS|HAS_SURFACE", text)
    for effect in catalog.effects():
        assert not re.search(rf"\b{effect}(_\w+)?\b", text), f"{name} names the effect {effect}"


def test_every_stage_is_called_by_the_core_which_includes_its_file():
    core = "".join((shaders_dir() / name).read_text() for name in CORE_CALLERS)
    for stage in STAGES:
        assert f"STAGE_{stage.upper()}(" in core, f"nothing in the core calls the {stage} stage"
        assert f'#include "{STAGE_FOLDER}/{stage}.glsl"' in core, f"no core file declares the {stage} hook"


def test_the_stages_are_the_files_of_the_stage_folder_each_with_its_slots_and_default():
    template = (shaders_dir() / EFFECTS_TEMPLATE).read_text()
    assert sorted(p.stem for p in (shaders_dir() / STAGE_FOLDER).glob("*.glsl")) == sorted(STAGES)
    for stage, most in STAGES.items():
        text = (shaders_dir() / STAGE_FOLDER / f"{stage}.glsl").read_text()
        hook = f"STAGE_{stage.upper()}"
        assert re.search(rf"^#ifndef {hook}$", text, re.M), f"{stage}: the hook is not declared under #ifndef"
        assert len(re.findall(rf"^#define {hook}\(", text, re.M)) == 2, f"{stage}: the hook and its default"
        slots = sorted(set(map(int, re.findall(rf"^#ifdef STAGE_{stage.upper()}_EFFECT_(\d+)$", text, re.M))))
        if f'#include "{EFFECTS_TEMPLATE}" as {hook}' in text:  # the template declares and calls the others
            slots += map(int, re.findall(r"^#ifdef stage_effects_EFFECT_(\d+)$", template, re.M))
        assert slots == list(range(most)), f"{stage}: slots {slots}, the builder names up to {most}"


def test_every_hook_is_declared_before_it_is_called():
    """In a program with every stage in use (GLSL needs a function declared before its call), each
    hook's file, with the prototypes of its effects' functions, comes before the hook's first call."""
    scene = bare()
    for effect in ("ao", "ao_steps", "fog", "glow", "soft_shadows", "orbit_trap", "step_tint", "reflections"):
        scene = scene.with_effect(effect, True)
    scene = scene_from_dict({**scene.to_dict(), "lights": [{"kind": "point", "shadows": True}]}, "<test>")
    lines = fragment_source(scene).text.splitlines()
    body = [i for i, line in enumerate(lines) if not line.startswith("#")]
    for stage in STAGES:
        calls = [i for i in body if f"STAGE_{stage.upper()}(" in lines[i] and "//" not in lines[i].split("STAGE_")[0]]
        returns, _ = signature(stage)
        prototypes = [i for i in body if lines[i].startswith(f"STAGE_{stage.upper()}_SIGNATURE(STAGE_{stage.upper()}_EFFECT_0);")]
        hooks = [i for i, line in enumerate(lines) if line.startswith(f"#define STAGE_{stage.upper()}(")]
        assert calls and prototypes and hooks, stage
        assert prototypes[0] < hooks[0] < calls[0], f"STAGE_{stage.upper()} is called before it is declared"


def test_hooks_without_effects_are_their_defaults():
    assert stage_defines({}) == {}
    text = fragment_source(bare()).text
    for hook in ("#define STAGE_OCCLUSION(h, n) 1.0", "#define STAGE_VISIBILITY(p, n, l, t) 1.0",
                 "#define STAGE_SURFACE_COLOUR(value, h, n) (value)", "#define STAGE_AFTER_HIT(colour, h) (colour)",
                 "#define STAGE_AFTER_FRAME(colour, h) (colour)", "#define STAGE_MARCH_STEP(h, t, d, eps)",
                 "#define STAGE_ORBIT_STEP(orbit, z)"):
        assert re.search(rf"^{re.escape(hook)}\s*$", text, re.M), hook
    assert "_EFFECT_0" not in "".join(line for line in text.splitlines() if not line.startswith(("#", "//")))


def test_two_occlusion_effects_multiply():
    effects = catalog.effects()
    defines = stage_defines({"ao": effects["ao"], "ao_steps": effects["ao_steps"]})
    assert defines == {"STAGE_OCCLUSION_EFFECT_0": "ao_occlusion", "STAGE_OCCLUSION_EFFECT_1": "ao_steps_occlusion"}
    text = fragment_source(bare().with_effect("ao", True).with_effect("ao_steps", True)).text
    assert "#define STAGE_OCCLUSION(h, n) stage_occlusion(h, n)" in text
    assert "#define STAGE_OCCLUSION_CALL(f) value *= f(h, n);" in text
    assert "#define STAGE_OCCLUSION_CALL_1 STAGE_OCCLUSION_CALL(STAGE_OCCLUSION_EFFECT_1)" in text
    assert "#define STAGE_OCCLUSION_CALL_2" in text.splitlines()  # an empty slot calls nothing
    body = [line.strip() for line in text.splitlines() if not line.startswith("#line")]
    start = body.index("float value = 1.0;")
    assert body[start + 1:start + 3] == ["STAGE_OCCLUSION_CALLS", "return value;"]


def test_two_occlusion_effects_darken_more_than_either(renderer):
    """Occlusion multiplies: with both, every pixel is at most as bright as with either one alone."""
    base = bare("menger")
    both, ao, steps = (renderer.render(scene, 48, 32).color for scene in (
        base.with_effect("ao", True).with_effect("ao_steps", True), base.with_effect("ao", True),
        base.with_effect("ao_steps", True)))
    assert (both <= np.minimum(ao, steps) + 1e-6).all()
    assert (both < np.minimum(ao, steps) - 0.01).any()


def test_chains_run_in_file_name_order_and_actions_all_run():
    defines = stage_defines({"zeta": unit("zeta", "after_frame"), "alpha": unit("alpha", "after_frame,march_step")})
    assert defines == {"STAGE_AFTER_FRAME_EFFECT_0": "alpha_after_frame", "STAGE_AFTER_FRAME_EFFECT_1": "zeta_after_frame",
                       "STAGE_MARCH_STEP_EFFECT_0": "alpha_march_step"}


def test_two_surface_colours_too_many_effects_and_unknown_stages_are_refused():
    with pytest.raises(ShaderError, match="both provide surface_colour"):
        stage_defines({"a": unit("a", "surface_colour"), "b": unit("b", "surface_colour")})
    many = {name: unit(name, "after_hit") for name in "abcde"}
    with pytest.raises(ShaderError, match=r"all provide after_hit: shaders/core/stages/after_hit.glsl combines at most 4"):
        stage_defines(many)
    with pytest.raises(ShaderError, match="unknown stage 'sparkle'"):
        stage_defines({"a": unit("a", "sparkle")})


TINT = """\
// @effect stage=after_frame "Test only: multiply the frame by a colour"
uniform vec3 tint_colour; // @param min=0 max=1 default=1,0.5,0.25 "The colour"

vec3 tint_after_frame(vec3 colour, Hit h) {
    return colour * tint_colour;
}
"""


@pytest.fixture
def shaders_with_tint(tmp_path):
    """A copy of shaders/ with one more effect file, as the catalog's folder."""
    folder = tmp_path / "shaders"
    shutil.copytree(shaders_dir(), folder)
    (folder / "effects/tint.glsl").write_text(TINT)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(catalog, "shaders_dir", lambda: folder)
        catalog.reload()
        yield folder
    catalog.reload()


def test_a_new_effect_file_is_usable_with_no_python_change(shaders_with_tint, renderer):
    assert "tint" in catalog.effects()
    plain = bare("menger")
    tinted = plain.with_effect("tint", True)
    source = fragment_source(tinted)
    assert "shaders/effects/tint.glsl" in source.composed.files
    assert "#define STAGE_AFTER_FRAME_EFFECT_0 tint_after_frame" in source.text
    before, after = renderer.render(plain, 48, 32).color, renderer.render(tinted, 48, 32).color
    assert np.abs(after[..., 0] - before[..., 0]).max() < 2 / 255  # red times 1
    assert (after[..., 1:] <= before[..., 1:] + 1e-6).all()           # green and blue darkened
    assert (after[..., 2] < before[..., 2] - 0.05).mean() > 0.5
