"""`fractalview bench accuracy`: what accuracy costs in time.

For each fractal's scene, every quality knob is swept around its default (the others at their defaults),
each variant is timed and compared with a converged reference render of the same view. Writes
docs/accuracy.csv, docs/accuracy.md and one plot per fractal (error against time, Pareto front marked).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .. import catalog
from ..paths import scenes_dir
from ..presets import presets, with_preset
from ..renderer import Renderer
from ..scene import Scene, scene_from_dict
from ..scene_io import load_scene
from .metrics import image_error, pareto_front
from .csv_table import write_csv
from .timing import frame_seconds, machine_description

# Values tried for each [quality] knob. The default of each is always among them.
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
FULL_EXTRA: dict[str, list[Any]] = {
    "epsilon": [0.125, 8.0], "max_steps": [16, 1024], "relaxation": [1.8],
    "shadow_steps": [8, 256], "aa": [16], "max_distance": [2.0, 4.0, 8.0, 100.0],
}
# The converged reference: far tighter than any variant, and 16 samples per pixel, so that it is the
# picture's true area average. Every 1-sample variant's error therefore includes its aliasing, a floor
# that only the aa knob lowers.
REFERENCE = {"epsilon": 0.1, "max_steps": 2048, "step_factor": 0.5, "relaxation": 1.0, "normals": "central",
             "normal_epsilon": 0.25, "shadow_steps": 512, "shadow_epsilon": 0.25, "bounding": "sphere", "aa": 16}


def with_quality(scene: Scene, **values: Any) -> Scene:
    data = scene.to_dict()
    data["quality"].update(values)
    return scene_from_dict(data, "<bench>")


def with_effect_value(scene: Scene, effect: str, key: str, value: Any) -> Scene:
    data = scene.to_dict()
    data["effects"][effect][key] = value
    return scene_from_dict(data, "<bench>")


def variants(scene: Scene, full: bool) -> list[tuple[str, Any, Scene]]:
    """(knob, value, scene) for every swept value: quality knobs, then each effect's sample counts."""
    out = []
    for knob, values in SWEEPS.items():
        values = list(dict.fromkeys(values + (FULL_EXTRA.get(knob, []) if full else [])))
        if not isinstance(values[0], str):
            values.sort()
        out += [(knob, v, with_quality(scene, **{knob: v})) for v in values]
    for knob in FULL_EXTRA.keys() - SWEEPS.keys() if full else ():
        out += [(knob, v, with_quality(scene, **{knob: v})) for v in FULL_EXTRA[knob]]
    # The marching improvements against plain sphere tracing, cumulatively.
    out += [("marching", label, with_quality(scene, **values)) for label, values in MARCHING.items()]
    for effect in scene.effects:  # integer effect knobs, e.g. AO samples
        for param in catalog.effects()[effect].params:
            if param.type == "int" and param.max is not None:
                default = param.default
                values = sorted({v for v in (1, 2, default, 2 * default) if param.min <= v <= param.max})
                out += [(f"{effect}.{param.key}", v, with_effect_value(scene, effect, param.key, v)) for v in values]
    return out


def measure(renderer: Renderer, fractal: str, width: int, height: int, runs: int, full: bool) -> list[dict]:
    scene = load_scene(scenes_dir() / f"{fractal}.toml")
    reference = renderer.render(with_quality(scene, **REFERENCE), width, height)
    rows = []
    tried = variants(scene, full) + [("preset", name, with_preset(scene, name)) for name in presets()]
    for knob, value, variant in tried:
        seconds = frame_seconds(renderer, variant, width, height, runs) * variant.quality["aa"]
        frame = renderer.render(variant, width, height)
        rows.append({
            "fractal": fractal, "knob": knob, "value": value, "is_default": _is_default(scene, knob, value),
            "ms": round(seconds * 1000, 2), **{k: round(v, 6) for k, v in image_error(frame, reference).items()},
            "de_evals_per_pixel": round(float(frame.de_evals.mean()), 2),
            "march_steps_per_pixel": round(float(frame.steps.mean()), 2),
            "iterations_per_pixel": round(float(frame.iterations.mean()), 1),
        })
        print(f"  {fractal:<16} {knob:<18} {str(value):<8} {seconds * 1000:8.1f} ms  "
              f"MAE {rows[-1]['colour_mae']:.4f}  evals/px {rows[-1]['de_evals_per_pixel']}")
    return rows


def _is_default(scene: Scene, knob: str, value: Any) -> bool:
    if knob == "preset":
        return value == "preview"
    if knob == "marching":
        return all(scene.quality[k] == v for k, v in MARCHING[value].items())
    if "." in knob:
        effect, key = knob.split(".")
        return scene.effects[effect][key] == value
    return scene.quality.get(knob) == value


def plot(rows: list[dict], fractal: str, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    mine = [r for r in rows if r["fractal"] == fractal and r["knob"] != "preset"]
    figure, axes = plt.subplots(figsize=(8, 5), dpi=100)
    axes.set_prop_cycle(color=plt.cm.tab20.colors)
    front = pareto_front([r["ms"] for r in mine], [r["colour_mae"] for r in mine])
    for knob in dict.fromkeys(r["knob"] for r in mine):
        points = [r for r in mine if r["knob"] == knob]
        axes.plot([r["ms"] for r in points], [max(r["colour_mae"], 1e-5) for r in points], "o-", ms=4,
                  label=knob, alpha=0.8)
    pareto = sorted((r for r, f in zip(mine, front) if f), key=lambda r: r["ms"])
    axes.plot([r["ms"] for r in pareto], [max(r["colour_mae"], 1e-5) for r in pareto], "k--", lw=1)
    axes.scatter([r["ms"] for r in pareto], [max(r["colour_mae"], 1e-5) for r in pareto], s=80,
                 facecolors="none", edgecolors="k", label="Pareto front")
    for r in rows:
        if r["fractal"] == fractal and r["knob"] == "preset":
            axes.scatter([r["ms"]], [max(r["colour_mae"], 1e-5)], marker="*", s=160, zorder=5)
            axes.annotate(f"preset {r['value']}", (r["ms"], max(r["colour_mae"], 1e-5)),
                          fontsize=8, xytext=(4, 4), textcoords="offset points")
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("time per frame (ms)")
    axes.set_ylabel("mean absolute colour error vs converged reference")
    axes.set_title(f"{fractal}: accuracy against time, one knob at a time")
    axes.legend(fontsize=7, ncol=2)
    axes.grid(True, which="both", alpha=0.3)
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)


