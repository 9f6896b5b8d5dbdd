"""Render times of many variants of a scene, measured in turns so that the load of a shared machine falls
on all of them alike: round k renders every variant once, and each variant's time is its median over the
rounds. A burst of someone else's work then costs each variant one round, not one variant all of its.

What is timed is Renderer.render(..., aovs=False), the whole of a render as `fractalview render` draws it,
perf_counter around it (every tile's draws, ctx.finish() after each): with adaptive anti-aliasing the
read-backs that decide a pixel's next round are part of the cost, so fixed and adaptive sampling are
timed the same way (a fixed aa's read-backs add under a millisecond a sample at 320x180). The caller has
drawn each variant once before (its warm-up: compile and llvmpipe's lazy JIT, as bench/timing.py does).
"""

from __future__ import annotations

import statistics
import time

from ..model.scene import Scene
from ..rendering.renderer import Renderer


def interleaved_seconds(renderer: Renderer, scenes: list[Scene], width: int, height: int, runs: int) -> list[float]:
    times: list[list[float]] = [[] for _ in scenes]
    for _ in range(runs):
        for i, scene in enumerate(scenes):
            start = time.perf_counter()
            renderer.render(scene, width, height, aovs=False)
            times[i].append(time.perf_counter() - start)
    return [statistics.median(t) for t in times]


def load_average() -> str:
    try:
        with open("/proc/loadavg") as handle:
            return " ".join(handle.read().split()[:3])
    except OSError:
        return "?"
