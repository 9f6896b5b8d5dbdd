"""The panel drawn again only when it changed (explorer/panel_cache.py): the real panel in headless imgui
frames, a backend that records what it is asked to draw, and an EGL framebuffer as the canvas."""

from __future__ import annotations

import numpy as np

from fractalview.explorer.effect_costs import EffectCosts
from fractalview.explorer.layout import arrange
from fractalview.explorer.panel_cache import PANEL, PanelCache, _bounds
from fractalview.explorer.progressive import CONVERGED, Status
from fractalview.explorer.view_report import ViewReport
from conftest import scene_of
from panel_frames import WINDOW, Explorer

SIZE = (900, 700)


class CanvasView:
    """What the cache asks of gl_view.GLView: its display, how many displays it made, show()."""

    def __init__(self, display, made: int = 1):
        self.display_fbo, self.displays_made = display, made
        self.lacking, self.shown = [], []

    def screen_lacks(self, rect) -> None:
        self.lacking.append(rect)

    def show(self, size, everything: bool = False) -> None:
        self.shown.append(everything)


class RecordingBackend:
    def __init__(self):
        self.drawn: list[list[str]] = []

    def render(self, draw_data) -> None:
        self.drawn.append([dl._owner_name for dl in draw_data.cmd_lists])


def _draw_frame(app: Explorer):
    from imgui_bundle import imgui

    panel = app.panel()
    imgui.get_io().display_size = imgui.ImVec2(*SIZE)
    imgui.new_frame()
    layout = arrange(SIZE, panel.width, False, 40.0)
    report = ViewReport(SIZE, layout, (64, 36), Status(CONVERGED, 1.0, 4, 4, (64, 36)), False, 0.05, 16.0, 8.0, 1,
                        EffectCosts(), [])
    asked = panel.draw(app.state, report)
    imgui.render()
    return imgui.get_draw_data(), asked


def test_an_unchanged_panel_is_not_drawn_again_and_a_changed_one_is(renderer, tmp_path):
    app = Explorer(scene_of("mandelbulb"), tmp_path)
    try:
        backend = RecordingBackend()
        cache = PanelCache(renderer.ctx, backend)
        canvas = renderer.ctx.framebuffer(color_attachments=[renderer.ctx.texture(SIZE, 4)])
        view = CanvasView(canvas)
        for _ in range(2):  # imgui lays a window out in its first frames
            data, _ = _draw_frame(app)
            cache.render(data, SIZE, view, canvas)
        settled, drawn, lacking = cache.redrawn, len(backend.drawn), len(view.lacking)
        for _ in range(3):
            data, _ = _draw_frame(app)
            cache.render(data, SIZE, view, canvas)
        assert len(view.shown) == 5  # the canvas went to the window every frame
        assert cache.redrawn == settled and cache.kept == 3
        assert all(PANEL not in names for names in backend.drawn[drawn:])  # nothing of the panel drawn again
        assert len(view.lacking) == lacking  # and nothing of it copied to the window again
        view.displays_made = 2  # a new canvas: its panel is gone
        data, _ = _draw_frame(app)
        cache.render(data, SIZE, view, canvas)
        assert cache.redrawn == settled + 1
        from imgui_bundle import imgui

        x, y, w, h = app.widgets()["button.undo"]
        imgui.get_io().add_mouse_pos_event(x + w / 2, y + h / 2)  # hovered: the button is drawn lit
        for _ in range(2):
            data, _ = _draw_frame(app)
            cache.render(data, SIZE, view, canvas)
        assert cache.redrawn == settled + 2
    finally:
        app.close()


def test_the_rectangle_a_window_draws_into_is_its_own(renderer, tmp_path):
    app = Explorer(scene_of("mandelbulb"), tmp_path)
    try:
        data, _ = _draw_frame(app)
        lists = {dl._owner_name: dl for dl in data.cmd_lists}
        panel = _bounds([lists[PANEL]], SIZE, (1.0, 1.0))
        x, y, w, h = app.widgets()["panel"]
        assert panel[0] == 0 and panel[2] <= w + 2 and panel[3] <= SIZE[1]
        splitter = _bounds([lists["##splitter"]], SIZE, (1.0, 1.0))
        assert splitter[2] < 20 and splitter[0] >= w - 2  # a strip beside the panel, not the window
        assert _bounds([lists[PANEL]], SIZE, (2.0, 2.0))[2] > panel[2] * 1.9  # a HiDPI framebuffer
    finally:
        app.close()


def test_the_docked_windows_are_drawn_into_the_canvas_and_nothing_else(renderer, tmp_path):
    """What is drawn outside the docked windows' rectangles (the fractal area) is left as it was."""
    app = Explorer(scene_of("mandelbulb"), tmp_path)
    try:
        ctx = renderer.ctx
        canvas = ctx.framebuffer(color_attachments=[ctx.texture(SIZE, 4)])
        canvas.clear(0.0, 1.0, 0.0, 1.0)
        cache = PanelCache(ctx, RecordingBackend())
        data, _ = _draw_frame(app)
        view = CanvasView(canvas)
        cache.render(data, SIZE, view, canvas)
        assert view.lacking and view.shown == [False]  # what changed, for a window that keeps its pixels
        pixels = np.frombuffer(canvas.read(components=3), np.uint8).reshape(SIZE[1], SIZE[0], 3)
        _, _, pw, _ = app.widgets()["panel"]
        assert (pixels[:, int(pw) + 20:, 1] == 255).all()  # the area, green as it was
        assert (pixels[:, : int(pw) - 2, 1] == 0).all()  # the panel's rectangle: black (nothing drawn)
    finally:
        app.close()


def test_the_status_bars_rectangle_stops_at_the_areas_last_row(tmp_path):
    """Its picture is cleared and copied by this rectangle: a row more was the area's, drawn black."""
    from imgui_bundle import imgui

    from fractalview.explorer import status_bar

    app = Explorer(scene_of("mandelbulb"), tmp_path)
    try:
        app.panel()
        imgui.get_io().display_size = imgui.ImVec2(*SIZE)
        layout = arrange(SIZE, None, False, 40.0)
        text = status_bar.status_text(Status(CONVERGED, 1.0, 4, 4, (64, 36)), 16.0, (64, 36))
        for _ in range(2):
            imgui.new_frame()
            status_bar.draw(text, layout.status_bar, app.panel().widgets)
            imgui.render()
        lists = {dl._owner_name: dl for dl in imgui.get_draw_data().cmd_lists}
        x, y, w, h = _bounds([lists["##status_bar"]], SIZE, (1.0, 1.0))
        assert y + h <= SIZE[1] - layout.status_bar.y  # GL rows from the bottom: not into the area above
        assert x >= layout.status_bar.x
    finally:
        app.close()
