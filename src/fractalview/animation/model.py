"""An animation as a value: its timing, its keys, its periodic tracks, and how each track is shaped.

Validated by parse.py; immutable and hashable like the Scene that holds it, and written back to the plain
tables of a scene file by to_dict() ([animation] and [[keys]]).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Mapping

from ..model.tables import ReadOnly
from .curves import Setting

SETTINGS = ("interpolation", "ease")


@dataclass(frozen=True)
class Key:
    """One [[keys]] table: its time, its values by dotted path, and its own setting (None: not given)."""

    time: float
    values: Mapping[str, Any]  # "params.power" -> 6.0, "camera.position" -> (x, y, z), ...
    interpolation: str | None = None
    ease: str | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "values", ReadOnly(self.values))

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"time": self.time}
        out.update({name: getattr(self, name) for name in SETTINGS if getattr(self, name) is not None})
        for path, value in self.values.items():
            *tables, key = path.split(".")
            table = out
            for name in tables:
                table = table.setdefault(name, {})
            table[key] = list(value) if isinstance(value, tuple) else value
        return out


@dataclass(frozen=True)
class Periodic:
    """An endless track: min + (max - min) * wave(t / period + phase), for any t."""

    path: str
    shape: str  # sine | triangle
    period: float
    min: Any  # a number, or for a vec3 a tuple of 3
    max: Any
    phase: Any = 0.0  # in periods; for a vec3 a tuple of 3

    def to_dict(self) -> dict[str, Any]:
        return {"path": self.path, "shape": self.shape, "period": self.period,
                **{name: list(v) if isinstance(v, tuple) else v
                   for name, v in (("min", self.min), ("max", self.max), ("phase", self.phase))}}


@dataclass(frozen=True)
class Animation:
    duration: float  # seconds
    fps: float
    keys: tuple[Key, ...] = ()
    interpolation: str = "smooth"  # every track's, unless its own or a key's says otherwise
    ease: str = "none"
    tracks: Mapping[str, Mapping[str, str]] = field(default_factory=dict)  # path -> its own settings
    periodic: tuple[Periodic, ...] = ()
    constant_speed: bool = False  # the camera's positions reparameterised by arc length
    shutter: float = 0.0  # the fraction of a frame's 1 / fps the shutter is open: motion blur (shutter.py)

    def __post_init__(self) -> None:
        object.__setattr__(self, "keys", tuple(self.keys))
        object.__setattr__(self, "periodic", tuple(self.periodic))
        object.__setattr__(self, "tracks", ReadOnly({p: ReadOnly(s) for p, s in self.tracks.items()}))

    @property
    def frame_count(self) -> int:
        """duration * fps frames, at t = i / fps (the last one before the end: a loop does not repeat it)."""
        return max(1, math.ceil(self.duration * self.fps - 1e-9))

    def frame_times(self) -> list[float]:
        return [i / self.fps for i in range(self.frame_count)]

    def paths(self) -> list[str]:
        """Every keyed path, in the order of first appearance, then the periodic ones."""
        keyed = dict.fromkeys(path for key in self.keys for path in key.values)
        return list(keyed) + [p.path for p in self.periodic]

    def setting(self, key: Key, *tracks: str) -> Setting:
        """(interpolation, ease) of the segment after `key` on a track: each is the key's own, else the
        first of `tracks` that sets it in [animation.tracks], else the animation's."""
        def look(name: str) -> str:
            if getattr(key, name) is not None:
                return getattr(key, name)
            given = next((self.tracks[t][name] for t in tracks if t in self.tracks and name in self.tracks[t]), None)
            return given if given is not None else getattr(self, name)
        return look("interpolation"), look("ease")

    def track(self, path: str) -> list[tuple[int, Key]]:
        """The keys of one path, with their indices in [[keys]], in time order."""
        return [(i, key) for i, key in enumerate(self.keys) if path in key.values]

    def to_dict(self) -> dict[str, Any]:
        table: dict[str, Any] = {"duration": self.duration, "fps": self.fps,
                                 "interpolation": self.interpolation, "ease": self.ease}
        if self.shutter:  # 0, no blur, is left out: files written before shutter existed read the same
            table["shutter"] = self.shutter
        if self.constant_speed:
            table["camera_path"] = {"constant_speed": True}
        if self.tracks:
            table["tracks"] = {path: dict(settings) for path, settings in self.tracks.items()}
        if self.periodic:
            table["periodic"] = [p.to_dict() for p in self.periodic]
        return {"animation": table, **({"keys": [key.to_dict() for key in self.keys]} if self.keys else {})}
