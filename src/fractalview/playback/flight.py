"""Flight recording, as in Mandelbulber2: a camera flown by hand, sampled once per drawn frame, becomes
a scene's camera keys, smoothed, so that scene_at replays a calm version of the flight.

The explorer samples (t on the timeline, position, target, up) every frame while time runs on by wall
clock: the frames are 15 to 100 ms apart, unevenly, and the hand jitters. Keying every frame would give
a wobbling camera and thousands of keys nobody could edit; so the samples are:

1. cleaned: sorted by t, repeated times dropped, anything not finite or with no view refused (one line);
   so t must run on through a recording, not wrap round at the end as a looping timeline's does;
2. resampled at RATE Hz by linear interpolation, so that a smoothing window is a fixed number of steps
   whatever the frame rate did;
3. smoothed, each of: the position, the unit view direction, the log of the target's distance (a
   distance stays > 0 and a tenfold zoom weighs as much near the surface as far out) and the unit up.
   Directions are averaged as vectors (no sign to choose, unlike quaternions, so nothing can flip) and
   normalised again. The smoothing is a Gaussian-weighted local linear fit: in the middle of the flight
   exactly the Gaussian average; at the ends, where the window is cut, the weights are renormalised and
   the fitted slope keeps a moving camera from lagging behind where it really started and stopped;
4. keyed every SPACING seconds from the first sample's time t0, and once at the last one's, t1.

Up is kept as flown, not made orthogonal to the view: [camera] up is also the sky's zenith and the
ambient light's up (shaders/core/uniforms.glsl), so an orthogonalised up would tilt the sky whenever the
camera pitches. It is only turned off the view axis where it comes within MIN_UP_ANGLE of it, so that a
key always has a view frame (camera_frame.view_frame); camera.py orients the frames between keys.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from ..animation.camera import VIEW
from ..animation.model import SETTINGS, Animation, Key
from ..animation.parse import MAX_DURATION
from ..messages import shown_value
from ..model.camera_frame import FrameError, view_frame
from ..model.scene import Scene, SceneError, scene_from_dict

SOURCE = "<flight>"
# Seconds between keys. After the smoothing (sigma 0.25 s) the path has next to nothing left above 1 Hz
# (a Gaussian passes exp(-(2 pi f sigma)^2 / 2) of it: 0.29 at 1 Hz, under 0.01 at 2 Hz), and two keys a
# second carry motion up to 1 Hz; so the keys lose little of the smoothed flight, and a minute of it is
# 120 keys that can still be edited on the timeline.
SPACING = 0.5
SMOOTHING = 0.25  # seconds: the Gaussian's sigma; 0 keys the samples as they are (linearly interpolated)
RATE = 60.0  # Hz: the even grid the samples are resampled on before smoothing
MIN_LENGTH = 0.1  # seconds from t0 to t1: less is a press of record and stop, not a flight
KEY_DIGITS = 4  # key times rounded to 1e-4 s, as the timeline's set_key rounds them
KEY_EPS = 1e-3  # seconds: keys this close are at one time (the timeline's KEY_EPS)
FPS = 30.0  # of the animation given to a still scene
MIN_UP_ANGLE = math.radians(1.0)  # up's least angle from the view axis (the explorer pitches to 89 degrees)
FLIGHT_SETTING = {"interpolation": "smooth", "ease": "none"}  # how the flight's keys play


@dataclass(frozen=True)
class Sample:
    """The camera at one drawn frame of a recording: t in seconds on the animation's timeline."""

    t: float
    position: tuple[float, float, float]
    target: tuple[float, float, float]
    up: tuple[float, float, float]


def smoothed_keys(samples: Sequence[Sample], spacing: float = SPACING, smoothing: float = SMOOTHING
                  ) -> list[dict]:
    """Key tables {"time": t, "camera": {"position": [...], "target": [...], "up": [...]}} from t0 to t1."""
    spacing = _seconds(spacing, "spacing", 1.0 / RATE)
    smoothing = _seconds(smoothing, "smoothing", 0.0)
    times, channels = _cleaned(samples)
    t0, t1 = float(times[0]), float(times[-1])
    grid_t, grid = times, channels
    steps = max(2, math.ceil((t1 - t0) * RATE) + 1)
    sigma = smoothing / ((t1 - t0) / (steps - 1))  # in grid steps
    if sigma >= 0.5:  # narrower smooths nothing on the grid
        grid_t = np.linspace(t0, t1, steps)
        grid = _smoothed(np.column_stack([np.interp(grid_t, times, c) for c in channels.T]), sigma)
    count = math.floor((t1 - t0 - spacing / 2) / spacing) + 1  # regular keys, none within spacing / 2 of t1
    key_times = [round(t0 + k * spacing, KEY_DIGITS) for k in range(max(1, count))] + [round(t1, KEY_DIGITS)]
    keys, carried = [], None
    for t in key_times:
        at = min(max(t, t0), t1)
        value = np.array([np.interp(at, grid_t, c) for c in grid.T])
        nearest = channels[min(int(np.searchsorted(times, at)), len(times) - 1)]
        position, forward = value[0:3], _unit(value[3:6], nearest[3:6])
        up, carried = _off_axis(_unit(value[7:10], nearest[7:10]), forward, carried)
        target = position + math.exp(value[6]) * forward
        keys.append({"time": t, "camera": {"position": position.tolist(), "target": target.tolist(),
                                           "up": up.tolist()}})
    return keys


