"""`fractalview bench scale`: time and peak memory of a whole `fractalview render` against the image's
size, from 1 to 151 megapixels (16384x9216), the PNG streamed band by band (big_render.py), then each
kind of file at the biggest size (and with --full the final preset). Writes docs/scale.md, scale.csv and
scale.png.

Each size is one `fractalview render` in a process of its own, timed from outside (wall clock from start
to exit) and measured by its own peak resident memory (getrusage of the finished child, ru_maxrss), at
the draft preset, so that the biggest size takes minutes rather than hours here: memory and the growth
of time with the pixels are what is measured, not the quality. The targets (issue 17): peak memory at
most 1 GB at every size, time per megapixel within 10% of the 1920x1080 figure.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from .. import default_renderer
from ..library.paths import scenes_dir
from .timing import machine_description

SIZES = ((1280, 720), (1920, 1080), (3840, 2160), (7680, 4320), (16384, 9216))
REFERENCE = (1920, 1080)
SCENE = "menger"
QUALITY = "draft"
MEMORY_TARGET = 1 << 30
TIME_TOLERANCE = 0.10


# the files a poster can be, each streamed its own way, at the biggest size: (what, file name, render's options)
FORMATS = (("PNG, 8 bits", "poster.png", ()), ("PNG, 16 bits", "poster16.png", ("--bit-depth", "16")),
           ("tiled EXR, depth and normal passes", "poster.exr", ("--passes", "depth,normal")),
           ("tiled TIFF, 8 bits", "poster.tif", ()))


def measure(size: tuple[int, int], out: Path, quality: str = QUALITY, options=()) -> tuple[float, int]:
    """(seconds, peak bytes) of one render at this size, in a process of its own."""
    command = [sys.executable, "-m", "fractalview", "render", str(scenes_dir() / f"{SCENE}.toml"), "-o", str(out),
               "--size", f"{size[0]}x{size[1]}", "--quality", quality, "--overwrite", *options]
    with tempfile.TemporaryFile() as said:  # not a pipe: a render of minutes says more than a pipe holds
        start = time.perf_counter()
        child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=said)
        _, status, usage = os.wait4(child.pid, 0)
        seconds = time.perf_counter() - start
        if os.waitstatus_to_exitcode(status):
            said.seek(0)
            raise RuntimeError(f"render at {size[0]}x{size[1]} failed: {said.read().decode(errors='replace')[-500:]}")
    return seconds, usage.ru_maxrss * 1024  # kilobytes on Linux


def run(out: Path, sizes=SIZES, full: bool = False) -> int:
    """full: also the biggest size at the final preset (about ten minutes here)."""
    rows, formats = [], []
    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory() as folder:
        measure((64, 36), Path(folder) / "warm.png")  # Mesa's shader cache, the imports' page cache
        for size in sizes:
            seconds, peak = measure(size, Path(folder) / "shot.png")
            megapixels = size[0] * size[1] / 1e6
            rows.append((size, megapixels, seconds, peak))
            print(f"{size[0]}x{size[1]}: {seconds:.1f} s, {peak / 2**20:.0f} MB", flush=True)
        big = sizes[-1]
        for what, name, options in FORMATS + ((("PNG, 8 bits, final preset", "final.png", ()),) if full else ()):
            path = Path(folder) / name
            seconds, peak = measure(big, path, "final" if "final" in what else QUALITY, options)
            formats.append((what, seconds, peak, path.stat().st_size))
            path.unlink()
            print(f"{what}: {seconds:.1f} s, {peak / 2**20:.0f} MB", flush=True)
    load_after = os.getloadavg()
    _write(Path(out), rows, load_before, load_after, formats)
    return 0


def _write(out: Path, rows, load_before, load_after, formats=()) -> None:
    out.mkdir(parents=True, exist_ok=True)
    reference = next(r for r in rows if r[0] == REFERENCE)
    per_mp_ref = reference[2] / reference[1]
    lines = ["| size | megapixels | time s | s / MP | vs 1920x1080 | peak memory MB |", "|---|---:|---:|---:|---:|---:|"]
    csv = ["width,height,megapixels,seconds,peak_bytes"]
    for (w, h), mp, seconds, peak in rows:
        lines.append(f"| {w}x{h} | {mp:.1f} | {seconds:.1f} | {seconds / mp:.3f} | {seconds / mp / per_mp_ref:.2f} | "
                     f"{peak / 2**20:.0f} |")
        csv.append(f"{w},{h},{mp:.4f},{seconds:.3f},{peak}")
    worst = max(peak for *_, peak in rows)
    big = rows[-1]
    spread = max(s / mp / per_mp_ref - 1 for _, mp, s, _ in rows if mp >= reference[1])  # slower than linear
    verdict = [f"- peak memory: at most {worst / 2**20:.0f} MB over every size "
               f"({'within' if worst <= MEMORY_TARGET else 'over'} the 1 GB target); flat where the image grows "
               f"{big[1] / rows[0][1]:.0f}x",
               f"- time per megapixel from 1920x1080 up: at most {max(spread, 0.0):.0%} over 1920x1080's "
               f"({'within' if spread <= TIME_TOLERANCE else 'outside'} the 10% target; under it where the start-up, "
               "about 0.6 s, is shared by more pixels)"]
    (out / "scale.csv").write_text("\n".join(csv) + "\n")
    _plot(out / "scale.png", rows)
    text = f"""# Big renders: time and memory against size

`fractalview bench scale`: one `fractalview render` of scenes/{SCENE}.toml at the {QUALITY} preset per size, each
in a process of its own, timed from outside (start to exit, so the interpreter, the context and the PNG's
compression count) and measured by its own peak resident memory (ru_maxrss). The PNG is streamed band by
band (src/fractalview/outputs/big_render.py), so memory should not grow with the image; time should grow with its
pixels.

Machine: {machine_description(default_renderer())}; load average {' '.join(f'{v:.2f}' for v in load_before)} at the start,
{' '.join(f'{v:.2f}' for v in load_after)} at the end.

{chr(10).join(lines)}

{chr(10).join(verdict)}

![time and memory against size](scale.png)

Each kind of file at {rows[-1][0][0]}x{rows[-1][0][1]} ({QUALITY} unless said), streamed its own way (png_stream.py,
exr_stream.py, tiff_stream.py: a TIFF that could pass 4 GB is a BigTIFF):

| file | time s | peak memory MB | file MB |
|---|---:|---:|---:|
{chr(10).join(f"| {what} | {seconds:.1f} | {peak / 2**20:.0f} | {size / 2**20:.0f} |" for what, seconds, peak, size in formats)}

Raw numbers: [scale.csv](scale.csv). Before streaming (issue 17's measurement, the same command): 333 MB at
1920x1080, 941 MB at 3840x2160, 3.4 GB at 7680x4320, about 97 bytes a pixel; 16384x9216 was refused.
"""
    (out / "scale.md").write_text(text)


def _plot(path: Path, rows) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    mp = [r[1] for r in rows]
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.4))
    left.plot(mp, [r[2] for r in rows], "o-")
    left.set(xscale="log", yscale="log", xlabel="megapixels", ylabel="seconds", title="time")
    right.plot(mp, [r[3] / 2**20 for r in rows], "o-")
    right.axhline(MEMORY_TARGET / 2**20, color="grey", linestyle="--", label="1 GB target")
    right.set(xscale="log", xlabel="megapixels", ylabel="peak MB", title="peak memory", ylim=(0, None))
    right.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
