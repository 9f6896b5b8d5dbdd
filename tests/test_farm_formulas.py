"""The user's own formulas on the farm (issue 24, item 1): a task carries the source of each formula its
scene uses, so a worker renders a scene that names its formula by path (`fractal = "./blob.glsl"`), or a
picture's allowed code, without the client's files, and with the client's formula before its own of
that name. Workers here are 2 local processes whose user folder holds another `blob`."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import fractalview
from fractalview.outputs import animate
from fractalview.library import catalog, paths
from fractalview.formulas import embed as formula_embed
from fractalview.farm import cluster
from fractalview.farm.poster import FarmRenderer
from fractalview.outputs.image_io import save_png, to_8bit
from fractalview.library.paths import shaders_dir

distributed = pytest.importorskip("distributed")  # make test installs the [farm] extra: this never skips there

W, H = 32, 18
TEMPLATE = (shaders_dir() / "templates" / "fractal.glsl").read_text().replace("NAME", "blob")
BOX = "return fBox(p, vec3(1.0)) / scale;"
VIEW = '\n[camera]\nposition = [3.0, 2.2, 3.8]\ntarget = [0.0, 0.0, 0.0]\n'


def blob(box: float = 1.0) -> str:
    """The template as `blob`, its boxes of another size where box is not 1: another picture."""
    assert BOX in TEMPLATE
    return TEMPLATE.replace(BOX, f"return fBox(p, vec3({box})) / scale;")


@pytest.fixture(scope="module")
def farm(tmp_path_factory):
    """2 local workers whose user folder (their own, not the client's) has a blob of boxes half the size."""
    theirs = tmp_path_factory.mktemp("worker-data")
    (theirs / "fractalview" / "fractals").mkdir(parents=True)
    (theirs / "fractalview" / "fractals" / "blob.glsl").write_text(blob(0.5))
    before = os.environ["XDG_DATA_HOME"]
    os.environ["XDG_DATA_HOME"] = str(theirs)  # what the worker processes inherit as they start
    try:
        with cluster.client(workers=2) as client:
            client.wait_for_workers(2, timeout=120)
            os.environ["XDG_DATA_HOME"] = before
            yield client
    finally:
        os.environ["XDG_DATA_HOME"] = before


@pytest.fixture
def fresh():
    """This test's formulas only: none a scene registered or a picture brought before, none after."""
    catalog.forget_registered()
    catalog.reload()
    yield
    catalog.forget_registered()
    paths.forget_session_roots()
    catalog.reload()


def scene_beside(folder: Path, source: str, extra: str = ""):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "blob.glsl").write_text(source)
    (folder / "scene.toml").write_text('fractal = "./blob.glsl"\n' + VIEW + extra)
    return fractalview.load_scene(folder / "scene.toml")


def at_home(renderer, scene) -> np.ndarray:
    return to_8bit(renderer.render(scene, W, H).color)


def test_a_scene_naming_its_formula_by_path_renders_on_workers_as_here(farm, fresh, renderer, tmp_path):
    scene = scene_beside(tmp_path / "project", blob())
    pixels = FarmRenderer(farm, tile=16).render(scene, W, H).color  # 4 tiles over both workers
    home = at_home(renderer, scene)
    assert np.array_equal(pixels, home) and home.std() > 5
    # the workers' own blob is another picture: the one sent stood before it
    catalog.forget_registered()
    other = scene_beside(tmp_path / "other", blob(0.5))
    assert not np.array_equal(at_home(renderer, other), home)


def test_the_next_job_on_the_same_workers_gets_its_own_formula_of_that_name(farm, fresh, renderer, tmp_path):
    for box in (0.9, 1.0):
        catalog.forget_registered()  # another scene's ./blob.glsl, as another client would send it
        scene = scene_beside(tmp_path / f"box{box}", blob(box))
        assert np.array_equal(FarmRenderer(farm).render(scene, W, H).color, at_home(renderer, scene))


def test_an_animation_naming_its_formula_by_path_renders_on_workers_as_here(farm, fresh, tmp_path):
    scene = scene_beside(tmp_path / "project", blob(), "\n[animation]\nduration = 1.0\nfps = 4\n"
                         "[[keys]]\ntime = 0.0\ncamera.position = [3.0, 2.2, 3.8]\n"
                         "[[keys]]\ntime = 1.0\ncamera.position = [3.4, 1.8, 3.2]\n")

    def frames(folder: Path, client=None) -> list[bytes]:
        job = animate.plan(scene, f"{folder}/", (W, H), frames=(0, 3), source=str(tmp_path / "project"))
        assert animate.run(job, client=client).rendered == 3
        return [p.read_bytes() for p in sorted(folder.glob("frame_*.png"))]

    assert frames(tmp_path / "there", farm) == frames(tmp_path / "here")


def test_a_pictures_allowed_code_renders_on_workers(farm, fresh, renderer, tmp_path):
    scene = scene_beside(tmp_path / "project", blob(0.8))
    save_png(tmp_path / "shot.png", renderer.render(scene, W, H).color, scene)
    (tmp_path / "project" / "blob.glsl").unlink()  # the picture is all the client has now
    catalog.forget_registered()
    catalog.reload()
    with pytest.raises(formula_embed.EmbeddedCodeError, match="--allow-embedded-code"):
        fractalview.load_scene(tmp_path / "shot.png")  # consent is the client's to give
    with formula_embed.allowed_once():
        opened = fractalview.load_scene(tmp_path / "shot.png")
    pixels = FarmRenderer(farm).render(opened, W, H).color
    assert np.array_equal(pixels, np.asarray(Image.open(tmp_path / "shot.png")))


def test_the_cli_renders_a_scene_with_a_formula_beside_it_on_two_workers(tmp_path):
    """The issue's steps: blob.glsl beside a scene, render --workers 2 (the workers had no 'blob')."""
    env = {**os.environ, "XDG_DATA_HOME": str(tmp_path / "data")}

    def run(*args):
        return subprocess.run([sys.executable, "-m", "fractalview", *map(str, args)], capture_output=True,
                              text=True, timeout=300, env=env, cwd=tmp_path)
    (tmp_path / "blob.glsl").write_text(blob(0.9))
    (tmp_path / "scene.toml").write_text('fractal = "./blob.glsl"\n' + VIEW)
    here = run("render", "scene.toml", "-o", "here.png", "--size", f"{W}x{H}")
    there = run("render", "scene.toml", "-o", "there.png", "--size", f"{W}x{H}", "--workers", "2")
    assert here.returncode == 0 and there.returncode == 0, here.stderr + there.stderr
    assert np.array_equal(np.asarray(Image.open(tmp_path / "here.png")),
                          np.asarray(Image.open(tmp_path / "there.png")))


def test_a_worker_in_the_clients_own_process_keeps_the_clients_catalogue(fresh, renderer, tmp_path):
    from fractalview.farm.tasks import render_pixels, shader_key
    from fractalview.model.scene_io import scene_to_toml

    scene = scene_beside(tmp_path / "project", blob())
    sent = formula_embed.carried(scene)
    assert sent == {"blob": {"kind": "fractal", "source": blob()}}
    pixels = render_pixels(scene_to_toml(scene), W, H, None, None, shader_key(scene), sent)
    assert np.array_equal(pixels, at_home(renderer, scene))
    assert catalog.registered_path("fractals", "blob") == tmp_path / "project" / "blob.glsl"  # not the cache's
