"""A tiled OpenEXR written as its bands of tiles arrive: the header (with the scene) first, a table of
where each tile will be, then each tile ZIP-compressed as it comes, the table filled in at the end. It
holds one band, never the image: a poster's EXR costs the memory of a band (big_render.py).

The openexr package writes whole images only (its File takes every channel's array; the older
OutputFile streams scanlines but is deprecated), so the file is put together here by the format's
rules (openexr.com, "OpenEXR File Layout"), and the tests read it back with the package:

    magic, version (2, tiled flag), header attributes (name, type, size, value) until an empty name,
    one uint64 offset per tile (row by row of tiles, top first), then per tile: its x and y index,
    level 0, 0, the size of its data and the data: each of its rows, each channel in name order, its
    values little-endian. ZIP: the bytes split into even and odd halves, each byte stored as its
    difference from the one before plus 128, then zlib; kept raw where that is no smaller.
"""

from __future__ import annotations

import struct
import zlib
from typing import BinaryIO

import numpy as np

MAGIC = b"v/1\x01"
TILED = 0x200
LONG_NAMES = 0x400  # names of up to 255 bytes rather than 31
HALF, FLOAT = 1, 2  # the format's pixel types
ZIP = 3
TILE = 64  # OpenEXR's own default tile side
_DTYPES = {HALF: np.dtype("<f2"), FLOAT: np.dtype("<f4")}


class ExrStream:
    def __init__(self, handle: BinaryIO, width: int, height: int, channels: dict[str, int], tile: int = TILE,
                 strings: dict[str, str] | None = None, level: int = 6):
        """channels: name -> HALF or FLOAT; tile: the side of the square tiles; strings: string attributes
        of the header (the scene). handle must be seekable: the offsets are written last."""
        if not (1 <= width < 2**31 and 1 <= height < 2**31) or tile < 1:
            raise ValueError(f"an EXR of {width}x{height} in tiles of {tile}")
        self.handle, self.width, self.height, self.tile, self.level = handle, width, height, tile, level
        self.names = sorted(channels)  # the format stores channels in name order
        self.types = [channels[name] for name in self.names]
        self.rows = 0  # rows given to write()
        self._pending: list[np.ndarray] | None = None  # rows short of a whole row of tiles, per channel
        self._offsets: list[int] = []
        names = [n.encode() for n in [*self.names, *(strings or {})]]
        if any(len(n) > 255 or not n or b"\0" in n for n in names):
            raise ValueError("an EXR's channel and attribute names are 1 to 255 bytes, without NUL")
        long_names = any(len(n) > 31 for n in names)
        handle.write(MAGIC + struct.pack("<I", 2 | TILED | (LONG_NAMES if long_names else 0)))
        for name, kind, value in _header(width, height, self.names, self.types, tile, strings or {}):
            handle.write(name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value)
        handle.write(b"\0")
        self._table_at = handle.tell()
        handle.write(b"\0" * 8 * -(-width // tile) * -(-height // tile))

    def write(self, band: dict[str, np.ndarray]) -> None:
        """The next rows, top first: each channel's rows x width array (float). Rows short of a whole row
        of tiles wait for the next call (or the image's end)."""
        if set(band) != set(self.names):
            raise ValueError(f"expected channels {self.names}, got {sorted(band)}")
        rows = next(iter(band.values())).shape[0]
        if any(a.shape != (rows, self.width) for a in band.values()):
            raise ValueError(f"expected channels {self.names} of {rows} x {self.width}")
        if self.rows + rows > self.height:
            raise ValueError(f"{self.rows + rows} rows for an EXR of {self.height}")
        given = [np.asarray(band[name], _DTYPES[kind]) for name, kind in zip(self.names, self.types)]
        if self._pending is not None:
            given = [np.concatenate([old, new]) for old, new in zip(self._pending, given)]
        self.rows += rows
        whole = len(given[0]) if self.rows == self.height else len(given[0]) // self.tile * self.tile
        top_row = self.rows - len(given[0])  # of the image, where `given` starts
        for top in range(0, whole, self.tile):
            for left in range(0, self.width, self.tile):
                tile = [a[top:top + self.tile, left:left + self.tile] for a in given]
                self._write_tile(left // self.tile, (top_row + top) // self.tile, tile)
        self._pending = [a[whole:].copy() for a in given] if whole < len(given[0]) else None

    def _write_tile(self, tx: int, ty: int, channels: list[np.ndarray]) -> None:
        h = channels[0].shape[0]
        raw = np.concatenate([np.ascontiguousarray(c).view(np.uint8).reshape(h, -1) for c in channels], axis=1).tobytes()
        packed = zip_block(raw, self.level)
        data = packed if len(packed) < len(raw) else raw
        self._offsets.append(self.handle.tell())
        self.handle.write(struct.pack("<iiiii", tx, ty, 0, 0, len(data)) + data)

    def close(self) -> None:
        if self.rows != self.height:
            raise ValueError(f"{self.rows} rows written of {self.height}")
        end = self.handle.tell()
        self.handle.seek(self._table_at)
        self.handle.write(struct.pack(f"<{len(self._offsets)}Q", *self._offsets))
        self.handle.seek(end)


def zip_block(raw: bytes, level: int = 6) -> bytes:
    """The format's ZIP of a block: bytes split into the even and the odd ones, differences + 128, zlib."""
    data = np.frombuffer(raw, np.uint8)
    split = np.concatenate([data[0::2], data[1::2]])
    if len(split) > 1:
        split[1:] = ((split[1:].astype(np.int16) - split[:-1] + 128) & 0xFF).astype(np.uint8)
    return zlib.compress(split.tobytes(), level)


def _header(width, height, names, types, tile, strings):
    channels = b"".join(name.encode() + b"\0" + struct.pack("<iB3xii", kind, 0, 1, 1)
                        for name, kind in zip(names, types)) + b"\0"
    window = struct.pack("<iiii", 0, 0, width - 1, height - 1)
    attributes = [
        ("channels", "chlist", channels),
        ("compression", "compression", bytes([ZIP])),
        ("dataWindow", "box2i", window),
        ("displayWindow", "box2i", window),
        ("lineOrder", "lineOrder", bytes([0])),  # increasing y
        ("pixelAspectRatio", "float", struct.pack("<f", 1.0)),
        ("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0)),
        ("screenWindowWidth", "float", struct.pack("<f", 1.0)),
        ("tiles", "tiledesc", struct.pack("<IIB", tile, tile, 0)),  # one level
    ]
    return attributes + [(name, "string", text.encode()) for name, text in strings.items()]
