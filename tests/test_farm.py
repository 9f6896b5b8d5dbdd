"""The render farm on a LocalCluster of 2 worker processes: PNG frames, videos and posters byte for byte
what the in-process path writes; a worker killed mid-run loses nothing; a frame that fails on every try
is reported by number while the rest completes; Ctrl-C leaves valid frames that a rerun keeps; a GPU
resource is asked for where workers declare one; and bad farm options in one line with exit 2."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import fractalview
from fractalview.outputs import animate
from fractalview.farm import cluster
from fractalview.farm.poster import regions, render_poster
from fractalview.outputs.image_io import png_bytes
from fractalview.model.scene import scene_from_dict
from fractalview.model.scene_io import scene_to_toml
from conftest import ROOT

distributed = pytest.importorskip("distributed")  # make test installs the [farm] extra: this never skips there

ORBIT = ROOT / "scenes" / "anim_menger_orbit.toml"
W, H = 48, 28


def run(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "fractalview", *map(str, args)], capture_output=True, text=True,
                          timeout=300, **kwargs)


@pytest.fixture(scope="module")
def farm():
    """A client on 2 local worker processes, for the tests that do not break it."""
    with cluster.client(workers=2) as client:
        client.wait_for_workers(2, timeout=120)
        yield client


def frames_in(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.glob("frame_*.png"))}


def out(path: Path) -> str:
    """A video's name as it is, a folder's with the / that says it is one."""
    return str(path) if path.suffix == ".mp4" else f"{path}/"


def plan(folder: Path, frames=(0, 8), size=(W, H), **kwargs):
    return animate.plan(fractalview.load_scene(ORBIT), out(folder), size, frames=frames, source=str(ORBIT), **kwargs)


@pytest.fixture(scope="module")
def at_home(tmp_path_factory):
    """The first 8 frames rendered in this process: what the farm must write, byte for byte."""
    folder = tmp_path_factory.mktemp("home") / "frames"
    animate.run(plan(folder))
    frames = frames_in(folder)
    assert len(frames) == 8
    return frames


def test_png_frames_on_two_workers_are_byte_identical(farm, tmp_path, at_home):
    result = animate.run(plan(tmp_path / "frames"), client=farm)
    assert result.rendered == 8 and not result.failed
    assert frames_in(tmp_path / "frames") == at_home
    # both workers took part: each keeps its own renderer, compiled once
    assert len(set(farm.run(os.getpid).values())) == 2


def test_a_poster_from_tiles_is_byte_identical(farm):
    scene = fractalview.load_scene(ROOT / "scenes" / "mandelbulb.toml")
    width, height = 150, 90
    parts = regions(width, height, 64)
    assert len(parts) == 6 and sum(w * h for _, _, w, h in parts) == width * height
    done = []
    pixels = render_poster(farm, scene, width, height, tile=64, progress=lambda d, t: done.append((d, t)))
    home = fractalview.render(scene, width, height).color
    assert png_bytes(pixels, scene) == png_bytes(home, scene)
    assert done[-1] == (6, 6)
    assert pixels.std() > 5  # a picture, not a blank


def test_a_poster_on_workers_streams_in_bands_with_a_checkpoint_and_resumes(farm, tmp_path, monkeypatch):
    """The farm draws big_render's bands (FarmRenderer), so its PNG streams, keeps finished bands and
    resumes as a render here does: the same pixels as the in-process render, the first band not redrawn."""
    from fractalview.outputs import big_render
    from fractalview.farm.poster import FarmRenderer

    monkeypatch.setattr(big_render, "BAND_BYTES", 64 * 12 * 16)  # bands of 16 rows at 64 wide
    scene = fractalview.load_scene(ROOT / "scenes" / "menger.toml")
    on_farm = FarmRenderer(farm, tile=32)

    def stop(done, total):
        if done == 6:  # in the second band
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        big_render.render_png(on_farm, scene, 64, 44, tmp_path / "big.png", tile=16, progress=stop)
    assert [p.name for p in tmp_path.iterdir()] == ["big.png.parts"]
    regions_drawn, draw = [], on_farm.render
    monkeypatch.setattr(on_farm, "render", lambda *a, **k: regions_drawn.append(k["region"]) or draw(*a, **k))
    path = big_render.render_png(on_farm, scene, 64, 44, tmp_path / "big.png", tile=16)
    assert regions_drawn == [(0, 16, 64, 16), (0, 32, 64, 12)]
    home = fractalview.render(scene, 64, 44, tile=16).color
    assert (np.asarray(Image.open(path)) == (np.clip(home, 0, 1) * 255 + 0.5).astype(np.uint8)).all()


def test_a_video_on_workers_decodes_to_the_frames_rendered_here(farm, tmp_path):
    import av

    here, there = tmp_path / "here.mp4", tmp_path / "there.mp4"
    animate.run(plan(here, frames=(0, 6), size=(48, 28)))
    result = animate.run(plan(there, frames=(0, 6), size=(48, 28)), client=farm)
    assert result.rendered == 6

    def decoded(path):
        with av.open(str(path)) as container:
            return [f.to_ndarray(format="rgb24") for f in container.decode(video=0)]
    ours, theirs = decoded(here), decoded(there)
    assert len(theirs) == 6 and theirs[0].shape == (28, 48, 3)
    assert all(np.array_equal(a, b) for a, b in zip(ours, theirs))


def test_motion_blurred_frames_on_workers_match_home(farm, tmp_path):
    data = fractalview.load_scene(ORBIT).to_dict()
    data["quality"]["aa"] = 3  # three samples to spread over the shutter
    path = tmp_path / "orbit.toml"
    path.write_text(scene_to_toml(scene_from_dict(data, "<aa 3>")))

    def job(folder):
        return animate.plan(fractalview.load_scene(path), out(folder), (W, H), frames=(2, 4), shutter=1.0,
                            source=str(path))
    animate.run(job(tmp_path / "here"))
    animate.run(job(tmp_path / "there"), client=farm)
    here = frames_in(tmp_path / "here")
    assert len(here) == 2 and frames_in(tmp_path / "there") == here
    sharp = tmp_path / "sharp"
    animate.run(animate.plan(fractalview.load_scene(path), out(sharp), (W, H), frames=(2, 4), source=str(path)))
    assert frames_in(sharp) != here  # the blur is there


def test_a_worker_killed_mid_run_loses_nothing(tmp_path, at_home):
    with cluster.client(workers=2) as client:
        client.wait_for_workers(2, timeout=120)
        pids = client.run(os.getpid)
        killed = []

        def kill_one(index, took, render_s):
            if not killed:  # after the first frame: the others are being rendered, a window ahead
                victim = sorted(pids.values())[0]
                os.kill(victim, signal.SIGKILL)
                killed.append(victim)
        result = animate.run(plan(tmp_path / "frames"), on_frame=kill_one, client=client)
        assert killed and not result.failed and result.rendered == 8
        assert frames_in(tmp_path / "frames") == at_home
        # the nanny started another worker in its place
        client.wait_for_workers(2, timeout=120)
        assert killed[0] not in client.run(os.getpid).values()


class FailOneFrame(distributed.WorkerPlugin):
    """In each worker: the render of one scene fails, every time (a frame that cannot be rendered)."""

    name = "fail-one-frame"

    def __init__(self, scene_toml: str):
        self.scene_toml = scene_toml

    def setup(self, worker):
        from fractalview.farm import tasks

        real = tasks._render

        def failing(scene_toml, *args):
            if scene_toml == self.scene_toml:
                raise RuntimeError("this frame's shader hit a driver bug")
            return real(scene_toml, *args)
        tasks._render = failing


def test_a_frame_that_fails_every_try_is_reported_and_the_rest_complete(tmp_path, at_home):
    job = plan(tmp_path / "frames")
    with cluster.client(workers=2) as client:
        client.wait_for_workers(2, timeout=120)
        client.register_plugin(FailOneFrame(scene_to_toml(job.frame_scene(3))))
        result = animate.run(job, client=client)
    assert [(f.index, f.error) for f in result.failed] == [(3, "RuntimeError: this frame's shader hit a driver bug")]
    written = frames_in(tmp_path / "frames")
    assert len(written) == 7 and "frame_00003.png" not in written
    assert written == {name: data for name, data in at_home.items() if name != "frame_00003.png"}
    again = animate.run(plan(tmp_path / "frames"))  # the rerun renders only the missing one
    assert (again.kept, again.rendered) == (7, 1) and frames_in(tmp_path / "frames") == at_home


def test_the_cli_on_workers_and_on_a_running_scheduler(farm, tmp_path, at_home):
    done = run("animate", ORBIT, "-o", f"{tmp_path / 'local'}/", "--size", f"{W}x{H}", "--frames", "0:8",
               "--workers", "2")
    assert done.returncode == 0, done.stderr
    assert "on 2 workers" in done.stdout and frames_in(tmp_path / "local") == at_home
    address = farm.scheduler.address
    done = run("animate", ORBIT, "-o", f"{tmp_path / 'remote'}/", "--size", f"{W}x{H}", "--frames", "0:8",
               "--scheduler", address)
    assert done.returncode == 0, done.stderr
    assert frames_in(tmp_path / "remote") == at_home
    home, poster = tmp_path / "home.png", tmp_path / "poster.png"
    assert run("render", ROOT / "scenes" / "mandelbulb.toml", "-o", home, "--size", "90x60").returncode == 0
    done = run("render", ROOT / "scenes" / "mandelbulb.toml", "-o", poster, "--size", "90x60",
               "--scheduler", address)
    assert done.returncode == 0, done.stderr
    # the same pixels and scene (here the PNG is streamed band by band, the farm's is Pillow's: other bytes)
    assert (np.asarray(Image.open(poster)) == np.asarray(Image.open(home))).all()
    assert fractalview.load_scene(poster) == fractalview.load_scene(home)


@pytest.mark.filterwarnings("ignore:Port .* is already in use")
def test_tasks_ask_for_a_gpu_where_workers_declare_one(tmp_path, at_home):
    with cluster.client(workers=1) as plain:
        assert cluster.task_resources(plain) is None
    dask = cluster.distributed()
    with dask.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                           resources={"GPU": 1}) as gpus, dask.Client(gpus) as client:
        client.wait_for_workers(2, timeout=120)
        assert cluster.task_resources(client) == {"GPU": 1}
        result = animate.run(plan(tmp_path / "frames"), client=client)
        assert result.rendered == 8 and frames_in(tmp_path / "frames") == at_home


def test_ctrl_c_leaves_valid_frames_that_a_rerun_keeps(tmp_path):
    out = tmp_path / "frames"
    command = [sys.executable, "-m", "fractalview", "animate", str(ORBIT), "-o", f"{out}/", "--size", "96x54",
               "--workers", "2"]
    child = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 240
    while len(list(out.glob("frame_*.png"))) < 2 and child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    assert child.poll() is None, child.communicate()
    child.send_signal(signal.SIGINT)
    _, stderr = child.communicate(timeout=120)
    assert child.returncode == 130, stderr
    assert "Traceback" not in stderr, stderr
    written = sorted(out.glob("frame_*.png"))
    assert written and not [p for p in out.iterdir() if not p.name.startswith("frame_")], sorted(out.iterdir())
    for path in written:  # each frame whole: its scene reads back
        assert fractalview.load_scene(path).animation is None
    total = fractalview.load_scene(ORBIT).animation.frame_count
    assert len(written) < total
    # the rerun (here, in-process, a few frames only) keeps what the farm wrote
    again = run("animate", ORBIT, "-o", f"{out}/", "--size", "96x54", "--frames", f"0:{len(written)}")
    assert again.returncode == 0, again.stderr
    assert f"{len(written)} already there" in again.stdout or len(written) == 0


@pytest.mark.parametrize("args, message", [
    (["--workers", "0"], "--workers: expected a whole number of at least 1"),
    (["--scheduler", "nonsense"], "--scheduler 'nonsense': cannot connect"),
])
def test_bad_farm_options_are_one_line(tmp_path, args, message):
    done = run("render", ROOT / "scenes" / "mandelbulb.toml", "-o", tmp_path / "x.png", "--size", "16x16", *args)
    assert done.returncode == 2
    assert message in done.stderr and "Traceback" not in done.stderr
    assert not (tmp_path / "x.png").exists()


def test_a_worker_with_other_shaders_refuses_the_task():
    from fractalview.farm.tasks import OtherShaders, render_pixels, shader_key

    scene = fractalview.load_scene(ROOT / "scenes" / "mandelbulb.toml")
    text = scene_to_toml(scene)
    assert render_pixels(text, 8, 6, None, None, shader_key(scene)).shape == (6, 8, 3)
    with pytest.raises(OtherShaders, match="same fractalview"):
        render_pixels(text, 8, 6, None, None, "0123456789abcdef")


def test_each_run_gets_its_own_results_never_a_held_one_from_before(farm):
    """Dask hands back a held future for a key it knows: runs one after another on one client must not
    share keys (with keys made from id() of a list, 8 of 60 such runs got the last run's result)."""
    import operator

    from fractalview.farm.stream import in_order

    for run_number in range(40):
        results = list(in_order(farm, [(0, operator.mul, (run_number, 3))], window=2))
        assert results == [(0, run_number * 3)]
