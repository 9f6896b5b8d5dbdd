"""`fractalview bench animation`: the frames per second of `fractalview animate` into an H.264 video, for each
shipped animated scene (scenes/anim_*.toml) and each quality preset. Writes docs/animation.md and .csv.

Each frame is timed with perf_counter around the whole of it, as animate does it: the scene at its time, the
render, the read-back, the conversion to yuv420p and the encoding. The first frame of a run also compiles
its program (when the preset changes the shader), so it is given apart; fps is over all the frames.
Then motion_blur.py adds what motion blur costs, in a section of its own."""

from __future__ import annotations

import dataclasses
import os
import statistics
import tempfile
import time
from pathlib import Path

from ..library.paths import scenes_dir
from ..model.presets import presets
from ..model.scene import SceneError
from ..model.scene_io import load_scene
from ..outputs import animate
from . import motion_blur
from .csv_table import write_csv
from .timing import machine_description

FRAMES = 24
ROUNDS = 3


def animated_scenes() -> list[Path]:
    found = sorted(scenes_dir().glob("anim_*.toml"))
    if not found:
        raise SceneError(f"{scenes_dir()}: no animated scenes (anim_*.toml) to measure")
    return found


def measure(width: int, height: int, frames: int = FRAMES, rounds: int = ROUNDS) -> list[dict]:
    """Every scene and preset once per round, the rounds one after another (so a busy moment of the machine
    falls on one run of each, not on all the runs of one); a row's fps is the median of its rounds'."""
    runs: dict[tuple[str, str], list[dict]] = {}
    with tempfile.TemporaryDirectory(prefix="fractalview-bench-animation-") as folder:
        for round_ in range(rounds):
            for path in animated_scenes():
                scene = load_scene(path)
                for preset in presets():
                    run = _one_run(scene, path, preset, Path(folder) / f"{path.stem}-{preset}.mp4", width, height,
                                   frames)
                    runs.setdefault((path.stem, preset), []).append(run)
                    print(f"  round {round_ + 1}/{rounds}  {path.stem:<24} {preset:<8} {run['fps']:7.2f} fps  "
                          f"(render {statistics.median(run['renders']) * 1000:7.1f} ms of "
                          f"{statistics.median(run['seconds']) * 1000:7.1f} ms a frame)")
    rows = []
    for (name, preset), done in runs.items():
        seconds = [t for run in done for t in run["seconds"]]
        renders = [t for run in done for t in run["renders"]]
        fps = [run["fps"] for run in done]
        rows.append({
            "scene": name, "preset": preset, "size": f"{width}x{height}", "frames": len(done[0]["seconds"]),
            "rounds": len(done), "fps": round(statistics.median(fps), 2),
            "fps_min": round(min(fps), 2), "fps_max": round(max(fps), 2),
            "median_frame_ms": round(statistics.median(seconds) * 1000, 1),
            "median_render_ms": round(statistics.median(renders) * 1000, 1),
            "first_frame_ms": round(done[0]["seconds"][0] * 1000, 1),
            "wall_s": round(statistics.median(run["wall"] for run in done), 2),
            "video_kb": round(done[0]["bytes"] / 1024, 1),
        })
    return rows


def _one_run(scene, path: Path, preset: str, output: Path, width: int, height: int, frames: int) -> dict:
    job = animate.plan(scene, output, (width, height), quality=preset, overwrite=True, source=str(path))
    job = dataclasses.replace(job, stop=min(job.stop, frames))
    seconds: list[float] = []
    renders: list[float] = []

    def timed(index: int, took: float, render: float) -> None:
        seconds.append(took)
        renders.append(render)

    start = time.perf_counter()
    animate.run(job, on_frame=timed)
    wall = time.perf_counter() - start
    return {"seconds": seconds, "renders": renders, "fps": len(seconds) / sum(seconds), "wall": wall,
            "bytes": output.stat().st_size}


def write(rows: list[dict], folder: Path, header: str) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    write_csv(rows, folder / "animation.csv")
    lines = [header, "", "| scene | preset | frames | frames per second (rounds: lowest - highest) | median ms per "
             "frame | of which the render | first frame ms | whole run s | video KB |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    lines += [f"| {r['scene']} | {r['preset']} | {r['frames']} | **{r['fps']}** ({r['fps_min']} - {r['fps_max']}) | "
              f"{r['median_frame_ms']} | {r['median_render_ms']} | {r['first_frame_ms']} | {r['wall_s']} | "
              f"{r['video_kb']} |" for r in rows]
    (folder / "animation.md").write_text("\n".join(lines) + "\n")


def run(folder: Path, width: int, height: int, frames: int = FRAMES, rounds: int = ROUNDS) -> int:
    from .. import default_renderer

    load = " ".join(f"{v:.2f}" for v in os.getloadavg())
    print(f"animation benchmark at {width}x{height}, {frames} frames per scene and preset, {rounds} rounds")
    rows = measure(width, height, frames, rounds)
    load_after = " ".join(f"{v:.2f}" for v in os.getloadavg())
    header = (f"# What an animation costs\n\n"
              f"`fractalview animate SCENE -o OUT.mp4 --size {width}x{height} --quality PRESET` for the first "
              f"{frames} frames of each animated scene in scenes/, for each quality preset, into an H.264 video "
              f"(libx264, crf {animate.X264_OPTIONS['crf']}, preset {animate.X264_OPTIONS['preset']}, yuv420p), "
              f"in one process, frames one after another as animate runs them.\n\n"
              f"Each frame is timed with perf_counter around the whole frame: the scene at its time (scene_at and "
              f"the preset), the tiled render and read-back, the conversion to yuv420p and the encoding. A run's "
              f"frames per second = its frames / the sum of their times. Every scene and preset runs {rounds} "
              f"times, in rounds (all of them, then all again), and the table gives the median of the rounds, "
              f"with the lowest and highest: on a shared machine the spread is the noise. 'Of which the render' "
              f"is the median over all frames of fractalview.render alone; the rest of a frame is the scene at "
              f"its time, the conversion and the encoding. The first frame of the first round also compiles the "
              f"shader program where the preset changes it (given apart: 'first frame'). 'Whole run' is one run "
              f"of {frames} frames with opening and closing the video (its index moved to the front).\n\n"
              f"Machine: {machine_description(default_renderer())}; load average {load} at the start, "
              f"{load_after} at the end.\n\n"
              f"Rerun: `fractalview bench animation` (`--size WxH`, `--runs N` rounds).")
    write(rows, folder, header)
    print(f"wrote {folder / 'animation.md'} and {folder / 'animation.csv'}")
    motion_blur.run(folder, width, height, min(frames, motion_blur.FRAMES))  # a section of animation.md, its own runs
    return 0
