"""The user's own formulas (issue 16): fractals and shapes from $XDG_DATA_HOME/fractalview and the folders
of FRACTALVIEW_PATH, under the shipped files' contract; `fractalview new`'s templates; a clash of names
refused; messages naming the user's own file and line."""

from __future__ import annotations

import numpy as np
import pytest

import fractalview
from fractalview.library import catalog
from fractalview import cli
from fractalview.library.catalog import CatalogError
from fractalview.library.declarations import DeclarationError
from fractalview.formulas.new import create
from fractalview.model.scene import SceneError
from fractalview.model.scene_io import scene_from_toml
from fractalview.compose.shader_build import ShaderError


@pytest.fixture
def folders(tmp_path, monkeypatch):
    """A user folder and one FRACTALVIEW_PATH folder of this test's own; the catalogue read afresh."""
    data, extra = tmp_path / "data", tmp_path / "extra"
    monkeypatch.setenv("XDG_DATA_HOME", str(data))
    monkeypatch.setenv("FRACTALVIEW_PATH", str(extra))
    catalog.reload()
    yield data / "fractalview", extra
    monkeypatch.undo()
    catalog.forget_registered()
    catalog.reload()


def lit(frame) -> bool:
    return frame.hit.mean() > 0.05 and np.isfinite(frame.color).all() and frame.color.std() > 0.02


def test_a_new_fractal_is_in_the_catalogue_the_list_and_renders_as_it_stands(folders, renderer, capsys):
    user, _ = folders
    source, scene_file = create("fractal", "my_sponge")
    assert source == user / "fractals" / "my_sponge.glsl" and scene_file == user / "scenes" / "my_sponge.toml"
    assert "my_sponge" in catalog.fractals() and catalog.is_users("my_sponge")
    assert [p.key for p in catalog.fractals()["my_sponge"].params] == ["iterations", "scale", "hole"]
    assert cli.main(["list"]) == 0 and "my_sponge: your own fractal" in capsys.readouterr().out
    assert lit(renderer.render(fractalview.load_scene(scene_file), 64, 40))


def test_a_new_shape_renders_as_an_object(folders, renderer):
    _, scene_file = create("shape", "my_box")
    assert "my_box" in catalog.nodes("shape")
    assert lit(renderer.render(fractalview.load_scene(scene_file), 64, 40))


def test_a_folder_of_fractalview_path_adds_its_formulas(folders, renderer):
    _, extra = folders
    create("fractal", "far_sponge", root=extra)
    assert catalog.fractals()["far_sponge"].help.startswith("your own fractal")
    scene = fractalview.load_scene(extra / "scenes" / "far_sponge.toml").edited("params", "iterations", 2)
    assert lit(renderer.render(scene, 64, 40))


def test_a_users_file_cannot_take_a_shipped_name(folders):
    user, _ = folders
    (user / "fractals").mkdir(parents=True)
    (user / "fractals" / "menger.glsl").write_text("// @fractal \"mine\"\n")
    with pytest.raises(CatalogError) as caught:
        catalog.fractals()
    said = str(caught.value)
    assert "shaders/fractals/menger.glsl" in said and str(user / "fractals" / "menger.glsl") in said
    assert "\n" not in said


def test_two_user_folders_cannot_give_one_name(folders):
    user, extra = folders
    create("shape", "twin")
    create("shape", "other", root=extra)
    (extra / "shapes" / "twin.glsl").write_text((user / "shapes" / "twin.glsl").read_text())
    catalog.reload()
    with pytest.raises(CatalogError, match="shape 'twin' is given twice"):
        catalog.nodes("shape")


def test_a_compile_error_names_the_users_file_and_line(folders, renderer):
    source, scene_file = create("fractal", "broken")
    lines = source.read_text().splitlines()
    at = next(i for i, line in enumerate(lines) if "scale *= s;" in line)
    lines[at] = "        scale *= undeclared_thing;"
    source.write_text("\n".join(lines) + "\n")
    catalog.reload()
    with pytest.raises(ShaderError) as caught:
        renderer.render(fractalview.load_scene(scene_file), 16, 16)
    assert f"{source}:{at + 1}:" in str(caught.value)