def report(rows: list[dict], header: str) -> str:
    lines = [header, "", "## Marching improvements", "",
             "DE evaluations per pixel (all stages) and colour error, plain sphere tracing against the bounding "
             "sphere and then over-relaxation (omega 1.2), each fractal's scene:", "",
             "| fractal | plain: evals/px | +bound | +bound+relaxed | plain: MAE | +bound | +bound+relaxed |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    for fractal in dict.fromkeys(r["fractal"] for r in rows):
        m = {r["value"]: r for r in rows if r["fractal"] == fractal and r["knob"] == "marching"}
        if len(m) == len(MARCHING):
            lines.append(f"| {fractal} | " + " | ".join(str(m[k]["de_evals_per_pixel"]) for k in MARCHING) + " | "
                         + " | ".join(f"{m[k]['colour_mae']:.4f}" for k in MARCHING) + " |")
    names = list(presets())
    lines += ["", "## Presets", "", "Time per frame (ms) and colour MAE of each quality preset "
              "(src/fractalview/quality_presets.toml), each fractal's scene:", "",
              "| fractal | " + " | ".join(f"{n} ms | {n} MAE" for n in names) + " |",
              "|---|" + "---:|---:|" * len(names)]
    for fractal in dict.fromkeys(r["fractal"] for r in rows):
        m = {r["value"]: r for r in rows if r["fractal"] == fractal and r["knob"] == "preset"}
        lines.append(f"| {fractal} | " + " | ".join(f"{m[n]['ms']} | {m[n]['colour_mae']:.4f}" for n in names) + " |")
    lines.append("")
    for fractal in dict.fromkeys(r["fractal"] for r in rows):
        mine = [r for r in rows if r["fractal"] == fractal]
        lines += [f"## {fractal}", "", f"![{fractal}](accuracy/{fractal}.png)", "",
                  "| knob | value | ms | colour MAE | PSNR dB | depth rel. error | silhouette mismatch | "
                  "DE evals/px | steps/px | iterations/px |", "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
        front = pareto_front([r["ms"] for r in mine], [r["colour_mae"] for r in mine])
        for r, on_front in zip(mine, front):
            value = f"**{r['value']}**" if r["is_default"] else str(r["value"])
            mark = " (Pareto)" if on_front else ""
            lines.append(f"| {r['knob']} | {value}{mark} | {r['ms']} | {r['colour_mae']:.4f} | {r['psnr_db']:.1f} | "
                         f"{r['depth_rel_error']:.2e} | {r['silhouette_mismatch']:.4f} | {r['de_evals_per_pixel']} | "
                         f"{r['march_steps_per_pixel']} | {r['iterations_per_pixel']} |")
        lines.append("")
    return "\n".join(lines) + "\n"


def run(fractals: list[str] | None, width: int, height: int, runs: int, full: bool, folder: Path) -> int:
    renderer = Renderer()
    fractals = fractals or list(catalog.fractals())
    print(f"accuracy benchmark at {width}x{height}, median of {runs} after a warm-up{' (full sweep)' if full else ''}")
    rows = []
    for fractal in fractals:
        rows += measure(renderer, fractal, width, height, runs, full)
    (folder / "accuracy").mkdir(parents=True, exist_ok=True)
    write_csv(rows, folder / "accuracy.csv")
    for fractal in fractals:
        plot(rows, fractal, folder / "accuracy" / f"{fractal}.png")
    header = (
        "# What accuracy costs in time\n\n"
        f"Each fractal's scene (as saved in scenes/, effects included) at {width}x{height}, one [quality] knob "
        "changed at a time, the rest at their defaults (bold). Time: median of "
        f"{runs} frames after two warm-up frames, perf_counter around the draws plus ctx.finish() (times aa samples for "
        "the aa rows). Error: against a converged reference of the same view (epsilon 0.1, 2048 steps, step "
        "factor 0.5, central normals at 0.25 footprints, 512 shadow steps, 16 samples per pixel), so a "
        "1-sample variant's error includes its aliasing, which only aa lowers. Colour MAE is the "
        "mean absolute difference of sRGB values in [0, 1]; depth error is relative, on pixels both hit; "
        "silhouette mismatch is the share of pixels hit in one and not the other. DE evals/px counts every DE "
        "evaluation (march, normals, shadows, AO). (Pareto) marks the points no other point of the same fractal "
        "beats in both time and error.\n\n"
        f"Machine: {machine_description(renderer)}.\n\n"
        "Rerun: `fractalview bench accuracy` (a few minutes), or `--full` for a wider sweep. Raw numbers: "
        "[accuracy.csv](accuracy.csv). Presets: src/fractalview/quality_presets.toml.\n"
    )
    (folder / "accuracy.md").write_text(report(rows, header))
    print(f"wrote {folder / 'accuracy.md'}, {folder / 'accuracy.csv'} and plots in {folder / 'accuracy'}/")
    return 0
