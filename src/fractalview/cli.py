"""The command line: `fractalview [SCENE]`, `fractalview render`, `animate`, `list`, `bench`, `new`, `check`.

Every failure the user can cause (a bad scene, an unwritable output, a shader that does not compile)
ends with one line on stderr and exit status 2, never a traceback. So do the ways a user stops it:
Ctrl-C (130), SIGTERM and SIGHUP (128 + the signal, after the same clean-up as Ctrl-C) and a reader
that closes the pipe (141, quietly, as `yes | head -1`). This module imports only sys at the top: the
rest is imported inside main's handlers, so that a Ctrl-C during the imports is quiet too.
"""

import sys  # and nothing else here, not even `from __future__` (an import of its own): see main

TYPE_CHECKING = False  # typing.TYPE_CHECKING without importing typing
if TYPE_CHECKING:
    from .library.declarations import Param

SUBCOMMANDS = ("render", "animate", "list", "bench", "new", "check")
BENCHMARKS = ("scenes", "objects", "effects", "accuracy", "mesh", "zoom", "animation", "farm", "explorer", "idle",
              "startup", "cone", "scale")
MAX_PIXELS = 64 * 10**6  # a frame held whole (video): its float arrays take ~60 bytes a pixel
MAX_SIDE = 65535  # a render streamed band by band (big_render.py, the farm's too): any size a viewer opens
STOP_SIGNALS = ("SIGTERM", "SIGHUP")
SIGPIPE_STATUS = 128 + 13


class Stopped(SystemExit):
    """SIGTERM or SIGHUP, raised wherever the program is so that it unwinds as Ctrl-C does (the
    temporary file of a write is deleted, the progress bar closed). A SystemExit, so that no
    `except Exception` on the way stops it."""


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    try:
        with _StopSignals():
            return _run(argv)
    except KeyboardInterrupt:
        return 130
    except Stopped as exc:
        return exc.code
    except BrokenPipeError:
        return _after_closed_pipe()
    except RuntimeError as exc:  # Python 3.11 wraps what a signal raises in a class's __set_name__
        if isinstance(exc.__cause__, KeyboardInterrupt):
            return 130
        if isinstance(exc.__cause__, Stopped):
            return exc.__cause__.code
        raise


