"""Reading the head of a file that seeks, or of a stream that does not (a pipe, a FIFO), within bounds.

The text readers of pictures (png_text, exr_text) walk a header to find the scene: read() takes exactly n
bytes or raises the reader's error; skip() seeks past what is not wanted in a file, and reads past it in a
stream, but never more than MAX_STREAM bytes in all, so a hostile stream cannot keep the reader going.
"""

from __future__ import annotations

import os
from typing import Any, BinaryIO, Callable

MAX_STREAM = 256 << 20
BLOCK = 1 << 16


class BoundedReader:
    """error: the reader's exception class; truncated(what): the message for a file that ends inside what.
    head: bytes the caller already read past pos (a sniffed magic number's followers)."""

    def __init__(self, handle: BinaryIO, size: int | None, pos: int, error: type[Exception],
                 truncated: Callable[[Any], str], head: bytes = b""):
        self.handle, self.size, self.pos, self.head = handle, size, pos, head
        self.error, self.truncated = error, truncated

    def read(self, n: int, what: Any) -> bytes:
        data, self.head = self.head[:n], self.head[n:]
        if len(data) < n:
            data += self.handle.read(n - len(data))
        if len(data) < n:
            raise self.error(self.truncated(what))
        self.pos += n
        return data

    def skip(self, n: int, what: Any, named: str) -> None:
        """Past n bytes of `what` (named so in the message of a stream that runs too long)."""
        if self.size is not None:  # the caller checked that they end inside the file
            taken = min(n, len(self.head))
            self.head = self.head[taken:]
            self.handle.seek(n - taken, os.SEEK_CUR)
            self.pos += n
            return
        if self.pos + n > MAX_STREAM:
            raise self.error(f"{named} goes past {MAX_STREAM >> 20} MB, more than is read from a stream")
        while n:
            step = min(n, BLOCK)
            self.read(step, what)
            n -= step
