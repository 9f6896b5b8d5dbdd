"""Effects hook into declared stages: each effect file says which, the builder writes the hooks, and the
core names no effect (shaders/CONTRACT.md, "An effect file")."""

import re
import shutil

import numpy as np
import pytest

from fractalview.library import catalog
from fractalview.library.declarations import parse_unit
from fractalview.library.paths import shaders_dir
from fractalview.model.scene import scene_from_dict
from fractalview.compose.shader_build import STAGES, ShaderError, fragment_source, stage_defines
from conftest import scene_of

EFFECT_FILES = sorted((shaders_dir() / "effects").glob("*.glsl"))
CORE_CALLERS = ("core/main.glsl", "core/march.glsl", "core/orbit.glsl", "core/lights.glsl")
_HEADER = re.compile(r"^// @effect\b(.*)$", re.M)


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


def hook(defines: dict, stage: str) -> tuple[str, str | None]:
    (key,) = [k for k in defines if k.startswith(f"STAGE_{stage.upper()}(")]
    return key, defines[key]


def _squeeze(params: str) -> str:
    return ", ".join(" ".join(p.split()) for p in params.split(","))


@pytest.mark.parametrize("path", EFFECT_FILES, ids=lambda p: p.stem)
def test_every_effect_declares_known_stages_and_provides_their_functions(path):
    text = path.read_text()
    stages = declared_stages(text)
    assert stages and len(set(stages)) == len(stages)
    for stage in stages:
        assert stage in STAGES, f"{path.name}: unknown stage {stage!r}"
        spec = STAGES[stage]
        found = re.search(rf"^{re.escape(spec.returns)}\s+{path.stem}_{stage}\s*\(([^)]*)\)\s*\{{", text, re.M)
        assert found, f"{path.name} declares {stage} but defines no {spec.returns} {path.stem}_{stage}(...)"
        assert _squeeze(found.group(1)) == _squeeze(spec.params), \
            f"{path.stem}_{stage}({found.group(1)}): the stage's signature is ({spec.params})"


def test_effects_that_replace_the_surface_colour_exclude_each_other():
    replacing = [n for n, u in catalog.effects().items() if "surface_colour" in u.attrs.get("stage", "")]
    assert len(replacing) >= 2  # the shipped ones: orbit trap and iteration count
    for a in replacing:
        for b in replacing:
            if a != b:
                assert b in catalog.effects()[a].attrs.get("excludes", "").split(","), f"{a} must exclude {b}"


@pytest.mark.parametrize("name", CORE_CALLERS)
def test_the_core_names_no_effect(name):
    text = (shaders_dir() / name).read_text()
    assert not re.search(r"FX_|HAS_SHADOWS|HAS_SURFACE", text)
    for effect in catalog.effects():
        assert not re.search(rf"\b{effect}(_\w+)?\b", text), f"{name} names the effect {effect}"


def test_every_stage_is_called_by_the_core():
    core = "".join((shaders_dir() / name).read_text() for name in CORE_CALLERS)
    for stage in STAGES:
        assert f"STAGE_{stage.upper()}(" in core, f"nothing in the core calls the {stage} stage"


def test_every_hook_is_declared_before_it_is_called():
    """In a program with every stage in use (GLSL needs a function declared before its call), each
    hook's first call comes after the effects' files or after the prototypes the builder writes."""
    scene = bare()
    for effect in ("ao", "ao_steps", "fog", "glow", "soft_shadows", "orbit_trap", "step_tint", "reflections"):
        scene = scene.with_effect(effect, True)
    scene = scene_from_dict({**scene.to_dict(), "lights": [{"kind": "point", "shadows": True}]}, "<test>")
    lines = fragment_source(scene).text.splitlines()
    body = [i for i, line in enumerate(lines) if not line.startswith("#")]
    first_effect = min(i for i, line in enumerate(lines) if re.match(r"uniform \w+ (ao|fog|glow)_", line))
    for stage in STAGES:
        calls = [i for i in body if f"STAGE_{stage.upper()}(" in lines[i]]
        prototypes = [i for i in body if lines[i].strip() == f"STAGE_{stage.upper()}_PROTOTYPES"]
        assert calls, stage
        assert calls[0] > first_effect or (prototypes and prototypes[0] < calls[0]), \
            f"STAGE_{stage.upper()} is called before anything declares its effects' functions"


def test_hooks_without_effects_are_the_identity():
    defines = stage_defines({})
    assert hook(defines, "occlusion") == ("STAGE_OCCLUSION(h, n)", "1.0")
    assert hook(defines, "visibility") == ("STAGE_VISIBILITY(p, n, l, t)", "1.0")
    assert hook(defines, "surface_colour") == ("STAGE_SURFACE_COLOUR(value, h, n)", "(value)")
    assert hook(defines, "after_hit") == ("STAGE_AFTER_HIT(colour, h)", "(colour)")
    assert hook(defines, "after_frame") == ("STAGE_AFTER_FRAME(colour, h)", "(colour)")
    assert hook(defines, "march_step") == ("STAGE_MARCH_STEP(h, t, d, eps)", None)
    assert hook(defines, "orbit_step") == ("STAGE_ORBIT_STEP(orbit, z)", None)
    assert all(defines[f"STAGE_{stage.upper()}_PROTOTYPES"] is None for stage in STAGES)


def test_two_occlusion_effects_multiply():
    effects = catalog.effects()
    defines = stage_defines({"ao": effects["ao"], "ao_steps": effects["ao_steps"]})
    assert hook(defines, "occlusion")[1] == "(1.0 * ao_occlusion(h, n) * ao_steps_occlusion(h, n))"
    text = fragment_source(bare().with_effect("ao", True).with_effect("ao_steps", True)).text
    assert "#define STAGE_OCCLUSION(h, n) (1.0 * ao_occlusion(h, n) * ao_steps_occlusion(h, n))" in text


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
    assert hook(defines, "after_frame")[1] == "zeta_after_frame(alpha_after_frame(colour, h), h)"
    assert hook(defines, "march_step")[1] == "{ alpha_march_step(h, t, d, eps); }"
    assert defines["STAGE_MARCH_STEP_PROTOTYPES"] == "void alpha_march_step(inout Hit h, real t, real d, real eps);"
    assert defines["STAGE_AFTER_FRAME_PROTOTYPES"] == ("vec3 alpha_after_frame(vec3 colour, Hit h); "
                                                       "vec3 zeta_after_frame(vec3 colour, Hit h);")


def test_two_surface_colours_and_unknown_stages_are_refused():
    with pytest.raises(ShaderError, match="both provide surface_colour"):
        stage_defines({"a": unit("a", "surface_colour"), "b": unit("b", "surface_colour")})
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
    assert "#define STAGE_AFTER_FRAME(colour, h) tint_after_frame(colour, h)" in source.text
    before, after = renderer.render(plain, 48, 32).color, renderer.render(tinted, 48, 32).color
    assert np.abs(after[..., 0] - before[..., 0]).max() < 2 / 255  # red times 1
    assert (after[..., 1:] <= before[..., 1:] + 1e-6).all()           # green and blue darkened
    assert (after[..., 2] < before[..., 2] - 0.05).mean() > 0.5
