"""`fractalview bench scenes`: the render time of every scene in scenes/ at one size (1280x720 by
default), with the DE evaluations per pixel that explain it. Writes docs/scenes.md.

With --baseline DIR (a shaders/ folder of another version, e.g. `git archive REV shaders | tar -x -C DIR`)
each one-fractal scene is also drawn from DIR's shaders, the two interleaved frame by frame on the same
context, and the table gives the ratio: what a change to the shared core cost the scenes that did not ask
for it.
"""

from __future__ import annotations

import os
import statistics
import time
from pathlib import Path

from ..compose import hybrid_build
from ..compose.shader_build import ShaderError
from ..library.paths import scenes_dir
from ..library.preprocessor import PreprocessError
from ..model.scene_io import load_scene
from ..rendering.renderer import Renderer
from .timing import draw_frame, frame_seconds, machine_description


def run(folder: Path, width: int, height: int, runs: int, baseline: Path | None = None) -> int:
    renderer = Renderer()
    against = Renderer(renderer.ctx, library=str(baseline)) if baseline else None
    lines = ["# Render time of each scene", "",
             f"Each scene in scenes/ as saved (its effects and quality included) at {width}x{height}: median of "
             f"{runs} frames after two warm-up frames, perf_counter around the draws plus ctx.finish(). "
             f"Machine: {machine_description(renderer)}; load average {_load()} at the start.", ""]
    if against:
        lines += [f"Baseline: the shaders in {baseline}, drawn frame for frame alternately with the current "
                  "ones; ratio = current / baseline, both medians of the same run (scenes of objects, and "
                  "scenes the baseline's shaders cannot compose, have none).", "",
                  "| scene | made of | ms per frame | baseline ms | ratio | DE evals / pixel | hit pixels |",
                  "|---|---|---:|---:|---:|---:|---:|"]
    else:
        lines += ["| scene | made of | ms per frame | DE evals / pixel | hit pixels |", "|---|---|---:|---:|---:|"]
    for path in sorted(scenes_dir().glob("*.toml")):
        scene = load_scene(path)
        frame = renderer.render(scene, width, height)
        tail = f"{frame.de_evals.mean():.1f} | {frame.hit.mean():.0%} |"
        if against and not scene.objects and _composes(against, scene):
            now, before = interleaved_seconds(renderer, against, scene, width, height, runs)
            lines.append(f"| {path.stem} | {_made_of(scene)} | {now * 1000:.0f} | {before * 1000:.0f} | "
                         f"{now / before:.3f} | {tail}")
        else:
            seconds = frame_seconds(renderer, scene, width, height, runs)
            baseline_cells = "| | " if against else ""
            lines.append(f"| {path.stem} | {_made_of(scene)} | {seconds * 1000:.0f} | {baseline_cells}{tail}")
        print(lines[-1])
    lines += ["", f"Rerun: `fractalview bench scenes --size {width}x{height}"
              + (" --baseline DIR`." if against else "`.")]
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "scenes.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {folder / 'scenes.md'}")
    return 0


def interleaved_seconds(a: Renderer, b: Renderer, scene, width: int, height: int, runs: int) -> tuple[float, float]:
    """Medians of frames drawn alternately by a and b, after two warm-up frames each: a change of load
    during the run falls on both alike."""
    for _ in range(2):
        draw_frame(a, scene, width, height)
        draw_frame(b, scene, width, height)
    times: tuple[list[float], list[float]] = ([], [])
    for _ in range(runs):
        for renderer, spent in zip((a, b), times):
            start = time.perf_counter()
            draw_frame(renderer, scene, width, height)
            spent.append(time.perf_counter() - start)
    return statistics.median(times[0]), statistics.median(times[1])


def _composes(renderer: Renderer, scene) -> bool:
    """Whether the baseline's shaders can draw this scene at all (an older library lacks newer nodes)."""
    try:
        renderer.program(scene)
    except (ShaderError, PreprocessError):
        return False
    return True


def _made_of(scene) -> str:
    if scene.objects:
        return f"{len(scene.objects)} object{'s' if len(scene.objects) > 1 else ''}"
    return " + ".join(hybrid_build.structure(scene) or (scene.fractal,))


def _load() -> str:
    return " ".join(f"{v:.2f}" for v in os.getloadavg())
