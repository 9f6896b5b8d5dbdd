"""`fractalview bench objects`: what a scene of objects costs. Each shipped scene of objects is timed per
frame; then each of its top-level objects, in two ways: the frame with that object hidden (what the
object adds to this view, its shadows and occlusion included), and the cost of one evaluation of its DE
alone: shaders/core/de_cost.glsl evaluates it, and nothing else, 16 times a pixel at points spread
through its bounding sphere. Writes docs/objects.md.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..library.paths import scenes_dir
from ..model import object_edits
from ..model.scene import scene_from_dict
from ..model.scene_io import load_scene
from ..rendering.renderer import Renderer
from .timing import frame_seconds, machine_description

COST_FRAME = (256, 256)
DE_EVALUATIONS = 16  # per pixel: DE_COST_EVALUATIONS in shaders/core/de_cost.glsl


def run(folder: Path, width: int, height: int, runs: int) -> int:
    renderer = Renderer()
    lines = ["# What a scene of objects costs", "",
             f"Each shipped scene of objects at {width}x{height} as saved: median of {runs} frames after two "
             "warm-up frames, perf_counter around the draws plus ctx.finish(). For each top-level object: the "
             "frame with it hidden (so the difference is what it adds to this view, its share of shadows and "
             "occlusion included), and one evaluation of its DE alone: a frame of shaders/core/de_cost.glsl, "
             f"{DE_EVALUATIONS} evaluations a pixel at points through its bounding sphere, over "
             f"{COST_FRAME[0]}x{COST_FRAME[1]} pixels. Machine: {machine_description(renderer)}; load average "
             f"{' '.join(f'{v:.2f}' for v in os.getloadavg())} at the start.", ""]
    sphere = scene_from_dict({"objects": [{"shape": "sphere"}]}, "<bench>")
    lines += [f"For scale: a sphere's DE takes {de_nanoseconds(renderer, sphere, runs):.2f} ns per evaluation.", ""]
    for path in sorted(scenes_dir().glob("*.toml")):
        scene = load_scene(path)
        if not scene.objects:
            continue
        whole = frame_seconds(renderer, scene, width, height, runs)
        lines += [f"## {path.stem}: {whole * 1000:.0f} ms per frame", "",
                  "| object | made of | frame without it, ms | it adds, ms | ns per DE evaluation |",
                  "|---|---|---:|---:|---:|"]
        for i, obj in enumerate(scene.objects):
            rest = object_edits.set_hidden(scene, f"objects[{i}]", True)
            without = frame_seconds(renderer, rest, width, height, runs)
            alone = _alone(scene, i)
            ns = de_nanoseconds(renderer, alone, runs)
            lines.append(f"| objects[{i}] | {_made_of(obj)} | {without * 1000:.0f} | {(whole - without) * 1000:+.0f} "
                         f"| {ns:.2f} |")
            print(f"{path.stem}: {lines[-1]}")
        lines.append("")
    lines += ["Rerun: `fractalview bench objects` (`--size`, `--runs`)."]
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "objects.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {folder / 'objects.md'}")
    return 0


def _alone(scene, index: int):
    """The scene with only its object `index`, joined by nothing."""
    data = scene.to_dict()
    only = data["objects"][index]
    for key in ("op", *scene.objects[index].op_params):
        only.pop(key, None)
    only.pop("hidden", None)
    data["objects"] = [only]
    return scene_from_dict(data, "<bench>")


def de_nanoseconds(renderer: Renderer, scene, runs: int) -> float:
    """One evaluation of the scene's DE, from frames of core/de_cost.glsl (DE_EVALUATIONS a pixel)."""
    seconds = frame_seconds(renderer, scene, *COST_FRAME, runs, entry="core/de_cost.glsl")
    return seconds / (COST_FRAME[0] * COST_FRAME[1] * DE_EVALUATIONS) * 1e9


def _made_of(obj) -> str:
    what = obj.name if obj.kind != "group" else f"group of {len(obj.objects)}"
    extras = [m.type for m in obj.domain] + [m.type for m in obj.deform]
    return what + (f" ({', '.join(extras)})" if extras else "") + (f", {obj.op}" if obj.op != "union" else "")
