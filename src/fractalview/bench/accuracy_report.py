"""docs/accuracy.md from the accuracy benchmark's rows: the presets, the fronts, and how to read them."""

from __future__ import annotations

from ..model.presets import presets
from .fronts import scene_front
from .knob_grid import plain_label
from .perceptual import FLIP_PERCENTILE

P = f"flip_p{FLIP_PERCENTILE}"

# What the committed run shows, in its numbers: rewrite it with the numbers of a rerun.
READING = """## Reading the fronts

- **Two knobs make the front.** Across scenes, up to 1.34 times the plain point's time the front is
  epsilon's: from 4 down to 0.0625 it takes FLIP from 0.200 to 0.057, with cheap shadows (16 steps at 2
  footprints) at the fast end and central normals at 0.25 footprints at the fine end. Beyond that it is
  the samples, at epsilon 0.0625: 2, 4 and 8 take FLIP to 0.053, 0.047 and 0.045 and the edge error from
  0.098 to 0.081, 0.056 and 0.046, for 2.5, 4.9 and 10.2 times the time.
- **Anti-aliasing pays only once epsilon is fine.** At epsilon 1, 8 samples leave FLIP where it was
  (0.122, then 0.123) and the edge error nearly so (0.215, then 0.205): the error left is epsilon's
  fattened silhouettes and thin parts, which more samples only average. That is why the one-knob sweep
  showed aa flat. At 0.0625, 8 samples cut FLIP by a fifth and the edge error by half.
- **Adaptive sampling costs what fixed sampling costs, here.** 4-8 < 0.01 draws 4.6 to 5.8 samples a pixel
  and matches 8 fixed samples to the fourth decimal, in the same time (10.9 against 10.2 times the plain
  point, within the noise). The 4x4 blocks that hold a noisy pixel are the silhouettes and thin parts,
  where the rays graze and the marching's cost is, and llvmpipe pays for a block at its slowest pixel (a
  kifs tile with 31% of it masked in: 52.7 ms against 55.9 for all of it). Where flat sky and surface
  hold more of the cost (larger images, a GPU's warps) it should save time; measured here it does not.
  What it keeps is a stated error: every pixel's mean to a standard error of 0.01, or 8 samples.
- **FLIP and the edge error can disagree.** On the tree at epsilon 0.125, 8 samples score worse in FLIP
  than 1 (0.028 against 0.021) and better on the edges (0.059 against 0.113): a coarse epsilon fattens
  the twigs; one sample draws them as thin broken lines, 8 as soft bands too dark, and FLIP at 67 pixels
  per degree weighs the darkening above the steps. At 0.0625 the two agree (1 sample against final's
  4-8: FLIP 0.019 and 0.016, edge 0.105 and 0.038).
- **Preview** stays the scenes' values. The front beside it has cheaper shadows: at epsilon 1, 16 shadow
  steps at 2 footprints cost 5% less for 2% more FLIP, within the noise of a shared machine.
- **The reference's floor.** The Mandelbulb keeps showing finer detail as epsilon falls (its reference at
  epsilon 0.025 against 0.0125, 16 samples each: FLIP 0.025; kifs 0.015, the tree 0.006), so its errors
  hold some of the reference's own.
- **Noise.** The same combination timed as a preset and as a grid point, in the same rounds, differs by
  up to 1.6 times (hopf's final: 498 and 308 ms) under this load: read single times with that in mind,
  and the geometric means across scenes as the steadier number.
"""


def report(rows: list[dict], summary: list[dict], context: dict) -> str:
    fractals = list(dict.fromkeys(r["fractal"] for r in rows))
    parts = [_header(context), _presets(rows, fractals), _across(summary), READING, _marching(rows, fractals)]
    parts += [_scene(rows, fractal) for fractal in fractals]
    if context["full"]:
        parts += [_sweep(rows, fractal) for fractal in fractals]
    return "\n".join(parts)


def _header(c: dict) -> str:
    ref = c["reference"]
    return (
        "# What accuracy costs in time, and what a person sees of it\n\n"
        f"Each fractal's scene (as saved in scenes/, effects included) at {c['width']}x{c['height']}, under every "
        f"combination of the knobs that matter ({c['points']} a scene: src/fractalview/bench/knob_grid.py says "
        "which and why), under each quality preset, and plain against bounded and relaxed marching.\n\n"
        f"Time: Renderer.render (colour only, as `fractalview render` draws it), perf_counter around it, median of "
        f"{c['runs']} rounds, each round rendering every variant of the scene once in turn, after one render of "
        "each (its error frame and warm-up); adaptive anti-aliasing's read-backs count, fixed sampling's too. "
        "The machine is shared: compare variants of one scene, measured in the same rounds.\n\n"
        f"Error, against a converged reference of the same view (epsilon {ref['epsilon']:g}, {ref['max_steps']} "
        f"steps, step factor {ref['step_factor']:g}, central normals at {ref['normal_epsilon']:g} footprints, "
        f"{ref['shadow_steps']} shadow steps at {ref['shadow_epsilon']:g}, {ref['aa']} samples per pixel):\n\n"
        "- **FLIP**: NVIDIA's LDR-FLIP (flip-evaluator, 67 pixels per degree), the error a person sees flipping "
        f"between the two, per pixel in [0, 1]: its mean, and its {FLIP_PERCENTILE}th percentile (p{FLIP_PERCENTILE}).\n"
        "- **edge**: the mean absolute sRGB error on the reference's edges only: pixels where the reference's "
        "centre rays disagree with a 4-neighbour's on hit or miss or jump over 10% in depth "
        "(bench/edges.py). Aliasing lives there; a mean over the whole picture hides it.\n"
        "- **MAE**: the mean absolute sRGB difference over every pixel, as before.\n\n"
        "The fronts are the points no other point of the grid beats in both time and FLIP (mean). Across "
        f"scenes a combination's time is relative to the scene's plain point ({plain_label()}), the geometric "
        "mean over the scenes.\n\n"
        f"Machine: {c['machine']}; load average {c['load'][0]} at the start, {c['load'][1]} at the end.\n\n"
        f"Rerun: `fractalview bench accuracy{' --full' if c['full'] else ''}` (this run: {c['minutes']:.0f} minutes, "
        "its renders sharing the 2 cores with that load), or `--full` for a wider grid and the one-knob sweep "
        "(about 4 times as long). Raw numbers, every variant: [accuracy.csv](accuracy.csv). Presets: "
        "src/fractalview/quality_presets.toml.\n"
    )


