"""Motion blur: the sample times (stratified, centred, sample 0 at the frame's time), [animation] shutter
and --shutter checked in one line, the renderer drawing sample k from sample k's scene (the blurred frame
is the mean of the stills at the sample times, each with its own jitter), and animate's PNG frames, which
record their blur so that a resumed run never keeps a frame of another shutter."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from PIL import Image

import fractalview
from conftest import cli
from fractalview.outputs import animate
from fractalview.playback import sample_scenes, sample_times, scene_at
from fractalview.rendering.renderer import _jitter, _read
from fractalview.model.scene import SceneError
from fractalview.model.scene_io import scene_from_toml, scene_to_toml

W, H = 48, 32
AA = 8
SCENE = """\
fractal = "menger"

[params]
iterations = 3

[quality]
aa = 8

[camera]
position = [2.4, 1.8, 1.6]
target = [0.0, 0.0, 0.0]
up = [0.0, 0.0, 1.0]

[animation]
duration = 1.0
fps = 4
shutter = 1.0
interpolation = "linear"

[[keys]]                # a quarter turn a second: at 4 fps, 22 degrees a frame
time = 0.0
camera.position = [2.4, 1.8, 1.6]
lighting.ambient = 0.1

[[keys]]
time = 1.0
camera.position = [-1.8, 2.4, 1.6]
lighting.ambient = 0.5
"""


def moving(shutter: float = 1.0, **animation):
    scene = scene_from_toml(SCENE, "<moving>")
    return dataclasses.replace(scene, animation=dataclasses.replace(scene.animation, shutter=shutter, **animation))


def run(*args):
    return cli(*args)  # in this process: conftest.cli


# --- the sample times ------------------------------------------------------------------------------

@pytest.mark.parametrize("shutter, fps", [(1.0, 4.0), (0.5, 30.0), (0.01, 240.0)])
def test_sample_zero_is_the_frame_time_and_every_sample_is_in_the_open_interval(shutter, fps):
    animation = moving(shutter, fps=fps).animation
    for t in (0.0, 0.37, 1.0):
        times = sample_times(animation, t, 64)
        assert times[0] == t
        half = shutter / fps / 2
        assert all(t - half <= s <= t + half for s in times)
        assert max(times) - min(times) > 0.9 * 2 * half  # the interval is used, not a part of it


def test_every_prefix_is_stratified():
    """N samples put at most 2 in each of N equal parts of the interval, and leave at most a quarter of
    the parts empty: as smooth a blur for 3 samples as for 64 (and as the explorer goes on adding)."""
    for count in range(1, 257):
        times = np.array(sample_times(moving(1.0).animation, 0.5, count))
        u = (times - 0.5) * 4 + 0.5  # the interval [t - 1/8, t + 1/8] onto [0, 1]
        bins = np.bincount(np.minimum((u * count).astype(int), count - 1), minlength=count)
        assert bins.max() <= 2 and (bins == 0).sum() <= count / 4, (count, bins)


def test_the_times_are_not_correlated_with_the_spatial_jitter():
    for count in (64, 256):
        offsets = np.array(sample_times(moving(1.0).animation, 0.0, count))
        jitter = np.array([_jitter(k) for k in range(count)])
        for axis in (0, 1):
            assert abs(np.corrcoef(offsets, jitter[:, axis])[0, 1]) < 0.1, (count, axis)


def test_no_shutter_or_no_animation_is_every_sample_at_t():
    assert sample_times(None, 0.3, 4) == [0.3] * 4
    assert sample_times(moving(0.0).animation, 0.3, 4) == [0.3] * 4
    scene = moving(0.0)
    at = sample_scenes(scene, 0.25, 4)
    assert all(at(k) is at(0) for k in range(4))  # one scene_at for one time
    assert at(0) == scene_at(scene, 0.25)


def test_sample_scenes_are_the_scenes_at_the_sample_times():
    scene = moving(1.0)
    at = sample_scenes(scene, 0.5, AA)
    for k, time in enumerate(sample_times(scene.animation, 0.5, AA)):
        assert at(k) == scene_at(scene, time) and at(k).animation is None
    assert at(0) == scene_at(scene, 0.5)


# --- [animation] shutter and --shutter --------------------------------------------------------------

@pytest.mark.parametrize("value, message", [("-0.1", "-0.1 is below the minimum 0"),
                                            ("1.5", "1.5 is above the maximum 1"),
                                            ('"a"', "expected a number, got 'a'")])
def test_a_bad_shutter_is_one_line_naming_file_table_and_key(tmp_path, value, message):
    path = tmp_path / "blur.toml"
    path.write_text(SCENE.replace("shutter = 1.0", f"shutter = {value}"))
    with pytest.raises(SceneError) as caught:
        fractalview.load_scene(path)
    assert str(caught.value) == f"{path}: [animation] shutter: {message}"
    result = run("animate", path, "-o", tmp_path / "out/", "--size", f"{W}x{H}")
    assert result.returncode == 2 and result.stderr.count("\n") == 1 and message in result.stderr, result.stderr


@pytest.mark.parametrize("value", ["-0.1", "1.5", "a", "nan", ""])
def test_a_bad_shutter_option_is_one_line_and_exit_2(tmp_path, value):
    path = tmp_path / "blur.toml"
    path.write_text(SCENE)
    result = run("animate", path, "-o", tmp_path / "out/", "--size", f"{W}x{H}", "--shutter", value)
    assert result.returncode == 2 and result.stderr.count("\n") == 1, result.stderr
    assert "--shutter: expected the fraction of a frame's interval" in result.stderr
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


def test_the_shutter_is_written_back_only_when_it_blurs():
    assert "shutter = 1.0" in scene_to_toml(moving(1.0))
    assert "shutter" not in scene_to_toml(moving(0.0))
    for shutter in (0.0, 0.25, 1.0):
        assert scene_from_toml(scene_to_toml(moving(shutter)), "<again>") == moving(shutter)


# --- the renderer draws sample k from sample k's scene ---------------------------------------------

def still_samples(renderer, scenes) -> np.ndarray:
    """Each scene drawn alone with the jitter of its sample: the k-th still, as render's k-th sample."""
    target = renderer.target(W, H)
    out = []
    for k, scene in enumerate(scenes):
        renderer.draw(scene, W, H, (0, 0, W, H), target, _jitter(k))
        out.append(_read(target, 0, W, H)[..., :3].copy())
    return np.array(out)


