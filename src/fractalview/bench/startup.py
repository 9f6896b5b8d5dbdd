"""`fractalview bench startup`: what a whole `fractalview render` costs beyond its draw. Writes
docs/startup.md.

The whole command is timed from outside (a subprocess, wall clock, from its start to its exit) and the
draw alone inside a process (perf_counter around the tiles' draws plus ctx.finish, no read-back), each
the median of several runs after a warm-up, in the same run. Beyond = whole - draw: the interpreter, the
imports, the EGL context, the program (from Mesa's shader cache after the first run), the read-back, the
PNG's encoding and the atomic write. A breakdown of one run in stages says where it goes.
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from .. import default_renderer
from ..library.paths import default_scene
from .timing import machine_description

SIZES = ((1280, 720), (64, 36))
RUNS = 7
TARGET_S = 0.35  # issue 13: a whole render at most this much beyond its draw

_STAGES = """\
import time
t0 = time.perf_counter()
import sys
from fractalview import load_scene, save_png
import fractalview.cli
t_imports = time.perf_counter()
scene = load_scene(sys.argv[1])
from fractalview.rendering.renderer import Renderer
renderer = Renderer(); renderer.ctx.finish()
t_context = time.perf_counter()
renderer.program(scene); renderer.ctx.finish()
t_program = time.perf_counter()
frame = renderer.render(scene, int(sys.argv[2]), int(sys.argv[3]), aovs=False)
t_render = time.perf_counter()
save_png(sys.argv[4], frame.color, scene, overwrite=True)
t_png = time.perf_counter()
import json
print(json.dumps({"imports and scene": t_imports - t0, "EGL context": t_context - t_imports,
                  "program": t_program - t_context, "render (draws, read-back)": t_render - t_program,
                  "PNG encode and write": t_png - t_render,
                  "window modules": sorted(m for m in sys.modules if m.split(".")[0] in ("glfw", "imgui_bundle"))}))
"""


def _whole(scene: Path, size: tuple[int, int], out: Path) -> float:
    command = [sys.executable, "-m", "fractalview", "render", str(scene), "-o", str(out), "--size",
               f"{size[0]}x{size[1]}", "--overwrite"]
    start = time.perf_counter()
    subprocess.run(command, check=True, capture_output=True)
    return time.perf_counter() - start


def _draw(scene_path: Path, size: tuple[int, int], runs: int) -> float:
    from ..model.scene_io import load_scene
    from ..rendering.renderer import DEFAULT_TILE, Renderer, _jitter, _tiles

    scene = load_scene(scene_path)
    renderer = Renderer()
    width, height = size
    target = renderer.target(min(DEFAULT_TILE, width), min(DEFAULT_TILE, height))

    def once() -> float:
        start = time.perf_counter()
        for region in _tiles(width, height, DEFAULT_TILE):
            for sample in range(scene.quality["aa"]):
                renderer.draw(scene, width, height, region, target, _jitter(sample))
            renderer.ctx.finish()
        return time.perf_counter() - start
    once()
    return statistics.median(once() for _ in range(runs))


def measure(runs: int = RUNS) -> dict:
    scene = default_scene()
    rows = []
    with tempfile.TemporaryDirectory(prefix="fractalview-bench-startup-") as folder:
        out = Path(folder) / "out.png"
        for size in SIZES:
            _whole(scene, size, out)  # warm-up: Mesa's shader cache, the page cache
            whole = statistics.median(_whole(scene, size, out) for _ in range(runs))
            draw = _draw(scene, size, runs)
            rows.append({"size": f"{size[0]}x{size[1]}", "whole_s": whole, "draw_s": draw,
                         "beyond_s": whole - draw})
        done = subprocess.run([sys.executable, "-c", _STAGES, str(scene), "1280", "720", str(out)],
                              check=True, capture_output=True, text=True)
        stages = json.loads(done.stdout.splitlines()[-1])
    return {"rows": rows, "stages": stages}


def run(out: Path, runs: int = RUNS) -> int:
    load_before = _load()
    results = measure(runs)
    load_after = _load()
    lines = [
        "# What a whole render costs beyond its draw", "",
        f"`fractalview render {default_scene().relative_to(default_scene().parent.parent)} -o OUT.png --size WxH`, "
        f"timed from outside (wall clock, start to exit), median of {runs} runs after a warm-up; the draw alone "
        "timed inside a process (perf_counter around the tiles' draws plus ctx.finish, no read-back), median of "
        f"{runs} after a warm-up, in the same run. Beyond = whole - draw; the target is at most {TARGET_S} s.", "",
        f"Machine: {machine_description(default_renderer())}; load average {load_before} at the start, {load_after} at the end.", "",
        "Rerun: `fractalview bench startup`.", "",
        "| size | whole render s | of which the draw s | beyond the draw s | target |",
        "|---|---:|---:|---:|---|"]
    for row in results["rows"]:
        met = "met" if row["beyond_s"] <= TARGET_S else "missed"
        lines.append(f"| {row['size']} | {row['whole_s']:.3f} | {row['draw_s']:.3f} | **{row['beyond_s']:.3f}** | "
                     f"{met} |")
    stages = dict(results["stages"])
    modules = stages.pop("window modules")
    lines += ["", "One render of 1280x720 in stages (inside one process; the interpreter's own start, about "
              "10 ms here, is not in it):", "", "| stage | s |", "|---|---:|"]
    lines += [f"| {name} | {seconds:.3f} |" for name, seconds in stages.items()]
    lines += ["", f"Window or imgui modules loaded by the render: {', '.join(modules) if modules else 'none'}.",
              "Mesa's on-disk shader cache (on unless MESA_SHADER_CACHE_DISABLE is set) holds the compiled "
              "programs, so only the first run of a scene's variant pays the compile and the JIT."]
    out.mkdir(parents=True, exist_ok=True)
    (out / "startup.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {out / 'startup.md'}")
    return 0


def _load() -> str:
    try:
        return " ".join(Path("/proc/loadavg").read_text().split()[:3])
    except OSError:
        return "unknown"

