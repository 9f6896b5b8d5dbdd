"""`fractalview [SCENE]`: the explorer's window on a scene (the Mandelbulb without one)."""

import argparse
from pathlib import Path

from . import arguments


def run(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(
        prog="fractalview", description="Explore a 3D fractal (subcommands: render, animate, list, bench, new, check).")
    parser.add_argument("scene", nargs="?", help="a .toml scene or a fractalview PNG (default: the Mandelbulb)")
    parser.add_argument("--window", type=arguments.size, metavar="WxH", help="initial window size (default 1280x720)")
    parser.add_argument("--screenshots", type=Path, metavar="DIR", help="folder for screenshots (default screenshots/)")
    parser.add_argument("--budget", type=arguments.positive, metavar="MS", help="frame time to hold while moving (default 66)")
    parser.add_argument("--samples", type=arguments.positive, metavar="N", help="samples accumulated when still (default 4)")
    args = arguments.parsed(parser, argv)
    from ..explorer import explore

    return explore(args.scene, window=args.window, screenshots=args.screenshots,
                   budget_s=args.budget / 1000.0 if args.budget else None, samples=args.samples)

