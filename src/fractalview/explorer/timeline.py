"""The explorer's clock for a scene that moves: the current time, whether it plays or records a flight,
the edits made at this time, and the scene drawn at that time. The app's Scene stays the animated one
(what is saved, what undo walks); what is drawn, measured and screenshot is scene_now(scene):
scene_at(scene, time) with this time's edits over it.

Time advances by wall time (the frame's dt), never by frames: a slow frame draws a coarser preview, it
does not slow the animation.

Edits follow the keyframe editors (Mandelbulber2, Blender): a value that no track drives is edited in the
Scene itself and holds at every time; a value a track drives (a keyed or periodic path, or the camera's
view once any of it is keyed) is edited here, at this time only: it is drawn until the time moves (then
it is dropped, and `dropped` says which) or set_key keys it. set_key keys, at this time, every path the
keys already drive, the edits, and the paths edited in the Scene since the last key ("touched"), so
"change it, set a key, move on, change it, set a key" animates anything that can be keyed.

Flight recording: while it records, time runs on (past the end, which grows to fit), the camera's view
is an edit that the explorer's controls fly, and each frame samples it; at the end the flight becomes the
camera keys of the recorded interval, smoothed (animation/flight.py).

Motion blur ([animation] shutter): the samples a still view accumulates are drawn at times spread over
the shutter's interval (sample_scene), so the view converges to the blurred frame at no extra cost.

Key edits, like all edits of the Scene, come back as a new Scene built through scene_from_dict, so the
file's validation and the undo stack see them like any edit.
"""

from __future__ import annotations

import math
from typing import Any, Callable

from ..animation.camera import VIEW
from ..animation.parse import MAX_DURATION
from ..animation.paths import PathProblem, read, resolve, write
from ..model.scene import Scene, SceneError, scene_from_dict
from ..playback import scene_at
from ..playback.flight import Sample, with_flight
from ..playback.shutter import offset

KEY_EPS = 1e-3  # seconds: a key this close to the current time is "the key at the current time"
NEW_DURATION = 10.0  # seconds: the animation a still scene gets when it is first keyed
NEW_FPS = 30.0


