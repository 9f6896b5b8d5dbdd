"""What lights, reflections and the image transform cost: frame times of the Mandelbulb scene (as saved:
AO and soft shadows) at 640x360 with each added alone, and with the image transform compiled out (a
shaders/ copy whose image_transform returns its colour) against it in at its defaults, which is how the
transform's uniforms-or-#defines question was decided (docs/lights.md).

    python -m fractalview.bench.lights [--size 640x360] [--rounds 3]

Each time is bench/timing.py's frame_seconds (perf_counter around the draws plus ctx.finish(), median of
5 after 2 warm-ups); the variants take turns for --rounds rounds, and the table gives the median and the
range of the rounds, with the load average before and after; `paired`, the median ratio to "as saved" of
--pairs frames drawn back to back with it; and the DE evaluations per pixel (all, and those of shadow
rays), which no load disturbs."""

from __future__ import annotations

import argparse
import os
import re
import shutil
import statistics
import tempfile
import time
from pathlib import Path

from ..library.paths import scenes_dir, shaders_dir
from ..model.scene import Scene, scene_from_dict
from ..model.scene_io import load_scene
from ..rendering.renderer import Renderer
from .timing import draw_frame, frame_seconds, machine_description

LIGHT = {"kind": "point", "position": [1.6, 1.2, 1.4], "colour": [1.0, 0.6, 0.3], "strength": 4.0}


def load_average() -> str:
    return " ".join(f"{v:.2f}" for v in os.getloadavg())


def variants(scene: Scene) -> list[tuple[str, Scene, bool]]:
    """(label, scene, drawn with the image transform compiled out)."""
    data = scene.to_dict()

    def changed(**tables) -> Scene:
        return scene_from_dict({**data, **tables}, "<bench>")
    return [
        ("as saved", scene, False),
        ("as saved, image transform compiled out", scene, True),
        ("+ 1 point light, shadows off", changed(lights=[{**LIGHT, "shadows": False}]), False),
        ("+ 1 point light, shadows on", changed(lights=[{**LIGHT, "shadows": True}]), False),
        ("+ reflections (reflectivity 0.3)", changed(effects={**data["effects"], "reflections": {}},
                                                     colouring={**data["colouring"], "reflectivity": 0.3}), False),
        ("+ filmic, exposure 0.5", changed(image={"tone_map": "filmic", "exposure": 0.5}), False),
    ]


def paired_ratio(a: tuple[Renderer, Scene], b: tuple[Renderer, Scene], width: int, height: int, pairs: int) -> float:
    """The median over `pairs` of (b's frame time / a's), each pair drawn back to back: a load that drifts
    over seconds falls on both halves of a pair alike (for costs of a few percent, under the noise of
    the rounds)."""
    def seconds(renderer: Renderer, scene: Scene) -> float:
        start = time.perf_counter()
        draw_frame(renderer, scene, width, height)
        return time.perf_counter() - start
    ratios = []
    for _ in range(pairs):
        first = seconds(*a)
        ratios.append(seconds(*b) / first)
    return statistics.median(ratios)


def identity_library(folder: Path) -> str:
    """A copy of shaders/ whose image transform returns its colour: the program without it."""
    copy = folder / "shaders"
    shutil.copytree(shaders_dir(), copy)
    path = copy / "core/image.glsl"
    text = path.read_text()
    path.write_text(re.sub(r"(vec3 image_transform\(vec3 colour\) \{\n).*?\n\}", r"\1    return colour;\n}", text,
                           flags=re.S))
    return str(copy)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m fractalview.bench.lights", description=__doc__.split("\n")[0])
    parser.add_argument("--size", default="640x360")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--pairs", type=int, default=15, help="back-to-back pairs for the paired ratios")
    args = parser.parse_args(argv)
    width, height = (int(v) for v in args.size.split("x"))
    scene = load_scene(scenes_dir() / "mandelbulb.toml")
    with tempfile.TemporaryDirectory() as folder:
        renderers = {False: Renderer(), True: None}
        renderers[True] = Renderer(renderers[False].ctx, library=identity_library(Path(folder)))
        rows = variants(scene)
        before = load_average()
        times: list[list[float]] = [[] for _ in rows]
        for _ in range(args.rounds):
            for i, (_, variant, bare) in enumerate(rows):
                times[i].append(frame_seconds(renderers[bare], variant, width, height))
        ratios = [paired_ratio((renderers[False], scene), (renderers[bare], variant), width, height, args.pairs)
                  for _, variant, bare in rows]
        after = load_average()
        evals = []  # noise-free beside the times: DE evaluations per pixel, all and in shadow rays
        for _, variant, bare in rows:
            frame = renderers[bare].render(variant, width, height)
            evals.append((frame.de_evals.mean(), frame.stage_evals[..., 2].mean()))
    print(f"{width}x{height}, {machine_description(renderers[False])}; load average {before} before, {after} after\n")
    base = statistics.median(times[0])
    print("| variant | ms per frame (median of rounds) | range | against as saved | paired | "
          "DE evaluations per pixel | of them shadow rays |")
    print("|---|---|---|---|---|---|---|")
    for (label, _, _), t, ratio, (total, shadows) in zip(rows, times, ratios, evals):
        median = statistics.median(t)
        print(f"| {label} | {median * 1000:.0f} | {min(t) * 1000:.0f}-{max(t) * 1000:.0f} | {median / base:.2f}x "
              f"| {ratio:.3f}x | {total:.1f} | {shadows:.2f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
