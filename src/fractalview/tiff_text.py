"""The scene a TIFF that fractalview wrote carries (tiff_stream.py), read without the pixels: its
ImageDescription, from the first directory of tags, in either byte order, TIFF or BigTIFF.

The directory is where the header says, in fractalview's files at the end, so a TIFF is read from a
file that can seek, not from a pipe. The file may be hostile: offsets past the end, a directory of a
billion entries, a description of a gigabyte are each a TiffTextError in one line, and nothing is
read past MAX_TEXT.
"""

from __future__ import annotations

import struct
from typing import BinaryIO

from .png_text import MAX_TEXT, TOO_LARGE
from .tiff_stream import MARKER

MAGICS = (b"II*\0", b"MM\0*", b"II+\0", b"MM\0+")
MAX_ENTRIES = 4096  # a directory has tens of tags
DESCRIPTION, ASCII = 270, 2


class TiffTextError(ValueError):
    """A TIFF whose description cannot be read, said in one line (without the file's name)."""


def find_scene(handle: BinaryIO, size: int | None) -> str | None:
    """The scene text of the TIFF at the start of handle, or None when its description is not one."""
    if size is None:
        raise TiffTextError("its scene is at the end of the file: give the file itself, not a stream")
    handle.seek(0)
    head = _read(handle, 8, "the header")
    order = "<" if head[:2] == b"II" else ">"
    big = head[2:4] in (b"+\0", b"\0+")
    if big:
        head += _read(handle, 8, "the header")
        width, zero, directory = struct.unpack(order + "HHQ", head[4:16])
        if (width, zero) != (8, 0):
            raise TiffTextError(f"a BigTIFF header with offsets of {width} bytes")
    else:
        (directory,) = struct.unpack(order + "I", head[4:8])
    entry, counted, offset = (20, "Q", "Q") if big else (12, "H", "I")
    if not 8 <= directory <= size - (8 if big else 2):
        raise TiffTextError(f"its directory at {directory} lies outside the file of {size} bytes")
    handle.seek(directory)
    (entries,) = struct.unpack(order + counted, _read(handle, 8 if big else 2, "the directory"))
    if entries > MAX_ENTRIES or directory + entries * entry > size:
        raise TiffTextError(f"a directory of {entries} tags, past what the file holds")
    table = _read(handle, entries * entry, "the directory")
    for k in range(entries):
        tag, kind, count = struct.unpack(order + "HH" + offset, table[k * entry:k * entry + 4 + (8 if big else 4)])
        if tag != DESCRIPTION:
            continue
        if kind != ASCII:
            raise TiffTextError(f"its ImageDescription is of type {kind}, not text")
        value = table[k * entry + 4 + (8 if big else 4):(k + 1) * entry]
        if count > len(value):
            (where,) = struct.unpack(order + offset, value)
            if where + count > size:
                raise TiffTextError(f"its ImageDescription at {where} runs past the end of the file")
            handle.seek(where)
            if count > MAX_TEXT:  # another program's long description is no scene; ours is never this long
                if _read(handle, len(MARKER), "the ImageDescription") != MARKER.encode():
                    return None
                raise TiffTextError(TOO_LARGE)
            value = _read(handle, count, "the ImageDescription")
        try:
            text = value[:count].rstrip(b"\0").decode("utf-8")
        except UnicodeDecodeError:
            raise TiffTextError("its ImageDescription is not UTF-8 text") from None
        return text[len(MARKER):] if text.startswith(MARKER) else None
    return None


def _read(handle: BinaryIO, count: int, what: str) -> bytes:
    data = handle.read(count)
    if len(data) != count:
        raise TiffTextError(f"the file ends inside {what}")
    return data
