"""PNG output: 8-bit sRGB pixels with the scene embedded, written atomically."""

from __future__ import annotations

import io
import os
from pathlib import Path
from typing import Mapping

import numpy as np
from PIL import Image, PngImagePlugin

from .files import write_atomically
from .scene import Scene
from .scene_io import PNG_SCENE_KEY, scene_to_toml


COMPRESSION = 3  # zlib level: at 1280x720, 36 ms against level 6's 63 ms, for a file 3% larger


def to_8bit(colour: np.ndarray) -> np.ndarray:
    """Float sRGB in [0, 1] as 8-bit; pixels already 8-bit (a farm's) as they are."""
    if colour.dtype == np.uint8:
        return colour
    return (np.clip(np.nan_to_num(colour), 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def png_bytes(colour: np.ndarray, scene: Scene | None = None, texts: Mapping[str, str] | None = None) -> bytes:
    """texts: more text chunks by keyword (animate's motion blur record)."""
    info = PngImagePlugin.PngInfo()
    if scene is not None:
        info.add_itxt(PNG_SCENE_KEY, scene_to_toml(scene))
    for keyword, text in (texts or {}).items():
        info.add_itxt(keyword, text)
    buffer = io.BytesIO()
    Image.fromarray(to_8bit(colour), "RGB").save(buffer, format="PNG", pnginfo=info, compress_level=COMPRESSION)
    return buffer.getvalue()


def save_png(path: str | os.PathLike, colour: np.ndarray, scene: Scene | None = None,
             overwrite: bool = False, texts: Mapping[str, str] | None = None) -> Path:
    return write_atomically(path, png_bytes(colour, scene, texts), overwrite)
