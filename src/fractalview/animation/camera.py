"""The camera's path: positions on a spline, orientations without flips, and optionally constant speed.

The camera keys are those that give any of camera.position, camera.target and camera.up. At each, the
view is the frame (right, up, back) of the look from position to target with up (each the path's own
track at that time: position and target interpolate as tracks do; up holds the last one given, or the
first). Between keys:

- the position follows its track (a smooth one is a C1 spline through every keyed position);
- the orientation follows a RotationCurve through the keys' frames (rotations.py): shortest turns, C1
  when smooth, defined everywhere, so it never flips, not over the top and not through a half orbit;
- the target is position + forward * distance, the distance interpolated in log space (always > 0,
  and kept within the keyed ones);
- up is the keyed up carried by the frame: at each key its elevation in the frame (its angle from the
  frame's up towards the back) is interpolated, so at keys up is the keyed vector, between keys it turns
  with the camera, and an orbit about the keyed up keeps it exactly (up is also the sky's zenith).

The orientation, distance and elevation use the setting of the camera key (its own, else the track
camera.target's or camera.up's in [animation.tracks], else the animation's). With
camera_path = { constant_speed = true }, the whole view is reparameterised by arc length between the first
and last position keys: the camera passes every keyed view, at one speed, not at the keys' times.
"""

from __future__ import annotations

import functools
import math
from typing import Any, Mapping

import numpy as np

from ..model.camera_frame import FrameError, view_frame
from ..model.sections import REACH
from .curves import Curve, held
from .model import Animation
from .rotations import RotationCurve, from_matrix, to_matrix

VIEW = ("camera.position", "camera.target", "camera.up")
SAMPLES = 256  # per segment of the position track, for its arc length
_ELEVATION = math.pi / 2 - 1e-4  # up never along the view, so the renderer's basis is the frame's


class FrameProblem(ValueError):
    """A camera key whose view has no frame: (its index in [[keys]], the path, why)."""


def track_curve(animation: Animation, path: str, *tracks: str) -> Curve | None:
    keyed = animation.track(path)
    if not keyed:
        return None
    return Curve([k.time for _, k in keyed], [k.values[path] for _, k in keyed],
                 [animation.setting(k, path, *tracks) for _, k in keyed])


class CameraPath:
    def __init__(self, animation: Animation, base: Mapping[str, Any]):
        self.base = base
        self.position = track_curve(animation, "camera.position")
        self.target = track_curve(animation, "camera.target")
        ups = animation.track("camera.up")
        keys: list = []  # the camera keys, one per time (the first at its time)
        for i, key in enumerate(animation.keys):
            if any(p in key.values for p in VIEW) and not (keys and keys[-1][1].time == key.time):
                keys.append((i, key))
        times, frames, distances, elevations = [], [], [], []
        for index, key in keys:
            position, target = self._native(key.time)
            up = np.asarray(held([k.time for _, k in ups], [k.values["camera.up"] for _, k in ups], key.time)
                            if ups else base["up"], np.float64)
            try:
                forward, right, frame_up = view_frame(position, target, up)
            except FrameError as exc:
                raise FrameProblem(index, f"camera.{exc.key}", f"{exc} (of this key's view)") from None
            length = float(np.linalg.norm(target - position))
            times.append(key.time)
            frames.append(from_matrix(np.column_stack([right, frame_up, -forward])))
            distances.append(math.log(length))
            elevations.append(math.atan2(float(np.dot(up, -forward)), float(np.dot(up, frame_up))))
        settings = [animation.setting(k, "camera.target", "camera.up") for _, k in keys]
        self.orientation = RotationCurve(times, frames, settings)
        self.distance = Curve(times, distances, settings)
        self.nearest, self.farthest = min(distances, default=0.0), max(distances, default=0.0)
        self.elevation = Curve(times, elevations, settings)
        self.constant_speed = animation.constant_speed

    @functools.cached_property
    def warp(self) -> tuple[np.ndarray, np.ndarray] | None:
        return _arc_length_warp(self.position) if self.constant_speed else None

    def _native(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Position and target on their own tracks at time t."""
        position = self.position.at(t) if self.position else np.asarray(self.base["position"], np.float64)
        target = self.target.at(t) if self.target else np.asarray(self.base["target"], np.float64)
        return position, target

    def at(self, t: float) -> dict[str, tuple[float, float, float]]:
        """position, target and up at time t (already clamped to the animation)."""
        if self.warp is not None and self.warp[0][0] <= t <= self.warp[0][-1]:
            t = float(np.interp(t, *self.warp))
        position = np.clip(self._native(t)[0], -REACH, REACH)
        frame = to_matrix(self.orientation.at(t))
        forward = -frame[:, 2]
        elevation = min(max(float(self.elevation.at(t)[0]), -_ELEVATION), _ELEVATION)
        up = frame @ np.array([0.0, math.cos(elevation), math.sin(elevation)])
        distance = math.exp(min(max(float(self.distance.at(t)[0]), self.nearest), self.farthest))  # keyed range
        scale = max(1.0, float(np.abs(position).max()))
        distance = max(distance, 1e-7 * scale)  # a target that floats can tell from the position
        outward = [(REACH - p * math.copysign(1.0, f)) / abs(f) for p, f in zip(position, forward) if f != 0.0]
        target = position + forward * min([distance] + outward)  # within the reach of a camera coordinate
        return {"position": _vector(position), "target": _vector(target), "up": _vector(up)}


def _vector(v: np.ndarray) -> tuple[float, float, float]:
    return float(v[0]), float(v[1]), float(v[2])


def _arc_length_warp(position: Curve | None) -> tuple[np.ndarray, np.ndarray] | None:
    """(times, native times): equal steps of time are equal lengths of the position's path, from its
    first key to its last (np.interp between the two gives the native time of any time)."""
    if position is None or len(position.times) < 2:
        return None
    native = np.concatenate([np.linspace(t0, t1, SAMPLES, endpoint=False)
                             for t0, t1 in zip(position.times, position.times[1:])] + [position.times[-1:]])
    points = np.array([position.at(float(t)) for t in native])
    length = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    if not 0.0 < length[-1] < math.inf:
        return None
    t0, t1 = position.times[0], position.times[-1]
    times = t0 + (t1 - t0) * length / length[-1]
    return times, native
