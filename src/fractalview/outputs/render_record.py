"""What a picture was rendered with, kept beside its scene: the image's size, the crop of it the file holds
(--region), a PNG's or a TIFF's bits a channel, an EXR's passes. `fractalview render OUT.png -o AGAIN.png`
takes them as its defaults, so that a picture renders again as it was; the quality (a preset, --aa) is in
the scene's own [quality] already. The record is a few lines of TOML: a PNG's iTXt chunk PNG_KEY, an EXR's
header string EXR_KEY, a TIFF's tag tiff_stream.RECORD_TAG. A picture from before the record has none.

The picture may be hostile: the record is read as the scene is (png_text, exr_text, tiff_text: bounded),
parsed only up to MAX_RECORD bytes, and each field is checked when it is used; a bad one is a RecordError
naming the file and the field, and the flag that takes its place (a field a flag replaces is not used, so
not checked). Keys it does not know are ignored: a later version's record may say more.
"""

from __future__ import annotations

import os
import stat
import tomllib
from pathlib import Path

import tomli_w

from ..formats import exr_text, png_text, tiff_text
from ..messages import shown_source, shown_value
from ..model.scene import SceneError
from .passes import PASSES

PNG_KEY = "fractalview-render"
EXR_KEY = "fractalview.render"
MAX_RECORD = 4096  # ours is under 200 bytes
FLAGS = {"size": "--size", "region": "--region", "bit_depth": "--bit-depth", "passes": "--passes"}


class RecordError(SceneError):
    """A picture's render record that cannot be used, in one line naming the file and the field."""


def record_text(width: int, height: int, region: tuple[int, int, int, int] | None, settings: dict) -> str:
    """The record of a width x height render (region: the crop the file holds, None for all of it);
    settings: the file's own (band_files: bit_depth, passes)."""
    record = {"size": [width, height]}
    if region is not None and tuple(region) != (0, 0, width, height):
        record["region"] = list(region)
    return tomli_w.dumps(record | settings)


class Record:
    """A picture's record, its fields checked as they are asked for."""

    def __init__(self, table: dict, source: str):
        self.table, self.source = table, source

    def size(self, max_side: int) -> tuple[int, int] | None:
        value = self.table.get("size")
        if value is None:
            return None
        if not _whole_numbers(value, 2) or not all(1 <= v <= max_side for v in value):
            self._refuse("size", f"[WIDTH, HEIGHT] from 1 to {max_side}", value)
        return value[0], value[1]

    def region(self, width: int, height: int) -> tuple[int, int, int, int] | None:
        value = self.table.get("region")
        if value is None:
            return None
        if (not _whole_numbers(value, 4) or min(value[:2]) < 0 or min(value[2:]) < 1
                or value[0] + value[2] > width or value[1] + value[3] > height):
            self._refuse("region", f"[X, Y, W, H] within the {width}x{height} image", value)
        return tuple(value)

    def bit_depth(self) -> int | None:
        value = self.table.get("bit_depth")
        if value is not None and (type(value) is not int or value not in (8, 16)):
            self._refuse("bit_depth", "8 or 16", value)
        return value

    def passes(self) -> tuple[str, ...] | None:
        value = self.table.get("passes")
        if value is None:
            return None
        if not isinstance(value, list) or not all(isinstance(name, str) and name in PASSES for name in value):
            self._refuse("passes", f"a list of {', '.join(PASSES)}", value)
        return tuple(dict.fromkeys(value))

    def _refuse(self, field: str, expected: str, value) -> None:
        raise RecordError(f"{self.source}: its render record's {field}: expected {expected}, got "
                          f"{shown_value(value)} (give {FLAGS[field]} to render without it)")


def read(path: str | os.PathLike) -> Record | None:
    """The record of the picture at path; None for a scene file, a picture without one, or a stream (a
    pipe's bytes are the scene's: load_scene reads them)."""
    path = Path(path)
    source = shown_source(path)
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            return None
        handle = open(path, "rb")
    except (OSError, ValueError):  # no such file, a NUL in the name: load_scene says so
        return None
    try:
        with handle:
            size = os.fstat(handle.fileno()).st_size
            head = handle.read(len(png_text.SIGNATURE))
            if head == png_text.SIGNATURE:
                text = png_text.find_text(handle, PNG_KEY, size)
            elif head[:len(exr_text.MAGIC)] == exr_text.MAGIC:
                text = exr_text.find_string(handle, EXR_KEY, size, head[len(exr_text.MAGIC):])
            elif head[:4] in tiff_text.MAGICS:
                text = tiff_text.find_record(handle, size)
            else:
                return None
    except (png_text.PngTextError, exr_text.ExrTextError, tiff_text.TiffTextError) as exc:
        raise RecordError(f"{source}: its render record cannot be read: {exc}") from None
    except OSError as exc:
        raise RecordError(f"{source}: cannot read its render record: {exc.strerror or exc}") from None
    if text is None:
        return None
    if len(text.encode("utf-8", "surrogatepass")) > MAX_RECORD:
        raise RecordError(f"{source}: its render record is larger than {MAX_RECORD} bytes; not one fractalview "
                          "wrote")
    try:
        return Record(tomllib.loads(text), source)
    except ValueError as exc:  # TOMLDecodeError, and int() refusing a number of more than 4300 digits
        raise RecordError(f"{source}: its render record is not TOML: {exc}") from None
    except RecursionError:  # tomllib recurses once a level of [ or {
        raise RecordError(f"{source}: its render record is not TOML: nested too deep") from None


def _whole_numbers(value, count: int) -> bool:
    return isinstance(value, list) and len(value) == count and all(type(v) is int for v in value)
