"""Gradient palettes: the files and their checks, the scene key and its round trips, the shader's
colouring with them (tiny renders), and the explorer's palette editor without a window."""

from __future__ import annotations

import numpy as np
import pytest

from fractalview.model import oklab, palettes
from fractalview.explorer import palette_edits
from fractalview.outputs.image_io import save_png
from fractalview.model.scene import SceneError
from fractalview.model.scene_io import load_scene, save_scene, scene_from_toml
from conftest import assert_finite_frame, imgui_frames, scene_of

W, H = 48, 27
SHIPPED = ("classic", "earth", "fire", "ice", "neon")
STOPS = ((0.0, (0.0, 0.0, 0.0)), (0.3, (0.9, 0.1, 0.2)), (0.3, (0.1, 0.9, 0.2)), (1.0, (1.0, 1.0, 1.0)))


def coloured(palette=None, effect="iteration_colour"):
    scene = scene_of("mandelbulb").with_effect(effect, True)
    return scene if palette is None else scene.edited("colouring", "palette", palette)


# --- the files and the checks ---------------------------------------------------------------------------

def test_the_shipped_palettes_are_listed_and_each_loads():
    assert palettes.known()[0] == palettes.COSINE and set(SHIPPED) <= set(palettes.names())
    for name in palettes.names():
        help_text, stops = palettes.named(name)
        assert help_text and 2 <= len(stops) <= palettes.MAX_STOPS
        assert [p for p, _ in stops] == sorted(p for p, _ in stops) and stops[0][0] == 0.0 and stops[-1][0] == 1.0


@pytest.mark.parametrize("value, message", [
    ("firee", r"\[colouring\] palette: unknown palette 'firee' \(known: cosine, classic, earth, fire, ice, neon"),
    ([[0.5, [0, 0, 0]], [0.2, [1, 1, 1]]], r"stops\[1\] position: 0.2 comes before stops\[0\] at 0.5"),
    ([[0.0, [0, 0, 0]], [1.5, [1, 1, 1]]], r"stops\[1\] position: 1.5 is above the maximum 1"),
    ([[0.0, [0, 0, 0]], [1.0, [1, 1, 1.2]]], r"stops\[1\] colour: 1.2 is above the maximum 1"),
    ([[0.0, [0, 0, 0]]] * 17, r"17 stops: a palette has 2 to 16"),
    ([[0.0, [0, 0, 0]]], r"1 stop: a palette has 2 to 16"),
    ([[0.0, [0, 0, 0]], [1.0]], r"stops\[1\]: expected \[position, \[r, g, b\]\]"),
    (7, r"expected a palette name \(cosine, classic"),
])
def test_a_bad_palette_is_one_line_naming_the_file_and_the_key(value, message):
    import tomli_w

    text = tomli_w.dumps({"fractal": "mandelbulb", "colouring": {"palette": value}})
    with pytest.raises(SceneError, match=r"^bad\.toml: \[colouring\] palette: ") as caught:
        scene_from_toml(text, "bad.toml")
    assert "\n" not in str(caught.value)
    assert caught.match(message)


def test_a_broken_palette_file_names_itself(tmp_path, monkeypatch):
    (tmp_path / "odd.toml").write_text('stops = [[0.0, [0, 0, 0]], [0.5, [1, 1, 1]], [0.4, [1, 0, 0]]]\n')
    (tmp_path / "typo.toml").write_text('stop = [[0.0, [0, 0, 0]], [1.0, [1, 1, 1]]]\n')
    monkeypatch.setattr(palettes, "palettes_dir", lambda: tmp_path)
    palettes.named.cache_clear()
    try:
        assert palettes.names() == ["odd", "typo"]
        with pytest.raises(palettes.PaletteFileError, match=r"^palettes/odd\.toml: stops: stops\[2\] position"):
            palettes.named("odd")
        with pytest.raises(SceneError, match=r"palette: palettes/typo\.toml: 'stop': unknown key \(known: help, stops\)"):
            scene_of("mandelbulb").edited("colouring", "palette", "typo")
    finally:
        palettes.named.cache_clear()