def with_flight(scene: Scene, samples: Sequence[Sample], spacing: float = SPACING, smoothing: float = SMOOTHING
                ) -> Scene:
    """The scene with the flight as its camera keys over [t0, t1] of the samples.

    Keys that gave camera.position, target or up within [t0, t1] lose them (and go, if that leaves them
    nothing); keys outside, and every other path, stay. A still scene gets an [animation]; an animation
    too short for the flight is lengthened. The flight's keys play smooth with no ease, each given that
    setting itself where the scene's would be another (an ease would bring the camera to rest at every
    key); the last key leaves the segment after the flight to the scene's setting. A flight key at an
    existing key's time goes into that key when that keeps both tracks as they were, else beside it as a
    key of its own at that time (they share no path). The base [camera], camera.fov and a scene's
    camera_path = { constant_speed = true } (which retimes the whole camera path, this flight included)
    are left as they are."""
    keys = smoothed_keys(samples, spacing, smoothing)
    t0, t1 = keys[0]["time"], keys[-1]["time"]
    data = scene.to_dict()
    animation = scene.animation
    old = list(zip(data.get("keys", []), animation.keys if animation else ()))
    kept = []
    for entry, key in old:
        if t0 - KEY_EPS <= entry["time"] <= t1 + KEY_EPS and any(p in key.values for p in VIEW):
            camera = {k: v for k, v in entry.get("camera", {}).items() if f"camera.{k}" not in VIEW}
            entry = {k: v for k, v in entry.items() if k != "camera"} | ({"camera": camera} if camera else {})
            if not set(entry) - {"time", *SETTINGS}:
                continue
        kept.append((entry, key))
    own = _own_setting(animation)
    added = []
    for i, new in enumerate(keys):
        last = i == len(keys) - 1
        near = [(abs(e["time"] - new["time"]), j) for j, (e, _) in enumerate(kept)
                if abs(e["time"] - new["time"]) <= KEY_EPS]
        if near:
            entry, key = kept[min(near)[1]]
            if last or _plays_as_flight(animation, key):
                entry.setdefault("camera", {}).update(new["camera"])
                continue
            new = {**new, "time": entry["time"]}  # beside it, at one time
        added.append(new if last else {**new, **own})
    data["keys"] = sorted([e for e, _ in kept] + added, key=lambda e: e["time"])
    needed = max(math.ceil(max(e["time"] for e in data["keys"]) * 10 - 1e-9) / 10, 0.1)  # a tenth of a second up
    if animation is None:
        data["animation"] = {"duration": needed, "fps": FPS}
    else:
        data["animation"]["duration"] = max(animation.duration, needed)
    return scene_from_dict(data, SOURCE)


def _own_setting(animation: Animation | None) -> dict[str, str]:
    """The settings a flight key must give itself to play as FLIGHT_SETTING in this animation."""
    if animation is None:
        return {}
    bare = Key(0.0, {})
    given = [animation.setting(bare, "camera.position"), animation.setting(bare, "camera.target", "camera.up")]
    return {name: FLIGHT_SETTING[name] for n, name in enumerate(SETTINGS)
            if any(setting[n] != FLIGHT_SETTING[name] for setting in given)}


def _plays_as_flight(animation: Animation, key: Key) -> bool:
    """Whether camera values put into this key would play as the flight's keys do, with no setting added."""
    wanted = tuple(FLIGHT_SETTING[name] for name in SETTINGS)
    return animation.setting(key, "camera.position") == wanted == animation.setting(key, "camera.target", "camera.up")


def _seconds(value: Any, name: str, least: float) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not least <= value < math.inf:
        raise SceneError(f"{SOURCE}: {name}: expected a finite number of seconds, at least {least:.3g}, "
                         f"got {shown_value(value)}")
    return float(value)


