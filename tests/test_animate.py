"""`fractalview animate`: videos that decode back to the stills, PNG frames that render again, resuming,
no temporary left behind, and every bad input in one line with exit 2. Tiny sizes and a few frames."""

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
from fractalview.formats import files
from fractalview.formats.files import OutputError
from conftest import ROOT, cli

av = pytest.importorskip("av")

W, H = 32, 18
SCENE = """\
fractal = "menger"

[camera]
position = [2.4, 1.8, 1.6]
target = [0.0, 0.0, 0.0]
up = [0.0, 0.0, 1.0]

[animation]
duration = 1.0
fps = 6

[[keys]]
time = 0.0
camera.position = [2.4, 1.8, 1.6]
lighting.ambient = 0.2

[[keys]]
time = 1.0
camera.position = [1.6, 2.6, 1.2]
lighting.ambient = 0.45
"""
FRAMES = 6  # duration x fps


def run(*args):
    return cli(*args)  # in this process: conftest.cli (start() is the real entry point, to be killed)


def start(*args):
    return subprocess.Popen([sys.executable, "-m", "fractalview", *map(str, args)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.glob(".*.tmp"))


@pytest.fixture
def scene_file(tmp_path) -> Path:
    path = tmp_path / "moving.toml"
    path.write_text(SCENE)
    return path


def decoded(path: Path) -> list[np.ndarray]:
    """The video's frames as RGB, converted as a careful player does (swscale's default yuv-to-RGB path
    is biased by about a level and a half, and upsamples the chroma coarsely)."""
    from av.video.reformatter import Interpolation as I

    accurate = I.BILINEAR | I.ACCURATE_RND | I.FULL_CHR_H_INT
    with av.open(str(path)) as container:
        return [frame.reformat(format="rgb24", src_colorspace="ITU709", src_color_range="MPEG",
                               interpolation=accurate).to_ndarray() for frame in container.decode(video=0)]


def still(scene_file: Path, index: int, quality: str | None = None, size=(W, H), fps: float = 6.0) -> np.ndarray:
    """Frame `index` as a still render of the scene at its time, 8-bit."""
    from fractalview.playback import scene_at
    from fractalview.outputs.image_io import to_8bit
    from fractalview.model.presets import with_preset

    scene = scene_at(fractalview.load_scene(scene_file), index / fps)
    if quality:
        scene = with_preset(scene, quality)
    return to_8bit(fractalview.render(scene, *size).color)


# --- publishing a finished temporary file (files.temporary_beside, files.publish) ------------------

def test_temporary_beside_publishes_only_a_finished_file_and_never_replaces(tmp_path):
    out = tmp_path / "v.mp4"
    with files.temporary_beside(out) as tmp:
        assert tmp.parent == tmp_path and tmp.name.endswith(".tmp") and not out.exists()
        tmp.write_bytes(b"whole")
    assert out.read_bytes() == b"whole" and leftovers(tmp_path) == []
    with pytest.raises(OutputError, match="already exists"):
        with files.temporary_beside(out):
            pass
    with pytest.raises(OutputError, match="already exists"):  # another writer took the name meanwhile
        with files.temporary_beside(tmp_path / "w.mp4") as tmp:
            tmp.write_bytes(b"mine")
            (tmp_path / "w.mp4").write_bytes(b"theirs")
    assert (tmp_path / "w.mp4").read_bytes() == b"theirs" and leftovers(tmp_path) == []
    out.chmod(0o640)
    with files.temporary_beside(out, overwrite=True) as tmp:
        tmp.write_bytes(b"again")
    assert out.read_bytes() == b"again" and (out.stat().st_mode & 0o777) == 0o640


@pytest.mark.parametrize("error", [RuntimeError("encoder"), KeyboardInterrupt(), SystemExit(143)])
def test_temporary_beside_deletes_the_temporary_on_any_failure(tmp_path, error):
    with pytest.raises(type(error)):
        with files.temporary_beside(tmp_path / "v.mp4") as tmp:
            tmp.write_bytes(b"half")
            raise error
    assert list(tmp_path.iterdir()) == []


def test_publish_says_why_in_one_line(tmp_path):
    with pytest.raises(OutputError, match="cannot write"):
        files.publish(tmp_path / "missing.tmp", tmp_path / "v.mp4")


# --- the arguments, without rendering -------------------------------------------------------------

@pytest.mark.parametrize("text, expected", [("2:5", (2, 5)), (":5", (None, 5)), ("3:", (3, None)), (":", (None, None))])
def test_frames_parse(text, expected):
    assert animate.parse_frames(text) == expected


@pytest.mark.parametrize("text", ["5", "a:b", "-1:3", "1:2:3", "", "1.5:3"])
def test_malformed_frames_are_refused(text):
    with pytest.raises(fractalview.SceneError, match="--frames: expected A:B"):
        animate.parse_frames(text)


@pytest.mark.parametrize("text", ["0", "-3", "nan", "inf", "x", "241"])
def test_bad_fps_is_refused(text):
    with pytest.raises(fractalview.SceneError, match="--fps: expected"):
        animate.parse_fps(text)


def test_output_is_a_video_or_a_folder(tmp_path):
    assert animate.output_kind(tmp_path / "a.MP4") is True
    assert animate.output_kind(tmp_path) is False
    assert animate.output_kind(f"{tmp_path}/new/") is False
    for name in ("a.gif", "a.png", "frames"):
        with pytest.raises(OutputError, match="a video \\(a .mp4 name\\) or a folder"):
            animate.output_kind(tmp_path / name)


# --- a video ---------------------------------------------------------------------------------------

def test_video_decodes_back_with_its_frame_count_and_size(tmp_path, scene_file):
    out = tmp_path / "v.mp4"
    result = run("animate", scene_file, "-o", out, "--size", f"{W}x{H}")
    assert result.returncode == 0, result.stderr
    assert f"wrote {out} ({FRAMES} frames, {W}x{H}, 6 fps" in result.stdout
    frames = decoded(out)
    assert len(frames) == FRAMES and all(f.shape == (H, W, 3) for f in frames)
    with av.open(str(out)) as container:
        stream = container.streams.video[0]
        assert stream.codec_context.name == "h264" and stream.codec_context.pix_fmt == "yuv420p"
        assert stream.average_rate == 6
    assert leftovers(tmp_path) == []
    # --fps: the times follow (twice the frames over the same duration); --frames: a part of them
    out2 = tmp_path / "v2.mp4"
    result = run("animate", scene_file, "-o", out2, "--size", f"{W}x{H}", "--fps", "12", "--frames", "3:7")
    assert result.returncode == 0, result.stderr
    assert len(decoded(out2)) == 4


def test_video_frames_match_still_renders_within_codec_error(tmp_path, scene_file, renderer):
    # 64x36: at 32x18 the Menger sponge is nearly all edges, and 4:2:0 chroma alone (no codec) costs 2.6 levels
    out, size = tmp_path / "v.mp4", (64, 36)
    job = animate.plan(fractalview.load_scene(scene_file), out, size, quality="draft")
    animate.run(job)
    frames = decoded(out)
    assert len(frames) == FRAMES
    for index in (0, FRAMES // 2, FRAMES - 1):
        diff = np.abs(frames[index].astype(np.int16) - still(scene_file, index, "draft", size)) / 255.0
        assert diff.mean() < 4 / 255, (index, diff.mean() * 255)  # measured: about 2.5
        assert np.percentile(diff, 99) < 40 / 255, (index, np.percentile(diff, 99) * 255)  # about 26: edges' chroma
        assert diff.max() < 100 / 255, (index, diff.max() * 255)  # about 60
    assert np.abs(frames[0].astype(np.int16) - frames[-1]).mean() > 4  # and the scene moved


# --- a folder of PNG frames ------------------------------------------------------------------------

def test_png_frames_embed_their_scene_and_render_again_identically(tmp_path, scene_file):
    folder = tmp_path / "frames"
    result = run("animate", scene_file, "-o", f"{folder}/", "--size", f"{W}x{H}", "--quality", "draft")
    assert result.returncode == 0, result.stderr
    names = sorted(p.name for p in folder.iterdir())
    assert names == [f"frame_{i:05d}.png" for i in range(FRAMES)]
    again = tmp_path / "again.png"
    for index in (1, FRAMES - 1):
        frame = folder / f"frame_{index:05d}.png"
        result = run("render", frame, "-o", again, "--size", f"{W}x{H}", "--overwrite")
        assert result.returncode == 0, result.stderr
        a, b = (np.asarray(Image.open(p), np.int16) for p in (frame, again))
        assert np.array_equal(a, b), index
    # a second run finds every frame there: nothing rendered, nothing rewritten
    before = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in folder.iterdir()}
    result = run("animate", scene_file, "-o", folder, "--size", f"{W}x{H}", "--quality", "draft")
    assert result.returncode == 0, result.stderr
    assert f"wrote 0 frames to {folder}" in result.stdout and f"{FRAMES} already there" in result.stdout
    assert {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in folder.iterdir()} == before


def test_a_killed_sequence_resumes_without_rendering_again(tmp_path, scene_file):
    folder = tmp_path / "frames"
    args = ("animate", scene_file, "-o", f"{folder}/", "--size", "96x54", "--fps", "120")  # 120 frames
    child = start(*args)
    deadline = time.monotonic() + 60
    while len(list(folder.glob("frame_*.png"))) < 3 and child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.005)
    child.send_signal(signal.SIGKILL)
    child.communicate()
    written = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in folder.glob("frame_*.png")}
    assert 3 <= len(written) < 120, "the run was not cut short"
    result = run(*args)
    assert result.returncode == 0, result.stderr
    assert f"wrote {120 - len(written)} frames" in result.stdout and f"{len(written)} already there" in result.stdout
    assert sorted(p.name for p in folder.glob("frame_*.png")) == [f"frame_{i:05d}.png" for i in range(120)]
    for name, stamp in written.items():
        path = folder / name
        assert (path.stat().st_ino, path.stat().st_mtime_ns) == stamp, f"{name} was written again"


