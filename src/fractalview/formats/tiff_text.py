"""The scene a TIFF that fractalview wrote carries (tiff_stream.py), read without the pixels: its
ImageDescription, from the first directory of tags, in either byte order, TIFF or BigTIFF; and the same
way the record of how it was rendered (render_record.py), the text of tag RECORD_TAG.

The directory is where the header says, in fractalview's files at the end, so a TIFF is read from a
file that can seek, not from a pipe. The file may be hostile: offsets past the end, a directory of a
billion entries, a description of a gigabyte are each a TiffTextError in one line, and nothing is
read past MAX_TEXT.
"""

from __future__ import annotations

import struct
from typing import BinaryIO

from .png_text import MAX_TEXT, TOO_LARGE
from .tiff_stream import MARKER, RECORD_MARKER, RECORD_TAG

MAGICS = (b"II*\0", b"MM\0*", b"II+\0", b"MM\0+")
MAX_ENTRIES = 4096  # a directory has tens of tags
DESCRIPTION, ASCII = 270, 2
TAG_NAMES = {DESCRIPTION: "ImageDescription", RECORD_TAG: "render record"}


class TiffTextError(ValueError):
    """A TIFF whose description cannot be read, said in one line (without the file's name)."""


def find_scene(handle: BinaryIO, size: int | None) -> str | None:
    """The scene text of the TIFF at the start of handle, or None when its description is not one."""
    return find_marked(handle, size, DESCRIPTION, MARKER)


def find_record(handle: BinaryIO, size: int) -> str | None:
    """The render record of the TIFF at the start of handle, or None when it has none (an older file's)."""
    return find_marked(handle, size, RECORD_TAG, RECORD_MARKER)


def find_marked(handle: BinaryIO, size: int | None, wanted: int, marker: str) -> str | None:
    """The text after `marker` of ASCII tag `wanted`, or None when the tag is absent or not one of ours."""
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
        if tag != wanted:
            continue
        name = TAG_NAMES.get(wanted, f"tag {wanted}")
        private = wanted != DESCRIPTION  # a private tag: another program's of that number is not ours to judge
        if kind != ASCII:
            if private:
                return None
            raise TiffTextError(f"its {name} is of type {kind}, not text")
        value = table[k * entry + 4 + (8 if big else 4):(k + 1) * entry]
        if count > len(value):
            (where,) = struct.unpack(order + offset, value)
            if where + count > size:
                raise TiffTextError(f"its {name} at {where} runs past the end of the file")
            handle.seek(where)
            if count > MAX_TEXT:  # another program's long description is no scene; ours is never this long
                if _read(handle, len(marker), f"the {name}") != marker.encode():
                    return None
                raise TiffTextError(TOO_LARGE if wanted == DESCRIPTION else f"its {name} is larger than "
                                    f"{MAX_TEXT >> 20} MB")
            value = _read(handle, count, f"the {name}")
        try:
            text = value[:count].rstrip(b"\0").decode("utf-8")
        except UnicodeDecodeError:
            if private:
                return None
            raise TiffTextError(f"its {name} is not UTF-8 text") from None
        return text[len(marker):] if text.startswith(marker) else None
    return None


def _read(handle: BinaryIO, count: int, what: str) -> bytes:
    data = handle.read(count)
    if len(data) != count:
        raise TiffTextError(f"the file ends inside {what}")
    return data