def test_fractalview_list_names_each_palette_with_its_help(capsys):
    from fractalview.cli import main

    assert main(["list"]) == 0
    listed = capsys.readouterr().out.split("\nPalettes")[1]
    for name in palettes.known():
        assert f"\n  {name}: " in listed
    assert palettes.named("fire")[0] in listed


def test_inline_stops_round_trip_through_a_scene_file_and_a_png(tmp_path):
    scene = coloured(STOPS)
    assert scene.colouring["palette"] == STOPS  # canonical: tuples of floats
    again = load_scene(save_scene(scene, tmp_path / "stops.toml"))
    assert again == scene and again.colouring["palette"] == STOPS
    shot = save_png(tmp_path / "stops.png", np.zeros((2, 3, 3), np.float32), scene)
    assert load_scene(shot) == scene
    named = coloured("ice")
    assert load_scene(save_scene(named, tmp_path / "ice.toml")).colouring["palette"] == "ice"


def test_the_uniforms_are_the_stops_in_oklab_padded_to_the_array():
    values = palettes.uniforms(STOPS)
    assert values["u_palette_size"] == 4 and len(values["u_palette_stops"]) == palettes.MAX_STOPS
    row = values["u_palette_stops"][1]
    assert row[0] == 0.3
    assert np.allclose(oklab.linear_to_srgb(oklab.to_linear(row[1:])), STOPS[1][1], atol=1e-6)
    assert palettes.uniforms(palettes.COSINE) == {"u_palette_size": 0}


def test_oklab_round_trips_and_keeps_grey_grey():
    rgb = np.random.default_rng(3).random((100, 3))
    assert np.allclose(oklab.to_linear(oklab.from_linear(rgb)), rgb, atol=1e-6)
    grey = oklab.from_linear([0.5, 0.5, 0.5])
    assert abs(grey[1]) < 1e-6 and abs(grey[2]) < 1e-6


# --- in the shader --------------------------------------------------------------------------------------

def test_a_named_palette_changes_iteration_colouring(renderer):
    cosine = renderer.render(coloured(), W, H)
    fire = renderer.render(coloured("fire"), W, H)
    assert_finite_frame(fire)
    assert np.array_equal(fire.hit, cosine.hit)
    assert np.abs(fire.color - cosine.color).max() > 0.3
    warm = fire.color[fire.hit]
    assert (warm[:, 0] > warm[:, 2]).mean() > 0.9, "fire is red over blue"
    ice = renderer.render(coloured("ice"), W, H).color[fire.hit]
    assert (ice[:, 2] > ice[:, 0]).mean() > 0.9, "ice is blue over red"


def test_no_palette_is_the_cosine_ramp_and_classic_follows_it(renderer):
    before = renderer.render(coloured(), W, H)
    assert np.array_equal(renderer.render(coloured("cosine"), W, H).color, before.color)
    classic = renderer.render(coloured("classic"), W, H)
    assert np.abs(classic.color - before.color).max() < 3 / 255


def test_orbit_traps_use_the_palette_and_stops_are_uniforms(renderer):
    trap = renderer.render(coloured(effect="orbit_trap"), W, H)
    neon = renderer.render(coloured("neon", effect="orbit_trap"), W, H)
    assert np.abs(neon.color - trap.color).max() > 0.2
    compiled = renderer.compilations
    for value in ("fire", STOPS, palette_edits.with_colour(STOPS, 1, (0.2, 0.2, 0.9))):
        renderer.render(coloured(value, effect="orbit_trap"), W, H)
    assert renderer.compilations == compiled, "choosing or editing a palette recompiled"


