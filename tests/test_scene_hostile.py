"""Hostile and careless input (issue 9): every problem is a SceneError in one short, printable line that
names the source and the key; no OverflowError, KeyError, TypeError or RecursionError gets out."""

import copy
import dataclasses
import pickle

import numpy as np
import pytest

from fractalview.library import catalog
from fractalview.library.declarations import Param, ValueProblem
from fractalview.messages import NAME_WIDTH, shown_name
from fractalview.library.paths import scenes_dir
from fractalview.model.scene import SceneError, scene_from_dict
from fractalview.model.scene_io import load_scene, scene_from_toml, scene_to_toml

MINIMAL = 'fractal = "mandelbulb"\n'
HUGE = "1" + "0" * 400  # an integer no float can hold
# A newline, an escape sequence, NUL, a right-to-left override, and too long to show whole.
HOSTILE = "a\nforged: line\x1b[31m\x00\u202e" + "z" * 1000
SHOWN = "'a\\nforged: line\\x1b[31m\\x00\\u202e"  # how a message starts to show it


def refused(call, *names: str) -> str:
    """The message of the SceneError that `call` raises, checked for shape: one line, printable, short,
    naming each of `names`."""
    with pytest.raises(SceneError) as info:
        call()
    message = str(info.value)
    assert message.isprintable(), repr(message)  # no newline, escape, NUL or other control character
    assert len(message) < 500, message[:600]
    for name in names:
        assert name in message, (name, message)
    return message


def refused_toml(text: str, *names: str) -> str:
    return refused(lambda: scene_from_toml(text, "m.toml"), "m.toml", *names)


def plain_scene(**tables):
    return scene_from_dict({"fractal": "mandelbulb", **tables}, "m.toml")


@pytest.fixture(scope="module")
def hybrid():
    return load_scene(scenes_dir() / "hybrid_mandelbox_mandelbulb.toml")


# --- 1. integers beyond float range ---------------------------------------------------------------------

@pytest.mark.parametrize("table, key", [
    ("[params]\npower = {n}", "[params] power"),
    ("[params]\npower = -{n}", "[params] power"),
    ("[params]\niterations = {n}", "[params] iterations"),
    ("[camera]\nposition = [{n}, 0, 0]", "[camera] position"),
    ("[lighting]\nsun_colour = [0, 0, {n}]", "[lighting] sun_colour"),
    ("[quality]\nmax_steps = {n}", "[quality] max_steps"),
    ("[effects]\nao = {{ samples = {n} }}", "[ao] samples"),
])
def test_an_integer_beyond_float_range_is_out_of_range(table, key):
    message = refused_toml(MINIMAL + table.format(n=HUGE), key, "out of range")
    assert "0" * 50 not in message  # the number is described, not printed


def test_a_huge_integer_within_float_range_is_not_printed_whole():
    message = refused_toml(MINIMAL + "[params]\niterations = 1" + "0" * 300, "[params] iterations", "maximum")
    assert "0" * 50 not in message


def test_param_check_refuses_a_huge_integer_as_a_value_problem():
    for value in (10 ** 400, -(10 ** 400), 10 ** 5000):  # 5000 digits: past int's repr limit too
        with pytest.raises(ValueProblem, match="out of range"):
            Param("k", "float", 1.0).check(value)
        with pytest.raises(ValueProblem, match="out of range"):
            Param("v", "vec3", (0.0, 0.0, 0.0)).check([0, value, 0])


# --- 2. user-supplied names and values in messages --------------------------------------------------------

@pytest.mark.parametrize("where, data, names", [
    ("top-level key", {HOSTILE: 1}, ()),
    ("params key", {"params": {HOSTILE: 1}}, ("[params]",)),
    ("camera key", {"camera": {HOSTILE: 1}}, ("[camera]",)),
    ("effect name", {"effects": {HOSTILE: {}}}, ("[effects]",)),
    ("effect key", {"effects": {"ao": {HOSTILE: 1}}}, ("[ao]",)),
    ("hybrid key", {"fractal": "mandelbox", "hybrid": {"formula": "mandelbulb", HOSTILE: 1}}, ("[hybrid]",)),
    ("hybrid.params key", {"fractal": "mandelbox", "hybrid": {"formula": "mandelbulb", "params": {HOSTILE: 1}}},
     ("[hybrid.params]",)),
    ("hybrid formula", {"fractal": "mandelbox", "hybrid": {"formula": HOSTILE}}, ("[hybrid] formula",)),
    ("fractal name", {"fractal": HOSTILE}, ("fractal",)),
])
def test_a_hostile_name_is_quoted_and_escaped(where, data, names):
    message = refused(lambda: scene_from_dict({"fractal": "mandelbulb", **data}, "m.toml"), "m.toml", *names)
    assert SHOWN in message and "z" * 100 not in message, where


def test_a_hostile_name_from_toml_is_escaped():
    refused_toml(MINIMAL + '[params]\n"a\\nb\\u001b[2J" = 1', "[params] 'a\\nb\\x1b[2J': unknown key")


