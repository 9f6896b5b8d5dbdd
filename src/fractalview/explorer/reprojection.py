"""The accumulated picture kept across a small camera move: when the view changes, the accumulation (its
colour and the ray length of each pixel's first sample) is kept as the anchor, and the anchor is
reprojected into the new camera through that depth (shaders/explorer/reproject.frag), as temporal
anti-aliasing does. The reprojected picture (the history) stands where the new view has no samples of
its own yet, in place of the coarse preview; the new samples replace it as they come.

Only what a camera can explain is reprojected: the anchor's scene and the new one must be the same but
for the camera, without depth of field (a lens's blur is not a place) or a shutter (motion blur
accumulates other times). A resize (the panel toggled) reprojects too: the anchor keeps its own size.
"""

from __future__ import annotations

import dataclasses

import moderngl

from ..compose.shader_build import vertex_source
from ..library import catalog
from ..model.scene import Scene
from ..rendering.renderer import _camera_uniforms

SHADER = "explorer/reproject.frag"


class Reprojection:
    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self._program = ctx.program(vertex_shader=vertex_source(), fragment_shader=catalog.read_shader(SHADER))
        self._vao = ctx.vertex_array(self._program, [])
        self.anchor_scene: Scene | None = None
        self.anchor_size = (0, 0)
        self._anchor = None  # (colour, depth, framebuffer of both)
        self.history = None  # RGBA8 of the area: the anchor seen from the camera last projected to
        self._history_fbo = None
        self.history_size = (0, 0)
        self.shown = False  # the history stands in for the preview now

    def keep(self, source: moderngl.Framebuffer, size: tuple[int, int], scene: Scene) -> None:
        """The accumulation as the anchor: `source` holds its colour sums and first-sample depths."""
        if self.anchor_size != size:
            self._release_anchor()
            colour = self.ctx.texture(size, 4, dtype="f4")
            colour.filter = (moderngl.LINEAR, moderngl.LINEAR)  # sampled between pixels (reproject.frag)
            colour.repeat_x = colour.repeat_y = False
            depth = self.ctx.texture(size, 1, dtype="f4")
            self._anchor = (colour, depth, self.ctx.framebuffer(color_attachments=[colour, depth]))
            self.anchor_size = size
        self.ctx.copy_framebuffer(self._anchor[2], source)
        self.anchor_scene = scene

    def forget(self) -> None:
        self.anchor_scene, self.shown = None, False

    def usable(self, scene: Scene) -> bool:
        return self.anchor_scene is not None and same_but_camera(self.anchor_scene, scene)

    def project(self, scene: Scene, size: tuple[int, int]) -> bool:
        """The anchor as `scene`'s camera sees it, into the history; False (and nothing shown) where the
        anchor cannot stand for it."""
        self.shown = self.usable(scene)
        if not self.shown:
            return False
        if self.history_size != size:
            self._release_history()
            self.history = self.ctx.texture(size, 4)
            self.history.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self._history_fbo = self.ctx.framebuffer(color_attachments=[self.history])
            self.history_size = size
        program = self._program
        for prefix, camera in (("u_old", self.anchor_scene.camera), ("u_new", scene.camera)):
            values = _camera_uniforms(camera)
            program[f"{prefix}_pos"].value = values["u_cam_pos"]
            program[f"{prefix}_forward"].value = values["u_cam_forward"]
            program[f"{prefix}_right"].value = values["u_cam_right"]
            program[f"{prefix}_up"].value = values["u_cam_up"]
            program[f"{prefix}_tan"].value = values["u_tan_half_fov"]
        program["u_anchor_size"].value = tuple(float(v) for v in self.anchor_size)
        program["u_size"].value = tuple(float(v) for v in size)
        colour, depth, _ = self._anchor
        colour.use(0)
        depth.use(1)
        program["u_anchor"].value = 0
        program["u_anchor_depth"].value = 1
        self.ctx.disable(moderngl.BLEND)
        self._history_fbo.use()
        self.ctx.viewport = (0, 0, *size)
        self._vao.render(moderngl.TRIANGLES, vertices=3)
        return True

    def _release_anchor(self) -> None:
        if self._anchor is not None:
            self.ctx.screen.use()  # never release a bound framebuffer
            for thing in reversed(self._anchor):
                thing.release()
            self._anchor, self.anchor_size, self.anchor_scene = None, (0, 0), None

    def _release_history(self) -> None:
        if self.history is not None:
            self.ctx.screen.use()
            self._history_fbo.release()
            self.history.release()
            self.history, self.history_size = None, (0, 0)


def same_but_camera(a: Scene, b: Scene) -> bool:
    """Whether `b` is `a` seen from another camera (the animation's table aside, which draws nothing of
    its own unless a shutter blurs it), with a pinhole lens in both."""
    if a.camera["aperture"] or b.camera["aperture"]:
        return False
    if any(s.animation is not None and s.animation.shutter > 0 for s in (a, b)):
        return False
    return dataclasses.replace(a, camera=b.camera, animation=None) == dataclasses.replace(b, animation=None)