def test_a_bad_declaration_names_the_users_file_and_line(folders):
    source, _ = create("fractal", "badly")
    text = source.read_text().replace("uniform float badly_hole;", "uniform float hole;")
    source.write_text(text)
    catalog.reload()
    line = next(i for i, row in enumerate(text.splitlines(), 1) if "uniform float hole;" in row)
    with pytest.raises(DeclarationError, match=f"^{source}:{line}: uniform hole must be named badly_<key>"):
        catalog.fractals()


def test_new_refuses_a_taken_name_a_bad_name_and_leaves_the_users_files(folders):
    source, _ = create("fractal", "mine")
    source.write_text(source.read_text() + "// my edits\n")
    with pytest.raises(SceneError, match=f"that name is taken by {source}"):
        create("fractal", "mine")
    assert source.read_text().endswith("// my edits\n")
    with pytest.raises(SceneError, match="taken by shaders/fractals/mandelbulb.glsl"):
        create("fractal", "mandelbulb")
    with pytest.raises(SceneError, match="lower-case letters"):
        create("shape", "My-Shape")
    assert cli.main(["new", "fractal", "mine"]) == 2


def test_the_explorer_watches_the_users_formulas_and_reloads_them(folders):
    from fractalview.explorer import hot_reload

    source, scene_file = create("fractal", "watched")
    watcher = hot_reload.ShaderWatcher(interval_s=0.0)
    assert source.parent in watcher.folders and watcher.changed() == []
    scene = fractalview.load_scene(scene_file)
    source.write_text(source.read_text().replace('default=3 group=Shape "Scale', 'default=2.5 group=Shape "Scale'))
    assert watcher.changed() == [source]
    reloaded, problem = hot_reload.reload([source], scene)
    assert problem == "" and catalog.fractals()["watched"].params[1].default == 2.5
    source.write_text(source.read_text().replace("uniform float watched_hole;", "uniform float hole;"))
    assert watcher.changed() == [source]
    kept, problem = hot_reload.reload([source], reloaded)
    assert kept is reloaded and problem.startswith(f"{source}:") and "must be named watched_<key>" in problem
    other = create("shape", "later")[0]  # a file made while it runs joins the lists
    assert other in watcher.changed()


def test_without_a_reference_the_explorer_measures_with_the_shaders_own_de(folders, renderer):
    """The camera's speed and "stop at the surface" need the distance at the camera: a formula with no
    Python reference gets it from the probe pass, the shipped ones still from their references."""
    from fractalview.explorer.surface import distance_function

    for kind, name in (("fractal", "probed"), ("shape", "probed_box")):
        scene = fractalview.load_scene(create(kind, name)[1])
        assert np.isnan(distance_function(scene)(np.array([3.0, 2.2, 3.8])))  # no reference, no probe
        distance = distance_function(scene, renderer.probe, renderer.probe_bound)
        at = np.array([0.3, 0.2, 1.2])  # inside the bound: the DE itself
        assert distance(at) == pytest.approx(float(renderer.probe(scene, at[None])[0][0])) and distance(at) > 0.0
        if kind == "shape":
            assert distance(np.array([0.0, 0.0, 1.2])) == pytest.approx(1.2 - 0.5, rel=1e-4)  # the top at 0.4 + 0.1
        far = np.array([0.0, 0.0, 40.0])  # outside it: no more than the distance to the bound
        assert distance(far) == pytest.approx(40.0 - renderer.probe_bound(scene), rel=1e-4)


def test_switching_to_a_users_fractal_takes_the_view_of_the_scene_new_wrote(folders):
    from fractalview.explorer.fractal_switch import switched

    create("fractal", "switched_to")
    scene, home, said = switched(fractalview.load_scene(fractalview.library.paths.default_scene()), "switched_to")
    assert scene.fractal == "switched_to" and list(home["position"]) == [3.0, 2.2, 3.8]
    assert said == "switched_to: its view from switched_to.toml"


