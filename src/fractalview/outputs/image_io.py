"""PNG output: 8-bit (or 16-bit) sRGB pixels with the scene embedded, written atomically."""

from __future__ import annotations

import io
import os
from pathlib import Path
from typing import Mapping

import numpy as np
from PIL import Image, PngImagePlugin

from ..formats.files import write_atomically
from ..model.scene import Scene
from ..model.scene_io import PNG_SCENE_KEY, embedded_scene_text

COMPRESSION = 3  # zlib level: at 1280x720, 36 ms against level 6's 63 ms, for a file 3% larger


def to_8bit(colour: np.ndarray) -> np.ndarray:
    """Float sRGB in [0, 1] as 8-bit; pixels already 8-bit (a farm's) as they are."""
    if colour.dtype == np.uint8:
        return colour
    return (np.clip(np.nan_to_num(colour), 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def png_bytes(colour: np.ndarray, scene: Scene | None = None, texts: Mapping[str, str] | None = None,
              bit_depth: int = 8) -> bytes:
    """texts: more text chunks by keyword (animate's motion blur record). bit_depth 16: written by png16
    (Pillow writes RGB at 8 bits only), with the same iTXt chunks."""
    if bit_depth == 16:
        from ..formats.png16 import png16_bytes

        scene_text = [(PNG_SCENE_KEY, embedded_scene_text(scene))] if scene is not None else []
        return png16_bytes(colour, scene_text + list((texts or {}).items()), COMPRESSION)
    if bit_depth != 8:
        raise ValueError(f"a PNG's bit depth is 8 or 16, got {bit_depth!r}")
    info = PngImagePlugin.PngInfo()
    if scene is not None:
        info.add_itxt(PNG_SCENE_KEY, embedded_scene_text(scene))
    for keyword, text in (texts or {}).items():
        info.add_itxt(keyword, text)
    buffer = io.BytesIO()
    Image.fromarray(to_8bit(colour), "RGB").save(buffer, format="PNG", pnginfo=info, compress_level=COMPRESSION)
    return buffer.getvalue()


def save_png(path: str | os.PathLike, colour: np.ndarray, scene: Scene | None = None,
             overwrite: bool = False, texts: Mapping[str, str] | None = None, bit_depth: int = 8) -> Path:
    return write_atomically(path, png_bytes(colour, scene, texts, bit_depth), overwrite)
