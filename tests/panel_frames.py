"""The explorer without a window: its state (explorer/state.py), the reducer that changes it, and the
real panel drawn in headless imgui frames, clicked at the widgets' own rectangles. Flows that need no
picture run here, intent by intent, in milliseconds; only a few end-to-end tests need Xvfb."""

from __future__ import annotations

import contextlib
from pathlib import Path

import numpy as np

from fractalview.explorer import reducer
from fractalview.explorer.effect_costs import EffectCosts
from fractalview.explorer.layout import arrange
from fractalview.explorer.progressive import CONVERGED, Status
from fractalview.explorer.settings import Settings
from fractalview.explorer.state import ExplorerState
from fractalview.explorer.view_report import ViewReport

WINDOW = (900, 3000)  # tall: every section of the panel fits, open, without scrolling


class StandInWorld:
    """reducer.World for a test: the area's size, and a finished picture only when one is set."""

    def __init__(self, area_size=(64, 36)):
        self.area_size = area_size
        self.picture: np.ndarray | None = None

    def finished_picture(self, scene, size, samples):
        return self.picture if self.picture is not None and self.picture.shape[:2] == size[::-1] else None

    def tile_side(self) -> int:
        return 32


def state_of(scene, tmp_path: Path, source: str | None = None) -> ExplorerState:
    settings = Settings(screenshots=tmp_path / "shots", window=WINDOW, budget_s=0.066, samples=4, bookmarks=None,
                        frame_log=None, ui_map=None, recent=None, idle_work=False)
    return ExplorerState.opening(scene, source, settings, lambda point: 1.0)


class Explorer:
    """A state, a world and, once `panel()` is called, the panel in a headless imgui context."""

    def __init__(self, scene, tmp_path: Path, source: str | None = None):
        self.state = state_of(scene, tmp_path, source)
        self.world = StandInWorld()
        self._panel = None
        self._stack = contextlib.ExitStack()

    def apply(self, *intents) -> ExplorerState:
        for intent in intents:
            reducer.apply(self.state, intent, self.world)
        return self.state

    # --- the panel ---------------------------------------------------------------------------------------

    def panel(self):
        if self._panel is None:
            from imgui_bundle import imgui

            from fractalview.explorer.panel import Panel

            context = imgui.create_context()
            self._stack.callback(imgui.destroy_context, context)
            io = imgui.get_io()
            io.set_ini_filename(None)
            io.display_size = imgui.ImVec2(*WINDOW)
            io.backend_flags |= imgui.BackendFlags_.renderer_has_textures  # no font texture to build
            io.delta_time = 1 / 60
            self._panel = Panel()
        return self._panel

    def close(self) -> None:
        self._stack.close()

    def frame(self) -> list:
        """One frame of the panel and the overlays; what they asked for is applied, and returned."""
        from imgui_bundle import imgui

        from fractalview.explorer import confirm_dialog, help_overlay

        panel = self.panel()
        imgui.new_frame()
        layout = arrange(WINDOW, panel.width, not self.state.panel_visible, 40.0)
        report = ViewReport(WINDOW, layout, self.world.area_size, Status(CONVERGED, 1.0, 4, 4, self.world.area_size),
                            False, 0.05, 16.0, 8.0, 1, EffectCosts(), [])
        asked = panel.draw(self.state, report)
        for overlay in (help_overlay, confirm_dialog):
            asked += overlay.draw(panel.widgets, self.state, report)
        imgui.end_frame()
        self.apply(*asked)
        return asked

    def widgets(self) -> dict:
        return self.panel().widgets.rects

    def click(self, widget: str) -> list:
        """Press and release the left button at the middle of `widget` as drawn in the last frame; the
        intents those frames asked for."""
        from imgui_bundle import imgui

        asked = self.frame()
        for _ in range(10):  # a window placed by its size (a modal, just opened) settles in a frame or two
            rect = self.widgets().get(widget)
            asked += self.frame()
            if rect is not None and rect == self.widgets().get(widget):
                break
        x, y, w, h = self.widgets()[widget]
        io = imgui.get_io()
        io.add_mouse_pos_event(x + w / 2, y + h / 2)
        asked += self.frame()
        io.add_mouse_button_event(0, True)
        asked += self.frame()
        io.add_mouse_button_event(0, False)
        asked += self.frame()
        return asked + self.frame()  # a widget may act on the frame after the release
