"""A picture that carries its own formula, opened in the real explorer (Xvfb, xdotool) on a machine
without that formula: the window opens on the default scene and asks first; Cancel keeps it, and
"Run its code" opens the picture's scene with the formula compiled from the picture."""

from __future__ import annotations

import fractalview
import test_explorer_e2e as e2e
from fractalview.library import catalog
from fractalview.formulas.new import create
from fractalview.outputs.image_io import save_png
from test_explorer_e2e import centre



def test_a_picture_with_code_of_its_own_is_asked_about_then_opened(explorers, renderer, tmp_path, monkeypatch):
    monkeypatch.setenv("FRACTALVIEW_PATH", str(tmp_path / "mine"))
    catalog.reload()
    try:
        scene = fractalview.load_scene(create("fractal", "carried", root=tmp_path / "mine")[1])
        png = save_png(tmp_path / "carried.png", renderer.render(scene, 32, 20).color, scene)
    finally:
        monkeypatch.delenv("FRACTALVIEW_PATH")
        catalog.reload()
    elsewhere = {"XDG_DATA_HOME": str(tmp_path / "empty"), "XDG_CACHE_HOME": str(tmp_path / "cache")}

    app = explorers(png, env=elsewhere)
    app.widget("confirm.run_its_code")
    assert app.ui()["asking"] == "embedded" and app.ui()["scene"]["fractal"] == "mandelbulb"
    app.click(*centre(app.widget("confirm.cancel")))
    app.wait(lambda: app.ui()["asking"] is None, 30, "Cancel")
    assert app.ui()["scene"]["fractal"] == "mandelbulb" and not (tmp_path / "cache" / "fractalview").exists()

    app.click(*centre(app.reveal("header.files")))  # opened again, from the path field
    e2e.type_into(app, "field.open", str(png))
    app.key("Return")
    app.click(*centre(app.widget("confirm.run_its_code")))
    app.wait(lambda: app.ui()["scene"]["fractal"] == "carried", 60, "the carried fractal to open")
    app.widget("params.hole")  # the panel's sliders, from the carried file's declarations
    app.wait_phase("converged", 120)
    assert not app.ui()["problems"], app.ui()["problems"]
    assert any((tmp_path / "cache").rglob("carried.glsl")) and e2e.surface_share(app.window_pixels()) > 0.05
    assert app.close() == 0, app.text_output()


def test_the_users_folder_and_a_scene_relative_file_show_in_the_panel(explorers, tmp_path):
    """A fractal in the user's folder is in the panel's Fractal list; a scene naming a file beside it by
    its path opens with that file's sliders."""
    data = tmp_path / "data"
    create("fractal", "in_my_folder", root=data / "fractalview")
    beside = tmp_path / "project"
    beside.mkdir()
    source, _ = create("fractal", "next_to_it", root=tmp_path / "elsewhere")
    (beside / "next_to_it.glsl").write_text(source.read_text())
    (beside / "scene.toml").write_text('fractal = "./next_to_it.glsl"\n[camera]\nposition = [3.0, 2.2, 3.8]\n')

    app = explorers(beside / "scene.toml", env={"XDG_DATA_HOME": str(data), "XDG_CACHE_HOME": str(tmp_path / "c")})
    app.wait(lambda: app.ui()["scene"]["fractal"] == "next_to_it", 60, "the scene-relative fractal to open")
    app.widget("params.hole")
    app.wait_phase("converged", 120)
    assert e2e.surface_share(app.window_pixels()) > 0.05 and not app.ui()["problems"]
    app.click(*centre(app.reveal("fractal")))
    app.widget("fractal.in_my_folder")  # listed with the shipped ones (the list scrolls to it)
    app.key("Escape")
    app.wait(lambda: "fractal.in_my_folder" not in app.ui()["widgets"], 30, "the list to close")
    assert app.close() == 0, app.text_output()
