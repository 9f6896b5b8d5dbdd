"""A tiled TIFF written as its bands of tiles arrive, and a BigTIFF where the file could pass 4 GB
(classic TIFF counts its offsets in 32 bits): RGB, 8 or 16 bits a sample, 256x256 tiles, Deflate with
the horizontal predictor, the scene in ImageDescription. It holds one row of tiles, never the image
(big_render.py); the directory of tags, with where each tile went, is written last, and the header
pointed at it.

By the TIFF 6.0 specification and the BigTIFF extension (libtiff's): little-endian ("II"), a header of
42 (BigTIFF: 43, offsets of 8 bytes) and the first directory's offset; tiles are whole, those at the
right and bottom edges padded; each value of a tag too long for its entry is stored apart at an even
offset. The description starts with the line MARKER, a TOML comment, so that the text is the scene
and another program's description is not taken for one (tiff_text.py reads it back). The record of how
the picture was rendered (render_record.py) is tag RECORD_TAG's text, after RECORD_MARKER: a tag of the
private range (65000 to 65535, free to use unregistered), so the marker tells ours from another's.
"""

from __future__ import annotations

import struct
import zlib
from typing import BinaryIO

import numpy as np

TILE = 256
MARKER = "# fractalview scene\n"
RECORD_TAG, RECORD_MARKER = 65000, "# fractalview render\n"
CLASSIC_LIMIT = 2**32 - 2**26  # past this a classic TIFF's offsets might not reach: BigTIFF
SHORT, LONG, ASCII, RATIONAL, LONG8 = 3, 4, 2, 5, 16
DEFLATE, RGB, HORIZONTAL, INCH = 8, 2, 2, 2
DPI = 300  # X and YResolution, which TIFF 6.0 asks of an RGB image: a print's usual density


