"""Pictures carry the user's formulas they were drawn with (formula_embed.py): a PNG round trip on a
machine without the file, the code compiled only when allowed, and hostile tables refused in one line."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

import fractalview
from fractalview.library import catalog, paths
from fractalview import cli
from fractalview.formulas import embed as formula_embed
from fractalview.formulas.embed import EmbeddedCodeError
from fractalview.formulas.new import create
from fractalview.outputs.image_io import save_png
from fractalview.model.scene import SceneError
from fractalview.model.scene_io import PNG_SCENE_KEY, embedded_scene_text


@pytest.fixture
def machine(tmp_path, monkeypatch):
    """Two machines in turn: this one, with a user folder of its own; `elsewhere()` moves to one whose
    user folder is empty (and whose cache of allowed formulas is empty)."""
    def elsewhere():
        monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "other-data"))
        monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "other-cache"))
        catalog.reload()

    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    catalog.reload()
    yield elsewhere
    formula_embed.allow(False)
    paths.forget_session_roots()
    monkeypatch.undo()
    catalog.reload()


def shot(renderer, scene, path):
    frame = renderer.render(scene, 48, 32)
    return save_png(path, frame.color, scene), frame.color


def test_a_png_reopens_on_a_machine_without_the_formula_once_its_code_is_allowed(machine, renderer, tmp_path, capsys):
    scene = fractalview.load_scene(create("fractal", "travelling")[1])
    png, colour = shot(renderer, scene, tmp_path / "shot.png")
    machine()  # the other machine: no travelling.glsl
    assert "travelling" not in catalog.fractals()
    with pytest.raises(EmbeddedCodeError) as refused:
        fractalview.load_scene(png)
    said = str(refused.value)
    assert "carries the GLSL of travelling" in said and "--allow-embedded-code" in said and "\n" not in said
    out = tmp_path / "again.png"
    assert cli.main(["render", str(png), "-o", str(out), "--size", "48x32"]) == 2
    assert "--allow-embedded-code" in capsys.readouterr().err and not out.exists()
    assert cli.main(["render", str(png), "-o", str(out), "--size", "48x32", "--allow-embedded-code"]) == 0
    assert fractalview.load_scene(out) == scene  # and it carries the formula on, in turn
    again = np.asarray(Image.open(out).convert("RGB")).astype(int)
    assert np.abs(again - np.asarray(Image.open(png).convert("RGB")).astype(int)).max() <= 1


def test_only_the_users_formulas_travel(machine, renderer, tmp_path):
    plain = fractalview.load_scene(fractalview.library.paths.default_scene())
    assert embedded_scene_text(plain) == fractalview.model.scene_io.scene_to_toml(plain)
    shape_scene = fractalview.load_scene(create("shape", "carried_box")[1])
    text = embedded_scene_text(shape_scene)
    assert "[formulas.carried_box]" in text and 'kind = "shape"' in text and "carried_box_de(vec3 p)" in text


def test_a_formula_this_machine_has_is_used_as_it_is_here(machine, renderer, tmp_path):
    scene = fractalview.load_scene(create("fractal", "here_too")[1])
    png, _ = shot(renderer, scene, tmp_path / "shot.png")
    assert fractalview.load_scene(png) == scene  # no question: it is installed


@pytest.mark.parametrize("table, message", [
    ('[formulas."../../evil"]\nkind = "fractal"\nsource = "x"\n', "a formula's name is lower-case"),
    ('[formulas.odd]\nkind = "effect"\nsource = "x"\n', 'needs kind = "fractal" or "shape"'),
    ('formulas = 3\n', "must be a table of formulas"),
    ('[formulas.bad]\nkind = "fractal"\nsource = "uniform float k; // @param min=0 max=1 default=0"\n',
     "uniform k must be named bad_<key>"),
])
def test_a_hostile_formulas_table_is_refused_in_one_line(machine, tmp_path, table, message):
    formula_embed.allow()
    text = 'fractal = "bad"\n' + table
    with pytest.raises(SceneError, match=message) as refused:
        fractalview.model.scene_io.scene_from_toml(text, "shot.png (embedded scene)")
    assert "\n" not in str(refused.value)
    assert "bad" not in catalog.fractals() and "evil" not in str(list(paths.formula_roots()))


def test_the_key_of_the_embedded_scene_is_the_pngs(machine, renderer, tmp_path):
    from fractalview.formats import png_text

    png, _ = shot(renderer, fractalview.load_scene(create("fractal", "keyed")[1]), tmp_path / "k.png")
    with open(png, "rb") as handle:
        handle.read(len(png_text.SIGNATURE))  # find_text walks the chunks after the signature
        assert "[formulas.keyed]" in png_text.find_text(handle, PNG_SCENE_KEY, png.stat().st_size)


def test_a_yes_to_one_picture_leaves_the_command_lines_permission_as_it_was():
    formula_embed.allow(True)  # --allow-embedded-code
    with formula_embed.allowed_once():
        pass
    assert formula_embed._allowed
    formula_embed.allow(False)
    with formula_embed.allowed_once():
        assert formula_embed._allowed
    assert not formula_embed._allowed


def test_a_users_shape_named_as_a_shipped_fractal_does_not_travel_with_that_fractal(machine):
    create("shape", "menger")  # shapes and fractals are named apart
    plain = fractalview.load_scene(fractalview.library.paths.scenes_dir() / "menger.toml")
    assert embedded_scene_text(plain) == fractalview.model.scene_io.scene_to_toml(plain)