def _cleaned(samples: Sequence[Sample]) -> tuple[np.ndarray, np.ndarray]:
    """(times, rows) in time order, one per time: a row is position (3), unit forward (3), log of the
    target's distance (1), unit up (3)."""
    rows: dict[float, list[float]] = {}
    for i, sample in sorted(enumerate(samples), key=lambda s: _time(s[1], s[0])):
        position, target, up = (_vector(getattr(sample, name, None), i, name) for name in ("position", "target", "up"))
        try:
            forward, _, _ = view_frame(position, target, up)
        except FrameError as exc:
            raise SceneError(f"{SOURCE}: samples[{i}] {exc.key}: {exc}") from None
        distance = math.log(float(np.linalg.norm(target - position)))
        row = [*position, *forward, distance, *(up / np.linalg.norm(up))]
        rows.setdefault(_time(sample, i), row)  # a frame given twice: the first stands
    if len(rows) < 2 or max(rows) - min(rows) < MIN_LENGTH:
        span = f"{len(rows)} sample time{'s' if len(rows) != 1 else ''}"
        if len(rows) >= 2:
            span += f" over {max(rows) - min(rows):.3g} s"
        raise SceneError(f"{SOURCE}: too short to record ({span}; a flight needs two or more samples over at "
                         f"least {MIN_LENGTH:g} s)")
    return np.array(list(rows)), np.array(list(rows.values()))


def _time(sample: Sample, i: int) -> float:
    t = getattr(sample, "t", None)
    if isinstance(t, bool) or not isinstance(t, numbers.Real) or not math.isfinite(t):
        raise SceneError(f"{SOURCE}: samples[{i}] t: expected a finite number of seconds, got {shown_value(t)}")
    if not 0.0 <= t <= MAX_DURATION:
        raise SceneError(f"{SOURCE}: samples[{i}] t: {float(t):g} is outside an animation's timeline "
                         f"(0 to {MAX_DURATION:g} s)")
    return float(t)


def _vector(value: Any, i: int, name: str) -> np.ndarray:
    try:
        v = np.asarray(value, np.float64)
    except (TypeError, ValueError):
        v = None
    if v is None or v.shape != (3,) or not np.isfinite(v).all():
        raise SceneError(f"{SOURCE}: samples[{i}] {name}: expected 3 finite numbers, got {shown_value(value)}")
    return v


def _smoothed(values: np.ndarray, sigma: float) -> np.ndarray:
    """Each column of values (n, c), on an even grid, as a Gaussian-weighted local linear fit (sigma in
    grid steps): a + b d fitted by weights g(d) to the points d steps away, a kept. Where the window is
    whole, the slope drops out and a is the Gaussian average; where it is cut, the fit stays unbiased
    for a camera moving at a steady speed (a renormalised average alone would lag behind it)."""
    n = len(values)
    r = min(math.ceil(3.0 * sigma), n - 1)  # a wider kernel than the grid changes nothing
    d = np.arange(-r, r + 1, dtype=np.float64)
    g = np.exp(-0.5 * (d / sigma) ** 2)

    def correlated(x: np.ndarray, kernel: np.ndarray) -> np.ndarray:  # sum over d of kernel(d) x[i + d]
        return np.convolve(x, kernel[::-1], "full")[r:r + n]

    ones = np.ones(n)
    s0, s1, s2 = (correlated(ones, g * d ** k) for k in range(3))
    det = s0 * s2 - s1 * s1  # > 0: every window holds a point besides its centre, sigma >= 0.5
    out = np.empty_like(values)
    for c in range(values.shape[1]):
        out[:, c] = (s2 * correlated(values[:, c], g) - s1 * correlated(values[:, c], g * d)) / det
    return out


def _unit(v: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """v normalised; where directions averaged to (next to) nothing, a view that turned about within the
    window, the nearest sample's own."""
    norm = float(np.linalg.norm(v))
    return v / norm if norm > 1e-3 else fallback / np.linalg.norm(fallback)


def _off_axis(up: np.ndarray, forward: np.ndarray, carried: np.ndarray | None
              ) -> tuple[np.ndarray, np.ndarray]:
    """(up, its unit part across the view): up as it is, unless within MIN_UP_ANGLE of the view axis;
    then turned away to that angle towards the previous key's side (so the frame does not spin with the
    noise that decides which way a nearly parallel up leans), else the side it leans to."""
    along = float(up @ forward)
    across = up - along * forward
    if abs(along) <= math.cos(MIN_UP_ANGLE):
        return up, across / np.linalg.norm(across)
    for side in ([carried - float(carried @ forward) * forward] if carried is not None else []) + [
            across, np.cross(forward, np.eye(3)[int(np.argmin(np.abs(forward)))])]:
        if np.linalg.norm(side) > 1e-6:
            break
    across = side / np.linalg.norm(side)
    return math.copysign(math.cos(MIN_UP_ANGLE), along) * forward + math.sin(MIN_UP_ANGLE) * across, across
