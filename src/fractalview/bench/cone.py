"""What the cone pre-pass buys: each still scene at 1280x720, as saved and under the draft and final
presets, drawn without it and with it at block sides K = 4 and 8, alternately frame for frame in one run, and each render's error against the converged
reference of the accuracy benchmark (bench/accuracy.REFERENCE, bench/metrics.image_error). Also what the
pre-pass changes: the largest colour difference of a pixel, and the pixels that went from hit to miss or
back. Writes docs/cone.md and docs/cone.csv, and the default Mandelbulb without and with it (docs/cone/).
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import moderngl
import numpy as np

from ..library.paths import scenes_dir
from ..model.presets import with_preset
from ..model.scene import Scene
from ..model.scene_io import load_scene
from ..outputs.image_io import save_png
from ..rendering import cone
from ..rendering.renderer import DEFAULT_TILE, Renderer, _tiles
from .accuracy import REFERENCE, with_quality
from .csv_table import write_csv
from .metrics import image_error
from .timing import draw_frame, machine_description

SIZE = (1280, 720)
BLOCKS = (4, 8)  # the block sides measured; 0 is the render without the pre-pass
RUNS = 5
FIRST = "mandelbulb"  # the default scene, the issue's 130 ms target
QUALITIES = ("as saved", "draft", "final")  # the scene's own [quality] (= preset preview), then two presets


NOTES = """
## Reading it

- **Where it helps.** The pre-pass takes over the approach: the steps a ray spends from the bound (or the
  camera) to near the surface, in one cone per block instead of one ray per pixel. Scenes whose rays cross
  much empty space before a hit, or graze a ground plane, gain most (bent_tree, tree, csg_on_ground);
  scenes whose pixels spend their time on the surface, in shadow rays, AO taps and normals, gain least.
- **Why not more on the default Mandelbulb.** Its 27% of hit pixels cost about 13 march steps each, and
  11.7 shadow steps, 5 AO taps and 4 normal taps; the pre-pass cuts the march steps to 8.7 (K = 4) or 10.0
  (K = 8): the cone stops where the DE falls to about a cone radius, and the Mandelbulb's DE is well under
  the true distance there, so the median gap from the start to the hit is still 18 (K = 4) or 28 (K = 8)
  pixel footprints (measured once, by hand). And each pixel's fixed cost stays: the bare scene (no
  effects) turned away from the bulb, every ray missing the bound and no DE evaluated, still took 46 ms
  against the bare view's 145 (measured once). Even a perfect start
  (the bound above) buys about 1.3x here: the issue's 130 ms (about 1.9x) is not within reach of any start
  distance; shading (shadow and AO rays only where they change the pixel) is where the rest lies.
- **Equal error.** A ray that starts later samples the surface at other points; where a ray passes a thin
  part within the hit epsilon, whether it counts as a hit depends on where its steps land. So a few pixels
  per thousand flip between hit and miss, both ways, and their colour changes entirely (max abs diff near
  1). Nearly every hit-to-miss flip is a pixel the converged reference misses too (in brackets): the
  render without had a false hit there; and nearly every miss-to-hit flip is one it misses, a false hit
  of the render with it. The flips are how the epsilon is sampled, not skipped surface. The mean error is the same within noise, lower where the march
  without ran out of steps grazing the ground (csg_on_ground). The noise: csg_on_ground's sponge, whose
  holes are a pixel wide, under final measured (once, by hand) MAE 0.00219 without and 0.00230, 0.00234,
  0.00226 with K = 2, 4, 8; with relaxation 1 instead of 1.2, 0.00222 without and 0.00213, 0.00221,
  0.00229: where the steps land moves it by some 5% either way.
- **The default.** `cone = 8` in the draft and final presets (src/fractalview/quality_presets.toml): every
  scene faster at equal error, K = 8 as fast as K = 4 for a quarter of the pre-pass. Not in the scenes'
  own defaults, and so not in preview (tests/test_marching.py holds preview to the defaults).
- **Safety.** No start lies past the hit of the pixel's centre ray, of the jittered rays at the pixel's
  corners, or of the converged reference's march (tests/test_cone_prepass.py): the cone holds every ray of
  its block with a pixel of margin, its steps keep it inside the DE's ball with the step factor applied
  and the rounding of the point taken off, and it is widened by the full ray's hit epsilon, so no ray is
  started past a point it would have counted as a hit (with a DE that is a true lower bound).
