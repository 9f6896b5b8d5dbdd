"""Motion blur: the antialiasing samples of a frame spread over the time its shutter is open.

The renderer already averages quality.aa jittered samples per pixel; giving each sample its own time as
well makes the average a blur along the motion, at no cost beyond one scene_at per sample. The shutter is
open for shutter / fps seconds centred on the frame's time t. Sample 0 is at t itself, since it also gives
the frame's AOVs (depth, normals, step counts), which should be the frame's and not an average.

The times follow the additive golden-ratio sequence (R1), shifted so that sample 0 falls on t: its every
prefix is stratified (N samples put at most 2 in each of N equal parts of the interval), so the blur is
as smooth for 3 samples as for 64, and a view that goes on accumulating samples (the explorer) keeps
it so. Paired with the renderer's R2 jitter (plastic number), each (jitter, time) projection is about as
even as the jitter's own (x, y) one, unlike a random or a base-2 van der Corput time; so where a sample falls in
the pixel says nothing about when it was taken.

The renderer never learns about time: sample_scenes gives it a plain Scene per sample.
"""

from __future__ import annotations

import math
from typing import Callable

from ..animation.model import Animation
from ..model.scene import Scene
from .evaluate import scene_at

GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0  # 1 / phi: the 1D low-discrepancy step


def offset(sample: int) -> float:
    """Sample k's place in the open interval, in [-1/2, 1/2) of it; sample 0 is the centre, 0."""
    return (0.5 + sample * GOLDEN) % 1.0 - 0.5


def blurs(animation: Animation | None, samples: int) -> bool:
    """Whether a frame of `samples` samples a pixel at most is blurred: the one decision, for the render,
    what its PNG records and what the CLI says. An open shutter with one sample is no blur: sample 0 is
    at the frame's time, so that frame is the frame without a shutter, pixel for pixel."""
    return animation is not None and animation.shutter > 0.0 and samples > 1


def sample_times(animation: Animation | None, t: float, samples: int) -> list[float]:
    """The time of each of a frame's samples k = 0 .. samples - 1: all t where it does not blur (no
    animation, shutter 0, one sample), else spread over [t - s/2, t + s/2], s = shutter / fps, sample 0 at t."""
    if not blurs(animation, samples):
        return [t] * samples
    open_for = animation.shutter / animation.fps
    return [t + open_for * offset(k) for k in range(samples)]


def sample_scenes(scene: Scene, t: float, samples: int) -> Callable[[int], Scene]:
    """sample_scene(k) for k < samples (the render's quality.aa): the plain scene of sample k, scene_at
    its time, each time evaluated once. For Renderer.render(..., sample_scene=...). The times do not
    depend on the count (offset(k) alone), so a view that goes on adding samples may call offset itself."""
    times = sample_times(scene.animation, t, samples)
    cache: dict[float, Scene] = {}

    def sample_scene(k: int) -> Scene:
        time = times[k]
        if time not in cache:
            cache[time] = scene_at(scene, time)
        return cache[time]

    return sample_scene
