"""Test tiers: pure-Python tests need nothing; GL tests share one headless EGL context per session
and check for GL errors around each test."""

from __future__ import annotations

import contextlib
import dataclasses
import io
import os
import re
import shutil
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
# Mesa's on-disk shader cache would live under that empty XDG_CACHE_HOME: kept under the build tree
# instead, so that a program compiled once (llvmpipe's JIT) is read back by every later process and run
# (tests/test_startup.py measures a cold start with a folder of its own).
MESA_CACHE = ROOT / "build" / "mesa-shader-cache"
MESA_CACHE.mkdir(parents=True, exist_ok=True)  # Mesa makes the cache's folder, not its parents (else: none)
os.environ["MESA_SHADER_CACHE_DIR"] = str(MESA_CACHE)
os.environ.pop("MESA_SHADER_CACHE_DISABLE", None)
# Each CLI and explorer process the tests start imports fractalview: compiled once into __pycache__,
# not again by each process (some environments set this to keep checkouts clean).
os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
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


# --- the real explorer under Xvfb (e2e_x11.py): one X server and one snapshot of the checkout a run ----------

def pytest_collection_modifyitems(config, items):
    """Under pytest-xdist's loadgroup (the Makefile's): every test that drives the real explorer goes to one
    worker, so the run starts one X server (the x fixture lives a process); every other file keeps to one
    worker, as loadfile had it (its module fixtures made once)."""
    for item in items:
        group = "x11" if "x" in getattr(item, "fixturenames", ()) else item.nodeid.split("::")[0]
        item.add_marker(pytest.mark.xdist_group(group))


@pytest.fixture(scope="session")
def x():
    from e2e_x11 import XServer

    server = XServer()
    yield server
    server.stop()


@pytest.fixture(scope="session")
def snapshot(tmp_path_factory):
    """The explorer runs from a copy of the checkout taken when the run starts, so that edits other
    people save into shaders/ meanwhile cannot reach it in the middle of a test (it would hot-reload)."""
    return copy_of_the_checkout(tmp_path_factory.mktemp("snapshot"))


@pytest.fixture
def explorers(x, tmp_path, snapshot):
    """start(scene, name, env, **options): an Explorer on the shared X server, killed after the test."""
    from e2e_x11 import Explorer

    started = []

    def start(scene=ROOT / "scenes" / "mandelbulb.toml", name="run", env=None, **kw):
        env = {"PYTHONPATH": str(snapshot / "src"), **(env or {})}
        explorer = Explorer(x, tmp_path / f"{name}{len(started)}", scene, env=env, **kw)
        started.append(explorer)
        return explorer

    yield start
    for explorer in started:
        explorer.kill()


def copy_of_the_checkout(tmp_path):
    """src/, shaders/, scenes/, palettes/ and the gallery's pictures (the scene browser's thumbnails) in a
    scratch folder: a test may break a shader there, not here."""
    root = tmp_path / "checkout"
    for folder in ("src", "shaders", "scenes", "palettes", "docs/gallery"):
        shutil.copytree(ROOT / folder, root / folder, ignore=shutil.ignore_patterns("__pycache__"))
    return root


# --- the command line, in this process -------------------------------------------------------------

@dataclasses.dataclass
class Ran:
    """What a command gave, as subprocess.run(..., capture_output=True, text=True) has it."""
    returncode: int
    stdout: str
    stderr: str


def cli(*args, cwd=None) -> Ran:
    """`fractalview ARGS` through cli.main in this process: the same parsing, messages and exit status
    as the console script, without a new interpreter, its imports and its GL context for each call
    (its renderer is this session's, so a program compiled once serves every call). The real entry point
    keeps tests of its own (tests/test_cli.py, test_input_limits.py: signals, pipes, start-up)."""
    from fractalview.cli import main

    out, err = io.StringIO(), io.StringIO()
    before = os.getcwd()
    try:
        if cwd is not None:
            os.chdir(cwd)
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                status = main([str(a) for a in args])
            except SystemExit as exc:  # argparse's usage errors
                status = exc.code if isinstance(exc.code, int) else 2
    finally:
        os.chdir(before)
    return Ran(status, out.getvalue(), err.getvalue())
