"""Named camera views, kept per fractal in a small TOML file so they outlive the session.

The file is $FRACTALVIEW_BOOKMARKS, else $XDG_DATA_HOME/fractalview/bookmarks.toml
(~/.local/share/fractalview/bookmarks.toml). A file that cannot be read or written costs the bookmarks
their persistence, never the session: the problem is reported and the list lives in memory.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

import tomli_w

from ..files import write_atomically
from ..scene import CAMERA
from ..declarations import ValueProblem

CAMERA_KEYS = tuple(p.key for p in CAMERA.params)


@dataclass(frozen=True)
class Bookmark:
    name: str
    fractal: str
    camera: Mapping[str, Any]

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "fractal": self.fractal,
                "camera": {k: list(v) if isinstance(v, tuple) else v for k, v in self.camera.items()}}


class Bookmarks:
    def __init__(self, path: Path | None):
        self.path = path
        self.items: list[Bookmark] = []
        self.problem = ""
        self._load()

    def for_fractal(self, fractal: str) -> list[Bookmark]:
        return [b for b in self.items if b.fractal == fractal]

    def add(self, name: str, fractal: str, camera: Mapping[str, Any]) -> Bookmark:
        """Save a view; a bookmark of the same name for this fractal is replaced."""
        name = name.strip() or self.next_name(fractal)
        mark = Bookmark(name, fractal, {k: camera[k] for k in CAMERA_KEYS})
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
            data = tomllib.loads(self.path.read_text())
            for entry in data.get("bookmark", []):
                camera = {p.key: p.check(entry["camera"][p.key]) for p in CAMERA.params}
                self.items.append(Bookmark(str(entry["name"]), str(entry["fractal"]), camera))
        except (OSError, tomllib.TOMLDecodeError, KeyError, TypeError, ValueProblem) as exc:
            self.problem = f"{self.path}: bookmarks not read ({exc})"

    def _save(self) -> None:
        if self.path is None:
            return
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            text = tomli_w.dumps({"bookmark": [b.to_dict() for b in self.items]})
            write_atomically(self.path, text.encode(), overwrite=True)
            self.problem = ""
        except Exception as exc:  # an unwritable file must not end the session
            self.problem = f"{self.path}: bookmarks not saved ({exc})"
