"""What several subcommands share: their argument types (sizes, regions, sample counts), the farm's
and the embedded code's flags, the renderer they pick, and the progress bar and the lines they print."""

import argparse
import sys
import time

MAX_PIXELS = 64 * 10**6  # a frame held whole (video): its float arrays take ~60 bytes a pixel
MAX_SIDE = 65535  # a render streamed band by band (big_render.py, the farm's too): any size a viewer opens


def count(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def width_height(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT like 640x360, got {text!r}") from None
    return w, h


def size(text: str) -> tuple[int, int]:
    w, h = width_height(text)
    if not (1 <= w <= 16384 and 1 <= h <= 16384) or w * h > MAX_PIXELS:
        raise argparse.ArgumentTypeError(
            f"size must be between 1x1 and 16384x16384 and at most {MAX_PIXELS // 10**6} megapixels, got {text!r}")
    return w, h


def render_size(text: str) -> tuple[int, int]:
    """render's --size: every render streams in bands (the farm's too), so only a side's length is
    bounded."""
    w, h = width_height(text)
    if not (1 <= w <= MAX_SIDE and 1 <= h <= MAX_SIDE):
        raise argparse.ArgumentTypeError(f"size must be between 1x1 and {MAX_SIDE}x{MAX_SIDE}, got {text!r}")
    return w, h


def region(text: str) -> tuple[int, int, int, int]:
    try:
        x, y, w, h = (int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y,W,H like 0,0,640,360, got {text!r}") from None
    if x < 0 or y < 0 or w < 1 or h < 1:
        raise argparse.ArgumentTypeError(f"expected X, Y from 0 and W, H from 1, got {text!r}")
    return x, y, w, h


def positive(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number of at least 1, got {text!r}")
    return value


def samples(text: str) -> int:
    """--aa N: a whole number in the range of [quality] aa."""
    from ..model.sections import RENDER_SETTINGS

    aa = next(p for p in RENDER_SETTINGS if p.key == "aa")
    try:
        value = int(text)
    except ValueError:
        value = 0
    if not aa.min <= value <= aa.max:
        raise argparse.ArgumentTypeError(f"expected a whole number from {aa.min:g} to {aa.max:g}, got {text!r}")
    return value


def parsed(parser, argv: list[str], farmed: str | None = None):
    """argv parsed, with the flags every command that opens scenes shares: --allow-embedded-code (taken
    into account here), and the farm's --workers and --scheduler for `farmed` ("the frames") where given."""
    from ..formulas import embed as formula_embed

    if farmed:
        farm_arguments(parser, farmed)
    parser.add_argument("--allow-embedded-code", action="store_true",
                        help="compile the GLSL of formulas a PNG, EXR or TIFF carries and this machine lacks (code from "
                        "a picture runs on your GPU: only for pictures you trust)")
    args = parser.parse_args(argv)
    formula_embed.allow(args.allow_embedded_code)
    return args


def farm_arguments(parser, what: str) -> None:
    parser.add_argument("--workers", type=positive, default=1, metavar="N",
                        help=f"render {what} on a local Dask cluster of N worker processes (default 1: here, "
                        "in this process); needs the [farm] extra")
    parser.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                        help=f"render {what} on the Dask cluster at this address (its workers started with "
                        "`dask worker tcp://HOST:PORT --nthreads 1`)")


def renderer(args, stack):
    """What draws render's bands, and what to say of it: this process's renderer, or the farm's workers
    (their client closed with `stack`)."""
    if not farmed(args):
        import fractalview

        return fractalview.default_renderer(), ""
    from ..farm.cluster import client, worker_count
    from ..farm.poster import FarmRenderer

    farm = stack.enter_context(client(args.workers, args.scheduler, tell=say))
    return FarmRenderer(farm), f", tiles on {worker_count(farm)} workers"


def farmed(args) -> bool:
    return args.scheduler is not None or args.workers > 1


def say(line: str) -> None:
    """A line for the user on stderr, above the progress bar where one is shown (tqdm.write moves it)."""
    if "tqdm" in sys.modules:
        sys.modules["tqdm"].tqdm.write(line, file=sys.stderr)
    else:
        print(line, file=sys.stderr)


class ProgressBar:
    """A tqdm bar over tiles (or frames) that appears only when a render takes more than a moment; tqdm
    itself is imported only then (20 ms of a quick render's start-up otherwise)."""

    DELAY_S = 0.5

    def __init__(self, label: str, unit: str = "tile"):
        self.label, self.unit, self.bar = label, unit, None

    def __enter__(self):
        self.start = time.monotonic()
        return self

    def __call__(self, done: int, total: int) -> None:
        if self.bar is None:

            if done >= total or time.monotonic() - self.start < self.DELAY_S:
                return
            from tqdm import tqdm

            self.bar = tqdm(total=total, initial=done, desc=self.label, unit=self.unit, leave=False)
        self.bar.update(done - self.bar.n)

    def __exit__(self, *exc) -> None:
        if self.bar is not None:
            self.bar.close()

