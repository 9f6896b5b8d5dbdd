"""What motion blur costs: one animated scene at aa 4, without blur and with shutter 0.5, frames timed as
`fractalview animate` runs them into a video. The claim to check: the blur spreads the samples the
antialiasing draws anyway over the shutter, so it costs one scene_at per sample and nothing else.

The two variants alternate, run after run, after a warm-up run of each (the compile, llvmpipe's JIT), so
a busy moment of a shared machine falls on both. A section of docs/animation.md (animation.py writes the
rest); run() measures and rewrites this section alone."""

from __future__ import annotations

import dataclasses
import os
import statistics
import tempfile
import time
from pathlib import Path

from ..library.paths import scenes_dir
from ..model.scene_io import load_scene
from ..outputs import animate
from .csv_table import write_csv

SCENE = "anim_menger_orbit"
AA = 4
SHUTTER = 0.5
FRAMES = 8
RUNS = 7
HEADING = "## Motion blur"


def measure(width: int, height: int, frames: int = FRAMES, runs: int = RUNS) -> list[dict]:
    """A row per variant (no blur, shutter SHUTTER): the median ms per frame over all timed frames, with
    the lowest and highest of the runs' medians, and the ratio to no blur."""
    path = scenes_dir() / f"{SCENE}.toml"
    scene = load_scene(path).edited("quality", "aa", AA)
    variants = {0.0: [], SHUTTER: []}
    with tempfile.TemporaryDirectory(prefix="fractalview-bench-blur-") as folder:
        for run in range(runs + 1):  # run 0 is the warm-up
            for shutter, done in variants.items():
                job = animate.plan(scene, Path(folder) / "blur.mp4", (width, height), overwrite=True,
                                   source=str(path), shutter=shutter)
                job = dataclasses.replace(job, stop=min(job.stop, frames))
                timed: list[tuple[float, float]] = []
                animate.run(job, on_frame=lambda index, took, render: timed.append((took, render)))
                if run:
                    done.append(timed)
                    print(f"  run {run}/{runs}  {SCENE} aa {AA} shutter {shutter:g}  "
                          f"{statistics.median(t for t, _ in timed) * 1000:7.1f} ms a frame")
    rows = []
    for shutter, done in variants.items():
        frame_ms = [t * 1000 for timed in done for t, _ in timed]
        render_ms = [r * 1000 for timed in done for _, r in timed]
        per_run = [statistics.median(t for t, _ in timed) * 1000 for timed in done]
        rows.append({"scene": SCENE, "size": f"{width}x{height}", "aa": AA, "shutter": shutter,
                     "frames": frames, "runs": runs, "median_frame_ms": round(statistics.median(frame_ms), 1),
                     "run_min_ms": round(min(per_run), 1), "run_max_ms": round(max(per_run), 1),
                     "median_render_ms": round(statistics.median(render_ms), 1)})
    for row in rows:
        row["ratio"] = round(row["median_frame_ms"] / rows[0]["median_frame_ms"], 3)
    return rows


def section(rows: list[dict], load: str) -> str:
    r = rows[0]
    lines = [HEADING, "",
             f"{r['scene']} at {r['size']}, quality.aa = {r['aa']}, into an H.264 video as above: the first "
             f"{r['frames']} frames without blur and with `--shutter {SHUTTER:g}` (each frame's {r['aa']} samples "
             f"spread over half its 1/fps), {r['runs']} runs of each, alternating, after a warm-up run of each. "
             "'Median ms per frame' is over every timed frame of the variant, with the lowest and highest of "
             "the runs' medians; the render includes the scene_at of each sample. Ratio: to no blur. What "
             "the blur adds is a scene_at for each sample after the first (a fraction of a millisecond), so "
             "the ratio to expect is 1 within the spread of the runs.",
             "", f"Load average {load}.", "",
             "Rerun this part alone: `python -c \"from pathlib import Path; from fractalview.bench import "
             f"motion_blur; motion_blur.run(Path('docs'), {r['size'].replace('x', ', ')}, runs={r['runs']})\"`.", "",
             "| shutter | median ms per frame (runs: lowest - highest) | of which the render | ratio |",
             "|---:|---:|---:|---:|"]
    lines += [f"| {row['shutter']:g} | **{row['median_frame_ms']}** ({row['run_min_ms']} - {row['run_max_ms']}) | "
              f"{row['median_render_ms']} | {row['ratio']} |" for row in rows]
    return "\n".join(lines) + "\n"


def write(rows: list[dict], folder: Path, load: str) -> None:
    """The section in folder/animation.md, replacing one that is there (the rest is animation.py's)."""
    write_csv(rows, folder / "animation_blur.csv")
    report = folder / "animation.md"
    text = report.read_text() if report.exists() else ""
    text = text.split(f"\n{HEADING}\n")[0].rstrip("\n")
    report.write_text((text + "\n\n" if text else "") + section(rows, load))


def run(folder: Path, width: int, height: int, frames: int = FRAMES, runs: int = RUNS) -> list[dict]:
    folder.mkdir(parents=True, exist_ok=True)
    start = " ".join(f"{v:.2f}" for v in os.getloadavg())
    print(f"motion blur at {width}x{height}: {SCENE}, aa {AA}, shutter 0 and {SHUTTER:g}, {runs} runs")
    began = time.perf_counter()
    rows = measure(width, height, frames, runs)
    end = " ".join(f"{v:.2f}" for v in os.getloadavg())
    write(rows, folder, f"{start} at the start, {end} at the end ({time.perf_counter() - began:.0f} s)")
    print(f"  blur / no blur: {rows[1]['ratio']}; wrote the section {HEADING!r} of {folder / 'animation.md'}")
    return rows