def test_a_resumed_run_counts_the_frames_already_there_as_done(tmp_path, scene_file, renderer):
    folder, scene = tmp_path / "frames", fractalview.load_scene(scene_file)
    animate.run(animate.plan(scene, f"{folder}/", (W, H), frames=(0, 2)))
    reported = []
    result = animate.run(animate.plan(scene, f"{folder}/", (W, H), frames=(0, 4)),
                         progress=lambda done, total: reported.append((done, total)))
    assert (result.kept, result.rendered) == (2, 2)
    assert reported == [(3, 4), (4, 4)]  # a bar of 4 frames from 2 on, not of the 2 left from 0


def test_a_frame_of_something_else_is_refused_unless_overwrite(tmp_path, scene_file):
    folder = tmp_path / "frames"
    assert run("animate", scene_file, "-o", f"{folder}/", "--size", f"{W}x{H}", "--frames", "0:2").returncode == 0
    for other in (("--size", "34x18"), ("--size", f"{W}x{H}", "--quality", "draft")):
        result = run("animate", scene_file, "-o", folder, "--frames", "0:2", *other)
        assert result.returncode == 2 and result.stderr.count("\n") == 1, result.stderr
        assert "frame_00000.png" in result.stderr and "pass --overwrite" in result.stderr
    (folder / "frame_00001.png").write_bytes(b"not a png")
    result = run("animate", scene_file, "-o", folder, "--size", f"{W}x{H}", "--frames", "0:3")
    assert result.returncode == 2 and "frame_00001.png: is not a fractalview PNG" in result.stderr
    assert not (folder / "frame_00002.png").exists()  # refused before anything was rendered
    result = run("animate", scene_file, "-o", folder, "--size", f"{W}x{H}", "--frames", "0:3", "--overwrite")
    assert result.returncode == 0, result.stderr
    assert "wrote 2 frames" in result.stdout and "1 already there" in result.stdout