def _presets(rows: list[dict], fractals: list[str]) -> str:
    names = list(presets())
    lines = ["## Presets", "",
             "Time per frame (ms), FLIP (mean) and edge error of each quality preset "
             "(src/fractalview/quality_presets.toml), each fractal's scene; samples/px: the final preset's mean "
             "samples per pixel (adaptive).", "",
             "| fractal | " + " | ".join(f"{n} ms | {n} FLIP | {n} edge" for n in names) + " | final samples/px |",
             "|---|" + "---:|---:|---:|" * len(names) + "---:|"]
    for fractal in fractals:
        m = {r["label"]: r for r in rows if r["fractal"] == fractal and r["kind"] == "preset"}
        lines.append(f"| {fractal} | " + " | ".join(f"{m[n]['ms']} | {m[n]['flip_mean']:.4f} | {m[n]['edge_mae']:.4f}"
                                                    for n in names) + f" | {m['final']['samples_per_pixel']} |")
    return "\n".join(lines) + "\n"


def _across(summary: list[dict]) -> str:
    lines = ["## Across scenes", "", "![across scenes](accuracy/across_scenes.png)", "",
             "The front of one setting for every scene: relative time (geometric mean over the scenes), FLIP "
             "mean over the scenes, the worst scene's FLIP, the edge error's mean; then the presets.",
             "", "| combination | relative time | FLIP mean | worst FLIP (scene) | edge mean |", "|---|---:|---:|---:|---:|"]
    front = sorted((s for s in summary if s["front"]), key=lambda s: s["relative_time"])
    for s in front + [s for s in summary if s["kind"] == "preset"]:
        name = f"preset {s['label']}" if s["kind"] == "preset" else s["label"]
        lines.append(f"| {name} | {s['relative_time']:.2f} | {s['flip_mean']:.4f} | {s['flip_worst']:.4f} "
                     f"({s['worst_scene']}) | {s['edge_mae']:.4f} |")
    return "\n".join(lines) + "\n"


def _marching(rows: list[dict], fractals: list[str]) -> str:
    lines = ["## Marching improvements", "",
             "DE evaluations per pixel (all stages) and FLIP, plain sphere tracing against the bounding sphere "
             "and then over-relaxation (omega 1.2), each fractal's scene:", "",
             "| fractal | plain: evals/px | +bound | +bound+relaxed | plain: FLIP | +bound | +bound+relaxed |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    for fractal in fractals:
        m = [r for r in rows if r["fractal"] == fractal and r["kind"] == "marching"]
        lines.append(f"| {fractal} | " + " | ".join(str(r["de_evals_per_pixel"]) for r in m) + " | "
                     + " | ".join(f"{r['flip_mean']:.4f}" for r in m) + " |")
    return "\n".join(lines) + "\n"


def _scene(rows: list[dict], fractal: str) -> str:
    grid = [r for r in rows if r["fractal"] == fractal and r["kind"] == "grid"]
    plain = next(r for r in grid if r["label"] == plain_label())
    lines = [f"## {fractal}", "", f"![{fractal}](accuracy/{fractal}.png)", "",
             f"{len(grid)} combinations; its front below, and the plain point. Edge pixels: "
             f"{grid[0]['edge_share']:.1%} of the picture.", "",
             f"| combination | ms | FLIP | p{FLIP_PERCENTILE} | edge | MAE | samples/px | DE evals/px |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    front = scene_front(grid)
    for r in front + ([] if plain in front else [plain]):
        name = r["label"] + (" (plain)" if r is plain else "")
        lines.append(f"| {name} | {r['ms']} | {r['flip_mean']:.4f} | {r[P]:.3f} | {r['edge_mae']:.4f} | "
                     f"{r['colour_mae']:.4f} | {r['samples_per_pixel']} | {r['de_evals_per_pixel']} |")
    return "\n".join(lines) + "\n"


def _sweep(rows: list[dict], fractal: str) -> str:
    lines = [f"## {fractal}: one knob at a time", "", "Each knob moved alone, the rest at the scene's values.", "",
             "| knob = value | ms | FLIP | edge | MAE | depth rel. error | DE evals/px | steps/px |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in (r for r in rows if r["fractal"] == fractal and r["kind"] == "sweep"):
        lines.append(f"| {r['label']} | {r['ms']} | {r['flip_mean']:.4f} | {r['edge_mae']:.4f} | {r['colour_mae']:.4f} | "
                     f"{r['depth_rel_error']:.2e} | {r['de_evals_per_pixel']} | {r['march_steps_per_pixel']} |")
    return "\n".join(lines) + "\n"
