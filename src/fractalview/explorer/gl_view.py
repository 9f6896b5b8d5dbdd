"""The GL side of the window: the buffers the progressive scheduler's jobs draw into, and the picture
put on the screen in the fractal area beside the panel.

    preview   an 8-bit texture of the fractal area's size; a preview job draws a reduced image into its
              lower-left corner, with one more column and row of the view beyond its edges, so that
              scaling it up with linear filtering blends its edge pixels with what lies past them
    accum     a float texture of the area's size; tile jobs add their colour in place (alpha counts samples)
    depth     a float texture of the area's size: the ray length of each pixel's first sample, for the
              reprojection that keeps the picture across a small camera move (reprojection.py)
    display   8-bit, of the window's framebuffer's size, the picture at the area's place in it: accum / alpha
              where a pixel has samples, else the preview scaled up; recomposed only where this frame's
              draws landed, then copied to the window every frame (composing the whole window costs about
              20 ms on llvmpipe; the copy about 1 ms, and it has no offset: hence the display's size).
              Beside the area it holds the docked windows' picture (panel_cache.py). While only the
              preview is shown (moving), show() scales it straight onto the window by a linear blit and
              takes the rest from the display: no present pass (15 ms for a 900x690 area on llvmpipe,
              the blit 4.4 ms) and no second copy of the area
    drawn_at  a float texture of the area's size: when the first full-resolution pass reached each pixel.
              The picture fades from the preview to the refined pixels over FADE_S from then, rather than
              popping tile by tile (later passes change a pixel too little to be seen).

Jobs draw with an explicit program (Programs keeps the last good one when a shader breaks), using the
renderer's own uniforms, so the window shows exactly what `fractalview render` would.
"""

from __future__ import annotations

import time

import moderngl
import numpy as np

from ..compose.shader_build import vertex_source
from ..library import catalog
from ..model.scene import Scene
from ..rendering.renderer import Renderer
from .blit import blit
from .progressive import Job
from .reprojection import Reprojection

PRESENT_FILE = "explorer/present.frag"  # the picture on the window, from the accumulation and the preview

FADE_S = 0.25  # from the preview to the first refined pass: long enough to see no pop, short enough to wait for
GESTURE_S = 0.25  # a move's first frames, within this of the last still picture: reprojected (a small drag)