# --- no temporary left behind ----------------------------------------------------------------------

def test_a_failure_while_encoding_leaves_no_file(tmp_path, scene_file, renderer, monkeypatch):
    out = tmp_path / "v.mp4"
    job = animate.plan(fractalview.load_scene(scene_file), out, (W, H))
    real, calls = animate._render, []

    def failing(job, scene, *samples):
        calls.append(scene)
        if len(calls) == 3:
            raise RuntimeError("the GPU went away")
        return real(job, scene, *samples)

    monkeypatch.setattr(animate, "_render", failing)
    with pytest.raises(RuntimeError, match="GPU went away"):
        animate.run(job)
    assert list(tmp_path.iterdir()) == [scene_file]


def test_sigterm_while_encoding_leaves_no_file(tmp_path, scene_file):
    out = tmp_path / "v.mp4"
    scene_file.write_text(SCENE.replace("duration = 1.0", "duration = 10.0"))  # 2400 frames: never done in time
    child = start("animate", scene_file, "-o", out, "--size", "96x54", "--fps", "240")
    deadline = time.monotonic() + 60
    while not leftovers(tmp_path) and child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.005)
    time.sleep(0.3)  # into the frames
    child.send_signal(signal.SIGTERM)
    _, stderr = child.communicate(timeout=60)
    assert child.returncode == 143, stderr
    assert "Traceback" not in stderr
    assert list(tmp_path.iterdir()) == [scene_file]


