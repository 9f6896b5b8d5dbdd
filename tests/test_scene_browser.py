"""The panel's scene browser (explorer/scene_browser.py, scene_list.py): every shipped scene's whole name
under its thumbnail, cells of one height in a row, and a picture for every shipped scene, the animated
ones' frame at t=0 included (make gallery). The label's layout is a pure function; the rest is the real
panel drawn in headless imgui frames (panel_frames.py)."""

from __future__ import annotations

import math
from collections import defaultdict

import pytest
from PIL import Image

from fractalview.explorer.layout import PANEL_DEFAULT, default_panel_width
from fractalview.explorer.scene_browser import LOADS_PER_FRAME, THUMBNAIL, tooltip_text
from fractalview.explorer.scene_list import SceneEntry, label_lines, shipped_scenes
from conftest import ROOT, scene_of
from panel_frames import WINDOW, Explorer

SCENES = ROOT / "scenes"


def monospace(text: str) -> float:
    return 7.0 * len(text)  # the default font's advance, near enough for the layout's rules


# --- the name's lines ------------------------------------------------------------------------------------

def test_a_long_name_breaks_after_its_underscores_and_loses_nothing():
    lines = label_lines("hybrid_mandelbox_twice_mandelbulb", 104, monospace)
    assert lines == ["hybrid_", "mandelbox_", "twice_", "mandelbulb"]
    assert label_lines("hybrid_mandelbox_mandelbulb", 130, monospace) == ["hybrid_mandelbox_", "mandelbulb"]
    assert label_lines("hopf", 104, monospace) == ["hopf"]


def test_a_word_wider_than_the_cell_is_cut_within_it_and_a_line_keeps_one_character():
    assert label_lines("abcdefghij_k", 35, monospace) == ["abcde", "fghij", "_k"]
    assert label_lines("my view 2", 49, monospace) == ["my ", "view 2"]
    assert label_lines("abc", 1, monospace) == ["a", "b", "c"]
    assert label_lines("", 104, monospace) == []


@pytest.mark.parametrize("width", [10, 50, 104, 400])
def test_every_shipped_name_is_whole_in_lines_that_fit(width):
    for entry in shipped_scenes():
        lines = label_lines(entry.name, width, monospace)
        assert "".join(lines) == entry.name
        assert all(monospace(line) <= width or len(line) == 1 for line in lines), lines


def test_the_tooltip_has_the_name_what_the_scene_shows_and_its_path(tmp_path):
    tree = next(e for e in shipped_scenes() if e.name == "tree")
    assert tooltip_text(tree).split("\n") == ["tree", tree.about, str(SCENES / "tree.toml")]
    assert tree.about.startswith("A fractal tree")
    bare = SceneEntry("mine", tmp_path / "mine.toml", "", None)
    assert tooltip_text(bare) == f"mine\n{tmp_path / 'mine.toml'}"


# --- the pictures ----------------------------------------------------------------------------------------

def test_every_shipped_scene_has_a_gallery_picture_the_animated_ones_too():
    entries = shipped_scenes()
    animated = [e.name for e in entries if "[animation]" in e.path.read_text()]
    assert len(animated) >= 3  # anim_mandelbulb_flight, anim_menger_orbit, anim_power_morph
    for entry in entries:
        assert entry.thumbnail == ROOT / "docs" / "gallery" / f"{entry.name}.png", entry.name
        with Image.open(entry.thumbnail) as picture:
            assert picture.size == (640, 360), entry.name  # make gallery's size
        assert entry.thumbnail.stat().st_size < 600_000, entry.name  # a checkout carries them all


class StandInTexture:
    def __init__(self, glo: int, size, data: bytes):
        self.glo, self.size, self.data = glo, size, data


class StandInContext:
    """moderngl.Context.texture as the browser calls it, keeping what it was given."""

    def __init__(self):
        self.made: list[StandInTexture] = []

    def texture(self, size, components, data):
        assert components == 4
        self.made.append(StandInTexture(len(self.made) + 1, size, data))
        return self.made[-1]


@pytest.fixture
def browser(tmp_path):
    app = Explorer(scene_of("mandelbulb"), tmp_path)
    context = StandInContext()
    app.panel().browser.ctx = context
    app.click("header.scenes")
    yield app, context
    app.close()


def test_every_shipped_scene_shows_its_picture_loaded_a_few_a_frame(browser):
    app, context = browser
    names = [e.name for e in shipped_scenes()]
    drawn = app.panel().browser.drawn
    frames = 0
    while not all(drawn[name].picture for name in names):
        before = len(context.made)
        app.frame()
        frames += 1
        assert len(context.made) - before <= LOADS_PER_FRAME  # the rest wait: opening the section never stalls
        assert frames <= math.ceil(len(names) / LOADS_PER_FRAME), "a scene is left with no picture"
    assert sorted(drawn) == sorted(names)
    assert len(context.made) == len(names)  # each decoded once, not again each frame
    assert {t.size for t in context.made} == {THUMBNAIL}
    assert all(len(t.data) == THUMBNAIL[0] * THUMBNAIL[1] * 4 for t in context.made)


def test_every_shipped_name_is_drawn_whole_under_its_thumbnail_at_the_default_width(browser):
    from imgui_bundle import imgui

    app, _ = browser
    assert default_panel_width(WINDOW[0]) == PANEL_DEFAULT
    app.frame()
    rects, drawn = app.widgets(), app.panel().browser.drawn
    style = imgui.get_style()
    cell_width = THUMBNAIL[0] + 2 * style.frame_padding.x
    imgui.new_frame()  # the font's sizes, as the panel measured them
    try:
        for entry in shipped_scenes():
            lines = drawn[entry.name].label
            assert "".join(lines) == entry.name and "..." not in "".join(lines)
            assert all(imgui.calc_text_size(line).x <= cell_width for line in lines), lines
            thumbnail, cell = rects[f"scene.{entry.name}"], rects[f"scene.{entry.name}.cell"]
            assert cell[2] == pytest.approx(cell_width, abs=1)  # the name never widens its cell
            assert cell[3] >= thumbnail[3] + len(lines) * imgui.get_text_line_height()  # its lines are in it
    finally:
        imgui.end_frame()
    assert len(drawn["hybrid_mandelbox_twice_mandelbulb"].label) > 1  # the names the browser once cut


def test_the_cells_of_a_row_are_of_one_height(browser):
    app, _ = browser
    app.frame()
    rows = defaultdict(list)
    for entry in shipped_scenes():
        x, y, w, h = app.widgets()[f"scene.{entry.name}.cell"]
        rows[y].append((h, entry.name))
    assert len(rows) > 1 and max(len(row) for row in rows.values()) >= 2  # a grid, not a column
    heights = {h for row in rows.values() for h, _ in row}
    assert len(heights) > 1  # some row holds a longer name than another: the padding is what is tested
    for y, row in rows.items():
        assert len({h for h, _ in row}) == 1, row


def test_pictures_left_for_later_frames_keep_the_window_awake():
    from fractalview.explorer.scene_browser import LOADS_PER_FRAME, Thumbnails

    class Context:  # textures made of nothing: what counts is how many a frame asks for
        def texture(self, size, components, data):
            return object()

    paths = [entry.thumbnail for entry in shipped_scenes() if entry.thumbnail is not None]
    assert len(paths) > LOADS_PER_FRAME
    thumbnails = Thumbnails()
    frames = 0
    while True:
        thumbnails.new_frame()
        shown = [thumbnails.get(Context(), path) for path in paths]
        frames += 1
        if not thumbnails.waiting:
            break
    assert all(shown) and frames == -(-len(paths) // LOADS_PER_FRAME)
