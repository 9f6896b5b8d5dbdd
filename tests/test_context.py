"""The headless context: EGL where there is one, the platform's own standalone context elsewhere."""

import moderngl
import pytest

from fractalview.rendering import context
from fractalview.rendering.context import ContextError


def test_without_egl_the_platforms_own_context_is_used(monkeypatch):
    asked = []

    class Made:
        info = {"GL_RENDERER": "some GPU"}

    def create_context(standalone=False, backend=None, require=None):
        asked.append(backend)
        if backend == "egl":
            raise OSError("libEGL.so: cannot open shared object file")  # as on macOS or Windows
        return Made()

    monkeypatch.setattr(moderngl, "create_context", create_context)
    assert isinstance(context.new_headless_context(), Made) and asked == ["egl", None]


def test_with_neither_the_error_names_both_in_one_line(monkeypatch):
    def create_context(standalone=False, backend=None, require=None):
        raise OSError(f"no {backend or 'native'} here")

    monkeypatch.setattr(moderngl, "create_context", create_context)
    with pytest.raises(ContextError) as caught:
        context.new_headless_context()
    message = str(caught.value)
    assert "\n" not in message and "no egl here" in message and "no native here" in message


def test_the_real_context_is_had():
    # the process's own: a new context would be made current on this thread, and the session's renderer
    # would then draw without its own (GL_INVALID_OPERATION in every later test)
    ctx = context.headless_context()
    assert ctx.version_code >= 330 and ctx is context.headless_context()
