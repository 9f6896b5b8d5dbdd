"""`fractalview animate`: every frame of an animated scene, into an H.264 video or a folder of PNGs.

A video (OUT.mp4) is encoded in-process with PyAV (yuv420p, so common players play it) into a temporary
file beside OUT.mp4, published under its name only once it is complete (files.temporary_beside): an error,
Ctrl-C or SIGTERM deletes the temporary, so no half-valid video ever sits under the final name.

A folder (OUT_DIR/) gets frame_00000.png, frame_00001.png, ..., each written atomically with the scene at
its time embedded (so `fractalview render FRAME.png` renders that frame again). A file that is there is whole,
so an interrupted sequence resumes: a frame already there that holds this scene at that time (and this
size) is kept, not rendered again; one holding anything else is an error unless overwrite is given.

Motion blur ([animation] shutter, or --shutter): a frame's quality.aa samples are drawn at times spread
over its open shutter (animation.shutter), so the frame is no longer a function of the one scene a PNG
embeds, the scene at the frame's time (the shutter's centre: `fractalview render FRAME.png` renders that
frame unblurred). A blurred frame's PNG carries a second text chunk, BLUR_KEY: the shutter, the fps, the
sample count and a digest of every sample's scene. Resuming keeps a frame only if that chunk is what this
run would write (none when it renders without blur), so a frame of another shutter, frame rate or motion
around the frame's time is refused or, with overwrite, rendered again. A frame of one sample a pixel is not
blurred whatever the shutter (Job.blurs, the one decision): it is the frame at its time, and kept as such.

plan() checks everything the user gave before any frame is rendered; run() renders and writes.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import hashlib
import math
import os
import re
import tempfile
import time
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Callable, Iterator

from ..formats.files import OutputError, temporary_beside
from ..messages import shown_source
from ..model.scene import Scene, SceneError

VIDEO_SUFFIX = ".mp4"
BLUR_KEY = "fractalview-motion-blur"  # the PNG text chunk of a blurred frame: what else it was rendered from
X264_OPTIONS = {"crf": "18", "preset": "medium"}  # crf 18: about visually lossless (x264's guide)
ProgressCallback = Callable[[int, int], None]
FrameCallback = Callable[[int, float, float], None]  # frame index, seconds for all of it, of which the render


@dataclass(frozen=True)
class Job:
    scene: Scene  # the animated scene as loaded
    output: Path
    video: bool  # else a folder of PNG frames
    width: int
    height: int
    fps: float
    times: tuple[float, ...]  # every frame's time, the whole animation
    first: int  # frames first <= i < stop are rendered
    stop: int
    quality: str | None
    overwrite: bool
    samples: int | None = None  # --aa N over the preset: N samples a pixel, none adaptive

    @property
    def indices(self) -> range:
        return range(self.first, self.stop)

    def frame_scene(self, index: int) -> Scene:
        """The plain scene of frame `index`: the animation at its time, with the quality preset over it.
        This is what is rendered and what a PNG frame embeds."""
        from ..playback import scene_at

        return self._with_quality(scene_at(self.scene, self.times[index]))

    def blurs(self, frame: Scene) -> bool:
        """Whether a frame of this job is blurred (frame: its frame_scene, for its samples): an open
        shutter and more than one sample, decided once for the render, the PNG's record and the CLI."""
        from ..playback import blurs
        from ..rendering.adaptive_aa import most_samples

        return blurs(self.scene.animation, most_samples(frame.quality))

    def frame_samples(self, index: int, frame: Scene) -> Callable[[int], Scene] | None:
        """Motion blur: the scene of each of frame `index`'s samples, at its time while the shutter is
        open, the quality preset over it; None for a frame that is not blurred (every sample draws the
        frame). frame: frame_scene(index), which is sample 0's (at the frame's time itself)."""
        from ..playback import sample_scenes
        from ..rendering.adaptive_aa import most_samples

        if not self.blurs(frame):
            return None
        at = sample_scenes(self.scene, self.times[index], most_samples(frame.quality))
        return functools.cache(lambda k: frame if k == 0 else self._with_quality(at(k)))

    def _with_quality(self, scene: Scene) -> Scene:
        from ..model.presets import with_preset, with_samples

        scene = with_preset(scene, self.quality) if self.quality else scene
        return with_samples(scene, self.samples) if self.samples else scene

    def frame_path(self, index: int) -> Path:
        digits = max(5, len(str(len(self.times) - 1)))
        return self.output / f"frame_{index:0{digits}d}.png"


