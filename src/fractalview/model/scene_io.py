"""Scenes on disk: TOML files, and PNGs, EXRs and TIFFs that carry their scene (a text chunk, a header
attribute, the description).

Whatever the path names (a hostile PNG or EXR, /dev/zero, a pipe, bytes that are not text), loading it
either gives a Scene or raises SceneError in one line, and costs bounded time and memory: a scene is at most
MAX_SCENE bytes, and an image's pixels are never decoded (png_text walks a PNG's chunks, exr_text an
EXR's header, tiff_text a TIFF's directory).
"""

from __future__ import annotations

import os
import stat
import tomllib
from pathlib import Path
from typing import BinaryIO

import tomli_w

from ..formats import exr_text, png_text, tiff_text, toml_text
from ..formats.files import write_atomically
from ..messages import shown_source
from .scene import Scene, SceneError, scene_from_dict

PNG_SCENE_KEY = "fractalview-scene"
PNG_SIGNATURE = png_text.SIGNATURE
EXR_SCENE_KEY = "fractalview.model.scene"  # a string attribute of the EXR header (exr_io writes it)
MAX_SCENE = png_text.MAX_TEXT  # a scene is a few KB; one limit for a file and for an embedded scene


def scene_to_toml(scene: Scene) -> str:
    return toml_text.dumps(scene.to_dict())


def embedded_scene_text(scene: Scene) -> str:
    """The scene as a picture carries it: with the source of each of the user's formulas it uses
    (formula_embed.py), so that the picture reopens where those files are not."""
    from ..formulas.embed import KEY, carried

    formulas = carried(scene)
    text = scene_to_toml(scene)
    return text + "\n" + tomli_w.dumps({KEY: formulas}, multiline_strings=True) if formulas else text


def scene_from_toml(text: str, source: str, scene_file: Path | None = None) -> Scene:
    """A Scene from TOML; a [formulas] table (a picture's) is taken first (formula_embed.take), and a
    scene file's formulas named by their paths are found from its folder (scene_formulas.resolve)."""
    from ..formulas.embed import take
    from .scene_formulas import resolve

    try:
        data = tomllib.loads(text)
    except ValueError as exc:  # TOMLDecodeError, and int() refusing a number of more than 4300 digits
        raise SceneError(f"{source}: malformed TOML: {exc}") from None
    except RecursionError:  # tomllib recurses once a level: a few hundred nested [ or { are enough
        raise SceneError(f"{source}: nesting too deep") from None
    except MemoryError:
        raise SceneError(f"{source}: too large to parse") from None
    if scene_file is not None:
        data = resolve(data, scene_file)
    return scene_from_dict(take(data, source), source)


def load_scene(path: str | os.PathLike) -> Scene:
    """A Scene from a .toml scene file or from a PNG, EXR or TIFF that fractalview wrote.

    Any file will do, and so will a pipe or a device (/dev/stdin): a stream is read only as far as a
    scene can go, so /dev/zero is refused, not read until memory runs out.
    """
    path = Path(path)
    with _opened(path) as handle:
        try:
            regular = stat.S_ISREG(os.fstat(handle.fileno()).st_mode)
            head = handle.read(len(PNG_SIGNATURE))
            if head == PNG_SIGNATURE:
                size = os.fstat(handle.fileno()).st_size if regular else None
                return scene_from_toml(_png_scene_text(handle, size, path), f"{path} (embedded scene)")
            if head[:len(exr_text.MAGIC)] == exr_text.MAGIC:
                size = os.fstat(handle.fileno()).st_size if regular else None
                return scene_from_toml(_exr_scene_text(handle, head, size, path), f"{path} (embedded scene)")
            if head[:4] in tiff_text.MAGICS:
                size = os.fstat(handle.fileno()).st_size if regular else None
                return scene_from_toml(_tiff_scene_text(handle, size, path), f"{path} (embedded scene)")
            raw = head + handle.read(MAX_SCENE + 1 - len(head))
        except OSError as exc:
            raise SceneError(f"{shown_source(path)}: cannot read: {exc.strerror or exc}") from None
    if len(raw) > MAX_SCENE:
        raise SceneError(f"{shown_source(path)}: larger than {MAX_SCENE >> 20} MB; not a scene")
    try:
        text = raw.decode("utf-8-sig")  # a byte-order mark (Windows editors write one) is not TOML
    except UnicodeDecodeError:
        raise SceneError(f"{shown_source(path)}: not a TOML scene or a fractalview PNG, EXR or TIFF") from None
    return scene_from_toml(text, str(path), path)


def save_scene(scene: Scene, path: str | os.PathLike, overwrite: bool = False) -> Path:
    """Write the scene as TOML; a formula it named by a path is named so again, from path's folder."""
    from .scene_formulas import relink

    return write_atomically(path, toml_text.dumps(relink(scene.to_dict(), Path(path))).encode(), overwrite)


def _opened(path: Path) -> BinaryIO:
    try:
        return open(path, "rb")
    except FileNotFoundError:
        raise SceneError(f"{shown_source(path)}: no such file") from None
    except IsADirectoryError:
        raise SceneError(f"{shown_source(path)}: is a folder, not a scene") from None
    except ValueError:  # a NUL in the name: no file can have it
        raise SceneError(f"{shown_source(path)}: a file name cannot hold a NUL character") from None
    except OSError as exc:
        raise SceneError(f"{shown_source(path)}: cannot read: {exc.strerror or exc}") from None


def _png_scene_text(handle: BinaryIO, size: int | None, path: Path) -> str:
    try:
        text = png_text.find_text(handle, PNG_SCENE_KEY, size)
    except png_text.PngTextError as exc:
        raise SceneError(f"{shown_source(path)}: unreadable PNG: {exc}") from None
    if text is None:
        raise SceneError(f"{shown_source(path)}: this PNG carries no fractalview scene")
    return text


def _tiff_scene_text(handle: BinaryIO, size: int | None, path: Path) -> str:
    try:
        text = tiff_text.find_scene(handle, size)
    except tiff_text.TiffTextError as exc:
        raise SceneError(f"{shown_source(path)}: unreadable TIFF: {exc}") from None
    if text is None:
        raise SceneError(f"{shown_source(path)}: this TIFF carries no fractalview scene")
    return text


def _exr_scene_text(handle: BinaryIO, head: bytes, size: int | None, path: Path) -> str:
    """head: what was read of the file already, the magic number and what follows it."""
    try:
        text = exr_text.find_string(handle, EXR_SCENE_KEY, size, head[len(exr_text.MAGIC):])
    except exr_text.ExrTextError as exc:
        raise SceneError(f"{shown_source(path)}: unreadable EXR: {exc}") from None
    if text is None:
        raise SceneError(f"{shown_source(path)}: this EXR carries no fractalview scene")
    return text