def _run(argv: list[str]) -> int:
    user_errors = _user_errors()
    try:
        if argv and argv[0] in SUBCOMMANDS:
            status = {"render": _render, "animate": _animate, "list": _list, "bench": _bench, "new": _new,
                      "check": _check}[argv[0]](argv[1:])
        elif argv and (nearest := _mistyped_subcommand(argv[0])):
            print(f"fractalview: error: {argv[0]!r} is no subcommand and no file: did you mean {nearest}? "
                  f"(subcommands: {', '.join(SUBCOMMANDS)})", file=sys.stderr)
            status = 2
        else:
            status = _explore(argv)
        sys.stdout.flush()  # a closed pipe shows up here, inside main, not in the interpreter's exit
        return status
    except user_errors as exc:
        print(f"fractalview: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        raise
    except OSError as exc:  # e.g. a benchmark's --out folder that cannot be written
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"fractalview: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 2


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def _mistyped_subcommand(word: str) -> str | None:
    """The subcommand `word` is a slip of, where no file of that name exists (the explorer opens files)."""
    import difflib
    import os

    if word.startswith("-") or any(c in word for c in "./\\") or os.path.lexists(word):
        return None  # a path: the explorer's own "no such file" names it
    # 0.75: one letter dropped, doubled or swapped in a subcommand, but not "menger" for render (0.67)
    nearest = difflib.get_close_matches(word.lower(), SUBCOMMANDS, n=1, cutoff=0.75)
    return nearest[0] if nearest else None


def _user_errors() -> tuple[type[Exception], ...]:
    from .compose.shader_build import ShaderError
    from .formats.files import OutputError
    from .library.declarations import DeclarationError
    from .library.preprocessor import PreprocessError
    from .model.scene import SceneError
    from .rendering.context import ContextError

    return SceneError, OutputError, ShaderError, ContextError, PreprocessError, DeclarationError


class _StopSignals:
    """While main runs, SIGTERM and SIGHUP raise Stopped(128 + signum) instead of killing the process on
    the spot, which left a render's temporary file behind. A signal that was ignored when we started
    (nohup) stays ignored; other handlers (the explorer's, while its window is open) take over and give
    this one back as usual."""

    def __enter__(self) -> "_StopSignals":
        import signal

        self.previous = {}
        for name in STOP_SIGNALS:
            signum = getattr(signal, name, None)  # Windows has no SIGHUP
            if signum is None or signal.getsignal(signum) != signal.SIG_DFL:
                continue
            try:
                self.previous[signum] = signal.signal(signum, self._stop)
            except ValueError:  # main() called off the main thread: signals are not ours to set
                break
        return self

    def __exit__(self, *exc) -> None:
        import signal

        for signum, handler in self.previous.items():
            signal.signal(signum, handler)

    def _stop(self, signum: int, frame) -> None:
        import signal

        for other in self.previous:  # the clean-up is under way: a second signal must not cut it short
            signal.signal(other, signal.SIG_IGN)
        raise Stopped(128 + signum)


def _after_closed_pipe() -> int:
    """stdout's reader went away (`fractalview list | head -1`). Unix tools die of SIGPIPE there,
    silently, and the shell reports 128 + 13; Python ignores SIGPIPE, so say the same by hand (a
    pipeline under `set -o pipefail` then sees what it would from `yes`). stdout is pointed at devnull
    so that the interpreter's last flush does not fail again, loudly."""
    import os

    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (AttributeError, OSError, ValueError):  # no real stdout (main called in-process)
        pass
    return SIGPIPE_STATUS


def _width_height(text: str) -> tuple[int, int]:
    import argparse

    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT like 640x360, got {text!r}") from None
    return w, h


def _size(text: str) -> tuple[int, int]:
    import argparse

    w, h = _width_height(text)
    if not (1 <= w <= 16384 and 1 <= h <= 16384) or w * h > MAX_PIXELS:
        raise argparse.ArgumentTypeError(
            f"size must be between 1x1 and 16384x16384 and at most {MAX_PIXELS // 10**6} megapixels, got {text!r}")
    return w, h


def _render_size(text: str) -> tuple[int, int]:
    """render's --size: every render streams in bands (the farm's too), so only a side's length is
    bounded."""
    import argparse

    w, h = _width_height(text)
    if not (1 <= w <= MAX_SIDE and 1 <= h <= MAX_SIDE):
        raise argparse.ArgumentTypeError(f"size must be between 1x1 and {MAX_SIDE}x{MAX_SIDE}, got {text!r}")
    return w, h


def _region(text: str) -> tuple[int, int, int, int]:
    import argparse

    try:
        x, y, w, h = (int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y,W,H like 0,0,640,360, got {text!r}") from None
    if x < 0 or y < 0 or w < 1 or h < 1:
        raise argparse.ArgumentTypeError(f"expected X, Y from 0 and W, H from 1, got {text!r}")
    return x, y, w, h


def _positive(text: str) -> int:
    import argparse

    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number of at least 1, got {text!r}")
    return value


def _samples(text: str) -> int:
    """--aa N: a whole number in the range of [quality] aa."""
    import argparse

    from .model.sections import RENDER_SETTINGS

    aa = next(p for p in RENDER_SETTINGS if p.key == "aa")
    try:
        value = int(text)
    except ValueError:
        value = 0
    if not aa.min <= value <= aa.max:
        raise argparse.ArgumentTypeError(f"expected a whole number from {aa.min:g} to {aa.max:g}, got {text!r}")
    return value


def _render(argv: list[str]) -> int:
    import argparse
    from pathlib import Path

    from .formats.files import OutputError

    parser = argparse.ArgumentParser(prog="fractalview render", description="Render a scene to a PNG, an EXR or a TIFF.")
    parser.add_argument("scene", help="a .toml scene or a PNG, EXR or TIFF that fractalview wrote")
    parser.add_argument("-o", "--output", required=True, help="PNG, EXR or TIFF (.tif) to write (the scene is embedded)")
    parser.add_argument("--size", type=_render_size, metavar="WxH",
                        help="default: a picture's own, else 1280x720; a PNG of any size renders in bounded "
                        "memory, streamed in bands")
    parser.add_argument("--region", type=_region, metavar="X,Y,W,H",
                        help="render only this crop of the WxH image (y from the top): its pixels are the whole "
                        "image's there")
    parser.add_argument("--tile", type=_positive, default=256, metavar="N",
                        help="tile side in pixels, a multiple of 4 (default 256)")
    parser.add_argument("--overwrite", action="store_true", help="replace OUTPUT if it exists")
    parser.add_argument("--quality", metavar="PRESET", help="apply a quality preset: draft, preview or final")
    parser.add_argument("--aa", type=_samples, metavar="N", help="N anti-aliasing samples for every pixel, over the "
                        "scene's and the preset's (final adapts them: more where a pixel is noisy)")
    parser.add_argument("--bit-depth", metavar="8|16", help="a PNG's or TIFF's bits per channel (default: a "
                        "picture's own, else 8)")
    parser.add_argument("--passes", metavar="LIST", help="an EXR's layers beside its linear colour, a comma list "
                        "of depth, normal, ao, steps, object_id, or none (default: a picture's own, else none)")
    _farm_arguments(parser, "the image's tiles")
    _embedded_code_argument(parser)
    args = parser.parse_args(argv)
    _allow_embedded_code(args)
    import contextlib
    import os

    from . import load_scene
    from .formats.files import check_output
    from .messages import shown_source
    from .model.presets import with_preset, with_samples
    from .outputs.render_output import plan

    scene = load_scene(args.scene)
    record = _recorded(args)
    target = plan(args.output, args.bit_depth, args.passes, _farmed(args), record)
    if args.quality:
        scene = with_preset(scene, args.quality)
    if args.aa:
        scene = with_samples(scene, args.aa)
    output = Path(args.output)
    if os.path.lexists(output) and not args.overwrite:  # fail before the render, not after it (a dangling link too)
        raise OutputError(f"{shown_source(output)}: already exists (pass --overwrite to replace it)")
    width, height = args.size
    region = args.region or (0, 0, width, height)
    if region[0] + region[2] > width or region[1] + region[3] > height:
        raise OutputError(f"--region {','.join(map(str, region))}: not within the {width}x{height} image")
    if args.tile % 4:
        raise OutputError(f"--tile {args.tile}: a multiple of 4 (adaptive anti-aliasing's blocks)")
    check_output(output, args.overwrite)  # a missing or unwritable folder: said before the farm starts
    with _progress_bar(f"rendering {region[2]}x{region[3]}") as progress, contextlib.ExitStack() as stack:
        from .outputs.big_render import render_streamed

        renderer, farmed = _renderer(args, stack)
        written = render_streamed(renderer, scene, width, height, output, target.bands(), args.tile, args.region,
                                  args.overwrite, progress)
    crop = f", region {','.join(map(str, args.region))} of {width}x{height}" if args.region else ""
    print(f"wrote {written} ({region[2]}x{region[3]}{crop}, {scene.described}{target.described}{farmed})")
    return 0


def _recorded(args):
    """A picture given as the scene renders again as it was: its record (render_record.py) sets the size
    and the region that no flag gives (its bit depth and passes: render_output.plan), and is returned;
    a .toml, or a picture from before the record, has today's defaults."""
    from .outputs.render_record import read

    record = read(args.scene)
    if args.size is None and record is not None:
        args.size = record.size(MAX_SIDE)
        if args.size is not None and args.region is None:  # a region is of its size: --size alone is all of it
            args.region = record.region(*args.size)
    args.size = args.size or (1280, 720)
    return record


def _embedded_code_argument(parser) -> None:
    parser.add_argument("--allow-embedded-code", action="store_true",
                        help="compile the GLSL of formulas a PNG, EXR or TIFF carries and this machine lacks (code from "
                        "a picture runs on your GPU: only for pictures you trust)")


def _allow_embedded_code(args) -> None:
    from .formulas import embed as formula_embed

    formula_embed.allow(args.allow_embedded_code)


def _farm_arguments(parser, what: str) -> None:
    parser.add_argument("--workers", type=_positive, default=1, metavar="N",
                        help=f"render {what} on a local Dask cluster of N worker processes (default 1: here, "
                        "in this process); needs the [farm] extra")
    parser.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                        help=f"render {what} on the Dask cluster at this address (its workers started with "
                        "`dask worker tcp://HOST:PORT --nthreads 1`)")


def _renderer(args, stack):
    """What draws render's bands, and what to say of it: this process's renderer, or the farm's workers
    (their client closed with `stack`)."""
    if not _farmed(args):
        import fractalview

        return fractalview.default_renderer(), ""
    from .farm.cluster import client, worker_count
    from .farm.poster import FarmRenderer

    farm = stack.enter_context(client(args.workers, args.scheduler, tell=_say))
    return FarmRenderer(farm), f", tiles on {worker_count(farm)} workers"


def _farmed(args) -> bool:
    return args.scheduler is not None or args.workers > 1


def _say(line: str) -> None:
    """A line for the user on stderr, above the progress bar where one is shown (tqdm.write moves it)."""
    if "tqdm" in sys.modules:
        sys.modules["tqdm"].tqdm.write(line, file=sys.stderr)
    else:
        print(line, file=sys.stderr)


class _progress_bar:
    """A tqdm bar over tiles (or frames) that appears only when a render takes more than a moment; tqdm
    itself is imported only then (20 ms of a quick render's start-up otherwise)."""

    DELAY_S = 0.5

    def __init__(self, label: str, unit: str = "tile"):
        self.label, self.unit, self.bar = label, unit, None

    def __enter__(self):
        import time

        self.start = time.monotonic()
        return self

    def __call__(self, done: int, total: int) -> None:
        if self.bar is None:
            import time

            if done >= total or time.monotonic() - self.start < self.DELAY_S:
                return
            from tqdm import tqdm

            self.bar = tqdm(total=total, initial=done, desc=self.label, unit=self.unit, leave=False)
        self.bar.update(done - self.bar.n)

    def __exit__(self, *exc) -> None:
        if self.bar is not None:
            self.bar.close()


def _animate(argv: list[str]) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="fractalview animate", description="Render every frame of an animated "
                                     "scene into an H.264 video (OUT.mp4) or a folder of PNG frames (OUT_DIR/), "
                                     "which resumes where an interrupted run stopped.")
    parser.add_argument("scene", help="a .toml scene with an [animation] table")
    parser.add_argument("-o", "--output", required=True, help="OUT.mp4, or a folder (OUT_DIR/) for frame_00000.png ...")
    parser.add_argument("--fps", metavar="N", help="frames per second (default: the scene's [animation] fps)")
    parser.add_argument("--size", type=_size, default=(1280, 720), metavar="WxH",
                        help="default 1280x720; even for a video")
    parser.add_argument("--quality", metavar="PRESET", help="apply a quality preset to every frame: draft, preview "
                        "or final")
    parser.add_argument("--aa", type=_samples, metavar="N", help="N anti-aliasing samples for every pixel of every "
                        "frame, over the scene's and the preset's")
    parser.add_argument("--frames", metavar="A:B", help="only frames A <= i < B, counting from 0 (A: and :B too)")
    parser.add_argument("--shutter", metavar="S", help="motion blur: the fraction of each frame's interval the "
                        "shutter is open, 0 to 1, its quality.aa samples spread over it (default: the scene's "
                        "[animation] shutter, 0)")
    parser.add_argument("--overwrite", action="store_true", help="replace OUT.mp4, or frames in OUT_DIR that hold "
                        "something else")
    _farm_arguments(parser, "the frames")
    _embedded_code_argument(parser)
    args = parser.parse_args(argv)
    _allow_embedded_code(args)
    import os

    from . import load_scene
    from .outputs import animate

    fps = animate.parse_fps(args.fps) if args.fps is not None else None
    frames = animate.parse_frames(args.frames) if args.frames is not None else (None, None)
    shutter = animate.parse_shutter(args.shutter) if args.shutter is not None else None
    job = animate.plan(load_scene(args.scene), args.output, args.size, fps, frames, args.quality, args.overwrite,
                       source=args.scene, shutter=shutter, samples=args.aa)
    count = len(job.indices)
    shutter, first = job.scene.animation.shutter, job.frame_scene(job.first)
    blurs = job.blurs(first)  # the one decision: the frames, their PNGs' records and these lines follow it
    if shutter and not blurs:
        print(f"fractalview: note: shutter {shutter:g} blurs nothing with one sample a frame (quality.aa = 1): "
              "the samples are what is spread over the shutter's interval; the frames are those of no shutter",
              file=sys.stderr)
    what = f"{job.width}x{job.height}, {job.fps:g} fps, frames {job.first}:{job.stop}, {job.scene.described}"
    with _progress_bar(f"animating {job.width}x{job.height}", unit="frame") as progress:
        if _farmed(args):
            from .farm.cluster import client, worker_count

            with client(args.workers, args.scheduler, tell=_say) as farm:
                what += f", on {worker_count(farm)} workers"
                result = animate.run(job, progress, client=farm)
        else:
            result = animate.run(job, progress)
    if blurs:
        from .rendering.adaptive_aa import most_samples

        what += f", shutter {shutter:g} over {most_samples(first.quality)} samples a frame"
    if job.video:
        print(f"wrote {job.output} ({_count(count, 'frame')}, {what}, H.264)")
    else:
        kept = f"; {result.kept} already there" if result.kept else ""
        print(f"wrote {_count(result.rendered, 'frame')} to {job.output}{os.sep} ({what}{kept})")
    for failed in result.failed:
        print(f"fractalview: frame {failed.index} failed on every try: {failed.error}", file=sys.stderr)
    if result.failed:
        print(f"fractalview: {_count(len(result.failed), 'frame')} missing; run the same command again to render them",
              file=sys.stderr)
        return 1
    return 0


