"""Named views, kept per fractal in a small TOML file so they outlive the session. A bookmark holds the
camera and the whole scene it was taken in (parameters, effects, colouring...), as plain data checked
when it is gone to (a shader edited since may have dropped a parameter: that bookmark fails alone); a
bookmark from an older file holds the camera only and still loads, going to its view alone.

The file is $FRACTALVIEW_BOOKMARKS, else $XDG_DATA_HOME/fractalview/bookmarks.toml
(~/.local/share/fractalview/bookmarks.toml). A file that cannot be read or written costs the bookmarks
their persistence, never the session: the problem is reported and the list lives in memory. A file
that is there but cannot be read is never written over: it may hold views worth more than this session's.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

from ..formats import toml_text
from ..formats.files import write_atomically
from ..messages import shown_name
from ..model.scene import SceneError, checked_camera
from ..model.sections import CAMERA

CAMERA_KEYS = tuple(p.key for p in CAMERA.params)
LARGEST_FILE = 1 << 20  # bytes; a thousand views take about 200 kB


@dataclass(frozen=True)
class Bookmark:
    name: str
    fractal: str
    camera: Mapping[str, Any]
    scene: Mapping[str, Any] | None = None  # Scene.to_dict(); None in a bookmark of the camera only

    def to_dict(self) -> dict[str, Any]:
        scene = {"scene": self.scene} if self.scene is not None else {}
        return {"name": self.name, "fractal": self.fractal,
                "camera": {k: list(v) if isinstance(v, tuple) else v for k, v in self.camera.items()}, **scene}


class Bookmarks:
    def __init__(self, path: Path | None):
        self.path = path
        self.items: list[Bookmark] = []
        self.problem = ""
        self._load()

    def for_fractal(self, fractal: str) -> list[Bookmark]:
        return [b for b in self.items if b.fractal == fractal]

    def add(self, name: str, fractal: str, camera: Mapping[str, Any],
            scene: Mapping[str, Any] | None = None) -> Bookmark:
        """Save a view (and the scene, as Scene.to_dict() gives it); one of the same name for this
        fractal is replaced."""
        name = name.strip() or self.next_name(fractal)
        mark = Bookmark(name, fractal, {k: camera[k] for k in CAMERA_KEYS}, scene)
        self.items = [b for b in self.items if not (b.fractal == fractal and b.name == name)] + [mark]
        self._save()
        return mark

    def remove(self, mark: Bookmark) -> None:
        self.items = [b for b in self.items if b != mark]
        self._save()

    def next_name(self, fractal: str) -> str:
        taken = {b.name for b in self.for_fractal(fractal)}
        n = 1
        while f"view {n}" in taken:
            n += 1
        return f"view {n}"

    def _load(self) -> None:
        if self.path is None or not self.path.exists():
            return
        try:
            self.items = _read(self.path)
        except (OSError, SceneError) as exc:
            self.problem = f"{self.path}: bookmarks not read ({getattr(exc, 'strerror', None) or exc}); " \
                           "the file is left as it is"
            self.path = None  # kept in memory only, so that the file is not written over

    def _save(self) -> None:
        if self.path is None:
            return
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            text = toml_text.dumps({"bookmark": [b.to_dict() for b in self.items]})
            write_atomically(self.path, text.encode(), overwrite=True)
            self.problem = ""
        except Exception as exc:  # an unwritable file must not end the session
            self.problem = f"{self.path}: bookmarks not saved ({exc})"


def _read(path: Path) -> list[Bookmark]:
    """The bookmarks in a file, or a SceneError in one line for the first thing wrong with it."""
    with open(path, "rb") as handle:
        raw = handle.read(LARGEST_FILE + 1)
    if len(raw) > LARGEST_FILE:
        raise SceneError(f"larger than {LARGEST_FILE >> 20} MB")
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except UnicodeDecodeError:
        raise SceneError("not UTF-8 text") from None
    except (tomllib.TOMLDecodeError, RecursionError, ValueError) as exc:
        raise SceneError(f"malformed TOML: {str(exc).splitlines()[0][:200]}") from None
    entries = data.get("bookmark", [])
    if not isinstance(entries, list):
        raise SceneError("bookmark: expected an array of tables ([[bookmark]])")
    marks = []
    for n, entry in enumerate(entries, start=1):
        where = f"bookmark {n}"
        if not isinstance(entry, dict):
            raise SceneError(f"{where}: expected a table")
        name, fractal = entry.get("name"), entry.get("fractal")
        if not isinstance(name, str) or not name.isprintable() or not 0 < len(name) <= 200:
            raise SceneError(f"{where}: name: expected a line of text, got {shown_name(name)}")
        if not isinstance(fractal, str):
            raise SceneError(f"{where}: fractal: expected a fractal's name, got {shown_name(fractal)}")
        scene = entry.get("scene")
        if scene is not None and not isinstance(scene, dict):
            raise SceneError(f"{where}: scene: expected a table of the scene, got {shown_name(scene)}")
        marks.append(Bookmark(name, fractal, checked_camera(entry.get("camera", {}), where), scene))
    return marks

