"""One named text chunk out of a PNG, without decoding its pixels and without Pillow.

Pillow reaches text chunks that follow the pixel data only by decoding the whole image: a 0.5 MB PNG that
claims 13000x13000 pixels took 682 MB (and a DecompressionBombWarning), an animated one seconds. A scene
needs none of that, so this walks the chunks (length, type, data, CRC) and steps over the pixel data
without reading it. The file may be hostile, so every cost has a bound: the text is at most MAX_TEXT
bytes once decompressed, the walk gives up after MAX_CHUNKS chunks, and a stream that cannot seek (a
pipe) is read at most MAX_STREAM bytes. Each problem is a PngTextError in one line.
"""

from __future__ import annotations

import struct
import zlib
from typing import BinaryIO

from .bounded_reader import BLOCK, BoundedReader

SIGNATURE = b"\x89PNG\r\n\x1a\n"
MAX_TEXT = 1 << 20
MAX_CHUNKS = 200_000  # Pillow writes 64 KB IDATs: fractalview's largest image has a few thousand chunks
TEXT_CHUNKS = (b"tEXt", b"zTXt", b"iTXt")
_HEADER = struct.Struct(">I4s")
TOO_LARGE = f"embedded scene is larger than {MAX_TEXT >> 20} MB"


class PngTextError(ValueError):
    """A PNG that cannot be read as far as its text, said in one line (without the file's name)."""


def find_text(handle: BinaryIO, keyword: str, size: int | None) -> str | None:
    """The text of the first tEXt, zTXt or iTXt chunk named keyword, or None when there is none.

    handle is positioned just past the signature; size is the file's length, or None for a stream,
    which is then read (and discarded) instead of seeked. The walk goes on to IEND so that a truncated
    file is refused, not half-trusted.
    """
    chunks = _Chunks(handle, size)
    wanted = keyword.encode("latin-1") + b"\0"
    found = None
    for index in range(MAX_CHUNKS):
        offset, length, kind = chunks.header()
        if index == 0 and kind != b"IHDR":
            raise PngTextError("the first chunk is not IHDR (damaged file?)")
        if kind in (b"IHDR", b"IEND"):  # small, and worth checking
            chunks.data(kind, offset, length, limit=64)
            if kind == b"IEND":
                return found
        elif kind in TEXT_CHUNKS and found is None and length >= len(wanted):
            head = chunks.read(len(wanted), kind)
            if head == wanted:
                found = _decode(kind, chunks.data(kind, offset, length, head, limit=MAX_TEXT + BLOCK))
            else:
                chunks.skip(length - len(wanted) + 4, kind, f"chunk {_name(kind)} at byte {offset}")
        else:
            chunks.skip(length + 4, kind, f"chunk {_name(kind)} at byte {offset}")
    raise PngTextError(f"more than {MAX_CHUNKS} chunks; not a PNG that fractalview wrote")


class _Chunks(BoundedReader):
    """The chunk walk over a file that seeks, or a stream that does not."""

    def __init__(self, handle: BinaryIO, size: int | None):
        super().__init__(handle, size, len(SIGNATURE), PngTextError, lambda kind: f"truncated inside chunk {_name(kind)}")

    def header(self) -> tuple[int, int, bytes]:
        offset = self.pos
        raw = self.handle.read(_HEADER.size)
        if not raw:
            raise PngTextError("no IEND chunk: the file is truncated")
        if len(raw) < _HEADER.size:
            raise PngTextError(f"truncated inside the chunk header at byte {offset}")
        self.pos += len(raw)
        length, kind = _HEADER.unpack(raw)
        if not kind.isalpha():  # four ASCII letters
            raise PngTextError(f"no PNG chunk at byte {offset} (damaged file?)")
        if length >= 1 << 31:
            raise PngTextError(f"chunk {_name(kind)} at byte {offset} claims an impossible length {length}")
        if self.size is not None and offset + 12 + length > self.size:
            raise PngTextError(f"chunk {_name(kind)} at byte {offset} claims {length} bytes, "
                               "past the end of the file (truncated?)")
        return offset, length, kind

    def data(self, kind: bytes, offset: int, length: int, head: bytes = b"", limit: int = MAX_TEXT) -> bytes:
        """The chunk's whole data (head: what was already read of it), its CRC checked."""
        if length > limit:
            raise PngTextError(TOO_LARGE if kind in TEXT_CHUNKS
                               else f"chunk {_name(kind)} at byte {offset} is {length} bytes; damaged file?")
        data = head + self.read(length - len(head), kind)
        (crc,) = struct.unpack(">I", self.read(4, kind))
        if zlib.crc32(kind + data) != crc:
            raise PngTextError(f"bad CRC in chunk {_name(kind)} at byte {offset} (damaged file)")
        return data


def _decode(kind: bytes, data: bytes) -> str:
    """A text chunk's text, data starting at its keyword."""
    body = data[data.index(b"\0") + 1:]
    if kind == b"tEXt":
        return _limited(body).decode("latin-1")
    if kind == b"zTXt":
        if body[:1] != b"\0":
            raise PngTextError("zTXt chunk with an unknown compression method")
        return _inflate(body[1:]).decode("latin-1")
    if len(body) < 2 or body[1] != 0 or body[0] not in (0, 1) or body[2:].count(b"\0") < 2:
        raise PngTextError("damaged iTXt chunk (bad compression flags or missing fields)")
    compressed = body[0] == 1
    text = body[2:].split(b"\0", 2)[2]  # after the language tag and the translated keyword
    text = _inflate(text) if compressed else _limited(text)
    try:
        return text.decode("utf-8")
    except UnicodeDecodeError:
        raise PngTextError("embedded scene is not UTF-8 text") from None


def _limited(text: bytes) -> bytes:
    if len(text) > MAX_TEXT:
        raise PngTextError(TOO_LARGE)
    return text


def _inflate(data: bytes) -> bytes:
    """zlib data decompressed to at most MAX_TEXT bytes: a few KB can claim gigabytes."""
    inflater = zlib.decompressobj()
    try:
        text = inflater.decompress(data, MAX_TEXT + 1)
    except zlib.error as exc:
        raise PngTextError(f"embedded scene cannot be decompressed ({exc})") from None
    _limited(text)
    if not inflater.eof:
        raise PngTextError("embedded scene's compressed data is cut short")
    return text


def _name(kind: bytes) -> str:
    return kind.decode("ascii", "replace")
