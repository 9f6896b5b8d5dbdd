"""`fractalview animate SCENE -o OUT.mp4|OUT_DIR/`: every frame of an animated scene, as H.264 or PNG
frames (resumed where frames are already there), in this process or on the farm."""

import argparse
import os
import sys

from . import arguments


def run(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="fractalview animate", description="Render every frame of an animated "
                                     "scene into an H.264 video (OUT.mp4) or a folder of PNG frames (OUT_DIR/), "
                                     "which resumes where an interrupted run stopped.")
    parser.add_argument("scene", help="a .toml scene with an [animation] table")
    parser.add_argument("-o", "--output", required=True, help="OUT.mp4, or a folder (OUT_DIR/) for frame_00000.png ...")
    parser.add_argument("--fps", metavar="N", help="frames per second (default: the scene's [animation] fps)")
    parser.add_argument("--size", type=arguments.size, default=(1280, 720), metavar="WxH",
                        help="default 1280x720; even for a video")
    parser.add_argument("--quality", metavar="PRESET", help="apply a quality preset to every frame: draft, preview "
                        "or final")
    parser.add_argument("--aa", type=arguments.samples, metavar="N", help="N anti-aliasing samples for every pixel of every "
                        "frame, over the scene's and the preset's")
    parser.add_argument("--frames", metavar="A:B", help="only frames A <= i < B, counting from 0 (A: and :B too)")
    parser.add_argument("--shutter", metavar="S", help="motion blur: the fraction of each frame's interval the "
                        "shutter is open, 0 to 1, its quality.aa samples spread over it (default: the scene's "
                        "[animation] shutter, 0)")
    parser.add_argument("--overwrite", action="store_true", help="replace OUT.mp4, or frames in OUT_DIR that hold "
                        "something else")
    args = arguments.parsed(parser, argv, "the frames")

    from .. import load_scene
    from ..outputs import animate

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
    with arguments.ProgressBar(f"animating {job.width}x{job.height}", unit="frame") as progress:
        if arguments.farmed(args):
            from ..farm.cluster import client, worker_count

            with client(args.workers, args.scheduler, tell=arguments.say) as farm:
                what += f", on {worker_count(farm)} workers"
                result = animate.run(job, progress, client=farm)
        else:
            result = animate.run(job, progress)
    if blurs:
        from ..rendering.adaptive_aa import most_samples

        what += f", shutter {shutter:g} over {most_samples(first.quality)} samples a frame"
    if job.video:
        print(f"wrote {job.output} ({arguments.count(count, 'frame')}, {what}, H.264)")
    else:
        kept = f"; {result.kept} already there" if result.kept else ""
        print(f"wrote {arguments.count(result.rendered, 'frame')} to {job.output}{os.sep} ({what}{kept})")
    for failed in result.failed:
        print(f"fractalview: frame {failed.index} failed on every try: {failed.error}", file=sys.stderr)
    if result.failed:
        print(f"fractalview: {arguments.count(len(result.failed), 'frame')} missing; run the same command again to render them",
              file=sys.stderr)
        return 1
    return 0