def test_a_scene_of_objects_takes_the_scenes_palette(renderer):
    scene = scene_of("menger_and_sphere").with_effect("iteration_colour", True)
    before = renderer.render(scene, W, H)
    fire = renderer.render(scene.edited("colouring", "palette", "fire"), W, H)
    assert_finite_frame(fire)
    assert np.abs(fire.color - before.color).max() > 0.1


# --- the editor's logic ---------------------------------------------------------------------------------

def test_editing_a_named_palette_starts_from_its_stops():
    assert palette_edits.editable("fire", {}) == palettes.named("fire")[1]
    assert palette_edits.label("fire") == "fire" and palette_edits.label(STOPS) == "custom (4 stops)"
    colouring = {"base": (0.85, 0.55, 0.3), "accent": (0.2, 0.45, 0.8)}
    assert palette_edits.editable("cosine", colouring) == palettes.named("classic")[1]


def test_a_dragged_stop_stays_between_its_neighbours():
    assert palette_edits.with_position(STOPS, 1, 0.9)[1][0] == 0.3  # held by the stop at 0.3 after it
    assert palette_edits.with_position(STOPS, 1, 0.1)[1][0] == 0.1
    assert palette_edits.with_position(STOPS, 3, 0.2)[3][0] == 0.3
    assert palette_edits.with_position(STOPS, 0, -1.0)[0][0] == 0.0
    assert palette_edits.with_colour(STOPS, 0, (2.0, 0.5, -1.0))[0][1] == (1.0, 0.5, 0.0)


def test_an_added_stop_goes_in_the_widest_gap_and_changes_nothing_yet():
    added = palette_edits.with_stop_added(STOPS)
    assert len(added) == 5 and added[3][0] == pytest.approx(0.65)
    t = np.linspace(0.0, 1.0, 201)
    before = oklab.linear_to_srgb(palettes.gradient(STOPS, t))
    after = oklab.linear_to_srgb(palettes.gradient(added, t))
    assert np.abs(after - before).max() < 1e-3
    assert palettes.checked(added) == added  # still a valid palette
    full = palettes.cosine_stops((0, 0, 0), (1, 1, 1), palettes.MAX_STOPS)
    assert palette_edits.with_stop_added(full) == full


def test_removing_keeps_two_stops():
    two = palette_edits.without_stop(palette_edits.without_stop(STOPS, 1), 1)
    assert [p for p, _ in two] == [0.0, 1.0]
    assert palette_edits.without_stop(two, 0) == two


def test_the_preview_is_the_gradient_and_the_cosine_ramp():
    colouring = {"base": (0.85, 0.55, 0.3), "accent": (0.2, 0.45, 0.8)}
    ramp = palette_edits.preview("cosine", colouring, 5)
    assert np.allclose(ramp[0], oklab.linear_to_srgb(colouring["base"])) and np.allclose(ramp[0], ramp[-1])
    assert np.allclose(ramp[2], oklab.linear_to_srgb(colouring["accent"]))
    fire = palette_edits.preview("fire", colouring, 11)
    assert np.allclose(fire[0], (0.0, 0.0, 0.0)) and np.allclose(fire[-1], palettes.named("fire")[1][-1][1])


def test_the_panel_draws_the_editor_with_its_widgets_recorded():
    from fractalview.explorer.panel import Panel
    from fractalview.model.sections import section_params

    recorded = {}
    with imgui_frames() as frame:
        for value in ("cosine", STOPS):
            panel, intents, scene = Panel(), [], coloured(value)
            frame(lambda: panel._params(section_params("colouring"), scene.colouring, ("colouring",), intents))
            recorded[value] = set(panel.widgets.rects)
            assert intents == []  # nothing clicked, nothing edited
    common = {"colouring.base", "colouring.palette", "colouring.palette.gradient"}
    assert common | {"colouring.palette.as_stops"} <= recorded["cosine"]
    stops = {f"colouring.palette.stops[{i}].{part}" for i in range(4) for part in ("colour", "position", "remove")}
    assert common | stops | {"colouring.palette.add"} <= recorded[STOPS]
