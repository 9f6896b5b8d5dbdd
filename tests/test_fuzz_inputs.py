"""Property-based fuzzing of every input boundary (hypothesis): each input is either accepted and works,
or refused in one clean line; no other exception ever escapes.

Scenes are drawn from the declarations, so that most of them are nearly valid and reach the renderer:
start from a shipped scene, then set a few keys of any section to values made for the key's declared
type and range (inside, on and past its edges), to arbitrary TOML values, or add keys nobody declared.
Each is loaded from a file and from a PNG's text chunk; an accepted scene must render a finite image.
"""

from __future__ import annotations

import io
import os
import string

import numpy as np
import pytest
import tomli_w
from hypothesis import HealthCheck, given, settings, strategies as st
from PIL import Image, PngImagePlugin

import fractalview
from fractalview.library import catalog
from fractalview.model import palettes
from fractalview.explorer import bookmarks as bookmarks_module
from fractalview.compose.hybrid_build import slot_unit
from fractalview.explorer import settings as explorer_settings
from fractalview.model.scene import HYBRID, SceneError
from fractalview.model.sections import CAMERA, SHADER_SECTIONS, section_params
from fractalview.model.scene_io import PNG_SCENE_KEY
from conftest import assert_finite_frame, scene_of

CASES = settings(max_examples=int(os.environ.get("FRACTALVIEW_FUZZ_CASES", 200)), deadline=None,
                 suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
TRIED = {"accepted": 0, "refused": 0}


@pytest.fixture(scope="module", autouse=True)
def both_outcomes_reached():
    """Once the module's fuzzing is over: it reached both the renderer and the refusals (the count is
    printed with pytest -s, for the record)."""
    yield
    if sum(TRIED.values()):
        print(f"\nfuzzed inputs: {TRIED['accepted']} accepted, {TRIED['refused']} refused")
        assert TRIED["accepted"] > 0 and TRIED["refused"] > 0, TRIED

# --- values -------------------------------------------------------------------------------------------

NAMES = st.text(st.characters(codec="utf-8", exclude_categories=("Cs",)), max_size=12) | st.sampled_from(
    ["", "a\nb", "\x1b[31mred", "nul\x00here", "x" * 300])
SCALARS = (st.booleans() | st.integers() | st.integers(min_value=10**300, max_value=10**400) | st.floats()
           | NAMES)
TOML_VALUES = st.recursive(SCALARS, lambda inner: st.lists(inner, max_size=4)
                           | st.dictionaries(NAMES, inner, max_size=3), max_leaves=8)


def number_for(param, hostile: bool) -> st.SearchStrategy:
    """Numbers inside a declared range; when hostile, also on its edges, just past them, and far off."""
    lo = -1e6 if param.min is None else param.min
    hi = 1e6 if param.max is None else param.max
    inside = st.floats(lo, hi, allow_nan=False)
    edges = [lo, hi, lo - 1, hi + 1, lo - 1e-9, hi + 1e-9, 0, -0.0, 1e308, -1e308, 10**400]
    if param.type == "int":
        inside = st.integers(int(lo), int(hi))
        edges = [int(e) if isinstance(e, float) and abs(e) < 1e18 else e for e in edges]
    if not hostile:
        return inside
    return st.one_of(inside, st.sampled_from(edges), st.sampled_from([float("nan"), float("inf"), -float("inf")]))


def value_for(param, hostile: bool) -> st.SearchStrategy:
    """A value made for the key's declaration; when hostile, of any shape as often as of its own."""
    if param.type == "bool":
        made = st.booleans()
    elif param.type == "palette":  # a name, or stops (in order when not hostile)
        stop = st.tuples(st.floats(0.0, 1.0), st.tuples(*[st.floats(0.0, 1.0)] * 3))
        made = st.sampled_from(palettes.known()) | st.lists(stop, min_size=2, max_size=palettes.MAX_STOPS).map(
            lambda stops: sorted(stops, key=lambda s: s[0]) if not hostile else stops)
    elif param.choices:
        made = st.sampled_from(param.choices)
    elif param.type == "vec3":
        made = st.lists(number_for(param, hostile), min_size=3, max_size=5 if hostile else 3)
    else:
        made = number_for(param, hostile)
    return made | TOML_VALUES if hostile else made


def table_edits(params, hostile: bool) -> st.SearchStrategy:
    """A few declared keys set to values for them; when hostile, also keys nobody declared."""
    undeclared = st.tuples(NAMES, TOML_VALUES)
    if not params:
        return st.lists(undeclared, max_size=3) if hostile else st.just([])
    declared = st.sampled_from(params).flatmap(lambda p: st.tuples(st.just(p.key), value_for(p, hostile)))
    return st.lists(declared | undeclared if hostile else declared, max_size=3)


@st.composite
def scene_data(draw) -> dict:
    """A shipped scene with one to three sections edited: half the time with values made to fit their
    declarations (most of those reach the renderer), half the time hostile."""
    fractals, effects = catalog.fractals(), catalog.effects()
    hostile = draw(st.booleans())
    pick = st.sampled_from(sorted(fractals))
    data = scene_of(draw(pick | st.just("hybrid_mandelbox_mandelbulb"))).to_dict()
    for _ in range(draw(st.integers(1, 3))):
        where = draw(st.sampled_from(["fractal", "params", "camera", "effects", "hybrid"] + list(SHADER_SECTIONS)
                                     + (["top"] if hostile else [])))
        if where == "fractal":
            data["fractal"] = draw(pick | TOML_VALUES if hostile else pick)
            data["params"] = {}
        elif where == "params":
            params = fractals[data["fractal"]].params if _known(data.get("fractal"), fractals) else ()
            _apply(data, "params", draw(table_edits(params, hostile)))
        elif where in ("camera",) + SHADER_SECTIONS:
            params = CAMERA.params if where == "camera" else section_params(where)
            _apply(data, where, draw(table_edits(params, hostile)))
        elif where == "effects":
            name = draw(st.sampled_from(sorted(effects)) | NAMES if hostile else st.sampled_from(sorted(effects)))
            choice = draw(st.sampled_from(["table", True, False] + (["junk"] if hostile else [])))
            if choice == "table":
                data["effects"][name] = {}
                known = effects[name].params if _known(name, effects) else ()
                _apply(data["effects"], name, draw(table_edits(known, hostile)))
            else:
                data["effects"][name] = draw(TOML_VALUES) if choice == "junk" else choice
        elif where == "hybrid":
            _apply(data, HYBRID, draw(table_edits(catalog.sections()[HYBRID].params, hostile)))
            hybrid = data[HYBRID]
            slots = hybrid.setdefault("slots", [{}, {"formula": "mandelbulb"}])
            if not isinstance(slots, list) or not slots:
                slots = hybrid["slots"] = [{}, {"formula": "mandelbulb"}]
            if draw(st.booleans()):  # another slot, or one fewer
                slots.append({"formula": draw(pick | NAMES if hostile else pick)}) if len(slots) < 7 else slots.pop()
            k = draw(st.integers(0, len(slots) - 1))
            slot = slots[k] if isinstance(slots[k], dict) else {}
            slots[k] = slot
            _apply({"slot": slot}, "slot", draw(table_edits(slot_unit().params, hostile)))
            formula = slot.get("formula")
            if k > 0:
                slot["params"] = {}
                known = fractals[formula].params if _known(formula, fractals) else ()
                _apply(slot, "params", draw(table_edits(known, hostile)))
        else:
            data[draw(NAMES)] = draw(TOML_VALUES)
    return data


def _known(name, units: dict) -> bool:
    return isinstance(name, str) and name in units


def _apply(data: dict, section: str, edits) -> None:
    table = data.get(section)
    if not isinstance(table, dict):
        table = data[section] = {}
    for key, value in edits:
        table[key] = value


# --- what a refusal must look like -------------------------------------------------------------------


def assert_one_clean_line(message: str) -> None:
    assert message and len(message) < 2000, f"{len(message)} characters"
    assert not any(ord(c) < 32 or 0x7F <= ord(c) < 0xA0 for c in message), f"control characters in {message!r}"


def loaded_or_refused(load):
    """The Scene that `load` returns, or None after a clean SceneError."""
    try:
        scene = load()
    except SceneError as exc:
        assert_one_clean_line(str(exc))
        TRIED["refused"] += 1
        return None
    TRIED["accepted"] += 1
    return scene


def png_with_text(text: str) -> bytes:
    info = PngImagePlugin.PngInfo()
    info.add_itxt(PNG_SCENE_KEY, text)
    buffer = io.BytesIO()
    Image.new("RGB", (2, 2)).save(buffer, format="PNG", pnginfo=info)
    return buffer.getvalue()


# --- scenes ----------------------------------------------------------------------------------------------


@CASES
@given(data=scene_data(), as_png=st.booleans())
def test_scene_files_load_and_render_or_are_refused_in_one_line(renderer, tmp_path_factory, data, as_png):
    text = tomli_w.dumps(data)
    path = tmp_path_factory.mktemp("fuzz") / ("scene.png" if as_png else "scene.toml")
    path.write_bytes(png_with_text(text) if as_png else text.encode())
    scene = loaded_or_refused(lambda: fractalview.load_scene(path))
    if scene is not None:
        assert_finite_frame(renderer.render(scene, 6, 4))
        assert fractalview.load_scene(path) == scene  # the same file, the same scene


@CASES
@given(raw=st.binary(max_size=300) | st.text(string.printable + "[]{}=\"'.\x00\x1b", max_size=300).map(str.encode),
       prefix=st.sampled_from([b"", b"\x89PNG\r\n\x1a\n", b'fractal = "menger"\n', b"\xef\xbb\xbf"]))
def test_arbitrary_bytes_are_a_scene_or_one_line(tmp_path_factory, raw, prefix):
    path = tmp_path_factory.mktemp("fuzz") / "scene.toml"
    path.write_bytes(prefix + raw)
    loaded_or_refused(lambda: fractalview.load_scene(path))


@CASES
@given(text=st.text(max_size=200) | st.sampled_from(["\x00", "~nosuchuser/a.toml", "/dev/null", "/", "."]))
def test_a_typed_or_dropped_path_is_a_scene_or_one_line(text):
    """What the explorer's open field and a file dropped on its window hand to the loader."""
    from fractalview.explorer.state import user_path

    loaded_or_refused(lambda: fractalview.load_scene(user_path(text)))


# --- the explorer's other inputs -------------------------------------------------------------------------


@CASES
@given(data=st.dictionaries(NAMES, TOML_VALUES, max_size=3)
       | st.builds(lambda entries: {"bookmark": entries},
                   st.lists(st.fixed_dictionaries({"name": TOML_VALUES, "fractal": TOML_VALUES,
                                                   "camera": st.fixed_dictionaries(
                                                       {p.key: value_for(p, True) for p in CAMERA.params})}),
                            max_size=3)),
       raw=st.none() | st.binary(max_size=100))
def test_a_bookmarks_file_is_read_or_reported_in_one_line(tmp_path_factory, data, raw):
    path = tmp_path_factory.mktemp("fuzz") / "bookmarks.toml"
    path.write_bytes(raw if raw is not None else tomli_w.dumps(data).encode())
    marks = bookmarks_module.Bookmarks(path)
    if marks.problem:
        assert_one_clean_line(marks.problem)
    for mark in marks.items:  # what was kept is usable: a valid camera for a scene
        scene_of("menger").with_camera(**mark.camera)
        assert_one_clean_line(mark.name)


VARIABLES = ("FRACTALVIEW_SCREENSHOTS", "FRACTALVIEW_WINDOW", "FRACTALVIEW_BUDGET_MS", "FRACTALVIEW_SAMPLES",
             "FRACTALVIEW_BOOKMARKS", "FRACTALVIEW_FRAME_LOG", "FRACTALVIEW_UI_MAP", "XDG_DATA_HOME")


@CASES
@given(env=st.dictionaries(st.sampled_from(VARIABLES), st.text(st.characters(exclude_characters="\x00",
                                                                              exclude_categories=("Cs",)))
                           | st.sampled_from(["1e999", "nan", "-0", "64x64", "16385x64", "9" * 5000, "1_0"])))
def test_environment_settings_are_taken_or_refused_in_one_line(env):
    try:
        config = explorer_settings.from_environment(env)
    except SceneError as exc:
        assert_one_clean_line(str(exc))
        return
    assert 64 <= config.window[0] <= 16384 and 5e-3 <= config.budget_s <= 1.0 and 1 <= config.samples <= 256
    assert np.isfinite(config.budget_s)
