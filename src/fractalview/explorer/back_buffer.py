"""Whether the window's back buffer keeps its pixels across a swap, so that a frame need write only
what changed (gl_view.py's show). A software rasteriser swaps by copying its own buffer to the window
(Mesa's llvmpipe under X: measured so), and there the window's pixels are the dearest part of a frame
outside the fractal (about 3 ms of 1280x720 at 2 EPYC cores). A GPU's swap may flip between buffers
instead, whose contents are then a frame or two old: there, and wherever the check below fails, every
pixel is written every frame, which a GPU does in no time. GLX_EXT_buffer_age would say so directly,
but this Mesa's software path does not offer it."""

from __future__ import annotations

import glfw
import numpy as np

SOFTWARE = ("llvmpipe", "softpipe", "swrast")
COLOURS = ((255, 0, 0), (0, 255, 0), (0, 0, 255))  # three in a row: a flip between two or three buffers shows


def kept_across_swaps(ctx, window) -> bool:
    """Draw a colour, swap, read the back buffer back: kept if it still holds that colour, three times.
    Only for a software rasteriser, where a copy is how it swaps."""
    if not any(name in ctx.info["GL_RENDERER"].lower() for name in SOFTWARE):
        return False
    for colour in COLOURS:
        ctx.screen.use()
        ctx.screen.clear(*(c / 255.0 for c in colour), 1.0)
        glfw.swap_buffers(window)
        seen = np.frombuffer(ctx.screen.read(viewport=(0, 0, 1, 1), components=3), np.uint8)
        if tuple(int(v) for v in seen) != colour:
            return False
    return True
