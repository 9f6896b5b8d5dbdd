"""A plain (non-editable) install finds its shaders and scenes: they travel inside the wheel."""

import subprocess
import sys

from conftest import ROOT


def test_wheel_install_finds_shaders_and_scenes(tmp_path):
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--target", str(target),
                    str(ROOT)], check=True, timeout=300, capture_output=True)
    assert (target / "fractalview/shaders/core/march.glsl").is_file()
    assert (target / "fractalview/scenes/mandelbulb.toml").is_file()
    assert (target / "fractalview/palettes/fire.toml").is_file()
    code = ("import fractalview.library.paths as p, fractalview.library.catalog as c;"
            "print(p.shaders_dir()); print(sorted(c.fractals()))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path,
                            env={"PYTHONPATH": str(target), "PATH": "/usr/bin:/bin"}, timeout=60)
    assert result.returncode == 0, result.stderr
    assert str(target / "fractalview/shaders") in result.stdout and "mandelbulb" in result.stdout
