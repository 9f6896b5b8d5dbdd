"""Watching shaders/ and the user's folders of formulas (paths.formula_roots) while the explorer runs:
an edited file is picked up at once, and a new one (`fractalview new`) joins the panel's lists.

The watcher polls modification times (cheap: a few dozen files, twice a second). When something
changed, the changed files' declarations are parsed first: if one is malformed, the catalog is left as
it was (so the panel and the last good program keep working) and the problem, shaders/FILE:LINE, is
reported. Otherwise catalog.reload() forgets what was parsed and the caller re-validates the scene and
recompiles; a compile error then comes back from Programs with its file and line.
"""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any

from ..library import catalog
from ..library.declarations import DeclarationError, parse_unit
from ..library.paths import formula_roots, shaders_dir
from ..model.scene import Scene, SceneError, scene_from_dict
from ..model.sections import SHADER_SECTIONS, section_params

KINDS = {"fractals": "fractal", "effects": "effect"}
USER_KINDS = {"fractals": "fractal", "shapes": "shape"}


def watched_folders() -> list[Path]:
    """shaders/, and each user folder's fractals/ and shapes/ (there or not yet: `new` makes them)."""
    return [shaders_dir()] + [root / folder for root in formula_roots() for folder in catalog.USER_FOLDERS]


class ShaderWatcher:
    def __init__(self, folder: Path | None = None, interval_s: float = 0.5):
        """folder: the one folder to watch (default: watched_folders())."""
        self.folders = [Path(folder)] if folder else watched_folders()
        self.interval_s = interval_s
        self._seen = self._snapshot()
        self._next_poll = 0.0

    def _snapshot(self) -> dict[str, tuple[float, int]]:
        """Every .glsl file's (mtime, size), by scandir: a sleeping window looks twice a second, and
        Path.rglob with a stat a file took 2.5 ms for the 76 shipped files."""
        found = {}
        folders = [str(folder) for folder in self.folders]
        while folders:
            try:
                entries = list(os.scandir(folders.pop()))
            except OSError:  # not there (yet), or gone
                continue
            for entry in entries:
                try:
                    if entry.is_dir(follow_symlinks=False):  # a link to a folder above would loop
                        folders.append(entry.path)
                    elif entry.name.endswith(".glsl"):
                        st = entry.stat()
                        found[entry.path] = (st.st_mtime, st.st_size)
                except OSError:
                    continue
        return found

    def changed(self, now: float | None = None) -> list[Path]:
        """Files added, edited or removed since the last call (polled at most every interval_s)."""
        now = time.monotonic() if now is None else now
        if now < self._next_poll:
            return []
        self._next_poll = now + self.interval_s
        current = self._snapshot()
        paths = sorted(Path(p) for p in set(current) | set(self._seen) if current.get(p) != self._seen.get(p))
        self._seen = current
        return paths


def check_declarations(paths: list[Path], folder: Path | None = None) -> str:
    """Parse the declarations of changed files as the catalog would; the first problem, or ''."""
    folder = Path(folder or shaders_dir())
    for path in paths:
        if not path.exists():
            continue
        if not path.is_relative_to(folder):  # a user's formula: fractals/ or shapes/ of one of their folders
            try:
                parse_unit(path.read_text(), USER_KINDS[path.parent.name], path.stem, str(path.resolve()))
            except (DeclarationError, KeyError, UnicodeDecodeError, OSError) as exc:
                return str(exc) or f"{path}: cannot read its declarations"
            continue
        relative = path.relative_to(folder)
        try:
            text = path.read_text()
            kind = KINDS.get(relative.parts[0])
            if kind:
                parse_unit(text, kind, path.stem, relative.as_posix())
            else:
                for line in text.splitlines():
                    if line.lstrip().startswith("// @section"):
                        parse_unit(text, "section", line.split()[2], relative.as_posix())
                        break
        except (DeclarationError, IndexError, UnicodeDecodeError, OSError) as exc:
            return str(exc) or f"shaders/{relative}: cannot read its declarations"
    return ""


def reload(paths: list[Path], scene: Scene) -> tuple[Scene, str]:
    """Re-read the catalog after `paths` changed and fit the scene to the new declarations: values of
    parameters that vanished are dropped, new ones take their defaults. Returns (scene, problem)."""
    problem = check_declarations(paths)
    if problem:
        return scene, problem
    catalog.reload()
    try:
        return scene_from_dict(_fit(scene.to_dict()), "<reloaded shaders>"), ""
    except (SceneError, DeclarationError, KeyError) as exc:
        return scene, str(exc)


def _fit(data: dict[str, Any]) -> dict[str, Any]:
    fractal = catalog.fractals().get(data["fractal"])
    if fractal is not None:
        data["params"] = _known(data["params"], fractal.params)
    for name in SHADER_SECTIONS:
        if name in catalog.sections():
            data[name] = _known(data[name], section_params(name))
    effects = catalog.effects()
    data["effects"] = {name: _known(values, effects[name].params)
                       for name, values in data["effects"].items() if name in effects}
    return data


def _known(values: dict[str, Any], params) -> dict[str, Any]:
    keys = {p.key for p in params}
    return {k: v for k, v in values.items() if k in keys}
