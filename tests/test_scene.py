"""Scene validation, defaults and round trips (TOML and PNG), without GL."""

import numpy as np
import pytest

from fractalview.library import catalog
from fractalview.outputs.image_io import save_png
from fractalview.model.scene import SceneError, scene_from_dict
from fractalview.model.scene_io import load_scene, save_scene, scene_from_toml, scene_to_toml
from conftest import ROOT, fractal_names, scene_of

MINIMAL = 'fractal = "mandelbulb"\n'


def test_omitted_values_take_declared_defaults():
    scene = scene_from_toml(MINIMAL, "m.toml")
    assert scene.params == catalog.fractals()["mandelbulb"].defaults()
    assert scene.effects == {}
    assert scene.quality["normals"] == "tetra" and scene.quality["aa"] == 1
    assert scene.camera["fov"] == 45.0


@pytest.mark.parametrize("text, message", [
    ('fractal = "nope"', r"m.toml: fractal: unknown fractal 'nope' \(known: .*mandelbulb"),
    ('fractal = 3', r"m.toml: fractal: expected the name of a fractal"),
    ('colour = 1\n' + MINIMAL, r"m.toml: 'colour': unknown key"),
    (MINIMAL + '[params]\npowr = 3', r"m.toml: \[params\] 'powr': unknown key \(known: power"),
    (MINIMAL + '[params]\npower = "8"', r"m.toml: \[params\] power: expected a number"),
    (MINIMAL + '[params]\npower = 99.0', r"m.toml: \[params\] power: 99.0 is above the maximum 16"),
    (MINIMAL + '[params]\npower = nan', r"m.toml: \[params\] power: expected a finite number"),
    (MINIMAL + '[params]\npower = inf', r"m.toml: \[params\] power: expected a finite number"),
    (MINIMAL + '[camera]\nposition = [0, 0]', r"m.toml: \[camera\] position: expected a list of 3"),
    (MINIMAL + '[camera]\nposition = [0, 0, 0]', r"m.toml: \[camera\] target: must differ from the position"),
    (MINIMAL + '[camera]\nup = [0, 0, 1]\nposition = [0, 0, 3]', r"\[camera\] up: must not be parallel"),
    (MINIMAL + '[camera]\nfov = 180', r"\[camera\] fov: 180.0 is above the maximum 170"),
    (MINIMAL + '[quality]\nnormals = "sobel"', r"\[quality\] normals: expected one of tetra, central"),
    (MINIMAL + '[quality]\nmax_steps = 10.5', r"\[quality\] max_steps: expected a whole number"),
    (MINIMAL + '[effects]\nbloom = {}', r"\[effects\] 'bloom': unknown effect"),
    (MINIMAL + '[effects]\nao = { samples = 0 }', r"\[ao\] samples: 0 is below the minimum 1"),
    (MINIMAL + '[effects]\nao = 3', r"\[effects\] ao: expected a table"),
    (MINIMAL + '[effects]\nsoft_shadows = {}\nhard_shadows = {}', r"cannot be combined with"),
    (MINIMAL + 'params = 3', r"m.toml: \[params\]: expected a table"),
    ('fractal = "mandelbulb"\n[params\n', r"m.toml: malformed TOML"),
])
def test_bad_scenes_give_one_line_naming_file_and_key(text, message):
    with pytest.raises(SceneError, match=message) as info:
        scene_from_toml(text, "m.toml")
    assert "\n" not in str(info.value)


@pytest.mark.parametrize("name", fractal_names())
def test_every_scene_round_trips_through_toml(name, tmp_path):
    scene = scene_of(name)
    path = save_scene(scene, tmp_path / "s.toml")
    assert load_scene(path) == scene
    assert scene_from_toml(scene_to_toml(scene), "x") == scene


def test_save_never_replaces_silently(tmp_path):
    scene = scene_from_toml(MINIMAL, "m")
    path = tmp_path / "s.toml"
    path.write_text("precious")
    with pytest.raises(Exception, match="already exists"):
        save_scene(scene, path)
    assert path.read_text() == "precious"
    save_scene(scene, path, overwrite=True)
    assert load_scene(path) == scene
    assert [p.name for p in tmp_path.iterdir()] == ["s.toml"]  # no temporary left behind


def test_png_carries_its_scene(tmp_path):
    scene = scene_of("menger").edited("params", "iterations", 3)
    path = save_png(tmp_path / "x.png", np.zeros((4, 6, 3), np.float32), scene)
    assert load_scene(path) == scene


