"""16-bit RGB PNGs, written chunk by chunk: Pillow writes RGB at 8 bits only.

The file is what any PNG reader expects (IHDR bit depth 16, colour type 2; big-endian samples; every row
Paeth-filtered; zlib; iTXt texts before the pixels, as Pillow places them), so png_text finds its texts
the same way as in an 8-bit one. Written by png_stream in bands, so a large image costs a band of working
memory, not several copies of itself.
"""

from __future__ import annotations

import io
from typing import Iterable

import numpy as np

from .png_stream import PngStream

BAND_ROWS = 256  # rows filtered at a time


def png16_bytes(colour: np.ndarray, texts: Iterable[tuple[str, str]] = (), level: int = 6) -> bytes:
    """colour: H x W x 3 float sRGB, row 0 at the top; texts: (keyword, text) pairs, written as iTXt."""
    if colour.dtype == np.uint8:  # rounded already (a farm's pixels): 16 bits would only pretend
        raise ValueError("16-bit PNG needs float pixels, not 8-bit ones")
    if colour.ndim != 3 or colour.shape[2] != 3 or 0 in colour.shape:
        raise ValueError(f"expected an H x W x 3 image, got shape {colour.shape}")
    buffer = io.BytesIO()
    stream = PngStream(buffer, colour.shape[1], colour.shape[0], 16, texts, level)
    for top in range(0, len(colour), BAND_ROWS):
        stream.write(colour[top:top + BAND_ROWS])
    stream.close()
    return buffer.getvalue()
