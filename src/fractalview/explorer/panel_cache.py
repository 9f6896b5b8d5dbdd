"""imgui's draw with the panel drawn again only when it changed. The picture of the windows docked
beside the fractal area (the panel, the splitter, the status bar, whose numbers change four times a
second) is kept in the view's display (gl_view.py), the framebuffer copied onto the window every frame,
so that unchanged, they cost nothing at all; the overlays, popups and tooltips are drawn onto the
window every frame after that copy.
Flying at 1280x720 on llvmpipe, imgui's draw took 7.7 ms a frame before (docs/explorer.md).

What "changed" means is what imgui would draw: the panel's draw lists (vertices, indices, clip
rectangles, textures), compared by checksum each frame (0.06 ms for the panel's 1400 vertices). A
window that imgui orders below the panel and overlaps it would be drawn over it (none does: the panel
is docked at the window's edge).
"""

from __future__ import annotations

import ctypes
import zlib

import moderngl
import numpy as np
from imgui_bundle import imgui

from .blit import blit

PANEL = "fractalview"  # the panel's imgui window (panel.py); its child windows are named PANEL/...
DOCKED = (PANEL, "##splitter", "##status_bar")  # the windows docked beside the area (dock.py, status_bar.py)


class PanelCache:
    def __init__(self, ctx: moderngl.Context, backend, owners: tuple[str, ...] = DOCKED):
        self.ctx, self.backend, self.owners = ctx, backend, owners
        self._fbo = None
        self._size = (0, 0)
        self._signatures: dict[str, tuple] = {}  # per docked window: what it drew when last drawn
        self.redrawn = 0  # frames the panel was drawn (for the tests and the bench)
        self.kept = 0  # frames its picture was kept
        self._over = False  # windows were drawn over the area last frame (popups, tooltips, overlays)

    def render(self, draw_data, framebuffer_size: tuple[int, int], view, screen) -> None:
        """Draw imgui's frame onto `screen`, the window's framebuffer. `view`: the GLView whose display
        is copied onto the window by its show() (None: nothing is drawn this frame, a minimised window)."""
        groups: dict[str, list] = {}
        others = []
        for dl in draw_data.cmd_lists:
            owner = self._owner(dl)
            (groups.setdefault(owner, []) if owner is not None else others).append(dl)
        was_over, self._over = self._over, bool(others)  # drawn over the area now or a frame ago: all of it again
        over = bool(others)
        if view is None or PANEL not in groups or min(framebuffer_size) <= 0:  # minimised, or no panel (F1)
            if view is not None:
                view.show(framebuffer_size, everything=True)
            self.backend.render(draw_data)
            return
        self._fit(framebuffer_size)
        scale = tuple(draw_data.framebuffer_scale)
        for owner, lists in groups.items():  # each docked window apart: the bar's numbers leave the panel be
            rect = _bounds(lists, framebuffer_size, scale)  # before the backend scales them
            signature = (framebuffer_size, view.displays_made, rect, tuple(_checksum(dl) for dl in lists))
            if signature == self._signatures.get(owner):
                self.kept += owner == PANEL
                continue
            self._signatures[owner] = signature
            self.redrawn += owner == PANEL
            if rect is None:
                continue
            self._fbo.clear(0.0, 0.0, 0.0, 1.0, viewport=rect)  # as the window is where they lie: black
            self._fbo.use()
            self.backend.render(_subset(draw_data, lists))
            blit(self._fbo, rect, view.display_fbo, rect, linear=False)
            view.screen_lacks(rect)
        view.show(framebuffer_size, everything=over or was_over)
        if others:
            self.backend.render(_subset(draw_data, others))

    def _owner(self, draw_list) -> str | None:
        """The docked window a draw list belongs to (its child windows are named OWNER/...), or None."""
        name = draw_list._owner_name
        return next((owner for owner in self.owners if name == owner or name.startswith(owner + "/")), None)

    def _fit(self, size: tuple[int, int]) -> None:
        if size == self._size:
            return
        if self._fbo is not None:
            self.ctx.screen.use()
            self._fbo.color_attachments[0].release()
            self._fbo.release()
        self._fbo = self.ctx.framebuffer(color_attachments=[self.ctx.texture(size, 4)])
        self._size, self._signatures = size, {}


def _subset(draw_data, lists):
    subset = imgui.ImDrawData()
    subset.display_pos, subset.display_size = draw_data.display_pos, draw_data.display_size
    subset.framebuffer_scale = draw_data.framebuffer_scale
    subset.valid = True
    for dl in lists:
        subset.add_draw_list(dl)
    return subset


def _checksum(dl) -> tuple:
    vertices = ctypes.string_at(dl.vtx_buffer.data_address(), dl.vtx_buffer.size() * imgui.VERTEX_SIZE)
    indices = ctypes.string_at(dl.idx_buffer.data_address(), dl.idx_buffer.size() * imgui.INDEX_SIZE)
    commands = tuple((tuple(c.clip_rect), c.tex_ref.get_tex_id(), c.elem_count, c.idx_offset, c.vtx_offset)
                     for c in dl.cmd_buffer)
    return zlib.crc32(vertices), zlib.crc32(indices), commands


def _bounds(lists, framebuffer_size: tuple[int, int], scale: tuple[float, float]) -> tuple[int, int, int, int] | None:
    """The pixels the lists draw into, in GL pixels from the bottom: the box around their vertices
    (the antialiased fringe's are vertices too; a pixel more would be the area's: the status bar's top
    edge is the area's last row) within the union of their clip rectangles,
    times the framebuffer's scale. Not the clip rectangles alone: a list may clip to the whole window
    (the splitter's does), and what lies outside its window is the fractal's."""
    x0 = y0 = float("inf")
    x1 = y1 = float("-inf")
    cx0 = cy0 = float("inf")
    cx1 = cy1 = float("-inf")
    for dl in lists:
        count = dl.vtx_buffer.size()
        if count:
            raw = ctypes.string_at(dl.vtx_buffer.data_address(), count * imgui.VERTEX_SIZE)
            xy = np.frombuffer(raw, np.float32).reshape(count, imgui.VERTEX_SIZE // 4)[:, :2]
            lo, hi = xy.min(axis=0), xy.max(axis=0)
            x0, y0, x1, y1 = min(x0, lo[0]), min(y0, lo[1]), max(x1, hi[0]), max(y1, hi[1])
        for c in dl.cmd_buffer:
            a, b, c_, d = c.clip_rect
            cx0, cy0, cx1, cy1 = min(cx0, a), min(cy0, b), max(cx1, c_), max(cy1, d)
    x0, y0, x1, y1 = max(x0, cx0), max(y0, cy0), min(x1, cx1), min(y1, cy1)
    x0, x1, y0, y1 = x0 * scale[0], x1 * scale[0], y0 * scale[1], y1 * scale[1]
    w, h = framebuffer_size
    x0, x1 = max(0, int(x0)), min(w, int(x1 + 0.999))
    y0, y1 = max(0, int(y0)), min(h, int(y1 + 0.999))
    if x1 <= x0 or y1 <= y0:
        return None
    return x0, h - y1, x1 - x0, y1 - y0
