"""A rectangle of one framebuffer copied onto a rectangle of another, scaled with linear filtering or
copied pixel for pixel: what moderngl's copy_framebuffer (the whole framebuffer, unscaled) does not do.
On llvmpipe a blit is the cheapest way to fill pixels: scaling a preview up to a 900x690 area takes
4.4 ms by blit and 8 ms by the simplest sampling shader (docs/explorer.md)."""

from __future__ import annotations


def blit(source, src: tuple[int, int, int, int], target, dst: tuple[int, int, int, int], linear: bool = True) -> None:
    """(x, y, w, h) of `source` onto (x, y, w, h) of `target`, in GL pixels (y from the bottom); both
    moderngl framebuffers. `target` is left bound, through moderngl, which keeps track of what is."""
    from OpenGL import GL  # here: app.py turns PyOpenGL's error checks off before its first import

    GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, source.glo)
    GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, target.glo)
    sx, sy, sw, sh = src
    dx, dy, dw, dh = dst
    GL.glBlitFramebuffer(sx, sy, sx + sw, sy + sh, dx, dy, dx + dw, dy + dh, GL.GL_COLOR_BUFFER_BIT,
                         GL.GL_LINEAR if linear else GL.GL_NEAREST)
    target.use()
