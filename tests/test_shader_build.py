"""Effects on demand: the composed source holds exactly what the scene asks for."""

import re

import pytest

from fractalview.library import catalog
from fractalview.compose.shader_build import effect_stages, fragment_source
from conftest import scene_of


def bare(name="mandelbulb"):
    scene = scene_of(name)
    for effect in list(scene.effects):
        scene = scene.with_effect(effect, False)
    return scene


def test_no_shadow_marching_without_shadows():
    text = fragment_source(bare()).text
    assert "shadow_march" not in text and "light_visibility" not in text
    with_soft = fragment_source(bare().with_effect("soft_shadows", True)).text
    assert "float shadow_march(" in with_soft and "soft_shadows_k" in with_soft


@pytest.mark.parametrize("effect", list(catalog.effects()))
def test_each_effect_changes_the_source_and_only_when_on(effect):
    off = fragment_source(bare())
    on = fragment_source(bare().with_effect(effect, True))
    assert on.key != off.key
    marker = f"shaders/effects/{effect}.glsl"
    assert marker in on.composed.files and marker not in off.composed.files
    for param in catalog.effects()[effect].params:
        assert param.uniform in on.text and param.uniform not in off.text


def test_slider_values_do_not_change_the_source():
    scene = scene_of("mandelbulb")
    moved = scene.edited("params", "power", 3.5).edited("lighting", "ambient", 0.9)
    moved = moved.with_camera(position=(0.5, 2.0, 2.0))
    assert fragment_source(moved).key == fragment_source(scene).key


def test_normal_estimator_is_compile_time():
    tetra = fragment_source(bare())
    central = fragment_source(bare().edited("quality", "normals", "central"))
    assert "QUALITY_NORMALS_TETRA" in tetra.defines and "QUALITY_NORMALS_CENTRAL" in central.defines
    assert tetra.key != central.key


def test_every_effect_is_wired_into_its_stage_hooks():
    for name, unit in catalog.effects().items():
        stages = effect_stages(unit)
        assert stages, f"{name} declares no stage: nothing would ever call it"
        source = fragment_source(bare().with_effect(name, True))
        text = source.text
        for stage in stages:
            assert re.search(rf"^#define STAGE_{stage.upper()}_EFFECT_0 {name}_{stage}$", text, re.M), \
                f"{name} is never called at {stage}"
            if f"shaders/core/stages/{stage}.glsl" not in source.composed.files:
                continue  # a stage of what the scene does not have (light_visibility without lights)
            assert re.search(rf"^#define STAGE_{stage.upper()}\(.*\) stage_{stage}\(|"
                             rf"^#define STAGE_{stage.upper()}\(.*\) STAGE_{stage.upper()}_EFFECT_0\(", text, re.M), \
                f"the {stage} hook does not call its effects"


def test_only_the_scenes_fractal_is_compiled():
    text_files = fragment_source(bare("menger")).composed.files
    assert "shaders/fractals/menger.glsl" in text_files
    assert not any(f.startswith("shaders/fractals/") and "menger" not in f for f in text_files)