def test_png_without_scene_and_other_files(tmp_path):
    from PIL import Image

    Image.new("RGB", (3, 3)).save(tmp_path / "plain.png")
    with pytest.raises(SceneError, match="carries no fractalview scene"):
        load_scene(tmp_path / "plain.png")
    (tmp_path / "bin").write_bytes(b"\xff\xfe\x00")
    with pytest.raises(SceneError, match="not a TOML scene"):
        load_scene(tmp_path / "bin")
    with pytest.raises(SceneError, match="no such file"):
        load_scene(tmp_path / "missing.toml")


def test_edits_are_validated_and_leave_the_original():
    scene = scene_from_toml(MINIMAL, "m")
    edited = scene.edited("params", "power", 3.0)
    assert edited.params["power"] == 3.0 and scene.params["power"] == 8.0
    with pytest.raises(SceneError, match="power"):
        scene.edited("params", "power", 100.0)
    assert scene.with_effect("fog", True).effects["fog"] == catalog.effects()["fog"].defaults()
    assert scene.with_effect("fog", True).with_effect("fog", False) == scene


def test_switching_fractal_takes_its_defaults():
    scene = scene_from_dict({"fractal": "mandelbulb", "params": {"power": 3.0}}, "m")
    other = scene.with_fractal("menger")
    assert other.fractal == "menger" and other.params == catalog.fractals()["menger"].defaults()


def test_camera_edits_are_checked():
    scene = scene_from_toml(MINIMAL, "m")
    with pytest.raises(SceneError, match=r"\[camera\] 'zoom': unknown key"):
        scene.with_camera(zoom=2.0)
    with pytest.raises(SceneError, match=r"\[camera\] target: must differ from the position"):
        scene.with_camera(target=scene.camera["position"])
    assert scene.with_camera(fov=30).camera["fov"] == 30.0


@pytest.mark.parametrize("op, suggested", [("union", "smooth_union"), ("intersect", "smooth_intersect")])
def test_k_on_a_plain_operator_names_those_that_take_it(op, suggested):
    objects = [{"shape": "sphere"}, {"shape": "box", "op": op, "k": 0.3}]
    with pytest.raises(SceneError) as caught:
        scene_from_dict({"objects": objects}, "s.toml")
    message = str(caught.value)
    takers = sorted(name for name, unit in catalog.nodes("operator").items() if unit.param("k"))
    assert f"{op} takes no k" in message and f'op = "{suggested}"' in message
    assert all(name in message for name in takers) and "unknown key" not in message


def test_a_hybrid_is_described_by_its_chain():
    scene = load_scene(ROOT / "scenes/hybrid_mandelbox_twice_mandelbulb.toml")
    assert scene.described == "hybrid mandelbox + mandelbox + mandelbulb"
    assert scene.label == "mandelbox"  # file names and bookmarks keep the word
    assert load_scene(ROOT / "scenes/menger.toml").described == "menger"


@pytest.mark.parametrize("offset", [1e-30, 1e-12, 0.0])
def test_a_degenerate_view_is_refused_where_the_scene_is_made(offset):
    scene = load_scene(ROOT / "scenes/menger.toml")
    with pytest.raises(SceneError, match=r"\[camera\] target: must differ from the position"):
        scene.with_camera(target=tuple(c + offset for c in scene.camera["position"]))


@pytest.mark.parametrize("kind, entry", [("deform", {"type": "twist", "rate": 0.1}),
                                         ("domain", {"type": "mirror", "x": True})])
def test_more_modifiers_than_an_object_has_slots_for_are_refused_where_the_scene_is_read(kind, entry):
    from fractalview.model.scene_objects import MAX_MODIFIERS

    fits = [{"shape": "sphere", kind: [entry] * MAX_MODIFIERS}]
    assert len(getattr(scene_from_dict({"objects": fits}, "s.toml").objects[0], kind)) == MAX_MODIFIERS
    too_many = [{"shape": "sphere", kind: [entry] * (MAX_MODIFIERS + 1)}]
    with pytest.raises(SceneError, match=rf"s\.toml: objects\[0\] {kind}: {MAX_MODIFIERS + 1} of them, at most "
                                         rf"{MAX_MODIFIERS} an object"):
        scene_from_dict({"objects": too_many}, "s.toml")