def _new(argv: list[str]) -> int:
    from .formulas import new as formula_new

    return formula_new.run(argv)


def _check(argv: list[str]) -> int:
    from .formulas import check as formula_check

    return formula_check.run(argv)


def _list(argv: list[str]) -> int:
    import argparse

    from .library import catalog
    from .model.scene_objects import MATERIAL, TRANSFORM

    parser = argparse.ArgumentParser(prog="fractalview list", description="List fractals, effects and the "
                                     "nodes of scenes of objects, with their parameters.")
    parser.parse_args(argv)
    print("Fractals ([params] of a scene, or fractal = NAME in [[objects]]):")
    for name, unit in catalog.fractals().items():
        _print_unit(name, unit.help, unit.params)
    print("\nEffects ([effects] of a scene; each is compiled in only when listed):")
    for name, unit in catalog.effects().items():
        excludes = unit.attrs.get("excludes")
        _print_unit(name, unit.help + (f" (not with {excludes})" if excludes else ""), unit.params)
    headings = {"shape": "Shapes (shape = NAME in [[objects]], with its params)",
                "operator": "Operators (op = NAME in [[objects]]; their parameters sit beside op)",
                "deform": "Deformations (deform = [{ type = NAME, ... }] in [[objects]])",
                "domain": "Domain operations (domain = [{ type = NAME, ... }] in [[objects]])"}
    for kind, heading in headings.items():
        print(f"\n{heading}:")
        for name, unit in catalog.nodes(kind).items():
            _print_unit(name, unit.help, unit.params)
    print("\nLights ([[lights]] of a scene, up to 3: kind = NAME, its params, shadows = true|false):")
    for name, unit in catalog.lights().items():
        _print_unit(name, unit.help, unit.params)
    from .model import palettes

    print("\nPalettes ([colouring] palette = NAME, a file of palettes/; or inline stops, see the README):")
    for name in palettes.known():
        _print_unit(name, "the cosine ramp between [colouring] base and accent (the default)"
                    if name == palettes.COSINE else palettes.named(name)[0], ())
    print("\nEvery object's tables:")
    for unit in (TRANSFORM, MATERIAL):
        _print_unit(unit.name, unit.help, unit.params)
    return 0


