"""`fractalview bench scenes`: the render time of every scene in scenes/ at one size (1280x720 by
default), with the DE evaluations per pixel that explain it. Writes docs/scenes.md."""

from __future__ import annotations

from pathlib import Path

from ..paths import scenes_dir
from ..renderer import Renderer
from ..scene_io import load_scene
from .timing import frame_seconds, machine_description


def run(folder: Path, width: int, height: int, runs: int) -> int:
    renderer = Renderer()
    lines = ["# Render time of each scene", "",
             f"Each scene in scenes/ as saved (its effects and quality included) at {width}x{height}: median of "
             f"{runs} frames after two warm-up frames, perf_counter around the draws plus ctx.finish(). "
             f"Machine: {machine_description(renderer)}.", "",
             "| scene | fractal | ms per frame | DE evals / pixel | hit pixels |", "|---|---|---:|---:|---:|"]
    for path in sorted(scenes_dir().glob("*.toml")):
        scene = load_scene(path)
        seconds = frame_seconds(renderer, scene, width, height, runs)
        frame = renderer.render(scene, width, height)
        name = scene.fractal + (f" + {scene.hybrid['formula']}" if scene.hybrid else "")
        lines.append(f"| {path.stem} | {name} | {seconds * 1000:.0f} | {frame.de_evals.mean():.1f} | {frame.hit.mean():.0%} |")
        print(lines[-1])
    lines += ["", f"Rerun: `fractalview bench scenes --size {width}x{height}`."]
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "scenes.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {folder / 'scenes.md'}")
    return 0
