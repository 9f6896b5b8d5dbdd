"""The scenes opened lately, newest first, kept in a small TOML file so they outlive the session.

The file is $FRACTALVIEW_RECENT, else $XDG_STATE_HOME/fractalview/recent.toml
(~/.local/state/fractalview/recent.toml). It is a convenience, not the user's work: a file that is
missing, unreadable or malformed gives an empty list (and is written afresh at the next open), and
one that cannot be written leaves the list in memory. Neither is reported as a problem."""

from __future__ import annotations

import os
import tomllib
from pathlib import Path

import tomli_w

from ..formats.files import write_atomically

LIMIT = 10
LARGEST_FILE = 64 << 10  # bytes; ten paths take well under 10 kB


class RecentFiles:
    def __init__(self, path: Path | None, limit: int = LIMIT):
        self.path = path
        self.limit = limit
        self.items: list[str] = _read(path)[:limit] if path is not None else []

    def add(self, opened: str | os.PathLike) -> None:
        """Put a file first (absolute, so it opens from any folder), once, within the limit; save."""
        name = str(Path(opened).expanduser().absolute())
        self.items = [name] + [item for item in self.items if item != name][:self.limit - 1]
        self._save()

    def existing(self) -> list[Path]:
        """The files that are still there, newest first (a moved or deleted one is skipped, not removed)."""
        return [Path(item) for item in self.items if Path(item).is_file()]

    def _save(self) -> None:
        if self.path is None:
            return
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            write_atomically(self.path, tomli_w.dumps({"files": self.items}).encode(), overwrite=True)
        except Exception:  # a list of recent files is not worth a message, let alone the session
            pass


def _read(path: Path) -> list[str]:
    """The paths in the file, or [] for anything wrong with it."""
    try:
        with open(path, "rb") as handle:
            raw = handle.read(LARGEST_FILE + 1)
        if len(raw) > LARGEST_FILE:
            return []
        files = tomllib.loads(raw.decode("utf-8")).get("files", [])
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError, RecursionError, ValueError):
        return []
    if not isinstance(files, list):
        return []
    seen: list[str] = []
    for item in files:
        if isinstance(item, str) and item and item.isprintable() and item not in seen:
            seen.append(item)
    return seen