def needs_big(width: int, height: int, bit_depth: int, tile: int = TILE) -> bool:
    """True when the file could pass 4 GB: Deflate on incompressible tiles grows them a little."""
    tiles = -(-width // tile) * -(-height // tile)
    return tiles * (tile * tile * 3 * bit_depth // 8 * 1.01 + 64) + 2**20 > CLASSIC_LIMIT


class TiffStream:
    def __init__(self, handle: BinaryIO, width: int, height: int, bit_depth: int = 8, description: str = "",
                 tile: int = TILE, big: bool | None = None, level: int = 6, record: str = ""):
        """handle must be seekable: the header's offset to the directory is written last. big: BigTIFF
        (None: where the file could pass 4 GB). record: the text of tag RECORD_TAG (none if empty)."""
        if bit_depth not in (8, 16):
            raise ValueError(f"a TIFF here has 8 or 16 bits a sample, got {bit_depth!r}")
        if not (1 <= width < 2**32 and 1 <= height < 2**32) or tile % 16 or tile < 16:
            raise ValueError(f"a TIFF of {width}x{height} in tiles of {tile} (a multiple of 16)")
        self.handle, self.width, self.height, self.bit_depth = handle, width, height, bit_depth
        self.tile, self.level, self.description, self.record = tile, level, description, record
        self.big = needs_big(width, height, bit_depth, tile) if big is None else big
        self.rows = 0
        self._dtype = np.dtype("<u2") if bit_depth == 16 else np.dtype(np.uint8)
        self._pending: np.ndarray | None = None
        self._offsets: list[int] = []
        self._counts: list[int] = []
        handle.write(b"II+\0" + struct.pack("<HHQ", 8, 0, 0) if self.big else b"II*\0" + struct.pack("<I", 0))

    def write_samples(self, samples: np.ndarray) -> None:
        """The next rows, top first: rows x width x 3 samples (png_stream.quantized gives them). Rows short
        of a whole row of tiles wait for the next call (or the image's end)."""
        if samples.ndim != 3 or samples.shape[1:] != (self.width, 3):
            raise ValueError(f"expected rows of {self.width} x 3, got shape {samples.shape}")
        if self.rows + len(samples) > self.height:
            raise ValueError(f"{self.rows + len(samples)} rows for a TIFF of {self.height}")
        given = samples.astype(self._dtype)
        if self._pending is not None:
            given = np.concatenate([self._pending, given])
        self.rows += len(samples)
        whole = len(given) if self.rows == self.height else len(given) // self.tile * self.tile
        for top in range(0, whole, self.tile):
            for left in range(0, self.width, self.tile):
                self._write_tile(given[top:top + self.tile, left:left + self.tile])
        self._pending = given[whole:].copy() if whole < len(given) else None

    def _write_tile(self, part: np.ndarray) -> None:
        tile = np.zeros((self.tile, self.tile, 3), self._dtype)  # edge tiles are padded to the whole size
        tile[:part.shape[0], :part.shape[1]] = part
        tile[:, 1:] -= tile[:, :-1].copy()  # the horizontal predictor: each sample less its left neighbour's
        data = zlib.compress(tile.tobytes(), self.level)
        self._align()
        self._offsets.append(self.handle.tell())
        self._counts.append(len(data))
        self.handle.write(data)

    def _align(self) -> None:
        if self.handle.tell() % 2:
            self.handle.write(b"\0")

    def close(self) -> None:
        if self.rows != self.height:
            raise ValueError(f"{self.rows} rows written of {self.height}")
        offset_type = LONG8 if self.big else LONG
        description = (self.description.encode() + b"\0") if self.description else b""
        tags = [(256, LONG, [self.width]), (257, LONG, [self.height]), (258, SHORT, [self.bit_depth] * 3),
                (259, SHORT, [DEFLATE]), (262, SHORT, [RGB])]
        tags += [(270, ASCII, description)] if description else []
        tags += [(277, SHORT, [3]), (282, RATIONAL, [DPI, 1]), (283, RATIONAL, [DPI, 1]), (284, SHORT, [1]),
                 (296, SHORT, [INCH]), (305, ASCII, b"fractalview\0"), (317, SHORT, [HORIZONTAL]),
                 (322, LONG, [self.tile]), (323, LONG, [self.tile]), (324, offset_type, self._offsets),
                 (325, offset_type, self._counts)]
        tags += [(RECORD_TAG, ASCII, self.record.encode() + b"\0")] if self.record else []  # tags in order
        entries = []
        inline = 8 if self.big else 4
        for tag, kind, values in tags:  # values that do not fit their entry go first, each at an even offset
            raw = values if kind == ASCII else struct.pack(f"<{len(values)}{_FORMAT[kind]}", *values)
            count = len(raw) if kind == ASCII else len(values) // 2 if kind == RATIONAL else len(values)
            if len(raw) <= inline:
                entries.append((tag, kind, count, raw.ljust(inline, b"\0")))
            else:
                self._align()
                where = self.handle.tell()
                self.handle.write(raw)
                entries.append((tag, kind, count, struct.pack("<Q" if self.big else "<I", where)))
        self._align()
        directory = self.handle.tell()
        if self.big:
            self.handle.write(struct.pack("<Q", len(entries)))
            for tag, kind, count, value in entries:
                self.handle.write(struct.pack("<HHQ", tag, kind, count) + value)
            self.handle.write(struct.pack("<Q", 0))
        else:
            self.handle.write(struct.pack("<H", len(entries)))
            for tag, kind, count, value in entries:
                self.handle.write(struct.pack("<HHI", tag, kind, count) + value)
            self.handle.write(struct.pack("<I", 0))
        end = self.handle.tell()
        self.handle.seek(8 if self.big else 4)
        self.handle.write(struct.pack("<Q" if self.big else "<I", directory))
        self.handle.seek(end)


_FORMAT = {SHORT: "H", LONG: "I", RATIONAL: "I", LONG8: "Q"}  # a rational: two longs, counted as one value
