"""What `fractalview render` loads on its way: no window or imgui module (they cost start-up and need a
display), and Mesa's on-disk shader cache, which spares a second run the shader compile."""

from __future__ import annotations

import json
import os
import subprocess
import sys

from conftest import ROOT

WINDOW_MODULES = ("glfw", "imgui_bundle", "OpenGL")


def run_render(tmp_path, env=None, name="out.png"):
    code = ("import json, sys, fractalview.cli\n"
            f"rc = fractalview.cli.main(['render', {str(ROOT / 'scenes' / 'mandelbulb.toml')!r}, '-o', "
            f"{str(tmp_path / name)!r}, '--size', '32x18'])\n"
            "print(json.dumps([rc, sorted(m for m in sys.modules if m.split('.')[0] in "
            f"{WINDOW_MODULES!r})]))\n")
    env = {k: v for k, v in {**os.environ, **(env or {})}.items() if k != "MESA_SHADER_CACHE_DISABLE"}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.splitlines()[-1])


def test_render_imports_no_window_or_imgui_module(tmp_path):
    rc, loaded = run_render(tmp_path)
    assert rc == 0 and (tmp_path / "out.png").is_file()
    assert loaded == []


def test_render_uses_mesa_shader_cache(tmp_path):
    cache = tmp_path / "mesa-cache"
    env = {"MESA_SHADER_CACHE_DIR": str(cache), "XDG_CACHE_HOME": str(tmp_path / "xdg")}
    run_render(tmp_path, env)
    cached = [p for p in cache.rglob("*") if p.is_file()] + [p for p in (tmp_path / "xdg").rglob("*") if p.is_file()]
    assert cached, "Mesa wrote nothing to its shader cache: every run would compile its shaders again"


def test_list_imports_no_numpy():
    # `fractalview list` answers in a moment, and a Ctrl-C during numpy's import turns into an ImportError
    # that no handler can tell from a broken install (test_input_limits.py: Ctrl-C at any moment)
    code = ("import io, contextlib, sys, fractalview.cli\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            "    rc = fractalview.cli.main(['list'])\n"
            "print(rc, 'numpy' in sys.modules)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.stdout.split() == ["0", "False"], done.stderr