def _print_unit(name: str, help_text: str, params: "tuple[Param, ...]") -> None:
    help_text = help_text.removeprefix(f"{name}: ")  # a formula from an older template names itself
    print(f"  {name}: {help_text}")
    for p in params:
        default = ",".join(f"{v:g}" for v in p.default) if p.type == "vec3" else p.default
        print(f"      {p.key:<14} {p.type:<6} {p.describe_range():<16} default {default!s:<12} {p.help}")


def _bench(argv: list[str]) -> int:
    import argparse
    from pathlib import Path

    from .model.scene import SceneError

    parser = argparse.ArgumentParser(prog="fractalview bench", description="Measure what quality costs.")
    parser.add_argument("which", choices=BENCHMARKS,
                        help="scenes: every scene's render time; objects: each scene of objects and what each "
                             "object costs; effects: each effect alone against the bare scene; accuracy: every quality knob "
                             "swept against a converged reference; zoom: float against double in a deep zoom; "
                             "mesh: the ray-marched Menger sponge against a triangle mesh of it; animation: "
                             "frames per second of animate into a video, per animated scene and quality preset, and "
                             "what motion blur costs; farm: frames per minute in-process and on 1 and 2 local "
                             "Dask workers, the farm's overheads, and a model of scaling to N machines; explorer: "
                             "scripted sessions (open, fly, orbit, drag, toggle, next scene) replayed through the "
                             "explorer's own drawing offscreen (--scene NAME, or all), then idle; idle: the real "
                             "explorer window left alone, its CPU share and frames asleep and hidden; startup: a whole "
                             "fractalview render against its draw; cone: each still scene with and without the cone pre-pass, at "
                             "equal error; scale: time and peak memory of a render from 1 to 151 megapixels")
    parser.add_argument("--fractal", action="append", help="only this fractal (repeatable)")
    parser.add_argument("--scene", action="append", help="explorer: this scene of scenes/ (repeatable; all: every "
                        "still scene; default mandelbulb, menger, a hybrid and a scene of objects)")
    parser.add_argument("--size", type=_size, default=None, metavar="WxH",
                        help="default 1280x720 (scenes), 640x360 (effects, mesh, animation), 320x180 (accuracy, farm)")
    parser.add_argument("--runs", type=_positive, default=None, help="timed frames per variant, median (default 5); animation: rounds (default 3); "
                             "farm: rounds (default 9)")
    parser.add_argument("--full", action="store_true", help="accuracy: a wider sweep (takes longer); scale: the "
                        "biggest size at the final preset too")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the report (default: docs/ in fractalview's checkout, else ./fractalview-bench)")
    parser.add_argument("--baseline", type=Path, metavar="DIR",
                        help="scenes: also draw the one-fractal scenes from this shaders/ folder (another version), "
                             "alternating frames, and give the ratio")
    args = parser.parse_args(argv)
    if args.out is None:
        from .bench import default_folder

        args.out = default_folder(Path.cwd())
    if args.baseline is not None and not (args.baseline / "core" / "main.glsl").is_file():
        raise SceneError(f"--baseline: {args.baseline} is not a shaders/ folder (no core/main.glsl in it)")
    status = _run_benchmark(args)
    print(f"wrote the {args.which} report to {args.out}")
    return status


def _run_benchmark(args) -> int:
    from .library import catalog
    from .model.scene import SceneError

    if args.which == "explorer":
        from .bench import explorer

        status = explorer.run(args.out, *(args.size or (1280, 720)), runs=args.runs or 1, scenes=args.scene)
        from .bench import explorer_idle
        return max(status, explorer_idle.run(args.out))
    if args.which == "idle":
        from .bench import explorer_idle

        return explorer_idle.run(args.out)
    unknown = [f for f in args.fractal or [] if f not in catalog.fractals()]
    if unknown:
        raise SceneError(f"--fractal: unknown fractal {unknown[0]!r} (known: {', '.join(catalog.fractals())})")
    if args.which == "scenes":
        from .bench import scenes

        return scenes.run(args.out, *(args.size or (1280, 720)), args.runs or 5, args.baseline)
    if args.which == "objects":
        from .bench import objects

        return objects.run(args.out, *(args.size or (640, 360)), args.runs or 5)
    if args.which == "mesh":
        from .bench import mesh

        levels = [1, 2, 3, 4, 5] if args.full else [1, 2, 3, 4]
        return mesh.run(args.out, levels, *(args.size or (640, 360)), args.runs or 5)
    if args.which == "animation":
        from .bench import animation

        return animation.run(args.out, *(args.size or (640, 360)), rounds=args.runs or 3)
    if args.which == "farm":
        from .bench import farm

        return farm.run(args.out, *(args.size or (320, 180)), rounds=args.runs or farm.ROUNDS)
    if args.which == "cone":
        from .bench import cone

        return cone.run(args.out, *(args.size or (1280, 720)), runs=args.runs or cone.RUNS, scenes=args.scene)
    if args.which == "scale":
        from .bench import scale

        return scale.run(args.out, full=args.full)
    if args.which == "startup":
        from .bench import startup

        return startup.run(args.out, args.runs or startup.RUNS)
    if args.which == "zoom":
        from .bench import deep_zoom

        return deep_zoom.run(args.out)
    if args.which == "effects":
        from .bench import effects

        return effects.run(args.fractal, *(args.size or (640, 360)), args.runs or 5, args.out)
    from .bench import accuracy

    return accuracy.run(args.fractal, *(args.size or (320, 180)), args.runs or 5, args.full, args.out)


def _explore(argv: list[str]) -> int:
    import argparse
    from pathlib import Path

    parser = argparse.ArgumentParser(
        prog="fractalview", description="Explore a 3D fractal (subcommands: render, animate, list, bench, new, check).")
    parser.add_argument("scene", nargs="?", help="a .toml scene or a fractalview PNG (default: the Mandelbulb)")
    parser.add_argument("--window", type=_size, metavar="WxH", help="initial window size (default 1280x720)")
    parser.add_argument("--screenshots", type=Path, metavar="DIR", help="folder for screenshots (default screenshots/)")
    parser.add_argument("--budget", type=_positive, metavar="MS", help="frame time to hold while moving (default 66)")
    parser.add_argument("--samples", type=_positive, metavar="N", help="samples accumulated when still (default 4)")
    _embedded_code_argument(parser)
    args = parser.parse_args(argv)
    _allow_embedded_code(args)
    from .explorer import explore

    return explore(args.scene, window=args.window, screenshots=args.screenshots,
                   budget_s=args.budget / 1000.0 if args.budget else None, samples=args.samples)
