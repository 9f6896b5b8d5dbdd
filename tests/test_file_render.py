"""The panel's render to file (explorer/file_render.py): `fractalview render` in a process of its own, on
the scene as shown; what it wrote, why it did not, and a cancel that leaves nothing behind."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import fractalview
from fractalview.explorer.file_render import FileRender, Order, command
from fractalview.model.presets import with_preset
from e2e_x11 import wait_for

from conftest import scene_of


def finished(job: FileRender, timeout: float = 120.0) -> tuple[bool, str]:
    return wait_for(job.poll, timeout, "the render to file to end")


def test_it_writes_the_command_lines_image_with_the_scene_embedded(tmp_path):
    scene = scene_of("menger").edited("params", "iterations", 3)
    job = FileRender(scene, tmp_path / "menger.png", Order((24, 16), "draft", "png16"))
    written, said = finished(job)
    assert written and said.startswith(f"rendered {tmp_path / 'menger.png'}"), said
    assert fractalview.load_scene(tmp_path / "menger.png") == with_preset(scene, "draft")
    assert (tmp_path / "menger.png").read_bytes()[24] == 16  # IHDR's bit depth (Pillow reads it as 8 bits)
    assert np.asarray(Image.open(tmp_path / "menger.png")).std() > 0  # a picture, not a blank


def test_a_tiff_from_the_panel_is_the_command_lines_tiff(tmp_path):
    job = FileRender(scene_of("menger"), tmp_path / "menger.tif", Order((24, 16), "draft", "tiff"))
    written, said = finished(job)
    assert written, said
    assert Image.open(tmp_path / "menger.tif").size == (24, 16)
    assert fractalview.load_scene(tmp_path / "menger.tif") == with_preset(scene_of("menger"), "draft")


def test_an_exr_takes_its_passes():
    args = command(Path("s.toml"), Path("out.exr"),
                   Order((64, 32), "final", "exr", ("depth", "normal")))
    assert args[-2:] == ["--passes", "depth,normal"] and "--overwrite" not in args
    assert "--passes" not in command(Path("s.toml"), Path("out.png"),
                                     Order((64, 32), "final", "png", ("depth",)))


def test_a_failure_is_the_commands_own_one_line_error_and_nothing_is_overwritten(tmp_path):
    taken = tmp_path / "taken.png"
    taken.write_bytes(b"the user's file")
    written, said = finished(FileRender(scene_of("menger"), taken, Order((24, 16), "draft")))
    assert not written and "already exists" in said and "\n" not in said
    assert taken.read_bytes() == b"the user's file"


def test_a_cancelled_render_leaves_no_file(tmp_path):
    job = FileRender(scene_of("mandelbulb"), tmp_path / "big.png", Order((1920, 1080), "final"))
    job.cancel()
    assert job.poll() == (False, "render to big.png cancelled")
    assert list(tmp_path.iterdir()) == []


def test_a_render_of_several_bands_cancelled_leaves_no_checkpoint_either(tmp_path):
    """The panel never resumes (each render gets a new name): the bands kept for a resume go too."""
    job = FileRender(scene_of("menger"), tmp_path / "poster.png", Order((4096, 4096), "draft"))
    wait_for(lambda: (tmp_path / "poster.png.parts").is_dir() or job.poll(), 120, "the checkpoint to be started")
    job.cancel()
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("quality", ["nonsense"])
def test_an_unknown_preset_fails_with_a_message(tmp_path, quality):
    written, said = finished(FileRender(scene_of("menger"), tmp_path / "x.png", Order((8, 8), quality)))
    assert not written and "nonsense" in said and not (tmp_path / "x.png").exists()
