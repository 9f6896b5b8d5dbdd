"""EXR output: the scene-referred linear colour, unclamped, as half floats, the passes asked for as float32
layers (passes.py names them), and the scene as a string attribute of the header, written atomically as
a tiled EXR (exr_stream.py, which big renders stream band by band; the openexr package reads it back).

The colour is linear Rec. 709 / sRGB primaries, which is what an EXR without a chromaticities attribute
means. Reading a scene back from an EXR needs nothing either (exr_text reads the header).
"""

from __future__ import annotations

import io
import os
from pathlib import Path

import numpy as np

from ..formats.exr_stream import FLOAT, HALF, ExrStream
from ..formats.files import write_atomically
from ..model.scene import Scene
from ..model.scene_io import EXR_SCENE_KEY, embedded_scene_text
from ..rendering.frame import Frame
from . import passes as pass_channels

HALF_MAX = 65504.0  # the largest half float: past it a colour would become inf


def channel_types(passes: tuple[str, ...] = ()) -> dict[str, int]:
    """Each channel of the file and its pixel type: R, G, B half, the passes' float."""
    return {**{c: HALF for c in "RGB"}, **{c: FLOAT for name in passes for c in pass_channels.PASSES[name][0]}}


def channels(frame: Frame, passes: tuple[str, ...] = ()) -> dict[str, np.ndarray]:
    """The frame's channels as the file stores them; frame rendered with linear=True (aovs=True for passes)."""
    if frame.linear is None:
        raise ValueError("the frame has no linear colour: render it with linear=True")
    colour = np.clip(np.nan_to_num(frame.linear, nan=0.0), -HALF_MAX, HALF_MAX).astype(np.float16)
    return {**{c: colour[..., k] for k, c in enumerate("RGB")}, **pass_channels.channels(frame, passes)}


def exr_bytes(frame: Frame, scene: Scene | None = None, passes: tuple[str, ...] = ()) -> bytes:
    arrays = channels(frame, passes)
    height, width = frame.linear.shape[:2]
    buffer = io.BytesIO()
    stream = ExrStream(buffer, width, height, channel_types(passes),
                       strings={EXR_SCENE_KEY: embedded_scene_text(scene)} if scene is not None else None)
    stream.write(arrays)
    stream.close()
    return buffer.getvalue()


def save_exr(path: str | os.PathLike, frame: Frame, scene: Scene | None = None, passes: tuple[str, ...] = (),
             overwrite: bool = False) -> Path:
    return write_atomically(path, exr_bytes(frame, scene, passes), overwrite)
