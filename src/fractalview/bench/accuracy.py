"""`fractalview bench accuracy`: what accuracy costs in time, and what it buys that a person sees.

For each fractal's scene, every combination of the knobs that matter (bench/knob_grid.py) is rendered,
timed and compared with a converged reference render of the same view: NVIDIA FLIP (the perceptual error)
and the colour error along the reference's edges (aliasing) beside the colour MAE. The Pareto fronts of
time and FLIP, per scene and across scenes, are what the quality presets are chosen from. Writes
docs/accuracy.csv, docs/accuracy.md and plots in docs/accuracy/.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from ..library import catalog
from ..library.paths import scenes_dir
from ..model.presets import presets, with_preset
from ..model.scene import Scene, scene_from_dict
from ..model.scene_io import load_scene
from ..rendering.renderer import Renderer
from . import knob_grid
from .accuracy_plot import plot_across_scenes, plot_scene
from .accuracy_report import report
from .csv_table import write_csv
from .edges import edge_mask
from .fronts import across_scenes
from .interleaved_timing import interleaved_seconds, load_average
from .metrics import image_error, seen_error
from .timing import machine_description

# The one-knob-at-a-time sweep around the defaults (--full): the evidence for which knobs the grid leaves out.
SWEEPS: dict[str, list[Any]] = {
    "epsilon": [0.25, 0.5, 1.0, 2.0, 4.0],
    "max_steps": [32, 64, 128, 256, 512],
    "iterations": [4, 6, 8, 10, 1024],
    "step_factor": [0.5, 0.75, 1.0],
    "relaxation": [1.0, 1.2, 1.4, 1.6],
    "normals": ["tetra", "central"],
    "normal_epsilon": [0.25, 0.5, 1.0, 2.0],
    "shadow_steps": [16, 32, 64, 128],
    "shadow_epsilon": [0.5, 1.0, 2.0],
    "bounding": ["sphere", "none"],
    "aa": [1, 2, 4, 8],
}
MARCHING = {
    "plain": {"bounding": "none", "relaxation": 1.0},
    "+bound": {"bounding": "sphere", "relaxation": 1.0},
    "+bound+relaxed": {"bounding": "sphere", "relaxation": 1.2},
}
# The converged reference, as the cone benchmark also uses it: far tighter than the default knobs, and 16
# samples per pixel.
REFERENCE = {"epsilon": 0.1, "max_steps": 2048, "step_factor": 0.5, "relaxation": 1.0, "normals": "central",
             "normal_epsilon": 0.25, "shadow_steps": 512, "shadow_epsilon": 0.25, "bounding": "sphere", "aa": 16}
# This benchmark's, tighter still, since its grid goes down to epsilon 0.0625 and measures aliasing.
# Epsilon: at 0.1 the reference was as far from a tighter one as the fine variants were from it (FLIP of
# 0.1 against 0.025 at 320x180: tree 0.021, kifs 0.043, Mandelbulb 0.070; 0.025 against 0.0125: 0.006,
# 0.015, 0.025; the Mandelbulb keeps showing finer detail, so its errors hold a floor of the reference's
# own). Samples: the area average, for errors that include aliasing: against 16, an 8-sample render's FLIP
# would be mostly the reference's own noise (16 against 64 samples: FLIP 0.005 on the tree, 0.012 on
# kifs; 8 against 64: 0.008, 0.018). Its first samples are every variant's (one jitter sequence): a bias
# to the variants that 64 keeps small.
CONVERGED = {**REFERENCE, "epsilon": 0.0125, "aa": 64}


def with_quality(scene: Scene, **values: Any) -> Scene:
    data = scene.to_dict()
    data["quality"].update(values)
    return scene_from_dict(data, "<bench>")


def with_effect_value(scene: Scene, effect: str, key: str, value: Any) -> Scene:
    data = scene.to_dict()
    data["effects"][effect][key] = value
    return scene_from_dict(data, "<bench>")


def sweep(scene: Scene) -> list[tuple[str, Scene]]:
    """(label, scene) for every value of the one-at-a-time sweep: quality knobs, then each effect's
    integer knobs (AO samples)."""
    out = []
    for knob, values in SWEEPS.items():
        out += [(f"{knob} = {v}", with_quality(scene, **{knob: v})) for v in values]
    for effect in scene.effects:
        for param in catalog.effects()[effect].params:
            if param.type == "int" and param.max is not None:
                values = sorted({v for v in (1, 2, param.default, 2 * param.default) if param.min <= v <= param.max})
                out += [(f"{effect}.{param.key} = {v}", with_effect_value(scene, effect, param.key, v)) for v in values]
    return out


def variants(scene: Scene, full: bool) -> list[tuple[str, str, Scene]]:
    """(kind, label, scene): the grid, the presets, the marching improvements, and with full the sweep."""
    out = [("grid", knob_grid.label(q), with_quality(scene, **q)) for q in knob_grid.grid(full)]
    out += [("preset", name, with_preset(scene, name)) for name in presets()]
    out += [("marching", name, with_quality(scene, **values)) for name, values in MARCHING.items()]
    return out + ([("sweep", name, v) for name, v in sweep(scene)] if full else [])


QUALITY_COLUMNS = ("epsilon", "aa", "aa_max", "aa_threshold", "normals", "normal_epsilon", "shadow_steps",
                   "shadow_epsilon", "max_steps", "cone")


def measure(renderer: Renderer, fractal: str, width: int, height: int, runs: int, full: bool) -> list[dict]:
    """One row per variant of the fractal's scene. Each is rendered once with its AOVs for the errors
    (also its warm-up), then all are timed in turns (interleaved_timing)."""
    scene = load_scene(scenes_dir() / f"{fractal}.toml")
    reference = renderer.render(with_quality(scene, **CONVERGED), width, height)
    edges = edge_mask(reference.depth)
    tried = variants(scene, full)
    rows = []
    for kind, label, variant in tried:
        frame = renderer.render(variant, width, height)
        errors = {**seen_error(frame.color, reference.color, edges), **image_error(frame, reference)}
        rows.append({
            "fractal": fractal, "kind": kind, "label": label, **{k: variant.quality[k] for k in QUALITY_COLUMNS},
            **{k: round(v, 6) for k, v in errors.items()}, "edge_share": round(float(edges.mean()), 4),
            "samples_per_pixel": round(float(frame.samples.mean()), 2),
            "de_evals_per_pixel": round(float(frame.de_evals.mean()), 2),
            "march_steps_per_pixel": round(float(frame.steps.mean()), 2),
            "iterations_per_pixel": round(float(frame.iterations.mean()), 1),
        })
    print(f"  {fractal}: {len(tried)} variants rendered, timing them in {runs} rounds (load {load_average()})")
    seconds = interleaved_seconds(renderer, [v for _, _, v in tried], width, height, runs)
    for row, s in zip(rows, seconds):
        row["ms"] = round(s * 1000, 2)
    for row in rows:
        if row["kind"] != "grid" or row["label"] == knob_grid.plain_label():
            print(f"  {fractal:<16} {row['kind']:<8} {row['label']:<52} {row['ms']:8.1f} ms  "
                  f"FLIP {row['flip_mean']:.4f}  edge {row['edge_mae']:.4f}  MAE {row['colour_mae']:.4f}")
    return rows


def run(fractals: list[str] | None, width: int, height: int, runs: int, full: bool, folder: Path) -> int:
    renderer = Renderer()
    fractals = fractals or list(catalog.fractals())
    load_before, started = load_average(), time.perf_counter()
    print(f"accuracy benchmark at {width}x{height}, {len(knob_grid.grid(full))} combinations a scene, median of "
          f"{runs} rounds{' (full)' if full else ''}; load average {load_before}")
    rows = []
    for fractal in fractals:
        rows += measure(renderer, fractal, width, height, runs, full)
    load_after = load_average()
    (folder / "accuracy").mkdir(parents=True, exist_ok=True)
    write_csv(rows, folder / "accuracy.csv")
    summary = across_scenes(rows, knob_grid.plain_label())
    for fractal in fractals:
        plot_scene(rows, fractal, folder / "accuracy" / f"{fractal}.png")
    plot_across_scenes(summary, folder / "accuracy" / "across_scenes.png")
    context = {"width": width, "height": height, "runs": runs, "full": full, "points": len(knob_grid.grid(full)),
               "machine": machine_description(renderer), "load": (load_before, load_after),
               "reference": CONVERGED, "minutes": (time.perf_counter() - started) / 60}
    (folder / "accuracy.md").write_text(report(rows, summary, context))
    print(f"wrote {folder / 'accuracy.md'}, {folder / 'accuracy.csv'} and plots in {folder / 'accuracy'}/")
    return 0
