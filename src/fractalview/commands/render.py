"""`fractalview render SCENE -o OUT`: a scene, or a picture fractalview wrote, to a PNG, EXR or TIFF of any
size (streamed in bands), in this process or on the farm; a picture lends its record to the flags not given."""

import argparse
import contextlib
import os
from pathlib import Path

from . import arguments


def run(argv: list[str]) -> int:
    from ..formats.files import OutputError

    parser = argparse.ArgumentParser(prog="fractalview render", description="Render a scene to a PNG, an EXR or a TIFF.")
    parser.add_argument("scene", help="a .toml scene or a PNG, EXR or TIFF that fractalview wrote")
    parser.add_argument("-o", "--output", required=True, help="PNG, EXR or TIFF (.tif) to write (the scene is embedded)")
    parser.add_argument("--size", type=arguments.render_size, metavar="WxH",
                        help="default: a picture's own, else 1280x720; a PNG of any size renders in bounded "
                        "memory, streamed in bands")
    parser.add_argument("--region", type=arguments.region, metavar="X,Y,W,H",
                        help="render only this crop of the WxH image (y from the top): its pixels are the whole "
                        "image's there")
    parser.add_argument("--tile", type=arguments.positive, default=256, metavar="N",
                        help="tile side in pixels, a multiple of 4 (default 256)")
    parser.add_argument("--overwrite", action="store_true", help="replace OUTPUT if it exists")
    parser.add_argument("--quality", metavar="PRESET", help="apply a quality preset: draft, preview or final")
    parser.add_argument("--aa", type=arguments.samples, metavar="N", help="N anti-aliasing samples for every pixel, over the "
                        "scene's and the preset's (final adapts them: more where a pixel is noisy)")
    parser.add_argument("--bit-depth", metavar="8|16", help="a PNG's or TIFF's bits per channel (default: a "
                        "picture's own, else 8)")
    parser.add_argument("--passes", metavar="LIST", help="an EXR's layers beside its linear colour, a comma list "
                        "of depth, normal, ao, steps, object_id, or none (default: a picture's own, else none)")
    args = arguments.parsed(parser, argv, "the image's tiles")

    from .. import load_scene
    from ..formats.files import check_output
    from ..messages import shown_source
    from ..model.presets import with_preset, with_samples
    from ..outputs.render_output import plan

    scene = load_scene(args.scene)
    record = _recorded(args)
    target = plan(args.output, args.bit_depth, args.passes, arguments.farmed(args), record)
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
    with arguments.ProgressBar(f"rendering {region[2]}x{region[3]}") as progress, contextlib.ExitStack() as stack:
        from ..outputs.big_render import render_streamed

        renderer, farmed = arguments.renderer(args, stack)
        written = render_streamed(renderer, scene, width, height, output, target.bands(), args.tile, args.region,
                                  args.overwrite, progress)
    crop = f", region {','.join(map(str, args.region))} of {width}x{height}" if args.region else ""
    print(f"wrote {written} ({region[2]}x{region[3]}{crop}, {scene.described}{target.described}{farmed})")
    return 0


def _recorded(args):
    """A picture given as the scene renders again as it was: its record (render_record.py) sets the size
    and the region that no flag gives (its bit depth and passes: render_output.plan), and is returned;
    a .toml, or a picture from before the record, has today's defaults."""
    from ..outputs.render_record import read

    record = read(args.scene)
    if args.size is None and record is not None:
        args.size = record.size(arguments.MAX_SIDE)
        if args.size is not None and args.region is None:  # a region is of its size: --size alone is all of it
            args.region = record.region(*args.size)
    args.size = args.size or (1280, 720)
    return record