"""


def still_scenes() -> list[Path]:
    """The shipped still scenes, the default first: scenes/*.toml but the animations (anim_*)."""
    paths = sorted(p for p in scenes_dir().glob("*.toml") if not p.stem.startswith("anim_"))
    return sorted(paths, key=lambda p: p.stem != FIRST)


def timed(renderer: Renderer, variants: dict[int, Scene], width: int, height: int, runs: int) -> dict[int, dict]:
    """Median wall and process time of a frame of each variant: two warm-up frames each, then `runs`
    rounds drawing each variant once in turn, so that the machine's load falls on all alike."""
    for scene in variants.values():
        for _ in range(2):
            draw_frame(renderer, scene, width, height)
    wall: dict[int, list[float]] = {k: [] for k in variants}
    cpu: dict[int, list[float]] = {k: [] for k in variants}
    for _ in range(runs):
        for k, scene in variants.items():
            c, t = time.process_time(), time.perf_counter()
            draw_frame(renderer, scene, width, height)
            wall[k].append(time.perf_counter() - t)
            cpu[k].append(time.process_time() - c)
    return {k: {"ms": statistics.median(wall[k]) * 1000, "cpu_ms": statistics.median(cpu[k]) * 1000} for k in variants}


def measure(renderer: Renderer, path: Path, width: int, height: int, runs: int, images: Path | None) -> list[dict]:
    """Rows for one scene: as saved and under each quality preset but preview (the defaults), each
    without and with the pre-pass, against one converged reference."""
    saved = load_scene(path)
    reference = renderer.render(with_quality(saved, **REFERENCE), width, height)
    rows = []
    for quality in QUALITIES:
        scene = (saved if quality == "as saved" else with_preset(saved, quality)).edited("quality", "cone", 0)
        rows += measure_quality(renderer, path.stem, quality, scene, reference, width, height, runs,
                                images if quality == "as saved" else None)
    return rows


def measure_quality(renderer: Renderer, name: str, quality: str, scene: Scene, reference, width: int, height: int,
                    runs: int, images: Path | None) -> list[dict]:
    variants = {0: scene, **{k: scene.edited("quality", "cone", k) for k in BLOCKS}}
    times = timed(renderer, variants, width, height, runs)
    frames = {k: renderer.render(v, width, height) for k, v in variants.items()}
    without = frames[0]
    rows = []
    for k, frame in frames.items():
        prepass = renderer.cone_starts(variants[k], width, height)[..., 1].sum() / (width * height) if k else 0.0
        rows.append({
            "scene": name, "quality": quality, "cone": k, "ms": round(times[k]["ms"], 1),
            "cpu_ms": round(times[k]["cpu_ms"], 1), "speedup": round(times[0]["ms"] / times[k]["ms"], 3),
            "cpu_speedup": round(times[0]["cpu_ms"] / times[k]["cpu_ms"], 3),
            **{key: round(v, 6) for key, v in image_error(frame, reference).items()},
            "max_abs_vs_without": round(float(np.abs(frame.color - without.color).max()), 4),
            "hit_to_miss": int((without.hit & ~frame.hit).sum()), "miss_to_hit": int((~without.hit & frame.hit).sum()),
            # of those, the ones where the converged march's centre ray agrees with the pre-pass's render
            "hit_to_miss_reference_misses": int((without.hit & ~frame.hit & ~reference.hit).sum()),
            "miss_to_hit_reference_hits": int((~without.hit & frame.hit & reference.hit).sum()),
            "march_steps_per_pixel": round(float(frame.steps.mean()), 2),
            "de_evals_per_pixel": round(float(frame.de_evals.mean() + prepass), 2),
            "prepass_evals_per_pixel": round(float(prepass), 3),
        })
        r = rows[-1]
        print(f"  {name:<34} {quality:<9} cone {k}: {r['ms']:7.1f} ms (x{r['speedup']:.2f}, cpu x{r['cpu_speedup']:.2f})"
              f"  MAE {r['colour_mae']:.5f}  max|d| {r['max_abs_vs_without']:.3f}  flips {r['hit_to_miss']}/"
              f"{r['miss_to_hit']}", flush=True)
    if images is not None:
        images.mkdir(parents=True, exist_ok=True)
        for k, frame in frames.items():
            save_png(images / f"{name}_cone{k}.png", frame.color, variants[k], overwrite=True)
        difference = np.abs(frames[BLOCKS[0]].color - without.color).max(axis=2, keepdims=True)
        save_png(images / f"{name}_difference_x10.png", np.repeat(np.clip(difference * 10, 0, 1), 3, axis=2),
                 overwrite=True)
    return rows


def oracle(renderer: Renderer, path: Path, width: int, height: int, runs: int) -> dict:
    """The most any start distance can buy: the main pass of the scene as saved, each ray starting at
    0.995 of its own hit (known from a render without) and a miss skipping its march, against the render
    without, alternately. What is left is the shading of the hits and the pixels' fixed cost."""
    scene = load_scene(path).edited("quality", "cone", 0)
    frame = renderer.render(scene, width, height)
    start = np.where(frame.hit, frame.depth * 0.995, 1e30).astype(np.float32)[::-1]  # GL rows bottom-up
    texture = renderer.ctx.texture((width, height), 2, np.stack([start, np.zeros_like(start)], -1).tobytes(), dtype="f4")
    program, vao = renderer.program(scene, passes=(cone.DEFINE,))
    target = renderer.target(min(DEFAULT_TILE, width), min(DEFAULT_TILE, height))

    def draw_known() -> None:  # as timing.draw_frame, each tile binding the known starts (1-pixel blocks)
        for x, y, w, h in _tiles(width, height, DEFAULT_TILE):
            renderer.set_uniforms(program, scene, width, height)
            program["u_tile_origin"].value = (float(x), float(height - y - h))
            texture.use(0)
            for name, value in (("u_cone_start", 0), ("u_cone_block", 1), ("u_cone_origin", (0, 0))):
                program[name].value = value
            target.use()
            renderer.ctx.viewport = (0, 0, w, h)
            vao.render(moderngl.TRIANGLES, vertices=3)
        renderer.ctx.finish()

    draws = {"without": lambda: draw_frame(renderer, scene, width, height), "known": draw_known}
    for draw in draws.values():
        draw(), draw()
    wall: dict[str, list[float]] = {label: [] for label in draws}
    for _ in range(runs):
        for label, draw in draws.items():
            t = time.perf_counter()
            draw()
            wall[label].append(time.perf_counter() - t)
    texture.release()
    without, best = (statistics.median(wall[k]) * 1000 for k in ("without", "known"))
    return {"scene": path.stem, "without_ms": without, "known_ms": best}


def summary(rows: list[dict], bound: dict | None) -> list[str]:
    """The findings in numbers: the range of the ratios, the scenes at 1.6x, the error moved."""
    lines = ["", "## What it buys", ""]
    for quality in QUALITIES:
        mine = [r for r in rows if r["quality"] == quality and r["cone"]]
        if not mine:
            continue
        for k in BLOCKS:
            at = [r for r in mine if r["cone"] == k]
            fast = [r["scene"] for r in at if r["speedup"] >= 1.6]
            base = {r["scene"]: r for r in rows if r["quality"] == quality and r["cone"] == 0}
            worse = [r["scene"] for r in at if r["colour_mae"] > base[r["scene"]]["colour_mae"] * 1.01]
            lines.append(f"- {quality}, K={k}: wall ratio {min(r['speedup'] for r in at):.2f} to "
                         f"{max(r['speedup'] for r in at):.2f} (cpu {min(r['cpu_speedup'] for r in at):.2f} to "
                         f"{max(r['cpu_speedup'] for r in at):.2f}); at least 1.6x: {', '.join(fast) or 'none'}; "
                         f"colour MAE more than 1% above the render without: {', '.join(worse) or 'none'}.")
    if bound:
        lines += ["", f"The bound on any start distance ({bound['scene']}, as saved: every ray starting at 0.995 of "
                  f"its own hit, misses skipping their march): {bound['without_ms']:.0f} ms without, "
                  f"{bound['known_ms']:.0f} ms with, ratio {bound['without_ms'] / bound['known_ms']:.2f}."]
    return lines


def report(rows: list[dict], header: str, bound: dict | None = None) -> str:
    lines = [header] + summary(rows, bound)
    for quality in QUALITIES:
        by_scene: dict[str, dict[int, dict]] = {}
        for r in rows:
            if r["quality"] == quality:
                by_scene.setdefault(r["scene"], {})[r["cone"]] = r
        if not by_scene:
            continue
        cols = " | ".join(f"K={k} ms | ratio" for k in BLOCKS)
        errs = " | ".join(f"K={k}" for k in BLOCKS)
        what = "each scene's own [quality]" if quality == "as saved" else f"under the {quality} preset"
        lines += ["", f"## Time and error: {quality}", "",
                  f"{what.capitalize()}. ms per frame (median, wall), ratio = without / with; colour MAE against "
                  "the converged reference.", "",
                  f"| scene | without ms | {cols} | MAE without | {errs} | max abs diff (K={BLOCKS[0]}) | "
                  f"hit to miss (reference misses) / miss to hit (reference hits) (K={BLOCKS[0]}) |",
                  "|---|---:|" + "---:|---:|" * len(BLOCKS) + "---:|" + "---:|" * len(BLOCKS) + "---:|---:|"]
        for scene, m in by_scene.items():
            k0 = m[BLOCKS[0]]
            lines.append(f"| {scene} | {m[0]['ms']:.0f} | "
                         + " | ".join(f"{m[k]['ms']:.0f} | {m[k]['speedup']:.2f}" for k in BLOCKS)
                         + f" | {m[0]['colour_mae']:.5f} | " + " | ".join(f"{m[k]['colour_mae']:.5f}" for k in BLOCKS)
                         + f" | {k0['max_abs_vs_without']:.3f} | {k0['hit_to_miss']} ({k0['hit_to_miss_reference_misses']}) / "
                           f"{k0['miss_to_hit']} ({k0['miss_to_hit_reference_hits']}) |")
    lines += ["", "## Work (as saved)", "",
              "Process CPU time per frame (median; llvmpipe's threads included: less moved by other processes "
              "than wall time), primary march steps per pixel, and DE evaluations per pixel of every stage, "
              "the pre-pass's included (its share in brackets). Every quality: [cone.csv](cone.csv).", "",
              "| scene | cone | cpu ms | cpu ratio | march steps / px | DE evals / px (pre-pass) | PSNR dB | "
              "silhouette mismatch |", "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        if r["quality"] == "as saved":
            lines.append(f"| {r['scene']} | {r['cone'] or 'off'} | {r['cpu_ms']:.0f} | {r['cpu_speedup']:.2f} | "
                         f"{r['march_steps_per_pixel']} | {r['de_evals_per_pixel']} ({r['prepass_evals_per_pixel']}) | "
                         f"{r['psnr_db']:.1f} | {r['silhouette_mismatch']:.5f} |")
    return "\n".join(lines) + "\n"


def run(out: Path, width: int = SIZE[0], height: int = SIZE[1], runs: int = RUNS,
        scenes: list[str] | None = None) -> int:
    """Measure every still scene (or `scenes`, by name) and write out/cone.md, out/cone.csv and, for
    the default scene, out/cone/ (its renders without and with the pre-pass, and their difference x10)."""
    renderer = Renderer()
    load = open("/proc/loadavg").read().split()[:3]
    paths = [p for p in still_scenes() if scenes is None or p.stem in scenes]
    print(f"cone pre-pass benchmark at {width}x{height}, K in {BLOCKS}, median of {runs}; load average {' '.join(load)}")
    rows = []
    for path in paths:
        rows += measure(renderer, path, width, height, runs, out / "cone" if path.stem == FIRST else None)
    bound = oracle(renderer, paths[0], width, height, runs) if paths and paths[0].stem == FIRST else None
    load_after = open("/proc/loadavg").read().split()[:3]
    out.mkdir(parents=True, exist_ok=True)
    write_csv(rows, out / "cone.csv")
    header = (
        "# The cone pre-pass: what it buys\n\n"
        f"Each shipped still scene at {width}x{height}, as saved and under the draft and final quality presets, "
        "drawn without the cone pre-pass and with it "
        f"(`[quality] cone = K`, K in {', '.join(map(str, BLOCKS))}): {runs} rounds after two warm-up frames of each, "
        "each round drawing every variant once in turn; perf_counter around the draws plus ctx.finish() "
        "(bench/timing.draw_frame, the pre-pass included), median per variant. Error: colour MAE (mean "
        "absolute sRGB difference) against the converged reference of `fractalview bench accuracy` (epsilon "
        "0.1, 2048 steps, step factor 0.5, 16 samples per pixel), by bench/metrics.image_error. max abs diff: "
        "the largest difference of one colour channel between the renders with and without; hit to miss: "
        "pixels whose centre ray hit without the pre-pass and missed with it, and in brackets those where the "
        "reference's centre ray misses too (for miss to hit: hits too), i.e. where the pre-pass's render is the "
        "right one.\n\n"
        f"Machine: {machine_description(renderer)}; load average {' '.join(load)} at the start, "
        f"{' '.join(load_after)} at the end.\n\n"
        "Rerun: `python -c 'from pathlib import Path; from fractalview.bench import cone; cone.run(Path(\"docs\"))'`. "
        "Raw numbers: [cone.csv](cone.csv). Design: shaders/CONTRACT.md, \"The cone pre-pass\".\n"
    )
    (out / "cone.md").write_text(report(rows, header, bound) + NOTES)
    print(f"wrote {out / 'cone.md'} and {out / 'cone.csv'}")
    return 0
