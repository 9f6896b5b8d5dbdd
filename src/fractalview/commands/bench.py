"""`fractalview bench NAME`: one benchmark (bench/), its report written to --out or the default folder."""

import argparse
from pathlib import Path

from . import arguments

BENCHMARKS = ("scenes", "objects", "effects", "accuracy", "mesh", "zoom", "animation", "farm", "explorer", "idle",
              "startup", "cone", "scale")


def run(argv: list[str]) -> int:
    from ..model.scene import SceneError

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
    parser.add_argument("--only", type=lambda text: [p for p in text.split(",") if p], default=None,
                        metavar="PARTS", help="explorer: only these parts, comma-separated, of sessions, iou (runs "
                        "the sessions too), window, flip, idle (default all)")
    parser.add_argument("--size", type=arguments.size, default=None, metavar="WxH",
                        help="default 1280x720 (scenes), 640x360 (effects, mesh, animation), 320x180 (accuracy, farm)")
    parser.add_argument("--runs", type=arguments.positive, default=None, help="timed frames per variant, median (default 5); animation: rounds (default 3); "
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
        from ..bench import default_folder

        args.out = default_folder(Path.cwd())
    if args.baseline is not None and not (args.baseline / "core" / "main.glsl").is_file():
        raise SceneError(f"--baseline: {args.baseline} is not a shaders/ folder (no core/main.glsl in it)")
    status = _run_benchmark(args)
    print(f"wrote the {args.which} report to {args.out}")
    return status


def _run_benchmark(args) -> int:
    from ..library import catalog
    from ..model.scene import SceneError

    if args.which == "explorer":
        from ..bench import explorer_idle, explorer_report

        unknown = [p for p in args.only or [] if p not in explorer_report.PARTS]
        if unknown:
            raise SceneError(f"--only: unknown part {unknown[0]!r} (known: {', '.join(explorer_report.PARTS)})")
        status = explorer_report.run(args.out, *(args.size or (1280, 720)), runs=args.runs or 1, scenes=args.scene,
                              only=args.only)
        if args.only and "idle" not in args.only:
            return status
        return max(status, explorer_idle.run(args.out))  # the idle report too: both are the explorer's
    if args.which == "idle":
        from ..bench import explorer_idle

        return explorer_idle.run(args.out)
    unknown = [f for f in args.fractal or [] if f not in catalog.fractals()]
    if unknown:
        raise SceneError(f"--fractal: unknown fractal {unknown[0]!r} (known: {', '.join(catalog.fractals())})")
    if args.which == "scenes":
        from ..bench import scenes

        return scenes.run(args.out, *(args.size or (1280, 720)), args.runs or 5, args.baseline)
    if args.which == "objects":
        from ..bench import objects

        return objects.run(args.out, *(args.size or (640, 360)), args.runs or 5)
    if args.which == "mesh":
        from ..bench import mesh

        levels = [1, 2, 3, 4, 5] if args.full else [1, 2, 3, 4]
        return mesh.run(args.out, levels, *(args.size or (640, 360)), args.runs or 5)
    if args.which == "animation":
        from ..bench import animation

        return animation.run(args.out, *(args.size or (640, 360)), rounds=args.runs or 3)
    if args.which == "farm":
        from ..bench import farm

        return farm.run(args.out, *(args.size or (320, 180)), rounds=args.runs or farm.ROUNDS)
    if args.which == "cone":
        from ..bench import cone

        return cone.run(args.out, *(args.size or (1280, 720)), runs=args.runs or cone.RUNS, scenes=args.scene)
    if args.which == "scale":
        from ..bench import scale

        return scale.run(args.out, full=args.full)
    if args.which == "startup":
        from ..bench import startup

        return startup.run(args.out, args.runs or startup.RUNS)
    if args.which == "zoom":
        from ..bench import deep_zoom

        return deep_zoom.run(args.out)
    if args.which == "effects":
        from ..bench import effects

        return effects.run(args.fractal, *(args.size or (640, 360)), args.runs or 5, args.out)
    from ..bench import accuracy

    return accuracy.run(args.fractal, *(args.size or (320, 180)), args.runs or 5, args.full, args.out)