def test_a_50_megabyte_key_is_cut():
    key = "k" * 50_000_000
    message = refused(lambda: plain_scene(params={key: 1}), "[params] 'kkkk", "...: unknown key")
    assert len(message) < 300


def test_a_hostile_source_stays_on_one_line():
    refused(lambda: scene_from_dict({"fractal": "nope"}, "evil\nname.toml"), "evil\\nname.toml", "fractal")


def test_a_value_whose_repr_spans_lines_is_shown_on_one():
    refused(lambda: plain_scene(camera={"position": np.zeros((3, 3))}), "[camera] position: expected a list of 3")


def test_a_deeply_nested_value_does_not_recurse():
    value = []
    for _ in range(200_000):  # the builtin repr of this raises RecursionError
        value = [value]
    refused(lambda: plain_scene(params={"power": value}), "[params] power: expected a number")
    refused(lambda: plain_scene(camera={"up": [0, value, 0]}), "[camera] up: expected a number")


def test_a_value_whose_repr_fails_is_still_refused_in_one_line():
    class Nasty:
        def __repr__(self):
            raise RuntimeError("no")

    refused(lambda: plain_scene(params={"power": Nasty()}), "[params] power: expected a number")


def test_shown_name():
    assert shown_name("powr") == "'powr'"
    assert shown_name("a\nb\x00") == "'a\\nb\\x00'"
    long = shown_name("x" * 1000)
    assert long.endswith("...") and len(long) <= NAME_WIDTH + 5
    escaped = shown_name("\x00" * 1000)
    assert escaped.isprintable() and escaped.endswith("...") and len(escaped) <= NAME_WIDTH + 5
    assert shown_name(3) == "3" and shown_name(("a\n",)) == "('a\\n',)"


# --- 3. a hybrid of a formula with itself -----------------------------------------------------------------

@pytest.mark.parametrize("formula, key", [("mandelbulb", "power"), ("mandelbox", "scale")])
def test_a_hybrid_of_a_formula_with_itself_gives_each_slot_its_own_parameters(formula, key):
    scene = scene_from_toml(f'fractal = "{formula}"\n[hybrid]\nformula = "{formula}"\n', "m.toml")
    edited = scene.edited("hybrid.slots[1].params", key, 2.5)
    assert edited.hybrid["slots"][1]["params"][key] == 2.5 and edited.params[key] == scene.params[key] != 2.5


# --- 4. camera values too large to square -------------------------------------------------------------------

@pytest.mark.parametrize("key, value", [
    ("position", [1e300, 0.0, 0.0]),
    ("position", [0.0, -1e200, 0.0]),
    ("target", [1e300, 1e300, 1e300]),
    ("up", [0.0, 0.0, 1e300]),
])
def test_camera_values_too_large_are_refused_for_what_they_are(key, value):
    message = refused_toml(MINIMAL + f"[camera]\n{key} = {value}\n", f"[camera] {key}", "imum", "1e+16")
    assert "parallel" not in message


def test_camera_values_at_the_bounds_pass_their_checks():
    scene = plain_scene(camera={"position": [1e16, 0, 0], "target": [-1e16, 1e16, 0], "up": [0, 0, 1e16]})
    assert scene.camera["position"] == (1e16, 0.0, 0.0)
    refused(lambda: scene.with_camera(up=(1e17, 0, 0)), "<edit>: [camera] up", "maximum")


# --- 5. misuse of the Python API ------------------------------------------------------------------------------

@pytest.mark.parametrize("call, names", [
    (lambda s: s.edited("nope", "power", 1.0), ("<edit>: 'nope': unknown section", "params")),
    (lambda s: s.edited(HOSTILE, "power", 1.0), ("<edit>: " + SHOWN,)),
    (lambda s: s.edited(["params"], "power", 1.0), ("<edit>: ['params']: unknown section",)),
    (lambda s: s.edited(None, "power", 1.0), ("<edit>: None: unknown section",)),
    (lambda s: s.edited("fractal", "name", "menger"), ("<edit>: fractal", "with_fractal")),
    (lambda s: s.edited("params", ["power"], 3.0), ("<edit>: [params] ['power']",)),
    (lambda s: s.edited("params", HOSTILE, 3.0), ("<edit>: [params] " + SHOWN,)),
    (lambda s: s.edited("params", "power", 10 ** 400), ("<edit>: [params] power: out of range",)),
    (lambda s: s.with_effect("bloom", True), ("<edit>: [effects] 'bloom': unknown effect",)),
    (lambda s: s.with_effect("bloom", False), ("<edit>: [effects] 'bloom': unknown effect",)),
    (lambda s: s.with_effect(["ao"], True), ("<edit>: [effects] ['ao']: unknown effect",)),
    (lambda s: s.with_effect("ao", "off"), ("<edit>: [effects] ao", "true or false")),
    (lambda s: s.with_fractal(HOSTILE), ("<edit>: fractal: unknown fractal " + SHOWN,)),
    (lambda s: s.with_camera(**{HOSTILE: 1.0}), ("<edit>: [camera] " + SHOWN, "unknown key")),
    (lambda s: s.with_camera(position=(1e300, 0, 0)), ("<edit>: [camera] position", "maximum")),
])
def test_api_misuse_is_a_scene_error(call, names):
    refused(lambda: call(plain_scene()), *names)


