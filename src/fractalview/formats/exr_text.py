"""A string attribute of an OpenEXR file's header, read without the openexr package and without the pixels.

The header is the first thing in the file: the magic number, a version field, then attributes (a name
and a type, each ending in NUL, a little-endian int32 size, the value) until an empty name. So the scene
fractalview puts there is found in one pass over a few KB, from a file or a stream alike, and a hostile
header (names without an end, sizes past the file, a gigabyte of attributes) costs what the limits allow.
Every problem is an ExrTextError in one line.
"""

from __future__ import annotations

import struct
from typing import BinaryIO

from .bounded_reader import BoundedReader
from .png_text import MAX_TEXT, TOO_LARGE

MAGIC = b"v/1\x01"
VERSION = 2
LONG_NAMES = 0x400  # the version field's flag for names of up to 255 bytes, not 31
KNOWN_FLAGS = 0x200 | LONG_NAMES | 0x800 | 0x1000  # tiled, long names, deep data, multi-part
MAX_ATTRIBUTES = 10_000  # a file has tens; past this it is not a header


class ExrTextError(ValueError):
    """An EXR header that cannot be read as far as the attribute, said in one line (without the file's name)."""


def find_string(handle: BinaryIO, name: str, size: int | None, head: bytes = b"") -> str | None:
    """The value of the first part's string attribute `name`, or None when it has none.

    handle is positioned just past the magic number and `head`, bytes of the file that the caller has
    read already; size is the file's length, or None for a stream, which is then read instead of
    seeked. The walk goes on to the header's end, so that a header cut short is refused, not
    half-trusted.
    """
    header = _Header(handle, size, head)
    (version,) = struct.unpack("<I", header.read(4, "the version field"))
    if version & 0xFF != VERSION or version & ~0xFF & ~KNOWN_FLAGS:
        raise ExrTextError(f"unknown OpenEXR version field {version:#x} (not an EXR, or a newer kind)")
    longest = 255 if version & LONG_NAMES else 31
    wanted = name.encode("ascii")
    found = None
    for _ in range(MAX_ATTRIBUTES):
        at = header.pos
        attribute = header.text(longest, "an attribute name")
        if not attribute:
            return found
        kind = header.text(longest, f"the type of attribute {_shown(attribute)}")
        (length,) = struct.unpack("<i", header.read(4, f"the size of attribute {_shown(attribute)}"))
        if length < 0:
            raise ExrTextError(f"attribute {_shown(attribute)} at byte {at} claims a negative size (damaged file?)")
        if size is not None and header.pos + length > size:
            raise ExrTextError(f"attribute {_shown(attribute)} at byte {at} claims {length} bytes, "
                               "past the end of the file (truncated?)")
        if attribute == wanted and found is None:
            if kind != b"string":
                raise ExrTextError(f"attribute {_shown(attribute)} is a {_shown(kind)}, not a string")
            if length > MAX_TEXT:
                raise ExrTextError(TOO_LARGE)
            try:
                found = header.read(length, f"attribute {_shown(attribute)}").decode("utf-8")
            except UnicodeDecodeError:
                raise ExrTextError("embedded scene is not UTF-8 text") from None
        else:
            header.skip(length, f"attribute {_shown(attribute)}", f"attribute {_shown(attribute)}")
    raise ExrTextError(f"more than {MAX_ATTRIBUTES} header attributes; not an EXR that fractalview wrote")


class _Header(BoundedReader):
    """The walk over a header in a file that seeks, or a stream that does not."""

    def __init__(self, handle: BinaryIO, size: int | None, head: bytes):
        super().__init__(handle, size, len(MAGIC), ExrTextError,
                         lambda what: f"the header ends inside {what} (truncated file?)", head)

    def text(self, longest: int, what: str) -> bytes:
        """A NUL-terminated name of at most `longest` bytes."""
        out = bytearray()
        while True:
            byte = self.read(1, what)
            if byte == b"\0":
                return bytes(out)
            out += byte
            if len(out) > longest:
                raise ExrTextError(f"{what} at byte {self.pos - len(out)} runs past {longest} bytes "
                                   "(damaged file?)")


def _shown(name: bytes) -> str:
    """A name from the file, quoted and escaped: it may hold anything."""
    return ascii(name.decode("latin-1"))
