"""What `fractalview render -o` writes: a PNG or a tiled TIFF of 8 or 16 bits a channel, or an EXR of
linear colour with passes as layers. Every choice is checked before the render, so a mistake costs nothing and is one line.
A picture given as the scene lends its record (render_record.py) to the choices not made: its bit depth
to a PNG or a TIFF, its passes to an EXR."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..formats.files import OutputError
from ..messages import shown_source
from . import passes as pass_names

TYPE_CHECKING = False
if TYPE_CHECKING:
    from .render_record import Record

SUFFIXES = (".png", ".exr", ".tif", ".tiff")


@dataclass(frozen=True)
class RenderOutput:
    path: Path
    exr: bool
    bit_depth: int = 8  # a PNG's or a TIFF's
    passes: tuple[str, ...] = ()  # an EXR's layers beside its colour
    tiff: bool = False

    @property
    def described(self) -> str:
        """What the file holds beyond an 8-bit PNG's colour, for the line `render` prints."""
        if self.exr:
            return ", linear half float" + (f", passes {', '.join(self.passes)}" if self.passes else "")
        return (", tiled TIFF" if self.tiff else "") + (", 16-bit" if self.bit_depth == 16 else "")

    def bands(self):
        """How big_render streams it."""
        from .band_files import ExrBands, PngBands, TiffBands

        return ExrBands(self.passes) if self.exr else TiffBands(self.bit_depth) if self.tiff else PngBands(self.bit_depth)


def plan(output: str, bit_depth: str | None = None, passes: str | None = None, farmed: bool = False,
         record: Record | None = None) -> RenderOutput:
    """The output named by -o, --bit-depth and --passes (None: not given, then the record's; "none": no
    passes); OutputError if they do not fit."""
    path = Path(output)
    suffix = path.suffix.lower()
    if suffix not in SUFFIXES:
        raise OutputError(f"{shown_source(output)}: the output is a PNG, an EXR or a TIFF; give it a .png, .exr "
                          "or .tif name")
    exr, tiff = suffix == ".exr", suffix in (".tif", ".tiff")
    if bit_depth is not None and bit_depth not in ("8", "16"):
        raise OutputError(f"--bit-depth: expected 8 or 16, got {ascii(bit_depth)}")
    if exr and bit_depth is not None:
        raise OutputError(f"{shown_source(output)}: --bit-depth is for a PNG or a TIFF; an EXR holds half floats "
                          "(colour) and 32-bit floats (passes)")
    if passes is not None and not exr:
        raise OutputError(f"{shown_source(output)}: --passes needs an .exr output; a {'TIFF' if tiff else 'PNG'} "
                          "holds colour only")
    try:
        chosen = () if passes in (None, "none") else pass_names.parse(passes)
    except ValueError as exc:
        raise OutputError(f"--passes: {exc}") from None
    if exr and passes is None and record is not None:
        chosen = record.passes() or ()
    depth = int(bit_depth or 8)
    if not exr and bit_depth is None and record is not None:
        depth = record.bit_depth() or 8
        if farmed and depth == 16 and not tiff:
            raise OutputError(f"{record.source}: was rendered at 16 bits a channel and the farm assembles 8-bit "
                              "PNGs only: give --bit-depth 8 to farm it, or render without --workers and --scheduler")
    if farmed and (exr or tiff or depth == 16):
        raise OutputError(f"{shown_source(output)}: the farm assembles 8-bit PNGs only; render a 16-bit PNG, "
                          "an EXR or a TIFF without --workers and --scheduler")
    if exr:
        return RenderOutput(path, True, passes=chosen)
    return RenderOutput(path, False, bit_depth=depth, tiff=tiff)