class GLView:
    def __init__(self, ctx: moderngl.Context, renderer: Renderer, screen: moderngl.Framebuffer | None = None,
                 clock=time.perf_counter):
        """screen: where present() puts the picture (default the window's framebuffer; an offscreen one
        for the explorer benchmark, which has no window). clock: seconds, for the fades."""
        self.ctx, self.renderer = ctx, renderer
        self._epoch, self._clock = clock(), clock  # drawn_at holds seconds since the epoch: float32 keeps ms
        self._fading: list[tuple[tuple[int, int, int, int], float]] = []  # (x0, y0, x1, y1), drawn at
        self.screen = screen if screen is not None else ctx.screen
        self._present = ctx.program(vertex_shader=vertex_source(), fragment_shader=catalog.read_shader(PRESENT_FILE))
        self._present_vao = ctx.vertex_array(self._present, [])
        self.size = (0, 0)
        self.preview_size = (1, 1)
        self._buffers: list = []
        self._tile_fbo = None
        self._warm_fbos: list | None = None  # 1x1 targets of each kind, for warm()
        self._tile_size = (0, 0)
        self._accum_empty = True
        self._accum_scene: Scene | None = None  # what the first pass drew
        self.reprojection = Reprojection(ctx)
        self._kept_at = -1e9  # when the anchor was last kept (clock seconds)
        self._dirty: list[int] | None = None  # x0, y0, x1, y1 (GL, from the bottom) to recompose
        self._display_at: tuple | None = None  # (framebuffer size, area origin) the display was made for
        self.displays_made = 0  # how many displays were made: what was drawn beside the area is gone with one
        self.screen_kept = False  # the window's back buffer keeps its pixels across a swap (back_buffer.py)
        self._on_screen: list[tuple[int, int, int, int]] | None = None  # display rects the window lacks; None: all

    # --- buffers ------------------------------------------------------------------------------------

    def resize(self, size: tuple[int, int]) -> None:
        if size == self.size:
            return
        if self.size != (0, 0):
            self._keep_anchor()  # the picture of the old size, reprojected into the new (the panel toggled)
        self._unbind()
        for thing in self._buffers:
            thing.release()
        w, h = size
        self.preview = self.ctx.texture((w, h), 4)  # 8-bit: llvmpipe filters these several times faster
        self.preview.filter = (moderngl.LINEAR, moderngl.LINEAR)
        self.preview_fbo = self.ctx.framebuffer(color_attachments=[self.preview])
        self.accum = self.ctx.texture((w, h), 4, dtype="f4")
        self.accum.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.accum_fbo = self.ctx.framebuffer(color_attachments=[self.accum])
        self.depth = self.ctx.texture((w, h), 1, dtype="f4")
        self.depth.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.accum_depth_fbo = self.ctx.framebuffer(color_attachments=[self.accum, self.depth])  # the first pass
        self.drawn_at = self.ctx.texture((w, h), 1, dtype="f4")
        self.drawn_at.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.drawn_at_fbo = self.ctx.framebuffer(color_attachments=[self.drawn_at])
        self._buffers = [self.preview_fbo, self.preview, self.accum_fbo, self.accum_depth_fbo, self.accum, self.depth,
                         self.drawn_at_fbo, self.drawn_at]
        self._release_display()  # made again by present(), for the new area
        self.size, self.preview_size = size, (1, 1)
        self.preview_fbo.clear(0.0, 0.0, 0.0, 0.0)
        self._accum_empty = True  # the new buffers hold nothing yet (the old picture is the anchor)
        self.discard_accumulation()

    def _fit_display(self, framebuffer_size: tuple[int, int], origin: tuple[int, int]) -> None:
        if self._display_at == (framebuffer_size, origin):
            return
        self._release_display()
        self.display = self.ctx.texture(framebuffer_size, 4)
        self.display_fbo = self.ctx.framebuffer(color_attachments=[self.display])
        self.display_fbo.clear(0.0, 0.0, 0.0, 1.0)
        self._display_at = (framebuffer_size, origin)
        self.displays_made += 1
        self._on_screen = None
        self._touch(0, 0, *self.size)

    def _release_display(self) -> None:
        if self._display_at is not None:
            self._unbind()
            self.display_fbo.release()
            self.display.release()
            self._display_at = None

    def _unbind(self) -> None:
        """Bind the window's framebuffer: never release a bound one (Mesa leaves an error behind)."""
        if self.screen is not None:
            self.screen.use()

    # --- drawing ------------------------------------------------------------------------------------

    def draw(self, pair, scene: Scene, image: tuple[int, int], region: tuple[int, int, int, int],
             fbo: moderngl.Framebuffer, at: tuple[int, int], jitter=(0.0, 0.0), blend: bool = False,
             lens_sample=(0.0, 0.0), footprint_height: int | None = None) -> None:
        """Draw `region` (y from the top) of an image of size `image`, its lower-left corner landing
        at pixel `at` of `fbo`, added to what is there when `blend`. A program compiled to read the cone
        pre-pass (Programs asks for it where the scene has [quality] cone) gets it drawn first, unblended,
        into the renderer's own target."""
        program, vao = pair
        width, height = image
        x, y, w, h = region
        if program.get("u_cone_start", None) is not None:  # compiled to read a pre-pass: it gets one
            self.renderer.cone_pass(scene, width, height, (x, height - y - h), (w, h), program)
        self.renderer.set_uniforms(program, scene, width, height, footprint_height)
        fbo.use()
        self.ctx.viewport = (at[0], at[1], w, h)
        program["u_tile_origin"].value = (float(x - at[0]), float(height - y - h - at[1]))
        uniform = program.get("u_jitter", None)
        if uniform is not None:
            uniform.value = tuple(jitter)
        uniform = program.get("u_lens", None)  # the sample's point of the lens (depth of field)
        if uniform is not None:
            uniform.value = tuple(lens_sample)
        if blend:
            self.ctx.enable(moderngl.BLEND)
            self.ctx.blend_func = moderngl.ONE, moderngl.ONE
            self.ctx.blend_equation = moderngl.FUNC_ADD
            if len(fbo.color_attachments) > 1:  # the colour adds up; the depth beside it is written as it is
                from OpenGL import GL

                GL.glDisablei(GL.GL_BLEND, 1)
        try:
            vao.render(moderngl.TRIANGLES, vertices=3)
        finally:
            if blend:
                self.ctx.disable(moderngl.BLEND)

    def run(self, job: Job, pair, scene: Scene, shown: Scene | None = None) -> None:
        """Carry out one scheduler job, drawing `scene`; `shown`: the scene it is a picture of, where that
        is another (a preview's draft quality), for the reprojection to compare with what it keeps."""
        shown = scene if shown is None else shown
        self.ctx.disable(moderngl.BLEND)
        if job.kind == "preview":
            # marched at the area's own pixel footprint: a sparse sampling of the refined picture, whose
            # surfaces it shows where they are (at its coarse pixels' footprint they swelled); a column and
            # a row more, past the right and top edges, for the scaling up to blend the edges with
            x, y, w, h = job.region
            self.draw(pair, scene, job.image, (x, y - 1, w + 1, h + 1), self.preview_fbo, (0, 0),
                      footprint_height=self.size[1])
            self.preview_size = job.image
            if not self._accum_empty:  # what was accumulated belongs to another view
                self.discard_accumulation()
            # the first frames of a move show the last picture reprojected; later ones the preview alone
            # (a reprojection a frame would cost what a bigger preview does)
            if self._clock() - self._kept_at < GESTURE_S:
                self.reprojection.project(shown, self.size)
            else:
                self.reprojection.shown = False
            self._touch(0, 0, *self.size)
            return
        if job.restart:
            self.discard_accumulation()
            self.reprojection.project(shown, self.size)  # where the first pass has not been yet
        self._accum_empty = False
        x, y, w, h = job.region
        first = job.sample == 0
        if first:
            self._accum_scene = shown
        self.draw(pair, scene, job.image, job.region, self.accum_depth_fbo if first else self.accum_fbo,
                  (x, self.size[1] - y - h), job.jitter, blend=True, lens_sample=job.lens)
        box = (x, self.size[1] - y - h, x + w, self.size[1] - y)
        if job.sample == 0:  # these pixels showed the preview until now: fade them in
            now = self._clock() - self._epoch
            self.drawn_at_fbo.clear(red=now, viewport=(box[0], box[1], w, h))
            self._fading.append((box, now))
        self._touch(*box)

    def _touch(self, x0: int, y0: int, x1: int, y1: int) -> None:
        d = self._dirty
        self._dirty = [x0, y0, x1, y1] if d is None else [min(d[0], x0), min(d[1], y0), max(d[2], x1), max(d[3], y1)]

    def _keep_anchor(self) -> None:
        if not self._accum_empty and self._accum_scene is not None:
            self.reprojection.keep(self.accum_depth_fbo, self.size, self._accum_scene)
            self._kept_at = self._clock()

    def discard_accumulation(self) -> None:
        self._keep_anchor()
        self.accum_depth_fbo.clear(0.0, 0.0, 0.0, 0.0)
        self._fading = []  # the preview is shown again everywhere
        self._accum_empty = True
        self._touch(0, 0, *self.size)

    @property
    def fading(self) -> bool:
        """Refined pixels are still fading in: the picture changes on its own for a few frames."""
        return bool(self._fading)

    def present(self, framebuffer_size: tuple[int, int], origin: tuple[int, int] = (0, 0)) -> None:
        """Put the picture on the window's framebuffer with its lower-left corner at `origin` (the fractal
        area's, beside the panel; the panel and the status bar are drawn afterwards)."""
        self.compose(framebuffer_size, origin)
        self.show(framebuffer_size)

    def compose(self, framebuffer_size: tuple[int, int], origin: tuple[int, int] = (0, 0)) -> None:
        """The picture into the display, where it changed; the display's pixels beside the area are the
        caller's (the panel's picture: panel_cache.py)."""
        self.ctx.disable(moderngl.BLEND)
        self._fit_display(framebuffer_size, origin)
        now = self._clock() - self._epoch
        for box, _ in self._fading:
            self._touch(*box)  # composed again each frame until faded in (and once more, at full)
        self._fading = [(box, t) for box, t in self._fading if now - t < FADE_S]
        if self.previewing:
            return  # show() scales the preview straight onto the window; the area stays dirty for later
        if self._dirty is not None:
            x0, y0, x1, y1 = self._dirty
            self._dirty = None
            self.screen_lacks((origin[0] + x0, origin[1] + y0, x1 - x0, y1 - y0))
            self.display_fbo.use()
            self.ctx.viewport = (origin[0] + x0, origin[1] + y0, x1 - x0, y1 - y0)
            self.accum.use(0)
            self.preview.use(1)
            self._present["u_accum"].value = 0
            self._present["u_preview"].value = 1
            self._present["u_accumulating"].value = not self._accum_empty
            self._present["u_origin"].value = tuple(origin)
            self._present["u_size"].value = tuple(float(v) for v in self.size)
            self._present["u_preview_size"].value = tuple(float(v) for v in self.preview_size)
            self.drawn_at.use(2)
            self._present["u_drawn_at"].value = 2
            self._present["u_now"].value = now
            self._present["u_fade"].value = FADE_S
            history = self.reprojection.shown and self.reprojection.history_size == self.size
            if history:
                self.reprojection.history.use(3)
                self._present["u_history"].value = 3
            self._present["u_history_shown"].value = history
            self._present_vao.render(moderngl.TRIANGLES, vertices=3)

    @property
    def previewing(self) -> bool:
        """Only the preview is shown (moving): nothing accumulated, nothing fading in, no reprojection."""
        return self._accum_empty and not self._fading and not self.reprojection.shown

    def screen_lacks(self, rect: tuple[int, int, int, int]) -> None:
        """The display changed in `rect` (GL pixels of the window): show() copies it to a kept window."""
        if self._on_screen is not None:
            self._on_screen.append(rect)

    def show(self, framebuffer_size: tuple[int, int], everything: bool = False) -> None:
        """The display onto the window: one copy, the cheapest fill llvmpipe has. While previewing, the
        preview is scaled straight onto the window's area and the display gives the rest (the panel, the
        status bar). Where the window keeps its pixels across a swap (screen_kept), only what changed is
        written; else, or with `everything` (an overlay was drawn over the area), every pixel, every frame."""
        if self._display_at is None:
            return
        fb, origin = self._display_at
        area = (*origin, *self.size)
        lacking = None if everything or not self.screen_kept else self._on_screen
        self._on_screen = []
        if self.previewing:
            for rect in _around(area, fb) if lacking is None else [r for r in lacking if not _inside(r, area)]:
                blit(self.display_fbo, rect, self.screen, rect, linear=False)
            blit(self.preview_fbo, (0, 0, *self.preview_size), self.screen, area)  # last: over any fringe
        elif lacking is None:
            self.ctx.copy_framebuffer(self.screen, self.display_fbo)
        else:
            for rect in lacking:
                blit(self.display_fbo, rect, self.screen, rect, linear=False)
        self.screen.use()  # imgui's windows are drawn next, into the window
        self.ctx.viewport = (0, 0, *framebuffer_size)

    # --- reading back -------------------------------------------------------------------------------

    def read_accumulation(self) -> np.ndarray:
        """The converged picture, H x W x 3 sRGB, row 0 at the top."""
        w, h = self.size
        raw = np.frombuffer(self.accum_fbo.read(viewport=(0, 0, w, h), components=4, dtype="f4"), np.float32)
        rgba = raw.reshape(h, w, 4)[::-1]
        return rgba[..., :3] / np.maximum(rgba[..., 3:4], 1e-12)

    def draw_offscreen(self, pair, scene: Scene, image: tuple[int, int], region, jitter=(0.0, 0.0),
                       lens_sample=(0.0, 0.0)) -> np.ndarray:
        """Draw a region into a scratch framebuffer and read its colour back (screenshot tiles)."""
        _, _, w, h = region
        self.draw_scratch(pair, scene, image, region, jitter, lens_sample)
        raw = np.frombuffer(self._tile_fbo.read(viewport=(0, 0, w, h), components=4, dtype="f4"), np.float32)
        return raw.reshape(h, w, 4)[::-1, :, :3]

    def warm(self, pair, scene: Scene) -> None:
        """Draw a pixel with the program into each kind of target the view draws to (8-bit previews,
        blended float accumulation, plain float scratch): llvmpipe compiles a program again for each
        target format and blend state, so a program warmed on one still pays the JIT on the others."""
        if self._warm_fbos is None:
            self._warm_fbos = [self.ctx.framebuffer(color_attachments=[self.ctx.texture((1, 1), 4)]),
                               self.ctx.framebuffer(color_attachments=[self.ctx.texture((1, 1), 4, dtype="f4")])]
        eight, floats = self._warm_fbos
        for fbo, blend in ((eight, False), (floats, True), (floats, False)):
            self.draw(pair, scene, (1, 1), (0, 0, 1, 1), fbo, (0, 0), blend=blend)

    def draw_scratch(self, pair, scene: Scene, image: tuple[int, int], region, jitter=(0.0, 0.0),
                     lens_sample=(0.0, 0.0)) -> None:
        """Draw a region into a scratch framebuffer (timing effects, or before reading it back)."""
        _, _, w, h = region
        if self._tile_size[0] < w or self._tile_size[1] < h:
            self._unbind()
            if self._tile_fbo is not None:
                self._tile_fbo.color_attachments[0].release()
                self._tile_fbo.release()
            size = (max(w, self._tile_size[0]), max(h, self._tile_size[1]))
            self._tile_fbo = self.ctx.framebuffer(color_attachments=[self.ctx.texture(size, 4, dtype="f4")])
            self._tile_size = size
        self.ctx.disable(moderngl.BLEND)
        self.draw(pair, scene, image, region, self._tile_fbo, (0, 0), jitter, lens_sample=lens_sample)


def _around(area: tuple[int, int, int, int], size: tuple[int, int]) -> list[tuple[int, int, int, int]]:
    """The rectangles of a framebuffer of `size` outside `area` (x, y, w, h): left, right, below, above."""
    x, y, w, h = area
    width, height = size
    rects = [(0, 0, x, height), (x + w, 0, width - x - w, height), (x, 0, w, y), (x, y + h, w, height - y - h)]
    return [r for r in rects if r[2] > 0 and r[3] > 0]


def _inside(rect: tuple[int, int, int, int], area: tuple[int, int, int, int]) -> bool:
    x, y, w, h = rect
    ax, ay, aw, ah = area
    return ax <= x and ay <= y and x + w <= ax + aw and y + h <= ay + ah