def test_a_blurred_frame_is_the_mean_of_the_stills_at_the_sample_times(renderer):
    scene, t = moving(1.0), 0.5
    at = sample_scenes(scene, t, AA)
    blurred = renderer.render(scene_at(scene, t), W, H, sample_scene=at)
    stills = still_samples(renderer, [at(k) for k in range(AA)])
    np.testing.assert_allclose(blurred.color, stills.mean(axis=0), atol=2e-6)
    # sensitive to the pairing: the same stills with their times reversed against the jitters are not it
    reversed_ = still_samples(renderer, [at(k) for k in reversed(range(AA))])
    assert np.abs(blurred.color - reversed_.mean(axis=0)).max() > 0.05
    # and it is blurred: far from the sharp frame, whose AOVs (sample 0, at t) it keeps
    sharp = renderer.render(scene_at(scene, t), W, H)
    assert np.abs(blurred.color - sharp.color).mean() > 0.01
    assert np.array_equal(blurred.depth, sharp.depth) and np.array_equal(blurred.normal, sharp.normal)


def test_without_a_shutter_the_render_is_the_one_of_today(renderer):
    scene, t = moving(0.0), 0.5
    today = renderer.render(scene_at(scene, t), W, H)
    given = renderer.render(scene_at(scene, t), W, H, sample_scene=sample_scenes(scene, t, AA))
    for name in ("color", "depth", "normal", "steps", "de_evals", "iterations", "stage_evals"):
        assert np.array_equal(getattr(today, name), getattr(given, name)), name


def test_a_sample_scene_of_another_program_is_refused(renderer):
    scene = scene_at(moving(1.0), 0.5)
    other = scene.with_effect("fog", True)
    with pytest.raises(ValueError, match=r"sample_scene\(3\) needs another shader program"):
        renderer.render(scene, W, H, sample_scene=lambda k: other if k == 3 else scene)


# --- fractalview animate --shutter --------------------------------------------------------------------

def test_animate_with_a_shutter_writes_a_video(tmp_path):
    av = pytest.importorskip("av")
    path, out = tmp_path / "blur.toml", tmp_path / "blur.mp4"
    path.write_text(SCENE.replace("shutter = 1.0", "shutter = 0.0"))
    result = run("animate", path, "-o", out, "--size", f"{W}x{H}", "--shutter", "0.5")
    assert result.returncode == 0, result.stderr
    assert "shutter 0.5 over 8 samples a frame" in result.stdout
    with av.open(str(out)) as container:
        assert sum(1 for _ in container.decode(video=0)) == 4


