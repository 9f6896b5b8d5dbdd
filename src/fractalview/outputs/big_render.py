"""Renders of any size in bounded memory: the image is drawn band by band (a row of tiles at a time, each
band a Renderer.render of that region, with only the outputs the file needs) and every band is streamed
into the file as it finishes (band_files.py: a PNG, a tiled EXR, a tiled TIFF), through a temporary file
beside the output that takes its name only when complete, with the scene and the record of the render
(render_record.py: size, region, the file's settings) beside the pixels. Peak memory is a band's,
whatever the image's size; `region` renders one crop of the image, pixel for pixel what the whole image has there. The
renderer may be the farm's (farm/poster.py FarmRenderer), which draws a band from tiles on its workers.

Adaptive anti-aliasing decides per 4x4 block of the image within a tile, so bands, tiles and crops keep
their edges on that grid (a crop is rendered over the blocks it touches, then cut): a block is never
split differently in two renders, and a crop matches the poster exactly.

An image of several bands keeps each finished one, as the file will store it (the PNG's samples, the
EXR's half and float channels), in a checkpoint folder beside the output (OUT.png.parts/, with a
manifest of what is being rendered); the file is streamed from those parts once they are all there,
and the folder goes. Interrupted, it leaves the parts and no file under the output's name, and the same
command run again renders only the bands that are missing. An image of one band (up to 48 MB of float
colour: 2048x2048 and more) goes straight into the file and, interrupted, leaves nothing.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from pathlib import Path
from typing import Callable

import numpy as np

from ..formats.files import OutputError, check_output, temporary_beside
from ..messages import shown_source
from ..model.scene import Scene
from ..model.scene_io import embedded_scene_text
from ..rendering.adaptive_aa import BLOCK
from .band_files import PngBands
from .render_record import record_text

BAND_BYTES = 48 << 20  # what one band's render holds (its arrays), with the renderer's tile read-backs beside it


def band_rows(width: int, tile: int, pixel_bytes: int = 12) -> int:
    """Rows a band takes: as many as fit BAND_BYTES of what the render holds (pixel_bytes a pixel), a
    multiple of the tile (so that the banded render's tiles are the whole image's) and at least one tile."""
    rows = max(1, BAND_BYTES // (width * pixel_bytes)) // tile * tile
    return max(tile, rows)


def aligned(region: tuple[int, int, int, int], width: int, height: int) -> tuple[int, int, int, int]:
    """The region grown out to the adaptive blocks' grid (within the image)."""
    x, y, w, h = region
    x0, y0 = x // BLOCK * BLOCK, y // BLOCK * BLOCK
    x1, y1 = min(width, -(-(x + w) // BLOCK) * BLOCK), min(height, -(-(y + h) // BLOCK) * BLOCK)
    return x0, y0, x1 - x0, y1 - y0


def check_space(output: Path, width: int, height: int, kind) -> None:
    """Refuse up front, in one line, an image the output's disk cannot hold."""
    folder = output.parent if str(output.parent) else Path(".")
    try:
        free = shutil.disk_usage(folder).free
    except OSError:
        return  # the write says what is wrong with the folder
    needed = kind.needed_bytes(width, height)
    if needed > free:
        raise OutputError(f"{shown_source(output)}: {kind.name(width, height)} and its checkpoint may take up to "
                          f"{needed / 1e9:.1f} GB; the disk has {free / 1e9:.1f} GB free")


def render_png(renderer, scene: Scene, width: int, height: int, output: str | os.PathLike, bit_depth: int = 8,
               tile: int = 256, region: tuple[int, int, int, int] | None = None, overwrite: bool = False,
               progress: Callable[[int, int], None] | None = None) -> Path:
    """render_streamed into a PNG of 8 or 16 bits a channel."""
    return render_streamed(renderer, scene, width, height, output, PngBands(bit_depth), tile, region, overwrite,
                           progress)


def render_streamed(renderer, scene: Scene, width: int, height: int, output: str | os.PathLike, kind,
                    tile: int = 256, region: tuple[int, int, int, int] | None = None, overwrite: bool = False,
                    progress: Callable[[int, int], None] | None = None) -> Path:
    """The scene's width x height image (or its `region`, x, y, w, h with y from the top) into output as
    `kind` says (band_files: PngBands, ExrBands, TiffBands), streamed band by band. progress(tiles done, tiles in all)."""
    output = Path(output)
    rx, ry, rw, rh = region if region is not None else (0, 0, width, height)
    if not (0 <= rx and 0 <= ry and rw >= 1 and rh >= 1 and rx + rw <= width and ry + rh <= height):
        raise OutputError(f"region {rx},{ry},{rw},{rh} is not within the {width}x{height} image")
    if tile < BLOCK or tile % BLOCK:
        raise OutputError(f"tile {tile}: a multiple of {BLOCK} from {BLOCK} up")
    check_output(output, overwrite)  # a missing folder, a name taken: said before any band is drawn
    ax, ay, aw, ah = aligned((rx, ry, rw, rh), width, height)
    rows = band_rows(aw, tile, kind.pixel_bytes)
    bands = [(ay + top, min(rows, ah - top)) for top in range(0, ah, rows)]
    per_band = [-(-aw // tile) * -(-h // tile) for _, h in bands]
    total = sum(per_band)
    text = embedded_scene_text(scene)
    record = record_text(width, height, region, kind.recorded)  # so that the picture renders again as it is

    def drawn(index: int, before: int) -> dict[str, np.ndarray]:
        top, h = bands[index]
        report = (lambda done, _: progress(before + done, total)) if progress else None
        frame = renderer.render(scene, width, height, tile, progress=report, region=(ax, top, aw, h),
                                **kind.render_options)
        return kind.keep(frame.crop(max(0, ry - top), min(h, ry + rh - top), rx - ax, rx - ax + rw))

    if len(bands) == 1:  # one band: straight into the file, no checkpoint to leave behind
        with temporary_beside(output, overwrite) as tmp, open(tmp, "wb") as handle:
            check_space(output, rw, rh, kind)  # after the temporary: an unwritable folder is said first
            writer = kind.open(handle, rw, rh, text, record)
            writer.write(drawn(0, 0))
            writer.close()
        return output
    parts = Checkpoint(output, f"{text}\0{width}x{height} {rx},{ry},{rw},{rh} tile {tile} {kind.identity}")
    if not parts.resumed:
        parts.start()  # a folder that cannot be written in is said first
        try:
            check_space(output, rw, rh, kind)
        except OutputError:
            parts.remove()
            raise
    before = 0
    for index, count in enumerate(per_band):
        if not parts.has(index):
            parts.keep(index, drawn(index, before))
        before += count
        if progress:
            progress(before, total)
    with temporary_beside(output, overwrite) as tmp, open(tmp, "wb") as handle:
        writer = kind.open(handle, rw, rh, text, record)
        for index in range(len(bands)):
            kept = parts.band(index)
            if len(next(iter(kept.values()))):
                writer.write(kept)
        writer.close()
    parts.remove()
    return output


class Checkpoint:
    """The finished bands of one render, kept in OUT.png.parts/ with a manifest naming what they are of:
    a folder holding another render's parts (another scene, size or region) is emptied first."""

    def __init__(self, output: Path, identity: str):
        self.output, self.folder = output, output.with_name(output.name + ".parts")
        self.digest = hashlib.sha256(identity.encode()).hexdigest()
        manifest = self.folder / "manifest.json"
        try:
            self.resumed = json.loads(manifest.read_text()).get("digest") == self.digest
        except (OSError, ValueError, AttributeError):
            self.resumed = False

    def start(self) -> None:
        """An empty checkpoint for this render (one of another render's is removed: it is ours)."""
        manifest = self.folder / "manifest.json"
        try:
            if self.folder.is_dir() and (manifest.exists() or not any(self.folder.iterdir())):
                shutil.rmtree(self.folder)
            self.folder.mkdir()
            manifest.write_text(json.dumps({"digest": self.digest}))
        except FileExistsError:
            raise OutputError(f"{shown_source(self.folder)}: is in the way of the render's checkpoint") from None
        except OSError as exc:
            raise OutputError(f"{shown_source(self.output)}: cannot write in {shown_source(self.folder.parent)}: "
                              f"{exc.strerror}") from None

    def _path(self, index: int) -> Path:
        return self.folder / f"band_{index:05d}.npz"

    def has(self, index: int) -> bool:
        return self._path(index).is_file()

    def keep(self, index: int, kept: dict[str, np.ndarray]) -> None:
        """A band's arrays by name, written under a temporary name, then renamed: a part is whole or absent."""
        tmp = self.folder / f"band_{index:05d}.tmp"
        try:
            with open(tmp, "wb") as handle:
                np.savez(handle, **kept)
            os.replace(tmp, self._path(index))
        except OSError as exc:
            tmp.unlink(missing_ok=True)
            raise OutputError(f"{shown_source(self.folder)}: cannot keep a band: {exc.strerror}") from None

    def band(self, index: int) -> dict[str, np.ndarray]:
        with np.load(self._path(index)) as arrays:
            return {name: arrays[name] for name in arrays.files}

    def remove(self) -> None:
        shutil.rmtree(self.folder, ignore_errors=True)
