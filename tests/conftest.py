"""Test tiers: pure-Python tests need nothing; GL tests share one headless EGL context per session
and check for GL errors around each test."""

from __future__ import annotations

import contextlib
import os
import re
import tempfile
from pathlib import Path

import numpy as np
import pytest

import fractalview
from fractalview.library import catalog
from fractalview.library.paths import scenes_dir

ROOT = Path(__file__).resolve().parent.parent

# The suite sees the package's formulas alone, whatever the machine's user keeps in ~/.local/share/fractalview
# (a test that wants user formulas gives its own folder: tests/test_user_formulas.py).
os.environ["XDG_DATA_HOME"] = tempfile.mkdtemp(prefix="fractalview-tests-data-")
os.environ["XDG_CACHE_HOME"] = tempfile.mkdtemp(prefix="fractalview-tests-cache-")  # formulas from pictures
os.environ.pop("FRACTALVIEW_PATH", None)


@pytest.fixture(scope="session")
def renderer():
    return fractalview.default_renderer()


@pytest.fixture(autouse=True)
def _gl_error_check(request):
    if "renderer" not in request.fixturenames:
        yield
        return
    ctx = request.getfixturevalue("renderer").ctx
    ctx.error  # clear anything left from before
    yield
    assert ctx.error == "GL_NO_ERROR"


def scene_of(name: str):
    return fractalview.load_scene(scenes_dir() / f"{name}.toml")


def fractal_names() -> list[str]:
    return list(catalog.fractals())


def assert_finite_frame(frame) -> None:
    assert np.isfinite(frame.color).all(), "NaN/Inf in colour"
    assert not np.isnan(frame.depth).any(), "NaN in depth"
    assert np.isfinite(frame.depth[frame.hit]).all()
    assert np.isfinite(frame.normal).all(), "NaN/Inf in normals"


class RecordingParams(dict):
    """A params table that remembers which keys were read: a reference module must read every key its
    GLSL file declares."""

    def __init__(self, values):
        super().__init__(values)
        self.read = set()

    def __getitem__(self, key):
        self.read.add(key)
        return super().__getitem__(key)

    def get(self, key, default=None):
        self.read.add(key)
        return super().get(key, default)


_GLOBAL = re.compile(r"^(?:uniform\s+|const\s+)?\w+\s+(\w+)\s*(?:[;=(\[]|$)|^\s*#\s*define\s+(\w+)", re.M)


def glsl_globals(text: str) -> list[str]:
    """The names a GLSL file declares at its top level (uniforms, constants, functions, #defines): the
    shader builder renames a file's NAME_ prefix per instance, so each must carry it."""
    return [a or b for a, b in _GLOBAL.findall(text)]


@contextlib.contextmanager
def imgui_frames():
    """A headless imgui context for drawing panel code without a window (no font texture, no backend);
    yields a function that draws one frame: frame(draw) runs draw() inside a window named "panel"."""
    from imgui_bundle import imgui

    context = imgui.create_context()
    try:
        io = imgui.get_io()
        io.set_ini_filename(None)
        io.display_size = imgui.ImVec2(800, 900)
        io.backend_flags |= imgui.BackendFlags_.renderer_has_textures  # no font texture to build
        io.delta_time = 1 / 60

        def frame(draw):
            imgui.new_frame()
            imgui.begin("panel")
            draw()
            imgui.end()
            imgui.end_frame()

        yield frame
    finally:
        imgui.destroy_context(context)
