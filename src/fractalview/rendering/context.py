"""The OpenGL context: the caller's current one (the explorer's window), else a headless one: EGL where the
system has it (Linux, no display needed), else the platform's own standalone context (WGL on Windows, CGL
on macOS, GLX on a Linux without libEGL), which is moderngl's default."""

from __future__ import annotations

import moderngl

_headless: moderngl.Context | None = None


class ContextError(Exception):
    """No OpenGL 3.3 context could be had; the message says what to install."""


def get_context() -> moderngl.Context:
    try:
        return moderngl.create_context()  # a context made current by the caller, e.g. a GLFW window
    except Exception:
        return headless_context()


def headless_context() -> moderngl.Context:
    """The process's headless context, made on first use (current on the thread that made it)."""
    global _headless
    if _headless is None:
        _headless = new_headless_context()
    return _headless


def new_headless_context() -> moderngl.Context:
    """A headless context of its own, current on this thread (a farm worker's render thread)."""
    try:
        context = moderngl.create_context(standalone=True, backend="egl", require=330)
    except Exception as egl:
        try:
            context = moderngl.create_context(standalone=True, require=330)
        except Exception as native:
            raise ContextError(
                f"cannot create a headless OpenGL 3.3 context: through EGL ({egl}), nor the platform's own "
                f"({native}); on Debian install libegl1 libegl-mesa0 libgl1-mesa-dri libgles2 "
                "(scripts/install-system-deps.sh)") from None
    if "softpipe" in context.info.get("GL_RENDERER", "").lower():
        raise ContextError("the headless context is Mesa's softpipe, 100x slower than llvmpipe; refusing to "
                           "render with it")
    return context
