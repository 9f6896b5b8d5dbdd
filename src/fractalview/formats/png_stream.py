"""A PNG written as its rows arrive: the header and the texts first (so png_text finds the scene without
reading the pixels), then each band of rows Paeth-filtered and fed to one zlib stream, cut into IDAT
chunks, then IEND. It holds one band and the compressor's window, never the image: a poster of any size
costs the memory of a band (big_render.py). 8 or 16 bits a sample, RGB.
"""

from __future__ import annotations

import struct
import zlib
from typing import BinaryIO, Iterable

import numpy as np

from .png_text import SIGNATURE

IDAT_BYTES = 1 << 20  # compressed data per IDAT chunk
PAETH = 4


class PngStream:
    def __init__(self, handle: BinaryIO, width: int, height: int, bit_depth: int = 8,
                 texts: Iterable[tuple[str, str]] = (), level: int = 6):
        if bit_depth not in (8, 16):
            raise ValueError(f"a PNG's bit depth is 8 or 16, got {bit_depth!r}")
        if not (1 <= width < 2**31 and 1 <= height < 2**31):
            raise ValueError(f"a PNG is 1 to 2^31 - 1 pixels a side, got {width}x{height}")
        self.handle, self.width, self.height, self.bit_depth = handle, width, height, bit_depth
        self.rows = 0
        self._pixel_bytes = 3 * bit_depth // 8
        self._above = np.zeros(width * self._pixel_bytes, np.uint8)
        self._packer = zlib.compressobj(level)
        self._pending = b""
        handle.write(SIGNATURE + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, 2, 0, 0, 0)))
        for keyword, text in texts:
            handle.write(chunk(b"iTXt", itxt(keyword, text)))

    def write(self, colour: np.ndarray) -> None:
        """The next rows: float sRGB in [0, 1], top first (NaN as 0, as the other writers do)."""
        self.write_samples(quantized(colour, self.bit_depth))

    def write_samples(self, samples: np.ndarray) -> None:
        """The next rows as quantized() gives them (a checkpoint keeps a band so)."""
        if samples.ndim != 3 or samples.shape[1:] != (self.width, 3):
            raise ValueError(f"expected rows of {self.width} x 3, got shape {samples.shape}")
        if self.rows + len(samples) > self.height:
            raise ValueError(f"{self.rows + len(samples)} rows for a PNG of {self.height}")
        rows = samples.astype(">u2" if self.bit_depth == 16 else np.uint8).view(np.uint8).reshape(len(samples), -1)
        self._feed(paeth(rows, self._above, self._pixel_bytes).tobytes())  # big-endian samples, as PNG stores
        self._above = rows[-1].copy()
        self.rows += len(samples)

    def close(self) -> None:
        """The rest of the compressed data and IEND; every row must have been written."""
        if self.rows != self.height:
            raise ValueError(f"{self.rows} of {self.height} rows written")
        self._pending += self._packer.flush()
        self._flush(final=True)
        self.handle.write(chunk(b"IEND", b""))

    def _feed(self, data: bytes) -> None:
        self._pending += self._packer.compress(data)
        self._flush()

    def _flush(self, final: bool = False) -> None:
        while len(self._pending) >= IDAT_BYTES or (final and self._pending):
            self.handle.write(chunk(b"IDAT", self._pending[:IDAT_BYTES]))
            self._pending = self._pending[IDAT_BYTES:]


def quantized(colour: np.ndarray, bit_depth: int) -> np.ndarray:
    """Float sRGB rows as the PNG's samples: uint8, or uint16 for 16 bits (NaN as 0)."""
    if colour.ndim != 3 or colour.shape[2] != 3:
        raise ValueError(f"expected rows of W x 3, got shape {colour.shape}")
    top = 255.0 if bit_depth == 8 else 65535.0
    return (np.clip(np.nan_to_num(colour), 0.0, 1.0) * top + 0.5).astype(np.uint8 if bit_depth == 8 else np.uint16)


def paeth(band: np.ndarray, above: np.ndarray, pixel_bytes: int) -> np.ndarray:
    """Each row Paeth-filtered (PNG spec 9.4: on bytes, a the byte a pixel to the left, b above, c both),
    with its filter-type byte in front. Paeth is the one filter that serves both smooth gradients and edges
    well, and it depends on the unfiltered rows only, so every row is done at once."""
    x = band.astype(np.int16)
    up = np.vstack([above[None].astype(np.int16), x[:-1]])
    a, c = np.zeros_like(x), np.zeros_like(x)
    a[:, pixel_bytes:] = x[:, :-pixel_bytes]
    c[:, pixel_bytes:] = up[:, :-pixel_bytes]
    p = a + up - c
    pa, pb, pc = np.abs(p - a), np.abs(p - up), np.abs(p - c)
    predicted = np.where((pa <= pb) & (pa <= pc), a, np.where(pb <= pc, up, c))
    filtered = ((x - predicted) & 0xFF).astype(np.uint8)
    return np.hstack([np.full((len(band), 1), PAETH, np.uint8), filtered])


def itxt(keyword: str, text: str) -> bytes:
    """An uncompressed iTXt chunk's data, as Pillow's add_itxt writes it: no language, no translation."""
    name = keyword.encode("latin-1")
    if not 1 <= len(name) <= 79 or b"\0" in name:
        raise ValueError(f"a PNG text keyword is 1 to 79 Latin-1 characters, got {keyword!r}")
    return name + b"\0\0\0\0\0" + text.encode("utf-8")


def chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