def test_blurred_png_frames_resume_only_with_the_same_blur(tmp_path, renderer):
    path, folder = tmp_path / "blur.toml", tmp_path / "frames"
    path.write_text(SCENE)
    args = ("animate", path, "-o", f"{folder}/", "--size", f"{W}x{H}")
    result = run(*args)  # the scene's shutter, 1
    assert result.returncode == 0, result.stderr
    frames = sorted(folder.iterdir())
    assert len(frames) == 4 and all(animate.BLUR_KEY in Image.open(p).text for p in frames)
    # the PNG embeds the scene at the frame's time: rendering it again is the frame without blur
    blurred = np.asarray(Image.open(frames[2]), np.float32) / 255
    assert np.abs(blurred - renderer.render(fractalview.load_scene(frames[2]), W, H).color).mean() > 0.01
    stamps = {p.name: p.stat().st_mtime_ns for p in frames}
    result = run(*args)
    assert result.returncode == 0 and "4 already there" in result.stdout, result.stderr
    for other, problem in ((("--shutter", "0.5"), "with another motion blur"), (("--shutter", "0"), "with motion blur"),
                           (("--fps", "8", "--frames", "0:1"), "with another motion blur")):  # frame 0: t = 0 both
        result = run(*args, *other)
        assert result.returncode == 2 and result.stderr.count("\n") == 1, result.stderr
        assert f"frame_00000.png: was rendered {problem}" in result.stderr and "--overwrite" in result.stderr
    assert {p.name: p.stat().st_mtime_ns for p in frames} == stamps  # refused before anything was written
    result = run(*args, "--shutter", "0.5", "--overwrite")
    assert result.returncode == 0 and "wrote 4 frames" in result.stdout, result.stderr
    assert not np.array_equal(np.asarray(Image.open(frames[2]), np.float32) / 255, blurred)
    # and frames without blur are not kept by a run with it
    result = run(*args, "--shutter", "0", "--overwrite")
    assert result.returncode == 0 and "wrote 4 frames" in result.stdout, result.stderr
    assert not any(animate.BLUR_KEY in Image.open(p).text for p in frames)
    result = run(*args)
    assert result.returncode == 2 and "was rendered without motion blur" in result.stderr, result.stderr


def test_a_shutter_with_one_sample_says_it_blurs_nothing(tmp_path):
    path = tmp_path / "blur.toml"
    path.write_text(SCENE.replace("aa = 8", "aa = 1"))
    result = run("animate", path, "-o", f"{tmp_path / 'frames'}/", "--size", f"{W}x{H}", "--frames", "0:1")
    assert result.returncode == 0, result.stderr
    assert result.stderr.count("blurs nothing with one sample a frame") == 1, result.stderr
    assert ", shutter" not in result.stdout  # the summary does not claim a blur the note denies
    assert animate.BLUR_KEY not in Image.open(tmp_path / "frames" / "frame_00000.png").text


def test_a_shutter_with_one_sample_keeps_the_frames_of_no_shutter_and_back(tmp_path):
    """One sample is the frame at its time, blurred or not: one decision, so a run with --shutter keeps
    the frames of a run without it (and back), where it said it blurs nothing and then refused them."""
    path, folder = tmp_path / "blur.toml", tmp_path / "frames"
    path.write_text(SCENE.replace("aa = 8", "aa = 1"))
    args = ("animate", path, "-o", f"{folder}/", "--size", f"{W}x{H}", "--frames", "0:2")
    for shutter in ("0", "0.5", "0"):
        result = run(*args, "--shutter", shutter)
        assert result.returncode == 0, result.stderr
    assert "2 already there" in result.stdout and "wrote 0 frames" in result.stdout


# --- the benchmark ---------------------------------------------------------------------------------

def test_bench_motion_blur_writes_its_section(tmp_path, renderer):
    from fractalview.bench import motion_blur

    (tmp_path / "animation.md").write_text("# What an animation costs\n\ntable\n")
    rows = motion_blur.run(tmp_path, 16, 16, frames=2, runs=2)
    assert [r["shutter"] for r in rows] == [0.0, 0.5] and rows[0]["ratio"] == 1.0
    motion_blur.run(tmp_path, 16, 16, frames=2, runs=2)  # a rerun replaces its section
    report = (tmp_path / "animation.md").read_text()
    assert report.startswith("# What an animation costs\n\ntable\n\n## Motion blur")
    assert report.count("## Motion blur") == 1 and "Load average" in report and "| 0.5 | **" in report