@dataclass
class Result:
    rendered: int = 0
    kept: int = 0  # PNG frames already there, as they would be rendered
    failed: list = dataclasses.field(default_factory=list)  # farm.stream.Failed: frames that failed every try


# --- the animation package, as this job uses it ------------------------------------------------------

def _max_fps() -> float:
    from ..animation.parse import TIMING  # [animation] fps's declared range: --fps has the same

    return next(p.max for p in TIMING if p.key == "fps")


def _with_fps(scene: Scene, fps: float) -> Scene:
    """The animation at another frame rate: the same motion, frames at t = i / fps."""
    return dataclasses.replace(scene, animation=dataclasses.replace(scene.animation, fps=fps))


def _with_shutter(scene: Scene, shutter: float) -> Scene:
    return dataclasses.replace(scene, animation=dataclasses.replace(scene.animation, shutter=shutter))


def _frame_times(scene: Scene) -> tuple[float, ...]:
    from ..playback import frame_times

    return tuple(frame_times(scene))


# --- checking what the user gave ---------------------------------------------------------------------

def parse_fps(text: str) -> float:
    """--fps: a number of frames per second, more than 0 and at most what [animation] fps allows."""
    try:
        fps = float(text)
    except ValueError:
        fps = math.nan
    if not (0.0 < fps <= _max_fps()):
        raise SceneError(f"--fps: expected a number of frames per second above 0 and at most {_max_fps():g}, "
                         f"got {text!r}")
    return fps


def parse_shutter(text: str) -> float:
    """--shutter: the fraction of a frame's interval the shutter is open, 0 (no blur) to 1."""
    try:
        shutter = float(text)
    except ValueError:
        shutter = math.nan
    if not 0.0 <= shutter <= 1.0:
        raise SceneError(f"--shutter: expected the fraction of a frame's interval the shutter is open, from 0 "
                         f"(no motion blur) to 1, got {text!r}")
    return shutter


def parse_frames(text: str) -> tuple[int | None, int | None]:
    """--frames A:B: frames A <= i < B; either may be left out (the first frame, the end)."""
    match = re.fullmatch(r"\s*(\d*)\s*:\s*(\d*)\s*", text)
    if not match:
        raise SceneError(f"--frames: expected A:B, frames A <= i < B counting from 0 (either may be left out), got {text!r}")
    first, stop = (int(g) if g else None for g in match.groups())
    return first, stop


def output_kind(output: str | os.PathLike) -> bool:
    """True for a video (a .mp4 name), False for a folder (one that exists, or a name ending in /)."""
    text = os.fspath(output)
    path = Path(text)
    if "\0" in text:  # the system calls would raise ValueError: no file can have such a name
        raise OutputError(f"{shown_source(path)}: a file name cannot hold a NUL character")
    if path.suffix.lower() == VIDEO_SUFFIX:
        return True
    if path.is_dir() or text.endswith(("/", os.sep)):
        return False
    raise OutputError(f"{shown_source(path)}: the output is a video (a .mp4 name) or a folder for PNG frames "
                      "(an existing folder, or a name ending in /)")