# --- bad input: one line, exit 2 -------------------------------------------------------------------

@pytest.mark.parametrize("args, message", [
    (("--fps", "0"), "--fps: expected a number of frames per second above 0"),
    (("--frames", "4:99"), "--frames 4:99: out of range: the animation has 6 frames"),
    (("--frames", "5:2"), "--frames 5:2: out of range"),
    (("--frames", "2-5"), "--frames: expected A:B"),
    (("--size", "33x18"), "--size 33x18: H.264 in yuv420p needs an even width and height (try 34x18)"),
    (("--quality", "ultra"), "--quality: unknown preset 'ultra'"),
])
def test_bad_arguments_are_one_line_and_exit_2(tmp_path, scene_file, args, message):
    result = run("animate", scene_file, "-o", tmp_path / "v.mp4", *(("--size", f"{W}x{H}") + args))
    assert result.returncode == 2 and result.stderr.count("\n") == 1 and "Traceback" not in result.stderr
    assert message in result.stderr, result.stderr
    assert sorted(tmp_path.iterdir()) == [scene_file]


def test_bad_scenes_and_outputs_are_one_line_and_exit_2(tmp_path, scene_file):
    def refused(message, *args):
        result = run("animate", *args)
        assert result.returncode == 2 and result.stderr.count("\n") == 1, result.stderr
        assert message in result.stderr, result.stderr

    refused("does not move (no [animation] table", ROOT / "scenes/menger.toml", "-o", tmp_path / "v.mp4")
    zero = tmp_path / "zero.toml"
    zero.write_text(SCENE.replace("fps = 6", "fps = 0"))
    refused(str(zero), zero, "-o", tmp_path / "v.mp4")
    refused("a video (a .mp4 name) or a folder", scene_file, "-o", tmp_path / "v.gif")
    existing = tmp_path / "old.mp4"
    existing.write_bytes(b"precious")
    refused("already exists (pass --overwrite", scene_file, "-o", existing, "--size", f"{W}x{H}")
    assert existing.read_bytes() == b"precious"
    refused("does not exist", scene_file, "-o", tmp_path / "no/such/v.mp4")
    refused("does not exist", scene_file, "-o", f"{tmp_path}/no/such/")
    # sysfs refuses new files even to root; a 0500 folder does so for everyone else
    folder = Path("/sys") if os.geteuid() == 0 else tmp_path / "ro"
    folder.mkdir(mode=0o500, exist_ok=True)
    refused("cannot write in", scene_file, "-o", folder / "v.mp4", "--size", f"{W}x{H}")
    refused("cannot write in", scene_file, "-o", f"{folder}/", "--size", f"{W}x{H}")
    assert leftovers(tmp_path) == []


# --- the benchmark ---------------------------------------------------------------------------------

def test_bench_animation_writes_its_table(tmp_path, renderer):
    from fractalview.bench import animation

    assert animation.run(tmp_path, 16, 16, frames=2, rounds=2) == 0
    report = (tmp_path / "animation.md").read_text()
    assert "perf_counter around the whole frame" in report and "load average" in report
    for path in animation.animated_scenes():  # scenes/anim_*.toml
        for preset in ("draft", "preview", "final"):
            assert f"| {path.stem} | {preset} | 2 | **" in report


def test_aa_gives_every_frame_its_samples_over_the_preset(tmp_path, scene_file):
    job = animate.plan(fractalview.load_scene(scene_file), f"{tmp_path}/f/", (W, H), quality="final", samples=2)
    for index in (0, len(job.times) - 1):
        quality = job.frame_scene(index).quality
        assert quality["aa"] == 2 and quality["aa_max"] == 0