class Timeline:
    def __init__(self):
        self.time = 0.0
        self.playing = False
        self.loop = True
        self.edits: dict[str, Any] = {}  # driven paths edited at this time, not keyed yet
        self.touched: dict[str, None] = {}  # paths edited in the Scene since the last key (in order)
        self.dropped: list[str] = []  # the edits the last move of time let go, for the app to say
        self.flight: list[Sample] | None = None  # the samples of the flight being recorded
        self._shown: tuple[Scene, float, tuple, Scene] | None = None
        self._sampler: tuple[tuple | None, Callable[[int], Scene] | None] = (None, None)

    # --- the clock --------------------------------------------------------------------------------------

    def advance(self, scene: Scene, dt: float) -> None:
        """Move on by dt seconds of wall time while playing: at the end, wrap round (loop) or stop there.
        A flight being recorded runs on past the end, up to the longest animation."""
        if not self.playing or scene.animation is None:
            return
        duration = scene.animation.duration
        t = self.time + max(0.0, float(dt))
        if self.flight is not None:
            t = min(t, MAX_DURATION)
        elif t >= duration:
            if self.loop:
                t = t % duration
            else:
                t, self.playing = duration, False
        self._move(t)

    def play(self, scene: Scene, on: bool) -> None:
        """Start (from the start, when stopped at the end without looping) or pause."""
        if self.flight is not None:
            return  # a recording runs until it is stopped
        if on and scene.animation is not None and self.time >= scene.animation.duration and not self.loop:
            self._move(0.0)
        self.playing = bool(on) and scene.animation is not None
        if self.playing:
            self._move(self.time, drop=True)

    def seek(self, scene: Scene, t: float) -> None:
        duration = scene.animation.duration if scene.animation else 0.0
        self._move(min(max(float(t), 0.0), duration))

    def _move(self, t: float, drop: bool = False) -> None:
        """Go to time t; edits are dropped when the time changes (they were of the old time)."""
        if (t != self.time or drop) and self.edits and self.flight is None:
            self.dropped = list(self.edits)
            self.edits = {}
        self.time = t

    def forget(self) -> None:
        """After the Scene was replaced under the timeline (undo, open): its edits are of another scene."""
        self.edits, self.touched, self.dropped = {}, {}, []

    def scene_now(self, scene: Scene) -> Scene:
        """The plain scene at the current time, with its edits (the scene itself when it does not move)."""
        if scene.animation is None:
            return scene
        edits = tuple(self.edits.items())
        shown = self._shown
        if shown is None or shown[0] is not scene or shown[1] != self.time or shown[2] != edits:
            shown = self._shown = (scene, self.time, edits, _posed(scene, self.time, self.edits))
        return shown[3]

    def sample_scene(self, scene: Scene, sample: int) -> Scene:
        """The scene accumulated sample `sample` draws: with a shutter, the scene at its time in the
        shutter's interval around the current time (animation/shutter.py), so a still view converges to
        the motion-blurred frame; sample 0, previews, and a scene without a shutter: scene_now."""
        key = (scene, self.time, tuple(self.edits.items()))
        if self._sampler[0] != key:
            self._sampler = (key, self.sampler(scene))
        return self._sampler[1](sample)

    def sampler(self, scene: Scene) -> Callable[[int], Scene]:
        """sample_scene for the current time and edits, kept as they are now (for a screenshot that
        takes several frames while the time may move on)."""
        animation, shown, t, edits = scene.animation, self.scene_now(scene), self.time, dict(self.edits)
        if animation is None or animation.shutter == 0.0:
            return lambda sample: shown
        cache: dict[int, Scene] = {0: shown}

        def sample_scene(sample: int) -> Scene:
            if sample not in cache:
                cache[sample] = _posed(scene, t + animation.shutter / animation.fps * offset(sample), edits)
            return cache[sample]
        return sample_scene

    # --- edits ------------------------------------------------------------------------------------------

    def drives(self, scene: Scene, path: str) -> bool:
        """True when a track sets this path at every time, so an edit of it holds at this time only."""
        animation = scene.animation
        if animation is None:
            return False
        driven = set(animation.paths())
        if path in VIEW:
            return self.flight is not None or bool(driven.intersection(VIEW))
        return path in driven

    def edit(self, scene: Scene, path: str, value: Any) -> None:
        """Hold a driven path's new value at this time; a value that does not fit is a SceneError."""
        try:
            resolve(scene, path)
        except PathProblem as exc:
            raise SceneError(f"<edit>: {path}: {exc}") from None
        edits = {**self.edits, path: value}
        _posed(scene, self.time, edits)  # validated like a file: the error names the key
        self.edits = edits

    def state(self, scene: Scene, path: str) -> str | None:
        """How the panel marks a value (as keyframe editors colour theirs): "edited" (at this time, not
        keyed), "key" (a key at this time holds it), "driven" (a track sets it), or None."""
        if path in self.edits:
            return "edited"
        if not self.drives(scene, path):
            return None
        here = any(abs(key.time - self.time) <= KEY_EPS and path in key.values for key in scene.animation.keys)
        return "key" if here else "driven"

    def touch(self, path: str) -> None:
        """A path edited in the Scene itself: the next set_key keys it too."""
        self.touched[path] = None

    # --- keys -------------------------------------------------------------------------------------------

    def key_times(self, scene: Scene) -> list[float]:
        return sorted({key.time for key in scene.animation.keys}) if scene.animation else []

    def key_here(self, scene: Scene) -> bool:
        return any(abs(t - self.time) <= KEY_EPS for t in self.key_times(scene))

    def previous_key(self, scene: Scene) -> float | None:
        earlier = [t for t in self.key_times(scene) if t < self.time - KEY_EPS]
        return earlier[-1] if earlier else None

    def next_key(self, scene: Scene) -> float | None:
        later = [t for t in self.key_times(scene) if t > self.time + KEY_EPS]
        return later[0] if later else None

    def set_key(self, scene: Scene) -> Scene:
        """The scene with a key at the current time holding, as shown now, every path the keys drive,
        the edits and the touched paths (a still scene first gets an animation). A key here is replaced.

        A camera key is a view: when it keys a part of the view that the other camera keys do not (the
        target, once flown), those keys get it too, as their time shows it, so their views stay as they were."""
        shown = self.scene_now(scene)
        scene = animated(scene)
        animation = scene.animation
        periodic = {p.path for p in animation.periodic}
        wanted = [p for key in animation.keys for p in key.values] + list(self.edits) + list(self.touched)
        paths = [p for p in dict.fromkeys(wanted) if p not in periodic and _keyable(scene, p)] or list(VIEW)
        t = round(self.time, 4)
        data = scene.to_dict()
        keys = [k for k in data.get("keys", []) if abs(k["time"] - t) > KEY_EPS]
        keyed_view = {p for key in animation.keys for p in key.values if p in VIEW}
        completed = [p for p in paths if p in VIEW and p not in keyed_view]
        if keyed_view and completed:
            for entry in keys:
                if any(name in entry.get("camera", {}) for name in ("position", "target", "up")):
                    camera = scene_at(scene, entry["time"]).camera
                    entry["camera"].update({p.split(".")[1]: list(camera[p.split(".")[1]]) for p in completed})
        now = shown.to_dict()
        entry: dict[str, Any] = {"time": t}
        for path in paths:
            *tables, name = path.split(".")
            table = entry
            for part in tables:
                table = table.setdefault(part, {})
            table[name] = read(now, resolve(scene, path))
        keys.append(entry)
        data["keys"] = sorted(keys, key=lambda k: k["time"])
        keyed = scene_from_dict(data, "<set key>")
        self.time, self.edits, self.touched = t, {}, {}
        return keyed

    def delete_key(self, scene: Scene) -> Scene:
        """The scene without its key(s) at the current time; the scene itself when there is none."""
        if not self.key_here(scene):
            return scene
        data = scene.to_dict()
        data["keys"] = [k for k in data.get("keys", []) if abs(k["time"] - self.time) > KEY_EPS]
        if not data["keys"]:
            del data["keys"]
        self.edits = {}
        return scene_from_dict(data, "<delete key>")

    # --- flight recording -------------------------------------------------------------------------------

    @property
    def recording(self) -> bool:
        return self.flight is not None

    def start_flight(self, scene: Scene) -> Scene:
        """Start recording at the current time, from the view shown; a still scene gets an animation."""
        camera = self.scene_now(scene).camera
        scene = animated(scene)
        self.flight, self.playing = [], True
        self.edits = {**self.edits, **{path: camera[path.split(".")[1]] for path in VIEW}}
        self.sample(scene)
        return scene

    def sample(self, scene: Scene) -> None:
        """Take this frame's view into the flight."""
        if self.flight is None:
            return
        camera = self.scene_now(scene).camera
        if not self.flight or self.time > self.flight[-1].t:
            self.flight.append(Sample(self.time, tuple(camera["position"]), tuple(camera["target"]),
                                      tuple(camera["up"])))

    def stop_flight(self, scene: Scene) -> tuple[Scene, int]:
        """Stop recording: the scene with the flight as its camera keys over the recorded interval (and
        its duration grown to fit), and how many keys that made. Too short a flight is a SceneError."""
        samples, self.flight, self.playing = self.flight or [], None, False
        self.edits = {p: v for p, v in self.edits.items() if p not in VIEW}
        flown = with_flight(scene, samples)
        self.time = min(self.time, flown.animation.duration)
        made = sum(1 for key in flown.animation.keys if "camera.position" in key.values
                   and samples[0].t - KEY_EPS <= key.time <= samples[-1].t + KEY_EPS)
        return flown, made


def animated(scene: Scene) -> Scene:
    """The scene itself when it moves; a still one with a NEW_DURATION animation and no keys yet."""
    if scene.animation is not None:
        return scene
    data = scene.to_dict()
    data["animation"] = {"duration": NEW_DURATION, "fps": NEW_FPS}
    return scene_from_dict(data, "<animate>")


def _keyable(scene: Scene, path: str) -> bool:
    try:
        resolve(scene, path)
    except PathProblem:  # compiled into the shader or a renderer setting: an edit of the Scene, not a key
        return False
    return True


def _posed(scene: Scene, t: float, edits: dict[str, Any]) -> Scene:
    """scene_at(scene, t) with `edits` written over it, validated like a file."""
    plain = scene_at(scene, t if math.isfinite(t) else 0.0)
    if not edits:
        return plain
    data = plain.to_dict()
    for path, value in edits.items():
        write(data, resolve(scene, path), value)
    return scene_from_dict(data, "<edit>")
