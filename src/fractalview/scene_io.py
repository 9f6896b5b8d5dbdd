"""Scenes on disk: TOML files, and PNGs that carry their scene in a text chunk."""

from __future__ import annotations

import io
import os
import tomllib
from pathlib import Path

import tomli_w

from .files import write_atomically
from .scene import Scene, SceneError, scene_from_dict

PNG_SCENE_KEY = "fractalview-scene"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def scene_to_toml(scene: Scene) -> str:
    return tomli_w.dumps(scene.to_dict())


def scene_from_toml(text: str, source: str) -> Scene:
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SceneError(f"{source}: malformed TOML: {exc}") from None
    return scene_from_dict(data, source)


def load_scene(path: str | os.PathLike) -> Scene:
    """A Scene from a .toml scene file or from a PNG that fractalview wrote."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise SceneError(f"{path}: no such file") from None
    except OSError as exc:
        raise SceneError(f"{path}: cannot read: {exc.strerror}") from None
    if raw.startswith(PNG_SIGNATURE):
        return scene_from_toml(_png_scene_text(raw, path), f"{path} (embedded scene)")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise SceneError(f"{path}: not a TOML scene or a fractalview PNG") from None
    return scene_from_toml(text, str(path))


def save_scene(scene: Scene, path: str | os.PathLike, overwrite: bool = False) -> Path:
    return write_atomically(path, scene_to_toml(scene).encode(), overwrite)


def _png_scene_text(raw: bytes, path: Path) -> str:
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(io.BytesIO(raw)) as image:
            text = getattr(image, "text", {}).get(PNG_SCENE_KEY)
    except (UnidentifiedImageError, OSError, SyntaxError) as exc:
        raise SceneError(f"{path}: unreadable PNG: {exc}") from None
    if text is None:
        raise SceneError(f"{path}: this PNG carries no fractalview scene")
    return text
