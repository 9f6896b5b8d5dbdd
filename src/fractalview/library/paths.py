"""Where the shader library, the bundled scenes and the palettes are, in a checkout and in an installed wheel."""

from __future__ import annotations

import os
from functools import cache
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent.parent  # the fractalview package: this file is in library/


def _find(folder: str) -> Path:
    # A checkout (or editable install) keeps them at the repository's top; a wheel inside the package.
    for candidate in (_PACKAGE.parent.parent / folder, _PACKAGE / folder):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"fractalview cannot find its {folder}/ folder (looked beside and inside {_PACKAGE})")


@cache
def shaders_dir() -> Path:
    return _find("shaders")


@cache
def scenes_dir() -> Path:
    return _find("scenes")


@cache
def palettes_dir() -> Path:
    return _find("palettes")


def default_scene() -> Path:
    return scenes_dir() / "mandelbulb.toml"


_session_roots: list[Path] = []  # formulas a picture carried, allowed for this process (formula_embed)


def formula_roots(env: dict[str, str] | None = None) -> tuple[Path, ...]:
    """Folders of the user's own formulas, each laid out as shaders/ is for them (fractals/, shapes/):
    $XDG_DATA_HOME/fractalview (~/.local/share/fractalview), each folder of FRACTALVIEW_PATH, then the
    session's (formulas opened from pictures)."""
    env = os.environ if env is None else env
    data_home = Path(env.get("XDG_DATA_HOME") or Path.home() / ".local" / "share")
    extra = [Path(p).expanduser() for p in env.get("FRACTALVIEW_PATH", "").split(os.pathsep) if p.strip()]
    return (data_home / "fractalview", *extra, *_session_roots)


def add_session_root(root: Path) -> None:
    if root not in _session_roots:
        _session_roots.append(root)


def forget_session_roots() -> None:
    _session_roots.clear()

