"""A formula a scene names by its path against one of the same name elsewhere (issue 24, item 2): the
scene's path stands before the user folder's file (`fractalview new fractal blob`, then a scene with
`fractal = "./blob.glsl"`); a clash still refused (a shipped name, two files in one scene) names the
scene and both formula files, and leaves the catalogue as it was."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

import fractalview
from fractalview.library import catalog
from fractalview.formulas.new import create
from fractalview.library.paths import shaders_dir
from fractalview.model.scene import SceneError
from fractalview.compose.shader_build import fragment_source

TEMPLATE = (shaders_dir() / "templates" / "fractal.glsl").read_text()
MARK = "// beside the scene\n"


@pytest.fixture
def user(tmp_path, monkeypatch):
    """This test's own user folder, `blob` installed there as `fractalview new fractal blob` does."""
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    catalog.forget_registered()
    catalog.reload()
    installed, _ = create("fractal", "blob")
    yield installed
    monkeypatch.undo()
    catalog.forget_registered()
    catalog.reload()


def test_the_scenes_path_stands_before_the_users_folder(user, tmp_path):
    (tmp_path / "blob.glsl").write_text(MARK + TEMPLATE.replace("NAME", "blob"))
    (tmp_path / "scene.toml").write_text('fractal = "./blob.glsl"\n')
    scene = fractalview.load_scene(tmp_path / "scene.toml")
    assert scene.fractal == "blob"
    assert catalog.shown_path("fractals/blob.glsl") == str(tmp_path / "blob.glsl")
    assert MARK in fragment_source(scene).text  # the scene's file is the one compiled
    catalog.forget_registered()
    catalog.reload()
    assert MARK not in fragment_source(scene).text  # without the scene's file, the installed one


def test_the_cli_renders_the_issues_steps(tmp_path):
    env = {**os.environ, "XDG_DATA_HOME": str(tmp_path / "data")}

    def run(*args):
        return subprocess.run([sys.executable, "-m", "fractalview", *args], capture_output=True, text=True,
                              timeout=300, env=env, cwd=tmp_path)
    assert run("new", "fractal", "blob").returncode == 0
    (tmp_path / "blob.glsl").write_text((tmp_path / "data" / "fractalview" / "fractals" / "blob.glsl").read_text())
    (tmp_path / "scene.toml").write_text('fractal = "./blob.glsl"\n')
    done = run("render", "scene.toml", "-o", "out.png", "--size", "32x18")
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "out.png").is_file()


def test_a_shipped_name_by_path_names_the_scene_and_both_files(user, tmp_path):
    (tmp_path / "menger.glsl").write_text(TEMPLATE.replace("NAME", "menger"))
    (tmp_path / "scene.toml").write_text('fractal = "./menger.glsl"\n')
    with pytest.raises(SceneError) as raised:
        fractalview.load_scene(tmp_path / "scene.toml")
    said = str(raised.value)
    assert said.startswith(f"{tmp_path / 'scene.toml'}: fractal = './menger.glsl': ")
    assert "shaders/fractals/menger.glsl" in said and str(tmp_path / "menger.glsl") in said
    assert "menger" in catalog.fractals() and "blob" in catalog.fractals()  # the catalogue still stands


def test_two_files_of_one_name_in_a_scene_name_the_scene_and_both(user, tmp_path):
    for folder in ("a", "b"):
        create("shape", "crate", root=tmp_path / folder)
    (tmp_path / "scene.toml").write_text('[[objects]]\nshape = "a/shapes/crate.glsl"\n'
                                         '[[objects]]\nshape = "b/shapes/crate.glsl"\n')
    with pytest.raises(SceneError) as raised:
        fractalview.load_scene(tmp_path / "scene.toml")
    said = str(raised.value)
    assert said.startswith(str(tmp_path / "scene.toml"))
    assert all(str(tmp_path / folder / "shapes" / "crate.glsl") in said for folder in ("a", "b"))