def plan(scene: Scene, output: str | os.PathLike, size: tuple[int, int], fps: float | None = None,
         frames: tuple[int | None, int | None] = (None, None), quality: str | None = None,
         overwrite: bool = False, source: str = "<scene>", shutter: float | None = None,
         samples: int | None = None) -> Job:
    """Check everything (scene, fps, frame range, size, output) before any frame is rendered; fps and
    shutter, when given, replace the scene's; samples (--aa N), the samples of every pixel."""
    video = output_kind(output)
    if scene.animation is None:
        raise SceneError(f"{shown_source(source)}: [animation]: this scene does not move (no [animation] table "
                         "with duration and fps); render a still with `fractalview render`")
    if fps is not None:
        scene = _with_fps(scene, fps)
    if shutter is not None:
        scene = _with_shutter(scene, shutter)
    fps = scene.animation.fps
    times = _frame_times(scene)
    count = len(times)
    first, stop = frames
    first = 0 if first is None else first
    stop = count if stop is None else stop
    if not 0 <= first < stop <= count:
        raise SceneError(f"--frames {first}:{stop}: out of range: the animation has {count} frames at {fps:g} fps "
                         f"(0:{count}), and A must be below B")
    if quality is not None:
        from ..model.presets import presets, with_preset

        if quality not in presets():
            with_preset(scene, quality)  # raises the one-line error naming the known presets
    width, height = size
    output = Path(output)
    if video:
        _pyav()  # installed? (before anything is rendered)
        if width % 2 or height % 2:
            raise SceneError(f"--size {width}x{height}: H.264 in yuv420p needs an even width and height "
                             f"(try {width + width % 2}x{height + height % 2})")
        if os.path.lexists(output) and not overwrite:  # fail before rendering, not after (a dangling link too)
            raise OutputError(f"{shown_source(output)}: already exists (pass --overwrite to replace it)")
        _check_video_folder(output)
    else:
        _make_folder(output)
    return Job(scene, output, video, width, height, fps, times, first, stop, quality, overwrite, samples)


def _check_video_folder(output: Path) -> None:
    if output.is_dir():
        raise OutputError(f"{shown_source(output)}: is a folder, not a file name")
    if not output.parent.is_dir():
        raise OutputError(f"{shown_source(output)}: folder {shown_source(output.parent)} does not exist")
    _check_writable(output.parent, output)


def _make_folder(folder: Path) -> None:
    if os.path.lexists(folder) and not folder.is_dir():
        raise OutputError(f"{shown_source(folder)}: exists and is not a folder")
    if not folder.is_dir():
        if not folder.parent.is_dir():
            raise OutputError(f"{shown_source(folder)}: folder {shown_source(folder.parent)} does not exist")
        try:
            folder.mkdir()
        except FileExistsError:
            pass
        except OSError as exc:
            raise OutputError(f"{shown_source(folder)}: cannot create the folder: {exc.strerror}") from None
    _check_writable(folder, folder)


def _check_writable(folder: Path, output: Path) -> None:
    """Fail before rendering if no file can be made in folder (an unnamed one: nothing is left behind)."""
    try:
        tempfile.TemporaryFile(dir=folder).close()
    except OSError as exc:
        raise OutputError(f"{shown_source(output)}: cannot write in {shown_source(folder)}: {exc.strerror}") from None


# --- rendering ---------------------------------------------------------------------------------------

def run(job: Job, progress: ProgressCallback | None = None, on_frame: FrameCallback | None = None,
        client=None) -> Result:
    """Render job's frames and write them; progress(done, total) after each frame rendered, those
    already there counted as done. client: a Dask client (farm.cluster.client) whose workers render
    the frames, else they render here."""
    if job.video:
        return _write_video(job, progress, on_frame, client)
    return _write_frames(job, progress, on_frame, client)


def _pixels(job: Job, todo, client) -> Iterator[tuple[int, object, float, float]]:
    """(index, 8-bit pixels or farm.stream.Failed, seconds for the frame, of which the render) for each
    (index, scene, sample_scene) of todo, in order: rendered here, or by the client's workers a window
    ahead (where the frame's seconds are the wait for it here, the farm's time per frame as seen)."""
    from .image_io import to_8bit

    frames = iter(todo)
    if client is None:
        while True:
            start = time.perf_counter()
            item = next(frames, None)  # the scene at its time, the preset: part of the frame's time
            if item is None:
                return
            index, scene, sample_scene = item
            rendering = time.perf_counter()
            pixels = to_8bit(_render(job, scene, sample_scene))
            end = time.perf_counter()
            yield index, pixels, end - start, end - rendering
    from ..farm.cluster import task_resources, window
    from ..farm.stream import in_order
    from ..farm.tasks import render_pixels, shader_key
    from ..formulas.embed import carried
    from ..model.scene_io import scene_to_toml
    from ..rendering.adaptive_aa import most_samples

    def tasks():
        for index, scene, sample_scene in frames:
            samples = tuple(scene_to_toml(sample_scene(k)) for k in range(most_samples(scene.quality))) \
                if sample_scene else None
            yield index, render_pixels, (scene_to_toml(scene), job.width, job.height, None, samples,
                                         shader_key(scene), carried(scene))

    last = time.perf_counter()
    for index, pixels in in_order(client, tasks(), window(client), task_resources(client)):
        now = time.perf_counter()
        yield index, pixels, now - last, now - last
        last = now


