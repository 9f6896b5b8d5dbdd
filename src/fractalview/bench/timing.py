"""Frame timing as the project measures it: perf_counter around the draws plus ctx.finish(),
the median of several runs after two warm-up runs (which also pay the shader JIT)."""

from __future__ import annotations

import platform
import statistics
import time

from ..model.scene import Scene
from ..rendering.renderer import DEFAULT_TILE, Renderer, _tiles


def draw_frame(renderer: Renderer, scene: Scene, width: int, height: int, tile: int = DEFAULT_TILE,
               entry: str = "core/main.glsl") -> None:
    """Every tile of one frame, no read-back (that is I/O, not rendering)."""
    target = renderer.target(min(tile, width), min(tile, height))
    renderer.prepare(scene, width, height, (0, 0, width, height))  # the cone pre-pass, as render() draws it
    for region in _tiles(width, height, tile):
        renderer.draw(scene, width, height, region, target, entry=entry)
    renderer.ctx.finish()


def frame_seconds(renderer: Renderer, scene: Scene, width: int, height: int, runs: int = 5,
                  entry: str = "core/main.glsl") -> float:
    for _ in range(2):  # warm-up: compile, JIT (llvmpipe builds shader variants lazily), allocate
        draw_frame(renderer, scene, width, height, entry=entry)
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        draw_frame(renderer, scene, width, height, entry=entry)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def machine_description(renderer: Renderer) -> str:
    info = renderer.ctx.info
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as handle:
            cpu = next(l.split(":", 1)[1].strip() for l in handle if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    import os

    return (f"{info.get('GL_RENDERER', '?')} ({info.get('GL_VERSION', '?')}); CPU {cpu}, "
            f"{os.cpu_count()} cores; Python {platform.python_version()}")
