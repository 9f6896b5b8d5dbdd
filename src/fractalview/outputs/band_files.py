"""The files a big render streams into (big_render.py), one class a kind: which outputs a band is rendered
with, what of it is kept (in the checkpoint too) as the file stores it, the stream that writes it (with
the scene and the render record beside the pixels), what the record says of the kind (render_record.py),
and the most the file and its checkpoint can take on disk."""

from __future__ import annotations

import numpy as np

from ..formats.exr_stream import HALF, ExrStream
from ..formats.png_stream import PngStream, quantized
from ..formats.tiff_stream import MARKER, RECORD_MARKER, TiffStream, needs_big
from ..model.scene_io import EXR_SCENE_KEY, PNG_SCENE_KEY
from ..rendering.frame import Frame
from . import exr_io
from .render_record import EXR_KEY, PNG_KEY

PNG_OVERHEAD = 1.02  # worst case of zlib on incompressible rows, with the filter bytes and chunk headers


class PngBands:
    """A PNG of 8 or 16 bits a channel: a band kept as its quantized samples."""

    def __init__(self, bit_depth: int = 8):
        self.bit_depth = bit_depth
        self.render_options = {"aovs": False}
        self.identity = f"png {bit_depth}"
        self.recorded = {"bit_depth": bit_depth}
        self.pixel_bytes = 12  # what a band's render holds a pixel: float colour

    def keep(self, frame: Frame) -> dict[str, np.ndarray]:
        eight = frame.color.dtype == np.uint8 and self.bit_depth == 8  # the farm's pixels, 8-bit already
        return {"rgb": frame.color if eight else quantized(frame.color, self.bit_depth)}

    def open(self, handle, width: int, height: int, text: str, record: str):
        texts = [(PNG_SCENE_KEY, text), (PNG_KEY, record)]
        return _SampleWriter(PngStream(handle, width, height, self.bit_depth, texts))

    def needed_bytes(self, width: int, height: int) -> int:
        """The most the file and its checkpoint's parts can take on disk, together."""
        raw = width * 3 * self.bit_depth // 8 * height
        return int((width * 3 * self.bit_depth // 8 + 1) * height * PNG_OVERHEAD) + raw + 65536

    def name(self, width: int, height: int) -> str:
        return f"a {width}x{height} PNG"


class _SampleWriter:
    """A band's samples to a stream of them (PngStream, TiffStream)."""

    def __init__(self, stream):
        self.stream = stream

    def write(self, kept: dict[str, np.ndarray]) -> None:
        self.stream.write_samples(kept["rgb"])

    def close(self) -> None:
        self.stream.close()


class TiffBands(PngBands):
    """A tiled TIFF of 8 or 16 bits a channel, a BigTIFF where it could pass 4 GB: kept as a PNG's band is."""

    def __init__(self, bit_depth: int = 8):
        super().__init__(bit_depth)
        self.identity = f"tiff {bit_depth}"

    def open(self, handle, width: int, height: int, text: str, record: str):
        return _SampleWriter(TiffStream(handle, width, height, self.bit_depth, MARKER + text,
                                        record=RECORD_MARKER + record))

    def name(self, width: int, height: int) -> str:
        return f"a {width}x{height} {'BigTIFF' if needs_big(width, height, self.bit_depth) else 'TIFF'}"


class ExrBands:
    """A tiled EXR as exr_io writes one: linear half colour, the passes asked for as float layers (the
    passes not asked for are not rendered)."""

    def __init__(self, passes: tuple[str, ...] = ()):
        self.passes = passes
        self.render_options = {"aovs": bool(passes), "linear": True}
        self.identity = "exr " + ",".join(passes)
        self.recorded = {"passes": list(passes)}
        self.pixel_bytes = 80 if passes else 24  # float colour, linear colour, and every AOV with passes
        self.types = exr_io.channel_types(passes)

    def keep(self, frame: Frame) -> dict[str, np.ndarray]:
        return exr_io.channels(frame, self.passes)

    def open(self, handle, width: int, height: int, text: str, record: str):
        return ExrStream(handle, width, height, self.types, strings={EXR_SCENE_KEY: text, EXR_KEY: record})

    def needed_bytes(self, width: int, height: int) -> int:
        """The most the file and its checkpoint's parts can take on disk, together."""
        raw = width * height * sum(2 if kind == HALF else 4 for kind in self.types.values())
        return 2 * int(raw * PNG_OVERHEAD) + width * height // 256 + 65536  # file, parts, tile table

    def name(self, width: int, height: int) -> str:
        return f"a {width}x{height} EXR"