def _render(job: Job, scene: Scene, sample_scene: Callable[[int], Scene] | None = None):
    """The frame's colour, float sRGB H x W x 3, rendered here; sample_scene: each sample's scene."""
    from .. import render

    return render(scene, job.width, job.height, sample_scene=sample_scene, aovs=False).color


def _blur_record(job: Job, scene: Scene, sample_scene: Callable[[int], Scene] | None) -> str | None:
    """What a blurred frame's PNG records beside its scene (BLUR_KEY); None for a frame without blur."""
    from ..model.scene_io import scene_to_toml
    from ..rendering.adaptive_aa import most_samples

    if sample_scene is None:
        return None
    samples = most_samples(scene.quality)
    digest = hashlib.sha256("\0".join(scene_to_toml(sample_scene(k)) for k in range(samples)).encode())
    return (f"shutter = {job.scene.animation.shutter!r}\nfps = {job.fps!r}\nsamples = {samples}\n"
            f"sample_scenes_sha256 = \"{digest.hexdigest()}\"\n")


def _write_frames(job: Job, progress: ProgressCallback | None, on_frame: FrameCallback | None,
                  client=None) -> Result:
    from ..farm.stream import Failed
    from .image_io import save_png

    result = Result()
    todo = []
    for index in job.indices:  # every frame already there is checked before anything is rendered
        scene = job.frame_scene(index)
        sample_scene = job.frame_samples(index, scene)
        path = job.frame_path(index)
        if os.path.lexists(path):
            problem = _other_frame(path, scene, _blur_record(job, scene, sample_scene), job)
            if problem is None:
                result.kept += 1
                continue
            if not job.overwrite:
                raise OutputError(f"{shown_source(path)}: {problem}, not frame {index} of this scene "
                                  f"(t = {job.times[index]:g} s, {job.width}x{job.height}"
                                  f"{_shutter(job, sample_scene)}); "
                                  "pass --overwrite to replace it")
        todo.append((index, scene, sample_scene, path))
    scenes = {index: (scene, sample_scene, path) for index, scene, sample_scene, path in todo}
    rendering = ((index, scene, sample_scene) for index, scene, sample_scene, _ in todo)
    for done, (index, pixels, took, render_s) in enumerate(_pixels(job, rendering, client), start=1):
        start = time.perf_counter()
        if isinstance(pixels, Failed):
            result.failed.append(pixels)  # the others go on: a rerun renders only what is missing
        else:
            scene, sample_scene, path = scenes[index]
            record = _blur_record(job, scene, sample_scene)
            save_png(path, pixels, scene, overwrite=job.overwrite, texts={BLUR_KEY: record} if record else None)
            result.rendered += 1
            if on_frame:
                on_frame(index, took + time.perf_counter() - start, render_s)
        if progress:  # the frames already there count as done: a resumed run's bar starts at them
            progress(result.kept + done, result.kept + len(todo))
    return result


def _shutter(job: Job, sample_scene: Callable[[int], Scene] | None) -> str:
    return f", shutter {job.scene.animation.shutter:g}" if sample_scene else ""


def _other_frame(path: Path, scene: Scene, record: str | None, job: Job) -> str | None:
    """None if the PNG at path is this frame (its embedded scene, its blur record, its size), else what
    it is instead."""
    from PIL import Image

    from ..formats import png_text
    from ..model.scene_io import load_scene, scene_to_toml

    try:
        embedded = load_scene(path)
    except SceneError:
        return "is not a fractalview PNG"
    if scene_to_toml(embedded) != scene_to_toml(scene):
        return "holds another scene"
    try:
        recorded = _recorded_blur(path)
    except (OSError, png_text.PngTextError):
        return "is not a readable PNG"
    if recorded != record:
        if recorded is None:
            return "was rendered without motion blur"
        if record is None:
            return "was rendered with motion blur"
        return "was rendered with another motion blur (shutter, fps, samples or motion)"
    try:
        with Image.open(path) as image:  # reads the header only
            size = image.size
    except OSError:
        return "is not a readable PNG"
    if size != (job.width, job.height):
        return f"is {size[0]}x{size[1]}"
    return None


