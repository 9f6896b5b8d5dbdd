"""The explorer's clock for a scene with an [animation] table: the current time, whether it plays, and
the scene drawn at that time. The app's Scene stays the animated one (what is saved, what undo walks);
what is drawn, measured and screenshot is scene_now(scene) = scene_at(scene, time).

Time advances by wall time (the frame's dt), never by frames: a slow frame draws a coarser preview, it
does not slow the animation. Key edits (set_key, delete_key) give back a new Scene built through
scene_from_dict, so the file's validation and the undo stack see them like any edit.
"""

from __future__ import annotations

from typing import Any

from ..animation import scene_at
from ..animation.camera import VIEW
from ..animation.paths import Place, resolve
from ..scene import Scene, SceneError, object_entry, scene_from_dict

KEY_EPS = 1e-3  # seconds: a key this close to the current time is "the key at the current time"


class Timeline:
    def __init__(self):
        self.time = 0.0
        self.playing = False
        self.loop = True
        self._shown: tuple[Scene, float, Scene] | None = None

    # --- the clock --------------------------------------------------------------------------------------

    def advance(self, scene: Scene, dt: float) -> None:
        """Move on by dt seconds of wall time while playing: at the end, wrap round (loop) or stop there."""
        if not self.playing or scene.animation is None:
            return
        duration = scene.animation.duration
        t = self.time + max(0.0, float(dt))
        if t >= duration:
            if self.loop:
                t = t % duration
            else:
                t, self.playing = duration, False
        self.time = t

    def play(self, scene: Scene, on: bool) -> None:
        """Start (from the start, when stopped at the end without looping) or pause."""
        if on and scene.animation is not None and self.time >= scene.animation.duration and not self.loop:
            self.time = 0.0
        self.playing = bool(on) and scene.animation is not None

    def seek(self, scene: Scene, t: float) -> None:
        duration = scene.animation.duration if scene.animation else 0.0
        self.time = min(max(float(t), 0.0), duration)

    def scene_now(self, scene: Scene) -> Scene:
        """The plain scene at the current time (the scene itself when it does not move); one per (scene, t)."""
        if scene.animation is None:
            return scene
        shown = self._shown
        if shown is None or shown[0] is not scene or shown[1] != self.time:
            shown = self._shown = (scene, self.time, scene_at(scene, self.time))
        return shown[2]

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
        """The scene with a key at the current time holding, for every path its keys already drive, the
        value shown now (the scene at this time). A key already here is replaced."""
        animation = scene.animation
        if animation is None:
            raise SceneError("<timeline>: this scene does not move (a file adds an [animation] table)")
        periodic = {p.path for p in animation.periodic}
        paths = [p for p in dict.fromkeys(p for key in animation.keys for p in key.values) if p not in periodic]
        if not paths:
            paths = list(VIEW[:1])  # a scene with no keys yet: start with the camera's position
        now = self.scene_now(scene).to_dict()
        values = {path: read(now, resolve(scene, path)) for path in paths}
        t = round(self.time, 4)
        data = scene.to_dict()
        keys = [k for k in data.get("keys", []) if abs(k["time"] - t) > KEY_EPS]
        entry: dict[str, Any] = {"time": t}
        for path, value in values.items():
            *tables, name = path.split(".")
            table = entry
            for part in tables:
                table = table.setdefault(part, {})
            table[name] = value
        keys.append(entry)
        data["keys"] = sorted(keys, key=lambda k: k["time"])
        self.time = t
        return scene_from_dict(data, "<set key>")

    def delete_key(self, scene: Scene) -> Scene:
        """The scene without its key(s) at the current time; the scene itself when there is none."""
        if not self.key_here(scene):
            return scene
        data = scene.to_dict()
        data["keys"] = [k for k in data.get("keys", []) if abs(k["time"] - self.time) > KEY_EPS]
        if not data["keys"]:
            del data["keys"]
        return scene_from_dict(data, "<delete key>")


def read(data: dict[str, Any], place: Place) -> Any:
    """The value at a resolved path in Scene.to_dict()'s data (paths.write's reverse)."""
    section = place.section
    if section.startswith("effects."):
        table = data["effects"][section[len("effects."):]]
    elif section.startswith("hybrid.slots["):
        index = int(section[len("hybrid.slots["):section.index("]")])
        table = data["hybrid"]["slots"][index].get("params", {})
    elif section.startswith("objects["):
        steps = section.split(".")
        last = steps[-1]
        modifier = last.startswith(("deform[", "domain["))
        if last in ("params", "transform", "material") or modifier:
            steps.pop()
        else:
            last = ""
        node = object_entry(data, steps, section)
        if modifier:
            kind, index = last[:-1].split("[")
            table = node[kind][int(index)]
        else:
            table = node.get(last, {}) if last else node
    else:
        table = data[section]
    return table.get(place.key, place.param.default)