@pytest.mark.parametrize("data", [None, [("fractal", "mandelbulb")], "fractal = 'mandelbulb'"])
def test_scene_from_dict_wants_a_table(data):
    refused(lambda: scene_from_dict(data, "m.toml"), "m.toml: expected a table")


def test_hybrid_edits_need_a_hybrid(hybrid):
    plain = hybrid.with_fractal("mandelbulb")
    refused(lambda: plain.edited("hybrid", "bound", 3.0), "<edit>: [hybrid]", "no hybrid")
    refused(lambda: plain.edited("hybrid.slots[1].params", "power", 3.0), "<edit>: [hybrid.slots[1].params]", "no hybrid")
    assert hybrid.edited("hybrid", "bound", 3.0).hybrid["bound"] == 3.0
    assert hybrid.edited("hybrid.slots[1].params", "power", 6.0).hybrid["slots"][1]["params"]["power"] == 6.0
    assert hybrid.with_effect("ao", 1).effects["ao"] == catalog.effects()["ao"].defaults()


# --- 6. a Scene is immutable for real -------------------------------------------------------------------------

def mutations(scene):
    """Every way of changing a Scene's tables in place that plain dicts would allow."""
    return {
        "params[power] =": lambda: scene.params.__setitem__("power", float("nan")),
        "del params[power]": lambda: scene.params.__delitem__("power"),
        "params.update": lambda: scene.params.update(power=3.0),
        "params.setdefault": lambda: scene.params.setdefault("x", 1),
        "params.pop": lambda: scene.params.pop("power"),
        "params.clear": lambda: scene.params.clear(),
        "camera[position] =": lambda: scene.camera.__setitem__("position", (0.0, 0.0, 0.0)),
        "lighting[ambient] =": lambda: scene.lighting.__setitem__("ambient", -1.0),
        "colouring[cycles] =": lambda: scene.colouring.__setitem__("cycles", 0.0),
        "quality[aa] =": lambda: scene.quality.__setitem__("aa", 0),
        "effects[fog] =": lambda: scene.effects.__setitem__("fog", {}),
        "effects[ao][samples] =": lambda: scene.effects["ao"].__setitem__("samples", 0),
        "effects.pop": lambda: scene.effects.pop("ao"),
        "hybrid[bound] =": lambda: scene.hybrid.__setitem__("bound", -1.0),
        "hybrid[params][power] =": lambda: scene.hybrid["slots"][1]["params"].__setitem__("power", float("nan")),
        "hybrid[params].update": lambda: scene.hybrid["slots"][1]["params"].update(power=1.0),
    }


@pytest.fixture(scope="module")
def full(hybrid):
    return hybrid.with_effect("ao", True)


@pytest.mark.parametrize("how", list(mutations(None)))
def test_a_scene_cannot_be_changed_in_place(full, how):
    before = full.to_dict()
    with pytest.raises((TypeError, AttributeError)):
        mutations(full)[how]()
    assert full.to_dict() == before


def test_a_scene_keeps_no_reference_to_the_dicts_it_was_built_from():
    params = {"power": 8.0, "iterations": 12, "bailout": 2.0, "julia": False, "julia_c": (0.0, 0.0, 0.0)}
    scene = dataclasses.replace(plain_scene(), params=params)
    params["power"] = float("nan")
    assert scene.params["power"] == 8.0
    with pytest.raises(TypeError):
        scene.params["power"] = 3.0
    with pytest.raises(AttributeError):
        scene.params = params
    with pytest.raises(AttributeError):
        scene.params._data = params


def test_a_scene_pickles_copies_and_compares_with_plain_dicts(full):
    for other in (pickle.loads(pickle.dumps(full)), copy.deepcopy(full), copy.copy(full)):
        assert other == full and hash(other) == hash(full)
        with pytest.raises(TypeError):
            other.hybrid["slots"][1]["params"]["power"] = 1.0
    assert full.params == dict(full.params) and dict(full.params) == full.params
    assert full.effects == {name: dict(values) for name, values in full.effects.items()}
    assert {**full.camera, "fov": 30.0}["fov"] == 30.0


def test_to_dict_is_still_plain_and_mutable(full):
    data = full.to_dict()
    for table in (data["params"], data["camera"], data["effects"], data["effects"]["ao"], data["hybrid"],
                  data["hybrid"]["slots"][1], data["hybrid"]["slots"][1]["params"]):
        assert type(table) is dict
    data["params"]["iterations"] = 3
    assert full.params["iterations"] != 3
    assert scene_from_toml(scene_to_toml(full), "x") == full
