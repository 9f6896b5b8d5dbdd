"""A readable panel, headless (issue 26): what lies over the panel is opaque, the help overlay fits
any window with Close in sight, and a hybrid shows one "iterations" of its own, the chained orbit's."""

from __future__ import annotations

import contextlib
from types import SimpleNamespace

import pytest
from imgui_bundle import imgui

from fractalview.explorer import help_overlay
from fractalview.explorer import intents as do
from fractalview.explorer.style import OPAQUE, apply_style
from fractalview.explorer.widgets import Widgets
from fractalview.library import catalog
from fractalview.model.scene import HYBRID
from conftest import ROOT
from panel_frames import Explorer

import fractalview


@contextlib.contextmanager
def window(size):
    """A headless imgui context of a window this size, styled as the explorer's."""
    context = imgui.create_context()
    try:
        apply_style()
        io = imgui.get_io()
        io.set_ini_filename(None)
        io.display_size = imgui.ImVec2(*size)
        io.backend_flags |= imgui.BackendFlags_.renderer_has_textures  # no font texture to build
        io.delta_time = 1 / 60
        yield
    finally:
        imgui.destroy_context(context)


def test_windows_and_dropdowns_are_opaque():
    context = imgui.create_context()
    try:
        assert imgui.get_style().color_(imgui.Col_.popup_bg).w < 1.0  # imgui's own: the panel shows through
        apply_style()
        for part in OPAQUE:
            assert imgui.get_style().color_(part).w == 1.0
        assert {imgui.Col_.window_bg, imgui.Col_.popup_bg} <= set(OPAQUE)
    finally:
        imgui.destroy_context(context)


def inside(rect, outer) -> bool:
    x, y, w, h = rect
    ox, oy, ow, oh = outer
    return ox <= x and oy <= y and x + w <= ox + ow and y + h <= oy + oh


@pytest.mark.parametrize("size", [(800, 500), (1280, 720), (480, 300), (260, 160)])
def test_the_help_overlay_fits_the_window_with_close_in_sight(size):
    state = SimpleNamespace(help_shown=True)
    report = SimpleNamespace(window_size=size)
    widgets = Widgets()
    with window(size):
        for _ in range(3):  # placed by its size: settled after a frame
            imgui.new_frame()
            asked = help_overlay.draw(widgets, state, report)
            imgui.end_frame()
    whole = [0, 0, *size]
    rects = widgets.rects
    assert inside(rects["help"], whole), rects["help"]
    assert inside(rects["help.close"], rects["help"]) and inside(rects["help.close"], whole)
    assert inside(rects["help.table"], rects["help"])  # the table scrolls inside it, not past the window
    assert asked == []


def test_the_help_overlay_is_as_large_as_it_gets_in_a_large_window():
    assert help_overlay.fitted((1920, 1080)) == tuple(float(v) for v in help_overlay.LARGEST)
    assert help_overlay.fitted((800, 500)) == (720.0, 500.0 - 2 * help_overlay.MARGIN)
    assert min(help_overlay.fitted((4, 4))) >= 1.0


def hybrid_scene(name):
    return fractalview.load_scene(ROOT / "scenes" / f"{name}.toml")


@pytest.mark.parametrize("name", ["hybrid_mandelbox_mandelbulb", "hybrid_mandelbox_twice_mandelbulb"])
def test_a_hybrid_shows_the_chained_orbits_iterations_not_each_formulas(name, tmp_path):
    """The [hybrid] section declares iterations and bailout (core/hybrid.glsl): a slot steps its
    formula once a turn, so a slot's own iterations and bailout do nothing and are not shown; the
    rest of its formula's parameters are."""
    scene = hybrid_scene(name)
    chained = {p.key for p in catalog.sections()[HYBRID].params}
    app = Explorer(scene, tmp_path)
    try:
        app.frame()
        ids = app.widgets()
        assert f"{HYBRID}.iterations" in ids and f"{HYBRID}.bailout" in ids
        slots = scene.hybrid["slots"]
        assert len(slots) >= 2
        for k, slot in enumerate(slots[1:], start=1):
            declared = {p.key for p in catalog.fractals()[slot["formula"]].params}
            assert declared & chained, "the test needs a formula declaring a key the chain declares too"
            shown = {key.rsplit(".", 1)[1] for key in ids if key.startswith(f"{HYBRID}.slots[{k}].params.")}
            assert shown == declared - chained
        iteration_sliders = [key for key in ids if key.endswith(".iterations")]
        assert iteration_sliders == ["hybrid.iterations"]  # the chain's alone: the Fractal section's did nothing
        assert not {f"params.{key}" for key in chained} & set(ids)
        app.click(f"{HYBRID}.iterations")  # the one kept is the one the chain runs by
        assert app.state.scene.hybrid["iterations"] != scene.hybrid["iterations"]
    finally:
        app.close()


def test_help_toggled_once_is_remembered_for_the_status_bar(tmp_path):
    app = Explorer(hybrid_scene("hybrid_mandelbox_mandelbulb"), tmp_path)
    assert not app.state.help_used
    app.apply(do.ToggleHelp(), do.ToggleHelp())
    assert app.state.help_used and not app.state.help_shown
