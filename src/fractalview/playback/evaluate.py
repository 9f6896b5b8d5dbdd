"""scene_at(scene, t): the plain Scene of an animation at one time. Time is a function, not a mode: the
renderer, the explorer's timeline and `fractalview animate` all see plain scenes.

Every keyed track is evaluated at t clamped to [0, duration], every periodic track at t itself (so it
runs on for ever); a number is clamped to its declared range (a smooth track may overshoot a key) and an
int rounded; the camera's view comes from camera.py. The result is validated like a file and has no
animation, so a frame saved as a PNG renders that frame again; its structure (shader_build.structure_key)
is the animated scene's, since keys drive uniforms only.
"""

from __future__ import annotations

import functools
import math
import numbers
import sys
from typing import Any

import numpy as np

from ..animation.camera import VIEW, CameraPath, track_curve
from ..animation.curves import held, wave
from ..animation.model import Animation, Periodic
from ..animation.paths import Place, resolve, write
from ..library.declarations import Param
from ..messages import shown_value
from ..model.scene import Scene, SceneError, scene_from_dict


def animation_of(scene: Scene) -> Animation | None:
    """The scene's animation (duration, fps, keys ...), or None for a still scene."""
    return scene.animation


def frame_times(scene: Scene) -> list[float]:
    """The time of every frame: duration * fps frames at t = i / fps; a still scene has one, at 0."""
    return scene.animation.frame_times() if scene.animation else [0.0]


def scene_at(scene: Scene, t: float) -> Scene:
    """The scene at time t (seconds): a plain, validated Scene with every track evaluated there."""
    if isinstance(t, bool) or not isinstance(t, numbers.Real) or not math.isfinite(t):
        raise SceneError(f"<scene_at>: t: expected a finite number of seconds, got {shown_value(t)}")
    animation = scene.animation
    if animation is None:
        return scene
    plan = _plan(scene)
    keyed_t = min(max(float(t), 0.0), animation.duration)
    data = scene.to_dict()
    del data["animation"]
    data.pop("keys", None)
    for place, evaluate in plan.tracks:
        write(data, place, evaluate(keyed_t))
    for place, periodic in plan.periodic:
        write(data, place, _periodic_value(place.param, periodic, float(t)))
    if plan.camera is not None:
        data["camera"].update(plan.camera.at(keyed_t))
    return scene_from_dict(data, f"<scene at t={float(t):g}>")


class _Plan:
    """What scene_at needs of an animated scene, built once: a curve per track, the camera's path."""

    def __init__(self, scene: Scene):
        animation = scene.animation
        self.tracks: list[tuple[Place, Any]] = []
        for path in dict.fromkeys(p for key in animation.keys for p in key.values):
            if path in VIEW:
                continue
            place = resolve(scene, path)
            if place.param.type in ("float", "int", "vec3"):
                curve = track_curve(animation, path)
                self.tracks.append((place, functools.partial(_typed, place.param, curve)))
            else:  # a choice or a bool: constant (parse.py checks it)
                keyed = animation.track(path)
                times, values = [k.time for _, k in keyed], [k.values[path] for _, k in keyed]
                self.tracks.append((place, functools.partial(held, times, values)))
        self.periodic = [(resolve(scene, p.path), p) for p in animation.periodic]
        has_view = any(p in key.values for key in animation.keys for p in VIEW)
        self.camera = CameraPath(animation, scene.camera) if has_view else None


@functools.lru_cache(maxsize=16)
def _plan(scene: Scene) -> _Plan:
    return _Plan(scene)


def _typed(param: Param, curve, t: float) -> Any:
    return _fitted(param, curve.at(t))


def _fitted(param: Param, value: np.ndarray) -> Any:
    """A track's value in its parameter's form: clamped to the declared range, an int rounded."""
    lo = -sys.float_info.max if param.min is None else param.min
    hi = sys.float_info.max if param.max is None else param.max
    value = np.nan_to_num(value, nan=0.0, posinf=hi, neginf=lo)  # only where keys near float's limits overflow
    numbers = [min(max(float(v), lo), hi) for v in value]
    if param.type == "vec3":
        return tuple(numbers)
    if param.type == "int":
        return int(min(max(math.floor(float(value[0]) + 0.5), lo), hi))
    return numbers[0]


def _periodic_value(param: Param, periodic: Periodic, t: float) -> Any:
    size = 3 if param.type == "vec3" else 1
    def each(v: Any) -> np.ndarray:
        return np.broadcast_to(np.asarray(v, np.float64), (size,))
    lo, hi, phase = each(periodic.min), each(periodic.max), each(periodic.phase)
    x = t / periodic.period
    value = np.array([lo[c] + (hi[c] - lo[c]) * wave(periodic.shape, x + phase[c]) for c in range(size)])
    return _fitted(param, np.clip(value, np.minimum(lo, hi), np.maximum(lo, hi)))