def _recorded_blur(path: Path) -> str | None:
    """The BLUR_KEY text of a PNG, or None."""
    from ..formats import png_text

    with open(path, "rb") as handle:
        handle.seek(len(png_text.SIGNATURE))
        return png_text.find_text(handle, BLUR_KEY, os.fstat(handle.fileno()).st_size)


def _write_video(job: Job, progress: ProgressCallback | None, on_frame: FrameCallback | None,
                 client=None) -> Result:
    av = _pyav()
    from ..farm.stream import Failed

    result = Result()
    total = len(job.indices)
    with temporary_beside(job.output, job.overwrite) as tmp:
        try:
            container = av.open(str(tmp), "w", format="mp4", options={"movflags": "+faststart"})
        except (av.FFmpegError, OSError) as exc:
            raise OutputError(f"{shown_source(job.output)}: cannot write: {_reason(exc)}") from None
        try:
            stream = _video_stream(container, job)
            interpolation = _accurate(av)
            todo = ((index, scene, job.frame_samples(index, scene))
                    for index, scene in ((i, job.frame_scene(i)) for i in job.indices))
            for done, (index, pixels, took, render_s) in enumerate(_pixels(job, todo, client), start=1):
                start = time.perf_counter()
                if isinstance(pixels, Failed):  # a video has no hole to leave: nothing is published
                    raise OutputError(f"{shown_source(job.output)}: frame {index} failed on every try: "
                                      f"{pixels.error}; no video written (a folder of PNG frames keeps the rest)")
                frame = av.VideoFrame.from_ndarray(pixels, format="rgb24")
                frame = frame.reformat(format="yuv420p", dst_colorspace="ITU709", dst_color_range="MPEG",
                                       interpolation=interpolation)
                frame.pts = done - 1
                container.mux(stream.encode(frame))
                result.rendered += 1
                if on_frame:
                    on_frame(index, took + time.perf_counter() - start, render_s)
                if progress:
                    progress(done, total)
            container.mux(stream.encode(None))  # what the encoder still holds (B-frames, lookahead)
        except BaseException as exc:
            with contextlib.suppress(Exception):  # the temporary is deleted anyway: keep the first error
                container.close()
            if isinstance(exc, (av.FFmpegError, OSError)):
                raise OutputError(f"{shown_source(job.output)}: cannot write the video: {_reason(exc)}") from None
            raise
        try:
            container.close()  # the index (moov), moved to the front for streaming (faststart)
        except (av.FFmpegError, OSError) as exc:
            raise OutputError(f"{shown_source(job.output)}: cannot write the video: {_reason(exc)}") from None
    return result


def _video_stream(container, job: Job):
    """An H.264 stream at job's fps, yuv420p, tagged BT.709 (what the frames are converted with)."""
    rate = Fraction(job.fps).limit_denominator(1001)
    stream = container.add_stream("libx264", rate=rate, options=dict(X264_OPTIONS))
    stream.width, stream.height, stream.pix_fmt = job.width, job.height, "yuv420p"
    stream.codec_context.time_base = 1 / rate
    context = stream.codec_context
    for name, value in (("colorspace", 1), ("color_primaries", 1), ("color_trc", 1), ("color_range", 1)):
        with contextlib.suppress(AttributeError, TypeError, ValueError):  # older PyAV: untagged, still plays
            setattr(context, name, value)
    return stream


def _accurate(av):
    """swscale's accurate rounding for RGB to yuv420p: without it every channel comes back about 0.2 of a
    level off on average, a bias a still render comparison sees. Older PyAV: its default."""
    try:
        from av.video.reformatter import Interpolation

        return Interpolation.BILINEAR | Interpolation.ACCURATE_RND
    except (ImportError, AttributeError, TypeError):
        return None


def _pyav():
    try:
        import av
    except ImportError:
        raise OutputError("writing a video needs PyAV: pip install 'fractalview[video]' (or pip install av); "
                          "a folder output (OUT_DIR/) writes PNG frames without it") from None
    return av


def _reason(exc: BaseException) -> str:
    return getattr(exc, "strerror", None) or str(exc)