def test_a_scene_names_a_formula_beside_it_by_its_path_and_saving_keeps_the_link(folders, renderer, tmp_path):
    from fractalview.model.scene_io import save_scene

    beside = tmp_path / "project"
    source, _ = create("fractal", "beside_me", root=tmp_path / "template")  # a file to copy beside a scene
    beside.mkdir()
    (beside / "beside_me.glsl").write_text(source.read_text())
    source.unlink()
    catalog.reload()
    (beside / "scene.toml").write_text('fractal = "./beside_me.glsl"\n[camera]\nposition = [3.0, 2.2, 3.8]\n')
    scene = fractalview.load_scene(beside / "scene.toml")
    assert scene.fractal == "beside_me" and catalog.shown_path("fractals/beside_me.glsl") == str(beside / "beside_me.glsl")
    assert lit(renderer.render(scene, 64, 40))
    save_scene(scene, beside / "again.toml")
    (tmp_path / "elsewhere").mkdir()
    save_scene(scene, tmp_path / "elsewhere" / "x.toml")
    assert 'fractal = "./beside_me.glsl"' in (beside / "again.toml").read_text()
    assert 'fractal = "../project/beside_me.glsl"' in (tmp_path / "elsewhere" / "x.toml").read_text()
    assert fractalview.load_scene(tmp_path / "elsewhere" / "x.toml") == scene
    (beside / "bad.toml").write_text('fractal = "./missing.glsl"\n')
    with pytest.raises(SceneError, match=r"fractal = './missing.glsl': no such file"):
        fractalview.load_scene(beside / "bad.toml")


def test_a_shape_beside_the_scene_in_its_objects(folders, renderer, tmp_path):
    source, _ = create("shape", "near_box", root=tmp_path / "t")
    (tmp_path / "scene.toml").write_text('[[objects]]\nshape = "t/shapes/near_box.glsl"\n'
                                         '[camera]\nposition = [3.0, 2.2, 3.8]\n')
    scene = fractalview.load_scene(tmp_path / "scene.toml")
    assert scene.objects[0].name == "near_box" and lit(renderer.render(scene, 64, 40))


HYBRID_FORMULA = """// @fractal hybrid=true "boxfold: a box fold and a scale, to chain in hybrids"
uniform float boxfold_scale; // @param min=1.5 max=3 default=2 "Scale"
const float boxfold_step_factor = 1.0;
float boxfold_bound() { return 4.0; }
void boxfold_map(inout vec3 z, inout float dr) {
    z = 2.0 * clamp(z, -1.0, 1.0) - z;
    z *= boxfold_scale;
    dr *= boxfold_scale;
}
float boxfold_de(vec3 p, inout Orbit orbit) {
    vec3 z = p;
    float dr = 1.0;
    for (int i = 0; i < iteration_limit(8); i++) {
        boxfold_map(z, dr);
        z += p;
        dr += 1.0;
        orbit_step(orbit, z);
    }
    return length(z) / dr;
}
"""


def test_a_users_formula_takes_a_slot_in_a_hybrid(folders, renderer):
    user, _ = folders
    (user / "fractals").mkdir(parents=True)
    (user / "fractals" / "boxfold.glsl").write_text(HYBRID_FORMULA)
    catalog.reload()
    scene = scene_from_toml(
        'fractal = "mandelbulb"\n[hybrid]\nbound = 4.0\nbailout = 8.0\niterations = 8\nstep_factor = 0.5\n'
        '[[hybrid.slots]]\n[[hybrid.slots]]\nformula = "boxfold"\nparams = { scale = 2.5 }\n'
        '[camera]\nposition = [5.0, 4.0, 6.0]\n', "hybrid.toml")
    assert scene.hybrid["slots"][1]["formula"] == "boxfold"
    assert lit(renderer.render(scene, 64, 40))
