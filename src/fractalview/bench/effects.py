"""`fractalview bench effects`: the frame time of each effect alone against the bare scene, the size of
the composed shader, and the DE evaluations per pixel. Writes docs/effects.md and docs/effects.csv."""

from __future__ import annotations

from pathlib import Path

from ..compose.shader_build import fragment_source
from ..library import catalog
from ..library.paths import scenes_dir
from ..model.scene import Scene
from ..model.scene_io import load_scene
from ..rendering.renderer import Renderer
from .csv_table import write_csv
from .timing import frame_seconds, machine_description


def bare(scene: Scene) -> Scene:
    for effect in list(scene.effects):
        scene = scene.with_effect(effect, False)
    return scene


def variants(scene: Scene) -> list[tuple[str, Scene]]:
    """The bare scene, each effect alone, each normal estimator, and the scene as its file has it."""
    base = bare(scene)
    out = [("bare", base)]
    out += [(name, base.with_effect(name, True)) for name in catalog.effects()]
    out += [(f"normals={c}", base.edited("quality", "normals", c))
            for c in catalog.sections()["quality"].param("normals").choices if c != base.quality["normals"]]
    out.append(("scene as saved", scene))
    return out


def measure(renderer: Renderer, fractals: list[str], width: int, height: int, runs: int) -> list[dict]:
    rows = []
    for fractal in fractals:
        scene = load_scene(scenes_dir() / f"{fractal}.toml")
        bare_time = None
        baseline = frame_seconds(renderer, bare(scene), width, height, runs, entry="core/bare_main.glsl")
        rows.append({"fractal": fractal, "variant": "bare marcher (hand-written main, no hooks)",
                     "ms": round(baseline * 1000, 1), "ratio_to_bare": None, "de_evals_per_pixel": None,
                     **{f"{stage}_evals": None for stage in ("march", "normal", "shadows", "occlusion")},
                     "shader_bytes": len(fragment_source(bare(scene), "core/bare_main.glsl").text.encode())})
        for label, variant in variants(scene):
            seconds = frame_seconds(renderer, variant, width, height, runs)
            frame = renderer.render(variant, width, height)
            bare_time = bare_time or seconds
            rows.append({
                "fractal": fractal, "variant": label, "ms": round(seconds * 1000, 1),
                "ratio_to_bare": round(seconds / bare_time, 3),
                "de_evals_per_pixel": round(float(frame.de_evals.mean()), 2),
                **{f"{stage}_evals": round(float(frame.stage_evals[..., i].mean()), 2)
                   for i, stage in enumerate(frame.STAGES)},
                "shader_bytes": len(fragment_source(variant).text.encode()),
            })
            print(f"  {fractal:<12} {label:<22} {seconds * 1000:8.1f} ms")
        first = rows[-len(variants(scene)) - 1]
        first["ratio_to_bare"] = round(first["ms"] / (bare_time * 1000), 3)
    return rows


def write(rows: list[dict], folder: Path, header: str) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    write_csv(rows, folder / "effects.csv")
    lines = [header, "", "| fractal | variant | ms per frame | x bare | DE evals / pixel "
             "(march + normal + shadows + occlusion) | shader bytes |", "|---|---|---:|---:|---:|---:|"]
    lines += [f"| {r['fractal']} | {r['variant']} | {r['ms']} | {r['ratio_to_bare']} | "
              + (f"{r['de_evals_per_pixel']} ({r['march_evals']} + {r['normal_evals']} + {r['shadows_evals']} + "
                 f"{r['occlusion_evals']})" if r["de_evals_per_pixel"] is not None else "-")
              + f" | {r['shader_bytes']} |" for r in rows]
    (folder / "effects.md").write_text("\n".join(lines) + "\n")


def run(fractals: list[str] | None, width: int, height: int, runs: int, folder: Path) -> int:
    renderer = Renderer()
    fractals = fractals or list(catalog.fractals())
    print(f"effects benchmark at {width}x{height}, median of {runs} after a warm-up")
    rows = measure(renderer, fractals, width, height, runs)
    header = (f"# What each effect costs\n\nEach row is the fractal's scene with only that effect on (or as "
              f"saved), rendered at {width}x{height}: median of {runs} frames after two warm-up frames, perf_counter "
              f"around the draws plus ctx.finish(). 'x bare' is the ratio to the bare scene measured in the "
              f"same run. The first row of each fractal is shaders/core/bare_main.glsl, a main() written by "
              f"hand with no effect hooks: the bare scene (no effects listed) should cost the same, within "
              f"noise, since effects that are not listed are not in its program at all. "
              f"Machine: {machine_description(renderer)}.\n\nRerun: `fractalview bench effects`.")
    write(rows, folder, header)
    print(f"wrote {folder / 'effects.md'} and {folder / 'effects.csv'}")
    return 0
